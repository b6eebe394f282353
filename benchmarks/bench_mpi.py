"""Benchmark of ``fowt-mdao run`` (12 cases) or ``evaluate`` (13 conditions): serial against ``mpiexec -n 2``.

Run ``.venv/bin/python benchmarks/bench_mpi.py [--command run|evaluate] [--repeats 3] [--ranks 2]`` (needs
the ``mpi`` extra; BEM cached; ``evaluate`` on ``inputs/oc3_9radii.yaml`` with C2 by default).
Each timed run is the whole command in a fresh process (imports, set-up, run, CSVs and plots);
serial and MPI runs alternate so that a changing background load hits both alike. Every process
reports its own wall time, CPU time, peak memory (``resource.getrusage``) and the time of the
command after its imports (each process pays about 2.5 s of imports, OpenMDAO's 1.9 s the largest,
which no parallel split can share). The MPI summary
is checked against the serial one (largest relative difference). A contention probe then runs
each rank's share of the cases as an independent serial command, alone and side by side: the
CPU-time slowdown side by side is the machine's own, whatever the code does; the model time of the
slower half side by side (``timing_s.total`` of its result file) sets the ceiling that the MPI
run's model time is measured against. Results are printed and written to
``benchmarks/results_mpi_<command>.json``. Not a test.
"""

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"  # one core per process, set before numpy loads

import argparse  # noqa: E402
import json  # noqa: E402
import platform  # noqa: E402
import resource  # noqa: E402
import statistics  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

_START = time.perf_counter()
ROOT = Path(__file__).resolve().parents[1]
MPIEXEC = Path(sys.executable).parent / "mpiexec"


def worker(report: Path, cli_args: list[str]) -> int:
    """Run the CLI in this process; write (rank 0) every rank's wall, CPU and peak memory to ``report``."""
    from fowt_mdao.cli import main
    from fowt_mdao.parallel import gather, world

    t_command = time.perf_counter()  # fowt_mdao, OpenMDAO, SciPy and matplotlib imported
    code = main(cli_args)
    command_s = time.perf_counter() - t_command
    use = resource.getrusage(resource.RUSAGE_SELF)
    w = world()
    mine = {
        "rank": w.rank,
        "exit_code": code,
        "wall_s": time.perf_counter() - _START,
        "command_s": command_s,
        "cpu_s": use.ru_utime + use.ru_stime,
        "max_rss_mb": use.ru_maxrss / 1024.0,  # kB on Linux
    }
    ranks = gather(w, mine)
    if w.root:
        report.write_text(json.dumps({"ranks": ranks}, indent=2) + "\n")
    return code


def _concurrent(jobs: list[tuple[Path, list[str]]]) -> list[dict]:
    """Serial commands started together (one process each); each worker's own report."""
    procs = [
        subprocess.Popen(
            [sys.executable, __file__, "--worker", str(report), "--", *cli_args],
            cwd=ROOT,
            stdout=subprocess.DEVNULL,
            stderr=subprocess.PIPE,
            stdin=subprocess.DEVNULL,
            text=True,
        )
        for report, cli_args in jobs
    ]
    for proc in procs:
        _, err = proc.communicate()
        if proc.returncode != 0:
            raise RuntimeError(f"{proc.args} failed ({proc.returncode}):\n{err[-3000:]}")
    return [json.loads(report.read_text())["ranks"][0] for report, _ in jobs]


def _model_s(folder: Path) -> float:
    """``timing_s.total`` of the result file in a results folder."""
    return json.loads(next(Path(folder).glob("*.json")).read_text())["timing_s"]["total"]


def contention_probe(tmp: Path, cases: str, args, shares: list[list[str]]) -> dict:
    """The machine's own limit: each rank's share of the cases as an independent serial run, alone and side by side.

    No MPI and nothing shared, so the CPU-time slowdown side by side is the cores' mutual
    interference (caches, memory bandwidth, the hypervisor), and serial / the slower half side by
    side is what an embarrassingly parallel split with no communication reaches here (each half
    also pays its own design step, RAO plot and summary, which the MPI run does once).
    """
    import yaml

    doc = yaml.safe_load(Path(cases).read_text())
    files = []
    for r, ids in enumerate(shares):
        part = tmp / f"share{r}.yaml"
        share = {cid: dict(doc["cases"][cid]) for cid in ids}
        total = sum(c.get("probability", 0.0) for c in share.values())
        for c in share.values():  # a load-case file's fatigue probabilities must sum to 1; the probe only times
            if "probability" in c:
                c["probability"] /= total
        part.write_text(yaml.safe_dump(doc | {"cases": share}))
        files.append(str(part))
    alone = [_concurrent([(tmp / f"a{r}.json", args(tmp / f"alone{r}", f))])[0] for r, f in enumerate(files)]
    together = _concurrent([(tmp / f"t{r}.json", args(tmp / f"together{r}", f)) for r, f in enumerate(files)])
    return {
        "alone_command_s": [a["command_s"] for a in alone],
        "side_by_side_command_s": [t["command_s"] for t in together],
        "alone_model_s": [_model_s(tmp / f"alone{r}") for r in range(len(files))],
        "side_by_side_model_s": [_model_s(tmp / f"together{r}") for r in range(len(files))],
        "alone_cpu_s": [a["cpu_s"] for a in alone],
        "side_by_side_cpu_s": [t["cpu_s"] for t in together],
        "slowdown_side_by_side": [t["cpu_s"] / a["cpu_s"] for a, t in zip(alone, together, strict=True)],
    }


def _launch(ranks: int, report: Path, cli_args: list[str]) -> dict:
    """One command in fresh processes: outside wall time, load average, the workers' reports."""
    cmd = [sys.executable, __file__, "--worker", str(report), "--", *cli_args]
    if ranks > 1:
        cmd = [str(MPIEXEC), "-n", str(ranks), *cmd]
    load = os.getloadavg()[0]
    t0 = time.perf_counter()
    done = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, stdin=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({done.returncode}):\n{done.stderr[-3000:]}")
    return {"wall_s": wall, "load_1min_before": load, **json.loads(report.read_text())}


def max_relative_difference(a, b) -> float:
    """Largest relative difference between the numbers of two nested JSON values of the same shape."""
    if isinstance(a, dict):
        if list(a) != list(b):
            raise ValueError(f"keys differ: {set(a) ^ set(b)}")
        return max((max_relative_difference(a[k], b[k]) for k in a), default=0.0)
    if isinstance(a, list):
        return max((max_relative_difference(x, y) for x, y in zip(a, b, strict=True)), default=0.0)
    if isinstance(a, float | int) and not isinstance(a, bool):
        return 0.0 if a == b else abs(a - b) / max(abs(a), abs(b))
    if a != b:
        raise ValueError(f"{a!r} != {b!r}")
    return 0.0


def bench(command: str, cases: str, design: str, model: str, repeats: int, ranks: int) -> dict:
    """Serial and ``ranks``-rank runs of the command, alternating, after one warm-up that fills the cache."""
    runs: dict[str, list[dict]] = {"serial": [], "mpi": []}
    result_file = "summary.json" if command == "run" else "evaluation.json"
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)

        def args(out: Path, c: str = cases) -> list[str]:
            head = ["--cache-dir", str(tmp / "cache")]
            if command == "run":
                return [*head, "run", c, "--design", design, "--out", str(out)]
            return [*head, "evaluate", design, "--dlc", c, "--model", model, "--out", str(out)]

        _launch(1, tmp / "warm.json", args(tmp / "warm"))  # BEM solve, Capytaine and matplotlib caches
        for i in range(repeats):
            runs["serial"].append(_launch(1, tmp / f"s{i}.json", args(tmp / f"serial{i}")))
            runs["serial"][-1]["model_s"] = _model_s(tmp / f"serial{i}")
            runs["mpi"].append(_launch(ranks, tmp / f"m{i}.json", args(tmp / f"mpi{i}")))
            runs["mpi"][-1]["model_s"] = _model_s(tmp / f"mpi{i}")
        serial, mpi = (json.loads((tmp / f"{k}0" / result_file).read_text()) for k in ("serial", "mpi"))
        probe = contention_probe(tmp, cases, args, mpi["parallel"]["cases_per_rank"])
    if mpi.get("parallel", {}).get("ranks") != ranks:
        raise RuntimeError(f"the MPI run did not share the cases over {ranks} ranks: {mpi.get('parallel')}")
    med = {k: statistics.median(r["wall_s"] for r in v) for k, v in runs.items()}
    best = {k: min(r["wall_s"] for r in v) for k, v in runs.items()}
    per_rank = [
        {
            "rank": r,
            "cases": mpi["parallel"]["cases_per_rank"][r],
            "max_rss_mb": max(run["ranks"][r]["max_rss_mb"] for run in runs["mpi"]),
            "cpu_s_median": statistics.median(run["ranks"][r]["cpu_s"] for run in runs["mpi"]),
        }
        for r in range(ranks)
    ]
    serial_cpu = statistics.median(run["ranks"][0]["cpu_s"] for run in runs["serial"])
    model = {k: statistics.median(r["model_s"] for r in v) for k, v in runs.items()}
    compared = ("cases",) if command == "run" else ("fatigue", "ultimate", "serviceability")
    command_s = {
        "serial_median": statistics.median(run["ranks"][0]["command_s"] for run in runs["serial"]),
        "mpi_median": statistics.median(max(r["command_s"] for r in run["ranks"]) for run in runs["mpi"]),
    }
    ceiling = model["serial"] / max(probe["side_by_side_model_s"])
    return {
        "machine": f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores",
        "python": platform.python_version(),
        "command": command,
        "cases": sum(len(c) for c in mpi["parallel"]["cases_per_rank"]),
        "ranks": ranks,
        "repeats": repeats,
        "wall_s": {
            "serial_median": med["serial"],
            "mpi_median": med["mpi"],
            "serial_min": best["serial"],
            "mpi_min": best["mpi"],
        },
        "command_s": command_s,  # main() alone: after the imports, MPI start-up included
        "model_s": {"serial_median": model["serial"], "mpi_median": model["mpi"]},
        "model_speedup": model["serial"] / model["mpi"],
        "model_speedup_ceiling": ceiling,
        "model_speedup_share_of_ceiling": model["serial"] / model["mpi"] / ceiling,
        "speedup": med["serial"] / med["mpi"],
        "speedup_after_imports": command_s["serial_median"] / command_s["mpi_median"],
        "speedup_of_min": best["serial"] / best["mpi"],
        "cpu_bound_speedup": serial_cpu / max(r["cpu_s_median"] for r in per_rank),
        "serial": {
            "max_rss_mb": max(run["ranks"][0]["max_rss_mb"] for run in runs["serial"]),
            "cpu_s_median": serial_cpu,
        },
        "mpi_ranks": per_rank,
        "max_relative_difference": max(max_relative_difference(serial[k], mpi[k]) for k in compared),
        "contention_probe": probe,
        "independent_halves_speedup": command_s["serial_median"] / max(probe["side_by_side_command_s"]),
        "load_1min_before_runs": [round(r["load_1min_before"], 2) for v in runs.values() for r in v],
        "runs": runs,
    }


def render(results: dict[str, dict]) -> str:
    """The README's MPI table from the results of ``--command run`` and ``--command evaluate``."""
    labels = {
        "run": "`run`, 12 cases, C1",
        "evaluate": "`evaluate inputs/oc3_9radii.yaml --model C2`, 13 conditions",
    }
    rows = [
        "| command | model time serial | 2 ranks | speed-up | ceiling | share of the ceiling | whole process "
        "| peak memory serial / per rank |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for kind, x in results.items():
        rss = max(q["max_rss_mb"] for q in x["mpi_ranks"])
        rows.append(
            f"| {labels[kind]} | {x['model_s']['serial_median']:.2f} s | {x['model_s']['mpi_median']:.2f} s | "
            f"{x['model_speedup']:.2f}× | {x['model_speedup_ceiling']:.2f}× | "
            f"{x['model_speedup_share_of_ceiling']:.0%} | {x['wall_s']['serial_median']:.1f} → "
            f"{x['wall_s']['mpi_median']:.1f} s | {x['serial']['max_rss_mb']:.0f} / {rss:.0f} MB |"
        )
    return "\n".join(rows)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--command", choices=("run", "evaluate"), default="run")
    parser.add_argument("--cases", default=None, help="cases (run) or load-case (evaluate) file")
    parser.add_argument("--design", default=None)
    parser.add_argument("--model", default="C2", help="evaluate's model")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--out", default=None, help="default benchmarks/results_mpi_<command>.json")
    parser.add_argument("--worker", default=None, help=argparse.SUPPRESS)
    parser.add_argument("--render", action="store_true", help="print the README table of the saved results")
    args, rest = parser.parse_known_args()
    if args.render:
        files = {k: ROOT / "benchmarks" / f"results_mpi_{k}.json" for k in ("run", "evaluate")}
        print(render({k: json.loads(f.read_text()) for k, f in files.items()}))
        return 0
    if args.worker:
        return worker(Path(args.worker), [a for a in rest if a != "--"])
    if not MPIEXEC.exists():
        sys.exit(f"no {MPIEXEC}: pip install 'fowt_mdao[mpi]'")
    run = args.command == "run"
    cases = args.cases or ("cases/verification.yaml" if run else "cases/design_load_cases.yaml")
    design = args.design or ("inputs/oc3_reference.yaml" if run else "inputs/oc3_9radii.yaml")
    r = bench(args.command, cases, design, args.model, args.repeats, args.ranks)
    out = args.out or ROOT / "benchmarks" / f"results_mpi_{args.command}.json"
    Path(out).write_text(json.dumps(r, indent=2) + "\n")
    w = r["wall_s"]
    print(
        f"{r['cases']} cases, whole command: serial {w['serial_median']:.1f} s, {r['ranks']} ranks "
        f"{w['mpi_median']:.1f} s (medians) -> {r['speedup']:.2f}x, fastest runs {r['speedup_of_min']:.2f}x, "
        f"CPU-time bound {r['cpu_bound_speedup']:.2f}x, after the imports {r['speedup_after_imports']:.2f}x; "
        f"1-min load before the runs {r['load_1min_before_runs']} on {r['machine']}"
    )
    print(
        f"peak memory: serial {r['serial']['max_rss_mb']:.0f} MB; "
        + ", ".join(f"rank {p['rank']} {p['max_rss_mb']:.0f} MB ({len(p['cases'])} cases)" for p in r["mpi_ranks"])
    )
    print(f"largest relative difference serial vs MPI: {r['max_relative_difference']:.3g}")
    m = r["model_s"]
    print(
        f"model time (timing_s.total): serial {m['serial_median']:.2f} s, {r['ranks']} ranks {m['mpi_median']:.2f} s "
        f"-> {r['model_speedup']:.2f}x; ceiling (serial / slower independent half side by side) "
        f"{r['model_speedup_ceiling']:.2f}x; share of the ceiling {r['model_speedup_share_of_ceiling']:.0%}"
    )
    c = r["contention_probe"]
    print(
        "each rank's share as its own serial run: alone "
        + ", ".join(f"{v:.1f}" for v in c["alone_command_s"])
        + " s, side by side "
        + ", ".join(f"{v:.1f}" for v in c["side_by_side_command_s"])
        + f" s (CPU slowdown {', '.join(f'{v:.2f}' for v in c['slowdown_side_by_side'])}); "
        f"serial / slower half side by side: {r['independent_halves_speedup']:.2f}x"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
