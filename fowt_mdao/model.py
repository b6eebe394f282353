"""Model factory: validated config objects -> a set-up ``om.Problem`` with the design's values."""

import numpy as np
import openmdao.api as om

from fowt_mdao.config.schema import CasesFile, Design
from fowt_mdao.groups.c1 import C1Group, HydroGroup, case_group_name

MODELS = ("C1",)


def design_values(d: Design) -> dict[str, tuple[object, str]]:
    """Promoted input name -> (value, units) for a design."""
    hull, plat, tur, moor = d.platform.hull, d.platform, d.turbine, d.mooring
    stations = hull.stations_z_m or list(np.linspace(-hull.draft_m, 0.0, len(hull.radii_m)))
    damp = plat.additional_damping
    return {
        "hull_stations_z": (stations, "m"),
        "hull_radii": (hull.radii_m, "m"),
        "platform_mass": (plat.mass_kg, "kg"),
        "platform_cg_z": (plat.cg_z_m, "m"),
        "platform_pitch_inertia": (plat.pitch_inertia_cg_kg_m2, "kg*m**2"),
        "rna_mass": (tur.rna.mass_kg, "kg"),
        "rna_cg_z": (tur.rna.cg_z_m, "m"),
        "rna_pitch_inertia": (tur.rna.pitch_inertia_cg_kg_m2, "kg*m**2"),
        "tower_stations_z": (tur.tower.stations_z_m, "m"),
        "tower_outer_diameter": (tur.tower.outer_diameter_m, "m"),
        "tower_wall_thickness": (tur.tower.wall_thickness_m, "m"),
        "tower_density": (tur.tower.material_density_kg_m3, "kg/m**3"),
        "chain_diameter": (moor.chain.nominal_diameter_m, "m"),
        "fairlead_radius": (moor.fairlead_radius_m, "m"),
        "fairlead_z": (moor.fairlead_z_m, "m"),
        "anchor_radius": (moor.anchor_radius_m, "m"),
        "line_length": (moor.unstretched_length_m, "m"),
        "additional_damping_surge": (damp.surge_N_s_m, "N*s/m"),
        "additional_damping_heave": (damp.heave_N_s_m, "N*s/m"),
        "additional_damping_pitch": (damp.pitch_N_m_s_rad, "N*m*s/rad"),
    }


def supported_cases(cases: CasesFile) -> tuple[dict, dict]:
    """Split cases into those the current model computes (waves only) and those it cannot (wind)."""
    ok = {cid: c for cid, c in cases.cases.items() if c.has_waves and not c.has_wind}
    skipped = {cid: c for cid, c in cases.cases.items() if cid not in ok}
    return ok, skipped


_DYNAMICS_ONLY = {"additional_damping_surge", "additional_damping_heave", "additional_damping_pitch"}


def _set_design(prob: om.Problem, design: Design, skip: frozenset = frozenset()) -> None:
    for name, (value, units) in design_values(design).items():
        if name not in skip:
            prob.set_val(name, value, units=units)


def build_hydro_problem(design: Design, cache_dir=None) -> om.Problem:
    """Problem for ``fowt-mdao hydro``: hydrostatics, BEM, still-water mooring, natural frequencies."""
    prob = om.Problem(HydroGroup(design=design, cache_dir=cache_dir), reports=False)
    prob.setup()
    _set_design(prob, design, skip=frozenset(_DYNAMICS_ONLY))
    return prob


def build_problem(
    design: Design,
    cases: CasesFile,
    case_ids: list[str] | None = None,
    model: str = "C1",
    cache_dir=None,
    progress=None,
) -> om.Problem:
    """A set-up problem for ``model`` with the design's values and each case's sea state."""
    if model not in MODELS:
        raise ValueError(f"model {model!r} is not available yet; allowed: {', '.join(MODELS)}")
    ok, _ = supported_cases(cases)
    chosen = {cid: ok[cid] for cid in (case_ids or list(ok))}
    prob = om.Problem(
        C1Group(design=design, cases=chosen, analysis=cases.analysis, cache_dir=cache_dir, progress=progress),
        reports=False,
    )
    prob.setup()
    _set_design(prob, design)
    for cid, case in chosen.items():
        base = f"cases.{case_group_name(cid)}"
        prob.set_val(f"{base}.hs", case.hs_m, units="m")
        prob.set_val(f"{base}.tp", case.tp_s, units="s")
    return prob
