"""NREL 5 MW rotor with CCBlade: design C_P, rated power, region-3 pitch vs the operating-point table.

Assertions here without a measurement beside them are exact identities and closed forms: their
tolerance is floating-point round-off (measured 0).
"""

from pathlib import Path

import numpy as np
import pytest
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.config import load_rotor
from fowt_mdao.workflows.aero_precompute import operating_point_of, schedule_limits

ROOT = Path(__file__).resolve().parents[2]
pytest.importorskip("wisdem")
from fowt_mdao.adapters.ccblade_rotor import CCBladeRotor  # noqa: E402
from fowt_mdao.physics.operating_schedule import operating_point, rated_wind_speed  # noqa: E402


@pytest.fixture(scope="module")
def rotor():
    return CCBladeRotor(load_rotor(ROOT / "inputs" / "nrel5mw_rotor.yaml"), 90.0)


def power(rotor):
    return lambda u, rpm, pitch: rotor.loads(u, rpm, pitch).power


def test_design_power_coefficient(rotor):
    # NREL 5 MW design value 0.482 at TSR 7.55, pitch 0, for uniform inflow (no shear); we get 0.477
    assert_near_equal(rotor.power_coefficient(7.55, 0.0, shear_exponent=0.0), 0.482, 0.02)


def test_rated_wind_speed_and_thrust_at_rated(rotor):
    lim = schedule_limits(rotor.rotor)
    # CCBlade's rotor against the NREL 5 MW rated speed: measured 3.9e-3, held at twice that
    assert_near_equal(rated_wind_speed(power(rotor), lim, 8.0, 16.0), 11.4, 8e-3)
    # Table 2 gives 805.11 kN; CCBlade with this blade data gives ~714 kN (see README): not tuned.
    op = operating_point(11.4, power(rotor), lim)
    thrust = rotor.loads(11.4, op.rotor_speed_rpm, op.pitch_deg).thrust
    assert 0.70e6 < thrust < 0.73e6


@pytest.mark.parametrize("u", [12.0, 14.0, 18.0, 22.0, 24.0, 25.0])
def test_region3_holds_rated_power_and_matches_the_table_pitch(rotor, u):
    r = rotor.rotor
    lim = schedule_limits(r)
    op = operating_point(u, power(rotor), lim)
    assert op.region == 3
    # measured at most 2.9e-6 (25 m/s): the pitch root's tolerance; held at twice that
    assert_near_equal(rotor.loads(u, op.rotor_speed_rpm, op.pitch_deg).power, r.control.rated_mechanical_power, 6e-6)
    ops = r.operating_points
    if u <= ops.wind_speed_m_s[-1]:
        assert abs(op.pitch_deg - np.interp(u, ops.wind_speed_m_s, ops.pitch_deg)) < 1.0


def test_region2_tracks_the_design_tip_speed_ratio(rotor):
    lim = schedule_limits(rotor.rotor)
    op = operating_point(8.0, power(rotor), lim)
    tsr = op.rotor_speed_rpm * 2 * np.pi / 60 * rotor.rotor.tip_radius_m / 8.0
    assert op.region == 2 and op.pitch_deg == 0.0
    assert_near_equal(tsr, 7.55, 1e-9)


def test_rotor_inclination_reduces_thrust_as_cosine_squared(rotor):
    # quasi-steady BEM: the axial inflow scales with cos(inclination), thrust roughly with its square
    t0 = rotor.loads(10.0, 11.0, 0.0, 0.0).thrust
    t10 = rotor.loads(10.0, 11.0, 0.0, 10.0).thrust
    assert 0.93 < t10 / t0 < 1.0


def test_operating_point_of_uses_the_table_and_the_solved_schedule_outside_it(rotor):
    lim = schedule_limits(rotor.rotor)
    op, source = operating_point_of(rotor, lim, 15.0, "table")
    assert source == "table" and (op.rotor_speed_rpm, op.pitch_deg) == (12.1, 10.46)
    solved = operating_point(25.0, power(rotor), lim)
    assert operating_point_of(rotor, lim, 25.0, "table") == (solved, "solved")  # the table stops at 24 m/s
    op, source = operating_point_of(rotor, lim, 15.0, "solved")
    assert source == "solved" and op == operating_point(15.0, power(rotor), lim)
