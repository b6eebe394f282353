"""Verification of a co-design like the paper's Table 17: C1 with Capytaine, the most loaded line through MoorDyn.

The initial design and the optimum of a co-design ``optimization.json`` are rebuilt as designs
(hull, mass properties from the spar mass model, mooring), every load case runs in C1 with a
Capytaine BEM of that hull, and each case's most loaded line is replayed through MoorDyn for its
tension record: the largest tension and the fairlead fatigue come from MoorDyn, the offset,
acceleration, pitch and tower-base fatigue from C1, and with a period limit the still-water heave
and pitch natural periods from Capytaine's added mass. Every limit state's utilisation is reported
beside the optimising model's, with its margin; a limit the verification violates is reported
as violated.
"""

import json
from pathlib import Path

import numpy as np

from fowt_mdao.adapters.rainflow import rainflow_cycles
from fowt_mdao.config.codesign import load_codesign
from fowt_mdao.io.files import atomic_write, write_json
from fowt_mdao.model import build_hydro_problem
from fowt_mdao.optimize.verify import with_mooring
from fowt_mdao.options import case_group_name, fatigue_options, mooring_layout
from fowt_mdao.physics.fatigue import lifetime_damage, miner_damage
from fowt_mdao.physics.mooring import most_loaded_line
from fowt_mdao.physics.mooring_design import minimum_breaking_load
from fowt_mdao.physics.stresses import chain_stress, corroded_chain_diameter
from fowt_mdao.workflows import run_model_named
from fowt_mdao.workflows.case_runner import CaseRunner

_UTILISATIONS = {
    "fatigue_tower_base_utilisation": "tower-base fatigue, DFF x D / limit",
    "fatigue_fairlead_utilisation": "fairlead fatigue, DFF x D / limit (MoorDyn tension)",
    "tension_utilisation": "largest tension x gamma / MBL (MoorDyn)",
    "offset_utilisation": "largest offset / limit",
    "acc_utilisation": "largest nacelle acceleration / limit",
    "pitch_utilisation": "largest pitch / limit",
    "heave_period_utilisation": "period limit / heave natural period (Capytaine)",
    "pitch_period_utilisation": "period limit / pitch natural period (Capytaine)",
}


def codesign_design(design, point: dict):
    """The design at a co-design snapshot: its hull, platform mass properties and mooring (Capytaine, quasi-static)."""
    dv, mass = point["design_variables"], point["mass"]
    draft, radii = dv["draft_m"], list(dv["radii_m"])
    hull = design.platform.hull.model_copy(
        update={"draft_m": draft, "stations_z_m": list(np.linspace(-draft, 0.0, len(radii))), "radii_m": radii}
    )
    platform = design.platform.model_copy(
        update={
            "hull": hull,
            "mass_kg": mass["platform_mass_kg"],
            "cg_z_m": mass["platform_cg_z_m"],
            "pitch_inertia_cg_kg_m2": mass["platform_pitch_inertia_kg_m2"],
        }
    )
    return with_mooring(design, point).model_copy(update={"platform": platform})


def verify_point(design, dlc, case_ids: list[str], cfg, damage_limits: dict, cache_dir=None) -> dict:
    """Every limit state's utilisation of one design: C1 with Capytaine, each case's loaded line through MoorDyn."""
    from fowt_mdao.adapters.moordyn_sim import simulate_fairlead_loads

    fat = fatigue_options(design, dlc)
    probs = {cid: p for cid, p in fat["probabilities"].items() if cid in case_ids}
    runner = CaseRunner(design, dlc, "C1", cache_dir, fatigue=fat | {"probabilities": probs})
    env, m, c = design.environment, design.mooring, cfg.constraints
    case_fat = fat["case"]
    d_corroded = corroded_chain_diameter(m.chain.nominal_diameter_m, case_fat["corrosion_allowance"], 1.0)
    layout = mooring_layout(design)
    peaks = {name: [] for name in ("tension", "offset", "acc", "pitch")}
    damage = {"tower_base": [], "fairlead": []}
    for cid, prob, slot in runner.run_all(case_ids):
        get = lambda n: np.asarray(prob.get_val(f"cases.{case_group_name(slot)}.{n}"))  # noqa: E731,B023
        surge, heave, pitch = get("surge_ts"), get("heave_ts"), get("pitch_ts")
        line = most_loaded_line(get("fairlead_tension"), tuple(m.line_headings_deg))
        md = simulate_fairlead_loads(
            layout, env.water_depth_m, env.rho_water_kg_m3, env.gravity_m_s2,
            get("time"), surge, heave, pitch, chain=m.chain.model_dump(), line=line,
        )  # fmt: skip
        peaks["tension"].append(float(md.tension.max()))
        peaks["offset"].append(float(np.abs(surge).max()))
        peaks["acc"].append(float(np.abs(get("nacelle_acc_ts")).max()))
        peaks["pitch"].append(float(np.abs(pitch).max()))
        if cid in probs:
            damage["tower_base"].append(float(get("damage_1h_tower_base").item()))
            stress = chain_stress(md.tension, d_corroded) / 1e6
            ranges, counts = rainflow_cycles(stress, case_fat["half_cycles"])
            damage["fairlead"].append(miner_damage(ranges, counts, case_fat["curves"]["fairlead"]) * case_fat["r_mu"])
    years, hours = dlc.fatigue.design_life_years, dlc.fatigue.hours_per_year
    p = [probs[cid] for cid in case_ids if cid in probs]
    life = {loc: lifetime_damage(d, p, years, hours) if p else 0.0 for loc, d in damage.items()}
    mbl = minimum_breaking_load(m.chain.nominal_diameter_m, m.chain.grade)[0]
    limits = {
        "tension": mbl / c.tension_safety_factor,
        "offset": c.max_offset_fraction_of_depth * env.water_depth_m,
        "acc": c.max_nacelle_acc_m_s2,
        "pitch": float(np.deg2rad(c.max_pitch_deg)),
    }
    out = {}
    for loc in ("tower_base", "fairlead"):
        dff = getattr(c, f"fatigue_{loc}").dff
        out[f"fatigue_{loc}_utilisation"] = {"value": dff * life[loc] / damage_limits[loc]}
    for name, values in peaks.items():
        u = np.array(values) / limits[name]
        out[f"{name}_utilisation"] = {"value": float(u.max()), "case": case_ids[int(np.argmax(u))]}
    if c.min_natural_period_s is not None:
        for dof, f in still_water_frequencies(design, cache_dir).items():
            out[f"{dof}_period_utilisation"] = {"value": c.min_natural_period_s * f, "natural_period_s": 1.0 / f}
    for entry in out.values():
        entry["margin"] = 1.0 - entry["value"]
        entry["met"] = bool(entry["value"] <= 1.0)
    return {"lifetime_damage": life, "constraints": out}


def still_water_frequencies(design, cache_dir=None) -> dict[str, float]:
    """Heave and pitch natural frequencies [Hz] in still water: Capytaine's A(omega), the mooring at equilibrium."""
    hydro = design.hydro.model_copy(update={"solver": "capytaine"})
    prob = build_hydro_problem(design.model_copy(update={"hydro": hydro}), cache_dir=cache_dir)
    run_model_named(prob)
    return {dof: float(prob.get_val(f"natural_frequency_{dof}").item()) for dof in ("heave", "pitch")}


def verify_codesign(config: str, result: Path, out_md: Path, cache_dir=None) -> dict:
    """The initial design and the optimum of a co-design run, verified (C1 + Capytaine + MoorDyn); markdown + JSON."""
    cfg, design, dlc = load_codesign(config)
    run = json.loads(Path(result).read_text())
    table = {}
    for label in ("initial", "final"):
        point = run[label]
        verified = verify_point(
            codesign_design(design, point), dlc, run["cases"], cfg, run["fatigue_damage_limits"], cache_dir
        )
        table[label] = {"model": run["model"], "point": point, "verified": verified}
    write_json(out_md.with_suffix(".json"), table)
    atomic_write(out_md, lambda p: p.write_text(_markdown(cfg, run, table)))
    return table


def _markdown(cfg, run: dict, table: dict) -> str:
    model = run["model"]
    lines = [
        f"# Co-design: verification of the optimum (`{cfg.name}`)",
        "",
        "Regenerated by `fowt-mdao optimize-report` on a co-design file. Each design is evaluated on the",
        f"co-design's {len(run['cases'])} load cases with C1 and a Capytaine BEM of its hull, and each",
        "case's most loaded line is replayed through MoorDyn. Utilisations: at most 1 is met.",
        "",
        f"| limit state | initial, {model} | initial, verified | optimum, {model} | optimum, verified | "
        "optimum margin (verified) |",
        "|---|---|---|---|---|---|",
    ]
    for key, label in _UTILISATIONS.items():
        if key not in table["final"]["verified"]["constraints"]:
            continue  # no period limit set
        cells = []
        for point in ("initial", "final"):
            m = table[point]["point"]["constraints"][key]
            v = table[point]["verified"]["constraints"][key]
            where = f" ({v['case']})" if "case" in v else ""
            cells += [f"{m['value']:.3f}", f"{v['value']:.3f}{where}" + ("" if v["met"] else " **violated**")]
        margin = table["final"]["verified"]["constraints"][key]["margin"]
        lines.append(f"| {label} | " + " | ".join(cells) + f" | {margin:+.3f} |")
    cost = [table[p]["point"]["cost_usd"]["total"] for p in ("initial", "final")]
    lines += ["", f"Material cost: ${cost[0]:,.0f} initially, ${cost[1]:,.0f} at the optimum.", ""]
    return "\n".join(lines)
