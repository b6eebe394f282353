"""Benchmark of C1 on one core: BEM solve, a wave-only case and all 12 verification cases (BEM cached), RAFT.

Run ``make bench`` (or ``.venv/bin/python benchmarks/bench_c1.py [--raft-python PATH]``). Results
are printed and written to ``benchmarks/results_c1.json``; the README quotes them. Not a test.
"""

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"  # one core, set before numpy loads

import argparse  # noqa: E402
import gc  # noqa: E402
import json  # noqa: E402
import platform  # noqa: E402
import statistics  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from fowt_mdao.config import load_cases, load_design  # noqa: E402
from fowt_mdao.model import build_problem  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def bench_bem(design) -> dict:
    """Full-grid Capytaine solve of the design with an empty cache (first call pays the tabulation)."""
    from fowt_mdao.adapters.capytaine_bem import mesh_spec, panel_size_for, solve_bem
    from fowt_mdao.physics.spar_geometry import make_profile

    hull, env = design.platform.hull, design.environment
    profile = make_profile(np.array(hull.radii_m), hull.draft_m, np.array(hull.stations_z_m))
    omega = np.array(design.hydro.omega_rad_s)
    panel = panel_size_for(omega.max(), env.water_depth_m, env.gravity_m_s2, design.hydro.max_panel_size_m)
    solve_bem(profile, omega[:1], env.water_depth_m, env.rho_water_kg_m3, env.gravity_m_s2, panel, 64)  # warm-up
    times = []
    for _ in range(2):
        t0 = time.perf_counter()
        solve_bem(
            profile, omega, env.water_depth_m, env.rho_water_kg_m3, env.gravity_m_s2, panel, design.hydro.n_azimuth
        )
        times.append(time.perf_counter() - t0)
    t = min(times)
    return {
        "n_frequencies": int(omega.size),
        "n_panels": mesh_spec(profile, panel, design.hydro.n_azimuth).n_panels,
        "total_s": t,
        "per_frequency_s": t / omega.size,
    }


def bench_wave_case(design, cases, cache_dir: str) -> dict:
    """Case 1.1 with the BEM cached: problem set-up + run, and run_model alone (median of 5)."""
    build_problem(design, cases, ["1.1"], cache_dir=cache_dir).run_model()  # fills the cache
    full, run = [], []
    for _ in range(5):
        t0 = time.perf_counter()
        prob = build_problem(design, cases, ["1.1"], cache_dir=cache_dir)
        t1 = time.perf_counter()
        prob.run_model()
        t2 = time.perf_counter()
        full.append(t2 - t0)
        run.append(t2 - t1)
    std = {d: float(prob.get_val(f"cases.case_1_1.std_{d}")[0]) for d in ("surge", "heave", "pitch")}
    std["pitch"] = float(np.rad2deg(std["pitch"]))
    return {
        "setup_and_run_s": statistics.median(full),
        "run_model_s": statistics.median(run),
        "std": {"surge_m": std["surge"], "heave_m": std["heave"], "pitch_deg": std["pitch"]},
    }


def bench_verification(design, cases, cache_dir: str) -> dict:
    """All 12 verification cases (wave, wind, wind + wave) with the BEM cached: set-up + run (median of 3)."""
    build_problem(design, cases, ["1.1"], cache_dir=cache_dir).run_model()  # fills the cache
    times = []
    for _ in range(3):
        t0 = time.perf_counter()
        build_problem(design, cases, cache_dir=cache_dir).run_model()
        times.append(time.perf_counter() - t0)
    return {"n_cases": len(cases.cases), "setup_and_run_s": statistics.median(times)}


def bench_evaluation(design, cache_dir: str) -> dict:
    """One design evaluation (13 conditions with fatigue): model run, and the full command with its files."""
    from fowt_mdao.config import load_dlc
    from fowt_mdao.options import fatigue_options
    from fowt_mdao.workflows.evaluate import evaluate

    dlc_path = ROOT / "cases" / "design_load_cases.yaml"
    dlc = load_dlc(dlc_path)
    fat = fatigue_options(design, dlc)
    runs = []
    for _ in range(2):
        t0 = time.perf_counter()
        build_problem(design, dlc, cache_dir=cache_dir, fatigue=fat).run_model()
        runs.append(time.perf_counter() - t0)
    with tempfile.TemporaryDirectory() as out:
        t0 = time.perf_counter()
        evaluate(
            str(ROOT / "inputs" / "oc3_reference.yaml"), str(dlc_path), out, cache_dir=cache_dir, echo=lambda _: None
        )
        full = time.perf_counter() - t0
    return {"n_cases": len(dlc.cases), "model_run_s": min(runs), "command_s": full, "paper_c1_s": 1232.23}


def figure_times(folder: Path) -> dict:
    """``plot_run`` of a results folder in process, twice: the second pass's seconds per figure by kind.

    A figure's time runs from the previous figure's write to its own, so it includes reading its
    case's files, as a user of ``fowt-mdao plot`` waits for it. Kinds: the file name up to its first
    ``_`` (psd, timeseries, rao.png).
    """
    from fowt_mdao.io.result_plots import plot_run

    stamps: list[float] = []
    paths: list[str] = []

    def mark(path: Path) -> None:
        stamps.append(time.perf_counter())
        paths.append(path.name)

    for _ in range(2):  # the second pass is timed: imports, fonts and caches warm
        gc.collect()  # the first pass's figures: garbage that a `plot` process does not carry
        stamps[:], paths[:] = [time.perf_counter()], []
        plot_run(folder, on_figure=mark)
    seconds = np.diff(stamps)
    kinds: dict[str, list[float]] = {}
    for name, s in zip(paths, seconds, strict=True):
        kinds.setdefault(name.split("_")[0].removesuffix(".png"), []).append(float(s))
    return {
        "n_figures": len(paths),
        "per_figure_s": float(seconds.mean()),
        "max_figure_s": float(seconds.max()),
        "by_kind_s": {k: {"n": len(v), "mean": float(np.mean(v)), "max": max(v)} for k, v in kinds.items()},
    }


def bench_command(cache_dir: str) -> dict:
    """``make demo``'s command as the user waits for it (a new process, BEM cached; median of 3), then ``plot``."""
    times = []
    with tempfile.TemporaryDirectory() as out:
        cmd = [sys.executable, "-m", "fowt_mdao.cli", "--cache-dir", cache_dir, "run", "cases/verification.yaml"]
        cmd += ["--design", "inputs/oc3_reference.yaml", "--save-timeseries", "--out", out]
        env = os.environ | {"OMP_NUM_THREADS": "1"}
        for _ in range(3):
            t0 = time.perf_counter()
            subprocess.run(cmd, check=True, cwd=ROOT, env=env, capture_output=True)
            times.append(time.perf_counter() - t0)
        summary = json.loads((Path(out) / "summary.json").read_text())
        figures = figure_times(Path(out))
        t0 = time.perf_counter()
        plot = [sys.executable, "-m", "fowt_mdao.cli", "plot", out]
        subprocess.run(plot, check=True, cwd=ROOT, env=env, capture_output=True)
        plot_s = time.perf_counter() - t0
    return {
        "run_command_s": statistics.median(times),
        "model_s": summary["timing_s"]["total"],
        "plot_command_s": plot_s,
    } | figures


def bench_raft(raft_python: str) -> dict | None:
    """Run benchmarks/raft_peer.py in the RAFT virtualenv (same machine, same case)."""
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "raft.json"
        env = os.environ | {"OMP_NUM_THREADS": "1"}
        subprocess.run(
            [raft_python, str(ROOT / "benchmarks" / "raft_peer.py"), "--out", str(out)],
            check=True,
            cwd=ROOT,
            env=env,
            capture_output=True,
        )
        return json.loads(out.read_text())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--raft-python", default=None, help="python of a venv with openraft==2.0.4 (optional)")
    parser.add_argument("--out", default=str(ROOT / "benchmarks" / "results_c1.json"))
    args = parser.parse_args()
    design = load_design(ROOT / "inputs" / "oc3_reference.yaml")
    cases = load_cases(ROOT / "cases" / "verification.yaml")
    result = {
        "machine": platform.processor() or platform.machine(),
        "python": platform.python_version(),
        "bem": bench_bem(design),
    }
    with tempfile.TemporaryDirectory() as cache:
        result["wave_case_1_1"] = bench_wave_case(design, cases, cache)
        result["verification_12_cases"] = bench_verification(design, cases, cache)
        result["run_command"] = bench_command(cache)
        result["evaluation_13_cases"] = bench_evaluation(design, cache)
    if args.raft_python:
        raft = bench_raft(args.raft_python)
        result["raft_case_1_1"] = {
            "case_s": raft["timing_s"]["case_median"],
            "setup_s": raft["timing_s"]["setup"],
            "std": raft["std"],
            "grid_hz": raft["frequency_grid_hz"],
        }
        result["raft_ratio"] = raft["timing_s"]["case_median"] / result["wave_case_1_1"]["setup_and_run_s"]
    Path(args.out).write_text(json.dumps(result, indent=2) + "\n")
    b, w = result["bem"], result["wave_case_1_1"]
    print(
        f"BEM: {b['n_frequencies']} frequencies, {b['n_panels']} panels: {b['total_s']:.2f} s "
        f"({b['per_frequency_s']:.3f} s per frequency)"
    )
    print(f"wave-only case 1.1, BEM cached: {w['setup_and_run_s']:.2f} s (run_model {w['run_model_s']:.2f} s)")
    v = result["verification_12_cases"]
    print(f"all {v['n_cases']} verification cases, BEM cached: {v['setup_and_run_s']:.2f} s")
    c = result["run_command"]
    print(
        f"`fowt-mdao run` (12 cases, new process, BEM cached): {c['run_command_s']:.2f} s whole process "
        f"(model {c['model_s']:.2f} s); `fowt-mdao plot`: {c['plot_command_s']:.2f} s for {c['n_figures']} figures "
        f"(in process {c['per_figure_s']:.2f} s a figure on average, {c['max_figure_s']:.2f} s at most)"
    )
    e = result["evaluation_13_cases"]
    print(
        f"design evaluation, {e['n_cases']} conditions: model {e['model_run_s']:.2f} s, command with its files "
        f"{e['command_s']:.2f} s (paper C1: 1232 s -> {1232.23 / e['model_run_s']:.0f}x)"
    )
    if "raft_ratio" in result:
        print(
            f"RAFT case 1.1: {result['raft_case_1_1']['case_s']:.2f} s -> RAFT / fowt_mdao = {result['raft_ratio']:.1f}"
        )


if __name__ == "__main__":
    main()
