"""The BEM dataset's top frequencies re-solved with a lid against the interior problem's irregular frequencies.

Run ``.venv/bin/python benchmarks/bem_irregular_frequencies.py [--workers 2]``. On the shipped BEM
surrogate's test designs, the dataset's frequencies above 1.24 rad/s (1.5, 2.0, 2.5 rad/s) are solved
again with the dataset's own mesh and the axisymmetric lid of ``adapters.capytaine_bem.lid_mesh``;
below them the committed solutions stand (for waterline radii up to 9 m the first irregular
frequency is about 1.6 rad/s). Checks and measures:

- the same frequencies without a lid reproduce the committed shards (the lid is the only change);
- the heave damping of sample 202 at 2.5 rad/s with a lid on the dataset's mesh and on a finer one
  (mesh convergence), beside the Haskind damping of each solution's excitation;
- NRMSE per design and coefficient (as ``bem-report``) of Capytaine's damping against the Haskind
  damping of its own excitation, and of the shipped model, against the committed solutions and
  against the solutions with the lidded top frequencies.

Writes ``benchmarks/results_bem_irregular_frequencies.json`` and prints a summary. Not a test.
"""

import argparse
import json
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from fowt_mdao.adapters.capytaine_bem import panel_size_for, solve_bem
from fowt_mdao.config import load_bem_dataset_config
from fowt_mdao.physics.spar_geometry import make_profile
from fowt_mdao.surrogates.bem_dataset import (
    DAMPINGS,
    TARGETS,
    design_nrmse,
    first_designs,
    haskind_consistency,
    haskind_targets,
    load_dataset,
    target_columns,
)
from fowt_mdao.surrogates.bem_surrogate import BemPredictor

ROOT = Path(__file__).resolve().parents[1]
CFG = load_bem_dataset_config(ROOT / "datasets" / "bem_dataset.yaml")
MODEL = ROOT / "fowt_mdao" / "data" / "bem_surrogate.npz"
OUT = ROOT / "benchmarks" / "results_bem_irregular_frequencies.json"
TOP = 1.24  # rad/s: the frequencies above are re-solved
CONVERGENCE_SAMPLE, FINER_PANEL_M = 202, 1.6


def solve_top(draft: float, radii: np.ndarray, omega: np.ndarray, lid: bool, panel: float | None = None) -> np.ndarray:
    """The 14 targets (n, 14) at ``omega`` with the dataset's mesh (or ``panel``), with or without a lid."""
    grid_panel = panel_size_for(2.5, CFG.water_depth_m, CFG.gravity_m_s2, CFG.max_panel_size_m)
    h = solve_bem(
        make_profile(radii, draft),
        omega,
        CFG.water_depth_m,
        CFG.rho_water_kg_m3,
        CFG.gravity_m_s2,
        panel or grid_panel,
        CFG.n_azimuth,
        lid=lid,
    )
    return target_columns(h)


def _solve(args) -> np.ndarray:
    return solve_top(*args)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--workers", type=int, default=1)
    args = parser.parse_args()
    model = BemPredictor.load(MODEL)
    data = first_designs(load_dataset(ROOT / "datasets" / "bem"), model.metadata["dataset"]["n_designs"], "shards")
    rows = np.flatnonzero(np.isin(data["sample_id"], model.metadata["dataset"]["test_sample_ids"]))
    omega, ids = data["omega"], data["sample_id"][rows]
    top = omega > TOP
    env = {"water_depth_m": CFG.water_depth_m, "rho": CFG.rho_water_kg_m3, "g": CFG.gravity_m_s2}
    old = data["targets"][rows]
    own_old = haskind_consistency(omega, old, env)
    flagged = rows[own_old[:, list(DAMPINGS).index("B33")] > 0.05]

    t0 = time.perf_counter()
    with ProcessPoolExecutor(args.workers) as pool:
        jobs = [(float(data["draft"][r]), data["radii"][r], omega[top], True) for r in rows]
        jobs += [(float(data["draft"][r]), data["radii"][r], omega[top], False) for r in flagged]
        results = list(pool.map(_solve, jobs))
    seconds = time.perf_counter() - t0
    lidded, plain = np.array(results[: rows.size]), np.array(results[rows.size :])
    reproduced = float(
        np.max(np.abs(plain - data["targets"][flagged][:, top]) / np.abs(data["targets"][flagged]).max(axis=1)[:, None])
    )

    new = old.copy()
    new[:, top] = lidded
    own_new = haskind_consistency(omega, new, env)
    nrmse = {
        name: design_nrmse(model, data["draft"][rows], data["radii"][rows], omega, t)
        for name, t in (("committed", old), ("lidded", new))
    }

    r202 = int(np.flatnonzero(data["sample_id"] == CONVERGENCE_SAMPLE)[0])
    k = TARGETS.index("B33")
    conv = {}
    for label, lid, panel in (
        ("dataset mesh", False, None),
        ("dataset mesh, lid", True, None),
        (f"{FINER_PANEL_M} m panels, lid", True, FINER_PANEL_M),
    ):
        t = solve_top(float(data["draft"][r202]), data["radii"][r202], omega[top], lid, panel)
        hk = haskind_targets(omega[top], t[None], env)[0]
        conv[label] = {"B33_N_s_per_m": t[:, k].tolist(), "haskind_B33_N_s_per_m": hk[:, k].tolist()}

    def summary(n: np.ndarray, names) -> dict:
        return {
            name: {
                "median": float(np.median(n[:, j])),
                "worst": float(n[:, j].max()),
                "worst_sample": int(ids[n[:, j].argmax()]),
                "designs_above_5pct": int((n[:, j] > 0.05).sum()),
            }
            for j, name in enumerate(names)
        }

    result = {
        "model": str(MODEL.relative_to(ROOT)),
        "test_designs": int(rows.size),
        "omega_resolved_rad_s": omega[top].tolist(),
        "solve_time_s": seconds,
        "workers": args.workers,
        "flagged_samples": data["sample_id"][flagged].tolist(),
        "plain_resolve_max_difference_of_peak": reproduced,
        "sample_202_convergence": {"omega_rad_s": omega[top].tolist(), **conv},
        "capytaine_vs_own_haskind": {"committed": summary(own_old, DAMPINGS), "lidded": summary(own_new, DAMPINGS)},
        "model_nrmse": {name: summary(n, TARGETS) for name, n in nrmse.items()},
    }
    OUT.write_text(json.dumps(result, indent=1) + "\n")
    print(f"{rows.size} test designs, {omega[top].tolist()} rad/s re-solved with a lid in {seconds:.0f} s")
    print(f"without a lid the committed values are reproduced to {reproduced:.1e} of each coefficient's peak")
    for label, c in conv.items():
        b33, hk = (np.round(np.array(c[key]) / 1e3, 1) for key in ("B33_N_s_per_m", "haskind_B33_N_s_per_m"))
        print(f"sample 202, {label}: B33 {b33} kN s/m, Haskind {hk}")
    for name in ("committed", "lidded"):
        o = result["capytaine_vs_own_haskind"][name]["B33"]
        m = result["model_nrmse"][name]
        worst = max(TARGETS[:8], key=lambda t: m[t]["worst"])
        print(
            f"{name}: Capytaine's B33 against its own Haskind damping worst {100 * o['worst']:.2f} % "
            f"({o['worst_sample']}), {o['designs_above_5pct']} above 5 %; model worst A/B {worst} "
            f"{100 * m[worst]['worst']:.2f} % ({m[worst]['worst_sample']}), B33 median "
            f"{100 * m['B33']['median']:.2f} %, {m['B33']['designs_above_5pct']} above 5 %"
        )
    print(f"written {OUT.relative_to(ROOT)}")


if __name__ == "__main__":
    main()
