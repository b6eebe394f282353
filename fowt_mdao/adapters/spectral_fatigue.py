"""Spectral (frequency-domain) fatigue damage of a Gaussian stress process with FLife.

FLife writes the S-N curve in stress *amplitude* s: ``N s^k = C`` (its docstrings: "C: S-N curve
intercept [MPa**k]", "k: inverse slope"; the narrow-band damage intensity is
``nu_0 (sqrt(2 m_0))^k Gamma(1 + k/2) / C`` with Rayleigh amplitudes). Our curves
(:class:`~fowt_mdao.physics.fatigue.SNCurve`) are in stress *range* delta sigma = 2 s:
``N delta_sigma^m = a``. Hence::

    k = m,    C = a / 2**m

FLife's spectral moments are ``m_i = int (2 pi f)^i G(f) df`` of the one-sided PSD G(f) given
against f in Hz, so ``m_0`` is the variance and the cycle rates come out in Hz. ``get_life`` returns
the life in seconds; the damage over ``duration_s`` is ``duration_s / life``.

Tovo-Benasciutti uses FLife's default weighting, ``method 2`` (Benasciutti and Tovo 2005).

All three damages depend on the PSD only through FLife's trapezoidal moments m_0, m_1, m_2 and
m_4 (its Dirlik, Tovo-Benasciutti and narrow-band coefficients are built from them alone), so
``dD/dG_k = sum_i (dD/dm_i) w_k (2 pi f_k)^i`` (:func:`spectral_damage_slopes`).
"""

import numpy as np

from fowt_mdao.adapters import require
from fowt_mdao.physics.fatigue import SNCurve
from fowt_mdao.physics.periodogram import trapezoid_moment_weights

SPECTRAL_METHODS = ("dirlik", "tovo_benasciutti", "narrow_band")
MOMENT_ORDERS = (0, 1, 2, 4)  # the moments FLife's three damages are built from
MOMENT_STEP = 1e-3  # relative PSD change of the moment slopes' differences


def flife_sn_parameters(curve: SNCurve) -> tuple[float, float]:
    """FLife's amplitude-based S-N parameters ``(C, k)`` for a range-based curve.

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
    f = np.asarray(freq_hz, dtype=float)
    g = np.asarray(psd_mpa2_per_hz, dtype=float)
    if f.ndim != 1 or f.shape != g.shape or f.size < 2:
        raise ValueError(f"freq_hz and psd must be 1-D of equal length >= 2, got {f.shape} and {g.shape}")
    if not duration_s > 0.0:
        raise ValueError(f"duration_s must be positive, got {duration_s}")
    if not (np.all(np.isfinite(f)) and np.all(np.isfinite(g))) or np.any(g < 0.0):
        raise ValueError("psd must be finite and non-negative")
    if not np.any(g > 0.0):
        return dict.fromkeys(SPECTRAL_METHODS, 0.0)

    flife = require("FLife", "core")
    data = flife.SpectralData(input={"PSD": g, "f": f})
    c, k = flife_sn_parameters(curve)
    lives = {
        "dirlik": flife.Dirlik(data).get_life(C=c, k=k),
        "tovo_benasciutti": flife.TovoBenasciutti(data).get_life(C=c, k=k, method="method 2"),
        "narrow_band": flife.Narrowband(data).get_life(C=c, k=k),
    }
    return {name: float(duration_s / life) for name, life in lives.items()}


def spectral_damage_slopes(
    freq_hz: np.ndarray, psd_mpa2_per_hz: np.ndarray, curve: SNCurve, duration_s: float
) -> dict[str, np.ndarray]:
    """Gradient of each spectral damage in the PSD values, dD/dG_k [per MPa^2/Hz], shape (n,).

    The damages are functions of the four moments ``m_i = trapz((2 pi f)^i G, f)``, i = 0, 1, 2, 4.
    Their slopes in the moments come from FLife itself, by central differences along four PSD
    changes ``G (1 +- h phi_a)``, |h phi_a| <= 1e-3: each phi_a is the smallest (G-weighted)
    polynomial in 2 pi f that changes moment a alone. The moment changes these directions make
    are measured and solved for (4 x 4), and ``dD/dG_k`` follows by the chain rule. Accuracy
    measured 4e-10 against the narrow band's closed form. Arguments as :func:`spectral_damage`.
    """
    f = np.asarray(freq_hz, dtype=float)
    g = np.asarray(psd_mpa2_per_hz, dtype=float)
    weights = np.array([trapezoid_moment_weights(f, i) for i in MOMENT_ORDERS])  # (4, n)
    if not np.any(g > 0.0):
        return {name: np.zeros(f.size) for name in SPECTRAL_METHODS}
    moments = weights @ g
    relative = weights / moments[:, None]  # relative moment change per unit change of G
    gram = (relative * g) @ relative.T
    shapes = np.linalg.solve(gram, relative).T  # (n, 4): G * shape changes moment a alone
    changes, differences = [], []
    for a in range(len(MOMENT_ORDERS)):
        step = MOMENT_STEP * g * shapes[:, a] / np.abs(shapes[:, a]).max()
        ends = [spectral_damage(f, g + sign * step, curve, duration_s) for sign in (1.0, -1.0)]
        changes.append(relative @ step)
        differences.append([(ends[0][m] - ends[1][m]) / 2.0 for m in SPECTRAL_METHODS])
    scaled = np.linalg.solve(np.array(changes), np.array(differences))  # (4, methods): m_i dD/dm_i
    slopes = scaled.T @ relative
    return dict(zip(SPECTRAL_METHODS, slopes, strict=True))
