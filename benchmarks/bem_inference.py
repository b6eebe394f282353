"""Inference time of the shipped BEM surrogate (the paper's Table 10) against a Capytaine solve, one core.

Run ``.venv/bin/python benchmarks/bem_inference.py [--capytaine-reps 2]``. The design is
``inputs/oc3_9radii.yaml``. Two scenarios, each timed call by call after a warm-up: (a) one design at
one frequency, (b) one design at 75 frequencies evenly spaced over the model's training-domain range
(endpoints included). Three levels are timed per scenario:

- ``predict``: :meth:`BemPredictor.predict` end to end (domain check, feature construction with the
  hydrostatics of the dependent mass and CB, the extra top-frequency row for A_inf, scaling, network,
  inverse scaling, assembly of the 3x3 matrices);
- ``features_and_network``: feature construction + scaling + network + inverse scaling;
- ``network_and_scalers``: scaling + network + inverse scaling on a prepared feature matrix (the
  paper's timed call).

Capytaine solves the same design at the same 75 frequencies with the project's adapter (as
``bench_c1.py``'s ``bench_bem``: a one-frequency warm-up pays the Green-function tabulation, no cache).
Writes ``benchmarks/results_bem_inference.json`` and ``benchmarks/results_bem_inference.md`` and
prints the markdown. Not a test.
"""

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMEXPR_NUM_THREADS"):
    os.environ[_var] = "1"  # one core, set before numpy loads

import argparse  # noqa: E402
import importlib.metadata  # noqa: E402
import json  # noqa: E402
import platform  # noqa: E402
import time  # noqa: E402
from collections.abc import Callable  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
from machine import cpu_name  # noqa: E402  (benchmarks/machine.py, beside this script)

from fowt_mdao.config import load_design  # noqa: E402
from fowt_mdao.surrogates.bem_surrogate import BemPredictor  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
MODEL = ROOT / "fowt_mdao" / "data" / "bem_surrogate.npz"
DESIGN = ROOT / "inputs" / "oc3_9radii.yaml"
N_BATCH = 75
SINGLE_OMEGA = 0.6  # rad/s, any frequency inside the domain (the cost does not depend on it)
PAPER_MS = {"single": {"median": 78.7, "mean": 79.0, "p95": 80.9}, "batch": {"median": 86.3, "mean": 86.7, "p95": 88.5}}
N_WARMUP = 50
N_ROUNDS = 20
TARGETS = {"single_ms_per_call": 0.5, "batch_us_per_example": 10.0}


def time_calls(fn: Callable[[], object], n_calls: int) -> np.ndarray:
    """Wall time of each of ``n_calls`` calls of ``fn`` [s]."""
    out = np.empty(n_calls)
    clock = time.perf_counter_ns
    for k in range(n_calls):
        t0 = clock()
        fn()
        out[k] = clock() - t0
    return out * 1e-9


def stats(seconds: np.ndarray, n_examples: int) -> dict:
    """Median, mean and 95th percentile in ms per call, and the median in µs per example."""
    ms = seconds * 1e3
    med = float(np.median(ms))
    return {
        "n_calls": int(seconds.size),
        "median_ms": med,
        "mean_ms": float(ms.mean()),
        "p95_ms": float(np.percentile(ms, 95)),
        "min_ms": float(ms.min()),
        "median_us_per_example": med * 1e3 / n_examples,
        "mean_us_per_example": float(ms.mean()) * 1e3 / n_examples,
    }


def levels(sur: BemPredictor, draft: float, radii: np.ndarray, omega: np.ndarray) -> dict[str, Callable]:
    """The three timed levels for one design at ``omega``."""
    x = sur.features(draft, radii, omega)
    return {
        "predict": lambda: sur.predict(draft, radii, omega),
        "features_and_network": lambda: sur.y_scaler.inverse(
            sur.model(sur.x_scaler.transform(sur.features(draft, radii, omega)))
        ),
        "network_and_scalers": lambda: sur.y_scaler.inverse(sur.model(sur.x_scaler.transform(x))),
    }


def bench_surrogate(
    sur: BemPredictor, draft: float, radii: np.ndarray, omegas: dict[str, np.ndarray], n_calls: dict[str, int]
) -> dict:
    """Every scenario and level, interleaved in rounds so that load changes on the machine hit all alike."""
    fns = {(sc, lv): fn for sc, om in omegas.items() for lv, fn in levels(sur, draft, radii, om).items()}
    for fn in fns.values():  # warm-up
        for _ in range(N_WARMUP):
            fn()
    times = {key: [] for key in fns}
    for _ in range(N_ROUNDS):
        for (sc, lv), fn in fns.items():
            times[sc, lv].append(time_calls(fn, n_calls[sc] // N_ROUNDS))
    out = {sc: {"n_frequencies": int(om.size), "n_warmup": N_WARMUP, "n_rounds": N_ROUNDS} for sc, om in omegas.items()}
    for (sc, lv), t in times.items():
        out[sc][lv] = stats(np.concatenate(t), omegas[sc].size)
    return out


def bench_capytaine(design, omega: np.ndarray, reps: int) -> dict:
    """Capytaine solve of the design at ``omega`` (project adapter, mesh as CapytaineBEM, no cache)."""
    from fowt_mdao.adapters.capytaine_bem import mesh_spec, panel_size_for, solve_bem
    from fowt_mdao.physics.spar_geometry import make_profile

    hull, env, hydro = design.platform.hull, design.environment, design.hydro
    profile = make_profile(np.array(hull.radii_m), hull.draft_m, np.array(hull.stations_z_m))
    panel = panel_size_for(float(omega.max()), env.water_depth_m, env.gravity_m_s2, hydro.max_panel_size_m)
    args = (env.water_depth_m, env.rho_water_kg_m3, env.gravity_m_s2, panel, hydro.n_azimuth)
    solve_bem(profile, omega[:1], *args)  # warm-up: Green-function tabulation
    times = []
    for _ in range(reps):
        t0 = time.perf_counter()
        solve_bem(profile, omega, *args)
        times.append(time.perf_counter() - t0)
    return {
        "n_frequencies": int(omega.size),
        "n_panels": mesh_spec(profile, panel, hydro.n_azimuth).n_panels,
        "includes_infinite_frequency": True,
        "times_s": times,
        "total_s": min(times),
        "per_frequency_ms": min(times) / omega.size * 1e3,
    }


def markdown(res: dict) -> str:
    """The results as a markdown section (Table 10 form)."""
    s, b = res["single"], res["batch"]
    feat = {
        k: (r["features_and_network"]["median_ms"] - r["network_and_scalers"]["median_ms"]) / r["predict"]["median_ms"]
        for k, r in (("single", s), ("batch", b))
    }
    lines = [
        "## BEM surrogate inference time (paper Table 10)",
        "",
        f"Shipped model `{res['model']}` ({res['network']}), numpy {res['numpy']}, one thread, "
        f"{res['machine']}; design `{res['design']}`; 1-min load average {res['load_average_start']:.2f} at "
        f"the start, {res['load_average_end']:.2f} at the end. Single query: one frequency "
        f"({SINGLE_OMEGA} rad/s); batched: {N_BATCH} frequencies evenly spaced over the training-domain range "
        f"{res['omega_range_rad_s'][0]:g}-{res['omega_range_rad_s'][1]:g} rad/s (endpoints included). "
        f"{s['predict']['n_calls']} / {b['predict']['n_calls']} timed calls per level after {s['n_warmup']} "
        f"warm-up calls, the six scenario-level pairs interleaved in {s['n_rounds']} rounds.",
        "",
        "| | single query | batched (75 freq.) | paper single | paper batched |",
        "|---|---|---|---|---|",
    ]
    for key, label in (("median_ms", "median"), ("mean_ms", "mean"), ("p95_ms", "95th percentile")):
        p = key.split("_")[0]
        lines.append(
            f"| `predict` {label} [ms] | {s['predict'][key]:.4f} | {b['predict'][key]:.4f} | "
            f"{PAPER_MS['single'][p]} | {PAPER_MS['batch'][p]} |"
        )
    lines.append(
        f"| `predict` per example (median) [µs] | {s['predict']['median_us_per_example']:.1f} | "
        f"{b['predict']['median_us_per_example']:.2f} | 78700 | 1150 |"
    )
    for level, label in (
        ("features_and_network", "features + scalers + network"),
        ("network_and_scalers", "scalers + network only"),
    ):
        lines.append(f"| {label}, median [ms] | {s[level]['median_ms']:.4f} | {b[level]['median_ms']:.4f} | | |")
    lines += [
        "",
        f"Targets: single query <= {TARGETS['single_ms_per_call']} ms per call "
        f"({'met' if res['targets_met']['single'] else 'missed'}), batched <= {TARGETS['batch_us_per_example']:g} µs "
        f"per example ({'met' if res['targets_met']['batch'] else 'missed'}).",
        "",
        "`predict` adds one row (the top frequency, whose A stands in for A_inf) and recomputes the hydrostatics "
        "of the dependent mass and CB on every call; feature construction takes "
        f"{100 * feat['single']:.0f} % of the single query's median and {100 * feat['batch']:.0f} % of the "
        "batched one, the network with its scalers "
        f"{1e3 * s['network_and_scalers']['median_ms']:.0f} µs and "
        f"{1e3 * b['network_and_scalers']['median_ms']:.0f} µs.",
        "",
    ]
    c = res.get("capytaine")
    if c is None:
        return "\n".join(lines)
    lines += [
        f"Capytaine {res['capytaine_version']} on the same design and the same {c['n_frequencies']} frequencies "
        f"(plus the infinite-frequency problem, {c['n_panels']} panels, best of {len(c['times_s'])}): "
        f"{c['total_s']:.1f} s, {c['per_frequency_ms']:.0f} ms per frequency; the surrogate's batched `predict` "
        f"is {res['speedup_capytaine_over_predict']:,.0f} times faster.",
        "",
    ]
    return "\n".join(lines)


def network_name(model) -> str:
    """``"2 x 128 sigmoid, 20110 parameters"``, or the mean of N such networks."""
    members = getattr(model, "members", (model,))
    first = members[0]
    name = f"{len(first.weights) - 1} x {first.weights[0].shape[0]} {first.activation}"
    if len(members) > 1:
        name = f"mean of {len(members)} networks of {name}"
    return f"{name}, {model.n_parameters} parameters"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--capytaine-reps", type=int, default=2, help="Capytaine repetitions (0 skips it)")
    parser.add_argument("--n-single", type=int, default=4000, help="timed single-query calls")
    parser.add_argument("--n-batch", type=int, default=3000, help="timed batched calls")
    parser.add_argument("--out", default=str(ROOT / "benchmarks" / "results_bem_inference.json"))
    args = parser.parse_args()
    load_start = os.getloadavg()[0]
    design = load_design(DESIGN)
    sur = BemPredictor.load(MODEL)
    hull = design.platform.hull
    draft, radii = float(hull.draft_m), np.array(hull.radii_m, float)
    lo, hi = sur.metadata["domain"]["omega_rad_s"]
    omega_batch = np.linspace(lo, hi, N_BATCH)
    result = {
        "model": str(MODEL.relative_to(ROOT)),
        "network": network_name(sur.model),
        "design": str(DESIGN.relative_to(ROOT)),
        "machine": cpu_name(),
        "python": platform.python_version(),
        "numpy": np.__version__,
        "capytaine_version": importlib.metadata.version("capytaine"),
        "threads": 1,
        "load_average_start": load_start,
        "omega_range_rad_s": [lo, hi],
        "single_omega_rad_s": SINGLE_OMEGA,
        **bench_surrogate(
            sur,
            draft,
            radii,
            {"single": np.array([SINGLE_OMEGA]), "batch": omega_batch},
            {"single": args.n_single, "batch": args.n_batch},
        ),
        "paper_ms": PAPER_MS,
        "targets": TARGETS,
    }
    result["targets_met"] = {
        "single": result["single"]["predict"]["median_ms"] <= TARGETS["single_ms_per_call"],
        "batch": result["batch"]["predict"]["median_us_per_example"] <= TARGETS["batch_us_per_example"],
    }
    if args.capytaine_reps > 0:
        result["capytaine"] = bench_capytaine(design, omega_batch, args.capytaine_reps)
        result["speedup_capytaine_over_predict"] = result["capytaine"]["total_s"] / (
            result["batch"]["predict"]["median_ms"] * 1e-3
        )
    result["load_average_end"] = os.getloadavg()[0]
    out = Path(args.out)
    out.write_text(json.dumps(result, indent=2) + "\n")
    text = markdown(result)
    out.with_suffix(".md").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
