"""Property-based physics invariants: hydrostatics of random spars, Miner damage monotone in stress."""

import numpy as np
import pytest

pytest.importorskip("hypothesis")
from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from fowt_mdao.physics.fatigue import SN_CURVES, miner_damage  # noqa: E402
from fowt_mdao.physics.hydrostatics import MassItem, hydrostatics, restoring_matrix  # noqa: E402
from fowt_mdao.physics.spar_geometry import make_profile  # noqa: E402

RHO, G = 1025.0, 9.80665
spars = st.tuples(
    st.floats(75.0, 120.0),  # draft
    st.lists(st.floats(3.0, 9.0), min_size=9, max_size=9),  # radii keel -> waterline (Table 5 range)
)


@settings(max_examples=200, deadline=None)
@given(spar=spars)
def test_hydrostatics_of_any_spar(spar):
    """V, A_wp, C33 positive; CB between keel and waterline; C33 = rho g pi r_wl^2 exactly."""
    draft, radii = spar
    hs = hydrostatics(make_profile(np.array(radii), draft), RHO, G)
    assert hs.volume > 0 and hs.waterplane_area > 0 and hs.c33 > 0
    assert -draft < hs.cb_z < 0
    assert np.isclose(hs.c33, RHO * G * np.pi * radii[-1] ** 2, rtol=1e-12)
    assert np.pi * min(radii) ** 2 * draft * (1 - 1e-9) <= hs.volume <= np.pi * max(radii) ** 2 * draft * (1 + 1e-9)


@settings(max_examples=200, deadline=None)
@given(spar=spars, depth_fraction=st.floats(0.55, 0.95))
def test_ballast_below_buoyancy_is_stable(spar, depth_fraction):
    """A freely floating spar whose CG lies below its CB has positive pitch restoring (C55 > 0)."""
    draft, radii = spar
    hs = hydrostatics(make_profile(np.array(radii), draft), RHO, G)
    cg_z = min(hs.cb_z - 1e-3, -depth_fraction * draft)
    c = restoring_matrix(hs, [MassItem(mass=RHO * hs.volume, cg_z=cg_z)], G)
    assert c[1, 1] > 0 and c[2, 2] > 0


@settings(max_examples=200, deadline=None)
@given(
    ranges=st.lists(st.floats(0.1, 500.0), min_size=1, max_size=30),
    counts=st.lists(st.sampled_from([0.5, 1.0, 2.0, 10.0]), min_size=30, max_size=30),
    factor=st.floats(1.0001, 3.0),
    curve=st.sampled_from(sorted(SN_CURVES)),
)
def test_damage_monotone_in_stress(ranges, counts, factor, curve):
    """Scaling every stress range by k > 1 scales Miner damage by k^m (> 1) for every S-N curve."""
    r, n = np.array(ranges), np.array(counts[: len(ranges)])
    sn = SN_CURVES[curve]
    d1, d2 = miner_damage(r, n, sn), miner_damage(factor * r, n, sn)
    assert d2 > d1 > 0
    assert np.isclose(d2 / d1, factor**sn.m, rtol=1e-9)
