"""Plots of RAOs, response spectra, time series and fatigue cycles, drawn fast from result arrays.

Figures are plain :class:`matplotlib.figure.Figure` objects (no pyplot state, no backend forced), laid
out with fixed margins instead of a layout solve, and long records are decimated to screen
resolution first: a min/max envelope for time series, log-spaced maxima for Fourier amplitudes.
"""

from pathlib import Path

import numpy as np
from matplotlib.figure import Figure
from matplotlib.ticker import FuncFormatter, LogLocator, MaxNLocator, NullLocator

from fowt_mdao.io.files import atomic_write

SCREEN_POINTS = 1500  # envelope bins of a time series: about the width of the plot in pixels
LOG_BINS = 400  # log-spaced bins of a Fourier amplitude spectrum
PNG_COMPRESS_LEVEL = 1  # zlib's fastest: a 16-axes figure encodes in 20 ms instead of 58 ms, 14 % larger


def save_figure(fig, path: Path) -> Path:
    """Write a figure as PNG atomically; pyplot figures are also closed."""
    options = {"compress_level": PNG_COMPRESS_LEVEL}
    atomic_write(path, lambda p: fig.savefig(p, dpi=110, format="png", pil_kwargs=options))
    if getattr(fig.canvas, "manager", None) is not None:
        import matplotlib.pyplot as plt

        plt.close(fig)
    return path


def subplots(*grid, figsize: tuple[float, float], **kwargs):
    """``(Figure, axes)`` like :func:`matplotlib.pyplot.subplots`, without pyplot (no backend, no global state)."""
    fig = Figure(figsize=figsize)
    return fig, fig.subplots(*grid, **kwargs)


def envelope(time: np.ndarray, values: np.ndarray, n_bins: int = SCREEN_POINTS) -> tuple[np.ndarray, np.ndarray]:
    """Min/max envelope of a record in ``n_bins`` equal bins (2 points per bin), exact below 2 n_bins samples."""
    time, values = np.asarray(time, float), np.asarray(values, float)
    if values.size <= 2 * n_bins:
        return time, values
    edges = np.linspace(0, values.size, n_bins + 1).astype(int)
    lo = np.minimum.reduceat(values, edges[:-1])
    hi = np.maximum.reduceat(values, edges[:-1])
    t = np.repeat(time[edges[:-1]], 2)
    return t, np.column_stack([lo, hi]).ravel()


def log_decimate(freq: np.ndarray, amp: np.ndarray, n_bins: int = LOG_BINS) -> tuple[np.ndarray, np.ndarray]:
    """Largest amplitude in each of ``n_bins`` log-spaced frequency bins (freq > 0), keeping the peaks."""
    keep = freq > 0
    freq, amp = freq[keep], amp[keep]
    if freq.size <= n_bins:
        return freq, amp
    edges = np.geomspace(freq[0], freq[-1] * (1 + 1e-12), n_bins + 1)
    idx = np.searchsorted(freq, edges)
    starts = np.unique(idx[:-1][idx[:-1] < freq.size])
    return freq[starts], np.maximum.reduceat(amp, starts)


def _plain_log_axes(ax) -> None:
    """Few major ticks, no minor ticks and plain-text labels on log axes: no mathtext, little tick layout."""
    for axis in (ax.xaxis, ax.yaxis):
        axis.set_major_locator(LogLocator(numticks=4))
        axis.set_minor_locator(NullLocator())
        axis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:.0e}"))


MARGINS = {
    "left": 0.1,
    "right": 0.98,
    "bottom": 0.08,
    "top": 0.92,
    "hspace": 0.35,
    "wspace": 0.3,
}  # fixed: no layout solve


def _few_linear_ticks(ax) -> None:
    """At most about 3 y and 5 x major ticks on linear axes (few tick objects to build and draw)."""
    ax.yaxis.set_major_locator(MaxNLocator(3))
    ax.xaxis.set_major_locator(MaxNLocator(5))


def _grid(rows: int, cols: int, size: tuple[float, float], **gridspec) -> tuple[Figure, np.ndarray]:
    """Axes on fixed margins, shared x per column with labels on the bottom row, few ticks (fast to draw)."""
    fig = Figure(figsize=size)
    axes = fig.subplots(rows, cols, squeeze=False, sharex="col", gridspec_kw=gridspec or None)
    fig.subplots_adjust(**MARGINS)
    for ax in axes.flat:
        _few_linear_ticks(ax)
        ax.tick_params(labelbottom=False)
    for ax in axes[-1]:
        ax.tick_params(labelbottom=True)
    return fig, axes


def plot_raos(path: Path, omega: np.ndarray, raos: dict[str, dict[str, np.ndarray]]) -> Path:
    """|RAO| of surge, heave, pitch for each case (they differ through the drag linearisation)."""
    fig, axes = _grid(3, 1, (7, 8))
    labels = (("surge", "surge [m/m]", 1.0), ("heave", "heave [m/m]", 1.0), ("pitch", "pitch [deg/m]", 180 / np.pi))
    for ax, (dof, label, scale) in zip(axes[:, 0], labels):
        for cid, r in raos.items():
            ax.plot(omega, np.abs(r[dof]) * scale, label=f"case {cid}")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=8)
    axes[-1, 0].set_xlabel("wave frequency [rad/s]")
    fig.suptitle("Response amplitude operators (heading 0)")
    return save_figure(fig, path)


def plot_psd(path: Path, case_id: str, omega: np.ndarray, psds: dict[str, np.ndarray], units: dict[str, str]) -> Path:
    """Wave and motion PSDs of one case."""
    fig, axes = _grid(len(psds), 1, (7, 2.2 * len(psds)))
    for ax, (name, psd) in zip(axes[:, 0], psds.items()):
        ax.plot(omega, psd)
        ax.set_ylabel(f"{name}\n[{units[name]}]")
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("frequency [rad/s]")
    fig.suptitle(f"Case {case_id}: power spectral densities")
    return save_figure(fig, path)


class TimeSeriesFigure:
    """Time series (left) and one-sided Fourier amplitudes (right) of each record, like the paper's Fig. 12.

    One figure serves every case: each :meth:`draw` fits its rows to the case's records (relabelled,
    added at the bottom or removed from it, the figure resized) and replaces the lines' data, the
    limits and the title. A row's axes and their tick objects, which matplotlib builds anew for
    every new figure (most of a new figure's drawing cost), are built once.
    """

    WIDTH_IN, ROW_IN = 11.0, 1.9

    def __init__(self):
        self.fig = Figure(figsize=(self.WIDTH_IN, self.ROW_IN))
        self.fig.subplots_adjust(**MARGINS)
        self.rows: list[tuple] = []  # (time axes, amplitude axes, time line, amplitude line) per record
        self.names: tuple[str, ...] = ()  # the records the rows are laid out and labelled for
        self.title = self.fig.suptitle("")

    def _fit(self, names: tuple[str, ...]) -> None:
        """Rows for ``names``, top to bottom, on the grid of a figure of that many rows (kept if unchanged)."""
        if names == self.names:
            return
        self.names = names
        n = len(names)
        self.fig.set_size_inches(self.WIDTH_IN, self.ROW_IN * n)
        grid = self.fig.add_gridspec(n, 2, width_ratios=[1.6, 1.0])
        while len(self.rows) > n:
            for ax in self.rows.pop()[:2]:
                self.fig.delaxes(ax)
        for i, (ax_t, ax_f, *_) in enumerate(self.rows):
            ax_t.set_subplotspec(grid[i, 0])
            ax_f.set_subplotspec(grid[i, 1])
        while len(self.rows) < n:
            self.rows.append(self._row(grid, len(self.rows)))
        for i, ((ax_t, ax_f, *_), name) in enumerate(zip(self.rows, names, strict=True)):
            last = i == n - 1
            ax_t.set_ylabel(name)
            ax_t.set_xlabel("time [s]" if last else "")
            ax_f.set_xlabel("frequency [Hz]" if last else "")
            for ax in (ax_t, ax_f):
                ax.tick_params(labelbottom=last)
                ax.xaxis.offsetText.set_visible(last)

    def _row(self, grid, i: int) -> tuple:
        """The axes and empty lines of row ``i``, its columns' x shared with the first row's."""
        first = self.rows[0] if self.rows else (None, None)
        ax_t = self.fig.add_subplot(grid[i, 0], sharex=first[0])
        ax_f = self.fig.add_subplot(grid[i, 1], sharex=first[1])
        _few_linear_ticks(ax_t)
        (line_t,) = ax_t.plot([], [], lw=0.4)
        (line_f,) = ax_f.loglog([1e-3, 0.5], [1.0, 1.0], lw=0.5)
        ax_f.set_xlim(1e-3, 0.5)
        _plain_log_axes(ax_f)
        for ax in (ax_t, ax_f):
            ax.grid(alpha=0.3)
        if i == 0:
            ax_f.set_title("Fourier amplitude")
        return ax_t, ax_f, line_t, line_f

    def draw(self, path: Path, case_id: str, time: np.ndarray, series: dict[str, np.ndarray]) -> Path:
        """Write the figure of one case's records (at least one) to ``path``."""
        if not series:
            raise ValueError(f"case {case_id}: no records to draw")
        self._fit(tuple(series))
        freq = np.fft.rfftfreq(time.size, time[1] - time[0])
        for (_, _, line_t, line_f), values in zip(self.rows, series.values(), strict=True):
            line_t.set_data(*envelope(time, values))
            amp = np.abs(np.fft.rfft(values - values.mean())) * 2.0 / values.size
            line_f.set_data(*log_decimate(freq, amp))
            top = amp[1:].max()
            if top > 0:
                line_f.axes.set_ylim(top * 1e-5, top * 3.0)  # five decades: the band edges are numerical zeros
            else:  # a record without fluctuation: matplotlib's own limits
                line_f.axes.set_autoscaley_on(True)
                line_f.axes.relim()
                line_f.axes.autoscale_view(scalex=False)
        for _, _, line_t, _ in self.rows:  # the shared time axes scale to all of them: new data first
            line_t.axes.relim()
        for _, _, line_t, _ in self.rows:
            line_t.axes.autoscale_view()
        self.title.set_text(f"Case {case_id}: 1 h records")
        return save_figure(self.fig, path)


def plot_fatigue_case(
    path: Path, title: str, time: np.ndarray, stress: np.ndarray, ranges: np.ndarray, cumulative: np.ndarray
) -> Path:
    """Stress time series and stress range vs cumulative cycle count, like the paper's Figs 13-18."""
    fig, axes = _grid(1, 2, (11, 3.2), width_ratios=[1.6, 1.0])
    ax_t, ax_c = axes[0]
    fig.subplots_adjust(bottom=0.17, top=0.86)
    ax_t.plot(*envelope(time, stress), lw=0.4)
    ax_t.set_xlabel("time [s]")
    ax_t.set_ylabel("stress [MPa]")
    ax_c.semilogx(*log_decimate(np.asarray(cumulative, float), np.asarray(ranges, float)), lw=1.0)
    ax_c.xaxis.set_major_locator(LogLocator(numticks=6))
    ax_c.xaxis.set_minor_locator(NullLocator())
    ax_c.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:.0e}"))
    ax_c.set_xlabel("cumulative cycles [-]")
    ax_c.set_ylabel("stress range [MPa]")
    for ax in (ax_t, ax_c):
        ax.grid(alpha=0.3)
    fig.suptitle(title)
    return save_figure(fig, path)
