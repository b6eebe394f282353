"""Soak test of the Python API: consecutive ``evaluate`` runs in one process keep memory and file handles flat.

Runs ``fowt_mdao.workflows.evaluate.evaluate`` on the reference design and the 13 design load cases N times
(default 200) in this process, with the BEM cached after the first run, and records after each run
the resident memory (``/proc/self/status`` VmRSS) and the number of open file descriptors. Writes
``benchmarks/results_soak.json``: the growth of memory after the first ten runs (target < 5 %)
and of the descriptors (target 0). Run ``.venv/bin/python benchmarks/soak_evaluate.py [--runs N]``
(about 6 s a run on one core). Not a test.
"""

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"  # one core, set before numpy loads

import argparse  # noqa: E402
import json  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

from fowt_mdao.workflows.evaluate import evaluate  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def rss_mb() -> float:
    """Resident set size of this process [MB]."""
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024.0
    raise RuntimeError("no VmRSS in /proc/self/status")


def open_descriptors() -> int:
    """Open file descriptors of this process."""
    return len(os.listdir("/proc/self/fd"))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=200)
    parser.add_argument("--out", default=str(ROOT / "benchmarks" / "results_soak.json"))
    args = parser.parse_args()
    rss, fds, seconds = [], [], []
    with tempfile.TemporaryDirectory() as cache, tempfile.TemporaryDirectory() as out:
        for k in range(args.runs):
            t0 = time.perf_counter()
            evaluate(
                str(ROOT / "inputs" / "oc3_reference.yaml"),
                str(ROOT / "cases" / "design_load_cases.yaml"),
                out,
                cache_dir=cache,
                echo=lambda _: None,
            )
            seconds.append(time.perf_counter() - t0)
            rss.append(rss_mb())
            fds.append(open_descriptors())
            print(f"run {k + 1}/{args.runs}: {seconds[-1]:.2f} s, RSS {rss[-1]:.0f} MB, {fds[-1]} open descriptors")
    base = rss[min(9, len(rss) - 1)]
    result = {
        "runs": args.runs,
        "rss_mb": rss,
        "open_descriptors": fds,
        "seconds": seconds,
        "rss_growth_after_ten": rss[-1] / base - 1.0,
        "peak_rss_mb": max(rss),
        "descriptor_growth_after_ten": fds[-1] - fds[min(9, len(fds) - 1)],
    }
    Path(args.out).write_text(json.dumps(result, indent=1) + "\n")
    print(
        f"RSS {rss[min(9, len(rss) - 1)]:.0f} MB after ten runs -> {rss[-1]:.0f} MB after {args.runs} "
        f"({100 * result['rss_growth_after_ten']:+.1f} %); descriptors {result['descriptor_growth_after_ten']:+d}"
    )


if __name__ == "__main__":
    main()
