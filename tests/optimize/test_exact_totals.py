"""The mooring optimisation takes OpenMDAO's totals from the declared partials, and they match finite differences."""

import numpy as np
import pytest

from fowt_mdao.config.optimization import load_optimization
from fowt_mdao.optimize.problem import build_optimization, derivative_mode, exact_totals, set_limits
from fowt_mdao.workflows import run_model_named
from tests.conftest import ROOT

CONFIG = ROOT / "cases" / "mooring_optimization.yaml"


def moordyn_design(design):
    return design.model_copy(update={"mooring_loads": design.mooring_loads.model_copy(update={"method": "moordyn"})})


def test_every_registered_model_has_exact_totals():
    """No global finite differences; MoorDyn's directional differences run in forward mode."""
    _, design, _ = load_optimization(str(CONFIG))
    assert exact_totals(design, "C1") and exact_totals(design, "C2")
    assert derivative_mode(design, "C1") == derivative_mode(design, "C2") == "auto"
    assert exact_totals(moordyn_design(design), "C1") and derivative_mode(moordyn_design(design), "C1") == "fwd"


def worst_row_error(prob, step: float = 1e-2) -> float:
    """check_totals' largest |exact - central differences| over each response's row scale.

    1 % steps by default: below them the differences measure the statics' and MoorPy's tolerances
    in the 1 h statistics, not the slope. In driver scaling (design variables over their bounds),
    each response's row relative to its largest entry.
    """
    data = prob.check_totals(
        method="fd", form="central", step=step, step_calc="rel_avg", driver_scaling=True, out_stream=None
    )
    rows: dict[str, float] = {}
    for (of, _), v in data.items():
        rows[of] = max(rows.get(of, 0.0), float(np.abs(v["J_fd"]).max()))
    return max(float(np.abs(v["J_fwd"] - v["J_fd"]).max()) / (rows[of] or 1.0) for (of, _), v in data.items())


@pytest.mark.parametrize(("model", "measured"), [("C1", 1.05e-3), ("C2", 3.2e-3)])
def test_totals_match_central_differences(model, measured, cache_dir):
    """C1: Capytaine's cached BEM, statics, dynamics, time series, the quasi-static table's slopes.
    C2: the BEM surrogate and the mooring surrogate's products instead."""
    opt, design, cases = load_optimization(str(CONFIG))
    prob, _ = build_optimization(opt, design, cases, model, cache_dir=cache_dir)
    run_model_named(prob)
    set_limits(prob, opt)
    run_model_named(prob)
    # the differences' own truncation over 1 % steps; held at twice the measured
    assert worst_row_error(prob) < 2.0 * measured
    # a second check gives the same exact totals: the differences moved the model's cached
    # MoorPy systems and tables, and the partials must not take them from the last point run
    first = prob.compute_totals(driver_scaling=True)
    prob.check_totals(method="fd", form="central", step=1e-2, step_calc="rel_avg", out_stream=None)
    again = prob.compute_totals(driver_scaling=True)
    worst = max(np.abs(again[k] - v).max() / (np.abs(v).max() or 1.0) for k, v in first.items())
    # the statics restart from their last converged state: measured 1.0e-10 to 6.8e-10 (C1, over
    # runs, with the tables' cold-start nodes) and 7e-11 (C2), held at 1.5e-9; before the
    # partials rebuilt their own systems, C1's moved by 16 %
    assert worst < 1.5e-9


@pytest.mark.slow
def test_moordyn_totals_match_central_differences(cache_dir):
    """C1 with MoorDyn's loads: forward mode, two 1 h MoorDyn runs per design variable.

    MoorDyn's tension std is a small residual of large, cancelling motion and geometry terms and is
    strongly nonlinear in alpha (1 % steps give -3280 N, 0.1-0.3 % steps -4510 to -4610 N per unit
    alpha), so the differences take 0.1 % steps with the statics converged to 1e-8 instead of 1e-3.
    """
    pytest.importorskip("moordyn")
    opt, design, cases = load_optimization(str(CONFIG))
    prob, _ = build_optimization(opt, moordyn_design(design), cases, "C1", cache_dir=cache_dir)
    prob.model.model.cases.case_3_2.statics.nonlinear_solver.options["atol"] = 1e-8
    run_model_named(prob)
    set_limits(prob, opt)
    run_model_named(prob)
    # measured 1.7e-2 (the tension std against alpha): the component's own differences are 2e-5 to
    # 2e-3 off per input (a MoorDyn record against 1 mm and 1e-5 rad), and the cancelling terms
    # amplify them in this one entry; held at twice the measured
    assert worst_row_error(prob, step=1e-3) < 3.4e-2
