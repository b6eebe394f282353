"""Peer benchmark: RAFT (``openraft`` 2.0.4) on the OC3-Hywind spar, one wave-only case.

Loads RAFT's OC3-Hywind input (``benchmarks/data/raft_OC3spar.yaml``, WISDEM/RAFT
``designs/OC3spar.yaml``, Apache-2.0, see NOTICE), swaps its mooring for the one of
our design (``inputs/oc3_reference.yaml``: line headings, anchor and fairlead
positions, studless chain with its volume-equivalent diameter) and its RNA mass,
CG and pitch inertia for ours, refines the frequency grid, runs one wave-only
JONSWAP case (no wind load) and times (a) model construction + statics (+ BEM
when enabled) and (b) ``analyzeCases`` for that case alone (median of repeats);
prints a table, optionally writes JSON. Run it with the separate RAFT virtualenv
(only ``openraft==2.0.4`` and ``pyyaml``; our package is not needed) from the
repository root::

    $RAFT_PYTHON benchmarks/raft_peer.py --out benchmarks/results_raft_peer.json

Notes
-----
RAFT's grid is ``arange(min_freq, max_freq, min_freq)`` (``min_freq`` is also the
bin width); the reference 0.005 Hz is too coarse for the spar's resonances
(surge ~0.007, heave ~0.032, pitch ~0.034 Hz), so 0.001 Hz is the default.

RAFT 2.0.4 has no input for the RNA CG height: it places the CG on the shaft axis,
``r_CG = r_RRP + q xCG_RNA`` with the RNA reference point ``r_RRP = (0, 0, hHub -
q_z overhang)`` and ``q`` the tilted shaft unit vector. ``xCG_RNA = cg_x / q_x``
puts the CG at our ``cg_x`` with the hub at our hub height; the CG height then
follows (89.59 m against our 89.55 m for the reference RNA).
"""

from __future__ import annotations

import argparse
import contextlib
import copy
import io
import json
import os
import statistics
import sys
import tempfile
import time
from collections.abc import Iterator
from importlib import metadata
from pathlib import Path
from typing import Any

import numpy as np
import yaml

REPO_ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(REPO_ROOT))  # the package's RAFT mapping needs only numpy: no install in the RAFT venv
from fowt_mdao.io.raft_export import CASE_KEYS, rna_mass_cg  # noqa: E402
from fowt_mdao.io.raft_export import line_properties as studless_chain  # noqa: E402
from fowt_mdao.io.raft_export import raft_mooring as reference_mooring  # noqa: E402

DEFAULT_YAML = REPO_ROOT / "benchmarks" / "data" / "raft_OC3spar.yaml"
DESIGN_YAML = REPO_ROOT / "inputs" / "oc3_reference.yaml"

DOF_NAMES = ("surge", "sway", "heave", "roll", "pitch", "yaw")


@contextlib.contextmanager
def silenced() -> Iterator[None]:
    """Send stdout to ``os.devnull`` at fd level (RAFT prints, pyHAMS Fortran too)."""
    sys.stdout.flush()
    saved = os.dup(1)
    with open(os.devnull, "w", encoding="utf-8") as null:
        os.dup2(null.fileno(), 1)
        try:
            with contextlib.redirect_stdout(io.StringIO()):
                yield
        finally:
            sys.stdout.flush()
            os.dup2(saved, 1)
            os.close(saved)


def load_ours(design_yaml: Path) -> dict[str, Any]:
    """Our design file (``inputs/oc3_reference.yaml`` layout) as a plain dictionary.

    Read with ``yaml`` only, so that the RAFT virtualenv does not need ``fowt_mdao``.
    """
    with open(design_yaml, encoding="utf-8") as fh:
        return yaml.safe_load(fh)


def apply_rna(design: dict[str, Any], ours: dict[str, Any]) -> dict[str, float]:
    """Set RAFT's RNA mass, CG and pitch inertia and hub height in ``design`` from ``ours``.

    RAFT 2.0.4 takes the CG only as ``xCG_RNA`` along the tilted shaft from the RNA reference point
    (see the module notes); ``xCG_RNA = cg_x / cos(shaft_tilt)`` puts it at our ``cg_x``. Returns our
    CG and the CG RAFT then uses (body frame).
    """
    turb = design["turbine"]
    mass, cg_x, cg_z = rna_mass_cg(ours)
    tilt = np.radians(float(turb["shaft_tilt"]))  # RAFT: negative for an upwind rotor tilted up
    q = np.array([np.cos(tilt), 0.0, np.sin(tilt)])  # shaft axis, downwind (RAFT Rotor.q_rel with no toe)
    turb["mRNA"] = mass
    turb["xCG_RNA"] = float(cg_x / q[0])
    turb["IrRNA"] = float(ours["turbine"]["rna"].get("pitch_inertia_cg_kg_m2") or turb["IrRNA"])
    turb["hHub"] = float(ours["turbine"]["hub_height_m"])
    z_rrp = turb["hHub"] - q[2] * float(turb["overhang"])
    return {
        "mass_kg": mass,
        "cg_x_m": cg_x,
        "cg_z_m": cg_z,
        "raft_xCG_RNA_m": turb["xCG_RNA"],
        "raft_cg_x_m": float(q[0] * turb["xCG_RNA"]),
        "raft_cg_z_m": float(z_rrp + q[2] * turb["xCG_RNA"]),
        "raft_rrp_z_m": float(z_rrp),
        "raft_hub_x_m": float(q[0] * float(turb["overhang"])),
    }


def most_loaded(tensions: list[float], headings_deg: list[float], rtol: float = 1e-6) -> int:
    """Zero-based index of the largest tension; ties to the line anchored farthest upwind.

    The rule of ``fowt_mdao.physics.mooring.most_loaded_line`` (wind and waves towards +x).
    """
    t = np.asarray(tensions, float)
    loaded = np.flatnonzero(t >= t.max() * (1.0 - rtol))
    upwind = np.round(np.cos(np.radians(np.asarray(headings_deg, float)[loaded])), 9)
    return int(loaded[np.argmin(upwind)])


def build_design(
    raft_yaml: Path,
    ours: dict[str, Any],
    min_freq: float,
    max_freq: float,
    hs: float,
    tp: float,
    gamma: float,
    pot_mod_master: int,
) -> dict[str, Any]:
    """Load the RAFT reference input and apply the benchmark modifications.

    Parameters
    ----------
    raft_yaml : Path
        RAFT OC3-Hywind input file.
    ours : dict
        Our design (:func:`load_ours`): mooring, water depth and RNA replace RAFT's.
    min_freq, max_freq : float
        RAFT frequency grid lowest frequency (= bin width) and highest [Hz].
    hs, tp : float
        JONSWAP significant wave height [m] and peak period [s].
    gamma : float
        JONSWAP peak-shape factor; 0 lets RAFT apply the IEC 61400-3 rule.
    pot_mod_master : int
        RAFT ``potModMaster``: 1 strip theory for all members, 0 per-member
        ``potMod`` flags (pyHAMS BEM for the spar).

    Returns
    -------
    dict
        RAFT design dictionary.
    """
    with open(raft_yaml, encoding="utf-8") as fh:
        design = yaml.safe_load(fh)
    design["settings"]["min_freq"] = min_freq
    design["settings"]["max_freq"] = max_freq
    design["site"]["water_depth"] = float(ours["environment"]["water_depth_m"])
    design["mooring"] = reference_mooring(ours)
    apply_rna(design, ours)
    design["platform"]["potModMaster"] = pot_mod_master
    design["turbine"]["aeroServoMod"] = 0  # aerodynamics off
    design["cases"] = {
        "keys": list(CASE_KEYS),
        "data": [[0.0, 0.0, 0.0, "parked", 0.0, "JONSWAP", tp, hs, 0.0, gamma]],
    }
    return design


def run_benchmark(args: argparse.Namespace) -> dict[str, Any]:
    """Set up RAFT, run the case ``args.repeats`` times and collect results.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed command-line arguments.

    Returns
    -------
    dict
        Benchmark record (see module docstring for the keys).
    """
    # unbuffered gfortran stdout so silenced() also catches pyHAMS (read at libgfortran load)
    os.environ.setdefault("GFORTRAN_UNBUFFERED_PRECONNECTED", "y")
    import raft  # imported here so ``--help`` works without RAFT installed

    ours = load_ours(args.design)
    design = build_design(
        args.raft_yaml, ours, args.min_freq, args.max_freq, args.hs, args.tp, args.gamma, args.pot_mod_master
    )
    rna = apply_rna(copy.deepcopy(design), ours)
    with tempfile.TemporaryDirectory(prefix="raft_bem_") as mesh_dir:
        t0 = time.perf_counter()
        with silenced():
            model = raft.Model(copy.deepcopy(design))
            model.analyzeUnloaded()
        t_model = time.perf_counter() - t0
        fowt = model.fowtList[0]
        bem_used = bool(fowt.potMod and fowt.potModMaster in (0, 2))
        t_bem = 0.0
        if bem_used:
            t1 = time.perf_counter()
            with silenced():
                fowt.calcBEM(meshDir=mesh_dir)
            t_bem = time.perf_counter() - t1
            fowt.potModMaster = 3  # reuse the pyHAMS output: cases only re-read it
        t_setup = time.perf_counter() - t0
        pretension = fowt.ms.getTensions()[len(fowt.ms.lineList) :].tolist()

        case_times: list[float] = []
        for _ in range(args.repeats):
            t2 = time.perf_counter()
            with silenced():
                model.analyzeCases(display=0, meshDir=mesh_dir)
            case_times.append(time.perf_counter() - t2)
        metrics = model.results["case_metrics"][0][0]
        with silenced():
            fns, _ = model.solveEigen()

    n_lines = len(fowt.ms.lineList)
    headings = [float(h) for h in ours["mooring"]["line_headings_deg"]]
    t_mean = [float(t) for t in metrics["Tmoor_avg"][n_lines:]]
    x = args.tp / np.sqrt(args.hs)  # RAFT's IEC 61400-3 gamma rule when gamma == 0
    gamma_eff = args.gamma or (1.0 if x >= 5.0 else 5.0 if x <= 3.6 else float(np.exp(5.75 - 1.15 * x)))
    w = np.asarray(model.w)
    f_hz, dw = w / (2 * np.pi), w[1] - w[0]
    low_share = {
        k: "%.1e" % (np.sum(metrics[f"{k}_PSD"][f_hz < 0.05]) * dw / max(np.sum(metrics[f"{k}_PSD"]) * dw, 1e-300))
        for k in ("surge", "heave", "pitch")
    }
    notes = [
        f"potModMaster={args.pot_mod_master}: "
        + (
            f"pyHAMS BEM ran for the spar in {t_bem:.2f} s (BEM step "
            f"{design['platform'].get('min_freq_BEM')} Hz, interpolated onto the RAFT grid)"
            if bem_used
            else "strip theory (Morison) for all members, pyHAMS BEM not run: "
            "no radiation damping, no diffraction; damping only from linearised drag"
        ),
        "RAFT grid is arange(min_freq, max_freq, min_freq), min_freq = bin width; the reference "
        "input's 0.005 Hz misses the resonance peaks (surge ~0.007, heave ~0.032, pitch ~0.034 Hz)",
        f"variance share below 0.05 Hz: {low_share} -> this wave-only case is wave-frequency "
        "dominated, so std is insensitive to the grid step",
        "wave-only: wind_speed 0, turbine_status 'parked', aeroServoMod 0 -> no rotor loads "
        "(RAFT's wind excitation, when on, is a rotor-averaged turbulence spectrum)",
        f"JONSWAP gamma={gamma_eff:.3f} ({'given' if args.gamma else 'RAFT IEC 61400-3 rule'})",
        f"drag linearised stochastically (solveDynamics, nIter={model.nIter}); mooring = "
        "quasi-static MoorPy stiffness (moorMod 0), no line inertia/drag in the dynamics",
        f"mooring of {args.design.name}: anchor headings {headings} deg, chain d_vol = "
        f"{ours['mooring']['chain']['volumetric_diameter_ratio']} x d_nom; RNA {rna['mass_kg'] / 1e3:.0f} t, CG x "
        f"{rna['cg_x_m']:.4f} m (xCG_RNA {rna['raft_xCG_RNA_m']:.4f} m along the shaft), CG z ours "
        f"{rna['cg_z_m']:.3f} m / RAFT {rna['raft_cg_z_m']:.3f} m (RAFT has no CG-height input)",
        f"mean heave {metrics['heave_avg']:.3f} m: heavier reference chain, ballast not re-tuned; "
        f"yaw_stiffness {design['platform'].get('yaw_stiffness', 0):.4g} N m/rad kept from RAFT",
        f"setup = Model()+analyzeUnloaded {t_model:.3f} s + BEM {t_bem:.3f} s; each "
        f"analyzeCases redoes statics; case runs (s): {[round(t, 4) for t in case_times]}",
    ]
    return {
        "raft_version": metadata.version("openraft"),
        "moorpy_version": metadata.version("moorpy"),
        "frequency_grid_hz": {
            "min": float(f_hz[0]),
            "max": float(f_hz[-1]),
            "step": float(dw / (2 * np.pi)),
            "n": int(w.size),
            "raft_reference_input_step": 0.005,
        },
        "timing_s": {
            "setup": t_setup,
            "case_median": statistics.median(case_times),
            "bem": t_bem,
            "repeats": args.repeats,
        },
        "case": {"Hs_m": args.hs, "Tp_s": args.tp, "gamma": gamma_eff, "wave_heading_deg": 0.0, "wind_speed_mps": 0.0},
        "potModMaster": args.pot_mod_master,
        "bem_used": bem_used,
        "std": {
            "surge_m": float(metrics["surge_std"]),
            "heave_m": float(metrics["heave_std"]),
            "pitch_deg": float(metrics["pitch_std"]),
        },
        "mean": {
            "surge_m": float(metrics["surge_avg"]),
            "heave_m": float(metrics["heave_avg"]),
            "pitch_deg": float(metrics["pitch_avg"]),
        },
        "natural_frequencies_hz": {name: float(f) for name, f in zip(DOF_NAMES, fns[:6], strict=True)},
        "rna": rna,
        "mooring": {
            "line_headings_deg": headings,
            "chain": studless_chain(ours["mooring"]["chain"]),
            "fairlead_pretension_N": pretension,
            "fairlead_tension_mean_N": t_mean,
            "fairlead_tension_std_N": [float(t) for t in metrics["Tmoor_std"][n_lines:]],
            "most_loaded_line": most_loaded(t_mean, headings) + 1,
        },
        "notes": notes,
    }


def print_table(res: dict[str, Any]) -> None:
    """Print a short summary table of the record from :func:`run_benchmark`."""
    g = res["frequency_grid_hz"]
    print(
        f"RAFT {res['raft_version']}  grid {g['min']:.4f}-{g['max']:.3f} Hz step "
        f"{g['step']:.4f} ({g['n']} pts)  BEM: {res['bem_used']}"
    )
    print(f"case Hs={res['case']['Hs_m']} m Tp={res['case']['Tp_s']} s gamma={res['case']['gamma']:.2f}")
    print(f"{'quantity':<26}{'value':>14}")
    moor = res["mooring"]
    k = moor["most_loaded_line"]
    rows = [
        ("setup [s]", res["timing_s"]["setup"]),
        ("case median [s]", res["timing_s"]["case_median"]),
        *[(f"std {k}", v) for k, v in res["std"].items()],
        *[(f"f_{k} [Hz]", v) for k, v in res["natural_frequencies_hz"].items()],
        (f"line{k} fairlead T mean [kN]", moor["fairlead_tension_mean_N"][k - 1] / 1e3),
        (f"line{k} fairlead T std [kN]", moor["fairlead_tension_std_N"][k - 1] / 1e3),
    ]
    for name, val in rows:
        print(f"{name:<26}{val:>14.5g}")


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    """Parse command-line arguments (``sys.argv[1:]`` when ``argv`` is None)."""
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument(
        "--raft-yaml",
        type=Path,
        default=DEFAULT_YAML,
        help="RAFT OC3 spar input (default: benchmarks/data/raft_OC3spar.yaml)",
    )
    p.add_argument(
        "--design",
        type=Path,
        default=DESIGN_YAML,
        help="our design, whose mooring and RNA replace RAFT's (default: inputs/oc3_reference.yaml)",
    )
    p.add_argument("--out", type=Path, default=None, help="write results as JSON here")
    p.add_argument("--min-freq", type=float, default=0.001, help="lowest frequency and bin width [Hz]")
    p.add_argument("--max-freq", type=float, default=0.4, help="highest frequency [Hz]")
    p.add_argument("--hs", type=float, default=1.0, help="significant wave height [m]")
    p.add_argument("--tp", type=float, default=8.0, help="peak period [s]")
    p.add_argument(
        "--gamma", type=float, default=0.0, help="JONSWAP gamma (0: RAFT's IEC rule, gives 1.0 for Hs 1 m Tp 8 s)"
    )
    p.add_argument(
        "--pot-mod-master",
        type=int,
        default=1,
        choices=(0, 1),
        help="1: strip theory for all members (as the RAFT OC3 input); 0: pyHAMS BEM for potMod members",
    )
    p.add_argument("--repeats", type=int, default=3, help="timed analyzeCases repeats")
    return p.parse_args(argv)


def main(argv: list[str] | None = None) -> None:
    """Run the benchmark, print the table and optionally write the JSON."""
    args = parse_args(argv)
    res = run_benchmark(args)
    print_table(res)
    if args.out is not None:
        args.out.write_text(json.dumps(res, indent=2) + "\n", encoding="utf-8")
        print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
