"""End-to-end CLI: run, hydro and n2 write their documented files."""

import base64
import json
import re
import zlib
from pathlib import Path

import numpy as np
import pytest
import yaml

from fowt_mdao.cli import main

ROOT = Path(__file__).resolve().parents[1]
DESIGN = str(ROOT / "inputs" / "oc3_reference.yaml")


def test_run_writes_summary_time_series_and_plots(tmp_path, cache_dir, capsys):
    cases = {
        "name": "mini",
        "analysis": {"seed": 4},
        "cases": {
            "w": {"hs_m": 2.0, "tp_s": 10.0},
            "ww": {"hs_m": 1.87, "tp_s": 7.48, "wind_speed_m_s": 11.4, "turbulence_intensity": 0.14},
        },
    }
    path = tmp_path / "cases.yaml"
    path.write_text(yaml.safe_dump(cases))
    out = tmp_path / "out"
    args, bare = ["--cache-dir", str(cache_dir), "run", str(path), "--design", DESIGN], tmp_path / "default"
    assert main([*args, "--out", str(bare)]) == 0  # by default no time series: spectra and summary only
    assert "--save-timeseries" in capsys.readouterr().out and not list(bare.glob("timeseries_*"))
    assert main(["plot", str(bare)]) == 0
    printed = capsys.readouterr().out
    assert "3 figures written" in printed and "no time-series figures" in printed
    default = json.loads((bare / "summary.json").read_text())
    assert main([*args, "--save-timeseries", "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "[1/2] case w done" in printed and "[2/2] case ww done" in printed
    summary = json.loads((out / "summary.json").read_text())
    assert summary["model"] == "C1" and list(summary["cases"]) == ["w", "ww"] and not summary["skipped_cases"]
    keys = {"surge_m", "heave_m", "pitch_deg", "nacelle_acc_ms2", "fairlead_tension_kN", "tower_base_my_MNm"}
    for block in ("mean", "std", "max"):
        assert set(summary["cases"]["w"][block]) == keys  # no rotor in a wave-only case: no thrust key
        assert set(summary["cases"]["ww"][block]) == keys | {"aero_thrust_kN"}
    assert set(summary["timing_s"]) == {"total", "design", "per_case"}
    assert default["cases"] == summary["cases"]  # saving the time series changes no result
    table = np.genfromtxt(out / "timeseries_ww.csv", delimiter=",", names=True)
    assert table.dtype.names == ("time_s", "wave_elevation_m", *summary["cases"]["ww"]["mean"])
    assert table.size == 72000
    # the CSV's 6 significant digits: measured 1.45e-8, held at twice that
    assert np.isclose(table["surge_m"].std(), summary["cases"]["ww"]["std"]["surge_m"], rtol=3e-8)
    assert not list(out.glob("*.png")) and "fowt-mdao plot" in printed  # figures only when asked
    spectra = np.genfromtxt(out / "spectra_w.csv", delimiter=",", names=True)
    assert {"omega_rad_s", "psd_wave", "psd_surge", "rao_pitch_im"} <= set(spectra.dtype.names)
    assert main(["plot", str(out)]) == 0
    assert "5 figures written" in capsys.readouterr().out
    for png in ("rao.png", "psd_w.png", "psd_ww.png", "timeseries_w.png", "timeseries_ww.png"):
        assert (out / png).stat().st_size > 10_000


def test_plot_of_a_folder_without_results_is_an_input_error(tmp_path, capsys):
    assert main(["plot", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "summary.json" in err and "evaluation.json" in err and err.count("\n") == 1


@pytest.mark.parametrize(
    ("case", "analysis", "key", "hint"),
    [
        ({"wind_speed_m_s": 30.0, "turbulence_intensity": 0.14}, {}, "cases.x.wind_speed_m_s", "[3, 25]"),
        ({"wind_speed_m_s": 10.0, "turbulence_intensity": 0.2}, {}, "cases.x.turbulence_intensity", "[0.12, 0.16]"),
        ({"wind_speed_m_s": 10.0, "turbulence_intensity": 0.14}, {"duration_s": 600.0}, "analysis.duration_s", "3600"),
    ],
)
def test_wind_outside_the_aero_table_is_an_input_error(tmp_path, cache_dir, capsys, case, analysis, key, hint):
    path = tmp_path / "cases.yaml"
    path.write_text(yaml.safe_dump({"name": "bad", "analysis": analysis, "cases": {"x": case}}))
    code = main(["--cache-dir", str(cache_dir), "run", str(path), "--design", DESIGN, "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err
    assert code == 2 and key in err and hint in err and str(path) in err and "Traceback" not in err


def test_hydro_json_contract(tmp_path, cache_dir):
    out = tmp_path / "hydro.json"
    assert main(["--cache-dir", str(cache_dir), "hydro", DESIGN, "--out", str(out)]) == 0
    data = json.loads(out.read_text())
    assert {
        "displaced_volume_m3",
        "cb_z_m",
        "c33_N_per_m",
        "c55_hydrostatic_Nm_per_rad",
        "c55_total_Nm_per_rad",
        "mass_kg",
        "cg_z_m",
    } <= set(data["hydrostatics"])
    assert set(data["natural_frequencies_hz"]) == {"surge", "heave", "pitch"}
    n = len(data["bem"]["omega_rad_s"])
    assert all(len(v) == n for v in data["bem"]["added_mass"].values())
    assert set(data["bem"]["excitation"]) == {"1", "3", "5"} and len(data["bem"]["excitation"]["3"][0]) == 2
    assert set(data["added_mass_inf"]) == {"11", "15", "33", "55"}


def test_n2_diagram(tmp_path, cache_dir):
    out = tmp_path / "n2.html"
    assert main(["--cache-dir", str(cache_dir), "n2", DESIGN, "--out", str(out)]) == 0
    packed = re.search(r'var compressedModel = "([^"]+)"', out.read_text()).group(1)
    model = json.loads(zlib.decompress(base64.b64decode(packed)))
    assert model["tree"]["class"] == "fowt_mdao.groups.c1:C1Group"
    text = json.dumps(model)
    assert all(name in text for name in ("case_example", "equilibrium", "BROYDEN", "k_moor_15"))


def test_n2_diagram_of_c2(tmp_path, cache_dir):
    out = tmp_path / "n2_c2.html"
    nine = str(ROOT / "inputs" / "oc3_9radii.yaml")
    assert main(["--cache-dir", str(cache_dir), "n2", nine, "--model", "C2", "--out", str(out)]) == 0
    packed = re.search(r'var compressedModel = "([^"]+)"', out.read_text()).group(1)
    model = json.loads(zlib.decompress(base64.b64decode(packed)))
    assert model["tree"]["class"] == "fowt_mdao.groups.c1:C2Group"
    text = json.dumps(model)
    assert "BEMSurrogate" in text and "MooringTensionSurrogate" in text and "MooringStatics" in text


def test_hydro_with_the_shipped_surrogate_on_a_nine_radius_spar(tmp_path, cache_dir):
    model = ROOT / "fowt_mdao" / "data" / "bem_surrogate.npz"
    if not model.is_file():
        pytest.skip("no shipped BEM surrogate yet")
    out = tmp_path / "h.json"
    assert (
        main(
            [
                "--cache-dir",
                str(cache_dir),
                "hydro",
                str(ROOT / "inputs" / "oc3_9radii.yaml"),
                "--solver",
                "surrogate",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    data = json.loads(out.read_text())
    assert data["solver"] == "surrogate" and len(data["bem"]["added_mass"]["11"]) == 40
    # whatever its accuracy, the surrogate's surge added mass must be of the right order for this hull
    assert 5e6 < np.mean(data["bem"]["added_mass"]["11"]) < 1.2e7


def test_version(capsys):
    import importlib.metadata

    with pytest.raises(SystemExit) as done:
        main(["--version"])
    assert done.value.code == 0
    assert capsys.readouterr().out.strip() == f"fowt-mdao {importlib.metadata.version('fowt_mdao')}"


def test_quiet_prints_nothing_but_errors(tmp_path, cache_dir, capsys):
    """-q: the run writes its results and prints nothing; -v accepted; errors still one stderr line."""
    path = tmp_path / "cases.yaml"
    path.write_text(yaml.safe_dump({"name": "q", "cases": {"w": {"hs_m": 1.0, "tp_s": 8.0}}}))
    out = tmp_path / "out"
    assert main(["-q", "--cache-dir", str(cache_dir), "run", str(path), "--design", DESIGN, "--out", str(out)]) == 0
    assert capsys.readouterr().out == "" and (out / "summary.json").is_file()
    assert main(["-v", "--cache-dir", str(cache_dir), "run", str(path), "--design", DESIGN, "--out", str(out)]) == 0
    assert "case w done" in capsys.readouterr().out
    assert main(["-q", "run", str(tmp_path / "missing.yaml"), "--out", str(out)]) == 2
    captured = capsys.readouterr()
    assert captured.out == "" and captured.err.count("\n") == 1


def test_standard_outputs_netcdf_and_recorder(tmp_path, cache_dir):
    """hydro writes its coefficients as netCDF beside the JSON; run writes responses.nc and, with --record,
    an OpenMDAO recorder whose final case holds the same records."""
    import openmdao.api as om
    import xarray as xr

    hydro = tmp_path / "hydro.json"
    assert main(["--cache-dir", str(cache_dir), "hydro", DESIGN, "--out", str(hydro)]) == 0
    report = json.loads(hydro.read_text())
    with xr.open_dataset(tmp_path / "hydro.nc") as ds:
        assert ds["added_mass"].dims == ("omega", "radiating_dof", "influenced_dof")
        a15 = ds["added_mass"].sel(radiating_dof="Surge", influenced_dof="Pitch").values
        np.testing.assert_array_equal(a15, report["bem"]["added_mass"]["15"])
        np.testing.assert_array_equal(a15, ds["added_mass"].sel(radiating_dof="Pitch", influenced_dof="Surge"))
        x5 = ds["excitation_force"].sel(influenced_dof="Pitch", wave_direction=0.0).values
        np.testing.assert_array_equal(x5, np.asarray(report["bem"]["excitation"]["5"]))
    path = tmp_path / "cases.yaml"
    cases = {"w": {"hs_m": 1.0, "tp_s": 8.0}, "u": {"wind_speed_m_s": 8.5, "turbulence_intensity": 0.14}}
    path.write_text(yaml.safe_dump({"name": "nc", "cases": cases}))
    out = tmp_path / "out"
    args = ["--cache-dir", str(cache_dir), "run", str(path), "--design", DESIGN, "--out", str(out), "--record"]
    assert main(args) == 0
    summary = json.loads((out / "summary.json").read_text())
    with xr.open_dataset(out / "responses.nc") as ds:
        assert list(ds["case"].values) == list(summary["cases"])  # the cases file's order
        assert np.isnan(ds["rao"].sel(case="u")).all() and not np.isnan(ds["rao"].sel(case="w")).any()
        psd = ds["spectral_density"].sel(case="w", channel="Surge").values
        var = np.sum(psd) * float(ds["omega"][1] - ds["omega"][0])  # one-sided PSD -> variance
        # the saved one-sided PSD integrates to the record's variance (Parseval): round-off, measured 1.9e-12
        assert np.isclose(np.sqrt(var), summary["cases"]["w"]["std"]["surge_m"], rtol=1e-10)
    final = om.CaseReader(str(out / "cases.sql")).get_case("final")
    surge = final.get_val("cases.case_w.surge_ts")
    assert np.isclose(surge.std(), summary["cases"]["w"]["std"]["surge_m"], rtol=1e-9)
