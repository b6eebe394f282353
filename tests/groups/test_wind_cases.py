"""Wind and wind-wave cases through the full C1 chain (shipped aero table, CCBlade, MoorPy)."""

import numpy as np
import pytest
from openmdao.utils.assert_utils import assert_near_equal


@pytest.fixture(scope="module")
def wind_cases(design, cases, cache_dir, hydro_problem):
    from fowt_mdao.model import build_problem

    prob = build_problem(design, cases, ["2.3", "3.2"], cache_dir=cache_dir)
    prob.run_model()
    return prob


def get(prob, cid, name):
    return np.asarray(prob.get_val(f"cases.case_{cid.replace('.', '_')}.{name}"))


def test_static_equilibrium_balances_thrust_and_mooring(wind_cases):
    fa, fm = get(wind_cases, "2.3", "aero_force_surge")[0], get(wind_cases, "2.3", "mooring_force_surge")[0]
    assert fa > 6e5 and abs(fa + fm) < 200.0  # Eq. (2) in surge within the balance tolerance
    # the mean pitch inclines the rotor: the looked-up thrust is the table's at tilt + mean pitch
    pitch = np.rad2deg(get(wind_cases, "2.3", "mean_pitch")[0])
    assert 3.0 < pitch < 7.0


def test_aero_damping_is_positive_and_reduces_the_thrust_fluctuation(wind_cases):

    assert get(wind_cases, "2.3", "dthrust_du")[0] > 0
    thrust = get(wind_cases, "2.3", "thrust_ts")
    amp = get(wind_cases, "2.3", "thrust_amp_re") + 1j * get(wind_cases, "2.3", "thrust_amp_im")
    fixed_rotor_std = np.sqrt(0.5 * np.sum(np.abs(amp) ** 2))
    assert 0.5 * fixed_rotor_std < thrust.std() < fixed_rotor_std  # motion relieves the relative wind


def test_mean_tower_base_moment_by_hand(wind_cases, design):
    # rotor thrust at the lever arm + inclined weight of tower and RNA + hub moment + tower drag
    t = get(wind_cases, "2.3", "aero_thrust")[0]
    pitch = get(wind_cases, "2.3", "mean_pitch")[0]
    tilt = np.deg2rad(5.0)
    lever = design.turbine.hub_height_m - design.turbine.tower.stations_z_m[0]
    rna = design.turbine.rna  # 350 t with the CG 0.27 m upwind of the tower axis at 89.55 m
    weight_arm = 249_646 * (43.35 - 10.0) + rna.total_mass * (rna.cg_z - 10.0)
    hand = (
        t * (lever * np.cos(tilt) - 5.0 * np.sin(tilt))
        + get(wind_cases, "2.3", "aero_hub_moment")[0]
        + get(wind_cases, "2.3", "tower_drag_moment")[0]
        + 9.80665 * weight_arm * np.sin(pitch)
        + 9.80665 * rna.total_mass * rna.cg_x * np.cos(pitch)
    )
    # measured 2.9e-5: the hand sum uses the mean offsets, the record's mean includes second-order terms
    assert_near_equal(get(wind_cases, "2.3", "tower_base_my_ts").mean(), hand, 6e-5)


def test_quasi_static_tension_mean_is_close_to_the_statics(wind_cases):
    mean_ts = get(wind_cases, "3.2", "fairlead_tension_ts").mean()
    static = get(wind_cases, "3.2", "loaded_fairlead_tension")[0]
    # the catenary is convex in offset: the mean over the motion lies slightly above the static value
    assert 0.0 <= mean_ts / static - 1.0 < 0.03


def test_waves_add_to_wind_response(wind_cases):
    # Not surge: the wave-frequency motion raises the Borgman drag damping, which slightly lowers the
    # wind-driven low-frequency surge (2.50 m with waves vs 2.51 m without).
    for name in ("tower_base_my_ts", "nacelle_acc_ts", "pitch_ts"):
        assert get(wind_cases, "3.2", name).std() > get(wind_cases, "2.3", name).std()
    assert_near_equal(get(wind_cases, "3.2", "mean_surge")[0], get(wind_cases, "2.3", "mean_surge")[0], 1e-4)
