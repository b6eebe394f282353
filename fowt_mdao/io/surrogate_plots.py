"""Verification plots of the BEM surrogate (paper Figs 23-27)."""

from pathlib import Path

import numpy as np
from scipy import stats

from fowt_mdao.io.plots import save_figure, subplots


def plot_true_vs_predicted(path: Path, y: np.ndarray, p: np.ndarray, names: tuple[str, ...]) -> Path:
    """Scatter of true vs predicted per target with the absolute relative-error histogram beneath (Fig. 23)."""
    n = len(names)
    cols = 7
    fig, axes = subplots(4, cols, figsize=(2.6 * cols, 9.5))
    for k, name in enumerate(names):
        ax = axes[2 * (k // cols), k % cols]
        ax.plot(y[:, k], p[:, k], ".", ms=1.5, alpha=0.4)
        lim = [min(y[:, k].min(), p[:, k].min()), max(y[:, k].max(), p[:, k].max())]
        ax.plot(lim, lim, "k-", lw=0.7)
        ax.set_title(name, fontsize=9)
        ax.tick_params(labelsize=6)
        rel = np.abs(p[:, k] - y[:, k]) / max(np.abs(y[:, k]).max(), 1e-30)
        hist = axes[2 * (k // cols) + 1, k % cols]
        hist.hist(rel, bins=40)
        hist.set_xlabel("|error| / max|true|", fontsize=7)
        hist.tick_params(labelsize=6)
    for k in range(n, 2 * cols):
        axes[2 * (k // cols), k % cols].axis("off")
        axes[2 * (k // cols) + 1, k % cols].axis("off")
    fig.suptitle("BEM surrogate on the test designs: true (x) vs predicted (y)")
    fig.tight_layout()
    return save_figure(fig, path)


def plot_residual_diagnostics(path: Path, y: np.ndarray, p: np.ndarray, name: str) -> Path:
    """Residuals vs prediction, residual histogram and QQ plot of one target (Figs 24-25)."""
    r = p - y
    fig, (a1, a2, a3) = subplots(1, 3, figsize=(12, 3.4))
    a1.plot(p, r, ".", ms=1.5, alpha=0.4)
    a1.axhline(0.0, color="k", lw=0.7)
    a1.set_xlabel(f"predicted {name}")
    a1.set_ylabel("residual (pred - true)")
    a2.hist(r, bins=60)
    a2.axvline(r.mean(), color="r", lw=0.8, label=f"mean {r.mean():.3g}")
    a2.legend(fontsize=7)
    a2.set_xlabel("residual")
    stats.probplot(r, dist="norm", plot=a3)
    a3.set_title("QQ plot")
    fig.suptitle(f"Residual diagnostics: {name}")
    fig.tight_layout()
    return save_figure(fig, path)


def plot_nrmse_trend(path: Path, x: np.ndarray, nrmse: dict[str, np.ndarray], xlabel: str) -> Path:
    """NRMSE (by range, per design over all frequencies) against a design variable (Figs 26-27)."""
    fig, ax = subplots(figsize=(8, 4))
    for name, values in nrmse.items():
        ax.plot(x, values, "o", ms=3, label=name)
    ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("NRMSE (range)")
    ax.legend(fontsize=6, ncol=4)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    return save_figure(fig, path)


def plot_series_and_psd(path: Path, time: np.ndarray, series: dict[str, np.ndarray], dt: float, title: str) -> Path:
    """Overlaid time series (left) and Welch PSDs (right) of several models (Figs 35-37)."""
    from scipy.signal import welch

    fig, (a1, a2) = subplots(1, 2, figsize=(12, 3.4), gridspec_kw={"width_ratios": [1.6, 1.0]})
    for name, values in series.items():
        a1.plot(time, values, lw=0.6, label=name)
        f, p = welch(values - values.mean(), fs=1.0 / dt, nperseg=min(1024, values.size))
        a2.semilogy(f, p, lw=0.8, label=name)
    a1.set_xlabel("time [s]")
    a1.set_ylabel("load [kN]")
    a1.legend(fontsize=7)
    a2.set_xlim(0.0, 0.5)
    a2.set_xlabel("frequency [Hz]")
    a2.set_ylabel("PSD [kN²/Hz]")
    for ax in (a1, a2):
        ax.grid(alpha=0.3)
    fig.suptitle(title)
    fig.tight_layout()
    return save_figure(fig, path)
