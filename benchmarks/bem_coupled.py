"""C1 with Capytaine against C1 with the BEM surrogate on the wind + wave cases (the paper's Table 9), one core.

Run ``.venv/bin/python benchmarks/bem_coupled.py``. Cases 3.1, 3.2, 3.3 of ``cases/verification.yaml``
run on ``inputs/oc3_9radii.yaml`` twice: once with ``hydro.solver`` set to ``capytaine`` (fresh, empty
BEM cache) and once set to ``surrogate`` (no fallback, so an out-of-domain query fails instead of
silently solving Capytaine). The solver is overridden on the loaded design object. Signed relative
differences (surrogate - Capytaine) / Capytaine of the 1 h standard deviations (keys of
``summary.json``) are written to ``benchmarks/results_bem_coupled.json`` and
``docs/bem_coupled_check.md``, with an attribution: the chain rerun on Capytaine's coefficients with one
group (A, B, X, or B11 at the lowest frequency) taken from the surrogate. Not a test.
"""

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS", "NUMEXPR_NUM_THREADS"):
    os.environ[_var] = "1"  # one core, set before numpy loads

import argparse  # noqa: E402
import contextlib  # noqa: E402
import json  # noqa: E402
import platform  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402
from unittest import mock  # noqa: E402

import numpy as np  # noqa: E402
from machine import cpu_name  # noqa: E402  (benchmarks/machine.py, beside this script)

from fowt_mdao.components.bem import bem_variables, read_bem_inputs  # noqa: E402
from fowt_mdao.config import load_cases, load_design  # noqa: E402
from fowt_mdao.config.schema import Design  # noqa: E402
from fowt_mdao.model import build_problem  # noqa: E402
from fowt_mdao.options import case_group_name  # noqa: E402
from fowt_mdao.physics.hydro_coefficients import HydroCoefficients  # noqa: E402
from fowt_mdao.registry import disciplines  # noqa: E402
from fowt_mdao.surrogates.bem_surrogate import BemPredictor  # noqa: E402
from fowt_mdao.workflows import SUMMARY_SERIES, Timer, run_problem  # noqa: E402  (summary.json's keys and scales)

ROOT = Path(__file__).resolve().parents[1]
DESIGN = ROOT / "inputs" / "oc3_9radii.yaml"
CASES = ROOT / "cases" / "verification.yaml"
CASE_IDS = ("3.1", "3.2", "3.3")
KEYS = ("surge_m", "heave_m", "pitch_deg", "nacelle_acc_ms2", "fairlead_tension_kN", "tower_base_my_MNm")
LABELS = ("surge", "heave", "pitch", "nac. acc.", "fairlead T", "tower-base My")
TARGET_PCT = 3.0
PAPER_PCT = {  # Table 9, same order as KEYS
    "3.1": (1.00, 0.52, 0.08, -2.25, 1.24, -0.38),
    "3.2": (1.37, -2.77, -0.15, -4.27, 1.71, -0.39),
    "3.3": (1.39, -0.99, 0.03, -3.23, 2.00, -0.38),
}


def with_solver(design: Design, solver: str) -> Design:
    """The design with ``hydro.solver`` replaced (surrogate without fallback)."""
    update = {"solver": solver} | ({"fallback": "none"} if solver == "surrogate" else {})
    return design.model_copy(update={"hydro": design.hydro.model_copy(update=update)})


def run_c1(
    design: Design, cases, case_ids: tuple[str, ...], cache_dir: str, hydro: HydroCoefficients | None = None
) -> dict:
    """Run C1 on the cases; the std and mean of each summary key, the BEM coefficients and the timings.

    With ``hydro``, the surrogate solver is run with its prediction replaced by ``hydro`` (attribution).
    """
    timer = Timer(len(case_ids), echo=lambda _: None)
    if hydro is not None:
        design = with_solver(design, "surrogate")
    with (
        mock.patch.object(BemPredictor, "predict", lambda *_: hydro) if hydro is not None else contextlib.nullcontext()
    ):
        prob = build_problem(design, cases, list(case_ids), model="C1", cache_dir=cache_dir, progress=timer)
        t0 = time.perf_counter()
        run_problem(prob, timer)
        total = time.perf_counter() - t0
    out = {
        "disciplines": disciplines(design, "C1"),
        "timing_s": {"run": total, "design_hydrostatics_and_bem": timer.seconds["design"]},
        "cases": {},
    }
    for cid in case_ids:
        base = f"cases.{case_group_name(cid)}."
        series = {k: np.asarray(prob.get_val(base + SUMMARY_SERIES[k][0])) * SUMMARY_SERIES[k][1] for k in KEYS}
        omega, psd = np.asarray(prob.get_val(base + "omega")), np.asarray(prob.get_val(base + "psd_surge"))
        out["cases"][cid] = {
            "std": {k: float(v.std()) for k, v in series.items()},
            "mean": {k: float(v.mean()) for k, v in series.items()},
            "surge_psd_peak_rad_s": float(omega[np.argmax(psd)]),
        }
    n_bem = len(design.hydro.omega_rad_s)
    out["bem"] = read_bem_inputs({name: np.asarray(prob.get_val(name)) for name, *_ in bem_variables(n_bem)})
    return out


def coefficient_differences(ref: HydroCoefficients, sur: HydroCoefficients) -> dict:
    """Per BEM coefficient on the design grid: max |difference| over max |Capytaine| (%), and where."""
    pairs = {"11": (0, 0), "15": (0, 2), "33": (1, 1), "55": (2, 2)}
    series = {f"A{t}": (ref.added_mass[:, i, j], sur.added_mass[:, i, j]) for t, (i, j) in pairs.items()}
    series |= {f"B{t}": (ref.damping[:, i, j], sur.damping[:, i, j]) for t, (i, j) in pairs.items()}
    series |= {f"X{2 * i + 1}": (ref.excitation[:, i], sur.excitation[:, i]) for i in range(3)}
    out = {}
    for name, (r, s) in series.items():
        diff = np.abs(s - r)
        k = int(np.argmax(diff))
        out[name] = {
            "max_diff_pct_of_peak": float(100 * diff[k] / np.abs(r).max()),
            "at_omega": float(ref.omega[k]),
            "capytaine": [float(r[k].real), float(r[k].imag)] if np.iscomplexobj(r) else float(r[k]),
            "surrogate": [float(s[k].real), float(s[k].imag)] if np.iscomplexobj(s) else float(s[k]),
        }
    for name in ("B11", "B33"):  # negative radiation damping violates passivity
        b = series[name][1]
        out[name]["surrogate_negative_at_omega"] = [float(w) for w in ref.omega[b < 0]]
    return out


def _hybrid(cap: HydroCoefficients, sur: HydroCoefficients, swap: str) -> HydroCoefficients:
    """Capytaine's coefficients with the group ``swap`` taken from the surrogate."""
    a, b, x = cap.added_mass.copy(), cap.damping.copy(), cap.excitation.copy()
    if swap == "A":
        a = sur.added_mass.copy()
    elif swap == "B":
        b = sur.damping.copy()
    elif swap == "X":
        x = sur.excitation.copy()
    elif swap == "B11_lowest":
        b[0, 0, 0] = sur.damping[0, 0, 0]
    return HydroCoefficients(omega=cap.omega, added_mass=a, damping=b, excitation=x, added_mass_inf=cap.added_mass_inf)


SWAPS = {
    "A": "all added mass",
    "B": "all radiation damping",
    "X": "all excitation",
    "B11_lowest": "B11 at the lowest BEM frequency only",
}


def attribution(design: Design, cases, cap: HydroCoefficients, sur: HydroCoefficients, cache_dir: str) -> dict:
    """Relative std differences (%) when only one coefficient group comes from the surrogate.

    The surrogate path of the chain is fed Capytaine's coefficients with one group replaced (a
    patched :meth:`BemPredictor.predict`), so the difference each group causes is isolated.
    """
    ref = run_c1(design, cases, CASE_IDS, cache_dir, hydro=cap)["cases"]
    out = {}
    for swap in SWAPS:
        got = run_c1(design, cases, CASE_IDS, cache_dir, hydro=_hybrid(cap, sur, swap))["cases"]
        out[swap] = {c: {k: 100 * (got[c]["std"][k] / ref[c]["std"][k] - 1) for k in KEYS} for c in CASE_IDS}
    return out


def _table(rows: dict[str, dict[str, float]], first: str) -> list[str]:
    """Markdown rows of signed percentages, one per key of ``rows``."""
    out = [f"| {first} | " + " | ".join(LABELS) + " |", "|---" * (len(LABELS) + 1) + "|"]
    return out + [f"| {name} | " + " | ".join(f"{row[k]:+.2f}" for k in KEYS) + " |" for name, row in rows.items()]


def remarks(res: dict) -> list[str]:
    """Remarks for the doc, every number taken from the results."""
    rel, coef, att = res["relative_difference_pct"], res["bem_coefficient_difference"], res["attribution_pct"]
    low, peaks = res["b11_lowest"], res["surge_psd_peak_rad_s_capytaine"]
    c = max(CASE_IDS, key=lambda cid: abs(rel[cid]["fairlead_tension_kN"]))
    a33, x3 = coef["A33"], coef["X3"]
    heave = max(abs(rel[cid]["heave_m"]) for cid in CASE_IDS)
    keys = ("surge_m", "fairlead_tension_kN")
    closest = min(SWAPS, key=lambda s: sum(abs(att[s][c][k] - rel[c][k]) for k in keys))

    negative = {n: ", ".join(f"{w:g}" for w in coef[n]["surrogate_negative_at_omega"]) for n in ("B33", "B11")}
    passive = (
        "the surrogate's radiation damping is nowhere negative (Haskind's, from its excitation)"
        if not any(negative.values())
        else f"the surrogate's radiation damping is negative (not passive) for B33 at ω = {negative['B33'] or 'none'} "
        f"rad/s and for B11 at {negative['B11'] or 'none'} rad/s"
    )

    return [
        f"- Surge and fairlead tension: in case {c} the surrogate moves them by {rel[c]['surge_m']:+.2f} % and "
        f"{rel[c]['fairlead_tension_kN']:+.2f} %; of the single groups, {SWAPS[closest].lower()} comes closest "
        f"({att[closest][c]['surge_m']:+.2f} % and {att[closest][c]['fairlead_tension_kN']:+.2f} %). B11 at the "
        f"lowest BEM frequency ({low['omega']:g} rad/s) alone gives {att['B11_lowest'][c]['surge_m']:+.2f} % and "
        f"{att['B11_lowest'][c]['fairlead_tension_kN']:+.2f} %: Capytaine has B11 = {low['capytaine']:.3g} N s/m "
        f"there, the surrogate {low['surrogate']:.3g} N s/m. The surge spectrum peaks at "
        f"{', '.join(f'{peaks[k]:.3f}' for k in CASE_IDS)} rad/s (cases {', '.join(CASE_IDS)}), below the lowest BEM "
        f"frequency, where the chain interpolates B linearly from 0 at ω = 0 through B({low['omega']:g} rad/s), so an "
        "error in that one number, small in range-normalised terms, is added to the 1e5 N s/m additional damping "
        "exactly where the wind-driven surge response is.",
        f"- The larger coefficient errors barely show in these cases: A33 is {a33['surrogate']:.3g} against "
        f"{a33['capytaine']:.3g} kg at {a33['at_omega']:g} rad/s; |X3| at {x3['at_omega']:g} rad/s is "
        f"{abs(complex(*x3['surrogate'])):.3g} against {abs(complex(*x3['capytaine'])):.3g} N/m (long-wave limit "
        f"ρ g A_wp = {res['rho_g_awp_N_per_m']:.3g} N/m); {passive}. Heave is damped "
        "mainly by the 1.3e5 N s/m additional damping, the wind seas (Tp 7.5-8.1 s) excite little long-wave heave "
        f"and the added mass is small against the heave mass, so the heave std moves by at most {heave:.2f} % here; "
        "in swell (Tp 16-32 s) these errors would matter more (not checked here).",
        "- The design lies inside the training domain (draft 120 m is its upper edge, the 3.25 m waterline radius "
        "is near its lower edge, radii 4.7 m and 3.25 m lie between the dataset's 1 m lattice steps), so this is "
        "interpolation; an almost uniform column is also atypical of the dataset's randomly drawn radii.",
        "- Both runs use the same seed and random phases, so the differences are due to the coefficients alone. "
        "Our signs differ from the paper's Table 9 (another surrogate with other errors); only magnitudes compare.",
    ]


def markdown(res: dict) -> str:
    """``docs/bem_coupled_check.md``: what was compared, the table, remarks, how to regenerate."""
    rel, t = res["relative_difference_pct"], res["timing_s"]
    misses = [(c, k, rel[c][k]) for c in CASE_IDS for k in KEYS if abs(rel[c][k]) >= TARGET_PCT]
    worst = max(((c, k, rel[c][k]) for c in CASE_IDS for k in KEYS), key=lambda x: abs(x[2]))
    if misses:
        verb = "misses" if len(misses) == 1 else "miss"
        verdict = f"{len(misses)} of the 18 differences {verb} the {TARGET_PCT:g} % target: " + ", ".join(
            f"`{k}` in case {c} ({v:+.2f} %)" for c, k, v in misses
        )
        ok = sorted({abs(rel[c][k]) for c in CASE_IDS for k in KEYS} - {abs(v) for *_, v in misses})
        verdict += f"; the other {18 - len(misses)} are at most {ok[-1]:.2f} % in magnitude."
    else:
        verdict = (
            f"All 18 differences are below {TARGET_PCT:g} %; the largest is {worst[2]:+.2f} % ({worst[1]}, {worst[0]})."
        )
    std_rows = [
        f"| {c} | {solver} | " + " | ".join(f"{res['std'][solver][c][k]:.4g}" for k in KEYS) + " |"
        for c in CASE_IDS
        for solver in ("capytaine", "surrogate")
    ]
    coef = res["bem_coefficient_difference"]
    att = {f"{SWAPS[s]}, {c}": res["attribution_pct"][s][c] for s in SWAPS for c in CASE_IDS}
    return "\n".join(
        [
            "# C1 with the BEM surrogate against C1 with Capytaine (paper Table 9)",
            "",
            "Generated by `benchmarks/bem_coupled.py`; all numbers also in `benchmarks/results_bem_coupled.json`.",
            "",
            "## What was compared",
            "",
            "The C1 chain (statics, Borgman-linearised frequency-domain dynamics, 1 h time series, quasi-static "
            f"fairlead tension of the most loaded line, tower-base My) on `{res['design']}` (the reference spar "
            f"redefined by nine radii equally spaced along the draft), wind + wave cases {', '.join(CASE_IDS)} of "
            f"`{res['cases_file']}`, run twice with everything equal except `hydro.solver` (overridden on the "
            f"loaded design): `capytaine` (empty BEM cache) and `surrogate` (`{res['surrogate_model']}`, no "
            f"fallback). Same {res['n_bem_frequencies']} BEM frequencies, seed and aero table. Entries are "
            "signed relative differences of the 1 h standard deviations, 100 (surrogate - Capytaine) / "
            f"Capytaine in %, keys as in `summary.json` ({', '.join(f'`{k}`' for k in KEYS)}). Target: every "
            f"magnitude below {TARGET_PCT:g} %.",
            "",
            "## Result",
            "",
            *_table(rel, "case"),
            "",
            verdict,
            "",
            "The paper's Table 9 (its own model and surrogate; magnitudes comparable, not the values):",
            "",
            *_table(res["paper_table9_pct"], "case"),
            "",
            "Standard deviations (units of the keys):",
            "",
            "| case | hydro | " + " | ".join(LABELS) + " |",
            "|---" * (len(LABELS) + 2) + "|",
            *std_rows,
            "",
            "Where the differences come from: Capytaine's coefficients with one group taken from the surrogate "
            "(through the surrogate path of the chain), relative std differences in %:",
            "",
            *_table(att, "surrogate group, case"),
            "",
            "Largest coefficient difference on the design's BEM grid, |surrogate - Capytaine| over the "
            "coefficient's peak |value|, and the frequency where it occurs [rad/s]:",
            "",
            "| " + " | ".join(coef) + " |",
            "|---" * len(coef) + "|",
            "| " + " | ".join(f"{v['max_diff_pct_of_peak']:.1f} % (ω {v['at_omega']:g})" for v in coef.values()) + " |",
            "",
            f"Run time of the three cases on one core ({res['machine']}, 1-min load average "
            f"{res['load_average_start_end'][0]:.2f} at the start, {res['load_average_start_end'][1]:.2f} at the "
            f"end): Capytaine {t['capytaine']['run']:.1f} s "
            f"(of which hydrostatics + BEM {t['capytaine']['design_hydrostatics_and_bem']:.1f} s, including the "
            f"one-off Green-function tabulation), surrogate {t['surrogate']['run']:.2f} s (hydrostatics + BEM "
            f"step {t['surrogate']['design_hydrostatics_and_bem'] * 1e3:.1f} ms; `benchmarks/bem_inference.py` "
            "times the prediction alone).",
            "",
            "## Remarks",
            "",
            *res["remarks"],
            "",
            "## Regenerate",
            "",
            "```bash",
            ".venv/bin/python benchmarks/bem_coupled.py   # about half a minute on one core",
            "```",
            "",
            "`tests/regression/test_bem_coupled.py` (in the default suite, one Capytaine solve) repeats case "
            "3.2 both ways and holds each std difference at its measured value plus a quarter, at least 0.1 %.",
            "",
        ]
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", default=str(ROOT / "benchmarks" / "results_bem_coupled.json"))
    parser.add_argument("--doc", default=str(ROOT / "docs" / "bem_coupled_check.md"))
    args = parser.parse_args()
    load_start = os.getloadavg()[0]
    design, cases = load_design(DESIGN), load_cases(CASES)
    with tempfile.TemporaryDirectory() as cache:
        runs = {s: run_c1(with_solver(design, s), cases, CASE_IDS, cache) for s in ("capytaine", "surrogate")}
        ref, sur = runs["capytaine"], runs["surrogate"]
        att = attribution(design, cases, ref["bem"], sur["bem"], cache)
    std = {s: {c: runs[s]["cases"][c]["std"] for c in CASE_IDS} for s in runs}
    mean = {s: {c: runs[s]["cases"][c]["mean"] for c in CASE_IDS} for s in runs}
    peaks = {c: ref["cases"][c]["surge_psd_peak_rad_s"] for c in CASE_IDS}
    env, r_wl = design.environment, design.platform.hull.radii_m[-1]
    res = {
        "design": str(DESIGN.relative_to(ROOT)),
        "cases_file": str(CASES.relative_to(ROOT)),
        "surrogate_model": str(Path(design.hydro.surrogate_model).relative_to(ROOT)),
        "n_bem_frequencies": len(design.hydro.omega_rad_s),
        "machine": cpu_name(),
        "python": platform.python_version(),
        "threads": 1,
        "load_average_start_end": [load_start, os.getloadavg()[0]],
        "definition": "relative_difference_pct = 100 * (surrogate - capytaine) / capytaine of the 1 h std",
        "target_pct": TARGET_PCT,
        "std": std,
        "mean": mean,
        "relative_difference_pct": {
            c: {k: 100 * (std["surrogate"][c][k] / std["capytaine"][c][k] - 1) for k in KEYS} for c in CASE_IDS
        },
        "paper_table9_pct": {c: dict(zip(KEYS, v)) for c, v in PAPER_PCT.items()},
        "bem_coefficient_difference": coefficient_differences(ref["bem"], sur["bem"]),
        "b11_lowest": {
            "omega": float(ref["bem"].omega[0]),
            "capytaine": float(ref["bem"].damping[0, 0, 0]),
            "surrogate": float(sur["bem"].damping[0, 0, 0]),
        },
        "surge_psd_peak_rad_s_capytaine": peaks,
        "rho_g_awp_N_per_m": env.rho_water_kg_m3 * env.gravity_m_s2 * np.pi * r_wl**2,
        "attribution_pct": att,
        "attribution_swaps": SWAPS,
        "disciplines": {s: runs[s]["disciplines"] for s in runs},
        "timing_s": {s: runs[s]["timing_s"] for s in runs},
    }
    res["all_below_target"] = all(
        abs(v) < TARGET_PCT for row in res["relative_difference_pct"].values() for v in row.values()
    )
    res["remarks"] = remarks(res)
    Path(args.out).write_text(json.dumps(res, indent=2) + "\n")
    text = markdown(res)
    Path(args.doc).write_text(text)
    print(text)


if __name__ == "__main__":
    main()
