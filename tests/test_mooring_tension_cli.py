"""``fowt-mdao mooring-tension``: quasi-static and MoorDyn on a motion CSV; bad CSVs are input errors."""

from pathlib import Path

import numpy as np
import pytest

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
    assert abs(b["tension_kN"][late].mean() / a["tension_kN"][late].mean() - 1) < 0.02
    assert b["tension_kN"][late].std() > 1.2 * a["tension_kN"][late].std()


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


def test_surrogate_method_without_a_trained_model_is_a_clear_error(tmp_path, capsys, monkeypatch):
    import fowt_mdao.mooring_tension as mt

    monkeypatch.setattr(mt, "SURROGATE_PATH", tmp_path / "missing.npz")
    motion = _motion(tmp_path, duration=20.0)
    assert (
        main(
            [
                "mooring-tension",
                str(motion),
                "--design",
                DESIGN,
                "--method",
                "surrogate",
                "--out",
                str(tmp_path / "t.csv"),
            ]
        )
        == 2
    )
    assert "mooring-train" in capsys.readouterr().err


def test_shipped_mooring_surrogate_tracks_the_quasi_static_mean(tmp_path):
    import fowt_mdao.mooring_tension as mt

    if not mt.SURROGATE_PATH.is_file():
        pytest.skip("no shipped mooring surrogate")
    motion = _motion(tmp_path, duration=200.0)
    out, qs = tmp_path / "s.csv", tmp_path / "q.csv"
    assert main(["mooring-tension", str(motion), "--design", DESIGN, "--method", "surrogate", "--out", str(out)]) == 0
    assert main(["mooring-tension", str(motion), "--design", DESIGN, "--method", "quasi-static", "--out", str(qs)]) == 0
    a, b = (np.genfromtxt(p, delimiter=",", names=True) for p in (out, qs))
    assert abs(a["tension_kN"].mean() / b["tension_kN"].mean() - 1) < 0.05
