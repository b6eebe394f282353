"""Matplotlib (Agg) plots comparing fairlead-tension methods, like the paper's Fig. 37."""

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from fowt_mdao.io.plots import save_figure, subplots

METHOD_STYLE = {  # method -> (label, colour, line width); MoorDyn is the dynamic reference
    "quasi-static": ("quasi-static MoorPy", "tab:blue", 0.8),
    "moordyn": ("MoorDyn", "black", 0.8),
    "surrogate": ("surrogate", "tab:red", 0.8),
}


@dataclass(frozen=True)
class TensionRecords:
    """Tension records of one case by method [kN] and their Welch PSDs [kN^2/Hz]."""

    title: str
    time: np.ndarray
    tension: dict[str, np.ndarray]
    freq: np.ndarray
    psd: dict[str, np.ndarray]
    window: tuple[float, float] = (0.0, 300.0)


@dataclass(frozen=True)
class CycleCurves:
    """Rainflow exceedance curves of one case by method: (ranges descending, cumulative cycles)."""

    title: str
    tension: dict[str, tuple[np.ndarray, np.ndarray]]
    stress: dict[str, tuple[np.ndarray, np.ndarray]] = field(default_factory=dict)


def _style(method: str) -> dict:
    label, colour, lw = METHOD_STYLE.get(method, (method, None, 0.8))
    return {"label": label, "color": colour, "lw": lw}


def plot_tension_methods(path: Path, cases: list[TensionRecords]) -> Path:
    """Time-series excerpt (left) and Welch PSD (right) of the fairlead tension, one row per case.

    Parameters
    ----------
    path : Path
        PNG file to write.
    cases : list of TensionRecords
        One row each; the excerpt spans ``window`` [s].

    Returns
    -------
    Path
        The written file.

    """
    fig, axes = subplots(
        len(cases), 2, figsize=(12, 3.4 * len(cases)), squeeze=False, gridspec_kw={"width_ratios": [1.7, 1.0]}
    )
    for (ax_t, ax_f), rec in zip(axes, cases, strict=True):
        shown = (rec.time >= rec.window[0]) & (rec.time <= rec.window[1])
        for method, series in rec.tension.items():
            ax_t.plot(rec.time[shown], series[shown], **_style(method))
        for method, psd in rec.psd.items():
            ax_f.loglog(rec.freq[1:], psd[1:], **_style(method))
        ax_t.set_xlim(*rec.window)
        ax_t.set_ylabel("fairlead tension [kN]")
        ax_t.set_title(rec.title, fontsize=10)
        ax_f.set_xlim(1e-3, 1.0)
        top = max(float(p[1:].max()) for p in rec.psd.values())
        ax_f.set_ylim(top * 1e-7, top * 3.0)
        ax_f.set_ylabel("PSD [kN²/Hz]")
        ax_f.set_title("Welch PSD of the 1 h record", fontsize=10)
        for ax in (ax_t, ax_f):
            ax.grid(alpha=0.3, which="both" if ax is ax_f else "major")
        ax_t.legend(fontsize=8, loc="upper right")
    axes[-1, 0].set_xlabel("time [s]")
    axes[-1, 1].set_xlabel("frequency [Hz]")
    fig.tight_layout()
    return save_figure(fig, path)


def plot_cycle_methods(path: Path, cases: list[CycleCurves]) -> Path:
    """Cumulative cycles exceeding a range against tension range (left) and chain stress range (right).

    Parameters
    ----------
    path : Path
        PNG file to write.
    cases : list of CycleCurves
        One row each; the stress column is left out when no case has stress curves.

    Returns
    -------
    Path
        The written file.

    """
    columns = [("tension", "tension range [kN]")]
    if any(c.stress for c in cases):
        columns.append(("stress", "chain stress range [MPa]"))
    fig, axes = subplots(len(cases), len(columns), figsize=(5.6 * len(columns), 3.6 * len(cases)), squeeze=False)
    for row, curves in zip(axes, cases, strict=True):
        for ax, (key, xlabel) in zip(row, columns, strict=True):
            for method, (ranges, cumulative) in getattr(curves, key).items():
                ax.semilogy(ranges, cumulative, drawstyle="steps-post", **_style(method))
            ax.set_xlim(left=0.0)
            ax.set_xlabel(xlabel)
            ax.set_ylabel("cycles exceeding the range [-]")
            ax.set_title(curves.title, fontsize=10)
            ax.grid(alpha=0.3, which="both")
            ax.legend(fontsize=8)
    fig.suptitle("Rainflow cycles of the upwind fairlead, 1 h records")
    fig.tight_layout()
    return save_figure(fig, path)
