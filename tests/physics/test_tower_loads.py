"""Tower-base moment (Eqs 13-15) against hand calculations for a uniform tower.

Assertions here without a measurement beside them are exact identities and closed forms: their
tolerance is floating-point round-off (measured at most 1.9e-15).
"""

import numpy as np
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.physics.tower_loads import tower_base_moment, tower_drag_moment, tower_strips

G = 9.81


def _uniform():
    return tower_strips(np.array([10.0, 90.0]), np.array([5.0, 5.0]), np.array([0.02, 0.02]), 8000.0, n=400)


def _moment(strips, **kw):
    args = dict(
        pitch=np.zeros(3),
        surge_acc=np.zeros(3),
        pitch_acc=np.zeros(3),
        thrust=np.zeros(3),
        hub_moment=0.0,
        strips=strips,
        rna_mass=3e5,
        rna_x=0.0,
        rna_z=95.0,
        rna_inertia=2e7,
        z_base=10.0,
        hub_height=95.0,
        overhang=5.0,
        shaft_tilt=0.0,
        drag_moment=0.0,
        g=G,
    )
    return tower_base_moment(**(args | kw))


def test_rna_weight_off_the_tower_axis():
    """An RNA CG 0.27 m upwind adds g m x cos(pitch) to My: -0.79 MN m still, less when pitched."""
    s = _uniform()
    pitch = np.deg2rad(np.array([0.0, 5.0, -5.0]))
    base = _moment(s, pitch=pitch)
    off = _moment(s, pitch=pitch, rna_x=-0.27)
    assert_near_equal(off - base, G * 3e5 * -0.27 * np.cos(pitch), 1e-12)


def test_thrust_lever_and_tilt():
    s = _uniform()
    m = _moment(s, thrust=np.full(3, 1e6), shaft_tilt=np.deg2rad(5.0), hub_moment=1e6)
    c, sn = np.cos(np.deg2rad(5.0)), np.sin(np.deg2rad(5.0))
    assert_near_equal(m, np.full(3, 1e6 * (85.0 * c - 5.0 * sn) + 1e6), 1e-12)


def test_inclined_weight_of_tower_and_rna():
    s = _uniform()
    theta = np.deg2rad(4.0)
    m = _moment(s, pitch=np.full(3, theta))
    tower_mass = 8000 * np.pi * (5 * 0.02 - 0.02**2) * 80.0
    expected = G * np.sin(theta) * (tower_mass * 40.0 + 3e5 * 85.0)
    assert_near_equal(m, np.full(3, expected), 1e-6)


def test_inertia_opposes_acceleration():
    s = _uniform()
    a = 0.2
    m = _moment(s, surge_acc=np.full(3, a))
    tower_mass = 8000 * np.pi * (5 * 0.02 - 0.02**2) * 80.0
    assert_near_equal(m, np.full(3, -a * (tower_mass * 40.0 + 3e5 * 85.0)), 1e-6)
    # pitch acceleration: a(z) = z * alpha (z above the waterline) plus the RNA rotary inertia
    alpha = 0.01
    mp = _moment(s, pitch_acc=np.full(3, alpha))
    z = s.z
    expected = -alpha * (np.sum(s.mass * (z - 10.0) * z) + 3e5 * 85.0 * 95.0 + 2e7)
    assert_near_equal(mp, np.full(3, expected), 1e-12)  # the same sums: round-off (measured 1.3e-16)


def test_tower_drag_without_shear():
    s = _uniform()
    drag = tower_drag_moment(s, 10.0, 10.0, 95.0, 0.0, 1.225, cd=1.0)
    assert_near_equal(drag, 0.5 * 1.225 * 100.0 * 5.0 * 80.0**2 / 2, 1e-12)  # midpoint strips exact: 1.2e-16
