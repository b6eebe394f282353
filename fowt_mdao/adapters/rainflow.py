"""Rainflow cycle counting of load or stress time series with fatpack (four-point algorithm).

fatpack's :func:`fatpack.find_rainflow_cycles` extracts the closed (full) cycles from a sequence
of reversals and returns the residue, the open half cycles. The residue is then treated as chosen
by ``half_cycles``:

- ``"half"``: each pair of successive residue reversals is one half cycle (weight 0.5), as in
  ASTM E1049-85 Sec. 5.4.4; this reproduces the ASTM example table;
- ``"full"``: each residue pair counted as a full cycle (conservative);
- ``"discard"``: residue ignored;
- ``"repeat"``: the record is treated as one period of a repeating signal: the residue is joined
  to itself (:func:`fatpack.concatenate_reversals`) and counted again, giving full cycles only.
  This is exact for the periodic records of the inverse-FFT synthesis (Eq. 12).

The reversals (peaks and valleys) are by default the exact turning points of the series.
``n_classes`` instead uses :func:`fatpack.find_reversals`, which first rounds the series to that
many load classes (ranges then come in multiples of the class width, and cycles smaller than one
class are filtered out).
"""

import numpy as np

from fowt_mdao.adapters import require

HALF_CYCLE_OPTIONS = ("half", "full", "discard", "repeat")


def turning_points(series: np.ndarray) -> np.ndarray:
    """Exact reversals of a series: first point, every strict local extremum, last point.

    Repeated successive values (plateaus) are merged first.

    Parameters
    ----------
    series : numpy.ndarray
        Time series, shape (n,).

    Returns
    -------
    numpy.ndarray
        Alternating peaks and valleys; fewer than two values if the series is constant.

    """
    y = np.asarray(series, dtype=float)
    if y.size < 2:
        return y.copy()
    keep = np.concatenate(([True], np.diff(y) != 0.0))
    y = y[keep]
    if y.size < 3:
        return y
    dy = np.diff(y)
    extremum = np.sign(dy[:-1]) != np.sign(dy[1:])
    return np.concatenate((y[:1], y[1:-1][extremum], y[-1:]))


def _ranges(cycles: np.ndarray) -> np.ndarray:
    """Ranges of fatpack's (N, 2) cycle array (an empty result may come back with shape (0,))."""
    if cycles.size == 0:
        return np.zeros(0)
    return np.abs(cycles[:, 1] - cycles[:, 0])


def rainflow_cycles(
    series: np.ndarray, half_cycles: str = "half", n_classes: int | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Rainflow-count a time series into cycle ranges and counts.

    Parameters
    ----------
    series : numpy.ndarray
        Load or stress time series, shape (n,), any units.
    half_cycles : {"half", "full", "discard", "repeat"}, optional
        Treatment of the residue (see the module docstring); default ``"half"`` (ASTM E1049).
    n_classes : int, optional
        Number of load classes for :func:`fatpack.find_reversals`; ``None`` (default) uses the
        exact turning points.

    Returns
    -------
    ranges : numpy.ndarray
        Cycle ranges (peak to valley), units of ``series``, shape (k,). Not sorted or merged:
        full cycles first, then residue half cycles.
    counts : numpy.ndarray
        Cycle count of each range (1.0, or 0.5 for a half cycle), shape (k,).

    Raises
    ------
    ValueError
        If ``half_cycles`` is not one of :data:`HALF_CYCLE_OPTIONS` or the series is not 1-D and finite.

    """
    if half_cycles not in HALF_CYCLE_OPTIONS:
        raise ValueError(f"half_cycles must be one of {HALF_CYCLE_OPTIONS}, got {half_cycles!r}")
    y = np.asarray(series, dtype=float)
    if y.ndim != 1 or not np.all(np.isfinite(y)):
        raise ValueError("series must be a finite 1-D array")
    fatpack = require("fatpack", "core")

    if n_classes is None:
        reversals = turning_points(y)
    elif y.size >= 2 and np.ptp(y) > 0.0:
        reversals, _ = fatpack.find_reversals(y, k=int(n_classes))
    else:
        reversals = y[:1]
    if reversals.size < 2:
        return np.zeros(0), np.zeros(0)

    cycles, residue = fatpack.find_rainflow_cycles(reversals)
    full = _ranges(cycles)
    if half_cycles == "repeat":
        closed, _ = fatpack.find_rainflow_cycles(fatpack.concatenate_reversals(residue, residue))
        extra, weight = _ranges(closed), 1.0
    elif half_cycles == "discard":
        extra, weight = np.zeros(0), 0.0
    else:
        extra = np.abs(np.diff(residue))
        weight = 0.5 if half_cycles == "half" else 1.0
    ranges = np.concatenate((full, extra))
    counts = np.concatenate((np.ones(full.size), np.full(extra.size, weight)))
    return ranges, counts


def turning_point_indices(series: np.ndarray) -> np.ndarray:
    """Sample indices of :func:`turning_points` (a plateau at its first sample)."""
    y = np.asarray(series, dtype=float)
    if y.size < 2:
        return np.arange(y.size)
    keep = np.flatnonzero(np.concatenate(([True], np.diff(y) != 0.0)))
    z = y[keep]
    if z.size < 3:
        return keep
    dz = np.diff(z)
    extremum = np.flatnonzero(np.sign(dz[:-1]) != np.sign(dz[1:])) + 1
    return np.concatenate((keep[:1], keep[extremum], keep[-1:]))


def rainflow_cycle_points(series: np.ndarray, half_cycles: str = "half") -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The samples where each cycle of :func:`rainflow_cycles` starts and ends, and its count.

    Same cycles in the same order (exact turning points); ranges are
    ``|series[ends] - series[starts]|``. A cycle's end points are found by value among the
    turning points (equal values at two turning points map to the later one, where the damage is
    not differentiable anyway).

    Raises
    ------
    ValueError
        If ``half_cycles`` is not one of :data:`HALF_CYCLE_OPTIONS` or the series is not 1-D and finite.

    """
    if half_cycles not in HALF_CYCLE_OPTIONS:
        raise ValueError(f"half_cycles must be one of {HALF_CYCLE_OPTIONS}, got {half_cycles!r}")
    y = np.asarray(series, dtype=float)
    if y.ndim != 1 or not np.all(np.isfinite(y)):
        raise ValueError("series must be a finite 1-D array")
    idx = turning_point_indices(y)
    empty = np.zeros(0, int)
    if idx.size < 2:
        return empty, empty, np.zeros(0)
    fatpack = require("fatpack", "core")
    where = {value: i for value, i in zip(y[idx], idx, strict=True)}
    cycles, residue = fatpack.find_rainflow_cycles(y[idx])
    cycles = np.asarray(cycles).reshape(-1, 2)
    starts = [where[v] for v in cycles[:, 0]]
    ends = [where[v] for v in cycles[:, 1]]
    counts = [1.0] * len(starts)
    if half_cycles == "repeat":
        closed, _ = fatpack.find_rainflow_cycles(fatpack.concatenate_reversals(residue, residue))
        closed = np.asarray(closed).reshape(-1, 2)
        starts += [where[v] for v in closed[:, 0]]
        ends += [where[v] for v in closed[:, 1]]
        counts += [1.0] * closed.shape[0]
    elif half_cycles != "discard":
        starts += [where[v] for v in residue[:-1]]
        ends += [where[v] for v in residue[1:]]
        counts += [0.5 if half_cycles == "half" else 1.0] * (len(residue) - 1)
    return np.array(starts, int), np.array(ends, int), np.array(counts)
