"""kill -9 at a known point of every long command, then a re-run: nothing lost, nothing duplicated, no temporaries.

``FOWT_MDAO_KILL_AT`` names a file: the process SIGKILLs itself while writing it, its temporary
complete but not renamed (:mod:`fowt_mdao.io.files`). So each test knows where the run stopped, sees
the half-written file's temporary, plants a stale temporary of its own, and checks that the re-run
completes everything exactly once and leaves no temporary behind.
"""

import importlib.util
import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from dlc_subset import small_dlc

ROOT = Path(__file__).resolve().parents[1]
DESIGN = str(ROOT / "inputs" / "oc3_reference.yaml")


def _test_module(relative: str):
    """Another test module's helpers (tests/ is not a package)."""
    spec = importlib.util.spec_from_file_location(Path(relative).stem, ROOT / "tests" / relative)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _cli(args: list[str], kill_at: str | None = None) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k != "FOWT_MDAO_KILL_AT"} | {"OMP_NUM_THREADS": "1"}
    if kill_at is not None:
        env["FOWT_MDAO_KILL_AT"] = kill_at
    cmd = [sys.executable, "-m", "fowt_mdao.cli", *args]
    return subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True, timeout=900)


def _killed_while_writing(args: list[str], folder: Path, name: str) -> None:
    """Run ``args`` until it is killed while writing ``folder/name``; assert exactly that happened."""
    done = _cli(args, kill_at=name)
    assert done.returncode == -signal.SIGKILL, done.stderr[-2000:]
    assert not (folder / name).exists()
    assert len(list(folder.glob(f".{name}.*.tmp"))) == 1  # the interrupted write's temporary


def _plant_stale(folder: Path, name: str) -> Path:
    stale = folder / f".{name}.planted.tmp"
    stale.write_text("left by an earlier interrupted run")
    return stale


def _resumed(args: list[str], folder: Path) -> None:
    done = _cli(args)
    assert done.returncode == 0, done.stderr[-2000:]
    assert not list(folder.glob(".*.tmp"))


def test_run(tmp_path, cache_dir, hydro_problem):
    """Killed while writing the sixth case's time series (case 2.1): the re-run completes all 12."""
    out = tmp_path / "out"
    args = ["--cache-dir", str(cache_dir), "run", "cases/verification.yaml", "--design", DESIGN, "--out", str(out)]
    args.append("--save-timeseries")
    _killed_while_writing(args, out, "timeseries_2.1.csv")
    before = sorted(p.name for p in out.glob("timeseries_*.csv"))
    assert before == [f"timeseries_1.{k}.csv" for k in range(1, 6)] and not (out / "summary.json").exists()
    _plant_stale(out, "summary.json")
    _resumed(args, out)
    summary = json.loads((out / "summary.json").read_text())
    assert len(summary["cases"]) == 12
    for cid in summary["cases"]:
        lines = (out / f"timeseries_{cid}.csv").read_text().splitlines()
        assert len(lines) == 72001  # header plus every row of the 1 h record, written once


def test_evaluate(tmp_path, cache_dir, hydro_problem):
    """Killed while writing evaluation.json, after every case's time series: the re-run writes it whole."""
    dlc, out = tmp_path / "dlc.yaml", tmp_path / "out"
    dlc.write_text(yaml.safe_dump(small_dlc()))
    args = ["--cache-dir", str(cache_dir), "evaluate", DESIGN, "--dlc", str(dlc), "--save-timeseries"]
    args += ["--out", str(out)]
    _killed_while_writing(args, out, "evaluation.json")
    _plant_stale(out, "timeseries_F03.csv")
    _resumed(args, out)
    ev = json.loads((out / "evaluation.json").read_text())
    assert set(ev["fatigue"]["fairlead"]["per_case"]) == {"F03", "F05"}
    assert sorted(p.name for p in out.glob("timeseries_*.csv")) == [
        "timeseries_F03.csv",
        "timeseries_F05.csv",
        "timeseries_U01.csv",
    ]


def test_mooring_dataset(tmp_path, cache_dir):
    """Killed while writing shard 1 of 3: the re-run keeps shard 0, writes 1 and 2, every DOE row once."""
    pytest.importorskip("moordyn")
    raw = yaml.safe_load((ROOT / "datasets" / "mooring_dataset.yaml").read_text())
    raw.update(design=DESIGN, n_samples=6, shard_size=2, record_s=90.0, discard_s=30.0, ramp_s=10.0)
    cfg, out = tmp_path / "cfg.yaml", tmp_path / "out"
    cfg.write_text(yaml.safe_dump(raw))
    shards = out / "shards"
    args = ["--cache-dir", str(cache_dir), "mooring-dataset", str(cfg), "--out", str(out)]
    _killed_while_writing(args, shards, "shard_00001.npz")
    first = (shards / "shard_00000.npz").stat().st_mtime_ns
    _plant_stale(shards, "shard_00002.npz")
    _resumed(args, shards)
    assert (shards / "shard_00000.npz").stat().st_mtime_ns == first  # finished work is not redone
    rows = [np.load(p)["status_rows"] for p in sorted(shards.glob("shard_*.npz"))]
    assert np.array_equal(np.concatenate(rows), np.arange(6))


def test_bem_dataset(tmp_path):
    """Killed while writing shard 1 of 3 (tiny Capytaine meshes): the re-run equals an uninterrupted run."""
    from fowt_mdao.surrogates.bem_dataset import load_dataset

    cfg, out, ref = tmp_path / "cfg.yaml", tmp_path / "out", tmp_path / "ref"
    cfg.write_text(yaml.safe_dump(_test_module("surrogates/test_bem_dataset.py").tiny()))
    shards = out / "shards"
    args = ["bem-dataset", str(cfg), "--out"]
    _killed_while_writing([*args, str(out)], shards, "shard_00001.npz")
    _plant_stale(shards, "shard_00002.npz")
    _resumed([*args, str(out)], shards)
    _resumed([*args, str(ref)], ref / "shards")
    a, b = load_dataset(ref), load_dataset(out)
    assert np.array_equal(b["sample_id"], np.arange(6)) and np.array_equal(a["sample_id"], b["sample_id"])
    np.testing.assert_allclose(b["targets"], a["targets"], rtol=1e-10)


def test_aero_precompute(tmp_path):
    """Killed while writing the 6 m/s shard (short, coarse turbulence): the re-run reuses 5 m/s and finishes."""
    work, table = tmp_path / "work", tmp_path / "aero.npz"
    args = ["aero-precompute", "--wind", "5,6,7", "--duration", "120", "--dt", "0.5", "--n-grid", "3"]
    args += ["--work", str(work), "--out", str(table)]
    _killed_while_writing(args, work, "shard_U06.00.npz")
    first = (work / "shard_U05.00.npz").stat().st_mtime_ns
    _plant_stale(tmp_path, "aero.npz")
    _resumed(args, work)
    assert not list(tmp_path.glob(".*.tmp"))
    assert (work / "shard_U05.00.npz").stat().st_mtime_ns == first
    from fowt_mdao.io.aero_table_file import read_aero_table

    assert np.array_equal(read_aero_table(table).wind_speed, [5.0, 6.0, 7.0])


def test_mooring_train(tmp_path):
    """Killed while writing the model file: no model is left half-written; the re-run writes a loadable one."""
    pytest.importorskip("torch")
    from fowt_mdao.surrogates.mooring_surrogate import MooringPredictor

    helpers = _test_module("surrogates/test_mooring_train.py")
    helpers._shards(tmp_path / "data")
    cfg = tmp_path / "train.yaml"
    small = helpers._config(delta_s=[0.1], width=[16], max_epochs=5, patience=5, row_stride=4)
    cfg.write_text(yaml.safe_dump(small))
    model = tmp_path / "model.npz"
    args = ["mooring-train", "--data", str(tmp_path / "data"), "--config", str(cfg), "--out", str(model)]
    args += ["--dataset-config", str(ROOT / "datasets" / "mooring_dataset.yaml")]
    _killed_while_writing(args, tmp_path, "model.npz")
    _resumed(args, tmp_path)
    assert MooringPredictor.load(model).metadata["delta_s"] == 0.1


def test_bem_train(tmp_path):
    """Killed while writing the model file (the shipped dataset, a 5-epoch network): the re-run writes it whole."""
    pytest.importorskip("torch")
    from fowt_mdao.surrogates.bem_surrogate import BemPredictor

    cfg = tmp_path / "train.yaml"
    small = dict(depth=[1], width=[8], activation=["relu"], learning_rate=[0.01], max_epochs=5, batch_size=512)
    cfg.write_text(yaml.safe_dump(small | dict(patience=5, seed=0, tolerance=0.05)))
    model = tmp_path / "model.npz"
    args = ["bem-train", "--config", str(cfg), "--out", str(model), "--report", str(tmp_path / "metrics.json")]
    _killed_while_writing(args, tmp_path, "model.npz")
    _plant_stale(tmp_path, "metrics.json")
    _resumed(args, tmp_path)
    assert BemPredictor.load(model).metadata["chosen"]["width"] == 8
