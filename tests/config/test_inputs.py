"""Bad input gives exit code 2 and one message naming file, key, value and what is allowed."""

from pathlib import Path

import pytest
import yaml

from fowt_mdao.cli import main

ROOT = Path(__file__).resolve().parents[2]


def _write(tmp_path: Path, name: str, data) -> Path:
    path = tmp_path / name
    path.write_text(yaml.safe_dump(data) if not isinstance(data, str) else data)
    return path


def _design(**edits):
    data = yaml.safe_load((ROOT / "inputs" / "oc3_reference.yaml").read_text())
    for dotted, value in edits.items():
        node, keys = data, dotted.split(".")
        for k in keys[:-1]:
            node = node[k]
        if value is KeyError:
            del node[keys[-1]]
        else:
            node[keys[-1]] = value
    return data


CASES = [
    ({"platform.hull.draft_m": -120.0}, "platform.hull.draft_m", "greater than 0"),
    ({"platform.hull.radii_m": [4.7, -4.7, 3.25, 3.25]}, "platform.hull.radii_m", "> 0"),
    ({"platform.mass_kg": "heavy"}, "platform.mass_kg", "valid number"),
    ({"platform.colour": "red"}, "platform.colour", "unknown key"),
    ({"mooring.fairlead_z_m": 5.0}, "mooring.fairlead_z_m", "below the waterline"),
    ({"mooring.fairlead_z_m": -130.0}, "mooring.fairlead_z_m", "above the keel"),
    ({"mooring.chain": KeyError}, "mooring.chain", "missing"),
    ({"mooring.anchor_z_m": -300.0}, "mooring.anchor_z_m", "seabed"),
    ({"turbine.tower.wall_thickness_m": [0.027] * 3}, "turbine.tower.wall_thickness_m", "11 values"),
]


@pytest.mark.parametrize(("edits", "key", "hint"), CASES)
def test_bad_design_gives_exit_2_and_one_clear_message(tmp_path, capsys, edits, key, hint):
    path = _write(tmp_path, "bad.yaml", _design(**edits))
    assert main(["hydro", str(path), "--out", str(tmp_path / "h.json")]) == 2
    err = capsys.readouterr().err
    assert str(path) in err and key in err and hint in err
    assert "Traceback" not in err and err.count("\n") == 1
    assert not (tmp_path / "h.json").exists()


@pytest.mark.parametrize(
    ("case", "key", "hint"),
    [
        ({"hs_m": 0.0, "tp_s": 8.0}, "cases.x.hs_m", "greater than 0"),
        ({"hs_m": 1.0}, "cases.x.tp_s", "together"),
        ({"description": "calm"}, "cases.x", "needs waves"),
        ({"hs_m": 1.0, "tp_s": 8.0, "wind": 3}, "cases.x.wind", "allowed keys here: description, hs_m"),
    ],
)
def test_bad_cases_give_exit_2(tmp_path, capsys, case, key, hint):
    path = _write(tmp_path, "cases.yaml", {"name": "bad", "cases": {"x": case}})
    assert main(["run", str(path), "--design", str(ROOT / "inputs/oc3_reference.yaml"), "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert key in err and hint in err and "Traceback" not in err
    assert not (tmp_path / "summary.json").exists()


def test_not_yaml_and_missing_file(tmp_path, capsys):
    path = _write(tmp_path, "broken.yaml", "name: [unclosed\n")
    assert main(["hydro", str(path), "--out", str(tmp_path / "h.json")]) == 2
    assert "not valid YAML" in capsys.readouterr().err
    assert main(["hydro", str(tmp_path / "nope.yaml"), "--out", str(tmp_path / "h.json")]) == 2
    assert "cannot read" in capsys.readouterr().err


def test_bad_rotor_operating_point_gives_exit_2(tmp_path, capsys):
    data = yaml.safe_load((ROOT / "inputs" / "nrel5mw_rotor.yaml").read_text())
    data["control"]["operating_point"] = "bogus"
    path = _write(tmp_path, "rotor.yaml", data)
    out = tmp_path / "aero.npz"
    assert main(["aero-precompute", "--rotor", str(path), "--out", str(out), "--work", str(tmp_path / "w")]) == 2
    err = capsys.readouterr().err
    assert str(path) in err and "control.operating_point" in err and "'table'" in err and "'solved'" in err
    assert "Traceback" not in err and err.count("\n") == 1
    assert not out.exists()
