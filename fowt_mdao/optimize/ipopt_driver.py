"""IpoptDriver: IPOPT through cyipopt (``cyipopt-wheels``) as an OpenMDAO Driver, for when pyOptSparse is absent.

It mirrors what ``om.pyOptSparseDriver(optimizer="IPOPT")`` does for this project: bounds and
(in)equality constraints in driver scaling, objective and constraint gradients from the model's
total derivatives (from the components' declared partials), a recorded iteration per
model evaluation. An evaluation that raises ``om.AnalysisError`` is reported to IPOPT as an
evaluation error (``CyIpoptEvaluationError``), whose line search then cuts the step back (as
pyOptSparse's ``fail=1`` does); the problem's model logs them
(:class:`~fowt_mdao.optimize.problem.LoggedOptimizationGroup`), and ``failed_gradients`` counts
the gradients that failed.
"""

import time

import numpy as np
from openmdao.core.driver import Driver, RecordingDebugging

from fowt_mdao import om
from fowt_mdao.adapters import require


class IpoptDriver(Driver):
    """IPOPT (interior point, limited-memory Hessian) on the problem's design variables and constraints."""

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        for key in ("optimization", "inequality_constraints", "equality_constraints", "two_sided_constraints"):
            self.supports[key] = True
        for key in ("multiple_objectives", "integer_design_vars", "active_set", "linear_constraints"):
            self.supports[key] = False
        self.supports["simultaneous_derivatives"] = False
        self.supports["total_jac_sparsity"] = False
        self.supports["gradients"] = True
        self.opt_settings: dict = {}
        self.status: dict = {}
        self.failed_gradients = 0

    def _declare_options(self):
        self.options.declare("tol", 1e-6, lower=0.0, desc="IPOPT tol (scaled NLP error)")
        self.options.declare("acceptable_tol", 1e-4, lower=0.0, desc="IPOPT acceptable_tol")
        self.options.declare("acceptable_iter", 15, lower=0, desc="IPOPT acceptable_iter")
        self.options.declare("acceptable_obj_change_tol", 1e20, lower=0.0, desc="IPOPT acceptable_obj_change_tol")
        self.options.declare("max_iter", 100, lower=1, desc="IPOPT iteration limit")
        self.options.declare("print_level", 0, lower=0, upper=12, desc="IPOPT output verbosity")

    def _get_name(self) -> str:
        return "IpoptDriver_IPOPT"

    # -- evaluation -------------------------------------------------------------------------------
    def _evaluate(self, x: np.ndarray) -> bool:
        """Run the model at x (driver scaling) unless it was the last point; False when it failed."""
        if self._last_x is not None and np.array_equal(x, self._last_x):
            return self._last_ok
        self._vectors["design_var"].set_data(x, driver_scaling=True)  # as OpenMDAO's own drivers do
        self._set_design_vars(driver_scaling=True)
        ok = True
        with RecordingDebugging(self._get_name(), self.iter_count, self):
            self.iter_count += 1
            try:
                self._run_solve_nonlinear()
            except om.AnalysisError:
                ok = False
        self._last_x, self._last_ok = x.copy(), ok
        if ok:
            self._obj_val = float(next(iter(self.get_objective_values().values())).item())
            cons = self.get_constraint_values()
            self._con_val = np.concatenate([np.atleast_1d(cons[c]) for c in self._con_names] or [np.zeros(0)])
        return ok

    def _fail(self):
        """Tell IPOPT that the evaluation failed: its line search then cuts the step back."""
        raise self._cyipopt.CyIpoptEvaluationError()

    def _objective(self, x):
        return self._obj_val if self._evaluate(x) else self._fail()

    def _constraints(self, x):
        return self._con_val if self._evaluate(x) else self._fail()

    def _totals(self, x) -> np.ndarray | None:
        if not self._evaluate(x):
            return None
        if self._jac_x is None or not np.array_equal(x, self._jac_x):
            cached = (self._last_x, self._last_ok, self._obj_val, self._con_val)
            try:
                jac = self._compute_totals(of=self._of, wrt=self._dv_names, return_format="array")
            except om.AnalysisError:
                # both steps of a component's own difference failed: IPOPT backs off, as for a value
                self.failed_gradients += 1
                return None
            finally:
                # finite-difference totals (a component without partials) move the model, but the
                # values at x stay valid: no second recorded run at x
                self._last_x, self._last_ok, self._obj_val, self._con_val = cached
            self._jac, self._jac_x = np.atleast_2d(jac), x.copy()
        return self._jac

    def _gradient(self, x):
        jac = self._totals(x)
        return jac[0] if jac is not None else self._fail()

    def _jacobian(self, x):
        jac = self._totals(x)
        return jac[1:].ravel() if jac is not None else self._fail()

    # -- run --------------------------------------------------------------------------------------
    def run(self) -> bool:
        """Optimise; returns True on failure (OpenMDAO's convention)."""
        cyipopt = self._cyipopt = require("cyipopt", "optimize")
        self.result.reset()
        self.iter_count, self.failed_gradients = 0, 0
        self._last_x, self._last_ok, self._jac_x = None, False, None
        self._dv_names, self._dv_slices, n = _design_layout(self)
        self._con_names = list(self._cons)
        self._n_con = int(sum(self._cons[c]["size"] for c in self._con_names))
        self._of = list(self._objs) + self._con_names
        values = self.get_design_var_values()
        x0 = np.concatenate([np.atleast_1d(values[v]) for v in self._dv_names]).astype(float)
        lb, ub = np.empty(n), np.empty(n)
        dv_bounds = self._autoscaler.get_bounds_scaling("design_var")  # in driver scaling
        for v in self._dv_names:
            b = dv_bounds[v]
            lb[self._dv_slices[v]], ub[self._dv_slices[v]] = _bound(b.lower, -1.0), _bound(b.upper, 1.0)
        cl, cu = [], []
        con_bounds = self._autoscaler.get_bounds_scaling("constraint")
        for c in self._con_names:
            b, size = con_bounds[c], int(self._cons[c]["size"])
            if b.equals is not None:
                lo = hi = b.equals
            else:
                lo, hi = _bound(b.lower, -1.0), _bound(b.upper, 1.0)
            cl.append(np.broadcast_to(lo, size))
            cu.append(np.broadcast_to(hi, size))
        if not self._evaluate(x0):
            raise om.AnalysisError("IpoptDriver: the initial design fails to evaluate")
        nlp = cyipopt.Problem(
            n=n,
            m=self._n_con,
            problem_obj=_Callbacks(self),
            lb=lb,
            ub=ub,
            cl=np.concatenate(cl) if cl else np.zeros(0),
            cu=np.concatenate(cu) if cu else np.zeros(0),
        )
        settings = {
            "tol": self.options["tol"],
            "acceptable_tol": self.options["acceptable_tol"],
            "acceptable_iter": self.options["acceptable_iter"],
            "acceptable_obj_change_tol": self.options["acceptable_obj_change_tol"],
            "max_iter": self.options["max_iter"],
            "print_level": self.options["print_level"],
            "hessian_approximation": "limited-memory",
            "sb": "yes",
        } | self.opt_settings
        for key, value in settings.items():
            nlp.add_option(key, value)
        t0 = time.perf_counter()
        x, info = nlp.solve(x0)
        self._last_x = None
        self._evaluate(x)  # leave the model at the returned point
        self.status = {
            "status": int(info["status"]),
            "message": _text(info["status_msg"]),
            "iterations": self._ipopt_iterations,
            "wall_time_s": time.perf_counter() - t0,
        }
        # 0 solved, 1 solved to acceptable level
        return info["status"] not in (0, 1)


def _design_layout(driver) -> tuple[list[str], dict[str, slice], int]:
    """Design-variable names, their slices in the driver's flat vector, and its length."""
    names, slices, start = list(driver._designvars), {}, 0
    for n in names:
        size = int(driver._designvars[n]["size"])
        slices[n] = slice(start, start + size)
        start += size
    return names, slices, start


def _bound(value, sign: float) -> np.ndarray:
    """A constraint bound for IPOPT: None or |value| >= 1e29 (OpenMDAO's 'none') becomes +-2e19 (IPOPT's)."""
    if value is None:
        return np.array(sign * 2e19)
    value = np.asarray(value, float)
    return np.where(np.abs(value) >= 1e29, sign * 2e19, value)


def _text(msg) -> str:
    return msg.decode() if isinstance(msg, bytes) else str(msg)


class _Callbacks:
    """The cyipopt problem object: values, gradients, iteration count."""

    def __init__(self, driver: IpoptDriver):
        self.d = driver
        driver._ipopt_iterations = 0

    def objective(self, x):
        return self.d._objective(x)

    def gradient(self, x):
        return self.d._gradient(x)

    def constraints(self, x):
        return self.d._constraints(x)

    def jacobian(self, x):
        return self.d._jacobian(x)

    def intermediate(self, alg_mod, iter_count, *args):
        self.d._ipopt_iterations = int(iter_count)
        return True
