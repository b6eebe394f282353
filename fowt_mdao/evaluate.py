"""``fowt-mdao evaluate``: fatigue, ultimate and serviceability limit states over design load cases."""

import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from fowt_mdao.adapters.rainflow import rainflow_cycles
from fowt_mdao.components.fatigue import LOCATIONS, SPECTRAL
from fowt_mdao.config import load_design, load_dlc
from fowt_mdao.groups.c1 import case_group_name
from fowt_mdao.io.files import write_csv, write_json
from fowt_mdao.io.plots import plot_fatigue_case
from fowt_mdao.model import build_problem, fatigue_options
from fowt_mdao.physics.fatigue import cumulative_cycle_curve
from fowt_mdao.workflows import Timer, model_choice, run_problem

_COLUMNS = {  # time-series column -> (output, scale)
    "surge_m": ("surge_ts", 1.0),
    "heave_m": ("heave_ts", 1.0),
    "pitch_deg": ("pitch_ts", 180.0 / np.pi),
    "nacelle_acc_ms2": ("nacelle_acc_ts", 1.0),
    "fairlead_tension_kN": ("fairlead_tension_ts", 1e-3),
    "tower_base_my_MNm": ("tower_base_my_ts", 1e-6),
    "tower_base_stress_MPa": ("tower_base_stress_ts", 1.0),
    "fairlead_stress_MPa": ("fairlead_stress_ts", 1.0),
}
_DEL = {"tower_base": ("del_tower_base_my", 1e-6, "MN m"), "fairlead": ("del_fairlead_tension", 1e-3, "kN")}


def evaluate(
    design_path: str,
    dlc_path: str,
    out: str,
    model: str | None = None,
    save_timeseries: bool = False,
    cache_dir=None,
    echo: Callable[[str], None] = print,
) -> dict:
    """Run every design load case and write ``evaluation.json`` (+ plots, optional time series)."""
    t_start = time.perf_counter()
    design, dlc = load_design(design_path), load_dlc(dlc_path)
    fat = fatigue_options(design, dlc)
    timer = Timer(len(dlc.cases), echo)
    prob = build_problem(
        design, dlc, model=model, cache_dir=cache_dir, progress=timer, cases_path=str(dlc_path), fatigue=fat
    )
    run_problem(prob, timer)
    out_dir = Path(out)
    get = lambda cid, name: np.asarray(prob.get_val(f"cases.{case_group_name(cid)}.{name}"))  # noqa: E731
    curves, r_mu = fat["case"]["curves"], fat["case"]["r_mu"]
    fatigue = {}
    for loc in LOCATIONS:
        name, scale, units = _DEL[loc]
        m = curves[loc].m
        per_case = {
            cid: {
                "damage_1h": get(cid, f"damage_1h_{loc}").item(),
                "r_mu": r_mu,
                "probability": p,
                "del": get(cid, name).item() * scale,
                "spectral_damage_1h": {k: get(cid, f"damage_1h_{loc}_{k}").item() for k in SPECTRAL},
            }
            for cid, p in fat["probabilities"].items()
        }
        life_del = sum(c["probability"] * c["del"] ** m for c in per_case.values()) ** (1.0 / m)
        fatigue[loc] = {
            "sn_curve": {"name": curves[loc].name, "m": m, "a": curves[loc].a},
            "damage_lifetime": float(prob.get_val(f"lifetime_damage_{loc}")[0]),
            "del": {
                "value": life_del,
                "units": units,
                "m": m,
                "reference_cycles_per_hour": dlc.fatigue.del_reference_cycles_per_hour,
                "definition": "(sum_i p_i DEL_i^m)^(1/m), DEL_i = (sum n S^m / n_ref)^(1/m) per 1 h case",
            },
            "spectral": {k: float(prob.get_val(f"lifetime_damage_{loc}_{k}")[0]) for k in SPECTRAL},
            "per_case": per_case,
        }
        for cid in fat["probabilities"]:
            stress = get(cid, f"{loc}_stress_ts")
            ranges, counts = rainflow_cycles(stress, dlc.fatigue.half_cycles)
            plot_fatigue_case(
                out_dir / f"fatigue_{loc}_{cid}.png",
                f"{loc.replace('_', ' ')}, case {cid}",
                get(cid, "time"),
                stress,
                *cumulative_cycle_curve(ranges, counts),
            )
    ultimate_ids = [cid for cid, c in dlc.cases.items() if c.kind == "ultimate"] or list(dlc.cases)
    result = {
        **model_choice(design, model),
        "design": str(design_path),
        "dlc": str(dlc_path),
        "settings": {
            "design_life_years": dlc.fatigue.design_life_years,
            "half_cycles": dlc.fatigue.half_cycles,
            "tower_base_scf": dlc.fatigue.tower_base_scf,
            "chain_corrosion_mm_per_year": dlc.fatigue.chain_corrosion_mm_per_year,
            "r_mu": r_mu,
        },
        "fatigue": fatigue,
        "ultimate": {
            "cases": ultimate_ids,
            "max_offset_m": _extreme(get, ultimate_ids, "surge_ts", 1.0, absolute=True),
            "max_fairlead_tension_kN": _extreme(get, ultimate_ids, "fairlead_tension_ts", 1e-3),
            "max_tower_base_my_MNm": _extreme(get, ultimate_ids, "tower_base_my_ts", 1e-6, absolute=True),
        },
        "serviceability": {
            "max_nacelle_acc_ms2": _extreme(get, list(dlc.cases), "nacelle_acc_ts", 1.0, absolute=True),
            "max_pitch_deg": _extreme(get, list(dlc.cases), "pitch_ts", 180.0 / np.pi, absolute=True),
        },
        "timing_s": {
            "total": time.perf_counter() - t_start,
            "design": timer.seconds.get("design", 0.0),
            "per_case": {cid: timer.seconds.get(cid) for cid in dlc.cases},
        },
    }
    if save_timeseries:
        for cid, case in dlc.cases.items():
            cols = {"time_s": get(cid, "time")}
            for col, (src, scale) in _COLUMNS.items():
                if src.endswith("stress_ts") and case.kind != "fatigue":
                    continue  # stresses are computed for the fatigue cases
                cols[col] = get(cid, src) * scale
            write_csv(out_dir / f"timeseries_{cid}.csv", cols)
    write_json(out_dir / "evaluation.json", result)
    return result


def _extreme(get, case_ids: list[str], name: str, scale: float, absolute: bool = False) -> dict:
    """Largest value (or magnitude) of a time series over cases, with the case it occurs in."""

    def peak(series: np.ndarray) -> float:
        return float(np.max(np.abs(series)) if absolute else np.max(series))

    value, case = max((peak(get(c, name)) * scale, c) for c in case_ids)
    return {"value": value, "case": case}
