"""Aero table: lookup, range errors, Fourier amplitudes, the precompute (tiny grid) and its resume.

Assertions here without a measurement beside them are exact identities and closed forms: their
tolerance is floating-point round-off (measured at most 1.2e-15).
"""

import numpy as np
import pytest
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.physics.aero import (
    AeroTable,
    AeroTableRangeError,
    aero_damping_matrix,
    fourier_amplitudes,
    lookup,
    rotor_force_on_platform,
)
from fowt_mdao.physics.time_series import fft_grid, synthesize


def _table() -> AeroTable:
    u, ti, inc = np.array([8.0, 10.0, 12.0]), np.array([0.1, 0.2]), np.array([0.0, 10.0])
    thrust = 1e3 * (u[:, None] ** 2) * np.cos(np.deg2rad(inc))[None, :]
    fft = np.ones((3, 2, 2, 5), dtype=complex) * (u[:, None, None, None] * ti[None, :, None, None])
    return AeroTable(
        wind_speed=u,
        turbulence_intensity=ti,
        inclination_deg=inc,
        rotor_speed_rpm=u,
        pitch_deg=np.zeros(3),
        thrust=thrust,
        hub_moment=thrust * 0.01,
        power=thrust * u[:, None],
        dthrust_du=2e3 * u[:, None] * np.ones((1, 2)),
        thrust_fft=fft,
        duration=100.0,
        provenance="{}",
    )


def test_lookup_is_multilinear_and_exact_on_nodes():
    t = _table()
    p = lookup(t, 10.0, 0.2, 0.0)
    assert_near_equal(p.thrust, 1e5, 1e-12)
    q = lookup(t, 9.0, 0.15, 5.0)
    assert_near_equal(q.thrust, 0.5 * (64e3 + 100e3) * 0.5 * (1 + np.cos(np.deg2rad(10))), 1e-12)
    assert_near_equal(q.thrust_fft.real, np.full(5, 9.0 * 0.15), 1e-12)


@pytest.mark.parametrize(("u", "ti"), [(7.9, 0.15), (12.1, 0.15), (10.0, 0.05), (10.0, 0.25)])
def test_lookup_outside_the_grid_raises(u, ti):
    with pytest.raises(AeroTableRangeError, match="outside the aero table range"):
        lookup(_table(), u, ti, 0.0)


def test_fourier_amplitudes_round_trip_through_the_synthesis():
    grid = fft_grid(200.0, 0.5, 0.0, np.pi / 0.5 * 0.999)
    x = 3.0 + np.cos(2 * np.pi * 5 / 200 * grid.time + 0.4) + 0.5 * np.sin(2 * np.pi * 17 / 200 * grid.time)
    amps = fourier_amplitudes(x, grid.k_hi - 1)
    # an identity: round-off alone (measured below 1e-14)
    assert_near_equal(amps[4], np.exp(0.4j), 1e-12)
    # an identity: round-off alone (measured below 1e-14)
    assert_near_equal(synthesize(grid, amps[grid.k_lo - 1 :]) + 3.0, x, 1e-12)


def test_rotor_force_geometry():
    fx, fz, my = rotor_force_on_platform(1e6, 2e6, np.deg2rad(5.0), 90.0, 5.0)
    assert_near_equal([fx, fz], [1e6 * np.cos(np.deg2rad(5)), -1e6 * np.sin(np.deg2rad(5))], 1e-12)
    assert_near_equal(my, 90 * fx + 5 * fz + 2e6, 1e-12)
    b = aero_damping_matrix(5e4, 0.0, 90.0)
    assert_near_equal(b[[0, 0, 2], [0, 2, 2]], [5e4, 5e4 * 90, 5e4 * 8100], 1e-12)


def test_precompute_tiny_grid_and_resume(tmp_path):
    pytest.importorskip("pyconturb")
    pytest.importorskip("wisdem")
    from pathlib import Path

    from fowt_mdao.config import load_rotor
    from fowt_mdao.io.aero_table_file import provenance, read_aero_table
    from fowt_mdao.workflows.aero_precompute import precompute

    rotor = load_rotor(Path(__file__).resolve().parents[2] / "inputs" / "nrel5mw_rotor.yaml")
    kw = dict(
        hub_height=90.0,
        wind=(8.0, 14.0),
        tis=(0.12, 0.16),
        incls=(0.0, 5.0),
        duration=600.0,
        dt=0.5,
        n_grid=3,
        progress=False,
    )
    table = precompute(rotor, tmp_path / "t.npz", tmp_path / "work", **kw)
    shards = sorted((tmp_path / "work").glob("shard_*.npz"))
    assert len(shards) == 2
    stamp = [s.stat().st_mtime_ns for s in shards]
    again = precompute(rotor, tmp_path / "t2.npz", tmp_path / "work", **kw)  # resumes: shards reused, not rewritten
    assert [s.stat().st_mtime_ns for s in shards] == stamp
    assert np.array_equal(again.thrust_fft, table.thrust_fft)
    loaded = read_aero_table(tmp_path / "t.npz")
    assert provenance(loaded)["seed"] == 1 and "pyconturb" in provenance(loaded)["versions"]
    assert loaded.thrust_fft.shape == (2, 2, 2, 300)
    # region 3 at 14 m/s: pitch > 0; thrust falls with inclination; higher TI -> larger thrust fluctuation
    assert loaded.pitch_deg[1] > 5.0 and np.all(loaded.thrust[:, 1] < loaded.thrust[:, 0])
    std = np.sqrt(0.5 * np.sum(np.abs(loaded.thrust_fft) ** 2, axis=-1))
    assert np.all(std[:, 1] > std[:, 0])
    # quasi-steady and nearly linear in the wind fluctuation: thrust std scales with TI (0.16 / 0.12);
    # the thrust curve's curvature leaves 5.5e-3, held at twice that
    assert_near_equal(std[:, 1] / std[:, 0], np.full((2, 2), 0.16 / 0.12), 1.1e-2)
