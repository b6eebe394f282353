"""The Table 9 check on spars the BEM surrogate never saw: C1 with Capytaine against C1 with the surrogate.

Hulls 0 and 2 of ``tests/data/bem_holdout.npz`` (drawn with a seed of their own, checked against the
dataset) replace the hull of ``inputs/oc3_9radii.yaml``; their platform mass, CG and pitch inertia
come from the co-design's mass model (``physics/platform_mass.floating_spar`` with the wall, steel
and ballast of ``cases/codesign.yaml``; the system floats at its draft with the reference lines'
still-water vertical load, the BEM dataset's rule). The mooring is the reference one. Cases 3.1-3.3
of ``cases/verification.yaml`` run with each BEM as ``benchmarks/bem_coupled.py`` does (same seeds,
surrogate without fallback); the signed relative std differences (surrogate - Capytaine) /
Capytaine go to ``benchmarks/results_bem_coupled_unseen.json``, with the attribution of
``bem_coupled.py`` (Capytaine's coefficients with one group, A, B or X, from the surrogate). Run
``.venv/bin/python benchmarks/bem_coupled_unseen.py [--model M.npz --out R.json]`` (about a minute
on one core; ``--model`` checks another trained model file). Not a test.
"""

import argparse
import json
import tempfile
from pathlib import Path

import numpy as np
from bem_coupled import CASE_IDS, KEYS, SWAPS, attribution, run_c1, with_solver  # beside this script

from fowt_mdao.config import load_cases, load_design
from fowt_mdao.config.codesign import load_codesign
from fowt_mdao.physics.hydrostatics import MassItem, tower_mass_item
from fowt_mdao.physics.platform_mass import floating_spar
from fowt_mdao.physics.spar_geometry import SparProfile

ROOT = Path(__file__).resolve().parents[1]
HULLS = (0, 2)
RESULTS = ROOT / "benchmarks" / "results_bem_coupled_unseen.json"
TARGET_PCT = 2.0


def unseen_design(design, draft: float, radii: np.ndarray, hull_cfg, vertical_load: float):
    """The design with an unseen hull floating at its draft (mass properties from the spar mass model)."""
    z = np.linspace(-draft, 0.0, radii.size)
    t = design.turbine.tower
    tower = tower_mass_item(
        np.array(t.stations_z_m), np.array(t.outer_diameter_m), np.array(t.wall_thickness_m), t.material_density_kg_m3
    )
    rna = design.turbine.rna
    hull = design.platform.hull
    spar = floating_spar(
        SparProfile(z=z, r=np.asarray(radii, float)),
        hull.freeboard_m,
        np.full(radii.size + 1, hull_cfg.wall_thickness_m),
        hull_cfg.steel_density_kg_m3,
        hull_cfg.ballast_density_kg_m3,
        [tower, MassItem(rna.total_mass, rna.cg_z)],
        vertical_load,
        design.environment.rho_water_kg_m3,
        design.environment.gravity_m_s2,
        hull_cfg.gm_min_m,
    )
    new_hull = hull.model_copy(update={"draft_m": float(draft), "stations_z_m": z.tolist(), "radii_m": radii.tolist()})
    platform = design.platform.model_copy(
        update={
            "hull": new_hull,
            "mass_kg": float(spar.platform.mass),
            "cg_z_m": float(spar.platform.cg_z),
            "pitch_inertia_cg_kg_m2": float(spar.platform.pitch_inertia_cg),
        }
    )
    return design.model_copy(update={"platform": platform})


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--model", default=None, help="BEM surrogate model file (default: the design's)")
    parser.add_argument("--out", default=str(RESULTS))
    args = parser.parse_args()
    design = load_design(ROOT / "inputs" / "oc3_9radii.yaml")
    if args.model is not None:
        design = design.model_copy(update={"hydro": design.hydro.model_copy(update={"surrogate_model": args.model})})
    cases = load_cases(ROOT / "cases" / "verification.yaml")
    cfg, _, _ = load_codesign(ROOT / "cases" / "codesign.yaml")
    from fowt_mdao.config import load_bem_dataset_config

    load = load_bem_dataset_config(ROOT / "datasets" / "bem_dataset.yaml").mass.mooring_vertical_load_N
    holdout = np.load(ROOT / "tests" / "data" / "bem_holdout.npz")
    out = {"target_pct": TARGET_PCT, "surrogate_model": design.hydro.surrogate_model, "hulls": {}}
    for k in HULLS:
        draft, radii = float(holdout["draft"][k]), np.asarray(holdout["radii"][k], float)
        d = unseen_design(design, draft, radii, cfg.hull, load)
        runs = {}
        with tempfile.TemporaryDirectory() as cache:  # a fresh BEM cache: Capytaine runs
            for solver in ("capytaine", "surrogate"):
                runs[solver] = run_c1(with_solver(d, solver), cases, CASE_IDS, cache)
            parts = attribution(d, cases, runs["capytaine"]["bem"], runs["surrogate"]["bem"], cache)
        rel = {
            c: {key: 100 * (runs["surrogate"]["cases"][c]["std"][key] / runs["capytaine"]["cases"][c]["std"][key] - 1)
                for key in KEYS}
            for c in CASE_IDS
        }  # fmt: skip
        worst = max(abs(v) for row in rel.values() for v in row.values())
        out["hulls"][str(k)] = {
            "draft_m": draft,
            "radii_m": radii.tolist(),
            "platform_mass_kg": d.platform.mass_kg,
            "platform_cg_z_m": d.platform.cg_z_m,
            "relative_std_difference_pct": rel,
            "largest_abs_pct": worst,
            "std_capytaine": {c: runs["capytaine"]["cases"][c]["std"] for c in CASE_IDS},
            "attribution_pct": parts,
            "attribution_swaps": SWAPS,
            "timing_s": {s: runs[s]["timing_s"] for s in runs},
        }
        print(f"hull {k} (draft {draft:g} m): largest |std difference| {worst:.2f} % (target {TARGET_PCT:g} %)")
        for c in CASE_IDS:
            print("  " + c + ": " + ", ".join(f"{key} {v:+.2f} %" for key, v in rel[c].items()))
        for swap, label in SWAPS.items():
            worst = {key: max((parts[swap][c][key] for c in CASE_IDS), key=abs) for key in KEYS}
            print(f"  from the surrogate, {label}: " + ", ".join(f"{key} {v:+.2f} %" for key, v in worst.items()))
    Path(args.out).write_text(json.dumps(out, indent=2) + "\n")


if __name__ == "__main__":
    main()
