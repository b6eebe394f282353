"""AeroLookup: the table's values on the platform, and its declared partials.

Assertions here without a measurement beside them are exact identities and closed forms: their
tolerance is floating-point round-off (measured 0).
"""

import numpy as np
import openmdao.api as om
import pytest
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.components.aero_lookup import AeroLookup
from fowt_mdao.io.aero_table_file import read_aero_table
from fowt_mdao.physics.aero import lookup, rotor_force_on_platform
from fowt_mdao.physics.time_series import fft_grid

GEO = dict(hub_height=90.0, overhang=5.0, shaft_tilt_deg=5.0)
U, TI, PITCH = 13.4, 0.15, np.deg2rad(3.2)  # inside a cell of every table axis


@pytest.fixture(scope="module")
def prob(design):
    table = read_aero_table(design.turbine.aero_table)
    prob = om.Problem(reports=False)
    grid = fft_grid(table.duration, 0.05, None, 2.5)
    prob.model.add_subsystem("aero", AeroLookup(table=table, grid=grid, **GEO), promotes=["*"])
    prob.setup()
    prob.set_val("wind_speed", U)
    prob.set_val("turbulence_intensity", TI)
    prob.set_val("mean_pitch", PITCH)
    prob.run_model()
    prob.table = table
    return prob


def test_values_are_the_table_on_the_inclined_shaft(prob):
    pt = lookup(prob.table, U, TI, np.rad2deg(PITCH))
    fx, fz, my = rotor_force_on_platform(pt.thrust, pt.hub_moment, np.deg2rad(5.0) + PITCH, 90.0, 5.0)
    assert_near_equal(prob.get_val("aero_thrust"), pt.thrust, 1e-12)
    assert_near_equal(prob.get_val("dthrust_du"), pt.dthrust_du, 1e-12)
    assert_near_equal(prob.get_val("aero_force_surge"), fx, 1e-12)
    assert_near_equal(prob.get_val("aero_force_heave"), fz, 1e-12)
    assert_near_equal(prob.get_val("aero_moment_pitch"), my, 1e-12)
    amp = prob.get_val("thrust_amp_re") + 1j * prob.get_val("thrust_amp_im")
    assert_near_equal(amp[: pt.thrust_fft.size], pt.thrust_fft[: amp.size], 1e-12)


def test_partials_against_the_table_slopes(prob):
    """Inside one inclination cell the thrust is linear: the declared pitch slopes follow from the cell's ends."""
    jac = prob.compute_totals(of=["aero_thrust", "aero_force_surge"], wrt=["mean_pitch"])
    t = prob.table
    incl, deg = np.deg2rad(5.0) + PITCH, np.rad2deg(PITCH)
    ii = np.searchsorted(t.inclination_deg, deg) - 1
    t0, t1 = (lookup(t, U, TI, t.inclination_deg[k]).thrust for k in (ii, ii + 1))
    slope = (t1 - t0) / np.deg2rad(t.inclination_deg[ii + 1] - t.inclination_deg[ii])
    thrust = lookup(t, U, TI, deg).thrust
    # a forward difference of a linear function: measured 1.6e-12 (round-off), held at 3.2e-12
    assert_near_equal(jac["aero_thrust", "mean_pitch"].item(), slope, 3.2e-12)
    # surge force T(incl) cos(incl): declared forward differences (step 1e-4 rad), measured 9.3e-5,
    # the step's truncation error h f''/(2 f') on the cosine; held at 2e-4
    assert_near_equal(jac["aero_force_surge", "mean_pitch"].item(), slope * np.cos(incl) - thrust * np.sin(incl), 2e-4)
