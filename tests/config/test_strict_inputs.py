"""Encodings, non-finite numbers, duplicate keys, documents that are not mappings, impossible sea states.

Each is exit 2 with one line naming the file, the key, the value (at most about 80 characters) and
what is allowed, and nothing written.
"""

from pathlib import Path

import pytest
import yaml

from fowt_mdao.cli import main

ROOT = Path(__file__).resolve().parents[2]
DESIGN = ROOT / "inputs" / "oc3_reference.yaml"


def _hydro(tmp_path: Path, capsys, path: Path) -> str:
    out = tmp_path / "h.json"
    assert main(["hydro", str(path), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and err.count("\n") == 1 and str(path) in err
    assert not out.exists()
    return err


def _run(tmp_path: Path, capsys, cases: dict) -> str:
    path = tmp_path / "cases.yaml"
    path.write_text(yaml.safe_dump({"name": "t", "cases": cases}))
    out = tmp_path / "out"
    assert main(["run", str(path), "--design", str(DESIGN), "--out", str(out)]) == 2
    err = capsys.readouterr().err
    assert "Traceback" not in err and err.count("\n") == 1 and str(path) in err
    assert not (out / "summary.json").exists()
    return err


def test_a_file_that_is_not_utf8(tmp_path, capsys):
    path = tmp_path / "latin1.yaml"
    path.write_bytes(DESIGN.read_bytes().replace(b"name: OC3", "name: Océ".encode("latin-1"), 1))
    err = _hydro(tmp_path, capsys, path)
    assert "byte 0xe9 on line" in err and "UTF-8" in err


@pytest.mark.parametrize("value", [".inf", "-.inf", ".nan", "1e999"])
def test_a_non_finite_number_anywhere(tmp_path, capsys, value):
    path = tmp_path / "d.yaml"
    path.write_text(DESIGN.read_text().replace("mass_kg: 7.47e6", f"mass_kg: {value}", 1))
    err = _hydro(tmp_path, capsys, path)
    assert "platform.mass_kg" in err and "finite number" in err


def test_a_non_finite_number_in_a_list(tmp_path, capsys):
    path = tmp_path / "d.yaml"
    path.write_text(DESIGN.read_text().replace("radii_m: [4.7, 4.7, 3.25, 3.25]", "radii_m: [4.7, .nan, 3.25, 3.25]"))
    assert "platform.hull.radii_m[1]" in _hydro(tmp_path, capsys, path)


def test_a_key_written_twice(tmp_path, capsys):
    path = tmp_path / "d.yaml"
    path.write_text(DESIGN.read_text().replace("  cg_z_m: -89.92", "  cg_z_m: -89.92\n  cg_z_m: -80.0", 1))
    err = _hydro(tmp_path, capsys, path)
    assert "cg_z_m" in err and "key written twice (lines" in err


def test_a_document_that_is_not_a_mapping_is_not_echoed(tmp_path, capsys):
    path = tmp_path / "text.yaml"
    path.write_text("just a long sentence " * 200)
    err = _hydro(tmp_path, capsys, path)
    assert "must be a mapping" in err and len(err) < 400


@pytest.mark.parametrize(
    ("case", "key", "hint"),
    [
        ({"hs_m": 40.0, "tp_s": 8.0}, "cases.x.hs_m", "breaking limit, 1/7 of the peak wavelength (99.9 m"),
        ({"hs_m": 1.0, "tp_s": 4000.0}, "cases.x.tp_s", "must lie in the response band"),
        ({"hs_m": 1.0, "tp_s": 2.0}, "cases.x.tp_s", "must lie in the response band"),
        ({"wind_speed_m_s": 30.0, "turbulence_intensity": 0.14}, "cases.x.wind_speed_m_s", "aero table range"),
    ],
)
def test_physically_impossible_conditions(tmp_path, capsys, case, key, hint):
    err = _run(tmp_path, capsys, {"x": case})
    assert key in err and hint in err


def test_the_steepest_allowed_sea_runs_the_check(design):
    """Hs exactly at 1/7 of the 8 s deep-water wavelength (99.9 m) passes; 1 % above fails."""
    from fowt_mdao.config import InputError
    from fowt_mdao.config.schema import Case
    from fowt_mdao.model import check_sea_states

    check_sea_states(design, {"x": Case(hs_m=99.9 / 7 * 0.999, tp_s=8.0)})
    with pytest.raises(InputError, match="at most 14.27 m"):
        check_sea_states(design, {"x": Case(hs_m=99.9 / 7 * 1.01, tp_s=8.0)})
