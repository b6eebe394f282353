"""JONSWAP normalisation and the dispersion relation.

Assertions here without a measurement beside them are exact identities and closed forms: their
tolerance is floating-point round-off (measured 0).
"""

import numpy as np
import pytest
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.physics.waves import dnv_peak_enhancement, jonswap, wavenumber


@pytest.mark.parametrize(("hs", "tp"), [(1.0, 8.0), (2.68, 7.63), (1.0, 32.0)])
def test_jonswap_zeroth_moment_is_hs_squared_over_16(hs, tp):
    w = np.linspace(1e-3, 30.0, 400_001)
    # trapezoid on this grid: measured at most 6.3e-7 (Tp 7.63 s); 1.5e-6 is twice that plus round-off
    assert_near_equal(np.trapezoid(jonswap(w, hs, tp), w), hs**2 / 16.0, 1.5e-6)


def test_jonswap_peaks_at_tp():
    w = np.linspace(0.2, 3.0, 28_001)
    # the grid step is 1e-4 rad/s = 1.3e-4 of the peak frequency: the peak lies within half a step
    assert_near_equal(w[np.argmax(jonswap(w, 2.0, 8.0))], 2 * np.pi / 8.0, 6.4e-5)


def test_dnv_gamma_limits():
    assert dnv_peak_enhancement(4.0, 6.0) == 5.0  # Tp/sqrt(Hs) = 3 <= 3.6
    assert dnv_peak_enhancement(1.0, 8.0) == 1.0  # >= 5: Pierson-Moskowitz


def test_dispersion_deep_and_shallow_limits():
    g = 9.80665
    assert_near_equal(wavenumber(2.0, 320.0, g), 4.0 / g, 1e-9)
    h, w = 5.0, 0.05  # shallow water: k = w / sqrt(g h)
    # the next term of the long-wave expansion, (kh)^2 / 6 = 2.1e-4 (measured 2.1e-4), held at 4.2e-4
    assert_near_equal(wavenumber(w, h, g), w / np.sqrt(g * h), 4.2e-4)
