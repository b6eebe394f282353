"""The mooring optimisation takes OpenMDAO's totals from the declared partials, and they match finite differences."""

import numpy as np

from fowt_mdao.config.optimization import load_optimization
from fowt_mdao.optimize.problem import build_optimization, exact_totals, set_limits
from fowt_mdao.workflows import run_model_named
from tests.conftest import ROOT

CONFIG = ROOT / "cases" / "mooring_optimization.yaml"


def test_every_registered_model_but_moordyn_has_exact_totals():
    _, design, _ = load_optimization(str(CONFIG))
    assert exact_totals(design, "C1") and exact_totals(design, "C2")
    moordyn = design.model_copy(update={"mooring_loads": design.mooring_loads.model_copy(update={"method": "moordyn"})})
    assert not exact_totals(moordyn, "C1")


def test_c2_totals_match_central_differences(cache_dir):
    """C2's chain: BEM surrogate, statics, dynamics, time series, the mooring surrogate's products."""
    model = "C2"
    opt, design, cases = load_optimization(str(CONFIG))
    prob, _ = build_optimization(opt, design, cases, model, cache_dir=cache_dir)
    run_model_named(prob)
    set_limits(prob, opt)
    run_model_named(prob)
    # 1 % steps: below them the differences measure the statics' and MoorPy's tolerances in the
    # 1 h statistics, not the slope. In driver scaling (design variables over their bounds), each
    # response's row relative to its largest entry
    data = prob.check_totals(
        method="fd", form="central", step=1e-2, step_calc="rel_avg", driver_scaling=True, out_stream=None
    )
    rows: dict[str, float] = {}
    for (of, _), v in data.items():
        rows[of] = max(rows.get(of, 0.0), float(np.abs(v["J_fd"]).max()))
    worst = max(float(np.abs(v["J_fwd"] - v["J_fd"]).max()) / (rows[of] or 1.0) for (of, _), v in data.items())
    # measured 3.2e-3 (the differences' own truncation over 1 % steps), held at 6.5e-3
    assert worst < 6.5e-3
