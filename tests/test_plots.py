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


def test_a_redrawn_figure_equals_a_new_one(tmp_path):
    """Drawing case b on the figure of case a gives case b's new figure: limits, ticks and title follow the data."""
    (t, a), (_, b) = records(1.0, 1), records(40.0, 2)
    figure = TimeSeriesFigure(tuple(a))
    figure.draw(tmp_path / "a.png", "1.1", t, a)
    figure.draw(tmp_path / "b_redrawn.png", "3.2", t, b)
    TimeSeriesFigure(tuple(b)).draw(tmp_path / "b_new.png", "3.2", t, b)
    redrawn, new = imread(tmp_path / "b_redrawn.png"), imread(tmp_path / "b_new.png")
    assert redrawn.shape == new.shape
    assert np.array_equal(redrawn, new)
    assert not np.array_equal(imread(tmp_path / "a.png"), new)  # the two cases' figures do differ


def test_other_records_are_refused(tmp_path):
    t = np.arange(0.0, 10.0, 0.05)
    figure = TimeSeriesFigure(("surge [m]",))
    with pytest.raises(ValueError, match="not this figure's"):
        figure.draw(tmp_path / "x.png", "1.1", t, {"heave [m]": np.sin(t)})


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
