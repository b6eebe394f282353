"""MPI: cases shared over ``mpiexec -n 2`` ranks give the serial run's results (``fowt_mdao.parallel``)."""

import filecmp
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from dlc_subset import small_dlc

from fowt_mdao.cli import main
from fowt_mdao.parallel import World, distribute, launched_size, merge_cases, serial_only, share

ROOT = Path(__file__).resolve().parents[1]
DESIGN = str(ROOT / "inputs" / "oc3_reference.yaml")
RTOL = 1e-10
CASES = {  # two wave cases and one wind + wave case of Table 3
    "name": "mpi subset",
    "cases": {
        "1.1": {"hs_m": 1.0, "tp_s": 8.0},
        "1.5": {"hs_m": 1.0, "tp_s": 32.0},
        "3.1": {"hs_m": 1.44, "tp_s": 8.14, "wind_speed_m_s": 8.5, "turbulence_intensity": 0.14},
    },
}


# --- serial helpers (no MPI needed) ---


def test_distribute_deals_round_robin_and_covers_every_case():
    ids = [f"c{i}" for i in range(7)]
    parts = distribute(ids, 3)
    assert parts == [["c0", "c3", "c6"], ["c1", "c4"], ["c2", "c5"]]
    assert sorted(sum(parts, [])) == sorted(ids)
    assert distribute(ids[:1], 2) == [["c0"], []]
    with pytest.raises(ValueError):
        distribute(ids, 0)


def test_serial_world_is_the_identity():
    w = World()
    assert (w.rank, w.size, w.root, w.local_comm) == (0, 1, True, None)
    assert share(["a", "b"], w) == ["a", "b"]
    assert merge_cases([{"b": 2}, {"a": 1}], ["a", "b"]) == {"a": 1, "b": 2}
    assert launched_size({}) == 1 and launched_size({"PMI_SIZE": "4"}) == 4


def test_serial_only_commands_leave_the_other_ranks_idle():
    alone: dict[str, str] = {}
    assert not serial_only(alone) and "OPENMDAO_USE_MPI" not in alone  # no mpiexec: nothing changes
    root, other = {"PMI_SIZE": "2", "PMI_RANK": "0"}, {"OMPI_COMM_WORLD_SIZE": "2", "OMPI_COMM_WORLD_RANK": "1"}
    assert not serial_only(root) and root["OPENMDAO_USE_MPI"] == "0"
    assert serial_only(other)


# --- mpiexec -n 2 ---


@pytest.fixture(scope="module")
def mpiexec() -> list[str]:
    """``mpiexec -n 2`` of mpi4py's MPI (the venv's MPICH first), or skip."""
    pytest.importorskip("mpi4py")
    venv = Path(sys.executable).parent / "mpiexec"
    exe = str(venv) if venv.exists() else shutil.which("mpiexec")
    if exe is None:
        pytest.skip("no mpiexec (pip install 'fowt_mdao[mpi]')")
    code = "from mpi4py import MPI; c = MPI.COMM_WORLD; c.Get_rank() or print(c.Get_size())"
    done = subprocess.run(
        [exe, "-n", "2", sys.executable, "-c", code],
        capture_output=True,
        text=True,
        timeout=120,
        stdin=subprocess.DEVNULL,
    )
    if done.returncode != 0 or done.stdout.split() != ["2"]:
        pytest.skip(f"{exe} does not start mpi4py's MPI: {done.stdout.strip()} {done.stderr.strip()[-200:]}")
    return [exe, "-n", "2"]


def _mpi(mpiexec: list[str], *args: str) -> subprocess.CompletedProcess:
    env = os.environ | {"OMP_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1"}
    env.pop("PYTHONUNBUFFERED", None)  # whole lines per rank in the merged output
    return subprocess.run(
        [*mpiexec, sys.executable, "-m", "fowt_mdao.cli", *args],
        capture_output=True,
        text=True,
        timeout=600,
        env=env,
        stdin=subprocess.DEVNULL,
        cwd=ROOT,
    )


def assert_close(a, b, path: str = "") -> None:
    """Nested dicts / lists of numbers equal to RTOL relative; other leaves equal."""
    if isinstance(a, dict):
        assert list(a) == list(b), path
        for k in a:
            assert_close(a[k], b[k], f"{path}.{k}")
    elif isinstance(a, list):
        assert len(a) == len(b), path
        for i, (x, y) in enumerate(zip(a, b)):
            assert_close(x, y, f"{path}[{i}]")
    elif isinstance(a, float) and isinstance(b, float):
        assert abs(a - b) <= RTOL * max(abs(a), abs(b)), f"{path}: {a!r} != {b!r}"
    else:
        assert a == b, f"{path}: {a!r} != {b!r}"


def _same_files(serial: Path, parallel: Path, pattern: str) -> None:
    names = sorted(p.name for p in serial.glob(pattern))
    assert names and names == sorted(p.name for p in parallel.glob(pattern))
    assert all(filecmp.cmp(serial / n, parallel / n, shallow=False) for n in names)


def test_run_under_mpiexec_matches_serial(tmp_path, cache_dir, mpiexec):
    path = tmp_path / "cases.yaml"
    path.write_text(yaml.safe_dump(CASES))
    serial, parallel = tmp_path / "serial", tmp_path / "mpi"
    args = ["--cache-dir", str(cache_dir), "run", str(path), "--design", DESIGN, "--plots", "--out"]
    assert main([*args, str(serial)]) == 0  # fills the session's BEM cache if needed
    done = _mpi(mpiexec, *args, str(parallel))
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.count("fowt-mdao run") == 1 and any(
        line.startswith("rank 1: [1/1] case 1.5 done") for line in done.stdout.splitlines()
    )
    s, p = (json.loads((d / "summary.json").read_text()) for d in (serial, parallel))
    assert p["parallel"] == {"ranks": 2, "cases_per_rank": [["1.1", "3.1"], ["1.5"]]}
    assert_close(s["cases"], p["cases"])
    _same_files(serial, parallel, "timeseries_*.csv")
    assert (parallel / "rao.png").is_file() and (parallel / "psd_1.5.png").is_file()


def test_evaluate_under_mpiexec_matches_serial(tmp_path, cache_dir, mpiexec):
    path = tmp_path / "dlc.yaml"
    path.write_text(yaml.safe_dump(small_dlc()))
    serial, parallel = tmp_path / "serial", tmp_path / "mpi"
    args = ["--cache-dir", str(cache_dir), "evaluate", DESIGN, "--dlc", str(path), "--plots", "--out"]
    assert main([*args, str(serial)]) == 0
    done = _mpi(mpiexec, *args, str(parallel))
    assert done.returncode == 0, done.stderr[-2000:]
    s, p = (json.loads((d / "evaluation.json").read_text()) for d in (serial, parallel))
    assert p["parallel"]["cases_per_rank"] == [["F03", "U01"], ["F05"]]
    for key in ("fatigue", "ultimate", "serviceability", "settings"):
        assert_close(s[key], p[key], key)
    _same_files(serial, parallel, "timeseries_*.csv")
    assert (parallel / "fatigue_fairlead_F05.png").is_file()


def test_error_on_one_rank_fails_every_rank_once(tmp_path, cache_dir, mpiexec):
    bad = {"name": "bad", "cases": {"1.1": {"hs_m": 1.0, "tp_s": 8.0}, "2.9": {"wind_speed_m_s": 30.0}}}
    bad["cases"]["2.9"]["turbulence_intensity"] = 0.14
    path = tmp_path / "bad.yaml"
    path.write_text(yaml.safe_dump(bad))
    done = _mpi(mpiexec, "--cache-dir", str(cache_dir), "run", str(path), "--out", str(tmp_path / "out"))
    assert done.returncode == 2, done.stderr[-2000:]  # rank 1's InputError (wind speed outside the aero table)
    assert done.stderr.count("cases.2.9.wind_speed_m_s") == 1
    assert not (tmp_path / "out" / "summary.json").exists()


@pytest.mark.parametrize("command", ["hydro", "n2"])
def test_serial_commands_run_once_under_mpiexec(tmp_path, cache_dir, mpiexec, command):
    """Commands without parallel work run on rank 0 alone: one output, exit 0, no PETSc needed."""
    out = tmp_path / ("h.json" if command == "hydro" else "n2.html")
    done = _mpi(mpiexec, "--cache-dir", str(cache_dir), command, DESIGN, "--out", str(out))
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.count(f"written {out}") == 1 and out.stat().st_size > 1000


def _resume_under_mpiexec(mpiexec, command: str, cfg: Path, tmp_path: Path, *extra: str) -> tuple[Path, Path]:
    """A serial dataset, then the same with two of its shards removed and refilled by ``mpiexec -n 2``."""
    serial, parallel = tmp_path / "serial", tmp_path / "mpi"
    assert main([*extra, command, str(cfg), "--out", str(serial)]) == 0
    shutil.copytree(serial, parallel)
    shards = sorted((parallel / "shards").glob("shard_*.npz"))
    for path in shards[1:]:  # each rank gets one missing shard to make
        path.unlink()
    done = _mpi(mpiexec, *extra, command, str(cfg), "--out", str(parallel))
    assert done.returncode == 0, done.stderr[-2000:]
    assert sorted(p.name for p in (parallel / "shards").iterdir()) == [p.name for p in shards]  # no temporaries
    return serial, parallel


def test_bem_dataset_under_mpiexec_resumes_serial_shards(tmp_path, mpiexec):
    from fowt_mdao.surrogates.bem_dataset import load_dataset

    cfg = yaml.safe_load((ROOT / "datasets" / "bem_dataset.yaml").read_text())
    cfg.update(n_designs=6, shard_size=2, omega_segments_rad_s=[[0.4, 0.8, 0.4]], max_panel_size_m=12.0, n_azimuth=8)
    path = tmp_path / "bem.yaml"
    path.write_text(yaml.safe_dump(cfg))
    serial, parallel = _resume_under_mpiexec(mpiexec, "bem-dataset", path, tmp_path)
    a, b = load_dataset(serial), load_dataset(parallel)  # load_dataset rejects duplicated samples
    assert list(a["sample_id"]) == list(b["sample_id"]) == list(range(6))
    for key in ("targets", "draft", "radii", "mass", "cb_z"):
        assert np.allclose(a[key], b[key], rtol=RTOL, atol=0.0), key


def test_mooring_dataset_under_mpiexec_resumes_serial_shards(tmp_path, cache_dir, mpiexec):
    pytest.importorskip("moordyn")
    from fowt_mdao.surrogates.mooring_train import load_records

    raw = yaml.safe_load((ROOT / "datasets" / "mooring_dataset.yaml").read_text())
    raw.update(design=DESIGN, n_samples=6, shard_size=2, record_s=60.0, discard_s=20.0, ramp_s=10.0)
    path = tmp_path / "mooring.yaml"
    path.write_text(yaml.safe_dump(raw))
    serial, parallel = _resume_under_mpiexec(mpiexec, "mooring-dataset", path, tmp_path, "--cache-dir", str(cache_dir))
    a, b = load_records(serial), load_records(parallel)
    order_a, order_b = np.argsort(a["sample_id"]), np.argsort(b["sample_id"])
    assert list(a["sample_id"][order_a]) == list(b["sample_id"][order_b]) and a["sample_id"].size > 0
    for key in ("variables", "x_f", "z_f", "fx", "fz"):
        assert np.allclose(a[key][order_a], b[key][order_b], rtol=RTOL, atol=0.0), key
