"""User-level workflows behind the CLI: run cases, hydrostatic/hydrodynamic report."""

import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from fowt_mdao import om, parallel
from fowt_mdao.config import load_cases, load_design
from fowt_mdao.io.files import remove_stale_temporaries, write_csv, write_json
from fowt_mdao.io.netcdf import responses_dataset, write_netcdf
from fowt_mdao.io.result_tables import spectra_columns
from fowt_mdao.model import (
    build_design_problem,
    build_hydro_problem,
    build_problem,
    check_sea_states,
    supported_cases,
)
from fowt_mdao.options import case_group_name
from fowt_mdao.physics.mooring import most_loaded_line
from fowt_mdao.physics.physics_errors import PhysicsError
from fowt_mdao.registry import disciplines
from fowt_mdao.workflows.case_runner import CaseRunner, run_model_named

DOFS = ("surge", "heave", "pitch")
SUMMARY_SERIES = {  # summary.json key -> (time-series output, scale to the key's unit)
    "surge_m": ("surge_ts", 1.0),
    "heave_m": ("heave_ts", 1.0),
    "pitch_deg": ("pitch_ts", 180.0 / np.pi),
    "nacelle_acc_ms2": ("nacelle_acc_ts", 1.0),
    "fairlead_tension_kN": ("fairlead_tension_ts", 1e-3),
    "tower_base_my_MNm": ("tower_base_my_ts", 1e-6),
    "aero_thrust_kN": ("thrust_ts", 1e-3),
}


class Timer:
    """Progress callback: prints each finished step and records the time since the previous one."""

    def __init__(self, total: int, echo: Callable[[str], None] = print):
        self.total, self.echo = total, echo
        self.last = time.perf_counter()
        self.seconds: dict[str, float] = {}

    def restart(self) -> None:
        """Measure the next step from now."""
        self.last = time.perf_counter()

    def __call__(self, label: str) -> None:
        now = time.perf_counter()
        self.seconds[label] = now - self.last
        self.last = now
        if label != "design":
            done = len(self.seconds) - ("design" in self.seconds)
            self.echo(f"  [{done}/{self.total}] case {label} done in {self.seconds[label]:.2f} s")
        else:
            self.echo(f"  design: hydrostatics + BEM in {self.seconds[label]:.2f} s")


def run_problem(prob: om.Problem, timer: "Timer") -> None:
    """final_setup, then run with the timer measuring from the start of the run."""
    prob.final_setup()  # vectors and transfers; not part of the design step's time
    timer.restart()
    run_model_named(prob)


def attach_recorder(prob: om.Problem, out_dir: Path, w: parallel.World) -> Path:
    """An OpenMDAO SqliteRecorder of the problem's final case: ``cases.sql`` (``cases_rank<r>.sql`` under MPI)."""
    path = Path(out_dir) / ("cases.sql" if w.size == 1 else f"cases_rank{w.rank}.sql")
    path.parent.mkdir(parents=True, exist_ok=True)
    path.unlink(missing_ok=True)
    prob.add_recorder(om.SqliteRecorder(str(path)))
    prob.recording_options["record_inputs"] = True
    prob.recording_options["record_outputs"] = True
    prob.recording_options["includes"] = ["*"]
    return path


def start_share(
    w: parallel.World, design, case_ids: list[str], out: str, model, cache_dir, echo: Callable[[str], None]
) -> tuple[list[str], Path, "Timer"]:
    """The common start of ``run`` and ``evaluate``: this rank's cases, the results folder and its timer.

    Rank 0 removes the temporaries an interrupted earlier run left in the folder, then runs the
    design step (filling the BEM cache) before the other ranks, and the timer reports it.
    """
    mine, out_dir = parallel.share(case_ids, w), Path(out)
    if w.root:  # before any rank writes
        remove_stale_temporaries(out_dir)
    timer = Timer(len(mine), parallel.rank_echo(w, echo))
    parallel.root_first(w, lambda: prime_bem(design, model, cache_dir, w.local_comm))
    timer("design")
    return mine, out_dir, timer


def run_recorded(
    design,
    cases,
    case_ids: list[str],
    model,
    cache_dir,
    cases_path: str,
    timer: "Timer",
    out_dir: Path,
    w,
    fatigue=None,
) -> om.Problem:
    """The whole model as one problem (as the optimiser sees it) with a recorder attached, run."""
    prob = build_problem(
        design,
        cases,
        case_ids,
        model=model,
        cache_dir=cache_dir,
        progress=timer,
        cases_path=cases_path,
        fatigue=fatigue,
        comm=w.local_comm,
    )
    attach_recorder(prob, out_dir, w)
    run_problem(prob, timer)
    return prob


def finish_recording(prob: om.Problem) -> None:
    """Record the final case (readable with ``om.CaseReader``, case name ``final``) and close the file."""
    prob.record("final")
    prob.cleanup()


def model_choice(design, model: str | None) -> dict:
    """The ``model`` and ``disciplines`` entries of a result file."""
    choice = disciplines(design, model)
    return {"model": choice.pop("model"), "disciplines": choice}


def run_cases(
    cases_path: str,
    design_path: str,
    out: str,
    model: str | None = None,
    cache_dir=None,
    echo: Callable[[str], None] = print,
    plots: bool = False,
    record: bool = False,
    save_timeseries: bool = False,
) -> dict | None:
    """Run the supported cases of a cases file; write summary.json and spectra (time series and plots if asked).

    ``save_timeseries`` (implied by ``plots``) writes each case's 1 h records as CSV, about 5 MB and
    0.13 s of formatting per case. Also writes ``responses.nc`` (RAOs and spectra,
    :mod:`fowt_mdao.io.netcdf`) and, with ``record``, the final case in an OpenMDAO recorder
    (:func:`attach_recorder`).

    Cases the current model cannot compute (wind) are reported and left out of the summary. Under
    ``mpiexec -n N`` the cases are shared over the ranks (:mod:`fowt_mdao.parallel`): each rank
    writes its cases' files, rank 0 ``summary.json`` (and the figures); only rank 0 returns the summary.
    Figures come from the written files (:func:`fowt_mdao.io.result_plots.plot_run`, ``fowt-mdao plot``).
    """
    design, cases = load_design(design_path), load_cases(cases_path)
    check_sea_states(design, cases.cases, str(cases_path))  # before any computation
    ok, skipped = supported_cases(cases)
    w = parallel.world()
    for cid in skipped if w.root else ():
        echo(f"  case {cid}: not supported by this model; skipped")
    if not ok:
        raise PhysicsError("none of the cases is supported by this model yet")
    mine, out_dir, timer = start_share(w, design, list(ok), out, model, cache_dir, echo)
    save_timeseries = save_timeseries or plots

    def run_share() -> dict:
        if not mine:
            return {"results": {}, "total": 0.0, "seconds": {}}
        t0 = time.perf_counter()
        timer.restart()
        results = {}
        if record:
            prob = run_recorded(design, cases, mine, model, cache_dir, str(cases_path), timer, out_dir, w)
            finish_recording(prob)
            results = {cid: _case_results(prob, cid, ok[cid], out_dir, save_timeseries) for cid in mine}
        else:
            runner = CaseRunner(design, cases, model, cache_dir, str(cases_path), comm=w.local_comm)
            for cid, prob, slot in runner.run_all(mine):
                results[cid] = _case_results(prob, slot, ok[cid], out_dir, save_timeseries, cid)
                timer(cid)
        total = time.perf_counter() - t0
        return {"results": results, "total": total, "seconds": timer.seconds}

    parts = parallel.gather(w, parallel.collective(w, run_share))
    if not w.root:
        return None
    seconds = {k: v for p in parts for k, v in p["seconds"].items()}
    summary = {
        **model_choice(design, model),
        "design": str(design_path),
        "cases_file": str(cases_path),
        "cases": parallel.merge_cases([p["results"] for p in parts], list(ok)),
        "skipped_cases": {cid: "not supported by this model" for cid in skipped},
        "timing_s": {
            "total": max(p["total"] for p in parts),
            "design": parts[0]["seconds"].get("design", 0.0),
            "per_case": {cid: seconds.get(cid) for cid in ok},
        },
        **parallel.parallel_info(w, list(ok)),
    }
    write_json(out_dir / "summary.json", summary)
    write_netcdf(out_dir / "responses.nc", responses_dataset(out_dir, list(ok)))
    if plots:
        from fowt_mdao.io.result_plots import plot_run

        plot_run(out_dir)
    return summary


def prime_bem(design, model: str | None, cache_dir, comm=None) -> None:
    """Run the design step alone, which fills the BEM cache (rank 0, before the others build their cases)."""
    run_model_named(build_design_problem(design, model=model, cache_dir=cache_dir, comm=comm))


def _getter(prob: om.Problem, cid: str) -> Callable[[str], np.ndarray]:
    base = f"cases.{case_group_name(cid)}."
    return lambda name: np.asarray(prob.get_val(base + name))


def loaded_line(prob: om.Problem, cid: str) -> dict:
    """The most loaded line of a case (1-based number and anchor heading), whose loads the case reports."""
    mooring = prob.model.options["design"].mooring
    headings = tuple(mooring.line_headings_deg)
    k = most_loaded_line(prob.get_val(f"cases.{case_group_name(cid)}.fairlead_tension"), headings)
    return {"number": k + 1, "heading_deg": float(mooring.line_headings_deg[k])}


def case_series(prob: om.Problem, cid: str, case) -> dict[str, np.ndarray]:
    """A case's time series under the summary's keys and units."""
    get = _getter(prob, cid)
    keys = [k for k in SUMMARY_SERIES if k != "aero_thrust_kN" or case.has_wind]
    return {k: get(SUMMARY_SERIES[k][0]) * SUMMARY_SERIES[k][1] for k in keys}


def case_statistics(prob: om.Problem, cid: str, case, series: dict[str, np.ndarray] | None = None) -> dict:
    """A case's entry of ``summary.json``: statistics, equilibrium, the most loaded line and the rotor point.

    ``series``: the case's :func:`case_series`, when the caller already has it.
    """
    get = _getter(prob, cid)
    series = case_series(prob, cid, case) if series is None else series
    result = {
        "description": case.description,
        "environment": {
            "hs_m": case.hs_m,
            "tp_s": case.tp_s,
            "wind_speed_m_s": case.wind_speed_m_s,
            "turbulence_intensity": case.turbulence_intensity,
        },
        "mean": {k: float(v.mean()) for k, v in series.items()},
        "std": {k: float(v.std()) for k, v in series.items()},
        "max": {k: float(v.max()) for k, v in series.items()},
        "equilibrium": {
            "surge_m": float(get("mean_surge")[0]),
            "heave_m": float(get("mean_heave")[0]),
            "pitch_deg": float(np.rad2deg(get("mean_pitch")[0])),
            "fairlead_tension_kN": float(get("loaded_fairlead_tension")[0] / 1e3),
        },
        "loaded_line": loaded_line(prob, cid),
        "viscous_iterations": int(get("viscous_iterations")[0]),
    }
    if case.has_wind:
        result["rotor"] = {
            "thrust_kN": float(get("aero_thrust")[0] / 1e3),
            "power_MW": float(get("aero_power")[0] / 1e6),
            "rotor_speed_rpm": float(get("rotor_speed")[0]),
            "blade_pitch_deg": float(get("blade_pitch")[0]),
            "dthrust_du_kN_s_per_m": float(get("dthrust_du")[0] / 1e3),
        }
    return result


def _case_results(
    prob: om.Problem, slot: str, case, out_dir: Path, save_timeseries: bool, cid: str | None = None
) -> dict:
    """Statistics of case ``cid`` (default ``slot``), read at ``slot``; writes its spectra (and time series) as CSV."""
    cid = slot if cid is None else cid
    get = _getter(prob, slot)
    series = case_series(prob, slot, case)
    if save_timeseries:
        columns = {"time_s": get("time"), "wave_elevation_m": get("wave_elevation"), **series}
        write_csv(out_dir / f"timeseries_{cid}.csv", columns)
    psds = ({"wave": get("wave_psd")} if case.has_waves else {}) | {d: get(f"psd_{d}") for d in DOFS}
    raos = {d: get(f"rao_{d}_re") + 1j * get(f"rao_{d}_im") for d in DOFS} if case.has_waves else {}
    write_csv(out_dir / f"spectra_{cid}.csv", spectra_columns(get("omega"), psds, raos), fmt="%.10g")
    return case_statistics(prob, slot, case, series)


def hydro_report(design_path: str, solver: str | None = None, cache_dir=None) -> dict:
    """Hydrostatics, still-water natural frequencies and BEM coefficients (the ``hydro`` JSON)."""
    design = load_design(design_path)
    if solver:
        design = design.model_copy(update={"hydro": design.hydro.model_copy(update={"solver": solver})})
    prob = build_hydro_problem(design, cache_dir=cache_dir)
    run_model_named(prob)
    v = lambda name: np.asarray(prob.get_val(name))  # noqa: E731
    bem_comp = prob.model.design.bem
    return {
        "design": str(design_path),
        "solver": disciplines(design)["hydro"],
        "hydrostatics": {
            "displaced_volume_m3": v("displaced_volume").item(),
            "cb_z_m": v("cb_z").item(),
            "waterplane_area_m2": v("waterplane_area").item(),
            "c33_N_per_m": v("c33").item(),
            "c55_hydrostatic_Nm_per_rad": v("c55_hydrostatic").item(),
            "c55_gravitational_Nm_per_rad": v("c55_gravitational").item(),
            "c55_total_Nm_per_rad": v("c55_total").item(),
            "metacentric_height_m": v("metacentric_height").item(),
            "mass_kg": v("total_mass").item(),
            "cg_z_m": v("total_cg_z").item(),
            "platform_mass_kg": design.platform.mass_kg,
            "platform_cg_z_m": design.platform.cg_z_m,
            "tower_mass_kg": v("tower_mass").item(),
            "tower_cg_z_m": v("tower_cg_z").item(),
        },
        "mooring": {
            "equilibrium_heave_m": v("mean_heave").item(),
            "fairlead_tension_kN": (v("fairlead_tension") / 1e3).tolist(),
            "stiffness_surge_N_per_m": v("k_moor_11").item(),
        },
        "natural_frequencies_hz": {d: v(f"natural_frequency_{d}").item() for d in ("surge", "heave", "pitch")},
        "bem": {
            "omega_rad_s": v("bem_omega").tolist(),
            "n_panels": int(getattr(bem_comp, "n_panels", 0)),
            "added_mass": {k: v(f"A{k}").tolist() for k in ("11", "15", "33", "55")},
            "radiation_damping": {k: v(f"B{k}").tolist() for k in ("11", "15", "33", "55")},
            "excitation": {k: np.column_stack([v(f"X{k}_re"), v(f"X{k}_im")]).tolist() for k in ("1", "3", "5")},
        },
        "added_mass_inf": {k: v(f"A{k}_inf").item() for k in ("11", "15", "33", "55")},
    }
