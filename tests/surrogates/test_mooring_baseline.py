"""The residual surrogate's quasi-static baseline against the C1 tension table's own kinematics."""

import numpy as np

from fowt_mdao.adapters.mooring_table import MooringTable
from fowt_mdao.options import mooring_layout
from fowt_mdao.physics.mooring import line_fairlead_motion
from fowt_mdao.surrogates.mooring_baseline import BaselinePhysics, quasi_static_loads


def test_baseline_equals_the_quasi_static_component_table(design):
    """On x_F, z_F the baseline gives the loads MooringTable gives on surge/heave/pitch (the C1 path).

    x_F is the exact change of the line's span in its own vertical plane (OC3's line 2 pulls at 60 deg
    to the motion), as the table's span; the two tables have different boxes and nodes, so they
    agree to the spline's error (< 1e-4).
    """
    layout, env = mooring_layout(design), design.environment
    t = np.arange(0.0, 300.0, 0.1)
    surge = 12.0 + 3.0 * np.sin(2 * np.pi * t / 90.0) + 0.7 * np.sin(2 * np.pi * t / 9.0)
    heave = 0.3 * np.sin(2 * np.pi * t / 11.0)
    pitch = np.deg2rad(4.0 + 1.0 * np.sin(2 * np.pi * t / 30.0))
    ref = MooringTable.for_motions(
        layout, env.water_depth_m, env.rho_water_kg_m3, env.gravity_m_s2, surge, heave, pitch, line=1
    )
    loads = ref(surge, heave, pitch)
    x_f, z_f = line_fairlead_motion(layout, surge, heave, pitch, 1)
    assert -layout.anchor_z == env.water_depth_m  # the baseline puts the seabed at the anchor
    fx, fz = quasi_static_loads(layout, x_f, z_f, env.rho_water_kg_m3, env.gravity_m_s2)
    np.testing.assert_allclose(fx, loads.fx, rtol=1e-4)
    np.testing.assert_allclose(fz, loads.fz, rtol=1e-4)
    assert 0.5e6 < loads.fx.mean() < 1.5e6  # a loaded OC3 line: ~0.9 MN horizontal


def test_physics_round_trip(design):
    physics = BaselinePhysics(mooring_layout(design).chain, 1025.0, 9.80665)
    assert BaselinePhysics.from_dict(physics.to_dict()) == physics
