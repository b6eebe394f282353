"""Paper Fig. 37 on the reference design: most loaded fairlead tension by three methods, cases 3.2 and 1.2 (+ others).

The 1 h C1 platform motion of each case (``inputs/oc3_reference.yaml``, ``cases/verification.yaml``)
is written as a motion CSV (the columns ``fowt-mdao run`` writes, full precision) and passed to
:func:`fowt_mdao.workflows.tension_records.mooring_tension` with each method: quasi-static MoorPy, MoorDyn,
surrogate. Statistics, rainflow DELs (m = 3, 3,600 reference cycles, half cycles 0.5) and the chain
stress damage (studless-chain S-N curve, corroded diameter, no R_mu) go to
``benchmarks/results_mooring_case32.json``; figures to ``docs/figures/mooring_case32_*.png``.

The other wave-only cases (1.1, 1.3-1.5) and the other wind-and-wave cases (3.1, 3.3) are run the
same way for their statistics, without figures. Each case's line is the most loaded one at the
record's mean position (``mooring_tension`` picks it; recorded as ``line``, 1-based).
Run ``.venv/bin/python benchmarks/mooring_case32.py`` (about 1 min on one core). Not a test.
"""

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"  # one core, set before numpy loads

import argparse  # noqa: E402
import json  # noqa: E402
import platform  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
from scipy.signal import welch  # noqa: E402

from fowt_mdao.adapters.rainflow import rainflow_cycles  # noqa: E402
from fowt_mdao.config import load_cases, load_design, load_dlc  # noqa: E402
from fowt_mdao.io.files import write_csv  # noqa: E402
from fowt_mdao.io.mooring_plots import CycleCurves, TensionRecords, plot_cycle_methods, plot_tension_methods  # noqa: E402
from fowt_mdao.model import build_problem  # noqa: E402
from fowt_mdao.options import fatigue_options  # noqa: E402
from fowt_mdao.physics.fatigue import (  # noqa: E402
    cumulative_cycle_curve,
    damage_equivalent_load,
    miner_damage,
)
from fowt_mdao.physics.stresses import chain_stress, corroded_chain_diameter  # noqa: E402
from fowt_mdao.workflows.tension_records import METHODS, mooring_tension  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
DESIGN = ROOT / "inputs" / "oc3_reference.yaml"
CASES = ROOT / "cases" / "verification.yaml"
DLC = ROOT / "cases" / "design_load_cases.yaml"
CASE_IDS = ("3.2", "1.2")  # plotted
OTHER_WAVE_ONLY = ("1.1", "1.3", "1.4", "1.5", "3.1", "3.3")  # statistics only
WELCH_SEGMENT = 2**14  # 819 s at 0.05 s: resolves the 0.007 Hz surge resonance


def c1_motions(case_ids: tuple[str, ...]) -> tuple[dict[str, dict[str, np.ndarray]], float]:
    """1 h C1 records (time, surge, heave, pitch [rad], C1's own quasi-static tension [N]) and the run time."""
    design, cases = load_design(DESIGN), load_cases(CASES)
    t0 = time.perf_counter()
    prob = build_problem(design, cases, list(case_ids))
    prob.run_model()
    elapsed = time.perf_counter() - t0
    out = {}
    for cid in case_ids:
        base = f"cases.case_{cid.replace('.', '_')}."
        names = ("time", "surge_ts", "heave_ts", "pitch_ts", "fairlead_tension_ts")
        out[cid] = {n: np.asarray(prob.get_val(base + n)).copy() for n in names}
    return out, elapsed


def write_motion_csv(path: Path, rec: dict[str, np.ndarray]) -> Path:
    """Motion CSV in the columns of ``timeseries_<case>.csv`` (pitch in degrees), 12 significant digits."""
    columns = {
        "time_s": rec["time"],
        "surge_m": rec["surge_ts"],
        "heave_m": rec["heave_ts"],
        "pitch_deg": np.rad2deg(rec["pitch_ts"]),
    }
    return write_csv(path, columns, fmt="%.12g")


def fatigue_stats(tension_kn: np.ndarray, fat: dict, d_corr: float) -> dict:
    """Rainflow DEL of tension and chain stress, 1 h Miner damage of the chain stress (no R_mu)."""
    curve = fat["curves"]["fairlead"]
    n_ref, half = fat["del_reference_cycles"], fat["half_cycles"]
    t_ranges, t_counts = rainflow_cycles(tension_kn, half)
    stress = chain_stress(tension_kn * 1e3, d_corr) / 1e6
    s_ranges, s_counts = rainflow_cycles(stress, half)
    return {
        "del_1h_kN": damage_equivalent_load(t_ranges, t_counts, curve.m, n_ref),
        "del_1h_stress_MPa": damage_equivalent_load(s_ranges, s_counts, curve.m, n_ref),
        "damage_1h_chain": miner_damage(s_ranges, s_counts, curve),
        "n_cycles": float(t_counts.sum()),
        "max_range_kN": float(t_ranges.max()),
        "_curves": (cumulative_cycle_curve(t_ranges, t_counts), cumulative_cycle_curve(s_ranges, s_counts)),
    }


def peak_window(time_s: np.ndarray, series: np.ndarray, length: float) -> tuple[float, float]:
    """A ``length`` [s] window, on a 10 s lattice, around the series' maximum and inside the record."""
    start = np.floor((time_s[np.argmax(series)] - 0.5 * length) / 10.0) * 10.0
    start = float(np.clip(start, time_s[0], time_s[-1] - length))
    return start, start + length


def run_case(cid: str, rec: dict, work: Path, fat: dict, d_corr: float) -> tuple[dict, dict, dict]:
    """All three methods on one case: JSON block, tension records [kN] and rainflow curves."""
    motion = write_motion_csv(work / f"motion_{cid}.csv", rec)
    time_s = rec["time"]
    block, tensions, curves = {}, {}, {}
    for method in METHODS:
        t0 = time.perf_counter()
        cols = mooring_tension(str(motion), str(DESIGN), method, str(work / f"tension_{cid}_{method}.csv"))
        wall = time.perf_counter() - t0
        t = np.asarray(cols["tension_kN"])
        block["line"] = int(cols["line"]) + 1
        stats = fatigue_stats(t, fat, d_corr)
        curves[method] = stats.pop("_curves")
        block[method] = {
            "mean_kN": float(t.mean()),
            "std_kN": float(t.std()),
            "max_kN": float(t.max()),
            "min_kN": float(t.min()),
            **stats,
            "first_step_kN": float(t[1] - t[0]),  # MoorDyn starts at rest: a start-up jump shows here
            "mooring_tension_wall_s": wall,
        }
        tensions[method] = t
    ref = block["moordyn"]
    for method in METHODS:
        b = block[method]
        b["vs_moordyn"] = {
            "mean_diff_kN": b["mean_kN"] - ref["mean_kN"],
            "std_ratio": b["std_kN"] / ref["std_kN"],
            "max_diff_kN": b["max_kN"] - ref["max_kN"],
            "del_ratio": b["del_1h_kN"] / ref["del_1h_kN"],
            "damage_ratio": b["damage_1h_chain"] / ref["damage_1h_chain"],
            "rms_diff_kN": float(np.sqrt(np.mean((tensions[method] - tensions["moordyn"]) ** 2))),
        }
    c1_qs = rec["fairlead_tension_ts"] / 1e3
    block["c1_quasi_static_max_abs_diff_kN"] = float(np.abs(c1_qs - tensions["quasi-static"]).max())
    block["motion"] = {
        "surge_mean_m": float(rec["surge_ts"].mean()),
        "surge_std_m": float(rec["surge_ts"].std()),
        "pitch_std_deg": float(np.rad2deg(rec["pitch_ts"]).std()),
        "surge_velocity_at_t0_m_s": float((rec["surge_ts"][1] - rec["surge_ts"][0]) / (time_s[1] - time_s[0])),
    }
    return block, tensions, curves


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(ROOT / "benchmarks" / "results_mooring_case32.json"))
    parser.add_argument("--figures", default=str(ROOT / "docs" / "figures"))
    parser.add_argument("--work", default=None, help="keep motion and tension CSVs here (default: temporary)")
    parser.add_argument("--window-s", type=float, default=300.0, help="length of the time-series excerpt")
    args = parser.parse_args()
    start = time.perf_counter()
    design, dlc = load_design(DESIGN), load_dlc(DLC)
    fat = fatigue_options(design, dlc)["case"]
    d_corr = corroded_chain_diameter(design.mooring.chain.nominal_diameter_m, fat["corrosion_allowance"], 1.0)
    motions, c1_s = c1_motions(CASE_IDS + OTHER_WAVE_ONLY)
    result = {
        "machine": platform.processor() or platform.machine(),
        "python": platform.python_version(),
        "design": str(DESIGN.relative_to(ROOT)),
        "cases_file": str(CASES.relative_to(ROOT)),
        "settings": {
            "line": "the most loaded line at each record's mean position (per case: cases.<id>.line)",
            "duration_s": round(float(motions[CASE_IDS[0]]["time"].size * motions[CASE_IDS[0]]["time"][1]), 6),
            "dt_s": float(motions[CASE_IDS[0]]["time"][1]),
            "sn_curve": fat["curves"]["fairlead"].name,
            "m": fat["curves"]["fairlead"].m,
            "a": fat["curves"]["fairlead"].a,
            "del_reference_cycles": fat["del_reference_cycles"],
            "half_cycles": fat["half_cycles"],
            "corroded_chain_diameter_m": d_corr,
            "damage_without_r_mu": True,
            "welch_nperseg": WELCH_SEGMENT,
        },
        "c1_run_s": c1_s,
        "cases": {},
    }
    records, cycles = [], []
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(args.work) if args.work else Path(tmp)
        work.mkdir(parents=True, exist_ok=True)
        for cid in CASE_IDS + OTHER_WAVE_ONLY:
            block, tensions, curves = run_case(cid, motions[cid], work, fat, d_corr)
            result["cases"][cid] = block
            if cid not in CASE_IDS:
                continue
            time_s = motions[cid]["time"]
            fs = 1.0 / (time_s[1] - time_s[0])
            psd = {m: welch(t, fs=fs, nperseg=WELCH_SEGMENT, detrend="constant")[1] for m, t in tensions.items()}
            freq = welch(tensions["moordyn"], fs=fs, nperseg=WELCH_SEGMENT)[0]
            window = peak_window(time_s, tensions["moordyn"], args.window_s)
            block["plot_window_s"] = list(window)
            title = f"case {cid}: {load_cases(CASES).cases[cid].description}"
            records.append(TensionRecords(title, time_s, tensions, freq, psd, window))
            cycles.append(
                CycleCurves(title, {m: c[0] for m, c in curves.items()}, {m: c[1] for m, c in curves.items()})
            )
    figs = Path(args.figures)
    plot_tension_methods(figs / "mooring_case32_tension.png", records)
    plot_cycle_methods(figs / "mooring_case32_cycles.png", cycles)
    result["figures"] = ["docs/figures/mooring_case32_tension.png", "docs/figures/mooring_case32_cycles.png"]
    result["total_s"] = time.perf_counter() - start
    Path(args.out).write_text(json.dumps(result, indent=2) + "\n")
    for cid, block in result["cases"].items():
        for method in METHODS:
            b = block[method]
            print(
                f"case {cid} {method:>12}: mean {b['mean_kN']:7.1f} std {b['std_kN']:6.2f} max {b['max_kN']:7.1f} kN, "
                f"DEL {b['del_1h_kN']:6.2f} kN, D_1h {b['damage_1h_chain']:.3e} ({b['mooring_tension_wall_s']:.2f} s)"
            )
    print(f"total {result['total_s']:.1f} s -> {args.out}")


if __name__ == "__main__":
    main()
