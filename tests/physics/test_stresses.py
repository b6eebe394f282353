"""Tower-base and chain stresses (Eqs 19-24) by hand.

Assertions here without a measurement beside them are exact identities and closed forms: their
tolerance is floating-point round-off (measured at most 9.1e-15).
"""

import numpy as np
import pytest
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.physics.stresses import TubeSection, chain_stress, corroded_chain_diameter, tower_base_stress


def test_tube_section_against_thin_wall_limits():
    s = TubeSection(6.5, 0.027)
    r, t = 6.5 / 2 - 0.027 / 2, 0.027  # mean radius
    assert_near_equal(s.area, 2 * np.pi * r * t, 1e-12)  # exact for the mean radius: round-off (9e-15)
    # thin-wall formula's own error, (t / 2r)^2 / 4 = 1.7e-5 here (measured 1.74e-5); held at 3.5e-5
    assert_near_equal(s.second_moment, np.pi * r**3 * t, 3.5e-5)


def test_tower_base_stress_is_scf_times_bending_minus_compression():
    s = TubeSection(6.5, 0.027)
    sigma = tower_base_stress(np.array([0.0, 80e6]), s, 6e5, np.deg2rad(5.0), 9.81, 1.22)
    comp = 6e5 * 9.81 * np.cos(np.deg2rad(5.0)) / s.area
    assert_near_equal(sigma, 1.22 * np.array([-comp, 3.25 * 80e6 / s.second_moment - comp]), 1e-12)
    assert 60e6 < sigma[1] < 120e6  # ~90 MPa hotspot at the OC3 tower base under a rated-like moment


def test_chain_stress_on_two_corroded_legs():
    d = corroded_chain_diameter(0.07, 0.1e-3, 25.0)
    assert_near_equal(d, 0.0675, 1e-12)
    assert_near_equal(chain_stress(np.array([1.0e6]), d), [1.0e6 / (2 * np.pi * d**2 / 4)], 1e-12)
    with pytest.raises(ValueError):
        corroded_chain_diameter(0.002, 0.1e-3, 25.0)
