"""Model time per C2 condition and per component: where the 13-condition evaluation spends its time.

Runs ``evaluate`` of ``inputs/oc3_9radii.yaml`` with C2 six times in one process (numpy's threads
as a user's ``evaluate`` has them), drops the first (imports and caches), and times every
component's ``compute`` and ``compute_partials`` in each of the other five. It also counts the
catenary solves of the MooringStatics' MoorPy systems, which do not depend on the machine. Writes
``benchmarks/results_c2_profile.json``: the five runs' model times, and the per-case and
per-component milliseconds of the run with the median model time (this machine's speed moves by a
third between runs). Run ``.venv/bin/python benchmarks/profile_c2_conditions.py`` (about a minute).
Not a test.
"""

import collections
import json
import statistics
import tempfile
import time
from pathlib import Path

from machine import cpu_name  # benchmarks/machine.py, beside this script
from openmdao.core.explicitcomponent import ExplicitComponent

from fowt_mdao.components.mooring_statics import MooringStatics
from fowt_mdao.workflows.evaluate import evaluate

ROOT = Path(__file__).resolve().parents[1]
DESIGN, DLC = ROOT / "inputs" / "oc3_9radii.yaml", ROOT / "cases" / "design_load_cases.yaml"
RESULTS = ROOT / "benchmarks" / "results_c2_profile.json"
RUNS = 5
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


def _counted_solves():
    original = MooringStatics._system  # called once for each MoorPy solve of the statics

    def counted(self, inputs):
        _SPENT["moorpy_solves"] += 1
        return original(self, inputs)

    MooringStatics._system = counted


def _one_run(out: str) -> dict:
    _SPENT.clear()
    start = time.perf_counter()
    result = evaluate(str(DESIGN), str(DLC), out, model="C2", echo=lambda _: None)
    wall = time.perf_counter() - start
    solves = _SPENT.pop("moorpy_solves", 0)
    n = len(result["timing_s"]["per_case"])
    per = {name: 1e3 * t / n for name, t in _SPENT.most_common()}
    return {
        "conditions": n,
        "evaluate_s": wall,
        "model_time_s": result["timing_s"]["total"],
        "model_ms_per_condition": 1e3 * result["timing_s"]["total"] / n,
        "moorpy_solves": solves,
        "per_case_ms": {cid: 1e3 * t for cid, t in result["timing_s"]["per_case"].items()},
        "components_ms_per_condition": per,
        "outside_components_ms_per_condition": 1e3 * result["timing_s"]["total"] / n - sum(per.values()),
    }


def main() -> None:
    for method in ("_compute_wrapper", "_compute_partials_wrapper"):
        _timed(method)
    _counted_solves()
    out = tempfile.mkdtemp()
    _one_run(out)  # imports, caches
    runs = [_one_run(out) for _ in range(RUNS)]
    times = [r["model_ms_per_condition"] for r in runs]
    median = sorted(runs, key=lambda r: r["model_ms_per_condition"])[RUNS // 2]
    report = {"machine": cpu_name(), "runs_model_ms_per_condition": times, **median}
    RESULTS.write_text(json.dumps(report, indent=2) + "\n")
    first, *others = report["per_case_ms"].values()
    print(
        f"{statistics.median(times):.0f} ms model time per condition (median of {RUNS} warm runs, "
        f"{min(times):.0f}-{max(times):.0f} ms); in the median run the first condition {first:.0f} ms with the "
        f"problem's set-up, the others {min(others):.0f}-{max(others):.0f} ms; {report['moorpy_solves']} MoorPy "
        "solves of the statics; by component:"
    )
    for name, ms in report["components_ms_per_condition"].items():
        print(f"  {name:38s} {ms:6.1f} ms")


if __name__ == "__main__":
    main()
