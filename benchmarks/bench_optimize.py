"""Benchmark of the Sec. 5 mooring-cost optimisation on one core: C1 and C2 wall times (targets 10 / 2 min).

Run ``.venv/bin/python benchmarks/bench_optimize.py``: it runs ``fowt-mdao optimize`` for both
models (results in ``results/optimization/{C1,C2}``) and writes ``benchmarks/results_optimize.json``.
Each model runs twice: with OpenMDAO's exact totals (every component on the path declares its
partials) and, for comparison, with forward finite-difference totals (``C1-fd``, ``C2-fd``). The BEM cache is warm
after the first run (the hull does not change during the optimisation). Not a test.
"""

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"  # one core, set before numpy loads

import json  # noqa: E402
import platform  # noqa: E402
from pathlib import Path  # noqa: E402
from unittest import mock  # noqa: E402

from fowt_mdao.optimize import problem  # noqa: E402
from fowt_mdao.optimize.run import optimize  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / "cases" / "mooring_optimization.yaml"
TARGET_S = {"C1": 600.0, "C1-fd": 600.0, "C2": 120.0, "C2-fd": 120.0}


def main() -> None:
    rows = {}
    for label in ("C2", "C2-fd", "C1", "C1-fd"):
        model = label.split("-")[0]
        exact = (lambda *_: False) if label.endswith("-fd") else problem.exact_totals
        with mock.patch.object(problem, "exact_totals", exact):
            r = optimize(str(CONFIG), str(ROOT / "results" / "optimization" / label), model=model, echo=lambda _: None)
        rows[label] = {
            "totals": "exact" if problem.exact_totals(r_design(), model) and not label.endswith("-fd") else "fd",
            "wall_time_s": r["wall_time_s"],
            "total_time_s": r["total_time_s"],
            "target_s": TARGET_S[label],
            "iterations": r["iterations"],
            "model_evaluations": r["model_evaluations"],
            "failed_evaluations": r["failed_evaluations"],
            "success": r["success"],
            "message": r["message"],
            "cost_usd": {"initial": r["initial"]["cost_usd"], "final": r["final"]["cost_usd"]},
            "driver": r["driver"],
        }
        print(f"{label}: {r['wall_time_s']:.1f} s ({r['iterations']} iterations, {r['model_evaluations']} evaluations)")
    out = {"machine": platform.machine(), "python": platform.python_version(), "threads": 1, "runs": rows}
    (ROOT / "benchmarks" / "results_optimize.json").write_text(json.dumps(out, indent=2) + "\n")


def render(result: dict) -> str:
    """The README's table of the optimisation runs from ``results_optimize.json``."""
    labels = {"exact": "OpenMDAO totals (declared partials)", "fd": "finite-difference totals"}
    rows = [
        "| run | totals | wall time (one core) | IPOPT iterations | model evaluations | failed "
        "| cost initial → final | IPOPT status |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for label, r in result["runs"].items():
        cost = r["cost_usd"]
        rows.append(
            f"| {label} | {labels[r['totals']]} | {r['wall_time_s']:.0f} s | {r['iterations']} | "
            f"{r['model_evaluations']} | {r['failed_evaluations']} | ${cost['initial']:,.0f} → ${cost['final']:,.0f} | "
            f"{'solved' if r['success'] else 'stopped'}: {r['message'].split('(')[0].strip().rstrip('.,')} |"
        )
    return "\n".join(rows)


def r_design():
    """The optimisation's design (for the totals label)."""
    from fowt_mdao.config.optimization import load_optimization

    return load_optimization(str(CONFIG))[1]


if __name__ == "__main__":
    import sys

    if "--render" in sys.argv:
        print(render(json.loads((ROOT / "benchmarks" / "results_optimize.json").read_text())))
    else:
        main()
