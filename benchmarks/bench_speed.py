"""Whole-process speed and memory of the user commands, side by side with RAFT 2.0.4 at its stock settings.

Run ``.venv/bin/python benchmarks/bench_speed.py --raft-python PATH [--repeats 3]`` (PATH: the python
of a virtualenv with ``openraft==2.0.4 pyyaml``; without it the RAFT column is left out). Each
timing is a fresh process as the user starts it, from launch to exit, with its peak resident
memory (``os.wait4``); the commands alternate within each repeat so that a changing background
load hits all alike, and medians are reported. Every process runs in the caller's environment, as
a user starts it (numpy's BLAS then uses both cores of this machine for matrix products). The
package's bytecode is compiled first (``compileall``), as a user's first command leaves it: this
machine's environment sets ``PYTHONDONTWRITEBYTECODE``, with which every process of an editable
install would otherwise compile fowt_mdao's sources again.

- ``run``: ``fowt-mdao run cases/verification.yaml`` on the OC3 reference (12 cases, C1, BEM cached);
- ``run --save-timeseries``: the same with the 1 h records as CSV (``make demo``'s command);
- ``evaluate C2``: ``fowt-mdao evaluate inputs/oc3_9radii.yaml --model C2`` (13 conditions);
- ``evaluate C1, new hull``: the same hull with C1 and an empty BEM cache (Capytaine runs);
- RAFT: ``benchmarks/raft_process.py``, the 12 cases at RAFT's default 0.005 Hz step.

The model time beside each (``timing_s.total`` of the result file) is what the command spends after
loading its inputs. Results are printed and written to ``benchmarks/results_speed.json``;
``--render`` prints the README's speed table from them (``tests/test_readme_numbers.py`` checks the
README against it). Not a test.
"""

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
TARGETS_S = {"run": 6.0, "evaluate_c2": 5.0, "evaluate_c1_new_hull": 25.0}  # the README speed table's targets


def timed(cmd: list[str], env: dict | None = None) -> dict:
    """Wall time [s] and peak resident memory [MB] of one process, from launch to exit."""
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    out = proc.stdout.read()
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - t0
    proc.returncode = os.waitstatus_to_exitcode(status)
    if proc.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} exited with {proc.returncode}")
    return {"wall_s": wall, "max_rss_mb": usage.ru_maxrss / 1024.0, "stdout": out}


def ours(args: list[str], out: Path, cache: Path) -> dict:
    """One fowt-mdao command in a fresh process; adds the model time of its result file."""
    cmd = [str(Path(sys.executable).parent / "fowt-mdao"), "--cache-dir", str(cache), *args, "--out", str(out)]
    res = timed(cmd)
    result = json.loads(next(out.glob("*.json")).read_text())
    res["model_s"] = result["timing_s"]["total"]
    del res["stdout"]
    return res


def median(runs: list[dict], key: str) -> float:
    """Median of one measurement over the repeats."""
    return statistics.median(r[key] for r in runs)


LABELS = {
    "run": "`fowt-mdao run cases/verification.yaml`: 12 cases, C1, BEM cached",
    "run_timeseries": "the same with `--save-timeseries` (`make demo`): 12 × 5 MB of CSV",
    "evaluate_c2": "`fowt-mdao evaluate inputs/oc3_9radii.yaml --model C2`: 13 conditions",
    "evaluate_c1_new_hull": "`evaluate inputs/oc3_9radii.yaml --model C1` on a new hull (Capytaine runs)",
    "raft": "RAFT 2.0.4, the 12 cases at its stock 0.005 Hz step (`benchmarks/raft_process.py`)",
}


def render(result: dict) -> str:
    """The README's speed table from a results file."""
    rows = [
        "| command | whole process | model time | peak memory | target (whole process) |",
        "|---|---|---|---|---|",
    ]
    for name, e in result["commands"].items():
        model = e.get("model_s", e.get("analyze_cases_s"))
        target = f"≤ {e['target_s']:g} s" if "target_s" in e else "—"
        rows.append(f"| {LABELS[name]} | {e['wall_s']:.2f} s | {model:.2f} s | {e['max_rss_mb']:.0f} MB | {target} |")
    if "run_over_raft" in result:
        rows.append(f"| `run` / RAFT, whole process | {result['run_over_raft']:.2f} | | | ≤ 0.5 |")
    return "\n".join(rows)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--raft-python", default=None, help="python of a venv with openraft==2.0.4 pyyaml")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--c1-repeats", type=int, default=2, help="repeats of the C1 new-hull evaluation")
    parser.add_argument("--out", default=str(ROOT / "benchmarks" / "results_speed.json"))
    parser.add_argument("--render", action="store_true", help="print the README table of the saved results")
    a = parser.parse_args()
    if a.render:
        print(render(json.loads(Path(a.out).read_text())))
        return
    run = ["run", "cases/verification.yaml", "--design", "inputs/oc3_reference.yaml"]
    commands = {
        "run": run,
        "run_timeseries": [*run, "--save-timeseries"],
        "evaluate_c2": ["evaluate", "inputs/oc3_9radii.yaml", "--model", "C2"],
        "evaluate_c1_new_hull": ["evaluate", "inputs/oc3_9radii.yaml", "--model", "C1"],
    }
    runs: dict[str, list[dict]] = {k: [] for k in [*commands, "raft"]}
    subprocess.run([sys.executable, "-m", "compileall", "-q", str(ROOT / "fowt_mdao")], check=True)
    with tempfile.TemporaryDirectory() as tmp:
        warm = Path(tmp) / "cache"
        ours(commands["run"], Path(tmp) / "prime", warm)  # fills the cache of the reference hull
        for i in range(a.repeats):
            for name, args in commands.items():
                if name == "evaluate_c1_new_hull" and i >= a.c1_repeats:
                    continue
                cache = Path(tmp) / f"empty{i}" if name == "evaluate_c1_new_hull" else warm
                runs[name].append(ours(args, Path(tmp) / f"{name}{i}", cache))
                print(f"  {name} #{i + 1}: {runs[name][-1]['wall_s']:.2f} s", flush=True)
            if a.raft_python:
                r = timed([a.raft_python, str(ROOT / "benchmarks" / "raft_process.py")])
                r["analyze_cases_s"] = float(r.pop("stdout").strip().splitlines()[-1])
                runs["raft"].append(r)
                print(f"  raft #{i + 1}: {r['wall_s']:.2f} s", flush=True)
    result = {
        "machine": platform.processor() or platform.machine(),
        "cpus": os.cpu_count(),
        "python": platform.python_version(),
        "repeats": a.repeats,
        "commands": {},
    }
    for name, rs in runs.items():
        if not rs:
            continue
        entry = {"wall_s": median(rs, "wall_s"), "max_rss_mb": median(rs, "max_rss_mb"), "runs": rs}
        model_key = "analyze_cases_s" if name == "raft" else "model_s"
        entry[model_key] = median(rs, model_key)
        if name in TARGETS_S:
            entry["target_s"] = TARGETS_S[name]
        result["commands"][name] = entry
    if runs["raft"]:
        result["run_over_raft"] = result["commands"]["run"]["wall_s"] / result["commands"]["raft"]["wall_s"]
    Path(a.out).write_text(json.dumps(result, indent=2) + "\n")
    for name, e in result["commands"].items():
        model = e.get("model_s", e.get("analyze_cases_s"))
        print(f"{name:22s} {e['wall_s']:7.2f} s whole process (model {model:.2f} s), peak {e['max_rss_mb']:.0f} MB")
    if "run_over_raft" in result:
        print(f"run / RAFT: {result['run_over_raft']:.2f}")


if __name__ == "__main__":
    main()
