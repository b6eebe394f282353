"""The spar and mooring co-design as an ``om.Problem``: hull and line variables, cost, limit states, driver."""

from pathlib import Path

import numpy as np

from fowt_mdao import om
from fowt_mdao.config import InputError
from fowt_mdao.config.codesign_schema import CodesignFile
from fowt_mdao.config.schema import Design
from fowt_mdao.groups.codesign import CodesignGroup
from fowt_mdao.model import model_for_cases, set_case_environment, set_design_values
from fowt_mdao.optimize.problem import (
    DESIGN_VARIABLES,
    FailureLog,
    attach_driver,
    derivative_mode,
    initial_values,
    line_bounds,
)
from fowt_mdao.options import case_group_name, fatigue_options, mooring_options, statics_bounds
from fowt_mdao.physics.mooring_design import cost_rate
from fowt_mdao.physics.time_series import fft_grid

#: hull design variable -> (promoted name, units)
HULL_VARIABLES = {"draft_m": ("draft", "m"), "radii_m": ("hull_radii", "m")}
MASS_OUTPUTS = frozenset({"platform_mass", "platform_cg_z", "platform_pitch_inertia"})
UTILISATIONS = ("fatigue_tower_base", "fatigue_fairlead", "tension", "offset", "acc", "pitch")
PERIODS = ("heave_period", "pitch_period")


def utilisations(cfg: CodesignFile) -> tuple[str, ...]:
    """The limit states a co-design constrains (the natural periods when a minimum is set)."""
    return UTILISATIONS + (PERIODS if cfg.constraints.min_natural_period_s is not None else ())


class LoggedCodesignGroup(FailureLog, CodesignGroup):
    """The co-design problem's model, keeping each failed evaluation (:class:`FailureLog`)."""

    LOGGED = HULL_VARIABLES | DESIGN_VARIABLES


def check_codesign_start(cfg: CodesignFile, design: Design) -> dict[str, float | np.ndarray]:
    """The initial design variables, checked against their bounds (InputError naming the design file)."""
    hull = design.platform.hull
    start: dict = {"draft_m": hull.draft_m, "radii_m": np.array(hull.radii_m)} | initial_values(design)
    bounds, _ = codesign_bounds(cfg, design)
    for key, value in start.items():
        lo, hi = bounds[key]
        if np.any(np.asarray(value) < lo) or np.any(np.asarray(value) > hi):
            raise InputError(cfg.design, key, value, f"the initial design lies outside [{lo:g}, {hi:g}]")
    return start


def codesign_bounds(cfg: CodesignFile, design: Design) -> tuple[dict, tuple[float, float] | None]:
    """Bounds of every design variable and the line-length range."""
    c, h = cfg.constraints, cfg.design_variables.hull
    bounds, length = line_bounds(
        cfg.design_variables.mooring, c.line_length_m, cfg.restrict_to_surrogate_domain, design
    )
    return bounds | {
        "draft_m": (h.draft_m.lower, h.draft_m.upper),
        "radii_m": (h.radius_m.lower, h.radius_m.upper),
    }, length


def build_codesign(
    cfg: CodesignFile, design: Design, dlc, model: str, recorder: Path | None = None, cache_dir=None, work_dir=None
) -> tuple[om.Problem, str]:
    """A set-up co-design problem at the initial design; fatigue limits still to be set (:func:`set_fatigue_limits`)."""
    start = check_codesign_start(cfg, design)
    # a surrogate queried outside its domain is a failed evaluation here, never a silent switch of
    # model (a Capytaine fallback would make the hull's derivatives jump at the domain's edge)
    design = design.model_copy(
        update={
            "hydro": design.hydro.model_copy(update={"fallback": "none"}),
            "mooring_loads": design.mooring_loads.model_copy(update={"fallback": "none"}),
        }
    )
    ids = cfg.case_ids or list(dlc.cases)
    chosen = {cid: dlc.cases[cid] for cid in ids}
    fat = fatigue_options(design, dlc)
    fat = fat | {"probabilities": {cid: p for cid, p in fat["probabilities"].items() if cid in chosen}}
    bounds = statics_bounds(design) | {"surge": (-cfg.statics_surge_bound_m, cfg.statics_surge_bound_m)}
    inner = model_for_cases(model, design, chosen, dlc.analysis, cfg.cases, cache_dir, fatigue=fat, bounds=bounds)
    a, env, chain, c = dlc.analysis, design.environment, design.mooring.chain, cfg.constraints
    hull = design.platform.hull
    group = LoggedCodesignGroup(
        model=inner,
        case_paths=[f"cases.{case_group_name(cid)}" for cid in ids],
        n_time=fft_grid(a.duration_s, a.time_step_s, a.omega_min_rad_s, a.omega_max_rad_s).n_time,
        n_hull=len(hull.radii_m),
        mass=dict(
            n_tower=len(design.turbine.tower.stations_z_m),
            freeboard=hull.freeboard_m,
            shell_density=cfg.hull.steel_density_kg_m3,
            rho=env.rho_water_kg_m3,
            g=env.gravity_m_s2,
        ),
        statics=mooring_options(design),
        anchor_z=design.mooring.anchor_z_m,
        mass_per_d2=chain.mass_per_d2_kg_m3,
        cost=dict(
            steel_usd_per_t=cfg.cost.hull_steel_usd_per_t.value,
            ballast_usd_per_t=cfg.cost.ballast_usd_per_t.value,
            chain_usd_per_kg=cost_rate(
                cfg.cost.chain.reference_cost_usd,
                cfg.cost.chain.reference_diameter_m,
                cfg.cost.chain.reference_length_m,
                chain.mass_per_d2_kg_m3,
            ),
            n_lines=len(design.mooring.line_headings_deg),
        ),
        limits=dict(
            dff={"tower_base": c.fatigue_tower_base.dff, "fairlead": c.fatigue_fairlead.dff},
            tension_safety_factor=c.tension_safety_factor,
            grade=chain.grade,
            offset_limit=c.max_offset_fraction_of_depth * env.water_depth_m,
            acc_limit=c.max_nacelle_acc_m_s2,
            pitch_limit=float(np.deg2rad(c.max_pitch_deg)),
            period_limit=c.min_natural_period_s,
        ),
        n_bem=len(design.hydro.omega_rad_s),
    )
    prob = om.Problem(group, reports=False)
    bounds, length = codesign_bounds(cfg, design)
    for key, (name, units) in (HULL_VARIABLES | DESIGN_VARIABLES).items():
        lo, hi = bounds[key]
        prob.model.add_design_var(name, lower=lo, upper=hi, ref0=lo, ref=hi, units=units)
    prob.model.add_objective("total_cost", ref=1e7)
    for name in utilisations(cfg):
        prob.model.add_constraint(f"{name}_utilisation", upper=1.0)
    prob.model.add_constraint("system_metacentric_height", lower=cfg.hull.gm_min_m, units="m", ref=cfg.hull.gm_min_m)
    if length is not None:
        prob.model.add_constraint("line_length", lower=length[0], upper=length[1], units="m", ref=length[1])
    if cfg.restrict_to_surrogate_domain:
        # with the draft free, the fairlead depth ratio alone no longer keeps the fairlead's height
        # above the anchor inside the mooring surrogate's training range
        from fowt_mdao.surrogates.mooring_surrogate import MooringPredictor

        low, high = MooringPredictor.load(design.mooring_loads.surrogate_model).metadata["domain"]["height_m"]
        z_anchor = design.mooring.anchor_z_m
        prob.model.add_constraint("fairlead_z", lower=z_anchor + low, upper=z_anchor + high, units="m", ref=-z_anchor)
    recorded = ["total_cost", "*_utilisation", "system_metacentric_height"]
    name = attach_driver(prob, cfg.driver, design, model, cfg.cases, recorded, recorder, work_dir)
    # reverse: each limit state is one response over all the cases (forward would seed all 14
    # design variables through every case); MoorDyn's loads differentiate forward only
    prob.setup(mode="fwd" if derivative_mode(design, model) == "fwd" else "rev")
    set_design_values(prob, design, skip=MASS_OUTPUTS | {"fairlead_z", "line_length", "hull_stations_z"})
    for cid, case in chosen.items():
        set_case_environment(prob, cid, case)
    wall = cfg.hull.wall_thickness_m
    prob.set_val("shell_wall_thickness", np.broadcast_to(np.asarray(wall, float), (len(hull.radii_m) + 1,)), units="m")
    prob.set_val("ballast_density", cfg.hull.ballast_density_kg_m3, units="kg/m**3")
    for key, value in start.items():
        variable, units = (HULL_VARIABLES | DESIGN_VARIABLES)[key]
        prob.set_val(variable, value, units=units)
    return prob, name


def set_fatigue_limits(prob: om.Problem, cfg: CodesignFile) -> dict[str, float]:
    """Fatigue damage limits: 1, or the current (initial) design's DFF x damage after a model run."""
    limits = {}
    for loc in ("tower_base", "fairlead"):
        spec = getattr(cfg.constraints, f"fatigue_{loc}")
        damage = prob.get_val(f"lifetime_damage_{loc}").item()
        limits[loc] = float(spec.dff * damage) if spec.limit == "initial" else float(spec.limit)
        prob.set_val(f"damage_limit_{loc}", limits[loc])
    return limits
