"""Linear wave kinematics and the JONSWAP spectrum."""

from functools import lru_cache

import numpy as np
from scipy.optimize import brentq


def wavenumber(omega: float, depth: float, g: float) -> float:
    """Wavenumber k [rad/m] from the linear dispersion relation omega^2 = g k tanh(k h)."""
    k_deep = omega**2 / g
    if not np.isfinite(depth) or k_deep * depth > 20.0:
        return float(k_deep)
    return float(brentq(lambda k: g * k * np.tanh(k * depth) - omega**2, 1e-12, 10 * k_deep + 1.0 / depth))


def wavenumbers(omega: np.ndarray, depth: float, g: float) -> np.ndarray:
    """:func:`wavenumber` at each frequency of ``omega`` [rad/s], shape (n,)."""
    return np.array([wavenumber(w, depth, g) for w in np.asarray(omega, float)])


def wavelength(omega: float, depth: float, g: float) -> float:
    """Wavelength [m]."""
    return 2.0 * np.pi / wavenumber(omega, depth, g)


def dnv_peak_enhancement(hs: float, tp: float) -> float:
    """JONSWAP peak-enhancement factor gamma from DNV-RP-C205 Sec. 3.5.5.5."""
    ratio = tp / np.sqrt(hs)
    if ratio <= 3.6:
        return 5.0
    if ratio >= 5.0:
        return 1.0
    return float(np.exp(5.75 - 1.15 * ratio))


def _jonswap_shape(omega: np.ndarray, tp: float, gamma: float) -> np.ndarray:
    wp = 2.0 * np.pi / tp
    w = np.where(omega > 0, omega, np.inf)
    sigma = np.where(w <= wp, 0.07, 0.09)
    pm = w**-5 * np.exp(-1.25 * (wp / w) ** 4)
    return pm * gamma ** np.exp(-0.5 * ((w - wp) / (sigma * wp)) ** 2)


def jonswap(omega: np.ndarray, hs: float, tp: float, gamma: float | None = None) -> np.ndarray:
    """Two-parameter JONSWAP spectrum S(omega) [m^2 s/rad].

    The spectrum is scaled exactly so that its zeroth moment over (0, inf) equals Hs^2 / 16
    (numerical normalisation instead of the approximate DNV factor 1 - 0.287 ln(gamma)).
    ``gamma`` defaults to the DNV-RP-C205 value for the given Hs and Tp.
    """
    if gamma is None:
        gamma = dnv_peak_enhancement(hs, tp)
    return hs**2 / 16.0 * _jonswap_shape(np.asarray(omega, float), tp, gamma) / _shape_m0(float(tp), float(gamma))


@lru_cache(maxsize=256)
def _shape_m0(tp: float, gamma: float) -> float:
    """Zeroth moment of the unscaled shape over (0, inf); a 200,001-point quadrature, so memoised."""
    wp = 2.0 * np.pi / tp
    w_ref = np.linspace(0.2 * wp, 40.0 * wp, 200_001)
    m0_ref = np.trapezoid(_jonswap_shape(w_ref, tp, gamma), w_ref)
    # tail beyond 40 wp of the omega^-5 law: int_W^inf w^-5 dw = W^-4 / 4
    return float(m0_ref + (40.0 * wp) ** -4 / 4.0)
