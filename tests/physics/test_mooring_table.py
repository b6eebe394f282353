"""MooringTable: interpolated upwind-line fairlead loads vs direct MoorPy per step, signs, envelope."""

import numpy as np
import pytest

from fowt_mdao.adapters.mooring_table import (
    LineBox,
    MooringTable,
    NodeMemo,
    OutsideTableError,
)
from fowt_mdao.adapters.moorpy_statics import MoorPyMooring
from fowt_mdao.options import mooring_layout
from fowt_mdao.physics.mooring import fairlead_span_height
from fowt_mdao.physics.physics_errors import MooringError

ENV = (320.0, 1025.0, 9.80665)


def motion_record(n: int, mean_surge: float, seed: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Irregular motions: surge mean +- 3 m, heave +- 0.5 m, pitch 4 +- 2 deg (sum of random sinusoids)."""
    rng = np.random.default_rng(seed)
    t = np.arange(n) * 0.5

    def irregular(amplitude, periods):
        w = 2 * np.pi / rng.uniform(*periods, 40)
        x = np.sum(np.cos(np.outer(t, w) + rng.uniform(0, 2 * np.pi, 40)), axis=1)
        return amplitude * x / np.abs(x).max()

    surge = mean_surge + irregular(3.0, (8.0, 120.0))
    heave = irregular(0.5, (8.0, 30.0))
    pitch = np.deg2rad(4.0 + irregular(2.0, (8.0, 30.0)))
    return surge, heave, pitch


@pytest.fixture(scope="module")
def oc3(design):
    return mooring_layout(design)


@pytest.fixture(scope="module")
def direct(oc3):
    return MoorPyMooring(oc3, *ENV)


def direct_loads(mooring, surge, heave, pitch):
    """Per-step MoorPy (tension, fx towards the anchor, fz downward) of the upwind line."""
    lay = mooring.layout
    psi = lay.headings[lay.upwind_line]
    rel = np.array([lay.fairlead_radius * np.cos(psi), lay.fairlead_radius * np.sin(psi), lay.fairlead_z])
    anchor = lay.anchor_radius * np.array([np.cos(psi), np.sin(psi)])
    out = []
    for s, h, p in zip(surge, heave, pitch):
        f = mooring.state(np.array([s, h, p]))
        rot = np.array([[np.cos(p), 0.0, np.sin(p)], [0.0, 1.0, 0.0], [-np.sin(p), 0.0, np.cos(p)]])
        fairlead = rot @ rel + np.array([s, 0.0, h])
        to_anchor = (anchor - fairlead[:2]) / np.linalg.norm(anchor - fairlead[:2])
        force = f.fairlead_force[lay.upwind_line]  # of the line on the platform
        out.append([f.fairlead_tension[lay.upwind_line], force[:2] @ to_anchor, -force[2]])
    return np.array(out).T


@pytest.mark.parametrize("mean_surge", [0.0, 15.0])
def test_table_matches_direct_moorpy_per_step(oc3, direct, mean_surge):
    surge, heave, pitch = motion_record(400, mean_surge, seed=int(mean_surge) + 1)
    table = MooringTable.for_motions(oc3, *ENV, surge, heave, pitch)
    got = table(surge, heave, pitch)
    ref = direct_loads(direct, surge, heave, pitch)
    err_t = np.abs(got.tension / ref[0] - 1)
    assert err_t.max() < 5e-3  # the requirement; measured about 1e-6
    assert err_t.max() < 1e-4
    for k, comp in ((1, got.fx), (2, got.fz)):
        assert np.abs(comp - ref[k]).max() < 1e-4 * ref[0].max()
    # a line in the plane of motion sees the full surge as span change: ~11 x 7 nodes at 1 m / 0.5 m
    assert table.shape[0] * table.shape[1] <= 100 and table.build_time_s < 2.0


def test_wide_envelope_stays_accurate(oc3, direct):
    rng = np.random.default_rng(7)
    surge, heave, pitch = rng.uniform(-10, 35, 150), rng.uniform(-2, 2, 150), np.deg2rad(rng.uniform(-2, 10, 150))
    table = MooringTable.for_motions(oc3, *ENV, surge, heave, pitch)
    ref = direct_loads(direct, surge, heave, pitch)
    assert np.abs(table(surge, heave, pitch).tension / ref[0] - 1).max() < 1e-4


def test_signs_and_tension_consistency(oc3):
    surge = np.array([0.0, 10.0, 20.0])
    table = MooringTable.for_motions(oc3, *ENV, surge, np.zeros(3), np.zeros(3))
    loads = table(surge, np.zeros(3), np.zeros(3))
    # a hanging catenary pulls its fairlead towards the anchor and down
    assert np.all(loads.fx > 0) and np.all(loads.fz > 0)
    np.testing.assert_allclose(np.hypot(loads.fx, loads.fz), loads.tension, rtol=1e-6)
    # surge towards +x moves the fairlead away from the upwind anchor (on -x): tauter
    assert np.all(np.diff(loads.tension) > 0) and np.all(np.diff(loads.fx) > 0)
    assert 0.9e6 < loads.tension[0] < 1.0e6  # pretension with the reference chain's buoyancy (946 kN at rest)


def test_kinematics_match_moorpy_fairlead_position(oc3, direct):
    eta = np.array([10.0, 0.3, 0.07])
    direct.state(eta)
    line = direct._system.lineList[oc3.upwind_line]  # test-only peek at MoorPy's solved geometry
    span, z = fairlead_span_height(oc3, *eta)
    np.testing.assert_allclose(span, np.hypot(*(line.rB - line.rA)[:2]), rtol=1e-12)
    np.testing.assert_allclose(z, line.rB[2], rtol=1e-12)


def test_motions_outside_the_table_raise(oc3):
    surge, heave, pitch = motion_record(200, 0.0, seed=3)
    table = MooringTable.for_motions(oc3, *ENV, surge, heave, pitch)
    assert table.covers(surge, heave, pitch)
    assert not table.covers(surge + 5.0, heave, pitch)
    with pytest.raises(OutsideTableError, match="build a table for these motions"):
        table(surge + 5.0, heave, pitch)
    with pytest.raises(OutsideTableError):
        table(surge, heave, pitch + np.deg2rad(5.0))


def test_box_snaps_to_the_lattice_and_has_enough_nodes():
    box = LineBox.around(np.array([840.2, 840.3]), np.array([-70.0]), margin=0.5, spacing=(1.0, 0.5))
    assert box.span == (838.0, 842.0) and box.z == (-71.0, -69.0)  # widened to 5 nodes each
    # nearby records share the box, so the table and its results depend only on the current record
    assert LineBox.around(np.array([840.25]), np.array([-70.1]), 0.5, (1.0, 0.5)) == box
    with pytest.raises(ValueError, match="finite"):
        LineBox.around(np.array([np.nan]), np.array([-70.0]), 0.5, (1.0, 0.5))


def test_over_strained_node_raises_named_error(oc3):
    # 120 m surge stretches the upwind line far beyond the chain's strain limit
    with pytest.raises(MooringError, match="mooring table node"):
        MooringTable.for_motions(oc3, *ENV, np.array([120.0]), np.zeros(1), np.zeros(1))


def test_tables_sharing_a_node_memo_solve_each_node_once(oc3):
    """Cold node solves depend on the node alone: a memo's tables equal tables built on their own."""
    first = motion_record(400, 8.0, seed=5)
    second = motion_record(400, 10.0, seed=6)
    memo = NodeMemo(oc3, ENV, (1.0, 0.5))
    boxes = [MooringTable.box_for_motions(oc3, *m) for m in (first, second)]
    shared = [MooringTable(oc3, *ENV, box, memo=memo) for box in boxes]
    alone = [MooringTable(oc3, *ENV, box) for box in boxes]
    assert shared[0].solves == alone[0].solves == np.prod(alone[0].shape)
    overlap = len(
        {(i, j) for i in alone[0].span_grid for j in alone[0].z_grid}
        & {(i, j) for i in alone[1].span_grid for j in alone[1].z_grid}
    )
    assert overlap > 0
    assert shared[1].solves == np.prod(alone[1].shape) - overlap
    assert len(memo) == shared[0].solves + shared[1].solves
    for table_shared, table_alone, motions in zip(shared, alone, (first, second)):
        a, b = table_shared(*motions), table_alone(*motions)
        for name in ("tension", "fx", "fz"):
            np.testing.assert_array_equal(getattr(a, name), getattr(b, name))  # the same nodes, bit for bit


def test_a_node_memo_refuses_another_layout(oc3):
    import dataclasses

    memo = NodeMemo(dataclasses.replace(oc3, fairlead_z=oc3.fairlead_z - 1.0), ENV, (1.0, 0.5))
    box = MooringTable.box_for_motions(oc3, *motion_record(50, 8.0, seed=7))
    with pytest.raises(ValueError, match="another layout"):
        MooringTable(oc3, *ENV, box, memo=memo)
