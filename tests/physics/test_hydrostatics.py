"""Hydrostatics of the OC3 spar vs Table 1 and closed-form geometry.

Assertions here without a measurement beside them are exact identities and closed forms: their
tolerance is floating-point round-off (measured at most 1.2e-16).
"""

import numpy as np
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.physics.hydrostatics import MassItem, gravitational_c55, hydrostatics, mass_matrix, tower_mass_item
from fowt_mdao.physics.spar_geometry import make_profile

RHO, G = 1025.0, 9.80665


def frustum_volume(h, r0, r1):
    return np.pi * h * (r0**2 + r0 * r1 + r1**2) / 3.0


def test_volume_matches_closed_form_frustums(profile):
    expected = frustum_volume(108, 4.7, 4.7) + frustum_volume(8, 4.7, 3.25) + frustum_volume(4, 3.25, 3.25)
    assert_near_equal(hydrostatics(profile, RHO, G).volume, expected, 1e-12)


def test_c33_matches_table1(profile):
    # Table 1: 3.33e5 N/m; rho g pi 3.25^2 = 3.3355e5 N/m
    assert_near_equal(hydrostatics(profile, RHO, G).c33, 3.33e5, 3.3e-3)  # measured 1.65e-3 (Table 1: 3 figures)


def test_c55_hydrostatic_matches_table1(profile):
    assert_near_equal(hydrostatics(profile, RHO, G).c55_hydrostatic, -4.99e9, 7.4e-3)  # measured 3.7e-3


def test_centre_of_buoyancy_matches_table1(profile):
    # Geometry gives -62.07 m (as OC3's -62.065 m); Table 1 prints -61.17 m (1.5 % apart).
    assert_near_equal(hydrostatics(profile, RHO, G).cb_z, -61.17, 0.02)
    assert_near_equal(hydrostatics(profile, RHO, G).cb_z, -62.065, 2.1e-5)  # measured 1.06e-5


def test_metacentric_height_vs_table1(profile):
    # GM = z_B - z_G + I_wp/V. From the geometry: -62.07 + 89.92 + 0.011 = 27.87 m, 2.9 % below
    # Table 1's 28.7 m. Table 1's GM is consistent with its own (inconsistent) CB of -61.17 m:
    # -61.17 + 89.92 + 0.011 = 28.76 m. We compute from the geometry, so the gap stays; the
    # tolerance is 3 % and the second check pins where the difference comes from.
    hs = hydrostatics(profile, RHO, G)
    assert_near_equal(hs.metacentric_height(-89.92), 28.7, 0.03)
    assert_near_equal(-61.17 + 89.92 + hs.waterplane_inertia / hs.volume, 28.7, 0.005)


def test_tower_mass_matches_table2(design):
    t = design.turbine.tower
    tower = tower_mass_item(t.stations_z_m, t.outer_diameter_m, t.wall_thickness_m, t.material_density_kg_m3)
    # thin-walled stations against Table 2: measured 2.9e-4 (mass) and 1.24e-3 (CG, printed to 3
    # figures); held at twice the measured
    assert_near_equal(tower.mass, 249_718.0, 6e-4)
    assert_near_equal(tower.cg_z, 43.4, 2.5e-3)


def test_mass_matrix_and_gravity_stiffness_by_hand():
    items = [MassItem(2.0, -3.0, 5.0), MassItem(1.0, 4.0, 0.0)]
    m = mass_matrix(items)
    assert_near_equal(m[0, 0], 3.0, 1e-15)
    assert_near_equal(m[0, 2], 2 * -3 + 4.0, 1e-15)
    assert_near_equal(m[2, 2], 5 + 2 * 9 + 16.0, 1e-15)
    assert_near_equal(gravitational_c55(items, 10.0), -10 * (-6 + 4.0), 1e-15)


def test_cylinder_centre_of_buoyancy_is_half_draft():
    hs = hydrostatics(make_profile(np.array([2.0, 2.0]), 30.0), RHO, G)
    assert_near_equal(hs.cb_z, -15.0, 1e-12)
    assert_near_equal(hs.c55_hydrostatic, RHO * G * (np.pi * 16 / 4 - np.pi * 4 * 30 * 15), 1e-12)
