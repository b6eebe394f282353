"""The periodogram and the gradient of its functionals against scipy.signal.periodogram and central differences.

Assertions here without a measurement beside them are exact identities and closed forms: their
tolerance is floating-point round-off (measured at most 2.8e-16).
"""

import numpy as np
import pytest
from openmdao.utils.assert_utils import assert_near_equal
from scipy.signal import periodogram

from fowt_mdao.physics import periodogram as numpy_periodogram
from fowt_mdao.physics.periodogram import periodogram_gradient, trapezoid_moment_weights

DT = 0.5


def spectrum(x: np.ndarray) -> np.ndarray:
    return periodogram(x, fs=1.0 / DT, detrend="constant")[1]


@pytest.mark.parametrize("n", [400, 401, 72000])
def test_periodogram_matches_scipy(n):
    """Frequencies and density of an offset record, even and odd N, against scipy.signal.periodogram."""
    x = 5.0 + np.random.default_rng(3).normal(size=n).cumsum()
    f_ref, g_ref = periodogram(x, fs=1.0 / DT, detrend="constant")
    f, g = numpy_periodogram.periodogram(x, DT)
    assert f.shape == f_ref.shape
    assert_near_equal(f, f_ref, 1e-15)
    assert_near_equal(g, g_ref, 1e-15)  # the same FFT, the power summed differently: measured 6.5e-17


@pytest.mark.parametrize("n", [400, 401])
@pytest.mark.parametrize("order", [0, 1, 2, 4])
def test_moment_gradient_against_differences(n, order):
    """Even and odd records (the Nyquist bin), each moment the spectral damages use."""
    x = 3.0 + np.random.default_rng(1).normal(size=n)
    f = periodogram(x, fs=1.0 / DT)[0]
    w = trapezoid_moment_weights(f, order)
    g = spectrum(x)
    # the weights reproduce numpy's trapezoid: measured 3e-16
    assert_near_equal(w @ g, np.trapezoid((2 * np.pi * f) ** order * g, f), 1e-14)
    grad = periodogram_gradient(x, DT, w)
    h = 1e-6
    samples = [0, 1, n // 2, n - 1]
    fd = [(w @ spectrum(x + h * e) - w @ spectrum(x - h * e)) / (2 * h) for e in np.eye(n)[samples]]
    # central differences' round-off: measured at most 1.1e-8 of the largest entry, held at 2.5e-8
    assert np.abs(np.array(fd) - grad[samples]).max() < 2.5e-8 * np.abs(grad).max()


def test_variance_gradient_is_twice_the_deviation():
    """With rectangle weights on every bin the functional is the variance (Parseval): d var/dx = 2 (x - mean)/N."""
    n = 512
    x = np.random.default_rng(2).normal(size=n)
    f = periodogram(x, fs=1.0 / DT)[0]
    w = np.full(f.size, f[1])
    assert_near_equal(w @ spectrum(x), x.var(), 1e-12)  # exact identity, round-off alone
    assert_near_equal(periodogram_gradient(x, DT, w), 2.0 * (x - x.mean()) / n, 1e-12)
