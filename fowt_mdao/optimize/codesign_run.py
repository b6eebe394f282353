"""``fowt-mdao optimize`` of a co-design file: run it and write ``optimization.json`` and the history plot."""

import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from fowt_mdao import om
from fowt_mdao.config.codesign import load_codesign
from fowt_mdao.io.files import write_json
from fowt_mdao.io.optimization_plots import plot_codesign_history
from fowt_mdao.optimize.codesign import (
    HULL_VARIABLES,
    build_codesign,
    codesign_bounds,
    set_fatigue_limits,
    utilisations,
)
from fowt_mdao.optimize.problem import DESIGN_VARIABLES
from fowt_mdao.optimize.run import driver_status
from fowt_mdao.registry import disciplines
from fowt_mdao.workflows import run_model_named

_PER_CASE = ("tension", "offset", "acc", "pitch")
_MASS = {
    "platform_mass_kg": ("platform_mass", "kg"),
    "platform_cg_z_m": ("platform_cg_z", "m"),
    "platform_pitch_inertia_kg_m2": ("platform_pitch_inertia", "kg*m**2"),
    "shell_mass_kg": ("shell_mass", "kg"),
    "ballast_mass_kg": ("ballast_mass", "kg"),
    "ballast_height_m": ("ballast_height", "m"),
    "line_mass_kg": ("line_mass", "kg"),
}
_COST = {"hull_steel": "hull_cost", "ballast": "ballast_cost", "mooring_lines": "mooring_cost", "total": "total_cost"}


def codesign_snapshot(prob: om.Problem, case_ids: list[str], gm_min: float, names: tuple[str, ...]) -> dict:
    """Design variables, masses, costs per part and every limit state's utilisation at the current point."""
    get = lambda name, units=None: np.asarray(prob.get_val(name, units=units), float)  # noqa: E731
    variables = {}
    for key, (name, units) in (HULL_VARIABLES | DESIGN_VARIABLES).items():
        value = get(name, units)
        variables[key] = float(value.item()) if value.size == 1 else value.tolist()
    limits = {}
    for name in names:
        u = get(f"{name}_utilisation_per_case" if name in _PER_CASE else f"{name}_utilisation")
        entry = {"value": float(u.max()), "limit": 1.0, "margin": float(1.0 - u.max())}
        if name in _PER_CASE:
            entry["case"] = case_ids[int(np.argmax(u))]
            entry["per_case"] = dict(zip(case_ids, map(float, u), strict=True))
        limits[f"{name}_utilisation"] = entry
    gm = float(get("system_metacentric_height", "m").item())
    limits["metacentric_height_m"] = {"value": gm, "limit": gm_min, "margin": gm - gm_min}
    return {
        "design_variables": variables,
        "line_length_m": float(get("line_length", "m").item()),
        "fairlead_z_m": float(get("fairlead_z", "m").item()),
        "mass": {key: float(get(name, units).item()) for key, (name, units) in _MASS.items()},
        "cost_usd": {key: float(get(name, "USD").item()) for key, name in _COST.items()},
        "lifetime_damage": {loc: float(get(f"lifetime_damage_{loc}").item()) for loc in ("tower_base", "fairlead")},
        "constraints": limits,
    }


def codesign_history(recorder: Path, names: tuple[str, ...]) -> dict[str, np.ndarray]:
    """Per recorded evaluation: total cost, the largest utilisation of each limit state, GM, and the draft."""
    cases = om.CaseReader(str(recorder)).get_cases("driver", recurse=False)
    rows = {"total_cost_usd": [], "draft_m": [], "metacentric_height_m": []} | {u: [] for u in names}
    for case in cases:
        rows["total_cost_usd"].append(case.get_val("total_cost").item())
        rows["draft_m"].append(case.get_val("draft", units="m").item())
        rows["metacentric_height_m"].append(case.get_val("system_metacentric_height", units="m").item())
        for u in names:
            rows[u].append(float(np.max(case.get_val(f"{u}_utilisation"))))
    return {k: np.array(v) for k, v in rows.items()}


def optimize_codesign(
    path: str, out: str, model: str | None = None, cache_dir=None, echo: Callable[[str], None] = print
) -> dict:
    """Run the co-design of ``path`` with ``model`` (default: the file's); returns the JSON content."""
    t_start = time.perf_counter()
    cfg, design, dlc = load_codesign(path)
    name = model or cfg.model
    out_dir = Path(out)
    recorder = out_dir / f"history_{name}.sql"
    recorder.unlink(missing_ok=True)
    out_dir.mkdir(parents=True, exist_ok=True)
    prob, driver_name = build_codesign(cfg, design, dlc, name, recorder=recorder, cache_dir=cache_dir, work_dir=out_dir)
    ids = cfg.case_ids or list(dlc.cases)
    echo(f"  {driver_name}; model {name}; initial evaluation of {len(ids)} load cases")
    run_model_named(prob)  # a failing initial design is a named physics error (exit 3)
    damage_limits = set_fatigue_limits(prob, cfg)
    run_model_named(prob)
    names = utilisations(cfg)
    initial = codesign_snapshot(prob, ids, cfg.hull.gm_min_m, names)
    worst = max(initial["constraints"].items(), key=lambda kv: kv[1]["value"] if "utilisation" in kv[0] else 0.0)
    echo(
        f"  initial: cost ${initial['cost_usd']['total']:,.0f}; largest utilisation {worst[0]} {worst[1]['value']:.3f}"
    )
    t0 = time.perf_counter()
    prob.model.failures.clear()
    prob.run_driver()
    wall = time.perf_counter() - t0
    final = codesign_snapshot(prob, ids, cfg.hull.gm_min_m, names)
    driver = prob.driver
    status = driver_status(driver, out_dir)
    prob.cleanup()
    history = codesign_history(recorder, names)
    hulls = {}
    for label, point in (("initial", initial), (f"{name} optimum", final)):
        dv = point["design_variables"]
        hulls[label] = (np.linspace(-dv["draft_m"], 0.0, len(dv["radii_m"])), np.asarray(dv["radii_m"]))
    plot = plot_codesign_history(out_dir / f"history_{name}.png", history, hulls, f"{cfg.name}: model {name}")
    bounds, length = codesign_bounds(cfg, design)
    result = {
        "name": cfg.name,
        "kind": "codesign",
        "model": name,
        "disciplines": {k: v for k, v in disciplines(design, name).items() if k != "model"},
        "cases": ids,
        "fatigue_damage_limits": damage_limits,
        "initial": initial,
        "final": final,
        "success": bool(driver.result.success),
        "message": status.get("message", ""),
        "iterations": status.get("iterations"),
        "model_evaluations": driver.iter_count,
        "failed_evaluations": len(prob.model.failures),
        "failures": prob.model.failures,
        "wall_time_s": wall,
        "total_time_s": time.perf_counter() - t_start,
        "driver": driver_name,
        "driver_settings": cfg.driver.model_dump(),
        "bounds": {"design_variables": bounds, "line_length_m": length},
        "history": {k: v.tolist() for k, v in history.items()},
        "recorder": str(recorder),
        "history_plot": str(plot),
    }
    write_json(out_dir / "optimization.json", result)
    return result
