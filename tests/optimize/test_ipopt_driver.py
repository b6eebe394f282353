"""IpoptDriver against SciPy on an analytic problem, with failed evaluations, and the pyOptSparse path."""

import numpy as np
import openmdao.api as om
import pytest
from openmdao.utils.assert_utils import assert_near_equal

pytest.importorskip("cyipopt")
from fowt_mdao.optimize.ipopt_driver import IpoptDriver  # noqa: E402


class Paraboloid(om.ExplicitComponent):
    """f = (x - 3)^2 + x y + (y + 4)^2 - 3; raises AnalysisError where x > fail_above."""

    def initialize(self):
        self.options.declare("fail_above", default=np.inf)
        self.options.declare("calls", default=[])

    def setup(self):
        self.add_input("x", 0.0)
        self.add_input("y", 0.0)
        self.add_output("f", 0.0)
        self.add_output("g", 0.0)

    def compute(self, inputs, outputs):
        x, y = inputs["x"].item(), inputs["y"].item()
        self.options["calls"].append(x)
        if x > self.options["fail_above"]:
            raise om.AnalysisError(f"x = {x} is infeasible")
        outputs["f"] = (x - 3.0) ** 2 + x * y + (y + 4.0) ** 2 - 3.0
        outputs["g"] = x + y


def problem(driver, fail_above=np.inf, fd=True):
    """Driver scaling as in the mooring problem: variables mapped to [0, 1], scaled objective and constraint."""
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("p", Paraboloid(fail_above=fail_above, calls=[]), promotes=["*"])
    prob.model.add_design_var("x", lower=-50.0, upper=50.0, ref0=-50.0, ref=50.0)
    prob.model.add_design_var("y", lower=-50.0, upper=50.0, ref0=-50.0, ref=50.0)
    prob.model.add_objective("f", ref=10.0)
    prob.model.add_constraint("g", upper=-1.0, ref=2.0)  # x + y <= -1
    if fd:
        prob.model.approx_totals(method="fd", step=1e-6)
    prob.driver = driver
    prob.setup()
    prob.set_val("x", 0.0)
    prob.set_val("y", 0.0)
    return prob


def reference():
    prob = problem(om.ScipyOptimizeDriver(optimizer="SLSQP", tol=1e-10, disp=False))
    prob.run_driver()
    return prob.get_val("x").item(), prob.get_val("y").item()


def test_matches_scipy_and_records(tmp_path):
    x_ref, y_ref = reference()
    driver = IpoptDriver(tol=1e-8, max_iter=100, print_level=0)
    prob = problem(driver)
    driver.add_recorder(om.SqliteRecorder(str(tmp_path / "h.sql")))
    prob.run_driver()
    assert driver.result.success and driver.status["status"] == 0
    # IPOPT's tol is 1e-8: measured 3.0e-9 and 4.8e-9
    assert_near_equal(prob.get_val("x").item(), x_ref, 1e-8)
    assert_near_equal(prob.get_val("y").item(), y_ref, 1e-8)
    prob.cleanup()
    cases = om.CaseReader(str(tmp_path / "h.sql")).get_cases("driver")
    assert len(cases) >= driver.status["iterations"] and "f" in cases[-1].outputs


def _pyoptsparse_driver(tmp_path):
    pytest.importorskip("pyoptsparse")
    driver = om.pyOptSparseDriver(optimizer="IPOPT", print_results=False)
    driver.opt_settings.update({"tol": 1e-8, "print_level": 0, "hessian_approximation": "limited-memory"})
    driver.options["output_dir"] = str(tmp_path)
    return driver


@pytest.mark.parametrize(
    "backend",
    [
        "cyipopt",
        pytest.param(
            "pyoptsparse",
            marks=pytest.mark.xfail(
                reason="pyOptSparse 2.15.1 hands IPOPT NaN for a failed evaluation (IPOPT's fail flag is not "
                "respected); here IPOPT stops with status -13 at x = 6.90, inside the failing region",
                strict=False,
            ),
        ),
    ],
)
def test_backs_off_from_failed_evaluations(backend, tmp_path):
    """The unconstrained optimum is x = 20/3; evaluations at x > 6.5 fail, so IPOPT must stay at x <= 6.5."""
    if backend == "cyipopt":
        driver = IpoptDriver(tol=1e-6, max_iter=200, print_level=0)
    else:
        driver = _pyoptsparse_driver(tmp_path)
    prob = om.Problem(reports=False)
    comp = Paraboloid(fail_above=6.5, calls=[])
    prob.model.add_subsystem("p", comp, promotes=["*"])
    prob.model.add_design_var("x", lower=-50.0, upper=50.0)
    prob.model.add_design_var("y", lower=-50.0, upper=50.0)
    prob.model.add_objective("f")
    prob.model.approx_totals(method="fd", step=1e-6, form="backward")
    prob.driver = driver
    prob.setup()
    prob.set_val("x", 0.0)
    prob.set_val("y", 0.0)
    prob.run_driver()
    assert any(x > 6.5 for x in comp.options["calls"]), "the line search should have hit the failing region"
    assert prob.get_val("x").item() <= 6.5 + 1e-9
    assert np.isfinite(prob.get_val("f").item())


def test_pyoptsparse_path_matches(tmp_path):
    x_ref, _ = reference()
    prob = problem(_pyoptsparse_driver(tmp_path))
    prob.run_driver()
    # IPOPT's tol is 1e-8: measured 4.8e-9
    assert_near_equal(prob.get_val("x").item(), x_ref, 1e-8)
