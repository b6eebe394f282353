"""Verification of optimised moorings like the paper's Table 17, with the highest-fidelity chain we have.

Each design (the initial one and the optima of ``optimization.json`` files) is evaluated with C1
and Capytaine for the rated case (mean + std offset, quasi-static tension), and its 1 h upwind
fairlead motion is replayed through MoorDyn for the dynamic tension. Written to a markdown table.
"""

from pathlib import Path

import numpy as np

from fowt_mdao.config.optimization import load_optimization
from fowt_mdao.io.files import atomic_write, write_json
from fowt_mdao.model import build_problem
from fowt_mdao.options import case_group_name, mooring_layout
from fowt_mdao.physics.mooring import most_loaded_line
from fowt_mdao.physics.mooring_design import chain_mass, cost_rate
from fowt_mdao.workflows import run_model_named


def with_mooring(design, point: dict):
    """The design with the mooring variables of an optimisation snapshot (initial or final)."""
    dv = point["design_variables"]
    m = design.mooring
    chain = m.chain.model_copy(update={"nominal_diameter_m": dv["chain_diameter_m"]})
    mooring = m.model_copy(
        update={
            "chain": chain,
            "anchor_radius_m": dv["anchor_radius_m"],
            "fairlead_z_m": point["fairlead_z_m"],
            "unstretched_length_m": point["line_length_m"],
        }
    )
    hydro = design.hydro.model_copy(update={"solver": "capytaine"})
    mlo = design.mooring_loads.model_copy(update={"method": "quasi-static"})
    return design.model_copy(update={"mooring": mooring, "hydro": hydro, "mooring_loads": mlo})


def evaluate_point(design, cases, case_id: str, cost_per_kg: float, cache_dir=None) -> dict:
    """Rated-case offset and tension (quasi-static and MoorDyn) of one design, C1 with Capytaine."""
    from fowt_mdao.adapters.moordyn_sim import simulate_fairlead_loads

    prob = build_problem(design, cases, [case_id], model="C1", cache_dir=cache_dir)
    run_model_named(prob)
    get = lambda n: np.asarray(prob.get_val(f"cases.{case_group_name(case_id)}.{n}"))  # noqa: E731
    surge, heave, pitch, t = get("surge_ts"), get("heave_ts"), get("pitch_ts"), get("time")
    env, m = design.environment, design.mooring
    line = most_loaded_line(get("fairlead_tension"), tuple(m.line_headings_deg))
    md = simulate_fairlead_loads(
        mooring_layout(design),
        env.water_depth_m,
        env.rho_water_kg_m3,
        env.gravity_m_s2,
        t,
        surge,
        heave,
        pitch,
        chain=m.chain.model_dump(),
        line=line,
    )
    qs = get("fairlead_tension_ts")
    mass = chain_mass(m.chain.nominal_diameter_m, m.unstretched_length_m, m.chain.mass_per_d2_kg_m3)
    return {
        "cost_usd": mass * cost_per_kg,
        "loaded_line": line + 1,
        "max_offset_m": float(get("mean_surge").item() + surge.std()),
        "tension_mean_kN": {"quasi_static": qs.mean() / 1e3, "moordyn": md.tension.mean() / 1e3},
        "tension_std_kN": {"quasi_static": qs.std() / 1e3, "moordyn": md.tension.std() / 1e3},
    }


def verify_optima(config: str, results: dict[str, Path], out_md: Path, cache_dir=None) -> dict:
    """Table 17: the initial design and each optimum (label -> optimization.json) with Capytaine + MoorDyn."""
    import json

    opt, design, cases = load_optimization(config)
    c = opt.cost
    rate = cost_rate(
        c.reference_cost_usd, c.reference_diameter_m, c.reference_length_m, design.mooring.chain.mass_per_d2_kg_m3
    )
    runs = {label: json.loads(Path(p).read_text()) for label, p in results.items()}
    first = next(iter(runs.values()))
    points = {"initial design": (first["initial"], None)} | {
        f"{label} optimum": (r["final"], r) for label, r in runs.items()
    }
    table = {}
    for label, (point, run) in points.items():
        ev = evaluate_point(with_mooring(design, point), cases, opt.case, rate, cache_dir)
        lim = point["constraints"]
        ev["model_prediction"] = {
            "max_offset_m": lim["max_offset_m"]["value"],
            "tension_std_kN": lim["tension_std_kN"]["value"],
        }
        ev["limits"] = {"max_offset_m": lim["max_offset_m"]["limit"], "tension_std_kN": lim["tension_std_kN"]["limit"]}
        ev["design_variables"] = point["design_variables"] | {"line_length_m": point["line_length_m"]}
        ev["optimisation_wall_time_s"] = run["wall_time_s"] if run else None
        ev["iterations"] = run["iterations"] if run else None
        table[label] = ev
    write_json(out_md.with_suffix(".json"), table)
    atomic_write(out_md, lambda p: p.write_text(_markdown(opt, table)))
    return table


def _markdown(opt, table: dict) -> str:
    cols = list(table)
    row = lambda name, f: f"| {name} | " + " | ".join(f(table[c]) for c in cols) + " |"  # noqa: E731
    md = lambda d: d["tension_std_kN"]["moordyn"]  # noqa: E731
    lines = [
        f"# Mooring-cost optimisation: verification of the optima (`{opt.name}`, case {opt.case})",
        "",
        "Regenerated by `fowt-mdao optimize-report`. Every design evaluated with C1, Capytaine BEM and",
        "its 1 h rated-case motion replayed through MoorDyn (the highest-fidelity chain here; the paper",
        "used OpenFAST). 'model' rows are what the optimising model predicted at its optimum.",
        "",
        "| | " + " | ".join(cols) + " |",
        "|---|" + "---|" * len(cols),
        row("mooring line cost ($)", lambda d: f"{d['cost_usd']:,.0f}"),
        row("chain diameter (m)", lambda d: f"{d['design_variables']['chain_diameter_m']:.4f}"),
        row("anchor radius (m)", lambda d: f"{d['design_variables']['anchor_radius_m']:.1f}"),
        row("fairlead depth / draft", lambda d: f"{d['design_variables']['fairlead_depth_ratio']:.3f}"),
        row("alpha_moor", lambda d: f"{d['design_variables']['alpha_moor']:.4f}"),
        row("line length (m)", lambda d: f"{d['design_variables']['line_length_m']:.1f}"),
        row("mean + std offset (m)", lambda d: f"{d['max_offset_m']:.2f}"),
        row("  model (m)", lambda d: f"{d['model_prediction']['max_offset_m']:.2f}"),
        row("  limit (m)", lambda d: f"{d['limits']['max_offset_m']:.2f}"),
        row("mean tension, MoorDyn (kN)", lambda d: f"{d['tension_mean_kN']['moordyn']:.0f}"),
        row("tension std, MoorDyn (kN)", lambda d: f"{md(d):.1f}"),
        row("tension std, quasi-static (kN)", lambda d: f"{d['tension_std_kN']['quasi_static']:.1f}"),
        row("  model (kN)", lambda d: f"{d['model_prediction']['tension_std_kN']:.1f}"),
        row("  limit (kN)", lambda d: f"{d['limits']['tension_std_kN']:.1f}"),
        row("MoorDyn std / limit", lambda d: f"{md(d) / d['limits']['tension_std_kN']:.3f}"),
        row(
            "optimisation time (min)",
            lambda d: "n/a" if d["optimisation_wall_time_s"] is None else f"{d['optimisation_wall_time_s'] / 60:.2f}",
        ),
        "",
    ]
    return "\n".join(lines)
