"""PyConTurb adapter: hub intensity, shear profile, seeds, rotor averaging, Kaimal spectrum, IEC coherence.

Tolerances on off-hub statistics come from 40 seeds of the ``box`` fixture's settings (5 x 5 grid,
1 h at 0.5 s, U = 11.4 m/s, TI = 0.15): a 1 h record holds about 20 frequency bins below the Kaimal
peak (6 L/U f = 1 at f = 5.6 mHz), so single-point variances still scatter by about +-10 %.

Assertions here without a measurement beside them are exact identities and closed forms: their
tolerance is floating-point round-off (measured at most 5.6e-16).
"""

import numpy as np
import pytest
from openmdao.utils.assert_utils import assert_near_equal
from scipy import signal

pytest.importorskip("pyconturb")

from fowt_mdao.adapters.turbulence import (  # noqa: E402
    iec_length_scale,
    rotor_disk_mask,
    rotor_effective_wind,
    rotor_turbulence,
)

U, TI, HUB, R = 11.4, 0.15, 90.0, 63.0
SIGMA = TI * U


@pytest.fixture(scope="module")
def box():
    return rotor_turbulence(U, TI, HUB, R, duration=3600.0, dt=0.5, seed=7, n_grid=5)


def kaimal(f):
    tau = 8.1 * iec_length_scale(HUB) / U
    return SIGMA**2 * 4.0 * tau / (1.0 + 6.0 * tau * f) ** (5.0 / 3.0)


def test_box_layout(box):
    assert box.u.shape == (7200, 25) and box.time.shape == (7200,)
    assert_near_equal(box.time[1] - box.time[0], 0.5, 1e-12)
    assert (box.y[box.hub_index], box.z[box.hub_index]) == (0.0, HUB)
    assert_near_equal([box.z.min(), box.z.max(), box.y.min(), box.y.max()], [HUB - R, HUB + R, -R, R], 1e-12)


def test_hub_intensity_is_exact_and_grid_intensity_is_statistical(box):
    # The hub is simulated first (unit row of the Cholesky factor): its Fourier magnitudes are
    # deterministic and PyConTurb scales them to the requested std, so TI holds to round-off.
    # an identity: round-off alone (measured below 1e-14)
    assert_near_equal(box.u_hub.std(ddof=1) / box.u_hub.mean(), TI, 1e-12)
    # Other points mix several random phasors per frequency; over 40 seeds the grid RMS std
    # stayed within 0.956-1.045 sigma and single points within 0.86-1.14 sigma: the grid RMS is held
    # at the seeds' scatter (this seed: 5.9e-3)
    point_std = box.u.std(axis=0, ddof=1)
    assert_near_equal(np.sqrt(np.mean(point_std**2)), SIGMA, 0.046)
    np.testing.assert_allclose(point_std, SIGMA, rtol=0.20)


def test_mean_profile_is_the_power_law(box):
    # PyConTurb zeroes the DC bin, so record means equal the profile to round-off.
    profile = U * (box.z / HUB) ** 0.2
    np.testing.assert_allclose(box.u.mean(axis=0), profile, rtol=1e-9)
    top, bottom = np.argmax(box.z), np.argmin(box.z)
    # an identity: round-off alone (measured below 1e-14)
    assert_near_equal(box.u[:, top].mean(), U * ((HUB + R) / HUB) ** 0.2, 1e-12)
    assert_near_equal(box.u[:, bottom].mean(), U * ((HUB - R) / HUB) ** 0.2, 1e-9)
    assert_near_equal(box.u_hub.mean(), U, 1e-12)


def test_seed_reproducibility_and_global_rng_untouched():
    before = np.random.get_state()[1].copy()  # noqa: NPY002 - the legacy global state gen_turb re-seeds
    a = rotor_turbulence(U, TI, HUB, R, duration=600.0, dt=0.5, seed=1, n_grid=3)
    assert np.array_equal(np.random.get_state()[1], before)  # noqa: NPY002 - restored by the adapter
    b = rotor_turbulence(U, TI, HUB, R, duration=600.0, dt=0.5, seed=1, n_grid=3)
    c = rotor_turbulence(U, TI, HUB, R, duration=600.0, dt=0.5, seed=2, n_grid=3)
    assert np.array_equal(a.u, b.u)
    assert np.max(np.abs(a.u - c.u)) > SIGMA
    assert (a.seed, c.seed) == (1, 2)


def test_rotor_effective_wind_averages_out_turbulence(box):
    inside = rotor_disk_mask(box, R)
    assert inside.sum() == 13  # 5 x 5 grid with spacing R/2: points with i^2 + j^2 <= 4
    u_eff = rotor_effective_wind(box, R)
    assert u_eff.shape == box.time.shape
    # Partial coherence: over 40 seeds std(u_eff) was 0.64-0.75 sigma.
    assert u_eff.std(ddof=1) < 0.85 * box.u_hub.std(ddof=1)
    # Mean: the disk average of the power law, a little below U because the profile is concave.
    # an identity: round-off alone (measured below 1e-14)
    assert_near_equal(u_eff.mean(), np.mean(U * (box.z[inside] / HUB) ** 0.2), 1e-12)
    assert_near_equal(u_eff.mean(), U, 0.02)
    # A hub radius removes the hub point; an annulus with no grid point is refused.
    assert_near_equal(rotor_effective_wind(box, R, 1.5), box.u[:, rotor_disk_mask(box, R, 1.5)].mean(axis=1), 1e-12)
    assert rotor_disk_mask(box, R, 1.5).sum() == 12
    with pytest.raises(ValueError, match="no grid point"):
        rotor_effective_wind(box, 20.0, 10.0)


def test_no_shear_rotor_mean_is_hub_mean():
    flat = rotor_turbulence(U, TI, HUB, R, duration=600.0, dt=0.5, seed=3, n_grid=3, shear_exponent=0.0)
    assert_near_equal(rotor_effective_wind(flat, R).mean(), U, 1e-12)


def test_hub_spectrum_is_kaimal(box):
    u = box.u_hub
    # Full-record periodogram: integrates to the variance (Parseval, incl. the Nyquist bin).
    f, p = signal.welch(u, fs=1.0 / box.dt, nperseg=u.size, window="boxcar")
    # an identity: round-off alone (measured below 1e-14)
    assert_near_equal(np.sum(p) * f[1], u.var(), 1e-12)
    # Segment-averaged Hann estimate against IEC Kaimal in the inertial range (6 L f / U >> 1);
    # over 40 seeds the ratio stayed within 0.88-1.21 at the hub and at a corner point.
    for k in (box.hub_index, 0):
        f, p = signal.welch(box.u[:, k], fs=1.0 / box.dt, nperseg=256)
        band = (f >= 0.05) & (f <= 0.5)
        ratio = p[band] / kaimal(f[band])
        assert np.all((ratio > 1.0 / 1.5) & (ratio < 1.5)), ratio


def test_coherence_is_iec(box):
    # sqrt of scipy's magnitude-squared coherence against IEC exp(-12 sqrt((f r/U)^2 + (0.12 r/L_c)^2)),
    # averaged over 3-40 mHz; over 40 seeds the band mean was off by -0.05 to +0.09.
    h = box.hub_index
    for j in (h + 1, h + 5):  # vertical and lateral neighbours, 31.5 m away
        f, msc = signal.coherence(box.u[:, h], box.u[:, j], fs=1.0 / box.dt, nperseg=512)
        r = np.hypot(box.y[h] - box.y[j], box.z[h] - box.z[j])
        iec = np.exp(-12.0 * np.sqrt((f * r / U) ** 2 + (0.12 * r / (8.1 * iec_length_scale(HUB))) ** 2))
        band = (f > 0.003) & (f < 0.04)
        assert abs(np.mean(np.sqrt(msc[band])) - np.mean(iec[band])) < 0.15


@pytest.mark.parametrize(
    "changes, match",
    [
        (dict(n_grid=4), "odd"),
        (dict(duration=600.3), "multiple"),
        (dict(rotor_radius=100.0), "hub_height"),
        (dict(ti=0.0), "positive"),
    ],
)
def test_invalid_inputs(changes, match):
    args = dict(u_mean=U, ti=TI, hub_height=HUB, rotor_radius=R, duration=600.0, dt=0.5, seed=0) | changes
    with pytest.raises(ValueError, match=match):
        rotor_turbulence(**args)
