"""Regression metrics of the paper's Table 7, per output column and grouped by mode (Table 8)."""

import numpy as np

#: Target columns by mode (Table 8 grouping).
MODES = {
    "surge": ("A11", "B11", "X1_re", "X1_im"),
    "heave": ("A33", "B33", "X3_re", "X3_im"),
    "pitch": ("A55", "B55", "X5_re", "X5_im"),
    "surge-pitch": ("A15", "B15"),
}


def metrics(y_true: np.ndarray, y_pred: np.ndarray) -> dict[str, float]:
    """MSE, RMSE, MAE, R^2 and NRMSE by range and by mean of one output."""
    y_true, y_pred = np.ravel(y_true), np.ravel(y_pred)
    err = y_true - y_pred
    mse = float(np.mean(err**2))
    rmse = float(np.sqrt(mse))
    ss_tot = float(np.sum((y_true - y_true.mean()) ** 2))
    span = float(y_true.max() - y_true.min())
    mean = float(np.mean(y_true))
    return {
        "MSE": mse,
        "RMSE": rmse,
        "MAE": float(np.mean(np.abs(err))),
        "R2": 1.0 - float(np.sum(err**2)) / ss_tot if ss_tot > 0 else float("nan"),
        "NRMSE_range": rmse / span if span > 0 else float("nan"),
        "NRMSE_mean": rmse / abs(mean) if mean != 0 else float("nan"),
    }


def metrics_by_column(y_true: np.ndarray, y_pred: np.ndarray, names: tuple[str, ...]) -> dict[str, dict]:
    """:func:`metrics` for every named column."""
    return {n: metrics(y_true[:, k], y_pred[:, k]) for k, n in enumerate(names)}


def metrics_by_mode(y_true: np.ndarray, y_pred: np.ndarray, names: tuple[str, ...]) -> dict[str, dict]:
    """Table 8: metrics of each mode over its columns pooled in their own (dimensional) units."""
    out = {}
    for mode, cols in MODES.items():
        idx = [names.index(c) for c in cols if c in names]
        out[mode] = metrics(y_true[:, idx], y_pred[:, idx])
    return out


#: per-sample statistics of the mooring surrogate's Table 15, in this column order
LOAD_STATISTICS = ("fx_mean", "fx_std", "fz_mean", "fz_std")


def load_statistics(fx: np.ndarray, fz: np.ndarray) -> list[float]:
    """Mean and standard deviation of one record's F_x and F_z, in :data:`LOAD_STATISTICS` order."""
    return [float(fx.mean()), float(fx.std()), float(fz.mean()), float(fz.std())]


def table15(truth: np.ndarray, pred: np.ndarray) -> dict[str, dict]:
    """Table 15: :func:`metrics` plus MAPE of each per-sample statistic; rows of :func:`load_statistics`."""
    truth, pred = np.asarray(truth, float), np.asarray(pred, float)
    return {
        name: metrics(truth[:, j], pred[:, j]) | {"MAPE": float(np.mean(np.abs(pred[:, j] / truth[:, j] - 1)))}
        for j, name in enumerate(LOAD_STATISTICS)
    }
