"""Effect of the Borgman drag linearisation's velocity std: total motion (the default) vs wave-only (Eq. 6).

The paper's Eq. (6) takes the velocity spectrum from the wave RAOs and the sea spectrum alone; the
default here also counts the wind-driven (low-frequency) motion, which the drag on the hull feels as
well. This runs the 12 verification cases both ways on the reference design (C1, BEM cached) and
writes ``benchmarks/results_borgman_velocity.json`` and a markdown table of the relative changes.

Run: ``.venv/bin/python benchmarks/borgman_velocity.py``. Not a test.
"""

import json
from pathlib import Path

from fowt_mdao.config import load_cases, load_design
from fowt_mdao.model import build_problem
from fowt_mdao.options import case_group_name
from fowt_mdao.workflows import run_model_named

ROOT = Path(__file__).resolve().parents[1]
KEYS = {
    "surge_m": ("surge_ts", 1.0),
    "pitch_deg": ("pitch_ts", 57.29577951308232),
    "nacelle_acc_ms2": ("nacelle_acc_ts", 1.0),
    "fairlead_tension_kN": ("fairlead_tension_ts", 1e-3),
    "tower_base_my_MNm": ("tower_base_my_ts", 1e-6),
}


def run(mode: str) -> dict:
    """Std of each quantity per case with ``analysis.borgman_velocity = mode``."""
    design, cases = load_design(ROOT / "inputs/oc3_reference.yaml"), load_cases(ROOT / "cases/verification.yaml")
    cases = cases.model_copy(update={"analysis": cases.analysis.model_copy(update={"borgman_velocity": mode})})
    prob = build_problem(design, cases)
    run_model_named(prob)
    out = {}
    for cid in cases.cases:
        base = f"cases.{case_group_name(cid)}."
        out[cid] = {k: float(prob.get_val(base + n).std() * f) for k, (n, f) in KEYS.items()}
        out[cid]["b_visc_11_kN_s_m"] = float(prob.get_val(base + "b_visc_11")[0] / 1e3)
    return out


def main() -> None:
    res = {mode: run(mode) for mode in ("total", "wave")}
    rows = [
        "| case | " + " | ".join(f"{k} std" for k in KEYS) + " | B_v,11 total / wave [kN s/m] |",
        "|---|" + "---|" * (len(KEYS) + 1),
    ]
    for cid, tot in res["total"].items():
        wav = res["wave"][cid]
        cells = [f"{100 * (wav[k] / tot[k] - 1):+.1f} %" if tot[k] > 0 else "-" for k in KEYS]
        rows.append(
            f"| {cid} | " + " | ".join(cells) + f" | {tot['b_visc_11_kN_s_m']:.1f} / {wav['b_visc_11_kN_s_m']:.1f} |"
        )
    table = "\n".join(rows)
    path = ROOT / "benchmarks" / "results_borgman_velocity.json"
    path.write_text(json.dumps({"std": res, "table_wave_vs_total": table}, indent=1) + "\n")
    print("change of each std, wave-only velocity (paper Eq. 6) against the total motion's (default):\n" + table)


if __name__ == "__main__":
    main()
