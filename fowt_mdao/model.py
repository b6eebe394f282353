"""Model factory: validated config objects -> a set-up ``om.Problem`` with the design's values."""

import warnings
from pathlib import Path

import numpy as np

from fowt_mdao import om
from fowt_mdao.config import InputError, load_rotor
from fowt_mdao.config.dlc_schema import DesignLoadCases
from fowt_mdao.config.rotor_schema import Rotor
from fowt_mdao.config.schema import CasesFile, Design
from fowt_mdao.groups.c1 import DesignGroup, HydroGroup
from fowt_mdao.io.aero_table_file import provenance, read_aero_table
from fowt_mdao.options import DYNAMICS_ONLY, MOORING_ONLY, case_group_name, design_values
from fowt_mdao.physics.aero import AeroTable, band_dropped_variance, lookup
from fowt_mdao.physics.time_series import FftGrid, fft_grid
from fowt_mdao.physics.waves import wavenumber
from fowt_mdao.registry import MODEL_NAMES, disciplines, model_group


def supported_cases(cases: CasesFile | DesignLoadCases) -> tuple[dict, dict]:
    """Split cases into those the model computes and those it cannot (none at present)."""
    ok = {cid: c for cid, c in cases.cases.items() if c.has_waves or c.has_wind}
    skipped = {cid: c for cid, c in cases.cases.items() if cid not in ok}
    return ok, skipped


def load_aero(design: Design, cases: dict, analysis, cases_path: str = "<cases>") -> tuple[Rotor, AeroTable]:
    """Rotor file and aero table of a design, checked against the wind cases (no extrapolation)."""
    rotor = load_rotor(design.turbine.rotor_file)
    path = Path(design.turbine.aero_table)
    if not path.is_file():
        raise InputError(
            path,
            "turbine.aero_table",
            str(path),
            f"the wind cases of {cases_path} need the rotor's aero table; build it with `fowt-mdao "
            f"aero-precompute --rotor {design.turbine.rotor_file} --hub-height {design.turbine.hub_height_m:g} "
            f"--out {path}`",
        )
    table = read_aero_table(path)
    prov = provenance(table)
    if abs(prov["hub_height"] - design.turbine.hub_height_m) > 1e-6:
        raise InputError(
            design.turbine.aero_table,
            "hub_height",
            prov["hub_height"],
            f"the table was made for this hub height, the design has {design.turbine.hub_height_m} m",
        )
    if abs(table.duration - analysis.duration_s) > 1e-6:
        raise InputError(
            cases_path,
            "analysis.duration_s",
            analysis.duration_s,
            f"must equal the aero table's record length {table.duration:g} s",
        )
    grid = fft_grid(analysis.duration_s, analysis.time_step_s, analysis.omega_min_rad_s, analysis.omega_max_rad_s)
    for cid, case in cases.items():
        for key, value, axis in (
            ("wind_speed_m_s", case.wind_speed_m_s, table.wind_speed),
            ("turbulence_intensity", case.turbulence_intensity, table.turbulence_intensity),
        ):
            if value is None or not axis[0] <= value <= axis[-1]:
                raise InputError(
                    cases_path,
                    f"cases.{cid}.{key}",
                    value,
                    f"must lie within the aero table range [{axis[0]:g}, {axis[-1]:g}]",
                )
        warn_band(table, grid, cid, case, cases_path)
    return rotor, table


BREAKING_STEEPNESS = 1.0 / 7.0  # Hs over the peak wavelength beyond which waves break (Stokes' limit)


def check_sea_states(design: Design, cases: dict, cases_path: str = "<cases>") -> None:
    """Refuse sea states steeper than the breaking limit, 1/7 of the peak wavelength.

    The wavelength follows from the finite-depth dispersion relation at the design's water depth.
    """
    env = design.environment
    for cid, case in cases.items():
        if not case.has_waves:
            continue
        wavelength = 2.0 * np.pi / wavenumber(2.0 * np.pi / case.tp_s, env.water_depth_m, env.gravity_m_s2)
        limit = BREAKING_STEEPNESS * wavelength
        if case.hs_m > limit:
            raise InputError(
                cases_path,
                f"cases.{cid}.hs_m",
                case.hs_m,
                f"must not exceed the breaking limit, 1/7 of the peak wavelength ({wavelength:.1f} m at Tp "
                f"{case.tp_s:g} s in {env.water_depth_m:g} m of water): at most {limit:.2f} m",
            )


BAND_WARNING_FRACTION = 0.01  # share of the turbulent-thrust variance a band may drop silently


class BandWarning(UserWarning):
    """The response band leaves out part of a wind case's turbulent-thrust energy."""


def warn_band(table: AeroTable, grid: FftGrid, cid: str, case, cases_path: str) -> None:
    """Warn when the response band drops more than 1 % of a wind case's turbulent-thrust variance."""
    pt = lookup(table, case.wind_speed_m_s, case.turbulence_intensity, 0.0)
    dropped = band_dropped_variance(pt.thrust_fft, grid.k_lo, grid.k_hi)
    if dropped > BAND_WARNING_FRACTION:
        lo, hi = grid.k_lo * grid.d_omega, (grid.k_hi - 1) * grid.d_omega
        hint = (
            "a longer analysis.duration_s reaches lower frequencies"
            if grid.k_lo <= 1
            else "unset analysis.omega_min_rad_s to start at the record's fundamental"
        )
        warnings.warn(
            f"{cases_path}: case {cid}: the response band {lo:.4g}-{hi:.4g} rad/s leaves out "
            f"{dropped:.1%} of the turbulent-thrust variance ({hint})",
            BandWarning,
            stacklevel=2,
        )


def set_design_values(prob: om.Problem, design: Design, skip: frozenset = frozenset()) -> None:
    """Set a design's values (:func:`~fowt_mdao.options.design_values`) on a set-up problem, except ``skip``."""
    for name, (value, units) in design_values(design).items():
        if name not in skip:
            prob.set_val(name, value, units=units)


def build_hydro_problem(design: Design, cache_dir=None) -> om.Problem:
    """Problem for ``fowt-mdao hydro``: hydrostatics, BEM, still-water mooring, natural frequencies."""
    prob = om.Problem(HydroGroup(design=design, cache_dir=cache_dir), reports=False)
    prob.setup()
    set_design_values(prob, design, skip=DYNAMICS_ONLY)
    return prob


def build_design_problem(design: Design, model: str | None = None, cache_dir=None, comm=None) -> om.Problem:
    """Problem of the design step alone (hydrostatics, BEM): running it fills the BEM cache."""
    hydro = disciplines(design, model)["hydro"]
    prob = om.Problem(DesignGroup(design=design, cache_dir=cache_dir, hydro=hydro), comm=comm, reports=False)
    prob.setup()
    set_design_values(prob, design, skip=DYNAMICS_ONLY | MOORING_ONLY)
    return prob


def model_for_cases(
    model: str, design: Design, chosen: dict, analysis, cases_path: str, cache_dir=None, **options
) -> om.Group:
    """The C1 or C2 group for chosen cases, with the rotor and aero table their wind cases need.

    ``options`` are the group's others (``progress``, ``fatigue``, ``bounds``, ``statics_partials``).
    """
    windy = {cid: c for cid, c in chosen.items() if c.has_wind}
    rotor, table = load_aero(design, windy, analysis, cases_path) if windy else (None, None)
    return model_group(model)(
        design=design, cases=chosen, analysis=analysis, rotor=rotor, aero_table=table, cache_dir=cache_dir, **options
    )


def build_problem(
    design: Design,
    cases: CasesFile | DesignLoadCases,
    case_ids: list[str] | None = None,
    model: str | None = None,
    cache_dir=None,
    progress=None,
    cases_path: str = "<cases>",
    fatigue: dict | None = None,
    comm=None,
    statics_partials: str = "full",
) -> om.Problem:
    """A set-up problem for ``model`` (default: the design's ``model``) with the design's values and cases.

    ``statics_partials="balance"`` declares only the partials that the static balance's solver needs
    (:data:`~fowt_mdao.components.mooring_statics.STATICS_PARTIALS`): for a problem that is only run,
    never asked for total derivatives.

    ``comm``: the problem's MPI communicator (``MPI.COMM_SELF`` for one rank's share of the cases under
    ``mpiexec``; default OpenMDAO's, which needs petsc4py on more than one rank).
    """
    name = model or design.model
    if name not in MODEL_NAMES:
        raise ValueError(f"unknown model {name!r}; allowed: {', '.join(MODEL_NAMES)}")
    ok, _ = supported_cases(cases)
    chosen = {cid: ok[cid] for cid in (case_ids or list(ok))}
    check_sea_states(design, chosen, cases_path)
    group = model_for_cases(
        name,
        design,
        chosen,
        cases.analysis,
        cases_path,
        cache_dir,
        progress=progress,
        fatigue=fatigue,
        statics_partials=statics_partials,
    )
    prob = om.Problem(group, comm=comm, reports=False)
    prob.setup()
    set_design_values(prob, design)
    for cid, case in chosen.items():
        set_case_environment(prob, cid, case)
    return prob


def set_case_environment(prob: om.Problem, case_id: str, case) -> None:
    """Sea state and wind of one case on its CaseGroup (``cases.<name>``)."""
    base = f"cases.{case_group_name(case_id)}"
    if case.has_waves:
        prob.set_val(f"{base}.hs", case.hs_m, units="m")
        prob.set_val(f"{base}.tp", case.tp_s, units="s")
    if case.has_wind:
        prob.set_val(f"{base}.wind_speed", case.wind_speed_m_s, units="m/s")
        prob.set_val(f"{base}.turbulence_intensity", case.turbulence_intensity)
