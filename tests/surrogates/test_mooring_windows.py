"""Windowed features: centring, edge padding, and a network that learns a lagged response."""

import numpy as np
import pytest

from fowt_mdao.surrogates.mooring_windows import WindowLayer, line_scalars, window_features


def test_windows_are_centred_and_edge_padded():
    w = window_features(np.zeros(4), np.arange(5.0), np.zeros(5), 2)[:, 4:9]
    assert w.shape == (5, 5)
    assert np.array_equal(w[2], [0, 1, 2, 3, 4]) and np.array_equal(w[0], [0, 0, 0, 1, 2])
    f = window_features(np.array([1.0, 2, 3, 4]), np.arange(5.0), -np.arange(5.0), 1, rows=np.array([1, 4]))
    assert np.array_equal(f[0], [1, 2, 3, 4, 0, 1, 2, 0, -1, -2])
    assert np.array_equal(f[1][-3:], [-3, -4, -4])


@pytest.mark.parametrize("form", ["absolute", "relative"])
def test_window_layer_equals_the_feature_matrix_times_the_layer(form):
    """The FFT correlations give the dense layer on every window (edge padding included)."""
    rng = np.random.default_rng(7)
    n, half = 3001, 40
    t = np.arange(n) * 0.1
    x = 840.0 + 5.0 * np.sin(0.05 * t) + 0.3 * rng.normal(size=n)  # a mean offset of hundreds of metres
    z = -70.0 + 0.2 * np.sin(0.7 * t)
    scalars = np.array([0.07, 902.2, 250.0, 840.0])
    w, b = rng.normal(size=(16, 4 + 2 * (2 * half + 1))), rng.normal(size=16)
    dense = window_features(scalars, x, z, half, form=form) @ w.T + b
    fast = WindowLayer(w, b, 4, half, form)(scalars, x, z)
    # FFT round-off on the fluctuations (the means are exact): measured 3.4e-15 of the largest
    # pre-activation, held at 7e-15
    assert np.abs(fast - dense).max() < 7e-15 * np.abs(dense).max()


@pytest.mark.parametrize("form", ["absolute", "relative"])
def test_window_layer_transpose_is_the_feature_matrix_transposed(form):
    """The FFT convolutions give the dense layer's transpose: weights on the pre-activations -> on the inputs."""
    rng = np.random.default_rng(11)
    n, half = 2001, 30
    w, b = rng.normal(size=(12, 4 + 2 * (2 * half + 1))), rng.normal(size=12)
    bar = rng.normal(size=(n, 12))
    layer = WindowLayer(w, b, 4, half, form)
    bar_s, bar_x, bar_z = layer.transpose(np.ascontiguousarray(bar.T))  # unit by unit
    # FFT round-off, measured: 6.0e-18 of sum |bar| on the motions, 1.3e-15 of the largest on the scalars, 7.5e-16
    # of the largest pre-activation for the linear part; held at about three times that
    # the dense transpose: column j of the features is the linear map of unit motions at sample j
    for k, got in ((0, bar_x), (1, bar_z)):
        for j in (0, 1, half, n // 2, n - 2, n - 1):  # the padded ends fold onto the first and last samples
            unit = np.zeros((2, n))
            unit[k, j] = 1.0
            expected = np.sum(bar * (window_features(np.zeros(4), *unit, half, form=form) @ w.T))
            assert abs(got[j] - expected) < 2e-17 * np.abs(bar).sum()
    np.testing.assert_allclose(bar_s, (bar @ w)[:, :4].sum(axis=0), rtol=0, atol=4e-15 * np.abs(bar_s).max())
    # and the linear part without bias
    x, z = rng.normal(size=n), rng.normal(size=n)
    dense = window_features(np.ones(4), x, z, half, form=form) @ w.T
    np.testing.assert_allclose(layer.linear(np.ones(4), x, z).T, dense, rtol=0, atol=2e-15 * np.abs(dense).max())


def test_line_scalars():
    assert np.allclose(line_scalars(0.07, 902.2, -70.0, -320.0, 5.2, 845.2), [0.07, 902.2, 250.0, 840.0])


def test_a_windowed_network_learns_a_lagged_dynamic_response():
    pytest.importorskip("torch")
    from fowt_mdao.surrogates.metrics import metrics
    from fowt_mdao.surrogates.training import Hyper, search

    rng = np.random.default_rng(0)
    xs, ys, groups = [], [], []
    for k in range(40):  # records with a response that depends on the motion 0.5 s earlier and its rate
        t = np.arange(0, 60, 0.1)
        x = sum(rng.normal(0, 1) * np.sin(2 * np.pi * f * t + rng.uniform(0, 6)) for f in (0.05, 0.1, 0.2))
        z = 0.3 * np.roll(x, 7)
        y = 3.0 * np.roll(x, 5) + 2.0 * np.gradient(x, 0.1) + z
        rows = np.arange(20, t.size - 20)
        xs.append(window_features(np.array([k / 40.0, 1.0, 0.0, 0.0]), x, z, 10, rows))
        ys.append(np.column_stack([y[rows], -y[rows]]))
        groups.append(np.full(rows.size, k))
    x, y, g = np.concatenate(xs), np.concatenate(ys), np.concatenate(groups)
    res = search(x, y, g, [Hyper(1, 32, "relu", 0.005, max_epochs=60, batch_size=256, patience=10)], seed=0)
    te = res.split[2]
    pred = res.y_scaler.inverse(res.chosen.model(res.x_scaler.transform(x[te])))
    assert metrics(y[te, 0], pred[:, 0])["R2"] > 0.98  # the lag and the rate are inside the +-1 s window


def test_relative_windows_hold_the_same_information():
    """Relative form: centre value, then the other samples minus the centre (absolute is recoverable)."""
    x, z = np.array([0.0, 1.0, 3.0, 6.0, 10.0]), np.array([-70.0, -70.5, -71.0, -70.5, -70.0])
    rows = np.array([0, 2, 4])
    rel = window_features(np.array([1.0, 2, 3, 4]), x, z, 1, rows, form="relative")
    np.testing.assert_array_equal(rel[1], [1, 2, 3, 4, 3.0, -2.0, 3.0, -71.0, 0.5, 0.5])
    np.testing.assert_array_equal(rel[0, 4:7], [0.0, 0.0, 1.0])  # the padded edge repeats the first sample
    absolute = window_features(np.array([1.0, 2, 3, 4]), x, z, 1, rows)
    for j, centre in ((4, 4), (7, 7)):  # x then z: rebuild [before, centre, after]
        rebuilt = np.column_stack(
            [rel[:, centre + 1] + rel[:, centre], rel[:, centre], rel[:, centre + 2] + rel[:, centre]]
        )
        np.testing.assert_allclose(rebuilt, absolute[:, j : j + 3])
