"""S-N curves, Miner damage, DEL, R_mu (Eq. 1) and lifetime damage (Eq. 18) against hand calculations.

Assertions here without a measurement beside them are exact identities and closed forms: their
tolerance is floating-point round-off (measured at most 1.0e-15).
"""

import numpy as np
import pytest
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.physics.fatigue import (
    SN_CURVES,
    SNCurve,
    cumulative_cycle_curve,
    damage_equivalent_load,
    directionality_factor,
    lifetime_damage,
    miner_damage,
    range_histogram,
)


def test_table4_curves():
    c1 = SN_CURVES["dnv_c1_air"]
    chain = SN_CURVES["dnv_studless_chain"]
    assert (c1.m, c1.a, chain.m, chain.a) == (3.0, 2.8119e12, 3.0, 6.0e10)
    assert_near_equal(c1.log10_a, 12.449, 2.1e-8)  # DNVGL-RP-C203 Table 2-1 (a to 5 digits): measured 1.0e-8
    # Eq. (16): log N = log a - m log(delta sigma)
    assert_near_equal(c1.cycles_to_failure(100.0), 2.8119e12 / 100.0**3, 1e-14)
    # log10(6.0e10) = 10.778151: the reference's 5 decimals, measured 1.8e-7
    assert_near_equal(
        np.log10(chain.cycles_to_failure(np.array([10.0, 50.0]))), 10.77815 - 3 * np.log10([10, 50]), 4e-7
    )
    assert c1.cycles_to_failure(0.0) == np.inf
    with pytest.raises(ValueError):
        SNCurve("bad", -3.0, 1e12)


def test_miner_damage_by_hand():
    curve = SN_CURVES["dnv_studless_chain"]
    d = miner_damage(np.array([20.0, 40.0]), np.array([1000.0, 0.5]), curve)
    assert_near_equal(d, (1000.0 * 20.0**3 + 0.5 * 40.0**3) / 6.0e10, 1e-14)
    assert miner_damage(np.zeros(0), np.zeros(0), curve) == 0.0
    with pytest.raises(ValueError):
        miner_damage(np.array([1.0, 2.0]), np.array([1.0]), curve)
    with pytest.raises(ValueError):
        miner_damage(np.array([-1.0]), np.array([1.0]), curve)


def test_damage_scales_as_stress_to_the_m():
    rng = np.random.default_rng(3)
    ranges, counts = rng.uniform(1, 80, 200), rng.integers(1, 50, 200).astype(float)
    for curve in SN_CURVES.values():
        ratio = miner_damage(2.0 * ranges, counts, curve) / miner_damage(ranges, counts, curve)
        assert_near_equal(ratio, 2.0**curve.m, 1e-12)


def test_del_of_constant_amplitude_is_its_range():
    assert_near_equal(damage_equivalent_load(np.array([2.5e3]), np.array([700.0]), 4.0, 700.0), 2.5e3, 1e-14)
    # two blocks by hand, m = 3: (100 * 2^3 + 10 * 4^3) / 110 = 1440 / 110
    assert_near_equal(
        damage_equivalent_load(np.array([2.0, 4.0]), np.array([100.0, 10.0]), 3.0, 110.0),
        (1440.0 / 110.0) ** (1 / 3),
        1e-14,
    )
    # same Miner damage as the cycle table at n_ref cycles of the DEL
    curve = SN_CURVES["dnv_c1_air"]
    ranges, counts = np.array([10.0, 30.0, 55.0]), np.array([5e4, 2e3, 10.0])
    del_ = damage_equivalent_load(ranges, counts, curve.m, 3600.0)
    assert_near_equal(
        miner_damage(np.array([del_]), np.array([3600.0]), curve), miner_damage(ranges, counts, curve), 1e-12
    )


def test_directionality_factor_rose_by_hand():
    # 0 deg: 0.4, 45 deg: 0.3, 90 deg: 0.2, 180 deg: 0.1
    r = directionality_factor(np.array([0.0, 45.0, 90.0, 180.0]), np.array([0.4, 0.3, 0.2, 0.1]))
    assert_near_equal(r, 0.4 + 0.3 * (np.sqrt(0.5)) ** 3 + 0.0 + 0.1, 1e-12)
    assert_near_equal(directionality_factor(np.array([-60.0]), np.array([1.0])), 0.125, 1e-12)
    assert_near_equal(
        directionality_factor(np.array([30.0, 330.0]), np.array([0.5, 0.5]), exponent=5.0),
        np.cos(np.pi / 6) ** 5,
        1e-12,
    )
    with pytest.raises(ValueError, match="sum to 1"):
        directionality_factor(np.array([0.0, 90.0]), np.array([0.5, 0.49]))
    with pytest.raises(ValueError):
        directionality_factor(np.array([0.0, 90.0]), np.array([1.0]))


def test_lifetime_damage_by_hand():
    d1h = np.array([1e-6, 4e-6, 2e-5])
    p = np.array([0.5, 0.3, 0.2])
    expected = 25.0 * 8766.0 * (0.5e-6 + 1.2e-6 + 4e-6)
    assert_near_equal(lifetime_damage(d1h, p, 25.0), expected, 1e-14)
    # the paper's verification: one state, p = 1, 25 years of 8760 h
    assert_near_equal(lifetime_damage(np.array([2e-6]), np.array([1.0]), 25.0, hours_per_year=8760.0), 0.438, 1e-12)
    with pytest.raises(ValueError):
        lifetime_damage(d1h, np.array([0.6, 0.3, 0.2]), 25.0)
    with pytest.raises(ValueError):
        lifetime_damage(d1h, p[:2], 25.0)


def test_cumulative_cycle_curve_and_histogram():
    ranges, counts = np.array([3.0, 9.0, 4.0, 8.0]), np.array([0.5, 0.5, 1.5, 1.0])
    r, n = cumulative_cycle_curve(ranges, counts)
    assert_near_equal(r, np.array([9.0, 8.0, 4.0, 3.0]), 0.0)
    assert_near_equal(n, np.array([0.5, 1.5, 3.0, 3.5]), 1e-15)
    edges, binned = range_histogram(ranges, counts, n_bins=3)
    assert_near_equal(edges, np.array([0.0, 3.0, 6.0, 9.0]), 1e-15)
    assert_near_equal(binned, np.array([0.0, 2.0, 1.5]), 1e-15)  # 3.0 falls in [3, 6), 9.0 in the last bin
