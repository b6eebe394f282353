"""MooringShape, MooringLineCost, RatedResponse: values and analytic partials.

Assertions here without a measurement beside them are exact identities and closed forms: their
tolerance is floating-point round-off (measured 0).
"""

import numpy as np
import openmdao.api as om
from openmdao.utils.assert_utils import assert_check_partials, assert_near_equal

from fowt_mdao.components.line_design import MooringLineCost, MooringShape, RatedResponse


def _run(comp, **values):
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("c", comp, promotes=["*"])
    prob.setup()
    for name, value in values.items():
        prob.set_val(name, value)
    prob.run_model()
    return prob


def test_shape_of_the_reference_line():
    prob = _run(
        MooringShape(anchor_z=-320.0),
        draft=120.0,
        alpha_moor=(902.2 - np.hypot(840.0, 250.0)) / (1090.0 - np.hypot(840.0, 250.0)),
        fairlead_depth_ratio=70.0 / 120.0,
        anchor_radius=845.2,
        fairlead_radius=5.2,
    )
    assert_near_equal(prob.get_val("fairlead_z").item(), -70.0, 1e-12)
    assert_near_equal(prob.get_val("line_length").item(), 902.2, 1e-12)
    assert_check_partials(prob.check_partials(method="fd", form="central", out_stream=None), atol=1e-5, rtol=1e-5)


def test_cost_and_partials():
    prob = _run(MooringLineCost(mass_per_d2=2.0e4, cost_per_kg=1.5), chain_diameter=0.07, line_length=902.2)
    assert_near_equal(prob.get_val("line_mass").item(), 2.0e4 * 0.07**2 * 902.2, 1e-12)
    assert_near_equal(prob.get_val("line_cost").item(), 1.5 * 2.0e4 * 0.07**2 * 902.2, 1e-12)
    assert_check_partials(prob.check_partials(method="fd", form="central", out_stream=None), atol=1e-5, rtol=1e-5)


def test_rated_response_and_partials():
    rng = np.random.default_rng(3)
    surge, tension = rng.normal(0.0, 2.0, 200), rng.normal(1.4e6, 1e5, 200)
    prob = _run(
        RatedResponse(n_time=200),
        mean_surge=20.0,
        surge_ts=surge,
        fairlead_tension_ts=tension,
        offset_limit=25.0,
        tension_std_limit=9e4,
    )
    assert_near_equal(prob.get_val("max_offset").item(), 20.0 + surge.std(), 1e-12)
    assert_near_equal(prob.get_val("tension_std_ratio").item(), tension.std() / 9e4, 1e-12)
    assert_check_partials(
        prob.check_partials(method="fd", form="central", step=1e-3, out_stream=None), atol=1e-6, rtol=1e-4
    )
