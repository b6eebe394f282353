"""``fowt-mdao mooring-tension``: quasi-static and MoorDyn on a motion CSV; bad CSVs are input errors."""

from pathlib import Path

import numpy as np
import pytest
import yaml

from fowt_mdao.cli import main

ROOT = Path(__file__).resolve().parents[1]
DESIGN = str(ROOT / "inputs" / "oc3_reference.yaml")


def _motion(tmp_path: Path, duration=300.0, dt=0.1) -> Path:
    t = np.arange(0.0, duration, dt)
    ramp = np.minimum(t / 30.0, 1.0)
    surge = 15.0 + 2.0 * np.sin(2 * np.pi * t / 120.0) * ramp + 0.8 * np.sin(2 * np.pi * t / 9.0) * ramp
    heave = -0.5 + 0.3 * np.sin(2 * np.pi * t / 9.0 + 0.5) * ramp
    pitch = 3.0 + 0.5 * np.sin(2 * np.pi * t / 30.0) * ramp
    path = tmp_path / "motion.csv"
    np.savetxt(
        path,
        np.column_stack([t, surge, heave, pitch]),
        delimiter=",",
        header="time_s,surge_m,heave_m,pitch_deg",
        comments="",
    )
    return path


def test_quasi_static_and_moordyn(tmp_path):
    pytest.importorskip("moordyn")
    motion = _motion(tmp_path)
    qs, md = tmp_path / "qs.csv", tmp_path / "md.csv"
    assert main(["mooring-tension", str(motion), "--design", DESIGN, "--method", "quasi-static", "--out", str(qs)]) == 0
    assert main(["mooring-tension", str(motion), "--design", DESIGN, "--method", "moordyn", "--out", str(md)]) == 0
    a = np.genfromtxt(qs, delimiter=",", names=True)
    b = np.genfromtxt(md, delimiter=",", names=True)
    assert a.dtype.names == ("time_s", "fx_kN", "fz_kN", "tension_kN") == b.dtype.names
    assert np.allclose(np.hypot(a["fx_kN"], a["fz_kN"]), a["tension_kN"], rtol=2e-5)  # 6 significant digits in the CSV
    late = a["time_s"] > 60.0
    # the means agree (slow motion dominates); the wave-frequency part adds dynamic tension in MoorDyn
    assert abs(b["tension_kN"][late].mean() / a["tension_kN"][late].mean() - 1) < 1.6e-3
    # measured: std ratio 1.80, mean difference 7.8e-4
    assert b["tension_kN"][late].std() > 1.6 * a["tension_kN"][late].std()


@pytest.mark.parametrize(
    ("content", "hint"),
    [
        ("time_s,surge_m\n0,1\n1,2\n2,3\n", "needs the columns"),
        ("time_s,surge_m,heave_m,pitch_deg\n0,0,0,0\n1,0,0,0\n3,0,0,0\n", "constant step"),
    ],
)
def test_bad_motion_csv(tmp_path, capsys, content, hint):
    path = tmp_path / "m.csv"
    path.write_text(content)
    assert main(["mooring-tension", str(path), "--design", DESIGN, "--out", str(tmp_path / "t.csv")]) == 2
    assert hint in capsys.readouterr().err and not (tmp_path / "t.csv").exists()


def _design_with(tmp_path, chain_diameter: float | None = None, **mooring_loads) -> Path:
    doc = yaml.safe_load(Path(DESIGN).read_text())
    doc["turbine"]["rotor_file"] = str(Path(DESIGN).parent / doc["turbine"]["rotor_file"])
    doc["mooring_loads"] = doc.get("mooring_loads", {}) | mooring_loads
    if chain_diameter is not None:
        doc["mooring"]["chain"]["nominal_diameter_m"] = chain_diameter
    path = tmp_path / "design.yaml"
    path.write_text(yaml.safe_dump(doc))
    return path


def _surrogate_run(tmp_path, design: Path) -> int:
    motion = _motion(tmp_path, duration=20.0)
    args = ["mooring-tension", str(motion), "--design", str(design), "--method", "surrogate"]
    return main([*args, "--out", str(tmp_path / "t.csv")])


def test_surrogate_method_without_a_trained_model_is_a_clear_error(tmp_path, capsys):
    """The design's model file is missing: exit 2 naming the key and the command that trains one."""
    assert _surrogate_run(tmp_path, _design_with(tmp_path, surrogate_model="missing.npz")) == 2
    err = capsys.readouterr().err
    assert "mooring_loads.surrogate_model" in err and "mooring-train" in err


def test_surrogate_method_honours_the_domain_and_the_fallback(tmp_path, capsys):
    """A chain outside the training domain: exit 3 as SurrogateDomainError, or with the fallback the
    quasi-static loads and a warning, as the C2 component does."""
    assert _surrogate_run(tmp_path, _design_with(tmp_path, chain_diameter=0.1)) == 3  # the DOE stops at 0.084 m
    assert "(SurrogateDomainError)" in capsys.readouterr().err and not (tmp_path / "t.csv").exists()
    fallback = _design_with(tmp_path, chain_diameter=0.1, fallback="quasi-static")
    with pytest.warns(UserWarning, match="falling back to the quasi-static"):
        assert _surrogate_run(tmp_path, fallback) == 0
    assert (tmp_path / "t.csv").is_file()


def test_shipped_mooring_surrogate_tracks_the_quasi_static_mean(tmp_path):
    motion = _motion(tmp_path, duration=200.0)
    out, qs = tmp_path / "s.csv", tmp_path / "q.csv"
    assert main(["mooring-tension", str(motion), "--design", DESIGN, "--method", "surrogate", "--out", str(out)]) == 0
    assert main(["mooring-tension", str(motion), "--design", DESIGN, "--method", "quasi-static", "--out", str(qs)]) == 0
    a, b = (np.genfromtxt(p, delimiter=",", names=True) for p in (out, qs))
    assert abs(a["tension_kN"].mean() / b["tension_kN"].mean() - 1) < 0.05
