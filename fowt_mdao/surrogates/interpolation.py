"""Linear interpolation as explicit weights: one search reused for many value arrays, and its transpose."""

import numpy as np


def interp_weights(x_new: np.ndarray, x_old: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Left indices and weights of ``np.interp(x_new, x_old, .)`` (end values held outside ``x_old``, size >= 2)."""
    i = np.clip(np.searchsorted(x_old, x_new, side="right") - 1, 0, x_old.size - 2)
    w = np.clip((x_new - x_old[i]) / (x_old[i + 1] - x_old[i]), 0.0, 1.0)
    return i, w


def interp_apply(i: np.ndarray, w: np.ndarray, values: np.ndarray) -> np.ndarray:
    """Values at the new points: ``values`` (n_old,) or (n_old, m), interpolated along their first axis."""
    w = w.reshape(w.shape + (1,) * (values.ndim - 1))
    return (1.0 - w) * values[i] + w * values[i + 1]


def interp_transpose(i: np.ndarray, w: np.ndarray, bar: np.ndarray, n_old: int) -> np.ndarray:
    """Adjoint of :func:`interp_apply` for 1-D values: weights on the new points -> on the old ones."""
    return np.bincount(i, (1.0 - w) * bar, n_old) + np.bincount(i + 1, w * bar, n_old)
