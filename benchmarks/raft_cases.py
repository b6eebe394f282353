"""Peer comparison: RAFT (``openraft`` 2.0.4) against fowt_mdao on the 12 verification cases.

RAFT OC3-Hywind (``benchmarks/data/raft_OC3spar.yaml``) with our mooring (line headings, chain and its
buoyancy diameter), RNA mass and CG, operating-point table, platform mass and drag coefficient, its own
NREL 5 MW rotor (``aeroServoMod`` 1), strip theory and a 0.001 Hz grid runs the 12 cases in one timed
``analyzeCases``; the markdown puts it beside fowt_mdao's ``summary.json``, comparing the tension of
the line that our summary names per case (``loaded_line``). From the repository root, with
``RAFT_PYTHON`` the python of a virtualenv with ``openraft==2.0.4 pyyaml``::

    .venv/bin/fowt-mdao run cases/verification.yaml --design inputs/oc3_reference.yaml --out /tmp/ours
    $RAFT_PYTHON benchmarks/raft_cases.py --ours /tmp/ours/summary.json \
        --out docs/peer_raft.md --json benchmarks/results_raft_cases.json
"""

from __future__ import annotations

import argparse
import copy
import json
import os
import platform
import statistics
import sys
import tempfile
import time
from importlib import metadata
from pathlib import Path
from typing import Any

import numpy as np
import yaml

sys.path.insert(0, str(Path(__file__).resolve().parent))
from raft_peer import (  # noqa: E402
    DEFAULT_YAML,
    DESIGN_YAML,
    REPO_ROOT,
    apply_rna,
    build_design,
    load_ours,
    most_loaded,
    silenced,
    studless_chain,
)

CASES_YAML = REPO_ROOT / "cases" / "verification.yaml"
QUANTITIES = (  # (summary.json key, RAFT metric, scale to our unit, label)
    ("surge_m", "surge", 1.0, "surge [m]"),
    ("heave_m", "heave", 1.0, "heave [m]"),
    ("pitch_deg", "pitch", 1.0, "pitch [deg]"),
    ("fairlead_tension_kN", "Tmoor", 1e-3, "T loaded line [kN]"),
    ("tower_base_my_MNm", "Mbase", 1e-6, "My base [MNm]"),
)
LABELS = {q[0]: q[3] for q in QUANTITIES}
KEY_MY = "tower_base_my_MNm"
STATIC_TEXT = {
    "wind_wave_std": "Without turbulent rotor excitation RAFT's std is the wave-frequency response only, while ours "
    "adds the turbulence-driven low-frequency response that dominates surge, pitch, heave and tension (My least).",
    "swell_heave": "Tp 32 s puts the wave peak on the heave resonance (0.032 Hz), where RAFT has neither radiation "
    "damping nor the OC3 additional heave damping (1.3e5 N s/m) of ours, only linearised keel end drag.",
}
SHAFT_TILT_DEG = 5.0  # inputs/nrel5mw_rotor.yaml, for our rotor-force inclination in the notes
# below these magnitudes (both models) a relative difference is not meaningful
FLOORS = {"surge_m": 0.05, "heave_m": 0.005, "pitch_deg": 0.02, "fairlead_tension_kN": 2.0, "tower_base_my_MNm": 1.0}
DOF6 = ("surge_m", "sway_m", "heave_m", "roll_rad", "pitch_rad", "yaw_rad")
CASE_KEYS = "wind_speed wind_heading turbulence turbine_status yaw_misalign wave_spectrum wave_period".split()
CASE_KEYS += ["wave_height", "wave_heading", "wave_gamma"]


def case_rows(cases: dict[str, dict[str, Any]]) -> list[list[Any]]:
    """RAFT case rows (order of :data:`CASE_KEYS`) from ``cases/verification.yaml`` entries.

    ``wave_gamma`` 0 lets RAFT apply its IEC rule; wind-only cases get ``wave_spectrum`` 'still'.
    """
    rows = []
    for case in cases.values():
        wind = float(case.get("wind_speed_m_s") or 0.0)
        hs = float(case.get("hs_m") or 0.0)
        status = "operating" if wind > 0 else "parked"
        spectrum = "JONSWAP" if hs > 0 else "still"
        ti = float(case.get("turbulence_intensity") or 0.0)
        rows.append([wind, 0.0, ti, status, 0.0, spectrum, float(case.get("tp_s") or 10.0), hs, 0.0, 0.0])
    return rows


def rotor_table(ours: dict[str, Any]) -> dict[str, Any] | None:
    """Our rotor file's operating-point table as RAFT ``wt_ops``, or None when ours solves the schedule."""
    rotor = yaml.safe_load((DESIGN_YAML.parent / ours["turbine"]["rotor_file"]).read_text(encoding="utf-8"))
    if rotor.get("control", {}).get("operating_point", "table") != "table":
        return None
    ops = rotor["operating_points"]
    return {
        "v": [float(v) for v in ops["wind_speed_m_s"]],
        "pitch_op": [float(v) for v in ops["pitch_deg"]],
        "omega_op": [float(v) for v in ops["rotor_speed_rpm"]],
    }


def build_cases_design(raft_yaml: Path, ours: dict[str, Any], cases: dict[str, Any], min_freq: float) -> dict:
    """RAFT design: the reference OC3 input (``raft_yaml``) with our design's mooring, RNA, operating-point
    table and spar drag coefficient (``ours``), ``aeroServoMod`` 1, the ``cases`` and a ``min_freq`` [Hz] grid step.
    """
    design = build_design(raft_yaml, ours, min_freq, 0.4, 1.0, 8.0, 0.0, 1)
    design["turbine"]["aeroServoMod"] = 1  # CCBlade loads and dT/dU damping, no control loop
    table = rotor_table(ours)
    if table is not None:
        design["turbine"]["wt_ops"] = table
    design["platform"]["members"][0]["Cd"] = ours["platform"]["drag_coefficient"]
    design["cases"] = {"keys": CASE_KEYS, "data": case_rows(cases)}
    return design


def tune_ballast(design: dict[str, Any], target_mass: float) -> dict[str, float]:
    """Scale the spar ballast density in ``design`` so RAFT's platform mass is ``target_mass`` [kg].

    Returns the platform mass and CG height before and after and the ballast densities.
    """
    import raft

    def platform_mass(d: dict[str, Any]) -> tuple[float, float, float]:
        with silenced():
            model = raft.Model(copy.deepcopy(d))
            model.analyzeUnloaded()
        fowt = model.fowtList[0]
        return float(fowt.m_sub), float(fowt.rCG_sub[2]), float(fowt.m_ballast.sum())

    spar = design["platform"]["members"][0]
    m0, zcg0, mb = platform_mass(design)
    rho0 = float(spar["rho_fill"][0])
    spar["rho_fill"][0] = rho0 * (mb - (m0 - target_mass)) / mb
    m1, zcg1, _ = platform_mass(design)
    keys = ("mass0_kg", "cg0_z_m", "mass_kg", "cg_z_m", "rho_fill0", "rho_fill")
    return dict(zip(keys, (m0, zcg0, m1, zcg1, rho0, spar["rho_fill"][0]), strict=True))


def raft_line_index(fowt: Any, headings_deg: list[float]) -> list[int]:
    """RAFT (MoorPy ``lineList``) index of each of our lines, matched by the anchor (end A) heading."""
    raft_headings = [float(np.degrees(np.arctan2(line.rA[1], line.rA[0]))) for line in fowt.ms.lineList]
    index = []
    for h in headings_deg:
        gap = [abs((rh - h + 180.0) % 360.0 - 180.0) for rh in raft_headings]
        k = int(np.argmin(gap))
        if gap[k] > 1e-6:
            raise RuntimeError(f"no RAFT line anchored at {h} deg (RAFT anchors at {raft_headings} deg)")
        index.append(k)
    return index


def run_raft(design: dict[str, Any], names: list[str], lines: dict[str, int], repeats: int) -> dict[str, Any]:
    """Build the RAFT model, time ``analyzeCases`` over all cases and collect metrics.

    Parameters
    ----------
    design : dict
        RAFT design with all cases.
    names : list of str
        Case names, in row order.
    lines : dict of str to int
        Per case, the 1-based number of our line whose tension is compared (our ``loaded_line``).
    repeats : int
        Timed ``analyzeCases`` calls (the median is reported).

    Returns
    -------
    dict
        ``timing_s``, per-case ``mean``/``std`` in our units, the line compared, RAFT's most loaded line,
        RAFT's rotor force and lever arms.
    """
    import raft

    captured: list[dict[str, Any]] = []
    setups, times = [], []
    for _ in range(repeats):  # a fresh model each time: a reused one keeps the last rotor load for parked cases
        captured.clear()
        with tempfile.TemporaryDirectory(prefix="raft_bem_") as mesh_dir:
            t0 = time.perf_counter()
            with silenced():
                model = raft.Model(copy.deepcopy(design))
                model.analyzeUnloaded()
            setups.append(time.perf_counter() - t0)
            fowt = model.fowtList[0]
            rotor, save = fowt.rotorList[0], fowt.saveTurbineOutputs
            # body-frame RNA CG and hub before any case yaws the rotor (``r_CG_rel`` etc. follow the platform)
            r_cg = np.asarray(rotor.r_rel) + np.asarray(rotor.q_rel) * rotor.xCG_RNA
            r_hub = np.asarray(rotor.r_rel) + np.asarray(rotor.q_rel) * rotor.overhang

            def save_and_capture(results: dict, case: dict, fowt=fowt, rotor=rotor, save=save) -> None:
                save(results, case)
                f_exc = fowt.f_aero[0, :, 0]
                std_exc = float(np.sqrt(np.sum(abs(f_exc) ** 2) / 2))
                z_raft = (rotor.nodeList[0].r0[2], rotor.r_rel[2], fowt.memberList[fowt.nplatmems].rA[2])
                xi0 = {d: float(v) for d, v in zip(DOF6, fowt.Xi0, strict=True)}
                captured.append({"f0": rotor.f0.copy(), "exc": std_exc, "z": z_raft, "xi0": xi0})

            fowt.saveTurbineOutputs = save_and_capture
            t1 = time.perf_counter()
            with silenced():
                model.analyzeCases(display=0, meshDir=mesh_dir)
            times.append(time.perf_counter() - t1)
    n_lines = len(fowt.ms.lineList)
    headings = [
        round(float(np.degrees(np.arctan2(p["location"][1], p["location"][0]))) % 360.0, 9)
        for p in design["mooring"]["points"]
        if p["type"] == "fixed"
    ]
    line_index = raft_line_index(fowt, headings)
    m_turb = fowt.mtower[0] + rotor.mRNA
    z_base = float(design["turbine"]["tower"]["rA"][2])  # tower base in the body frame
    # weight moment of the RNA CG offset about the tower base, absent from RAFT's mean Mbase
    rna_w = float(rotor.mRNA * fowt.g * r_cg[0]) / 1e6
    out: dict[str, Any] = {"cases": {}}
    for i, name in enumerate(names):
        met = model.results["case_metrics"][i][0]
        mean, std = {}, {}
        k = line_index[lines[name] - 1]  # RAFT lineList index of our loaded line
        for key, raft_key, scale, _ in QUANTITIES:
            avg, sd = met[f"{raft_key}_avg"], met[f"{raft_key}_std"]
            if raft_key == "Tmoor":  # line ends: anchors 0..n-1, fairleads n..2n-1
                avg, sd = avg[n_lines + k], sd[n_lines + k]
            elif np.ndim(avg):
                avg, sd = avg[0], sd[0]
            mean[key], std[key] = float(avg) * scale, float(sd) * scale
        f0, (z_node, z_rna, z_base_raft) = captured[i]["f0"], captured[i]["z"]  # RAFT's arm: tower+RNA CG height
        h_arm = float((fowt.rCG_tow[0][2] * fowt.mtower[0] + z_rna * rotor.mRNA) / m_turb - z_base_raft)
        t_fair = [float(met["Tmoor_avg"][n_lines + line_index[j]]) for j in range(n_lines)]  # our line order
        out["cases"][name] = {
            "mean": mean,
            "std": std,
            "line": {"number": lines[name], "heading_deg": headings[lines[name] - 1], "raft_line_index": k},
            "raft_most_loaded_line": most_loaded(t_fair, headings) + 1,
            "fairlead_tension_mean_kN": [t / 1e3 for t in t_fair],
            "rotor_fx_kN": float(f0[0]) / 1e3,
            "rotor_fz_kN": float(f0[2]) / 1e3,
            "unused_rotor_excitation_std_kN": captured[i]["exc"] / 1e3,
            "lever_arm_m": {"h_arm": h_arm, "raft": float(z_node - h_arm), "hub": float(z_node - z_base)},
            "my_mean_hub_arm_MNm": mean["tower_base_my_MNm"] + float(f0[0]) * (h_arm - z_base) / 1e6,
            "my_rna_offset_weight_MNm": rna_w,
            "my_mean_corrected_MNm": mean["tower_base_my_MNm"] + float(f0[0]) * (h_arm - z_base) / 1e6 + rna_w,
            "rotor_f0": [float(v) for v in f0],
            "mean_offsets_all_dof": captured[i]["xi0"],
        }
    out["timing_s"] = {"setup": statistics.median(setups), "analyze_cases": statistics.median(times), "runs": times}
    out["lever_arm_m"] = max(out["cases"].values(), key=lambda c: c["rotor_fx_kN"])["lever_arm_m"]  # at rated
    out["n_freq"] = int(len(model.w))
    out["line_headings_deg"] = headings
    out["raft_line_index"] = line_index
    out["rna_cg_m"] = [float(v) for v in r_cg]
    out["hub_m"] = [float(v) for v in r_hub]
    out["c33_N_m"] = float(fowt.C_hydro[2, 2])
    return out


def iec_gamma(hs: float, tp: float) -> float:
    """JONSWAP gamma of RAFT's ``JONSWAP`` when ``Gamma`` is 0 (IEC 61400-3 rule)."""
    x = tp / np.sqrt(hs)
    return 5.0 if x <= 3.6 else 1.0 if x >= 5.0 else float(np.exp(5.75 - 1.15 * x))


def rel(raft_val: float, our_val: float, floor: float) -> float | None:
    """Relative difference RAFT/ours - 1 (ours replaced by +-``floor`` when smaller), or None when both are
    below ``floor``.
    """
    if max(abs(raft_val), abs(our_val)) < floor:
        return None
    return (raft_val - our_val) / (our_val if abs(our_val) >= floor else np.copysign(floor, our_val))


def classify(case: str, key: str, stat: str) -> str:
    """Group of a > 20 % difference; each group gets one explanation sentence."""
    if case.startswith("2") and stat == "std":
        return "wind_std"
    if case.startswith("3") and stat == "std":
        return "wind_wave_std"
    if stat == "mean":
        return "my_mean" if key == "tower_base_my_MNm" else "rated_mean"
    return "swell_heave" if key == "heave_m" else "swell"


def explain(group: str, cases: list[str], ours: dict, raft_res: dict, keys: list[str] | None = None) -> str:
    """One-sentence explanation of the > 20 % differences of ``group`` in ``cases`` (quantities ``keys``)."""
    oc, rc_ = ours["cases"], raft_res["cases"]
    arms = raft_res["lever_arm_m"]
    if group == "my_mean":
        w_rna = rc_[cases[0]]["my_rna_offset_weight_MNm"]
        fixed = {c: rc_[c]["my_mean_corrected_MNm"] for c in cases}
        moved = ", ".join(f"{c} {v:.2f} ({v / oc[c]['mean'][KEY_MY] - 1:+.0%})" for c, v in fixed.items())
        wind = [c for c in cases if abs(rc_[c]["rotor_fx_kN"]) > 0]
        arm_text = (
            f"takes that moment about a point {arms['h_arm']:.1f} m (the tower+RNA CG height above the "
            f"tower base) above the waterline, i.e. a thrust lever arm of {arms['raft']:.1f} m instead of "
            f"{arms['hub']:.1f} m to the tower base, has no tower drag, and "
            if wind
            else ""
        )
        return (
            f"RAFT's mean tower-base My, m_turbine g h_arm sin(pitch) plus the rotor load's moment, {arm_text}leaves "
            f"out the weight moment of the RNA CG offset (m_RNA g x_CG = {w_rna:.2f} MNm); with "
            + ("the rotor force moved to the base and " if wind else "")
            + f"that moment added its mean My would be {moved} MNm (vs ours)"
            + (", the rest being the thrust difference." if wind else ".")
        )
    if group == "rated_mean":
        c, r = cases[0], rc_[cases[0]]
        incl_o = SHAFT_TILT_DEG + oc[c]["mean"]["pitch_deg"]
        fz_o = -oc[c]["mean"]["aero_thrust_kN"] * np.sin(np.radians(incl_o))
        incl_r = np.degrees(np.arctan2(-r["rotor_fz_kN"], r["rotor_fx_kN"]))
        return (
            f"Both interpolate the same operating-point table, but RAFT's rotor force (Fx {r['rotor_fx_kN']:.0f} kN "
            f"at {incl_r:.1f} deg, Fz {r['rotor_fz_kN']:.0f} kN) differs from ours "
            f"({oc[c]['mean']['aero_thrust_kN']:.0f} kN along the shaft at tilt + mean pitch {incl_o:.1f} deg, Fz "
            f"{fz_o:.0f} kN): the difference in downward force moves ours by ≈ "
            f"{(r['rotor_fz_kN'] - fz_o) * 1e3 / raft_res['c33_N_m']:.2f} m in heave (ΔFz/C33), the offset adds "
            "mooring set-down."
        )
    if group == "swell":
        ratio = ", ".join(
            f"{LABELS[k].split(' [')[0]} {rc_[c]['std'][k] / oc[c]['std'][k]:.1f}×"
            for c in cases[:1]
            for k in keys or []
        )
        return (
            "Tp 32 s swell excites the pitch (0.034 Hz) and surge resonances, where RAFT strip theory has no "
            "radiation damping and no OC3 additional surge damping (1e5 N s/m), so its resonant surge and pitch, and "
            "the fairlead tension and tower-base My that follow them, are larger than ours (RAFT / ours: "
            f"{ratio})."
        )
    if group == "wind_std":
        exc = ", ".join(f"{c} {rc_[c]['unused_rotor_excitation_std_kN']:.0f}" for c in cases[:4])
        return (
            "RAFT 2.0.4 computes the rotor-averaged turbulent thrust excitation (Kaimal, TI 0.14: std "
            f"{exc} kN) but the `F_rotor` response block of `Model.solveDynamics` is commented out, so all "
            "its wind-only std are exactly 0."
        )
    return STATIC_TEXT[group]


def fmt(x: float) -> str:
    """Compact number format for the table."""
    return f"{x:.3g}" if abs(x) >= 1e-3 or x == 0 else f"{x:.1e}"


def render(ours: dict, raft_res: dict, names: list[str], info: dict) -> str:
    """Render the markdown document."""
    lines = [
        "# Peer comparison: RAFT 2.0.4 vs fowt_mdao on the 12 verification cases",
        "",
        "Generated by `benchmarks/raft_cases.py` (do not edit by hand). Regenerate from the repository root:",
        "",
        "```bash",
        ".venv/bin/fowt-mdao run cases/verification.yaml --design inputs/oc3_reference.yaml --out /tmp/ours",
        "# RAFT_PYTHON: python of a venv with `pip install openraft==2.0.4 pyyaml`",
        "$RAFT_PYTHON benchmarks/raft_cases.py --ours /tmp/ours/summary.json --out docs/peer_raft.md \\",
        "    --json benchmarks/results_raft_cases.json",
        "```",
        "",
        "## Set-up",
        "",
        *[f"- {note}" for note in info["notes"]],
        "",
        "## Results",
        "",
        "Each cell is fowt_mdao / RAFT; Δ is RAFT/ours − 1 (blank where both are below "
        + ", ".join(f"{v:g}" for v in FLOORS.values())
        + " in the units of the columns, i.e. effectively zero). Bold Δ: |Δ| > 20 %, explained below.",
        "",
    ]
    diffs = []
    for stat in ("mean", "std"):
        lines += [f"### {stat}", ""]
        head = "| case | " + " | ".join(f"{q[3]} ours / RAFT | Δ" for q in QUANTITIES) + " |"
        lines += [head, "|" + "---|" * (1 + 2 * len(QUANTITIES))]
        for name in names:
            o, r = ours["cases"][name], raft_res["cases"][name]
            cells = [name]
            for key, *_ in QUANTITIES:
                ov, rv = o[stat][key], r[stat][key]
                d = rel(rv, ov, FLOORS[key])
                cells.append(f"{fmt(ov)} / {fmt(rv)}")
                if d is None:
                    cells.append("")
                elif abs(d) > 0.2:
                    cells.append(f"**{d:+.0%}**")
                    diffs.append((name, key, stat))
                else:
                    cells.append(f"{d:+.0%}")
            lines.append("| " + " | ".join(cells) + " |")
        lines.append("")
    lines += ["## Differences larger than 20 %", ""]
    groups: dict[str, list[tuple[str, str, str]]] = {}
    for name, key, stat in diffs:
        groups.setdefault(classify(name, key, stat), []).append((name, f"{stat} {LABELS[key].split(' [')[0]}", key))
    for gid, items in groups.items():
        where, what = list(dict.fromkeys(i[0] for i in items)), dict.fromkeys(i[1] for i in items)
        keys = list(dict.fromkeys(i[2] for i in items))
        lines.append(f"- **{', '.join(what)} in {', '.join(where)}**: {explain(gid, where, ours, raft_res, keys)}")
    t_o, t_r = ours["timing_s"], raft_res["timing_s"]
    per_case = sum(t_o["per_case"].values())
    lines += [
        "",
        "## Timing (same machine, " + info["machine"] + ")",
        "",
        "| | fowt_mdao | RAFT | RAFT / fowt_mdao |",
        "|---|---|---|---|",
        f"| all 12 cases (ours: `timing_s.total`, RAFT: `analyzeCases`) | {t_o['total']:.2f} s | "
        f"{t_r['analyze_cases']:.2f} s | {t_r['analyze_cases'] / t_o['total']:.1f} |",
        f"| case solves only (ours: sum of `per_case`) | {per_case:.2f} s | {t_r['analyze_cases']:.2f} s | "
        f"{t_r['analyze_cases'] / per_case:.1f} |",
        f"| set-up (ours: `design`, BEM cached; RAFT: `Model` + `analyzeUnloaded`) | {t_o['design']:.2f} s | "
        f"{t_r['setup']:.2f} s | {t_r['setup'] / t_o['design']:.1f} |",
        "",
        f"RAFT `analyzeCases` runs, each on a fresh model: {', '.join(f'{t:.2f}' for t in t_r['runs'])} s "
        "(median reported); "
        "it redoes statics and drag linearisation for every case on its "
        f"{raft_res['n_freq']}-frequency grid. Our total includes the 1 h time series of every case.",
        "",
    ]
    return "\n".join(lines)


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    """Parse command-line arguments (``sys.argv[1:]`` when ``argv`` is None)."""
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--ours", type=Path, default=Path("/tmp/ours/summary.json"), help="fowt_mdao summary.json")
    p.add_argument("--out", type=Path, default=REPO_ROOT / "docs" / "peer_raft.md", help="markdown output")
    p.add_argument(
        "--json",
        type=Path,
        default=REPO_ROOT / "benchmarks" / "results_raft_cases.json",
        help="also write the RAFT results as JSON here (default: benchmarks/results_raft_cases.json)",
    )
    p.add_argument("--raft-yaml", type=Path, default=DEFAULT_YAML, help="RAFT OC3 spar input")
    p.add_argument("--min-freq", type=float, default=0.001, help="RAFT lowest frequency and bin width [Hz]")
    p.add_argument("--repeats", type=int, default=2, help="timed runs, each on a fresh model (median reported)")
    return p.parse_args(argv)


def main(argv: list[str] | None = None) -> None:
    """Run RAFT on all cases, compare with fowt_mdao and write the markdown."""
    args = parse_args(argv)
    os.environ.setdefault("GFORTRAN_UNBUFFERED_PRECONNECTED", "y")
    ours = json.loads(args.ours.read_text(encoding="utf-8"))
    ours_design = load_ours(DESIGN_YAML)
    cases = yaml.safe_load(CASES_YAML.read_text(encoding="utf-8"))["cases"]
    names = list(cases)
    lines = {n: int(ours["cases"][n]["loaded_line"]["number"]) for n in names}
    design = build_cases_design(args.raft_yaml, ours_design, cases, args.min_freq)
    ballast = tune_ballast(design, float(ours_design["platform"]["mass_kg"]))
    t0 = time.perf_counter()
    res = run_raft(design, names, lines, args.repeats)
    res["timing_s"]["process_run_raft"] = time.perf_counter() - t0
    res["ballast"] = ballast
    res["rna"] = apply_rna(copy.deepcopy(design), ours_design)
    res["wt_ops"] = design["turbine"]["wt_ops"]
    wind_std_max = max(v for n in names if n.startswith("2") for v in res["cases"][n]["std"].values())
    gam = {n: iec_gamma(row[7], row[6]) for n, row in zip(names, design["cases"]["data"], strict=True) if row[7] > 0}
    gam_text = ", ".join(f"{n} {g:.2f}" for n, g in gam.items() if g != 1.0) or "none"
    arms, bal, rna = res["lever_arm_m"], ballast, res["rna"]
    moor, chain = ours_design["mooring"], studless_chain(ours_design["mooring"]["chain"])
    heads = "/".join(f"{h:g}" for h in moor["line_headings_deg"])
    by_line: dict[int, list[str]] = {}
    for n in names:
        by_line.setdefault(lines[n], []).append(n)
    compared = "; ".join(
        f"line {k} ({moor['line_headings_deg'][k - 1]:g} deg, RAFT `lineList[{res['raft_line_index'][k - 1]}]`) in "
        + ", ".join(c)
        for k, c in sorted(by_line.items())
    )
    raft_own = [n for n in names if res["cases"][n]["raft_most_loaded_line"] != lines[n]]
    if raft_own:
        excess = {
            n: res["cases"][n]["fairlead_tension_mean_kN"][res["cases"][n]["raft_most_loaded_line"] - 1]
            / res["cases"][n]["fairlead_tension_mean_kN"][lines[n] - 1]
            - 1.0
            for n in raft_own
        }
        worst = max(excess, key=excess.get)
        xi0, f0 = res["cases"][worst]["mean_offsets_all_dof"], res["cases"][worst]["rotor_f0"]
        own_text = (
            "RAFT's own most loaded line (same rule) is line "
            + ", ".join(sorted({str(res["cases"][n]["raft_most_loaded_line"]) for n in raft_own}))
            + f" in {', '.join(raft_own)}"
            + f", higher than our line by at most {excess[worst]:.1%} ({worst}): RAFT's mean rotor load has all six "
            f"components (in {worst} rotor torque Mx {f0[3] / 1e6:.2f} MNm, yaw moment Mz {f0[5] / 1e6:.2f} MNm, side "
            f"force {f0[1] / 1e3:.1f} kN), whose mean roll ({np.degrees(xi0['roll_rad']):.2f} deg), sway "
            f"({xi0['sway_m']:.2f} m) and yaw ({np.degrees(xi0['yaw_rad']):.2f} deg) break the ±y symmetry of lines 2 "
            "and 3 that our 3-DOF (surge, heave, pitch) model keeps"
        )
    else:
        own_text = "RAFT's own most loaded line (same rule) is the same line in every case"
    ops_text = (
        "our rotor file's operating-point table as RAFT `wt_ops` (RAFT's own plus the NREL 5 MW rated point "
        "11.4 m/s, 12.1 rpm, 0 deg)"
        if rotor_table(ours_design) is not None
        else "RAFT's own `wt_ops` (ours solves the schedule)"
    )
    notes = [
        f"RAFT {metadata.version('openraft')} (MoorPy {metadata.version('moorpy')}), "
        "`benchmarks/data/raft_OC3spar.yaml` (WISDEM/RAFT `designs/OC3spar.yaml`, Apache-2.0, see NOTICE): hull, "
        f"tower, NREL 5 MW rotor; {ops_text}; 'operating' for wind cases ('parked', no wind, for 1.x); "
        "`aeroServoMod` 1 (CCBlade mean loads + dT/dU aerodynamic damping, no control loop); wind heading 0; "
        "turbulence TI 0.14.",
        f"Mooring as `inputs/oc3_reference.yaml`: anchor headings {heads} deg (wind and waves towards +x, lines 2 "
        f"and 3 pull upwind at ±60 deg), anchors at {moor['anchor_radius_m']:g} m, fairleads "
        f"{moor['fairlead_radius_m']:g} m at z {moor['fairlead_z_m']:g} m, {-moor['anchor_z_m']:g} m depth, L "
        f"{moor['unstretched_length_m']:g} m, studless chain d {chain['d_nom']:g} m (m = 2e4 d², EA = 85.6e9 d² − "
        f"3.93e7 d³, buoyancy/drag diameter `d_vol` {moor['chain']['volumetric_diameter_ratio']:g} d = "
        f"{chain['d_vol']:g} m). Tension compared: the fairlead tension of the line our summary names "
        f"(`loaded_line`, largest mean tension, ties to the line anchored farthest upwind): {compared}; "
        f"{own_text}. Quasi-static in both (RAFT `moorMod` 0: tension std = tension Jacobian × motions).",
        f"RNA as ours: {rna['mass_kg'] / 1e3:.0f} t, CG x {rna['cg_x_m']:.4f} m (`xCG_RNA` "
        f"{rna['raft_xCG_RNA_m']:.4f} m along the {-design['turbine']['shaft_tilt']:g} deg tilted shaft), "
        f"`IrRNA` as ours, `hHub` {design['turbine']['hHub']:g} m; RAFT 2.0.4 has no "
        "CG-height input (CG on the shaft line through the hub: RNA reference point at z = hHub − q_z·overhang = "
        f"{rna['raft_rrp_z_m']:.3f} m), so its CG is at z {rna['raft_cg_z_m']:.3f} m against our "
        f"{rna['cg_z_m']:.3f} m; RAFT's hub {-rna['raft_hub_x_m']:.3f} m upwind (overhang 5 m along the shaft) "
        "against our 5.0 m.",
        f"Platform mass as ours: ballast {bal['rho_fill0']:.0f} → {bal['rho_fill']:.1f} kg/m³ (platform "
        f"{bal['mass0_kg'] / 1e6:.4f} → {bal['mass_kg'] / 1e6:.4f} Mt, CG {bal['cg0_z_m']:.2f} → {bal['cg_z_m']:.2f} "
        "m); spar drag coefficient 0.6 (ours) instead of RAFT's 0.8, RAFT's keel end drag 0.6 kept.",
        "Hydrodynamics: RAFT strip theory (`potModMaster` 1, Morison, no pyHAMS BEM): no radiation damping, no "
        "diffraction; RAFT has no input for the OC3 additional linear damping that ours adds.",
        f"Grid {args.min_freq} Hz step to 0.4 Hz ({res['n_freq']} points; RAFT's default 0.005 Hz misses the "
        "spar's resonances, surge ~0.007, heave ~0.032, pitch ~0.034 Hz); JONSWAP gamma as RAFT computes it "
        "(`wave_gamma` 0: IEC 61400-3 rule on Tp/√Hs, equal to our DNV-RP-C205 rule): 1.0 for every wave case "
        f"except {gam_text}; wind-only cases have `wave_spectrum` 'still'.",
        "RAFT 2.0.4 caveats stated, not matched: the turbulent rotor excitation is commented out in "
        f"`Model.solveDynamics` (`F_rotor` block), so wind-driven std is 0 (largest 2.x std here: {wind_std_max:.1e}); "
        f"the mean tower-base moment takes the rotor load's moment about z = {arms['h_arm']:.1f} m (the tower+RNA "
        f"CG height above the base, used as a height above the waterline), a thrust lever arm of {arms['raft']:.1f} "
        f"m instead of {arms['hub']:.1f} m (rated case), has no tower drag and leaves out the weight moment of the "
        f"RNA CG offset ({res['cases'][names[0]]['my_rna_offset_weight_MNm']:.2f} MNm); its strip theory has no "
        "radiation damping; a reused model keeps the last rotor load in the mean My of later parked cases, so "
        "every timed run builds a fresh model.",
        "fowt_mdao: `summary.json` of `fowt-mdao run cases/verification.yaml --design inputs/oc3_reference.yaml` "
        "(Capytaine BEM, Borgman drag, CCBlade + pyconturb turbulence, 1 h time series; mean/std of the records).",
    ]
    info = {"machine": f"{platform.machine()}, {os.cpu_count()} cores", "notes": notes}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(render(ours, res, names, info), encoding="utf-8")
    if args.json is not None:
        args.json.write_text(json.dumps(res, indent=2) + "\n", encoding="utf-8")
    print(
        f"wrote {args.out}; RAFT analyzeCases {res['timing_s']['analyze_cases']:.2f} s (median of "
        f"{args.repeats}), run_raft {res['timing_s']['process_run_raft']:.1f} s"
    )


if __name__ == "__main__":
    main()
