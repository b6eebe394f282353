"""Mooring layout kinematics: the most loaded line, exact in-plane fairlead motion, taut surge limits.

Assertions here without a measurement beside them are exact identities and closed forms: their
tolerance is floating-point round-off (measured at most 8.4e-15).
"""

import dataclasses
import math

import numpy as np
import pytest
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.adapters.moorpy_statics import MoorPyMooring
from fowt_mdao.options import mooring_layout
from fowt_mdao.physics.mooring import (
    fairlead_positions,
    fairlead_span_height,
    line_fairlead_motion,
    most_loaded_line,
    taut_surge_limits,
)

OC3 = (0.0, 120.0, 240.0)
IN_PLANE = (180.0, 300.0, 60.0)


@pytest.fixture(scope="module")
def lay(design):
    return mooring_layout(design)


def test_most_loaded_line_picks_the_largest_tension():
    assert most_loaded_line(np.array([1.0e6, 1.2e6, 0.9e6]), OC3) == 1
    assert most_loaded_line(np.array([1.3e6, 1.2e6, 1.2e6]), OC3) == 0


def test_ties_go_to_the_line_anchored_farthest_upwind():
    """Still water (equal tensions): OC3's line 2 (120 deg), the in-plane layout's line 1 (180 deg)."""
    equal = np.full(3, 9.4e5)
    assert most_loaded_line(equal, OC3) == 1
    assert most_loaded_line(equal, IN_PLANE) == 0
    # mirror-symmetric lines 2 and 3 differ only by solver noise: still line 2, whichever is larger
    assert most_loaded_line(np.array([9.0e5, 1.2e6, 1.2e6 * (1 + 1e-9)]), OC3) == 1
    # the RNA's off-axis weight makes line 1 7 N tauter in still water: below 0.1 %, no ranking
    assert most_loaded_line(np.array([937_885.0, 937_878.0, 937_878.0]), OC3) == 1
    assert most_loaded_line(np.array([938.0e3 * 1.0011, 938.0e3, 938.0e3]), OC3) == 0


def test_most_loaded_line_rejects_bad_tensions():
    with pytest.raises(ValueError, match="one finite fairlead tension per line"):
        most_loaded_line(np.array([1.0, np.nan, 1.0]), OC3)
    with pytest.raises(ValueError, match="one finite fairlead tension per line"):
        most_loaded_line(np.array([1.0, 2.0]), OC3)


def test_moorpy_and_the_rule_agree_under_a_downwind_offset(lay):
    """Offset +x: both upwind lines of OC3 carry the largest tension, equal to 1e-9; line 2 is picked."""
    t = MoorPyMooring(lay, 320.0, 1025.0, 9.80665).state(np.array([20.0, -1.0, 0.08])).fairlead_tension
    # an identity: round-off alone (measured below 1e-14)
    assert_near_equal(t[1], t[2], 1e-12)
    assert t[1] > 1.2 * t[0]
    assert most_loaded_line(t, lay.headings_deg) == 1


def test_in_plane_motion_is_the_exact_span_change(lay):
    """x_F is the change of the horizontal fairlead-anchor distance, not the surge projected on the line."""
    rng = np.random.default_rng(3)
    surge, heave, pitch = rng.uniform(-5, 30, 40), rng.normal(0, 1, 40), rng.normal(0.05, 0.02, 40)
    for line, psi in enumerate(np.deg2rad(lay.headings_deg)):
        pos = fairlead_positions(lay, surge, heave, pitch, line)
        anchor = lay.anchor_radius * np.array([np.cos(psi), np.sin(psi)])
        span, z = fairlead_span_height(lay, surge, heave, pitch, line)
        assert_near_equal(span, np.hypot(anchor[0] - pos[:, 0], anchor[1] - pos[:, 1]), 1e-12)
        assert_near_equal(z, pos[:, 2], 1e-12)
        x_f, _ = line_fairlead_motion(lay, surge, heave, pitch, line)
        assert_near_equal(x_f, span - (lay.anchor_radius - lay.fairlead_radius), 1e-12)


def test_in_plane_motion_of_a_line_at_60_deg(lay):
    """Pure surge s seen by line 2 (120 deg): x_F = hypot(b / 2 + s, b sqrt(3) / 2) - b, about s / 2."""
    s = np.array([0.0, 10.0, 27.3])
    x_f, z_f = line_fairlead_motion(lay, s, np.zeros(3), np.zeros(3), 1)
    b = lay.anchor_radius - lay.fairlead_radius
    exact = np.hypot(b * 0.5 + s, b * math.sqrt(3) / 2) - b
    assert_near_equal(x_f, exact, 1e-12)
    assert_near_equal(x_f[1:] / s[1:], [0.5, 0.5], 0.02)  # the projection is within 2 % of exact
    assert_near_equal(z_f, np.full(3, lay.fairlead_z), 1e-12)


@pytest.mark.parametrize("headings", [OC3, IN_PLANE])
def test_taut_surge_limits_stretch_a_line_straight(lay, headings):
    """At each limit the tautest line's fairlead-anchor chord equals its length stretched by max_strain."""
    lay = dataclasses.replace(lay, headings_deg=headings)
    lower, upper = taut_surge_limits(lay, 0.02)
    stretched = 1.02 * lay.unstretched_length
    for surge in (lower, upper):
        chords = [
            math.hypot(
                *fairlead_span_height(lay, np.array([surge]), np.zeros(1), np.zeros(1), k)[0],
                lay.fairlead_z - lay.anchor_z,
            )
            for k in range(3)
        ]
        assert_near_equal(max(chords), stretched, 1e-12)
    assert lower < 0.0 < upper
