"""S-N fatigue: Palmgren-Miner damage, damage-equivalent loads and wave directionality (Sec. 2.1, 3.4).

The S-N curves are single-slope, as in the paper's Table 4 (Eq. 16)::

    log10 N = log10 a - m log10 (delta sigma),   delta sigma in MPa (a stress *range*)

The 1 h damage of one sea state is Eq. (17) without the directionality factor,
``D = sum n_i delta_sigma_i^m / a`` (:func:`miner_damage`); the factor R_mu of Eq. (1) comes
from :func:`directionality_factor` and multiplies it. The lifetime damage is Eq. (18),
``D = T_d sum D_ss p_ss`` (:func:`lifetime_damage`).

Rainflow counting of time series lives in :mod:`fowt_mdao.adapters.rainflow` (fatpack) and the
spectral damages in :mod:`fowt_mdao.physics.spectral_fatigue`; this module takes cycle ranges and
counts.
"""

from dataclasses import dataclass

import numpy as np

PROBABILITY_TOLERANCE = 1e-6  # allowed deviation of a probability sum from 1
HOURS_PER_YEAR = 8766.0  # 365.25 days


@dataclass(frozen=True)
class SNCurve:
    """Single-slope S-N curve ``N = a * delta_sigma**(-m)`` with ``delta_sigma`` the stress range in MPa.

    Attributes
    ----------
    name : str
        Registry key (see :data:`SN_CURVES`).
    m : float
        Negative inverse slope of the curve in log-log axes [-].
    a : float
        Intercept of the log N axis, N at a stress range of 1 MPa [MPa^m].

    """

    name: str
    m: float
    a: float

    def __post_init__(self) -> None:
        if not (self.m > 0.0 and self.a > 0.0):
            raise ValueError(f"S-N curve '{self.name}': m and a must be positive, got m={self.m}, a={self.a}")

    @property
    def log10_a(self) -> float:
        """Base-10 logarithm of the intercept, as S-N tables quote it."""
        return float(np.log10(self.a))

    def cycles_to_failure(self, stress_range_mpa: float | np.ndarray) -> float | np.ndarray:
        """Number of cycles to failure N at the given stress range(s) (Eq. 16).

        Parameters
        ----------
        stress_range_mpa : float or numpy.ndarray
            Stress range(s) delta sigma [MPa]; zero gives ``inf``.

        Returns
        -------
        float or numpy.ndarray
            Cycles to failure, same shape as the input.

        """
        s = np.asarray(stress_range_mpa, dtype=float)
        if np.any(s < 0.0):
            raise ValueError("stress ranges must be non-negative")
        with np.errstate(divide="ignore"):
            n = self.a * s ** (-self.m)
        return float(n) if n.ndim == 0 else n


SN_CURVES: dict[str, SNCurve] = {
    # DNVGL-RP-C203 (2016), Table 2-1, curve C1 in air, first slope (N <= 1e7): m = 3, log10 a = 12.449;
    # the second slope (m = 5 beyond 1e7 cycles) is not applied, as in the paper's Table 4
    "dnv_c1_air": SNCurve("dnv_c1_air", 3.0, 2.8119e12),
    # DNV-OS-E301 (2013), Ch. 2 Sec. 2, tension-tension S-N curve of studless chain: m = 3, a_D = 6.0e10
    "dnv_studless_chain": SNCurve("dnv_studless_chain", 3.0, 6.0e10),
}


def _cycles(ranges: np.ndarray, counts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Validate a cycle table: 1-D, same length, finite, non-negative."""
    r = np.atleast_1d(np.asarray(ranges, dtype=float))
    n = np.atleast_1d(np.asarray(counts, dtype=float))
    if r.ndim != 1 or r.shape != n.shape:
        raise ValueError(f"ranges and counts must be 1-D arrays of equal length, got {r.shape} and {n.shape}")
    if not (np.all(np.isfinite(r)) and np.all(np.isfinite(n))):
        raise ValueError("ranges and counts must be finite")
    if np.any(r < 0.0) or np.any(n < 0.0):
        raise ValueError("ranges and counts must be non-negative")
    return r, n


def miner_damage(ranges_mpa: np.ndarray, counts: np.ndarray, curve: SNCurve) -> float:
    """Palmgren-Miner damage ``sum n_i / N_i = sum n_i delta_sigma_i^m / a`` (Eq. 17 without R_mu).

    Parameters
    ----------
    ranges_mpa : numpy.ndarray
        Hotspot stress ranges delta sigma_i [MPa], shape (k,).
    counts : numpy.ndarray
        Number of cycles n_i at each range (half cycles as 0.5), shape (k,).
    curve : SNCurve
        S-N curve.

    Returns
    -------
    float
        Damage [-] accumulated by the cycles (multiply by R_mu for Eq. 17).

    """
    r, n = _cycles(ranges_mpa, counts)
    return float(np.sum(n * r**curve.m) / curve.a)


def damage_equivalent_load(ranges: np.ndarray, counts: np.ndarray, m: float, n_ref: float) -> float:
    """Damage-equivalent load range ``DEL = (sum n_i S_i^m / n_ref)^(1/m)``.

    The constant range that, applied ``n_ref`` times, gives the same Miner damage on a curve of
    slope ``m`` as the cycle table. Works in the units of ``ranges`` (MPa, kN, MN m, ...).

    Parameters
    ----------
    ranges : numpy.ndarray
        Cycle ranges S_i, shape (k,).
    counts : numpy.ndarray
        Cycle counts n_i, shape (k,).
    m : float
        S-N slope (Woehler exponent) [-].
    n_ref : float
        Reference number of cycles (e.g. 1 Hz equivalent: duration in seconds).

    Returns
    -------
    float
        Damage-equivalent range, units of ``ranges``.

    """
    if not (m > 0.0 and n_ref > 0.0):
        raise ValueError(f"m and n_ref must be positive, got m={m}, n_ref={n_ref}")
    r, n = _cycles(ranges, counts)
    return float((np.sum(n * r**m) / n_ref) ** (1.0 / m))


def _probabilities(probabilities: np.ndarray, name: str) -> np.ndarray:
    p = np.atleast_1d(np.asarray(probabilities, dtype=float))
    if p.ndim != 1 or not np.all(np.isfinite(p)) or np.any(p < 0.0) or np.any(p > 1.0):
        raise ValueError(f"{name} must be a 1-D array of values in [0, 1]")
    return p


def directionality_factor(directions_deg: np.ndarray, probabilities: np.ndarray, exponent: float = 3.0) -> float:
    """Wave-directionality fatigue reduction factor ``R_mu = sum p(mu_i) |cos mu_i|^3`` (Eq. 1, Vugts 2005).

    Parameters
    ----------
    directions_deg : numpy.ndarray
        Mean wave directions mu_i relative to the analysed (wind-wave) direction [deg], shape (I,).
    probabilities : numpy.ndarray
        Probability p(mu_i) of each direction, shape (I,); must sum to 1 within 1e-6.
    exponent : float, optional
        Exponent of |cos mu| (3, the S-N slope, in Eq. 1).

    Returns
    -------
    float
        R_mu in [0, 1].

    Raises
    ------
    ValueError
        If the shapes differ or the probabilities are outside [0, 1] or do not sum to 1.

    """
    mu = np.atleast_1d(np.asarray(directions_deg, dtype=float))
    p = _probabilities(probabilities, "probabilities")
    if mu.shape != p.shape:
        raise ValueError(f"directions and probabilities differ in shape: {mu.shape} vs {p.shape}")
    total = float(np.sum(p))
    if abs(total - 1.0) > PROBABILITY_TOLERANCE:
        raise ValueError(f"direction probabilities must sum to 1 (within {PROBABILITY_TOLERANCE:g}), got {total!r}")
    return float(np.sum(p * np.abs(np.cos(np.deg2rad(mu))) ** exponent))


def lifetime_damage(
    damage_1h: np.ndarray,
    probabilities: np.ndarray,
    design_life_years: float,
    hours_per_year: float = HOURS_PER_YEAR,
) -> float:
    """Lifetime fatigue damage ``D = T_d sum_ss D_ss p_ss`` (Eq. 18), T_d in hours.

    Parameters
    ----------
    damage_1h : numpy.ndarray
        One-hour damage D_ss of each sea state (R_mu already applied), shape (l,).
    probabilities : numpy.ndarray
        Probability of occurrence p_ss of each sea state, shape (l,). The sum may be below 1
        (states left out contribute no damage) but not above 1 + 1e-6.
    design_life_years : float
        Design life [years].
    hours_per_year : float, optional
        Hours in a year (default 8766 = 365.25 x 24).

    Returns
    -------
    float
        Lifetime damage [-]; fatigue failure is predicted at D >= 1.

    """
    d = np.atleast_1d(np.asarray(damage_1h, dtype=float))
    p = _probabilities(probabilities, "sea-state probabilities")
    if d.shape != p.shape:
        raise ValueError(f"damage_1h and probabilities differ in shape: {d.shape} vs {p.shape}")
    if np.any(d < 0.0) or not np.all(np.isfinite(d)):
        raise ValueError("damage_1h must be finite and non-negative")
    if float(np.sum(p)) > 1.0 + PROBABILITY_TOLERANCE:
        raise ValueError(f"sea-state probabilities sum to {float(np.sum(p))!r} > 1")
    if not (design_life_years > 0.0 and hours_per_year > 0.0):
        raise ValueError("design_life_years and hours_per_year must be positive")
    return float(design_life_years * hours_per_year * np.sum(d * p))


def cumulative_cycle_curve(ranges: np.ndarray, counts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Exceedance curve of a cycle table: ranges in descending order and the cycles at or above each.

    This is the right-hand panel of the paper's Figs 13-18 (stress range against cumulative number
    of cycles, usually plotted with a log cycle axis).

    Parameters
    ----------
    ranges : numpy.ndarray
        Cycle ranges, shape (k,).
    counts : numpy.ndarray
        Cycle counts, shape (k,).

    Returns
    -------
    ranges_desc : numpy.ndarray
        Ranges sorted from largest to smallest, shape (k,).
    cumulative : numpy.ndarray
        Number of cycles with a range >= ``ranges_desc[j]``, non-decreasing, shape (k,).

    """
    r, n = _cycles(ranges, counts)
    order = np.argsort(-r, kind="stable")
    return r[order], np.cumsum(n[order])


def range_histogram(ranges: np.ndarray, counts: np.ndarray, n_bins: int = 50) -> tuple[np.ndarray, np.ndarray]:
    """Stress range histogram: counts summed in equal-width bins from 0 to the largest range.

    Parameters
    ----------
    ranges : numpy.ndarray
        Cycle ranges, shape (k,).
    counts : numpy.ndarray
        Cycle counts, shape (k,).
    n_bins : int, optional
        Number of bins.

    Returns
    -------
    edges : numpy.ndarray
        Bin edges, shape (n_bins + 1,).
    binned : numpy.ndarray
        Cycles in each bin, shape (n_bins,); sums to ``counts.sum()``.

    """
    if n_bins < 1:
        raise ValueError(f"n_bins must be >= 1, got {n_bins}")
    r, n = _cycles(ranges, counts)
    top = float(r.max()) if r.size and r.max() > 0.0 else 1.0
    edges = np.linspace(0.0, top, n_bins + 1)
    binned, _ = np.histogram(r, bins=edges, weights=n)
    return edges, binned


def cycle_sum_gradient(
    series: np.ndarray, starts: np.ndarray, ends: np.ndarray, counts: np.ndarray, m: float
) -> tuple[float, np.ndarray]:
    """``sum n_i S_i^m`` over cycles S_i = |x[ends] - x[starts]| and its gradient in the samples x.

    The cycles are those of one rainflow count; a small change of the samples keeps them (away
    from equal turning points), so each range moves with its two end samples alone.
    """
    x = np.asarray(series, float)
    diff = x[ends] - x[starts]
    size = np.abs(diff)
    total = float(np.sum(counts * size**m))
    slope = counts * m * size ** (m - 1.0) * np.sign(diff)
    grad = np.zeros(x.size)
    np.add.at(grad, ends, slope)
    np.add.at(grad, starts, -slope)
    return total, grad
