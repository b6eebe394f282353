"""FrequencyScaling: per-frequency target statistics, their interpolation and the exact round trip."""

import numpy as np
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.surrogates.frequency_scaling import FrequencyScaling


def _rows():
    rng = np.random.default_rng(3)
    omega = np.repeat([0.2, 0.5, 1.0], 40)
    y = np.column_stack([1e6 / (1 + omega) + 1e4 * rng.standard_normal(omega.size), np.where(omega > 0.4, 5.0, 7.0)])
    return omega, y


def test_statistics_at_each_frequency_are_those_of_its_rows():
    omega, y = _rows()
    s = FrequencyScaling.fit(omega[::-1], y[::-1])  # row order does not matter
    assert_near_equal(s.omega, np.array([0.2, 0.5, 1.0]), 0.0)
    for k, w in enumerate(s.omega):
        rows = y[omega == w]
        assert_near_equal(s.mean[k], rows.mean(axis=0), 1e-14)
        assert_near_equal(s.std[k, 0], rows[:, 0].std(), 1e-14)
    assert np.all(s.std[:, 1] == 1.0)  # constant over the designs at each frequency: std 1


def test_scaled_targets_are_standard_at_every_frequency_and_invert_exactly():
    omega, y = _rows()
    s = FrequencyScaling.fit(omega, y)
    z = s.transform(y, omega)
    for w in s.omega:
        assert_near_equal(z[omega == w, 0].mean(), 0.0, 1e-10)
        assert_near_equal(z[omega == w, 0].std(), 1.0, 1e-12)
    assert_near_equal(s.inverse(z, omega), y, 1e-14)


def test_between_frequencies_the_statistics_are_interpolated_linearly():
    omega, y = _rows()
    s = FrequencyScaling.fit(omega, y)
    mean, std = s.at(np.array([0.35, 0.75]))
    assert_near_equal(mean[0], 0.5 * (s.mean[0] + s.mean[1]), 1e-14)
    assert_near_equal(std[1], 0.5 * (s.std[1] + s.std[2]), 1e-14)


def test_the_model_file_form_round_trips():
    s = FrequencyScaling.fit(*_rows())
    back = FrequencyScaling.from_dict(s.to_dict())
    for name in ("omega", "mean", "std"):
        assert np.array_equal(getattr(back, name), getattr(s, name))


def test_outside_the_grid_the_end_statistics_hold():
    omega, y = _rows()
    s = FrequencyScaling.fit(omega, y)
    mean, std = s.at(np.array([0.1, 0.2, 1.0, 2.0]))
    assert np.array_equal(mean[:2], s.mean[[0, 0]]) and np.array_equal(std[2:], s.std[[2, 2]])
