"""Line-shape parametrisation and chain cost (Sec. 5): limits, inverse, gradient, calibration.

Assertions here without a measurement beside them are exact identities and closed forms: their
tolerance is floating-point round-off (measured 0).
"""

import numpy as np
import pytest
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.physics.mooring_design import (
    chain_mass,
    cost_rate,
    line_length,
    line_length_gradient,
    line_length_limits,
    shape_parameter,
)


def test_limits_are_chord_and_span_plus_height():
    lo, hi = line_length_limits(300.0, 400.0)
    assert (lo, hi) == (500.0, 700.0)
    assert line_length(0.0, 300.0, 400.0) == 500.0 and line_length(1.0, 300.0, 400.0) == 700.0
    with pytest.raises(ValueError, match="must be positive"):
        line_length_limits(-1.0, 10.0)


def test_reference_line_shape_parameter():
    """OC3 9-radius reference: R = 840 m, h = 250 m, L = 902.2 m -> alpha = (902.2 - 876.41) / 213.59."""
    alpha = shape_parameter(902.2, 840.0, 250.0)
    assert_near_equal(alpha, (902.2 - np.hypot(840.0, 250.0)) / (1090.0 - np.hypot(840.0, 250.0)), 1e-12)
    assert_near_equal(line_length(alpha, 840.0, 250.0), 902.2, 1e-12)


def test_gradient_matches_central_differences():
    x = np.array([0.3, 700.0, 230.0])
    grad = line_length_gradient(*x)
    for k in range(3):
        h = np.zeros(3)
        h[k] = 1e-6 * max(1.0, abs(x[k]))
        fd = (line_length(*(x + h)) - line_length(*(x - h))) / (2 * h[k])
        assert_near_equal(grad[k], fd, 8e-10)  # central differences' round-off: measured 3.7e-10


def test_cost_calibration_reproduces_the_reference_line():
    """The rate gives the paper's reference line (0.07 m, 902.2 m) its $139,745; cost scales as d^2 L."""
    rate = cost_rate(139745.0, 0.07, 902.2, 2.0e4)
    assert_near_equal(chain_mass(0.07, 902.2, 2.0e4) * rate, 139745.0, 1e-12)
    assert_near_equal(chain_mass(0.14, 451.1, 2.0e4) / chain_mass(0.07, 902.2, 2.0e4), 2.0, 1e-12)
