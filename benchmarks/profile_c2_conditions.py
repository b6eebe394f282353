"""Model time per C2 condition and per component: where the 13-condition evaluation spends its time.

Runs ``evaluate`` of ``inputs/oc3_9radii.yaml`` with C2 three times in one process (numpy's
threads as a user's ``evaluate`` has them) and times every component's ``compute`` and
``compute_partials`` in the last run, when imports, caches and set-up are warm. Writes
``benchmarks/results_c2_profile.json`` (milliseconds per condition, by component class). Run
``.venv/bin/python benchmarks/profile_c2_conditions.py`` (about 30 s). Not a test.
"""

import collections
import json
import tempfile
import time
from pathlib import Path

from openmdao.core.explicitcomponent import ExplicitComponent

from fowt_mdao.workflows.evaluate import evaluate

ROOT = Path(__file__).resolve().parents[1]
DESIGN, DLC = ROOT / "inputs" / "oc3_9radii.yaml", ROOT / "cases" / "design_load_cases.yaml"
RESULTS = ROOT / "benchmarks" / "results_c2_profile.json"
_SPENT: collections.Counter = collections.Counter()


def _timed(method: str):
    original = getattr(ExplicitComponent, method)
    suffix = "" if method == "_compute_wrapper" else " (partials)"

    def wrapper(self, *args, **kwargs):
        start = time.perf_counter()
        try:
            return original(self, *args, **kwargs)
        finally:
            _SPENT[type(self).__name__ + suffix] += time.perf_counter() - start

    setattr(ExplicitComponent, method, wrapper)


def main() -> None:
    for method in ("_compute_wrapper", "_compute_partials_wrapper"):
        _timed(method)
    out = tempfile.mkdtemp()
    for _ in range(3):
        _SPENT.clear()
        start = time.perf_counter()
        result = evaluate(str(DESIGN), str(DLC), out, model="C2", echo=lambda _: None)
        wall = time.perf_counter() - start
    n = len(result["timing_s"]["per_case"])
    per = {name: 1e3 * t / n for name, t in _SPENT.most_common()}
    report = {
        "conditions": n,
        "evaluate_s": wall,
        "model_time_s": result["timing_s"]["total"],
        "model_ms_per_condition": 1e3 * result["timing_s"]["total"] / n,
        "per_case_ms": {cid: 1e3 * t for cid, t in result["timing_s"]["per_case"].items()},
        "components_ms_per_condition": per,
        "outside_components_ms_per_condition": 1e3 * result["timing_s"]["total"] / n - sum(per.values()),
    }
    RESULTS.write_text(json.dumps(report, indent=2) + "\n")
    first, *others = report["per_case_ms"].values()
    print(
        f"{report['model_ms_per_condition']:.0f} ms model time per condition (warm); the first condition "
        f"{first:.0f} ms with the problem's set-up, the others {min(others):.0f}-{max(others):.0f} ms; by component:"
    )
    for name, ms in per.items():
        print(f"  {name:38s} {ms:6.1f} ms")


if __name__ == "__main__":
    main()
