"""TowerBaseLoads: the static moment by hand and its declared partials (analytic series, complex-step scalars).

Assertions here without a measurement beside them are exact identities and closed forms: their
tolerance is floating-point round-off (measured 0).
"""

import numpy as np
import openmdao.api as om
from openmdao.utils.assert_utils import assert_check_partials, assert_near_equal

from fowt_mdao.components.tower_base_loads import TowerBaseLoads

G, HUB, TILT, OVERHANG = 9.80665, 90.0, 5.0, 5.0
N_TIME = 40


def problem() -> om.Problem:
    prob = om.Problem(reports=False)
    comp = TowerBaseLoads(
        n_time=N_TIME, n_tower=3, hub_height=HUB, overhang=OVERHANG, shaft_tilt_deg=TILT, rho_air=1.225, g=G
    )
    prob.model.add_subsystem("t", comp, promotes=["*"])
    prob.setup(force_alloc_complex=True)
    prob.set_val("tower_stations_z", [10.0, 48.8, 87.6])
    prob.set_val("tower_outer_diameter", [6.5, 5.3, 3.87])
    prob.set_val("tower_wall_thickness", [0.027, 0.024, 0.019])
    prob.set_val("tower_density", 8500.0)
    prob.set_val("rna_mass", 3.5e5)
    prob.set_val("rna_cg_x", -0.41)
    prob.set_val("rna_cg_z", 89.35)
    prob.set_val("rna_pitch_inertia", 3.8e7)
    return prob


def test_static_moment_by_hand():
    """Steady thrust, no motion, no wind: thrust on its tilted shaft, hub moment and the RNA weight's arm."""
    prob = problem()
    prob.set_val("thrust_ts", np.full(N_TIME, 7.0e5))
    prob.set_val("aero_hub_moment", 2.0e6)
    prob.run_model()
    tilt = np.deg2rad(TILT)
    arm = HUB - 10.0
    expected = 7.0e5 * (arm * np.cos(tilt) - OVERHANG * np.sin(tilt)) + 2.0e6 + G * 3.5e5 * -0.41
    assert_near_equal(prob.get_val("tower_base_my_ts"), np.full(N_TIME, expected), 1e-12)
    assert_near_equal(prob.get_val("tower_drag_moment"), 0.0, 1e-12)


def test_partials():
    rng = np.random.default_rng(3)
    prob = problem()
    prob.set_val("pitch_ts", np.deg2rad(4.0 + rng.normal(0.0, 2.0, N_TIME)))
    prob.set_val("surge_acc_ts", rng.normal(0.0, 0.3, N_TIME))
    prob.set_val("pitch_acc_ts", rng.normal(0.0, 0.005, N_TIME))
    prob.set_val("thrust_ts", 7.0e5 + rng.normal(0.0, 1e5, N_TIME))
    prob.set_val("aero_hub_moment", 2.0e6)
    prob.set_val("wind_speed", 11.4)
    prob.run_model()
    data = prob.check_partials(method="fd", form="central", step=1e-6, step_calc="rel_avg", out_stream=None)
    # analytic and complex-step against central differences: measured relative error at most
    # 1.8e-7 (the differences' round-off on entries up to 3e9), held at 3e-7
    assert_check_partials(data, atol=1.0, rtol=3e-7)
