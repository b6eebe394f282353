"""Capytaine's coefficients on dataset spars by mesh rule, against a fine irregular-frequency-free mesh.

The BEM dataset's mesh (2.5 m panels, uniform up the side, no lid) is compared with the same
panels refined towards the waterline (``waterline_refinement: 4``), with that refinement and an
interior lid (``lid: true``), with three halvings, the lid and eight panels per wavelength
(``min_panels_per_wavelength: 8``, the rule of ``datasets/bem_dataset_refined.yaml``) and with a
fine mesh without a lid, all against a fine reference
(1.2 m panels, ``waterline_refinement: 5``, lid) on six dataset spars: the three test designs of
the shipped BEM surrogate with the worst B33 (202, 567, 1628), two others of its test designs (2,
12) and training design 22, at eight frequencies from 0.3 to 2.5 rad/s in the dataset's 320 m
water. Each coefficient's error is over its peak |value| across the eight frequencies, as the
dataset's NRMSE. Writes ``benchmarks/results_bem_mesh_rule.json``; ``--render`` prints the
README table. Run ``OMP_NUM_THREADS=1 .venv/bin/python benchmarks/bem_mesh_rule.py`` (about
10 min on one core). Not a test.
"""

import json
import os
import time
from pathlib import Path

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import numpy as np  # noqa: E402

from fowt_mdao.adapters.capytaine_bem import panel_size_for, solve_bem  # noqa: E402
from fowt_mdao.config.loader import load_bem_dataset_config  # noqa: E402
from fowt_mdao.physics.spar_geometry import make_profile  # noqa: E402
from fowt_mdao.surrogates.bem_dataset import load_dataset  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results_bem_mesh_rule.json"
SAMPLES = (202, 567, 1628, 2, 12, 22)
OMEGA = np.array([0.3, 0.6, 0.9, 1.1, 1.24, 1.5, 2.0, 2.5])
#: mesh rules: largest panel [m], waterline refinement, lid, least panels per wavelength
RULES = {
    "dataset (uniform, no lid)": (2.5, 0, False, 4),
    "waterline refinement 4": (2.5, 4, False, 4),
    "waterline refinement 4 + lid": (2.5, 4, True, 4),
    "waterline refinement 3 + lid, 8 panels per wavelength": (2.5, 3, True, 8),
    "fine, no lid (1.2 m, refinement 5)": (1.2, 5, False, 4),
}
REFERENCE = (1.2, 5, True, 4)
COEFFICIENTS = {
    "A11": lambda h: h.added_mass[:, 0, 0],
    "A33": lambda h: h.added_mass[:, 1, 1],
    "A55": lambda h: h.added_mass[:, 2, 2],
    "B11": lambda h: h.damping[:, 0, 0],
    "B33": lambda h: h.damping[:, 1, 1],
    "B55": lambda h: h.damping[:, 2, 2],
    "X1": lambda h: h.excitation[:, 0],
    "X3": lambda h: h.excitation[:, 1],
    "X5": lambda h: h.excitation[:, 2],
}


def _solve(cfg, draft: float, radii: np.ndarray, rule: tuple[float, int, bool, int]):
    max_panel, refinement, lid, per_wavelength = rule
    panel = panel_size_for(float(OMEGA.max()), cfg.water_depth_m, cfg.gravity_m_s2, max_panel)
    start = time.perf_counter()
    h = solve_bem(
        make_profile(radii, draft), OMEGA, cfg.water_depth_m, cfg.rho_water_kg_m3, cfg.gravity_m_s2, panel,
        cfg.n_azimuth, refinement, lid, per_wavelength,
    )  # fmt: skip
    return h, time.perf_counter() - start


def main() -> None:
    cfg = load_bem_dataset_config(ROOT / "datasets" / "bem_dataset.yaml")
    data = load_dataset(ROOT / "datasets" / "bem")
    ids = list(data["sample_id"])
    designs = []
    for sample in SAMPLES:
        i = ids.index(sample)
        draft, radii = float(data["draft"][i]), data["radii"][i]
        ref, ref_s = _solve(cfg, draft, radii, REFERENCE)
        rules = {}
        for name, rule in RULES.items():
            h, seconds = _solve(cfg, draft, radii, rule)
            errors = {}
            for coef, get in COEFFICIENTS.items():
                err = np.abs(get(h) - get(ref)) / np.abs(get(ref)).max()
                errors[coef] = {"worst_pct": float(100 * err.max()), "at_rad_s": float(OMEGA[np.argmax(err)])}
            rules[name] = {"solve_s": seconds, "errors": errors}
            print(f"sample {sample} {name}: worst {max(e['worst_pct'] for e in errors.values()):.1f} %", flush=True)
        designs.append(
            {"sample_id": sample, "waterline_radius_m": float(radii[-1]), "reference_s": ref_s, "rules": rules}
        )
    RESULTS.write_text(json.dumps({"omega_rad_s": OMEGA.tolist(), "designs": designs}, indent=1) + "\n")
    print(render(json.loads(RESULTS.read_text())))


def render(out: dict) -> str:
    """The README table: per mesh rule, the worst error of each coefficient over the six spars."""
    names = list(COEFFICIENTS)
    lines = ["| mesh rule | " + " | ".join(names) + " | solve time |", "|---" * (len(names) + 2) + "|"]
    for rule in RULES:
        worst = [max(d["rules"][rule]["errors"][c]["worst_pct"] for d in out["designs"]) for c in names]
        seconds = sum(d["rules"][rule]["solve_s"] for d in out["designs"])
        ref = sum(d["reference_s"] for d in out["designs"])
        lines.append(f"| {rule} | " + " | ".join(f"{w:.1f} %" for w in worst) + f" | {seconds / ref:.2f} x fine |")
    return "\n".join(lines)


if __name__ == "__main__":
    from results_cli import run_or_render  # benchmarks/results_cli.py, beside this script

    run_or_render(__doc__, RESULTS, render, main)
