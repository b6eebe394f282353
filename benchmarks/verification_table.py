"""The README's C1 table of the 12 verification cases, generated from the committed golden summary.

``tests/regression/golden_summary.json`` holds the case statistics of ``make demo``'s summary.json
(``fowt-mdao run cases/verification.yaml --design inputs/oc3_reference.yaml``); a regression test
holds the model to it (relative 1e-6) and checks that the README table is this script's output.

- ``.venv/bin/python benchmarks/verification_table.py``: rewrite the README table from the golden file.
- ``... --update-golden results/verification/summary.json``: first replace the golden file's cases
  with a new run's (after a deliberate change of the model or the reference inputs).
"""

import argparse
import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
GOLDEN = ROOT / "tests" / "regression" / "golden_summary.json"
README = ROOT / "README.md"
START, END = "<!-- verification-table:start -->", "<!-- verification-table:end -->"


def _num(x: float | None) -> str:
    return "–" if x is None else f"{x:g}"


def render(summary: dict) -> str:
    """Markdown table: mean / std per quantity and case, the most loaded line named."""
    head = (
        "| case | Hs / Tp / U | surge mean / std [m] | heave mean / std [m] | pitch mean / std [deg] "
        "| nacelle acc. std [m/s²] | fairlead T mean / std [kN] (line) | My mean / std [MN m] "
        "| thrust mean / std [kN] |"
    )
    rows = [head, "|---|---|---|---|---|---|---|---|---|"]
    for cid, c in summary["cases"].items():
        m, s, e = c["mean"], c["std"], c["environment"]
        thrust = f"{m['aero_thrust_kN']:.0f} / {s['aero_thrust_kN']:.1f}" if "aero_thrust_kN" in m else "–"
        rows.append(
            f"| {cid} | {_num(e['hs_m'])} / {_num(e['tp_s'])} / {_num(e['wind_speed_m_s'])} "
            f"| {m['surge_m']:.2f} / {s['surge_m']:.3f} | {m['heave_m']:.2f} / {s['heave_m']:.4f} "
            f"| {m['pitch_deg']:.2f} / {s['pitch_deg']:.3f} | {s['nacelle_acc_ms2']:.3f} "
            f"| {m['fairlead_tension_kN']:.0f} / {s['fairlead_tension_kN']:.1f} ({c['loaded_line']['number']}) "
            f"| {m['tower_base_my_MNm']:.1f} / {s['tower_base_my_MNm']:.2f} | {thrust} |"
        )
    return "\n".join(rows)


def golden_from(summary: dict) -> dict:
    """The parts of a summary.json the regression test holds (no timings, no paths)."""
    return {k: summary[k] for k in ("model", "disciplines", "cases")}


def replace_table(readme: str, table: str) -> str:
    """README text with the block between the markers replaced by ``table``."""
    i, j = readme.index(START) + len(START), readme.index(END)
    return readme[:i] + "\n" + table + "\n" + readme[j:]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--update-golden", metavar="SUMMARY_JSON", help="replace the golden cases with this run's")
    args = parser.parse_args()
    if args.update_golden:
        summary = json.loads(Path(args.update_golden).read_text())
        GOLDEN.write_text(json.dumps(golden_from(summary), indent=1) + "\n")
    table = render(json.loads(GOLDEN.read_text()))
    README.write_text(replace_table(README.read_text(), table))
    print(table)


if __name__ == "__main__":
    main()
