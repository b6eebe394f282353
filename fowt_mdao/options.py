"""Validated design and cases -> the option objects that components and groups take.

The one translation layer between ``config/`` and the OpenMDAO model: groups call these and wire
what they return, and the model factory calls them to set values. Nothing here builds a model.
"""

import numpy as np

from fowt_mdao.adapters.moordyn_sim import CHAIN_HYDRO_KEYS
from fowt_mdao.config.schema import Design
from fowt_mdao.physics.fatigue import SNCurve, directionality_factor
from fowt_mdao.physics.mooring import ChainProperties, MooringLayout, taut_surge_limits
from fowt_mdao.physics.time_series import FftGrid


def chain_properties(design: Design) -> ChainProperties:
    """Chain coefficients of a design (Table 11)."""
    c = design.mooring.chain
    return ChainProperties(c.mass_per_d2_kg_m3, c.ea_per_d2_N_m2, c.ea_per_d3_N_m3, c.volumetric_diameter_ratio)


def mooring_layout(design: Design) -> MooringLayout:
    """The physics mooring layout of a design."""
    m = design.mooring
    return MooringLayout(
        headings_deg=tuple(m.line_headings_deg),
        fairlead_radius=m.fairlead_radius_m,
        fairlead_z=m.fairlead_z_m,
        anchor_radius=m.anchor_radius_m,
        anchor_z=m.anchor_z_m,
        unstretched_length=m.unstretched_length_m,
        nominal_diameter=m.chain.nominal_diameter_m,
        chain=chain_properties(design),
    )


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
        "rna_mass": (tur.rna.total_mass, "kg"),
        "rna_cg_x": (tur.rna.cg_x, "m"),
        "rna_cg_z": (tur.rna.cg_z, "m"),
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


#: design inputs that only the dynamics and only the mooring read (left unset by the design step)
DYNAMICS_ONLY = frozenset({"additional_damping_surge", "additional_damping_heave", "additional_damping_pitch"})
MOORING_ONLY = frozenset({"chain_diameter", "fairlead_radius", "fairlead_z", "anchor_radius", "line_length"})


def hydrostatics_options(d: Design) -> dict:
    """SparHydrostatics options of a design."""
    env = d.environment
    return dict(
        n_hull=len(d.platform.hull.radii_m),
        n_tower=len(d.turbine.tower.stations_z_m),
        rho=env.rho_water_kg_m3,
        g=env.gravity_m_s2,
    )


def bem_options(d: Design, solver: str, cache_dir=None, progress=None) -> dict:
    """Options of the BEM component of ``solver`` (CapytaineBEM, or BEMSurrogate with its file)."""
    env = d.environment
    surrogate = dict(model_path=d.hydro.surrogate_model, fallback=d.hydro.fallback) if solver == "surrogate" else {}
    return dict(
        **surrogate,
        n_hull=len(d.platform.hull.radii_m),
        omega=np.asarray(d.hydro.omega_rad_s, float),
        water_depth=env.water_depth_m,
        rho=env.rho_water_kg_m3,
        g=env.gravity_m_s2,
        max_panel_size=d.hydro.max_panel_size_m,
        n_azimuth=d.hydro.n_azimuth,
        waterline_refinement=d.hydro.waterline_refinement,
        lid=d.hydro.lid,
        min_panels_per_wavelength=d.hydro.min_panels_per_wavelength,
        cache_dir=cache_dir,
        on_done=progress,
    )


def statics_bounds(d: Design, max_strain: float = 0.02) -> dict:
    """Bounds on the mean offsets: surge within every line's taut limit at ``max_strain``.

    At those surges a line, stretched by ``max_strain`` (MoorPyMooring's limit), would be straight
    from anchor to fairlead (:func:`~fowt_mdao.physics.mooring.taut_surge_limits`); beyond them
    MoorPy fails, so Broyden's steps are kept inside.
    """
    return {
        "surge": taut_surge_limits(mooring_layout(d), max_strain),
        "heave": (-0.25 * d.platform.hull.draft_m, 0.25 * d.platform.hull.draft_m),
        "pitch": (-0.3, 0.3),
    }


def mooring_options(d: Design) -> dict:
    """MooringStatics options of a design."""
    env = d.environment
    return dict(
        headings_deg=tuple(d.mooring.line_headings_deg),
        water_depth=env.water_depth_m,
        rho=env.rho_water_kg_m3,
        g=env.gravity_m_s2,
        chain=chain_properties(d),
    )


def mooring_loads_options(d: Design, method: str, dt: float) -> dict:
    """Options of the time-domain mooring-loads component beyond the mooring geometry."""
    if method == "quasi-static":
        return {"method": method}
    if method == "moordyn":
        chain = d.mooring.chain
        hydro = {key: getattr(chain, key) for key in CHAIN_HYDRO_KEYS}
        return {"method": method, "dt": dt, "line_hydro": hydro}
    ml = d.mooring_loads
    return {"method": method, "model_path": ml.surrogate_model, "fallback": ml.fallback, "dt": dt}


def case_group_name(case_id: str) -> str:
    """Subsystem name of a case: '1.1' -> 'case_1_1'."""
    return "case_" + "".join(ch if ch.isalnum() else "_" for ch in case_id)


def fatigue_options(design: Design, dlc) -> dict:
    """FatigueDamage / LifetimeFatigue options of a design-load-case file (curves, R_mu, allowances)."""
    f, a = dlc.fatigue, dlc.analysis
    curves = {
        loc: SNCurve(name, f.sn_curves[name].m, f.sn_curves[name].a)
        for loc, name in (("tower_base", f.tower_base_curve), ("fairlead", f.fairlead_curve))
    }
    case = dict(
        n_tower=len(design.turbine.tower.stations_z_m),
        dt=a.time_step_s,
        curves=curves,
        r_mu=directionality_factor(dlc.wave_rose.directions_deg, dlc.wave_rose.probabilities),
        scf=f.tower_base_scf,
        corrosion_allowance=f.chain_corrosion_mm_per_year * 1e-3 * f.design_life_years,
        half_cycles=f.half_cycles,
        del_reference_cycles=f.del_reference_cycles_per_hour * a.duration_s / 3600.0,
        g=design.environment.gravity_m_s2,
    )
    probabilities = {cid: c.probability for cid, c in dlc.cases.items() if c.kind == "fatigue"}
    return dict(case=case, probabilities=probabilities, design_life_hours=f.design_life_years * f.hours_per_year)


def _rotor_geometry(d: Design, rotor) -> dict:
    return dict(
        hub_height=d.turbine.hub_height_m,
        overhang=rotor.overhang_m if rotor else 0.0,
        shaft_tilt_deg=rotor.shaft_tilt_deg if rotor else 0.0,
    )


def case_options(
    d: Design,
    analysis,
    grid: FftGrid,
    case_id: str,
    case,
    mooring_loads: str,
    rotor=None,
    aero_table=None,
    fatigue: dict | None = None,
    bounds: dict | None = None,
    progress=None,
    statics_partials: str = "full",
) -> dict:
    """CaseGroup options of one case: statics, aero, dynamics, time series, loads and fatigue."""
    a, geo = analysis, _rotor_geometry(d, rotor)
    flags = dict(waves=case.has_waves, wind=case.has_wind)
    tower = dict(
        n_tower=len(d.turbine.tower.stations_z_m),
        rho_air=rotor.air_density_kg_m3 if rotor else 1.225,
        shear_exponent=rotor.shear_exponent if rotor else 0.2,
        g=d.environment.gravity_m_s2,
        **geo,
    )
    dynamics = dict(
        grid=grid,
        bem_omega=np.asarray(d.hydro.omega_rad_s, float),
        n_hull=len(d.platform.hull.radii_m),
        rho=d.environment.rho_water_kg_m3,
        drag_coefficient=d.platform.drag_coefficient,
        gamma=case.gamma,
        viscous_rtol=a.viscous_rtol,
        borgman_velocity=a.borgman_velocity,
        **geo,
        **flags,
    )
    time_series = dict(
        grid=grid,
        seed=a.seed if case.seed is None else case.seed,
        hub_height=d.turbine.hub_height_m,
        label=case_id,
        on_done=progress,
        **flags,
    )
    return dict(
        mooring=mooring_options(d),
        aero=dict(table=aero_table, grid=grid, **geo) if case.has_wind else None,
        dynamics=dynamics,
        time_series=time_series,
        tower=tower,
        fatigue=fatigue["case"] if fatigue and case_id in fatigue["probabilities"] else None,
        bounds=bounds or statics_bounds(d),
        statics_partials=statics_partials,
        mooring_loads=mooring_loads_options(d, mooring_loads, grid.dt),
    )
