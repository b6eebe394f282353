"""Capytaine at the dataset's top frequencies: panels per wavelength and waterline refinement, with a lid.

The BEM dataset sizes its panels from the highest frequency, four panels per wavelength (9.9 m at
2.5 rad/s), capped at 2.5 m. This solves four test designs of the shipped surrogate (558, 202,
1628, 1082: 9 m waterlines, where Capytaine's B33 and the Haskind damping of its own excitation
disagree most) at 2.0 and 2.5 rad/s alone, with 4, 8 and 12 panels per wavelength of that
frequency and the hull's top panel halved 3, 4 or 5 times towards the waterline, all with the
interior lid. Each solution's own Haskind consistency, |B - c|X|^2| per damping coefficient over
the coefficient's peak over the dataset's 113 frequencies (from ``datasets/bem``), tells how far
the mesh is from a solution of the same problem, and the spread over the rules how far from
convergence. Writes ``benchmarks/results_bem_top_frequency.json``; ``--render`` prints the README
table. Run ``OMP_NUM_THREADS=1 .venv/bin/python benchmarks/bem_top_frequency.py`` (about 10 min on
one core). Not a test.
"""

import json
import os
import time
from pathlib import Path

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402

from fowt_mdao.adapters.capytaine_bem import solve_bem, wavelength  # noqa: E402
from fowt_mdao.config.loader import load_bem_dataset_config  # noqa: E402
from fowt_mdao.physics.haskind import haskind_damping, haskind_factor  # noqa: E402
from fowt_mdao.physics.spar_geometry import make_profile  # noqa: E402
from fowt_mdao.surrogates.bem_dataset import DAMPINGS, TARGETS, load_dataset  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results_bem_top_frequency.json"
SAMPLES = (558, 202, 1628, 1082)
OMEGA = (2.0, 2.5)
PANELS_PER_WAVELENGTH = (4, 8, 12)
REFINEMENTS = (3, 4, 5)
SHOWN = ("B11", "B33", "B55")


def main() -> None:
    cfg = load_bem_dataset_config(ROOT / "datasets" / "bem_dataset.yaml")
    depth, rho, g = cfg.water_depth_m, cfg.rho_water_kg_m3, cfg.gravity_m_s2
    data = load_dataset(ROOT / "datasets" / "bem")
    ids = list(data["sample_id"])
    rows = []
    for sample in SAMPLES:
        i = ids.index(sample)
        draft, radii = float(data["draft"][i]), data["radii"][i]
        peaks = {name: float(np.abs(data["targets"][i][:, TARGETS.index(name)]).max()) for name in DAMPINGS}
        for w in OMEGA:
            om = np.array([w])
            factor = haskind_factor(om, depth, rho, g)
            for per in PANELS_PER_WAVELENGTH:
                panel = min(cfg.max_panel_size_m, wavelength(w, depth, g) / per)
                for refinement in REFINEMENTS:
                    start = time.perf_counter()
                    h = solve_bem(make_profile(radii, draft), om, depth, rho, g, panel, cfg.n_azimuth, refinement, True)
                    seconds = time.perf_counter() - start
                    haskind = haskind_damping(factor, h.excitation)[0]
                    row = {"sample_id": sample, "omega_rad_s": w, "panels_per_wavelength": per, "panel_m": panel}
                    row |= {"waterline_refinement": refinement, "solve_s": seconds}
                    for name, (r, c) in DAMPINGS.items():
                        row[name] = {
                            "value": float(h.damping[0, r, c]),
                            "haskind": float(haskind[r, c]),
                            "over_peak": float(h.damping[0, r, c] / peaks[name]),
                            "gap_over_peak": float(abs(h.damping[0, r, c] - haskind[r, c]) / peaks[name]),
                        }
                    rows.append(row)
                    print(
                        f"sample {sample} at {w} rad/s, {per} panels per wavelength ({panel:.2f} m), refinement "
                        f"{refinement}: B33 {row['B33']['value']:.0f} (Haskind {row['B33']['haskind']:.0f}), "
                        f"{seconds:.1f} s",
                        flush=True,
                    )
    RESULTS.write_text(json.dumps({"rows": rows}, indent=1) + "\n")
    print(render(json.loads(RESULTS.read_text())))


def render(out: dict) -> str:
    """The README table: per frequency and rule, each damping's worst Haskind gap over the designs."""
    rows = out["rows"]
    lines = [
        "| rad/s | panels per wavelength | refinement | " + " | ".join(f"{n} gap" for n in SHOWN) + " | solve |",
        "|---|---|---|" + "---|" * len(SHOWN) + "---|",
    ]
    for w in OMEGA:
        for per in PANELS_PER_WAVELENGTH:
            for refinement in REFINEMENTS:
                rule = [
                    r for r in rows
                    if (r["omega_rad_s"], r["panels_per_wavelength"], r["waterline_refinement"]) == (w, per, refinement)
                ]  # fmt: skip
                gaps = [f"{100 * max(r[n]['gap_over_peak'] for r in rule):.1f} %" for n in SHOWN]
                seconds = np.mean([r["solve_s"] for r in rule])
                lines.append(
                    f"| {w} | {per} ({rule[0]['panel_m']:.2f} m) | {refinement} | " + " | ".join(gaps)
                    + f" | {seconds:.1f} s |"
                )  # fmt: skip
    return "\n".join(lines)


if __name__ == "__main__":
    from results_cli import run_or_render  # benchmarks/results_cli.py, beside this script

    run_or_render(__doc__, RESULTS, render, main)
