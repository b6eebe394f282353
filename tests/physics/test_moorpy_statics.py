"""MoorPy adapter: pretension vs Table 1, restoring sign, stiffness vs finite differences, failures."""

import numpy as np
import pytest
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.adapters.moorpy_statics import MoorPyMooring
from fowt_mdao.groups.c1 import mooring_options
from fowt_mdao.physics.errors import MooringError
from fowt_mdao.physics.mooring import MooringLayout


def layout(design, **changes):
    m = design.mooring
    base = dict(
        headings_deg=tuple(m.line_headings_deg),
        fairlead_radius=m.fairlead_radius_m,
        fairlead_z=m.fairlead_z_m,
        anchor_radius=m.anchor_radius_m,
        anchor_z=m.anchor_z_m,
        unstretched_length=m.unstretched_length_m,
        nominal_diameter=m.chain.nominal_diameter_m,
        chain=mooring_options(design)["chain"],
    )
    return MooringLayout(**(base | changes))


@pytest.fixture(scope="module")
def mooring(design):
    return MoorPyMooring(layout(design), 320.0, 1025.0, 9.80665)


def test_pretension_matches_table1(mooring):
    assert_near_equal(mooring.state(np.zeros(3)).fairlead_tension, np.full(3, 859.0e3), 0.03)


def test_surge_offset_is_restored_and_loads_the_upwind_line(mooring, design):
    state = mooring.state(np.array([10.0, 0.0, 0.0]))
    assert state.force[0] < 0
    up = layout(design).upwind_line
    assert up == 0 and state.fairlead_tension[up] == state.fairlead_tension.max()  # line 1 anchors on -x


def test_stiffness_matches_central_differences(mooring):
    eta0, h = np.array([5.0, -0.3, 0.02]), np.array([0.05, 0.05, 0.0005])
    k = mooring.state(eta0).stiffness
    for j in range(3):
        dp, dm = eta0.copy(), eta0.copy()
        dp[j] += h[j]
        dm[j] -= h[j]
        col = -(mooring.state(dp).force - mooring.state(dm).force) / (2 * h[j])
        assert_near_equal(k[:, j], col, 5e-3)


@pytest.mark.parametrize("eta", [[120.0, 0.0, 0.0], [0.0, -300.0, 0.0]])
def test_unphysical_offsets_raise_named_error(mooring, eta):
    # 120 m surge stretches the upwind lines far beyond chain strain; -300 m heave puts the
    # fairleads on the seabed. MoorPy returns numbers for both; the adapter must refuse them.
    with pytest.raises(MooringError):
        mooring.state(np.array(eta))
