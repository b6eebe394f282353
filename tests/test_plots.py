"""The redrawn time-series figure: the same picture as a new figure of the same records, pixel for pixel."""

import numpy as np
import pytest
from matplotlib.image import imread

from fowt_mdao.io.plots import TimeSeriesFigure, envelope


def records(scale: float, seed: int) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """Time [s] and two 1 h records at 20 Hz: a noisy offset sine and a random walk, both scaled by ``scale``."""
    rng = np.random.default_rng(seed)
    t = np.arange(0.0, 3600.0, 0.05)
    return t, {
        "surge [m]": scale * np.sin(2 * np.pi * t / 120.0) + rng.normal(0.0, 0.1 * scale, t.size) + 3.0 * scale,
        "tension [kN]": 1e3 * scale * rng.normal(size=t.size).cumsum() / 100.0,
    }


def _same_pixels(a, b) -> bool:
    x, y = imread(a), imread(b)
    return x.shape == y.shape and np.array_equal(x, y)


def test_a_redrawn_figure_equals_a_new_one(tmp_path):
    """Drawing case b on the figure of case a gives case b's new figure: limits, ticks and title follow the data."""
    (t, a), (_, b) = records(1.0, 1), records(40.0, 2)
    figure = TimeSeriesFigure()
    figure.draw(tmp_path / "a.png", "1.1", t, a)
    figure.draw(tmp_path / "b_redrawn.png", "3.2", t, b)
    TimeSeriesFigure().draw(tmp_path / "b_new.png", "3.2", t, b)
    assert _same_pixels(tmp_path / "b_redrawn.png", tmp_path / "b_new.png")
    assert not _same_pixels(tmp_path / "a.png", tmp_path / "b_new.png")  # the two cases' figures do differ


def test_one_figure_serves_other_records_and_counts(tmp_path):
    """Rows relabelled, added and removed: each drawing equals a new figure of the same records."""
    t, two = records(1.0, 3)
    three = {"wave [m]": 0.5 * two["surge [m]"][::-1]} | two
    other = {"pitch [deg]": two["tension [kN]"] / 1e3, "heave [m]": two["surge [m]"] - 3.0}
    figure = TimeSeriesFigure()
    for k, series in enumerate((two, three, other, {"heave [m]": other["heave [m]"]})):
        figure.draw(tmp_path / f"reused_{k}.png", f"{k}.1", t, series)
        TimeSeriesFigure().draw(tmp_path / f"new_{k}.png", f"{k}.1", t, series)
        assert _same_pixels(tmp_path / f"reused_{k}.png", tmp_path / f"new_{k}.png"), k
        for i, row in enumerate(figure.rows):  # x tick labels and axis labels on the bottom row only
            for ax in row[:2]:
                shown = [tick.label1.get_visible() for tick in ax.xaxis.get_major_ticks()]
                assert all(shown) if i == len(series) - 1 else not any(shown), (k, i)
                assert bool(ax.get_xlabel()) == (i == len(series) - 1), (k, i)
    assert imread(tmp_path / "new_1.png").shape[0] > imread(tmp_path / "new_0.png").shape[0]  # a row taller


def test_no_records_are_refused(tmp_path):
    with pytest.raises(ValueError, match="no records"):
        TimeSeriesFigure().draw(tmp_path / "x.png", "1.1", np.arange(0.0, 10.0, 0.05), {})


def test_envelope_keeps_every_bin_extreme():
    """The min/max envelope of a long record keeps its global extremes and each bin's range."""
    rng = np.random.default_rng(0)
    t = np.arange(72_000) * 0.05
    x = rng.normal(size=t.size)
    te, xe = envelope(t, x, n_bins=1500)
    assert xe.size == 3000 and te.size == 3000
    assert xe.max() == x.max() and xe.min() == x.min()
    edges = np.linspace(0, x.size, 1501).astype(int)
    bins = [x[i:j] for i, j in zip(edges[:-1], edges[1:], strict=True)]  # each bin sliced on its own
    assert np.array_equal(xe[0::2], [b.min() for b in bins])
