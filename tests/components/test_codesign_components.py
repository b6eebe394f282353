"""Co-design components: hull stations, record peaks, system cost and limit-state utilisations.

Assertions here without a measurement beside them are identities and closed forms: their
tolerance is floating-point round-off.
"""

import numpy as np
import openmdao.api as om
import pytest
from openmdao.utils.assert_utils import assert_check_partials, assert_near_equal

from fowt_mdao.components.codesign import HullStations, LimitStates, SeriesPeak, SystemCost
from fowt_mdao.physics.mooring_design import minimum_breaking_load


def _run(comp: om.ExplicitComponent, **values) -> om.Problem:
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("c", comp, promotes=["*"])
    prob.setup(force_alloc_complex=True)
    for name, value in values.items():
        prob.set_val(name, value)
    prob.run_model()
    return prob


def test_hull_stations_are_equally_spaced_from_the_keel():
    prob = _run(HullStations(n_hull=9), draft=96.0)
    assert_near_equal(prob.get_val("hull_stations_z"), np.linspace(-96.0, 0.0, 9), 1e-15)
    assert_check_partials(prob.check_partials(method="cs", out_stream=None), atol=1e-12, rtol=1e-12)


@pytest.mark.parametrize("absolute", [True, False])
def test_series_peak_and_its_one_hot_slope(absolute):
    x = np.sin(np.linspace(0.0, 7.0, 50)) * np.linspace(1.0, 2.0, 50)
    prob = _run(SeriesPeak(n_time=50, absolute=absolute), series=x)
    assert prob.get_val("peak").item() == (np.abs(x).max() if absolute else x.max())
    assert_check_partials(prob.check_partials(method="cs", out_stream=None), atol=1e-12, rtol=1e-12)


def test_system_cost_adds_its_parts():
    prob = _run(
        SystemCost(steel_usd_per_t=3120.0, ballast_usd_per_t=100.0, chain_usd_per_kg=1.716, n_lines=3),
        shell_mass=8.4e5,
        ballast_mass=6.6e6,
        line_mass=8.8e4,
    )
    parts = [prob.get_val(n).item() for n in ("hull_cost", "ballast_cost", "mooring_cost")]
    assert_near_equal(parts, [840.0 * 3120.0, 6600.0 * 100.0, 3 * 8.8e4 * 1.716], 1e-15)
    assert_near_equal(prob.get_val("total_cost").item(), sum(parts), 1e-15)
    assert_check_partials(prob.check_partials(method="cs", out_stream=None), atol=1e-9, rtol=1e-12)


def test_r3_breaking_load_and_its_slope():
    """DNV-OS-E302's formula at 70 mm, and its slope against central differences."""
    mbl, slope = minimum_breaking_load(0.07)
    assert_near_equal(mbl, 0.0223 * 70.0**2 * (44.0 - 0.08 * 70.0) * 1e3, 1e-15)
    h = 1e-6
    central = (minimum_breaking_load(0.07 + h)[0] - minimum_breaking_load(0.07 - h)[0]) / (2 * h)
    assert_near_equal(slope, central, 1e-9)  # central differences' round-off: measured 1.8e-11
    with pytest.raises(ValueError, match="chain grade"):
        minimum_breaking_load(0.07, "R2")


def test_limit_states_and_their_partials():
    comp = LimitStates(
        n_cases=2,
        dff={"tower_base": 1.0, "fairlead": 5.0},
        tension_safety_factor=1.67,
        offset_limit=32.0,
        acc_limit=3.2667,
        pitch_limit=np.deg2rad(10.0),
        period_limit=25.0,
    )
    values = {
        "natural_frequency_heave": 0.0325,
        "natural_frequency_pitch": 0.0334,
        "lifetime_damage_tower_base": 1.1,
        "lifetime_damage_fairlead": 0.12,
        "damage_limit_tower_base": 1.13,
        "chain_diameter": 0.07,
        "peak_tension__0": 1.2e6,
        "peak_tension__1": 1.4e6,
        "peak_offset__0": 30.0,
        "peak_offset__1": 25.0,
        "peak_acc__0": 1.0,
        "peak_acc__1": 2.7,
        "peak_pitch__0": 0.11,
        "peak_pitch__1": 0.1,
    }
    prob = _run(comp, **values)
    assert_near_equal(prob.get_val("fatigue_tower_base_utilisation").item(), 1.1 / 1.13, 1e-15)
    assert_near_equal(prob.get_val("fatigue_fairlead_utilisation").item(), 5.0 * 0.12, 1e-15)
    mbl = minimum_breaking_load(0.07)[0]
    assert_near_equal(prob.get_val("tension_utilisation_per_case"), np.array([1.2e6, 1.4e6]) * 1.67 / mbl, 1e-15)
    assert_near_equal(prob.get_val("offset_utilisation_per_case"), [30.0 / 32.0, 25.0 / 32.0], 1e-15)
    # over all the cases: the largest case's
    assert_near_equal(prob.get_val("tension_utilisation").item(), 1.4e6 * 1.67 / mbl, 1e-15)
    assert_near_equal(prob.get_val("offset_utilisation").item(), 30.0 / 32.0, 1e-15)
    assert_near_equal(prob.get_val("acc_utilisation").item(), 2.7 / 3.2667, 1e-15)
    assert_near_equal(prob.get_val("heave_period_utilisation").item(), 25.0 * 0.0325, 1e-15)
    assert_check_partials(prob.check_partials(method="cs", out_stream=None), atol=1e-12, rtol=1e-10)
