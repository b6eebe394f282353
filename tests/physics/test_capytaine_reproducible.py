"""Capytaine solves are reproducible: the same hull and frequencies give bit-identical coefficients."""

import numpy as np

from fowt_mdao.adapters.capytaine_bem import solve_bem
from fowt_mdao.physics.spar_geometry import make_profile


def test_finite_depth_solves_repeat_bit_for_bit():
    """Finite depth (200 m at 0.2-0.3 rad/s: depth below half a wavelength) uses the Prony fit.

    Unseeded, its jittered fit makes two solves differ by about 1e-6 of the added mass.
    """
    profile = make_profile(np.full(3, 4.7), 60.0)
    args = dict(water_depth=200.0, rho=1025.0, g=9.80665, panel_size=6.0, n_azimuth=16)
    first = solve_bem(profile, np.array([0.2, 0.3]), **args)
    second = solve_bem(profile, np.array([0.2, 0.3]), **args)
    for name in ("added_mass", "damping", "excitation"):
        assert np.array_equal(getattr(first, name), getattr(second, name)), name
    assert np.abs(first.added_mass[:, 1, 1]).max() > 0.0
