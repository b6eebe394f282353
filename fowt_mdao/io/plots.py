"""Matplotlib (Agg) plots of RAOs, response spectra and time series."""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from fowt_mdao.io.files import atomic_write  # noqa: E402


def _save(fig, path: Path) -> Path:
    atomic_write(path, lambda p: fig.savefig(p, dpi=110, format="png"))
    plt.close(fig)
    return path


def plot_raos(path: Path, omega: np.ndarray, raos: dict[str, dict[str, np.ndarray]]) -> Path:
    """|RAO| of surge, heave, pitch for each case (they differ through the drag linearisation)."""
    fig, axes = plt.subplots(3, 1, figsize=(7, 8), sharex=True)
    labels = (("surge", "surge [m/m]", 1.0), ("heave", "heave [m/m]", 1.0), ("pitch", "pitch [deg/m]", 180 / np.pi))
    for ax, (dof, label, scale) in zip(axes, labels):
        for cid, r in raos.items():
            ax.plot(omega, np.abs(r[dof]) * scale, label=f"case {cid}")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    axes[-1].set_xlabel("wave frequency [rad/s]")
    fig.suptitle("Response amplitude operators (heading 0)")
    fig.tight_layout()
    return _save(fig, path)


def plot_psd(path: Path, case_id: str, omega: np.ndarray, psds: dict[str, np.ndarray], units: dict[str, str]) -> Path:
    """Wave and motion PSDs of one case."""
    fig, axes = plt.subplots(len(psds), 1, figsize=(7, 2.2 * len(psds)), sharex=True)
    for ax, (name, psd) in zip(axes, psds.items()):
        ax.plot(omega, psd)
        ax.set_ylabel(f"{name}\n[{units[name]}]")
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("frequency [rad/s]")
    fig.suptitle(f"Case {case_id}: power spectral densities")
    fig.tight_layout()
    return _save(fig, path)


def plot_time_series(
    path: Path, case_id: str, time: np.ndarray, series: dict[str, np.ndarray], window_s: float = 600.0
) -> Path:
    """The first ``window_s`` seconds of each record."""
    keep = time <= window_s
    fig, axes = plt.subplots(len(series), 1, figsize=(8, 1.8 * len(series)), sharex=True)
    for ax, (name, values) in zip(axes, series.items()):
        ax.plot(time[keep], values[keep], lw=0.7)
        ax.set_ylabel(name)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(f"Case {case_id}: first {window_s:.0f} s of the 1 h record")
    fig.tight_layout()
    return _save(fig, path)
