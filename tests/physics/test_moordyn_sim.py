"""MoorDyn adapter: static pretension vs MoorPy, quasi-static limit, wave-frequency dynamics, blow-up.

Assertions here without a measurement beside them are exact identities and closed forms: their
tolerance is floating-point round-off (measured at most 8.8e-17).
"""

import dataclasses

import numpy as np
import pytest
from openmdao.utils.assert_utils import assert_near_equal

pytest.importorskip("moordyn")

from fowt_mdao.adapters.moordyn_sim import MoorDynError, simulate_fairlead_loads  # noqa: E402
from fowt_mdao.adapters.mooring_table import MooringTable  # noqa: E402
from fowt_mdao.adapters.moorpy_statics import MoorPyMooring  # noqa: E402
from fowt_mdao.options import mooring_layout  # noqa: E402
from fowt_mdao.physics.mooring import fairlead_positions, fairlead_span_height  # noqa: E402
from fowt_mdao.physics.physics_errors import MooringError  # noqa: E402

ENV = (320.0, 1025.0, 9.80665)


@pytest.fixture(scope="module")
def lay(design):
    return mooring_layout(design)


@pytest.fixture(scope="module")
def chain(design):
    return design.mooring.chain.model_dump()


def quasi_static(lay, surge, heave, pitch):
    return MooringTable.for_motions(lay, *ENV, surge, heave, pitch)(surge, heave, pitch)


def test_fairlead_kinematics_match_the_table_mapping(lay):
    rng = np.random.default_rng(0)
    surge, heave, pitch = rng.normal(0, 5, 50), rng.normal(0, 1, 50), rng.normal(0, 0.05, 50)
    for line in range(3):
        pos = fairlead_positions(lay, surge, heave, pitch, line)
        psi = lay.headings[line]
        anchor = lay.anchor_radius * np.array([np.cos(psi), np.sin(psi)])
        span, z = fairlead_span_height(lay, surge, heave, pitch, line)
        assert_near_equal(np.hypot(*(anchor[:, None] - pos[:, :2].T)), span, 1e-12)
        assert_near_equal(pos[:, 2], z, 1e-12)


def test_static_tension_settles_at_moorpy_pretension(lay, chain):
    # 60 s at rest after MoorDyn's initial equilibrium; every line within 1 % of MoorPy (860.3 kN).
    # Measured: -0.15 % on each line (20 segments), drift over the minute 1.4 N.
    expected = MoorPyMooring(lay, *ENV).state(np.zeros(3)).fairlead_tension
    t = np.arange(0.0, 60.0 + 1e-9, 0.1)
    zero = np.zeros_like(t)
    for line in range(3):
        loads = simulate_fairlead_loads(lay, *ENV, t, zero, zero, zero, chain, line=line)
        # measured at most 1.32e-3, held at twice that
        assert_near_equal(loads.tension[t > 50.0], np.full((t > 50.0).sum(), expected[line]), 2.7e-3)
        assert np.ptp(loads.tension) < 1e-4 * expected[line]
        assert_near_equal(loads.tension, np.hypot(loads.fx, loads.fz), 1e-12)
        assert np.all(loads.fx > 0) and np.all(loads.fz > 0)  # pulled towards the anchor and down


def test_slow_surge_is_quasi_static(lay, chain):
    # Surge 5 m at 600 s period, starting at rest at +5 m, on the in-plane layout (line 1 directly
    # upwind): MoorDyn tracks MoorPy within 2 % (measured 0.2 % in tension, fx and fz).
    lay = dataclasses.replace(lay, headings_deg=(180.0, 300.0, 60.0))
    t = np.arange(0.0, 600.0 + 1e-9, 0.5)
    surge, zero = 5.0 * np.cos(2 * np.pi * t / 600.0), np.zeros_like(t)
    loads = simulate_fairlead_loads(lay, *ENV, t, surge, zero, zero, chain)
    ref = quasi_static(lay, surge, zero, zero)
    assert loads.line == lay.upwind_line
    for name in ("tension", "fx", "fz"):
        # measured at most 1.54e-3 (line drag at the 600 s period), held at twice that
        assert_near_equal(getattr(loads, name), getattr(ref, name), 3.1e-3)
    assert np.ptp(ref.tension) > 150e3  # the check is not trivially satisfied


def test_wave_frequency_motion_amplifies_tension(lay, chain):
    # 10 s surge 1 m + heave 0.5 m (ramped in over 20 s) on line 2 of OC3's layout: the drag-loaded
    # chain cannot follow quasi-statically. Measured std ratio dynamic / quasi-static 2.98 (34.5 kN
    # vs 11.6 kN), mean -0.15 %. Held: a ratio above 2 (the dynamics at least double the std) and
    # the mean within 0.3 %.
    t = np.arange(0.0, 120.0 + 1e-9, 0.05)
    ramp = np.clip(t / 20.0, 0.0, 1.0) ** 2
    wave = np.sin(2 * np.pi * t / 10.0) * ramp
    surge, heave, pitch = 1.0 * wave, 0.5 * wave, np.zeros_like(t)
    loads = simulate_fairlead_loads(lay, *ENV, t, surge, heave, pitch, chain)
    ref = quasi_static(lay, surge, heave, pitch)
    steady = t > 60.0
    ratio = loads.tension[steady].std() / ref.tension[steady].std()
    assert ratio > 2.0, ratio
    assert_near_equal(loads.tension[steady].mean(), ref.tension[steady].mean(), 0.003)


def test_absurd_motion_raises_named_error(lay, chain):
    t = np.arange(0.0, 5.0 + 1e-9, 0.05)
    surge, zero = np.where(t > 1.0, 200.0, 0.0), np.zeros_like(t)
    with pytest.raises(MoorDynError, match="blew up|integration failed") as info:
        simulate_fairlead_loads(lay, *ENV, t, surge, zero, zero, chain)
    assert isinstance(info.value, MooringError)


def test_malformed_records_are_input_errors(lay, chain):
    t = np.arange(5.0)
    with pytest.raises(ValueError, match="strictly increasing"):
        simulate_fairlead_loads(lay, *ENV, t[::-1], t, t, t, chain)
    with pytest.raises(ValueError, match="missing"):
        simulate_fairlead_loads(lay, *ENV, t, t, t, t, {"normal_drag_coefficient": 1.0})
