"""``fowt-mdao optimize``: run the mooring-cost optimisation and write ``optimization.json`` and the history plot."""

import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from fowt_mdao import om
from fowt_mdao.adapters.moorpy_statics import MoorPyMooring
from fowt_mdao.config.optimization import load_optimization
from fowt_mdao.io.files import write_json
from fowt_mdao.io.optimization_plots import plot_optimization_history
from fowt_mdao.optimize.problem import (
    DESIGN_VARIABLES,
    build_optimization,
    check_start,
    effective_bounds,
    set_limits,
)
from fowt_mdao.physics.mooring import MooringLayout
from fowt_mdao.registry import disciplines
from fowt_mdao.workflows import run_model_named


def snapshot(prob: om.Problem, limits: dict[str, float]) -> dict:
    """Design variables, cost, constraint values and limits at the problem's current point."""
    get = lambda name, units=None: float(prob.get_val(name, units=units).item())  # noqa: E731
    offset, std = get("max_offset", "m"), get("tension_std", "kN")
    return {
        "design_variables": {key: get(name, units) for key, (name, units) in DESIGN_VARIABLES.items()},
        "line_length_m": get("line_length", "m"),
        "fairlead_z_m": get("fairlead_z", "m"),
        "line_mass_kg": get("line_mass", "kg"),
        "cost_usd": get("line_cost", "USD"),
        "tension_mean_kN": get("tension_mean", "kN"),
        "constraints": {
            key: {"value": value, "limit": limits[key], "margin": limits[key] - value}
            for key, value in (("max_offset_m", offset), ("tension_std_kN", std))
        },
    }


def driver_status(driver, out_dir: Path) -> dict:
    """IPOPT's status, message and iteration count from either driver."""
    if getattr(driver, "status", None):
        return driver.status  # IpoptDriver
    inform = getattr(getattr(driver, "pyopt_solution", None), "optInform", None) or {}
    value = inform.get("value") if isinstance(inform, dict) else getattr(inform, "value", None)
    text = inform.get("text") if isinstance(inform, dict) else getattr(inform, "message", "")
    iterations = None
    for path in sorted(out_dir.rglob("IPOPT.out")):
        for line in path.read_text(errors="replace").splitlines():
            if line.startswith("Number of Iterations"):
                iterations = int(line.split(":")[-1])
    return {"status": value, "message": text or "", "iterations": iterations}


def history_from(recorder: Path, failures: list[dict]) -> tuple[dict[str, np.ndarray], list[dict]]:
    """Per recorded evaluation: cost, constraint quantities, design variables, failure flag; and the failures.

    Each logged failure (:class:`~fowt_mdao.optimize.problem.LoggedOptimizationGroup`) is matched to
    the recorded evaluation with the same design variables, its ``evaluation`` index (``None`` for
    a run the driver did not record).
    """
    cases = om.CaseReader(str(recorder)).get_cases("driver", recurse=False)
    rows = {k: [] for k in ("cost_usd", "max_offset_m", "tension_std_kN", *DESIGN_VARIABLES)}
    for case in cases:
        rows["cost_usd"].append(case.get_val("line_cost").item())
        rows["max_offset_m"].append(case.get_val("max_offset", units="m").item())
        rows["tension_std_kN"].append(case.get_val("tension_std", units="kN").item())
        for key, (name, units) in DESIGN_VARIABLES.items():
            rows[key].append(case.get_val(name, units=units).item())
    history = {k: np.array(v) for k, v in rows.items()}
    flags = np.zeros(len(cases), bool)
    records = []
    for failure in failures:
        same = np.ones(len(cases), bool) & ~flags
        for key, value in failure["design_variables"].items():
            same &= history[key] == value
        index = int(np.flatnonzero(same)[0]) if same.any() else None
        if index is not None:
            flags[index] = True
        records.append({"evaluation": index} | failure)
    return history | {"failed": flags}, records


def _profile(layout: MooringLayout, design, point: dict) -> np.ndarray:
    dv = point["design_variables"]
    lay = MooringLayout(
        headings_deg=layout.headings_deg,
        fairlead_radius=layout.fairlead_radius,
        fairlead_z=point["fairlead_z_m"],
        anchor_radius=dv["anchor_radius_m"],
        anchor_z=layout.anchor_z,
        unstretched_length=point["line_length_m"],
        nominal_diameter=dv["chain_diameter_m"],
        chain=layout.chain,
    )
    env = design.environment
    return MoorPyMooring(lay, env.water_depth_m, env.rho_water_kg_m3, env.gravity_m_s2).line_profile(np.zeros(3))


def optimize(
    path: str, out: str, model: str | None = None, cache_dir=None, echo: Callable[[str], None] = print
) -> dict:
    """Run the optimisation of ``path`` with ``model`` (default: the file's); returns the JSON content."""
    from fowt_mdao.options import mooring_layout

    t_start = time.perf_counter()
    opt, design, cases = load_optimization(path)
    name = model or opt.model
    check_start(opt, design)  # before anything is written
    bounds, length = effective_bounds(opt, design)
    out_dir = Path(out)
    recorder = out_dir / f"history_{name}.sql"
    recorder.unlink(missing_ok=True)
    out_dir.mkdir(parents=True, exist_ok=True)
    prob, driver_name = build_optimization(
        opt, design, cases, name, recorder=recorder, cache_dir=cache_dir, work_dir=out_dir
    )
    echo(f"  {driver_name}; model {name}; initial evaluation of case {opt.case}")
    run_model_named(prob)  # a failing initial design is a named physics error (exit 3)
    limits = set_limits(prob, opt)
    initial = snapshot(prob, limits)
    echo(
        f"  initial: cost ${initial['cost_usd']:,.0f}, offset {initial['constraints']['max_offset_m']['value']:.2f} m, "
        f"tension std {initial['constraints']['tension_std_kN']['value']:.1f} kN"
    )
    t0 = time.perf_counter()
    prob.model.failures.clear()
    prob.run_driver()
    wall = time.perf_counter() - t0
    final = snapshot(prob, limits)
    driver = prob.driver
    status = driver_status(driver, out_dir)
    prob.cleanup()
    layout = mooring_layout(design)
    profiles = {"initial": _profile(layout, design, initial), f"{name} optimum": _profile(layout, design, final)}
    history, failures = history_from(recorder, prob.model.failures)
    plot_optimization_history(out_dir / f"history_{name}.png", history, limits, profiles, f"{opt.name}: model {name}")
    result = {
        "name": opt.name,
        "model": name,
        "disciplines": {k: v for k, v in disciplines(design, name).items() if k != "model"},
        "case": opt.case,
        "initial": initial,
        "final": final,
        "success": bool(driver.result.success),
        "message": status.get("message", ""),
        "iterations": status.get("iterations"),
        "model_evaluations": driver.iter_count,
        "failed_evaluations": len(failures),
        "failed_gradients": int(getattr(driver, "failed_gradients", 0)),
        "failures": failures,
        "wall_time_s": wall,
        "total_time_s": time.perf_counter() - t_start,
        "driver": driver_name,
        "driver_settings": opt.driver.model_dump(),
        "bounds": {"design_variables": bounds, "line_length_m": length},
        "history": str(recorder),
    }
    write_json(out_dir / "optimization.json", result)
    return result
