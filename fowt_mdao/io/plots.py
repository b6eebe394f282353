"""Matplotlib (Agg) plots of RAOs, response spectra and time series."""

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from fowt_mdao.io.files import atomic_write  # noqa: E402


def save_figure(fig, path: Path) -> Path:
    """Write a figure as PNG atomically and close it."""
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
    return save_figure(fig, path)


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
    return save_figure(fig, path)


def plot_time_series(path: Path, case_id: str, time: np.ndarray, series: dict[str, np.ndarray]) -> Path:
    """Time series (left) and one-sided Fourier amplitudes (right) of each record, like the paper's Fig. 12."""
    fig, axes = plt.subplots(
        len(series), 2, figsize=(11, 1.9 * len(series)), sharex="col", gridspec_kw={"width_ratios": [1.6, 1.0]}
    )
    dt = time[1] - time[0]
    freq = np.fft.rfftfreq(time.size, dt)
    for (ax_t, ax_f), (name, values) in zip(axes, series.items()):
        ax_t.plot(time, values, lw=0.4)
        ax_t.set_ylabel(name)
        amp = np.abs(np.fft.rfft(values - values.mean())) * 2.0 / values.size
        ax_f.loglog(freq[1:], amp[1:], lw=0.5)
        ax_f.set_xlim(1e-3, 0.5)
        top = amp[1:].max()
        if top > 0:
            ax_f.set_ylim(top * 1e-5, top * 3.0)  # five decades: the band edges are numerical zeros
        for ax in (ax_t, ax_f):
            ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("time [s]")
    axes[-1, 1].set_xlabel("frequency [Hz]")
    axes[0, 1].set_title("Fourier amplitude")
    fig.suptitle(f"Case {case_id}: 1 h records")
    fig.tight_layout()
    return save_figure(fig, path)


def plot_fatigue_case(
    path: Path, title: str, time: np.ndarray, stress: np.ndarray, ranges: np.ndarray, cumulative: np.ndarray
) -> Path:
    """Stress time series and stress range vs cumulative cycle count, like the paper's Figs 13-18."""
    fig, (ax_t, ax_c) = plt.subplots(1, 2, figsize=(11, 3.2), gridspec_kw={"width_ratios": [1.6, 1.0]})
    ax_t.plot(time, stress, lw=0.4)
    ax_t.set_xlabel("time [s]")
    ax_t.set_ylabel("stress [MPa]")
    ax_c.semilogx(cumulative, ranges, lw=1.0)
    ax_c.set_xlabel("cumulative cycles [-]")
    ax_c.set_ylabel("stress range [MPa]")
    for ax in (ax_t, ax_c):
        ax.grid(alpha=0.3)
    fig.suptitle(title)
    fig.tight_layout()
    return save_figure(fig, path)
