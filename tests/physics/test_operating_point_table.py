"""Operating point from the rotor file's control look-up table, and the shipped aero table built with it."""

from pathlib import Path

import numpy as np
import pytest

from fowt_mdao.config import load_rotor
from fowt_mdao.io.aero_table_file import provenance, read_aero_table
from fowt_mdao.physics.operating_schedule import table_operating_point

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def ops():
    return load_rotor(ROOT / "inputs" / "nrel5mw_rotor.yaml").operating_points


def _point(ops, u):
    return table_operating_point(u, ops.wind_speed_m_s, ops.rotor_speed_rpm, ops.pitch_deg)


def test_the_rotor_file_chooses_the_table():
    assert load_rotor(ROOT / "inputs" / "nrel5mw_rotor.yaml").control.operating_point == "table"


def test_table_rows_are_reproduced_exactly(ops):
    for u, rpm, pitch in zip(ops.wind_speed_m_s, ops.rotor_speed_rpm, ops.pitch_deg, strict=True):
        op = _point(ops, u)
        assert (op.wind_speed, op.rotor_speed_rpm, op.pitch_deg) == (u, rpm, pitch)
        assert op.region == (2 if pitch == 0.0 else 3)


def test_linear_between_rows(ops):
    op = _point(ops, 15.1)  # the reference verification's above-rated wind speed
    assert op.pitch_deg == pytest.approx(10.46 + 0.1 * (12.06 - 10.46), abs=1e-12)
    assert op.rotor_speed_rpm == pytest.approx(12.1 + 0.1 * (12.09 - 12.1), abs=1e-12)
    assert op.region == 3
    mid = table_operating_point(1.5, [1.0, 2.0], [10.0, 12.0], [0.0, 4.0])
    assert (mid.rotor_speed_rpm, mid.pitch_deg, mid.region) == (11.0, 2.0, 3)


def test_rated_point_of_the_definition(ops):
    op = _point(ops, 11.4)
    assert (op.rotor_speed_rpm, op.pitch_deg, op.region) == (12.1, 0.0, 2)


@pytest.mark.parametrize("u", [2.99, 24.01, 25.0])
def test_outside_the_table_is_reported_as_none(ops, u):
    assert _point(ops, u) is None


def test_bad_tables_raise():
    with pytest.raises(ValueError, match="strictly increase"):
        table_operating_point(5.0, [3.0, 6.0, 6.0], [7.0, 8.0, 9.0], [0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="same length"):
        table_operating_point(5.0, [3.0, 6.0], [7.0, 8.0, 9.0], [0.0, 0.0])


def test_shipped_aero_table_uses_the_table(ops):
    table = read_aero_table(ROOT / "fowt_mdao" / "data" / "aero_nrel5mw.npz")
    prov = provenance(table)
    assert prov["operating_point"] == "table"
    source = dict(zip(table.wind_speed.tolist(), prov["operating_point_source"], strict=True))
    inside = (table.wind_speed >= ops.wind_speed_m_s[0]) & (table.wind_speed <= ops.wind_speed_m_s[-1])
    assert [source[u] for u in table.wind_speed[inside]] == ["table"] * int(inside.sum())
    assert [source[u] for u in table.wind_speed[~inside]] == ["solved"] * int((~inside).sum())
    for u, pitch in ((15.0, 10.46), (16.0, 12.06)):
        k = int(np.flatnonzero(table.wind_speed == u)[0])
        assert abs(table.pitch_deg[k] - pitch) < 1e-9
        assert abs(table.rotor_speed_rpm[k] - np.interp(u, ops.wind_speed_m_s, ops.rotor_speed_rpm)) < 1e-9


def test_the_shard_cache_key_holds_the_choice(tmp_path, monkeypatch):
    pytest.importorskip("wisdem")
    from fowt_mdao.workflows import aero_precompute

    calls = []

    def fake_shard(rotor, lim, u, tis, incls, settings):  # stands in for the turbulence box
        op, source = aero_precompute.operating_point_of(rotor, lim, u, settings["operating_point"])
        calls.append((u, settings["operating_point"]))
        zeros = np.zeros(len(incls))
        return dict(
            rotor_speed_rpm=op.rotor_speed_rpm,
            pitch_deg=op.pitch_deg,
            operating_point_source=source,
            thrust_fft=np.zeros((len(tis), len(incls), 3), complex),
            thrust=zeros,
            hub_moment=zeros,
            power=zeros,
            dthrust_du=zeros,
        )

    monkeypatch.setattr(aero_precompute, "_shard", fake_shard)
    rotor = load_rotor(ROOT / "inputs" / "nrel5mw_rotor.yaml")
    kw = dict(hub_height=90.0, wind=(15.0, 25.0), tis=(0.14,), incls=(0.0,), duration=6.0, progress=False)
    table = aero_precompute.precompute(rotor, tmp_path / "t.npz", tmp_path / "work", **kw)
    aero_precompute.precompute(rotor, tmp_path / "t.npz", tmp_path / "work", **kw)  # reused
    solved = aero_precompute.precompute(rotor, tmp_path / "s.npz", tmp_path / "work", operating_point="solved", **kw)
    assert calls == [(15.0, "table"), (25.0, "table"), (15.0, "solved"), (25.0, "solved")]
    prov, prov_solved = provenance(read_aero_table(tmp_path / "t.npz")), provenance(solved)
    assert (prov["operating_point"], prov["operating_point_source"]) == ("table", ["table", "solved"])
    assert (prov_solved["operating_point"], prov_solved["operating_point_source"]) == ("solved", ["solved", "solved"])
    assert table.pitch_deg[0] == 10.46 and solved.pitch_deg[0] != 10.46
    assert table.pitch_deg[1] == solved.pitch_deg[1]  # 25 m/s: the solved schedule in both
    with pytest.raises(ValueError, match="'table' or 'solved'"):
        aero_precompute.precompute(rotor, tmp_path / "b.npz", tmp_path / "work", operating_point="bogus", **kw)
