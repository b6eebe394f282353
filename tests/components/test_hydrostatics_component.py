"""SparHydrostatics: closed-form cylinder values and complex-step partials on the OC3 hull.

Assertions here without a measurement beside them are exact identities and closed forms: their
tolerance is floating-point round-off (measured 0).
"""

import numpy as np
import openmdao.api as om
import pytest
from openmdao.utils.assert_utils import assert_check_partials, assert_near_equal

from fowt_mdao.components.spar_hydrostatics import SparHydrostatics
from fowt_mdao.options import design_values, hydrostatics_options

RHO, G = 1025.0, 9.80665


def problem(n_hull: int, n_tower: int, **kwargs) -> om.Problem:
    prob = om.Problem(reports=False)
    comp = SparHydrostatics(n_hull=n_hull, n_tower=n_tower, rho=RHO, g=G, **kwargs)
    prob.model.add_subsystem("h", comp, promotes=["*"])
    prob.setup(force_alloc_complex=True)
    return prob


def test_cylinder_against_closed_form():
    """A 120 m deep, 9.4 m wide cylinder with point masses: V, z_B, C33, C55, mass matrix by hand."""
    prob = problem(3, 2)
    draft, r = 120.0, 4.7
    prob.set_val("hull_stations_z", [-draft, -draft / 2, 0.0])
    prob.set_val("hull_radii", [r, r, r])
    prob.set_val("platform_mass", 7.0e6)
    prob.set_val("platform_cg_z", -90.0)
    prob.set_val("platform_pitch_inertia", 4.0e9)
    prob.set_val("rna_mass", 3.5e5)
    prob.set_val("rna_cg_x", -0.4)
    prob.set_val("rna_cg_z", 90.0)
    prob.set_val("tower_stations_z", [10.0, 87.6])
    prob.set_val("tower_outer_diameter", [6.0, 6.0])
    prob.set_val("tower_wall_thickness", [0.03, 0.03])
    prob.run_model()
    vol, awp = np.pi * r**2 * draft, np.pi * r**2
    iwp = np.pi * r**4 / 4.0
    tower_mass = 7850.0 * np.pi * (3.0**2 - 2.97**2) * 77.6
    tower_cg = (10.0 + 87.6) / 2.0
    assert_near_equal(prob.get_val("displaced_volume"), vol, 1e-12)
    assert_near_equal(prob.get_val("cb_z"), -draft / 2.0, 1e-12)
    assert_near_equal(prob.get_val("c33"), RHO * G * awp, 1e-12)
    assert_near_equal(prob.get_val("c55_hydrostatic"), RHO * G * (iwp - vol * draft / 2.0), 1e-12)
    assert_near_equal(prob.get_val("tower_mass"), tower_mass, 1e-12)
    assert_near_equal(prob.get_val("tower_cg_z"), tower_cg, 1e-12)
    total = 7.0e6 + tower_mass + 3.5e5
    moment = 7.0e6 * -90.0 + tower_mass * tower_cg + 3.5e5 * 90.0
    assert_near_equal(prob.get_val("m11"), total, 1e-12)
    assert_near_equal(prob.get_val("m15"), moment, 1e-12)
    assert_near_equal(prob.get_val("c55_gravitational"), -G * moment, 1e-12)
    assert_near_equal(prob.get_val("net_buoyancy"), RHO * G * vol - G * total, 1e-12)
    assert_near_equal(prob.get_val("weight_moment_pitch"), G * 3.5e5 * -0.4, 1e-12)
    assert_near_equal(prob.get_val("metacentric_height"), -draft / 2.0 + 90.0 + iwp / vol, 1e-12)


def test_partials_on_the_reference_design(design):
    prob = problem(**{k: v for k, v in hydrostatics_options(design).items() if k.startswith("n_")})
    for name, (value, units) in design_values(design).items():
        if name in prob.model.h._var_rel_names["input"]:
            prob.set_val(name, value, units=units)
    prob.run_model()
    data = prob.check_partials(method="fd", form="central", step=1e-6, step_calc="rel_avg", out_stream=None)
    # cs against central differences: measured relative error at most 3.6e-7 (m55 against the
    # tower diameter: the differences' round-off on entries of 1e6-1e10), held at 5e-7
    assert_check_partials(data, atol=1e-3, rtol=5e-7)


@pytest.mark.parametrize("name", ["hull_radii", "hull_stations_z", "tower_stations_z"])
def test_geometry_derivatives_are_nonzero(design, name):
    """The cs partials see geometry: no silent float() cast drops the complex step."""
    prob = problem(**{k: v for k, v in hydrostatics_options(design).items() if k.startswith("n_")})
    for key, (value, units) in design_values(design).items():
        if key in prob.model.h._var_rel_names["input"]:
            prob.set_val(key, value, units=units)
    prob.run_model()
    jac = prob.compute_totals(of=["c55_total"], wrt=[name])
    assert np.abs(jac["c55_total", name]).max() > 0.0
