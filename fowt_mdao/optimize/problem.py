"""The mooring-cost problem of Sec. 5 as an ``om.Problem``: variables, objective, constraints, driver, recorder."""

import importlib.util
from pathlib import Path

import numpy as np
from openmdao.core.driver import Driver

from fowt_mdao import om
from fowt_mdao.config import InputError
from fowt_mdao.config.optimization_schema import DriverSettings, OptimizationFile
from fowt_mdao.config.schema import CasesFile, Design
from fowt_mdao.groups.mooring_optimization import MooringOptimizationGroup
from fowt_mdao.model import model_for_cases, set_case_environment, set_design_values
from fowt_mdao.options import case_group_name, statics_bounds
from fowt_mdao.physics.mooring_design import cost_rate, shape_parameter
from fowt_mdao.physics.time_series import fft_grid
from fowt_mdao.registry import disciplines, mooring_loads_component

#: design variable -> (promoted name, units, Table 12 key in the optimisation file)
DESIGN_VARIABLES = {
    "alpha_moor": ("alpha_moor", None),
    "chain_diameter_m": ("chain_diameter", "m"),
    "anchor_radius_m": ("anchor_radius", "m"),
    "fairlead_depth_ratio": ("fairlead_depth_ratio", None),
}
RECORDED = ["line_cost", "line_mass", "line_length", "fairlead_z", "max_offset", "tension_mean", "tension_std"]


class FailureLog:
    """Mixin for a problem's model group: keeps each failed evaluation whichever driver runs it.

    Both drivers (and ``run_model``) evaluate the model through ``run_solve_nonlinear``; an
    evaluation that raises ``om.AnalysisError`` is logged in ``failures`` with its design
    variables (``LOGGED``: key -> (promoted name, units)) and the error's last line, then
    re-raised for the driver to back off.
    """

    LOGGED: dict[str, tuple[str, str | None]] = {}

    def initialize(self):
        super().initialize()
        self.failures: list[dict] = []

    def run_solve_nonlinear(self):
        try:
            super().run_solve_nonlinear()
        except om.AnalysisError as exc:
            design = {}
            for key, (name, units) in self.LOGGED.items():
                value = np.asarray(self.get_val(name, units=units), float)
                design[key] = float(value.item()) if value.size == 1 else value.tolist()
            self.failures.append({"design_variables": design, "error": str(exc).strip().splitlines()[-1][:300]})
            raise


class LoggedOptimizationGroup(FailureLog, MooringOptimizationGroup):
    """The Sec. 5 problem's model, keeping each failed evaluation (:class:`FailureLog`)."""

    LOGGED = DESIGN_VARIABLES


def initial_values(design: Design) -> dict[str, float]:
    """The design variables of a design file (alpha_moor from its line length)."""
    m = design.mooring
    span, height = m.anchor_radius_m - m.fairlead_radius_m, m.fairlead_z_m - m.anchor_z_m
    return {
        "alpha_moor": shape_parameter(m.unstretched_length_m, span, height),
        "chain_diameter_m": m.chain.nominal_diameter_m,
        "anchor_radius_m": m.anchor_radius_m,
        "fairlead_depth_ratio": -m.fairlead_z_m / design.platform.hull.draft_m,
    }


def effective_bounds(opt: OptimizationFile, design: Design) -> tuple[dict, tuple[float, float] | None]:
    """Design-variable bounds and line-length range of the Sec. 5 file (:func:`line_bounds`)."""
    return line_bounds(opt.design_variables, opt.constraints.line_length_m, opt.restrict_to_surrogate_domain, design)


def line_bounds(variables, line_length, restrict: bool, design: Design) -> tuple[dict, tuple[float, float] | None]:
    """The four line variables' bounds and the line-length range, narrowed to the mooring surrogate's domain if asked.

    The mooring surrogate was trained on line shapes alpha_moor within its ``domain`` (the central
    98 % of its samples) and lengths within the DOE's; outside, its loads are extrapolations that
    an optimiser would exploit. Narrowing applies to C1 and C2 alike, so both solve one problem.
    """
    bounds = {key: (b.lower, b.upper) for key, b in variables}
    length = (line_length.lower, line_length.upper) if line_length is not None else None
    if restrict:
        from fowt_mdao.surrogates.mooring_surrogate import MooringPredictor

        dom = MooringPredictor.load(design.mooring_loads.surrogate_model).metadata["domain"]
        lo, hi = bounds["alpha_moor"]
        bounds["alpha_moor"] = (max(lo, dom["alpha_moor"][0]), min(hi, dom["alpha_moor"][1]))
        lo, hi = length or dom["line_length_m"]
        length = (max(lo, dom["line_length_m"][0]), min(hi, dom["line_length_m"][1]))
    return bounds, length


def check_start(opt: OptimizationFile, design: Design) -> dict[str, float]:
    """The initial design variables, checked against their bounds (InputError naming the design file)."""
    start = initial_values(design)
    bounds, _ = effective_bounds(opt, design)
    for key, value in start.items():
        lo, hi = bounds[key]
        if not lo <= value <= hi:
            raise InputError(opt.design, key, value, f"the initial design lies outside [{lo:g}, {hi:g}]")
    return start


def exact_totals(design: Design, model: str) -> bool:
    """Whether every component of the problem declares its partials, so OpenMDAO's totals are exact.

    The time-domain mooring loads decide it (``DECLARES_PARTIALS`` of the registered component);
    the rest of the chain declares them.
    """
    return mooring_loads_component(disciplines(design, model)["mooring_loads"]).DECLARES_PARTIALS


def derivative_mode(design: Design, model: str) -> str:
    """OpenMDAO's derivative mode: the mooring loads' ``DERIVATIVE_MODE`` (MoorDyn's is forward only)."""
    return mooring_loads_component(disciplines(design, model)["mooring_loads"]).DERIVATIVE_MODE


def has_pyoptsparse() -> bool:
    """True when pyOptSparse can be imported."""
    return importlib.util.find_spec("pyoptsparse") is not None


def make_driver(settings: DriverSettings, path: str = "<optimization>") -> tuple[Driver, str]:
    """PyOptSparse IPOPT when importable (or asked for), else our cyipopt IpoptDriver; same options."""
    backend = settings.backend
    if backend == "pyoptsparse" and not has_pyoptsparse():
        raise InputError(path, "driver.backend", backend, "pyoptsparse is not installed; use auto or cyipopt")
    opts = {
        "tol": settings.tol,
        "acceptable_tol": settings.acceptable_tol,
        "acceptable_iter": settings.acceptable_iter,
        "acceptable_obj_change_tol": settings.acceptable_obj_change_tol,
        "max_iter": settings.max_iter,
        "print_level": settings.print_level,
    }
    if backend != "cyipopt" and has_pyoptsparse():
        driver = om.pyOptSparseDriver(optimizer="IPOPT", print_results=False)
        driver.opt_settings.update(opts | {"hessian_approximation": "limited-memory"})
        return driver, "pyOptSparseDriver(IPOPT)"
    from fowt_mdao.optimize.ipopt_driver import IpoptDriver

    return IpoptDriver(**opts), "IpoptDriver(cyipopt IPOPT)"


def attach_driver(
    prob: om.Problem, settings: DriverSettings, design: Design, model: str, path: str, recorded: list[str],
    recorder: Path | None, work_dir: Path | None,
) -> str:  # fmt: skip
    """IPOPT (:func:`make_driver`), its recorder and output folder on a problem not yet set up; returns its name.

    Finite-difference totals only for a registered mooring-loads component without partials.
    """
    if not exact_totals(design, model):
        prob.model.approx_totals(method="fd", step=settings.fd_step, form=settings.fd_form, step_calc="rel_avg")
    prob.driver, name = make_driver(settings, path)
    if work_dir is not None and "output_dir" in prob.driver.options:
        prob.driver.options["output_dir"] = str(work_dir)  # pyOptSparse's IPOPT.out
    prob.driver.recording_options["includes"] = recorded
    if recorder is not None:
        prob.driver.add_recorder(om.SqliteRecorder(str(recorder)))
    return name


def build_optimization(
    opt: OptimizationFile,
    design: Design,
    cases: CasesFile,
    model: str,
    recorder: Path | None = None,
    cache_dir=None,
    work_dir: Path | None = None,
) -> tuple[om.Problem, str]:
    """A set-up problem at the initial design; constraint limits still to be set (:func:`set_limits`)."""
    start = check_start(opt, design)
    case = cases.cases[opt.case]
    bounds = statics_bounds(design) | {"surge": (-opt.statics_surge_bound_m, opt.statics_surge_bound_m)}
    inner = model_for_cases(model, design, {opt.case: case}, cases.analysis, opt.cases, cache_dir, bounds=bounds)
    a, chain = cases.analysis, design.mooring.chain
    c = opt.cost
    group = LoggedOptimizationGroup(
        model=inner,
        case_path=f"cases.{case_group_name(opt.case)}",
        n_time=fft_grid(a.duration_s, a.time_step_s, a.omega_min_rad_s, a.omega_max_rad_s).n_time,
        anchor_z=design.mooring.anchor_z_m,
        mass_per_d2=chain.mass_per_d2_kg_m3,
        cost_per_kg=cost_rate(
            c.reference_cost_usd, c.reference_diameter_m, c.reference_length_m, chain.mass_per_d2_kg_m3
        ),
    )
    prob = om.Problem(group, reports=False)
    bounds, length = effective_bounds(opt, design)
    for key, (name, units) in DESIGN_VARIABLES.items():
        lo, hi = bounds[key]
        prob.model.add_design_var(name, lower=lo, upper=hi, ref0=lo, ref=hi, units=units)
    prob.model.add_objective("line_cost", ref=c.reference_cost_usd)
    prob.model.add_constraint("offset_ratio", upper=1.0)
    prob.model.add_constraint("tension_std_ratio", upper=1.0)
    if length is not None:
        prob.model.add_constraint("line_length", lower=length[0], upper=length[1], units="m", ref=length[1])
    name = attach_driver(prob, opt.driver, design, model, opt.cases, RECORDED, recorder, work_dir)
    prob.setup(mode=derivative_mode(design, model))
    set_design_values(prob, design, skip=frozenset({"fairlead_z", "line_length"}))
    set_case_environment(prob, opt.case, case)
    prob.set_val("draft", design.platform.hull.draft_m, units="m")
    for key, value in start.items():
        prob.set_val(DESIGN_VARIABLES[key][0], value, units=DESIGN_VARIABLES[key][1])
    return prob, name


def set_limits(prob: om.Problem, opt: OptimizationFile) -> dict[str, float]:
    """Constraint limits: the file's values, or the current (initial) design's after a model run."""
    c = opt.constraints
    offset = c.max_offset_m if c.max_offset_m is not None else prob.get_val("max_offset", units="m").item()
    std = c.tension_std_kN if c.tension_std_kN is not None else prob.get_val("tension_std", units="kN").item()
    limits = {"max_offset_m": float(offset), "tension_std_kN": float(std)}
    prob.set_val("offset_limit", limits["max_offset_m"], units="m")
    prob.set_val("tension_std_limit", limits["tension_std_kN"], units="kN")
    if not np.all(np.isfinite(list(limits.values()))):
        raise om.AnalysisError(f"non-finite constraint limits {limits}")
    return limits
