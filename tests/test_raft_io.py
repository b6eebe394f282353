"""import-raft and export-raft: RAFT's OC3 design in, a scaled spar in, refusals, and a round trip."""

import copy
import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from fowt_mdao.cli import main
from fowt_mdao.config import load_cases, load_design, load_rotor
from fowt_mdao.physics.hydrostatics import hydrostatics, tower_mass_item
from fowt_mdao.physics.spar_geometry import make_profile

ROOT = Path(__file__).resolve().parents[1]
RAFT_OC3 = ROOT / "benchmarks" / "data" / "raft_OC3spar.yaml"
REFERENCE = ROOT / "inputs" / "oc3_reference.yaml"
# RAFT 2.0.4 on benchmarks/data/raft_OC3spar.yaml: Model(...).analyzeUnloaded(), fowtList[0].m_sub and
# rCG_sub[2]; pitch inertia about the CG from M_struc_sub[4, 4] - m_sub rCG_sub[2]^2
RAFT_OC3_MASS_KG, RAFT_OC3_CG_Z_M, RAFT_OC3_PITCH_INERTIA = 7489867.004329976, -89.91292526, 3756593540.34


def _hydrostatics(design):
    hull, env = design.platform.hull, design.environment
    profile = make_profile(np.array(hull.radii_m), hull.draft_m, np.array(hull.stations_z_m))
    return hydrostatics(profile, env.rho_water_kg_m3, env.gravity_m_s2)


def _import(raft: Path, out: Path, *extra: str) -> int:
    return main(["-q", "import-raft", str(raft), "--out", str(out), *extra])


@pytest.fixture(scope="module")
def imported(tmp_path_factory):
    out = tmp_path_factory.mktemp("raft_oc3")
    assert _import(RAFT_OC3, out, "--aero-table", "aero_nrel5mw") == 0
    return out


def test_raft_oc3_imports_to_the_reference_hydrostatics_tower_and_raft_mass(imported):
    design, ref = load_design(imported / "design.yaml"), load_design(REFERENCE)
    got, want = _hydrostatics(design), _hydrostatics(ref)
    for name in ("volume", "cb_z", "waterplane_area", "waterplane_inertia"):
        assert np.isclose(getattr(got, name), getattr(want, name), rtol=1e-9), name  # the same geometry
    for name in ("c33", "c55_hydrostatic"):  # RAFT's g is 9.81, ours 9.80665: 3.4e-4 apart
        assert np.isclose(getattr(got, name), getattr(want, name), rtol=3.5e-4), name
    tower = lambda d: tower_mass_item(  # noqa: E731
        *(np.array(v) for v in (d.turbine.tower.stations_z_m, d.turbine.tower.outer_diameter_m)),
        np.array(d.turbine.tower.wall_thickness_m),
        d.turbine.tower.material_density_kg_m3,
    )
    assert np.isclose(tower(design).mass, tower(ref).mass, rtol=1e-12)
    plat = design.platform
    # the member's shell, keel plate and ballast as RAFT computes them (RAFT differs from Table 1 by 0.27 %)
    assert np.isclose(plat.mass_kg, RAFT_OC3_MASS_KG, rtol=1e-12)
    # the exact integrals against RAFT's closed forms, as RAFT printed them: the CG to 8 decimals
    # (+-5e-9 m; measured 6.3e-10 m), the inertia to 0.01 kg m^2 (1.3e-12; measured 6.6e-13)
    assert np.isclose(plat.cg_z_m, RAFT_OC3_CG_Z_M, atol=5e-9, rtol=0.0)
    assert np.isclose(plat.pitch_inertia_cg_kg_m2, RAFT_OC3_PITCH_INERTIA, rtol=1.3e-12)
    assert np.isclose(plat.mass_kg, ref.platform.mass_kg, rtol=5.4e-3)  # twice the 0.27 %
    assert design.mooring.line_headings_deg == [0.0, 120.0, 240.0]
    rotor, ours = load_rotor(imported / "rotor.yaml"), load_rotor(ROOT / "inputs" / "nrel5mw_rotor.yaml")
    assert rotor.blade == ours.blade and rotor.airfoils.keys() == ours.airfoils.keys()
    assert (rotor.precone_deg, rotor.shaft_tilt_deg, rotor.overhang_m) == (2.5, 5.0, 5.0)  # CCBlade's signs
    # median CCBlade power of the pitched table points: NREL 5 MW's 5.297 MW mechanical less 5.4 %
    assert rotor.control.rated_electrical_power_W == pytest.approx(5.0087e6, rel=1e-4)
    cases = load_cases(imported / "cases.yaml")
    assert list(cases.cases) == ["1", "3"]  # RAFT's row 2 is a 'unit' spectrum: left out, said in the file
    assert "Left out: cases.data[1].wave_spectrum" in (imported / "cases.yaml").read_text()


def test_imported_oc3_runs_end_to_end(imported, cache_dir, tmp_path):
    """A wave case and a rated wind-and-wave case (RAFT's own cases have TI 0.1, below the shipped table's)."""
    cases = {"w": {"hs_m": 2.0, "tp_s": 10.0}, "ww": {"hs_m": 1.87, "tp_s": 7.48, "wind_speed_m_s": 11.4}}
    cases["ww"]["turbulence_intensity"] = 0.14
    path = tmp_path / "cases.yaml"
    path.write_text(yaml.safe_dump({"name": "imported", "cases": cases}))
    out = tmp_path / "run"
    args = ["-q", "--cache-dir", str(cache_dir), "run", str(path)]
    assert main([*args, "--design", str(imported / "design.yaml"), "--out", str(out)]) == 0
    summary = json.loads((out / "summary.json").read_text())["cases"]
    ref = json.loads((ROOT / "tests" / "regression" / "golden_summary.json").read_text())["cases"]["3.2"]
    # RAFT's lighter chain (77.7 kg/m against the reference's 98 kg/m) and its own platform mass: same order
    assert 0.8 < summary["ww"]["mean"]["surge_m"] / ref["mean"]["surge_m"] < 1.25
    assert summary["w"]["std"]["heave_m"] > 0.0


def test_a_scaled_spar_imports_and_runs(tmp_path, cache_dir):
    """Draft x 0.9 and diameter x 0.9^-1/2 keep the displacement; the ballast shortens with the draft."""
    raft = yaml.safe_load(RAFT_OC3.read_text())
    spar = raft["platform"]["members"][0]
    spar["rA"][2] *= 0.9
    spar["stations"] = [s * 0.9 if s < 0 else s for s in spar["stations"]]
    spar["d"] = [float(d / np.sqrt(0.9)) for d in spar["d"]]
    spar["l_fill"] = [v * 0.9 for v in spar["l_fill"]]
    spar["cap_stations"] = [s * 0.9 for s in spar["cap_stations"]]
    raft["cases"]["data"] = [[0, 0, 0, "operating", 0, "JONSWAP", 10, 2, 0]]
    path = tmp_path / "scaled.yaml"
    path.write_text(yaml.safe_dump(raft))
    assert _import(path, tmp_path / "in") == 0
    design = load_design(tmp_path / "in" / "design.yaml")
    assert design.platform.hull.draft_m == pytest.approx(108.0)
    assert design.platform.hull.radii_m[0] == pytest.approx(4.7 / np.sqrt(0.9))
    out = tmp_path / "run"
    args = ["-q", "--cache-dir", str(cache_dir), "run", str(tmp_path / "in" / "cases.yaml")]
    assert main([*args, "--design", str(tmp_path / "in" / "design.yaml"), "--out", str(out)]) == 0
    case = json.loads((out / "summary.json").read_text())["cases"]["1"]
    assert abs(case["equilibrium"]["heave_m"]) < 3.0 and case["std"]["surge_m"] > 0.0


def _edit(raft: dict, what: str) -> tuple[dict, str]:
    """A RAFT design the spar model cannot represent, and the key the refusal must name."""
    raft = copy.deepcopy(raft)
    if what == "members":
        raft["platform"]["members"].append(copy.deepcopy(raft["platform"]["members"][0]))
        return raft, "platform.members"
    if what == "inclined":
        raft["platform"]["members"][0]["rB"] = [1.0, 0.0, 10.0]
        return raft, "platform.members[0].rA"
    if what == "multi-segment":
        raft["mooring"]["points"].append({"name": "mid", "type": "free", "location": [400.0, 0.0, -250.0]})
        raft["mooring"]["lines"][0]["endB"] = "mid"
        return raft, "mooring.lines[0].endA"
    if what == "unequal":
        raft["mooring"]["lines"][2]["length"] = 880.0
        return raft, "mooring.lines"
    if what == "mixed":
        raft["mooring"]["line_types"].append(dict(raft["mooring"]["line_types"][0], name="wire"))
        raft["mooring"]["lines"][1]["type"] = "wire"
        return raft, "mooring.lines[*].type"
    if what == "wave heading":
        raft["cases"]["data"][0][8] = 30
        return raft, "cases.data[0].wave_heading"
    if what == "wind heading":
        raft["cases"]["data"][0][1] = 15
        return raft, "cases.data[0].wind_heading"
    if what == "rectangular":
        raft["platform"]["members"][0]["shape"] = "rect"
        return raft, "platform.members[0].shape"
    raft["cases"]["data"][0][4] = 10  # yaw
    return raft, "cases.data[0].yaw_misalign"


@pytest.mark.parametrize(
    "what",
    ["members", "inclined", "rectangular", "multi-segment", "unequal", "mixed", "wave heading", "wind heading", "yaw"],
)
def test_what_the_spar_model_cannot_represent_is_one_line_naming_the_raft_key(tmp_path, capsys, what):
    raft, key = _edit(yaml.safe_load(RAFT_OC3.read_text()), what)
    path = tmp_path / "raft.yaml"
    path.write_text(yaml.safe_dump(raft))
    assert _import(path, tmp_path / "out") == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and str(path) in err and f"{key} = " in err, err
    assert not (tmp_path / "out").exists() or not any((tmp_path / "out").iterdir())  # nothing written


def test_export_then_import_gives_back_the_design(tmp_path):
    raft_file = tmp_path / "exported.yaml"
    cases = ROOT / "cases" / "verification.yaml"
    assert main(["-q", "export-raft", str(REFERENCE), "--cases", str(cases), "--out", str(raft_file)]) == 0
    assert "follows the geometry: 3.644e+09 kg m^2 about the CG (ours 4.23e+09)" in " ".join(
        line.lstrip("# ") for line in raft_file.read_text().splitlines()[:6]
    )
    assert _import(raft_file, tmp_path / "back", "--aero-table", "aero_nrel5mw") == 0
    back, ref = load_design(tmp_path / "back" / "design.yaml"), load_design(REFERENCE)
    assert back.platform.hull == ref.platform.hull
    assert np.isclose(back.platform.mass_kg, ref.platform.mass_kg, rtol=1e-9)  # ballast solved for mass and CG
    assert np.isclose(back.platform.cg_z_m, ref.platform.cg_z_m, atol=1e-6)
    assert back.platform.drag_coefficient == ref.platform.drag_coefficient
    assert back.turbine.tower == ref.turbine.tower
    assert np.isclose(back.turbine.rna.total_mass, ref.turbine.rna.total_mass)
    assert np.isclose(back.turbine.rna.cg_x, ref.turbine.rna.cg_x, atol=1e-12)
    m, r = back.mooring, ref.mooring
    assert np.allclose(m.line_headings_deg, r.line_headings_deg, atol=1e-6)
    for name in ("fairlead_radius_m", "fairlead_z_m", "anchor_radius_m", "anchor_z_m", "unstretched_length_m"):
        assert np.isclose(getattr(m, name), getattr(r, name), rtol=1e-12), name
    for f in (
        lambda c: c.mass_per_d2_kg_m3 * c.nominal_diameter_m**2,  # mass per length, EA, buoyancy diameter
        lambda c: c.ea_per_d2_N_m2 * c.nominal_diameter_m**2 + c.ea_per_d3_N_m3 * c.nominal_diameter_m**3,
        lambda c: c.volumetric_diameter_ratio * c.nominal_diameter_m,
    ):
        assert np.isclose(f(m.chain), f(r.chain), rtol=1e-12)
    rotor = load_rotor(tmp_path / "back" / "rotor.yaml")
    assert rotor.blade == load_rotor(ROOT / "inputs" / "nrel5mw_rotor.yaml").blade
    got, want = load_cases(tmp_path / "back" / "cases.yaml").cases, load_cases(cases).cases
    assert len(got) == len(want)
    for g, w in zip(got.values(), want.values(), strict=True):
        assert (g.hs_m, g.tp_s, g.wind_speed_m_s, g.turbulence_intensity) == (
            w.hs_m,
            w.tp_s,
            w.wind_speed_m_s,
            w.turbulence_intensity,
        )


def test_aero_precompute_builds_the_imported_rotors_table_for_its_wind_cases(tmp_path, cache_dir, capsys):
    """Without --aero-table a wind case names the command that builds the table; built, the case runs."""
    assert _import(RAFT_OC3, tmp_path / "in") == 0
    design = tmp_path / "in" / "design.yaml"
    cases = tmp_path / "cases.yaml"
    analysis = {"duration_s": 120.0, "time_step_s": 0.5}
    wind = {"hs_m": 1.0, "tp_s": 8.0, "wind_speed_m_s": 8.0, "turbulence_intensity": 0.14}
    cases.write_text(yaml.safe_dump({"name": "short", "analysis": analysis, "cases": {"w": wind}}))
    run = ["-q", "--cache-dir", str(cache_dir), "run", str(cases), "--design", str(design)]
    assert main([*run, "--out", str(tmp_path / "r0")]) == 2
    assert "fowt-mdao aero-precompute --rotor" in capsys.readouterr().err
    table = tmp_path / "in" / "aero_table.npz"
    pre = ["-q", "aero-precompute", "--rotor", str(tmp_path / "in" / "rotor.yaml"), "--hub-height", "90"]
    pre += ["--out", str(table), "--work", str(tmp_path / "work"), "--wind", "7,9", "--duration", "120"]
    assert main([*pre, "--dt", "0.5", "--n-grid", "3"]) == 0
    assert main([*run, "--out", str(tmp_path / "r1")]) == 0
    summary = json.loads((tmp_path / "r1" / "summary.json").read_text())
    assert summary["cases"]["w"]["mean"]["aero_thrust_kN"] > 100.0
