"""Inverse-FFT synthesis (Eqs 11-12).

Assertions here without a measurement beside them are exact identities and closed forms: their
tolerance is floating-point round-off (measured at most 4.0e-15).
"""

import numpy as np
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.physics.time_series import complex_amplitudes, fft_grid, random_phases, synthesize
from fowt_mdao.physics.waves import jonswap


def test_single_component_is_a_cosine():
    grid = fft_grid(100.0, 0.1, 0.0, 5.0)
    amps = np.zeros(grid.k_hi - grid.k_lo, dtype=complex)
    k = 7 - grid.k_lo
    amps[k] = 2.0 * np.exp(0.3j)
    x = synthesize(grid, amps)
    assert_near_equal(x, 2.0 * np.cos(grid.omega[k] * grid.time + 0.3), 1e-10)


def test_variance_equals_spectrum_integral():
    grid = fft_grid(3600.0, 0.05, 0.01, 2.5)
    psd = jonswap(grid.omega, 2.0, 8.0)
    x = synthesize(grid, complex_amplitudes(psd, grid.d_omega, random_phases(psd.size, 3)))
    # Parseval: a record of exactly the band's frequencies has the spectrum's variance (measured 1e-16)
    assert_near_equal(x.var(), np.sum(psd) * grid.d_omega, 1e-12)


def test_phases_are_reproducible():
    assert np.array_equal(random_phases(10, 5), random_phases(10, 5))
    assert not np.array_equal(random_phases(10, 5), random_phases(10, 6))
