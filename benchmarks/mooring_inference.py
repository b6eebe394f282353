"""Speed of the shipped mooring surrogate on a 1 h record (72,000 steps at 0.05 s), against MoorDyn and MoorPy.

The record is the case 3.2 C1 motion of ``inputs/oc3_reference.yaml``. Timed on one core:

- the surrogate (``fowt_mdao/data/mooring_surrogate.npz``): ``MooringPredictor.predict`` alone and the
  whole path of ``mooring-tension --method surrogate`` after the CSV (model load, fairlead kinematics,
  predict), best and median of ``--repeat`` runs; target <= 0.5 s; plus a stage-by-stage profile;
- MoorDyn on the same record (one run);
- MoorPy solving the upwind catenary directly at every step (warm-started ``Line.staticSolve``),
  timed on a few hundred steps and extrapolated to 72,000;
- the project's quasi-static path, ``MooringTable.for_motions`` (MoorPy grid + bicubic spline).

Run ``.venv/bin/python benchmarks/mooring_inference.py`` (about 15 s). Writes
``benchmarks/results_mooring_inference.json``. Not a test.
"""

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"  # one core, set before numpy loads

import argparse  # noqa: E402
import contextlib  # noqa: E402
import io  # noqa: E402
import json  # noqa: E402
import platform  # noqa: E402
import statistics  # noqa: E402
import time  # noqa: E402
from collections.abc import Callable  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

from fowt_mdao.adapters.moordyn_sim import simulate_fairlead_loads  # noqa: E402
from fowt_mdao.adapters.mooring_table import MooringTable  # noqa: E402
from fowt_mdao.config import load_cases, load_design  # noqa: E402
from fowt_mdao.model import build_problem  # noqa: E402
from fowt_mdao.options import mooring_layout  # noqa: E402
from fowt_mdao.physics.mooring import fairlead_positions, line_fairlead_motion  # noqa: E402
from fowt_mdao.surrogates.mooring_baseline import BaselinePhysics, quasi_static_loads  # noqa: E402
from fowt_mdao.surrogates.mooring_surrogate import MooringPredictor  # noqa: E402
from fowt_mdao.surrogates.mooring_windows import layout_scalars  # noqa: E402
from fowt_mdao.workflows.tension_records import _surrogate_loads  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
DESIGN = ROOT / "inputs" / "oc3_reference.yaml"
CASES = ROOT / "cases" / "verification.yaml"
CASE = "3.2"
TARGET_S = 0.5


def timed(fn: Callable[[], object], repeat: int) -> tuple[list[float], object]:
    """Wall times of ``repeat`` calls and the last result."""
    times, out = [], None
    for _ in range(repeat):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return times, out


def summary(times: list[float]) -> dict:
    """Best, median and all times [s]."""
    return {"best_s": min(times), "median_s": statistics.median(times), "times_s": times}


def case_motion() -> dict[str, np.ndarray]:
    """The 1 h C1 motion of the case: time [s], surge, heave [m], pitch [rad]."""
    prob = build_problem(load_design(DESIGN), load_cases(CASES), [CASE])
    prob.run_model()
    base = f"cases.case_{CASE.replace('.', '_')}."
    return {
        k: np.asarray(prob.get_val(base + n)).copy()
        for k, n in zip(("time", "surge", "heave", "pitch"), ("time", "surge_ts", "heave_ts", "pitch_ts"), strict=True)
    }


def surrogate_inputs(layout, motion: dict) -> tuple[np.ndarray, np.ndarray]:
    """Fairlead x_F, z_F as ``mooring_tension._surrogate_loads`` builds them."""
    return line_fairlead_motion(layout, motion["surge"], motion["heave"], motion["pitch"], layout.upwind_line)


def profile_predict(sur: MooringPredictor, layout, x_f, z_f, dt: float, repeat: int) -> dict:
    """Median time of each stage of ``MooringPredictor.predict`` (same operations, timed one by one)."""
    scalars = layout_scalars(layout)
    stages: dict[str, list[float]] = {}

    def tick(name: str, t0: float) -> float:
        now = time.perf_counter()
        stages.setdefault(name, []).append(now - t0)
        return now

    for _ in range(repeat):
        t = time.perf_counter()
        step = sur.metadata["sample_dt_s"]
        tt = np.arange(x_f.size) * dt
        grid = np.arange(0.0, tt[-1] + 1e-9, step)
        xs, zs = np.interp(grid, tt, x_f), np.interp(grid, tt, z_f)
        t = tick("resample to the training step", t)
        z = sur.window_layer(np.asarray(scalars, float), xs, zs)  # the input scaling is folded in
        w1 = sur.unscaled_model.weights[0]
        t = tick(f"layer 1 over every window (FFT correlations) {w1.shape[1]}->{w1.shape[0]}", t)
        net = sur.unscaled_model
        n_layers = len(net.weights)
        for k, (w, b) in enumerate(zip(net.weights, net.biases, strict=True)):
            if k > 0:
                z = z @ w.T + b
                t = tick(f"layer {k + 1} matmul + bias {w.shape[1]}->{w.shape[0]}", t)
            if k < n_layers - 1:
                z = np.maximum(z, 0.0) if net.activation == "relu" else 1.0 / (1.0 + np.exp(-z))
                t = tick(f"layer {k + 1} {net.activation}", t)
        y = sur.y_scaler.inverse(z) * 1e3
        t = tick("output unscaling", t)
        np.interp(tt, grid, y[:, 0]), np.interp(tt, grid, y[:, 1])
        t = tick("interpolate back to the record", t)
        if sur.target == "residual":
            physics = BaselinePhysics.from_dict(sur.metadata["baseline"])
            quasi_static_loads(layout, x_f, z_f, physics.rho, physics.g)
            tick("quasi-static baseline (MoorPy table on the fairlead path)", t)
    med = {k: statistics.median(v) for k, v in stages.items()}
    total = sum(med.values())
    return {
        "n_rows": int(grid.size),
        "n_features": int(sur.unscaled_model.weights[0].shape[1]),
        "stages_median_s": med,
        "sum_of_medians_s": total,
        "share": {k: v / total for k, v in med.items()},
    }


def moorpy_per_step(layout, env, motion: dict, rows: np.ndarray) -> tuple[float, np.ndarray]:
    """Seconds to solve the upwind catenary with MoorPy at each of ``rows`` in turn, and the tensions [N].

    One line from its anchor to a fixed point moved to the fairlead position of every step, then
    ``Line.staticSolve(tol=1e-8)`` (the tolerance of the project's adapter), warm-started from the
    previous step's solution as a time-stepping loop would be.
    """
    import moorpy as mp

    chain, d = layout.chain, layout.nominal_diameter
    psi = layout.headings[layout.upwind_line]
    pos = fairlead_positions(layout, motion["surge"][rows], motion["heave"][rows], motion["pitch"][rows])
    with contextlib.redirect_stdout(io.StringIO()):
        system = mp.System(depth=env.water_depth_m, rho=env.rho_water_kg_m3, g=env.gravity_m_s2)
        system.addLineType("chain", chain.volumetric_diameter(d), chain.mass_per_length(d), chain.axial_stiffness(d))
        anchor = system.addPoint(
            1, [layout.anchor_radius * np.cos(psi), layout.anchor_radius * np.sin(psi), layout.anchor_z]
        )
        fair = system.addPoint(1, list(pos[0]))
        system.addLine(layout.unstretched_length, "chain", pointA=anchor.number, pointB=fair.number)
        system.initialize()
    line = system.lineList[0]
    tension = np.empty(rows.size)
    t0 = time.perf_counter()
    for k in range(rows.size):
        fair.setPosition(pos[k])
        line.staticSolve(tol=1e-8)
        tension[k] = line.TB
    return time.perf_counter() - t0, tension


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(ROOT / "benchmarks" / "results_mooring_inference.json"))
    parser.add_argument("--repeat", type=int, default=7, help="repetitions of the surrogate timings (>= 5)")
    parser.add_argument("--moorpy-steps", type=int, default=500, help="MoorPy steps timed per sampling")
    args = parser.parse_args()
    start = time.perf_counter()
    design = load_design(DESIGN)
    layout, env = mooring_layout(design), design.environment
    motion = case_motion()
    n, dt = motion["time"].size, float(motion["time"][1] - motion["time"][0])
    result = {
        "machine": platform.processor() or platform.machine(),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "threads": "OMP/OpenBLAS/MKL_NUM_THREADS=1",
        "record": {"case": CASE, "n_steps": n, "dt_s": dt, "duration_s": round(n * dt, 6)},
        "target_s": TARGET_S,
    }

    # surrogate: predict alone, and the whole mooring-tension path after reading the CSV
    model_path = Path(design.mooring_loads.surrogate_model)
    sur = MooringPredictor.load(model_path)
    x_f, z_f = surrogate_inputs(layout, motion)
    sur.predict(layout, x_f, z_f, dt)  # warm-up
    t_pred, (fx, fz) = timed(lambda: sur.predict(layout, x_f, z_f, dt), args.repeat)
    mt_motion = {"time_s": motion["time"], "surge_m": motion["surge"], "heave_m": motion["heave"]}
    qs_args = (layout, env.water_depth_m, env.rho_water_kg_m3, env.gravity_m_s2)
    run = lambda: _surrogate_loads(qs_args, mt_motion, motion["pitch"], layout.upwind_line, design.mooring_loads)  # noqa: E731
    t_path, loads = timed(run, args.repeat)
    meta = sur.metadata
    result["surrogate"] = {
        "model": str(model_path.relative_to(ROOT)),
        "network": {
            "layers": [list(w.shape) for w in sur.model.weights],
            "activation": sur.model.activation,
            "n_parameters": sur.model.n_parameters,
            "half_width": int(meta["half_width"]),
            "sample_dt_s": float(meta["sample_dt_s"]),
            "target": sur.target,
        },
        "predict": summary(t_pred),
        "mooring_tension_path": summary(t_path),
        "same_as_mooring_tension_path": bool(np.allclose(loads.fx, fx) and np.allclose(loads.fz, fz)),
        "tension_mean_kN": float(np.hypot(fx, fz).mean() / 1e3),
        "tension_std_kN": float(np.hypot(fx, fz).std() / 1e3),
        "meets_target": min(t_pred) <= TARGET_S,
        "profile": profile_predict(sur, layout, x_f, z_f, dt, args.repeat),
    }
    surrogate_s = min(t_pred)

    # MoorDyn on the same record, one run
    t0 = time.perf_counter()
    md = simulate_fairlead_loads(
        layout,
        env.water_depth_m,
        env.rho_water_kg_m3,
        env.gravity_m_s2,
        motion["time"],
        motion["surge"],
        motion["heave"],
        motion["pitch"],
        chain=design.mooring.chain.model_dump(),
    )
    md_s = time.perf_counter() - t0
    result["moordyn"] = {
        "wall_s": md_s,
        "internal_dt_s": md.dt_internal,
        "tension_std_kN": float(md.tension.std() / 1e3),
        "ratio_to_surrogate": md_s / surrogate_s,
    }

    # MoorPy directly per step: consecutive steps (warm starts as in a time loop) and a stride over the hour
    k = min(args.moorpy_steps, n)
    table_ref = MooringTable.for_motions(
        layout,
        env.water_depth_m,
        env.rho_water_kg_m3,
        env.gravity_m_s2,
        motion["surge"],
        motion["heave"],
        motion["pitch"],
    )(motion["surge"], motion["heave"], motion["pitch"]).tension
    samplings = {"consecutive": np.arange(k), "strided": np.linspace(0, n - 1, k).astype(int)}
    per_step = {}
    for name, rows in samplings.items():
        secs, tension = moorpy_per_step(layout, env, motion, rows)
        per_step[name] = {
            "steps_timed": int(rows.size),
            "first_row": int(rows[0]),
            "stride": int(rows[1] - rows[0]),
            "timed_s": secs,
            "per_step_ms": 1e3 * secs / rows.size,
            "extrapolated_1h_s": secs / rows.size * n,
            "max_rel_diff_to_table": float(np.max(np.abs(tension / table_ref[rows] - 1.0))),
        }
    result["moorpy_per_step"] = per_step | {
        "note": f"timed on {k} steps per sampling and extrapolated linearly to {n} steps; not run for the whole hour",
        "ratio_to_surrogate": per_step["consecutive"]["extrapolated_1h_s"] / surrogate_s,
    }

    # the project's quasi-static path: MoorPy grid over the record's box + bicubic spline
    def table_path():
        table = MooringTable.for_motions(
            layout,
            env.water_depth_m,
            env.rho_water_kg_m3,
            env.gravity_m_s2,
            motion["surge"],
            motion["heave"],
            motion["pitch"],
        )
        return table, table(motion["surge"], motion["heave"], motion["pitch"])

    t_table, (table, _) = timed(table_path, max(5, args.repeat // 2))
    t_eval, _ = timed(lambda: table(motion["surge"], motion["heave"], motion["pitch"]), args.repeat)
    result["mooring_table"] = {
        "build_and_evaluate": summary(t_table),
        "evaluate_only": summary(t_eval),
        "grid_nodes": list(table.shape),
        "moorpy_solves": int(np.prod(table.shape)),
        "ratio_to_surrogate": min(t_table) / surrogate_s,
    }
    result["total_s"] = time.perf_counter() - start
    Path(args.out).write_text(json.dumps(result, indent=2) + "\n")

    s = result["surrogate"]
    print(
        f"surrogate predict, {n} steps: best {s['predict']['best_s']:.3f} s, median {s['predict']['median_s']:.3f} s "
        f"(target {TARGET_S} s: {'met' if s['meets_target'] else 'missed'}); whole path best "
        f"{s['mooring_tension_path']['best_s']:.3f} s"
    )
    for stage, secs in s["profile"]["stages_median_s"].items():
        print(f"  {stage:<40} {1e3 * secs:7.1f} ms")
    print(f"MoorDyn: {md_s:.2f} s ({result['moordyn']['ratio_to_surrogate']:.0f}x the surrogate)")
    for name, p in per_step.items():
        print(
            f"MoorPy per step ({name}, {p['steps_timed']} steps): {p['per_step_ms']:.2f} ms/step -> "
            f"{p['extrapolated_1h_s']:.0f} s per hour (extrapolated)"
        )
    mt = result["mooring_table"]
    print(
        f"MooringTable ({mt['moorpy_solves']} MoorPy solves): build + evaluate "
        f"{mt['build_and_evaluate']['best_s']:.3f} s, evaluate {mt['evaluate_only']['best_s'] * 1e3:.1f} ms"
    )
    print(f"total {result['total_s']:.1f} s -> {args.out}")


if __name__ == "__main__":
    main()
