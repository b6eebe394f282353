"""Spectral (frequency-domain) fatigue damage of a stationary Gaussian stress process.

The three estimates are closed forms in four spectral moments of the one-sided stress PSD G(f),
``m_i = int (2 pi f)^i G(f) df`` (trapezoidal on the given frequencies, angular frequency, so m_0
is the variance and the rates below come out in Hz):

- zero up-crossing and peak rates ``nu_0 = sqrt(m_2/m_0) / 2 pi``, ``nu_p = sqrt(m_4/m_2) / 2 pi``;
- bandwidth parameters ``alpha_1 = m_1 / sqrt(m_0 m_2)``, ``alpha_2 = m_2 / sqrt(m_0 m_4)``.

The S-N curve is written in stress amplitude, ``N s^k = C``; our curves
(:class:`~fowt_mdao.physics.fatigue.SNCurve`) are in stress range ``N delta_sigma^m = a`` with
``delta_sigma = 2 s``, hence ``k = m`` and ``C = a / 2^m`` (:func:`amplitude_sn_parameters`).
Damage rates (per second):

- narrow band (Rayleigh amplitudes): ``d_NB = nu_0 (sqrt(2 m_0))^k Gamma(1 + k/2) / C``;
- Tovo-Benasciutti (Benasciutti and Tovo 2005, their improved weight)::

      b = (a1 - a2) [1.112 (1 + a1 a2 - (a1 + a2)) exp(2.11 a2) + (a1 - a2)] / (a2 - 1)^2
      d_TB = d_NB [b + (1 - b) a2^(k - 1)]

- Dirlik (1985), with ``x_m = (m_1/m_0) sqrt(m_2/m_4)`` and ``gamma = alpha_2``::

      G1 = 2 (x_m - gamma^2) / (1 + gamma^2)
      R  = (gamma - x_m - G1^2) / (1 - gamma - G1 + G1^2)
      G2 = (1 - gamma - G1 + G1^2) / (1 - R),  G3 = 1 - G1 - G2
      Q  = 1.25 (gamma - G3 - G2 R) / G1
      d_DK = nu_p m_0^(k/2) [G1 Q^k Gamma(1 + k) + 2^(k/2) Gamma(1 + k/2) (G2 |R|^k + G3)] / C

The damage over an exposure T is ``T d``. The test suite checks all three against FLife 2.3
(Dirlik, TovoBenasciutti ``method 2``, Narrowband) to round-off. The damages are analytic in the
moments, so their slopes in the PSD values (:func:`spectral_damage_slopes`) are complex steps of
the moments times the trapezoidal weights: exact to round-off.
"""

import math

import numpy as np

from fowt_mdao.physics.fatigue import SNCurve
from fowt_mdao.physics.periodogram import trapezoid_moment_weights

SPECTRAL_METHODS = ("dirlik", "tovo_benasciutti", "narrow_band")
MOMENT_ORDERS = (0, 1, 2, 4)  # the moments the three damages are built from
_COMPLEX_STEP = 1e-30  # relative step of the moments' complex steps


def amplitude_sn_parameters(curve: SNCurve) -> tuple[float, float]:
    """Amplitude-based S-N parameters ``(C, k)`` of a range-based curve.

    Parameters
    ----------
    curve : SNCurve
        Curve ``N delta_sigma^m = a`` in stress range [MPa].

    Returns
    -------
    tuple of float
        ``C = a / 2^m`` [MPa^m] and ``k = m`` for ``N s_a^k = C`` in stress amplitude.

    """
    return curve.a / 2.0**curve.m, curve.m


def damage_rates(moments, curve: SNCurve) -> dict[str, complex]:
    """Damage rates [1/s] of the three methods from ``(m_0, m_1, m_2, m_4)``; complex moments allowed.

    Every operation is analytic in the moments (``|R|`` is ``R`` times the sign of its real part),
    so a complex step through this function gives exact slopes.
    """
    m0, m1, m2, m4 = moments
    c, k = amplitude_sn_parameters(curve)
    gamma_half = math.gamma(1.0 + k / 2.0)
    nu_0 = np.sqrt(m2 / m0) / (2.0 * np.pi)
    nu_p = np.sqrt(m4 / m2) / (2.0 * np.pi)
    alpha_1, alpha_2 = m1 / np.sqrt(m0 * m2), m2 / np.sqrt(m0 * m4)
    narrow = nu_0 * np.sqrt(2.0 * m0) ** k * gamma_half / c
    b = (
        (alpha_1 - alpha_2)
        * (1.112 * (1.0 + alpha_1 * alpha_2 - (alpha_1 + alpha_2)) * np.exp(2.11 * alpha_2) + (alpha_1 - alpha_2))
        / (alpha_2 - 1.0) ** 2
    )
    x_m = m1 / m0 * np.sqrt(m2 / m4)
    g1 = 2.0 * (x_m - alpha_2**2) / (1.0 + alpha_2**2)
    r = (alpha_2 - x_m - g1**2) / (1.0 - alpha_2 - g1 + g1**2)
    g2 = (1.0 - alpha_2 - g1 + g1**2) / (1.0 - r)
    g3 = 1.0 - g1 - g2
    q = 1.25 * (alpha_2 - g3 - g2 * r) / g1
    r_abs = r * np.sign(np.real(r))
    dirlik = (
        nu_p
        * m0 ** (k / 2.0)
        * (g1 * q**k * math.gamma(1.0 + k) + 2.0 ** (k / 2.0) * gamma_half * (g2 * r_abs**k + g3))
        / c
    )
    tovo_benasciutti = narrow * (b + (1.0 - b) * alpha_2 ** (k - 1.0))
    return {"dirlik": dirlik, "tovo_benasciutti": tovo_benasciutti, "narrow_band": narrow}


def _checked(freq_hz: np.ndarray, psd_mpa2_per_hz: np.ndarray, duration_s: float) -> tuple[np.ndarray, np.ndarray]:
    f = np.asarray(freq_hz, dtype=float)
    g = np.asarray(psd_mpa2_per_hz, dtype=float)
    if f.ndim != 1 or f.shape != g.shape or f.size < 2:
        raise ValueError(f"freq_hz and psd must be 1-D of equal length >= 2, got {f.shape} and {g.shape}")
    if not duration_s > 0.0:
        raise ValueError(f"duration_s must be positive, got {duration_s}")
    if not (np.all(np.isfinite(f)) and np.all(np.isfinite(g))) or np.any(g < 0.0):
        raise ValueError("psd must be finite and non-negative")
    return f, g


def _moment_weights(f: np.ndarray) -> np.ndarray:
    """Trapezoidal weights (4, n) of the moments m_0, m_1, m_2, m_4."""
    return np.array([trapezoid_moment_weights(f, i) for i in MOMENT_ORDERS])


def spectral_damage(
    freq_hz: np.ndarray, psd_mpa2_per_hz: np.ndarray, curve: SNCurve, duration_s: float
) -> dict[str, float]:
    """Fatigue damage of a stationary Gaussian stress process from its one-sided PSD.

    Parameters
    ----------
    freq_hz : numpy.ndarray
        Frequencies, strictly increasing and non-negative [Hz], shape (n,).
    psd_mpa2_per_hz : numpy.ndarray
        One-sided stress PSD G(f) [MPa^2/Hz], shape (n,); ``int G df`` is the stress variance.
    curve : SNCurve
        S-N curve in stress range.
    duration_s : float
        Exposure time [s] (3600 for the 1 h damage of Eq. 17).

    Returns
    -------
    dict of str to float
        Damage over ``duration_s`` by method: ``"dirlik"``, ``"tovo_benasciutti"``,
        ``"narrow_band"`` (all zero for a zero PSD).

    Raises
    ------
    ValueError
        If the inputs are malformed (shapes, negative PSD, non-increasing frequencies,
        non-positive duration).

    """
    f, g = _checked(freq_hz, psd_mpa2_per_hz, duration_s)
    if not np.any(g > 0.0):
        return dict.fromkeys(SPECTRAL_METHODS, 0.0)
    rates = damage_rates(_moment_weights(f) @ g, curve)
    return {name: float(duration_s * rate) for name, rate in rates.items()}


def spectral_damage_slopes(
    freq_hz: np.ndarray, psd_mpa2_per_hz: np.ndarray, curve: SNCurve, duration_s: float
) -> dict[str, np.ndarray]:
    """Gradient of each spectral damage in the PSD values, dD/dG_k [per MPa^2/Hz], shape (n,).

    ``dD/dG_k = T sum_i (d rate / d m_i) w_ik`` with the trapezoidal moment weights w_ik and the
    rates' slopes in the moments by complex steps. Arguments as :func:`spectral_damage`.
    """
    f, g = _checked(freq_hz, psd_mpa2_per_hz, duration_s)
    if not np.any(g > 0.0):
        return {name: np.zeros(f.size) for name in SPECTRAL_METHODS}
    weights = _moment_weights(f)
    moments = weights @ g
    slopes = {name: np.zeros(len(MOMENT_ORDERS)) for name in SPECTRAL_METHODS}
    for a in range(len(MOMENT_ORDERS)):
        step = _COMPLEX_STEP * moments[a]
        stepped = moments.astype(complex)
        stepped[a] += 1j * step
        for name, rate in damage_rates(stepped, curve).items():
            slopes[name][a] = rate.imag / step
    return {name: duration_s * (s @ weights) for name, s in slopes.items()}
