"""The statics restart after a failed solve: a later design is not trapped at the failing iterate."""

import numpy as np
import openmdao.api as om
import pytest
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.model import build_problem

TAUT = {"chain_diameter": 0.0604, "anchor_radius": 807.9, "fairlead_z": -66.06, "line_length": 843.6}
LATER = {"chain_diameter": 0.0675, "anchor_radius": 833.1, "fairlead_z": -68.57, "line_length": 887.2}


def _set(prob, values: dict) -> None:
    for name, value in values.items():
        prob.set_val(name, value, units="m")


def test_a_failed_solve_does_not_poison_the_next(design, cases, cache_dir):
    """Rated case, two designs an optimiser visits in turn (a nearly taut line, then a feasible one).

    The taut line fails inside the Broyden statics. Without the restart the states stay at the
    failing iterate (surge about -40 m) and the feasible design's solve fails there too; with it,
    that design converges to what a fresh problem gives.
    """
    fresh = build_problem(design, cases, ["3.2"], cache_dir=cache_dir)
    _set(fresh, LATER)
    fresh.run_model()
    prob = build_problem(design, cases, ["3.2"], cache_dir=cache_dir)
    prob.run_model()
    _set(prob, TAUT)
    with pytest.raises(om.AnalysisError, match="taut"):
        prob.run_model()
    _set(prob, LATER)
    prob.run_model()
    want = fresh.get_val("cases.case_3_2.mean_surge")
    assert_near_equal(prob.get_val("cases.case_3_2.mean_surge"), want, 1e-5)  # Broyden's own tolerance
    assert np.isfinite(prob.get_val("cases.case_3_2.fairlead_tension_ts")).all()
