"""``fowt-mdao evaluate``: fatigue, ultimate and serviceability limit states over design load cases."""

import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from fowt_mdao import parallel
from fowt_mdao.components.fatigue_damage import LOCATIONS, SPECTRAL
from fowt_mdao.config import load_design, load_dlc
from fowt_mdao.io.files import write_csv, write_json
from fowt_mdao.model import check_sea_states
from fowt_mdao.options import case_group_name, fatigue_options
from fowt_mdao.physics.fatigue import lifetime_damage
from fowt_mdao.workflows import (
    SUMMARY_SERIES,
    Timer,
    finish_recording,
    loaded_line,
    model_choice,
    run_recorded,
    start_share,
)
from fowt_mdao.workflows.case_runner import CaseRunner

_COLUMNS = {  # time-series column -> (output, scale): the summary's series (no thrust) and the stresses
    **{k: v for k, v in SUMMARY_SERIES.items() if k != "aero_thrust_kN"},
    "tower_base_stress_MPa": ("tower_base_stress_ts", 1.0),
    "fairlead_stress_MPa": ("fairlead_stress_ts", 1.0),
}
_DEL = {"tower_base": ("del_tower_base_my", 1e-6, "MN m"), "fairlead": ("del_fairlead_tension", 1e-3, "kN")}


_PEAKS = {  # serviceability / ultimate extremes: name -> (time series, scale, magnitude)
    "max_offset_m": ("surge_ts", 1.0, True),
    "max_fairlead_tension_kN": ("fairlead_tension_ts", 1e-3, False),
    "max_tower_base_my_MNm": ("tower_base_my_ts", 1e-6, True),
    "max_nacelle_acc_ms2": ("nacelle_acc_ts", 1.0, True),
    "max_pitch_deg": ("pitch_ts", 180.0 / np.pi, True),
}
_ULTIMATE = ("max_offset_m", "max_fairlead_tension_kN", "max_tower_base_my_MNm")


def evaluate(
    design_path: str,
    dlc_path: str,
    out: str,
    model: str | None = None,
    save_timeseries: bool = False,
    cache_dir=None,
    echo: Callable[[str], None] = print,
    plots: bool = False,
    record: bool = False,
) -> dict | None:
    """Run every design load case and write ``evaluation.json`` (optional time series; figures if asked).

    Under ``mpiexec -n N`` the cases are shared over the ranks (:mod:`fowt_mdao.parallel`); each rank
    writes its cases' time series, rank 0 ``evaluation.json``; only rank 0 returns the result.
    ``plots`` saves the time series and draws the fatigue figures from them
    (:func:`fowt_mdao.io.result_plots.plot_evaluation`, as ``fowt-mdao plot``). ``record`` keeps the
    final case in an OpenMDAO recorder (:func:`fowt_mdao.workflows.attach_recorder`).
    """
    save_timeseries = save_timeseries or plots
    t_start = time.perf_counter()
    design, dlc = load_design(design_path), load_dlc(dlc_path)
    check_sea_states(design, dlc.cases, str(dlc_path))  # before any computation
    fat = fatigue_options(design, dlc)
    w = parallel.world()
    mine, out_dir, timer = start_share(w, design, list(dlc.cases), out, model, cache_dir, echo)

    def run_share() -> dict:
        return _evaluate_share(
            design, dlc, str(dlc_path), fat, w, timer, mine, model, cache_dir, out_dir, save_timeseries, record
        )

    parts = parallel.gather(w, parallel.collective(w, run_share))
    if not w.root:
        return None
    per = parallel.merge_cases([p["cases"] for p in parts], list(dlc.cases))
    seconds = {k: v for p in parts for k, v in p["seconds"].items()}
    curves, r_mu = fat["case"]["curves"], fat["case"]["r_mu"]
    fatigue = {}
    for loc in LOCATIONS:
        m, units = curves[loc].m, _DEL[loc][2]
        per_case = {
            cid: {
                "damage_1h": per[cid]["damage_1h"][loc],
                "r_mu": r_mu,
                "probability": p,
                "del": per[cid]["del"][loc],
                "spectral_damage_1h": per[cid]["spectral_damage_1h"][loc],
                **({"line": per[cid]["loaded_line"]} if loc == "fairlead" else {}),
            }
            for cid, p in fat["probabilities"].items()
        }
        life_del = sum(c["probability"] * c["del"] ** m for c in per_case.values()) ** (1.0 / m)
        fatigue[loc] = {
            "sn_curve": {"name": curves[loc].name, "m": m, "a": curves[loc].a},
            "damage_lifetime": sum(p["lifetime"][loc] for p in parts),  # Eq. (18) is a sum over cases
            "del": {
                "value": life_del,
                "units": units,
                "m": m,
                "reference_cycles_per_hour": dlc.fatigue.del_reference_cycles_per_hour,
                "definition": "(sum_i p_i DEL_i^m)^(1/m), DEL_i = (sum n S^m / n_ref)^(1/m) per 1 h case",
            },
            "spectral": {k: sum(p["lifetime"][f"{loc}_{k}"] for p in parts) for k in SPECTRAL},
            "per_case": per_case,
        }
    ultimate_ids = [cid for cid, c in dlc.cases.items() if c.kind == "ultimate"] or list(dlc.cases)
    extreme = lambda name, ids: _extreme(per, ids, name)  # noqa: E731
    lines = {cid: per[cid]["loaded_line"] for cid in dlc.cases}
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
            **{k: extreme(k, ultimate_ids) for k in _ULTIMATE},
        },
        "loaded_line": lines,
        "serviceability": {k: extreme(k, list(dlc.cases)) for k in _PEAKS if k not in _ULTIMATE},
        "timing_s": {
            "total": time.perf_counter() - t_start,
            "design": parts[0]["seconds"].get("design", 0.0),
            "per_case": {cid: seconds.get(cid) for cid in dlc.cases},
        },
        **parallel.parallel_info(w, list(dlc.cases)),
    }
    write_json(out_dir / "evaluation.json", result)
    if plots:
        from fowt_mdao.io.result_plots import plot_evaluation

        plot_evaluation(out_dir)
    return result


def _evaluate_share(
    design,
    dlc,
    dlc_path: str,
    fat: dict,
    w: parallel.World,
    timer: Timer,
    mine: list[str],
    model: str | None,
    cache_dir,
    out_dir: Path,
    save_timeseries: bool,
    record: bool = False,
) -> dict:
    """One rank's cases: per-case fatigue values and peaks, its part of Eq. (18); writes their CSVs if asked."""
    timer.restart()
    probs = {cid: p for cid, p in fat["probabilities"].items() if cid in mine}
    cases = {}
    if not mine:
        return {"cases": {}, "lifetime": _lifetime({}, {}, dlc), "seconds": {}}
    if record:
        fatigue = fat | {"probabilities": probs}
        prob = run_recorded(design, dlc, mine, model, cache_dir, dlc_path, timer, out_dir, w, fatigue)
        runs = ((cid, prob, cid) for cid in mine)
    else:
        runs = CaseRunner(design, dlc, model, cache_dir, dlc_path, fat, w.local_comm).run_all(mine)
    for cid, prob, slot in runs:
        get = lambda name: np.asarray(prob.get_val(f"cases.{case_group_name(slot)}.{name}"))  # noqa: E731,B023
        peaks = {k: _peak(get(src), absolute) * scale for k, (src, scale, absolute) in _PEAKS.items()}
        c = cases[cid] = {
            "peaks": peaks,
            "loaded_line": loaded_line(prob, slot),
            "damage_1h": {},
            "del": {},
            "spectral_damage_1h": {},
        }
        if cid in probs:
            for loc in LOCATIONS:
                c["damage_1h"][loc] = get(f"damage_1h_{loc}").item()
                c["del"][loc] = get(_DEL[loc][0]).item() * _DEL[loc][1]
                c["spectral_damage_1h"][loc] = {k: get(f"damage_1h_{loc}_{k}").item() for k in SPECTRAL}
        if save_timeseries:
            cols = {"time_s": get("time")}
            for col, (src, scale) in _COLUMNS.items():
                if src.endswith("stress_ts") and dlc.cases[cid].kind != "fatigue":
                    continue  # stresses are computed for the fatigue cases
                cols[col] = get(src) * scale
            write_csv(out_dir / f"timeseries_{cid}.csv", cols)
        if not record:
            timer(cid)
    if record:
        finish_recording(prob)
    return {"cases": cases, "lifetime": _lifetime(cases, probs, dlc), "seconds": timer.seconds}


def _lifetime(cases: dict, probs: dict[str, float], dlc) -> dict[str, float]:
    """One rank's part of Eq. (18) per location, rainflow (``loc``) and spectral (``loc_method``)."""
    ids, years, hours = list(probs), dlc.fatigue.design_life_years, dlc.fatigue.hours_per_year

    def part(damage_1h: list[float]) -> float:
        return lifetime_damage(damage_1h, [probs[c] for c in ids], years, hours) if ids else 0.0

    out = {}
    for loc in LOCATIONS:
        out[loc] = part([cases[c]["damage_1h"][loc] for c in ids])
        for k in SPECTRAL:
            out[f"{loc}_{k}"] = part([cases[c]["spectral_damage_1h"][loc][k] for c in ids])
    return out


def _peak(series: np.ndarray, absolute: bool) -> float:
    return float(np.max(np.abs(series)) if absolute else np.max(series))


def _extreme(per: dict, case_ids: list[str], name: str) -> dict:
    """Largest value (or magnitude) of a time series over cases, with the case it occurs in."""
    value, case = max((per[c]["peaks"][name], c) for c in case_ids)
    return {"value": value, "case": case}
