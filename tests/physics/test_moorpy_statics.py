"""MoorPy adapter: pretension vs Table 1, restoring sign, stiffness vs finite differences, failures.

Assertions here without a measurement beside them are exact identities and closed forms: their
tolerance is floating-point round-off (measured at most 1.9e-15).
"""

import dataclasses

import numpy as np
import pytest
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.adapters.moorpy_statics import MoorPyMooring
from fowt_mdao.options import mooring_layout
from fowt_mdao.physics.mooring import MooringLayout, most_loaded_line
from fowt_mdao.physics.physics_errors import MooringError


def layout(design, **changes):
    return dataclasses.replace(mooring_layout(design), **changes)


@pytest.fixture(scope="module")
def mooring(design):
    return MoorPyMooring(layout(design), 320.0, 1025.0, 9.80665)


def _with_chain(design, ratio: float, stiffening: float = 1.0) -> MooringLayout:
    """The design's layout with another buoyancy-diameter ratio and EA scaled by ``stiffening``."""
    lay = layout(design)
    c = lay.chain
    chain = dataclasses.replace(
        c, volumetric_diameter_ratio=ratio, ea_per_d2=c.ea_per_d2 * stiffening, ea_per_d3=c.ea_per_d3 * stiffening
    )
    return dataclasses.replace(lay, chain=chain)


def test_pretension_matches_table1_with_moorpys_chain_convention(design):
    """With MoorPy's studless volume-equivalent diameter (1.8 d) the pretension at rest is Table 1's.

    Measured 860.3 kN against 859.0 kN (+0.15 %); tolerance twice that.
    """
    state = MoorPyMooring(_with_chain(design, 1.8), 320.0, 1025.0, 9.80665).state(np.zeros(3))
    assert_near_equal(state.fairlead_tension, np.full(3, 859.0e3), 0.003)


def test_pretension_scales_with_the_chain_wet_weight(design):
    """An inextensible catenary between fixed ends carries a tension proportional to its wet weight.

    With EA stiffened 1000-fold, the tension ratio between buoyancy diameters 1.0 d (the reference)
    and 1.8 d equals the wet-weight ratio 1.1037 (measured within 1e-5; tolerance 1e-4). The real
    chain's stretch lowers the ratio to 1.099.
    """
    d, rho, g = 0.07, 1025.0, 9.80665
    wet = {r: 2.0e4 * d**2 * g - rho * g * np.pi / 4.0 * (r * d) ** 2 for r in (1.0, 1.8)}
    t = {r: MoorPyMooring(_with_chain(design, r, 1e3), 320.0, rho, g).state(np.zeros(3)).fairlead_tension for r in wet}
    assert_near_equal(t[1.0] / t[1.8], np.full(3, wet[1.0] / wet[1.8]), 1e-5)  # measured 4.6e-6


def test_surge_offset_is_restored_and_loads_the_upwind_lines(mooring, design):
    """OC3's layout: a downwind offset loads lines 2 and 3 (anchors at +-60 deg to -x) equally; line 2 is picked."""
    state = mooring.state(np.array([10.0, 0.0, 0.0]))
    assert state.force[0] < 0
    t = state.fairlead_tension
    # an identity: round-off alone (measured below 1e-14)
    assert_near_equal(t[1], t[2], 1e-12)
    assert t[1] > t[0]
    assert most_loaded_line(t, tuple(design.mooring.line_headings_deg)) == 1


def test_in_plane_layout_loads_its_upwind_line(design):
    """The in-plane layout (line 1 directly upwind) is supported: line 1 carries the largest tension."""
    lay = dataclasses.replace(layout(design), headings_deg=(180.0, 300.0, 60.0))
    t = MoorPyMooring(lay, 320.0, 1025.0, 9.80665).state(np.array([10.0, 0.0, 0.0])).fairlead_tension
    assert t[0] > t[1] and most_loaded_line(t, lay.headings_deg) == 0


def test_stiffness_matches_central_differences(mooring):
    eta0, h = np.array([5.0, -0.3, 0.02]), np.array([0.05, 0.05, 0.0005])
    k = mooring.state(eta0).stiffness
    for j in range(3):
        dp, dm = eta0.copy(), eta0.copy()
        dp[j] += h[j]
        dm[j] -= h[j]
        col = -(mooring.state(dp).force - mooring.state(dm).force) / (2 * h[j])
        assert_near_equal(k[:, j], col, 3e-6)  # central differences' truncation: measured 1.4e-6


@pytest.mark.parametrize("eta", [[120.0, 0.0, 0.0], [0.0, -300.0, 0.0]])
def test_unphysical_offsets_raise_named_error(mooring, eta):
    # 120 m surge stretches the upwind lines far beyond chain strain; -300 m heave puts the
    # fairleads on the seabed. MoorPy returns numbers for both; the adapter must refuse them.
    with pytest.raises(MooringError):
        mooring.state(np.array(eta))
