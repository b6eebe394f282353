"""Benchmark of the spar and mooring co-design on one core: the C2 run of ``cases/codesign.yaml`` (target 15 min).

Run ``.venv/bin/python benchmarks/bench_codesign.py``: it runs ``fowt-mdao optimize
cases/codesign.yaml`` with C2 (results in ``results/codesign/C2``) and writes
``benchmarks/results_codesign.json``: the whole process's time, IPOPT's iterations and status,
the cost of each part and every limit state's utilisation at the initial design and the optimum.
``--model C1`` runs C1 instead (Capytaine on every hull change; ``results_codesign_C1.json``).
``--max-iter N`` caps IPOPT's iterations below
the file's (recorded in the JSON); ``--render`` prints the README's table from the JSON. Not a test.
"""

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"  # one core, set before numpy loads

import json  # noqa: E402
import platform  # noqa: E402
import sys  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / "cases" / "codesign.yaml"
RESULTS = {"C2": ROOT / "benchmarks" / "results_codesign.json", "C1": ROOT / "benchmarks" / "results_codesign_C1.json"}
TARGET_S = 900.0
_LABELS = {
    "fatigue_tower_base_utilisation": "tower-base fatigue, DFF x D / limit",
    "fatigue_fairlead_utilisation": "fairlead fatigue, DFF x D / limit",
    "tension_utilisation": "largest tension x gamma / MBL",
    "offset_utilisation": "largest offset / (10 % of the depth)",
    "acc_utilisation": "largest nacelle acceleration / limit",
    "pitch_utilisation": "largest pitch / limit",
    "heave_period_utilisation": "period limit / heave natural period",
    "pitch_period_utilisation": "period limit / pitch natural period",
}


def main(model: str = "C2", max_iter: int | None = None) -> None:
    import tempfile

    import yaml

    from fowt_mdao.optimize.codesign_run import optimize_codesign

    config = CONFIG
    if max_iter is not None:
        doc = yaml.safe_load(CONFIG.read_text())
        doc["driver"]["max_iter"] = max_iter
        for key in ("design", "cases"):
            doc[key] = str((CONFIG.parent / doc[key]).resolve())
        config = Path(tempfile.mkdtemp()) / CONFIG.name
        config.write_text(yaml.safe_dump(doc, sort_keys=False))
    start = time.perf_counter()
    r = optimize_codesign(str(config), str(ROOT / "results" / "codesign" / model), model=model, echo=print)
    whole = time.perf_counter() - start
    keep = ("design_variables", "line_length_m", "mass", "cost_usd", "lifetime_damage", "constraints")
    out = {
        "machine": platform.machine(),
        "python": platform.python_version(),
        "threads": 1,
        "model": model,
        "target_s": TARGET_S,
        "process_time_s": whole,
        "driver_time_s": r["wall_time_s"],
        "iterations": r["iterations"],
        "model_evaluations": r["model_evaluations"],
        "failed_evaluations": r["failed_evaluations"],
        "success": r["success"],
        "message": r["message"],
        "driver": r["driver"],
        "max_iter": r["driver_settings"]["max_iter"],
        "cases": r["cases"],
        "initial": {k: r["initial"][k] for k in keep},
        "final": {k: r["final"][k] for k in keep},
    }
    RESULTS[model].write_text(json.dumps(out, indent=2) + "\n")
    print(f"{model}: {whole:.0f} s whole process, {r['iterations']} iterations, {r['model_evaluations']} evaluations")


def render(result: dict) -> str:
    """The README's co-design table from ``results_codesign.json``."""
    a, b = result["initial"], result["final"]
    rows = ["| | initial (reference) | optimum |", "|---|---|---|"]
    rows.append(f"| draft | {a['design_variables']['draft_m']:.2f} m | {b['design_variables']['draft_m']:.2f} m |")
    radii = lambda p: " ".join(f"{r:.2f}" for r in p["design_variables"]["radii_m"])  # noqa: E731
    rows.append(f"| radii, keel to waterline [m] | {radii(a)} | {radii(b)} |")
    for key, label, fmt in (
        ("chain_diameter_m", "chain diameter", lambda v: f"{v * 1e3:.1f} mm"),
        ("alpha_moor", "alpha_moor", lambda v: f"{v:.3f}"),
        ("anchor_radius_m", "anchor radius", lambda v: f"{v:.1f} m"),
        ("fairlead_depth_ratio", "fairlead depth / draft", lambda v: f"{v:.3f}"),
    ):
        rows.append(f"| {label} | {fmt(a['design_variables'][key])} | {fmt(b['design_variables'][key])} |")
    for key, label in (("hull_steel", "hull steel"), ("ballast", "ballast"), ("mooring_lines", "three lines")):
        rows.append(f"| cost: {label} | ${a['cost_usd'][key]:,.0f} | ${b['cost_usd'][key]:,.0f} |")
    rows.append(f"| **cost: total** | **${a['cost_usd']['total']:,.0f}** | **${b['cost_usd']['total']:,.0f}** |")
    for key, label in _LABELS.items():
        if key not in a["constraints"]:
            continue  # no period limit set
        ca, cb = a["constraints"][key], b["constraints"][key]
        where = lambda c: f" ({c['case']})" if "case" in c else ""  # noqa: E731
        rows.append(f"| {label} | {ca['value']:.3f}{where(ca)} | {cb['value']:.3f}{where(cb)} |")
    gm_a, gm_b = a["constraints"]["metacentric_height_m"], b["constraints"]["metacentric_height_m"]
    rows.append(f"| system GM (>= {gm_a['limit']:g} m) | {gm_a['value']:.2f} m | {gm_b['value']:.2f} m |")
    status = "solved" if result["success"] else "stopped"
    rows.append(
        f"| IPOPT | | {status}: {result['message'].split('(')[0].strip().rstrip('.,')}; {result['iterations']} "
        f"iterations{f' (cap {result[cap]})' if (cap := 'max_iter') in result else ''}, "
        f"{result['model_evaluations']} evaluations ({result['failed_evaluations']} failed) |"
    )
    rows.append(f"| whole process, one core | | {result['process_time_s'] / 60:.1f} min |")
    return "\n".join(rows)


if __name__ == "__main__":
    chosen = sys.argv[sys.argv.index("--model") + 1] if "--model" in sys.argv else "C2"
    if "--render" in sys.argv:
        print(render(json.loads(RESULTS[chosen].read_text())))
    else:
        cap = sys.argv[sys.argv.index("--max-iter") + 1] if "--max-iter" in sys.argv else None
        main(chosen, max_iter=None if cap is None else int(cap))
