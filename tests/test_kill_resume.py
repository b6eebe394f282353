"""kill -9 during ``fowt-mdao run`` / ``evaluate``: nothing half-written is left, and a re-run completes."""

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _cmd(args: list[str], cache_dir) -> list[str]:
    return [sys.executable, "-m", "fowt_mdao.cli", "--cache-dir", str(cache_dir), *args]


def _kill_after_first_file(cmd: list[str], out: Path, timeout: float = 240.0) -> None:
    """Start ``cmd`` and SIGKILL it as soon as its first output file appears (mid-run); assert it was killed."""
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    t0 = time.monotonic()
    while proc.poll() is None and time.monotonic() - t0 < timeout:
        if out.exists() and any(p.is_file() for p in out.iterdir()):
            os.kill(proc.pid, signal.SIGKILL)
            break
        time.sleep(0.05)
    assert proc.wait(timeout=30) == -signal.SIGKILL  # killed mid-run, not finished before the kill


def _complete_json_or_absent(path: Path) -> None:
    if path.exists():
        json.loads(path.read_text())  # atomic writes: never a truncated file


@pytest.mark.parametrize(
    ("args", "result"),
    [
        (["run", "cases/verification.yaml", "--design", "inputs/oc3_reference.yaml"], "summary.json"),
        (["evaluate", "inputs/oc3_reference.yaml", "--save-timeseries"], "evaluation.json"),
    ],
)
def test_kill_then_rerun(tmp_path, cache_dir, hydro_problem, args, result):
    """The session's BEM cache is warm (hydro_problem), so the run is in its case phase when killed."""
    out = tmp_path / "out"
    cmd = _cmd([*args, "--out", str(out)], cache_dir)
    _kill_after_first_file(cmd, out)
    _complete_json_or_absent(out / result)
    for f in out.iterdir():
        if f.suffix == ".csv":  # every CSV there is whole: header plus all rows of a 1 h record
            assert len(f.read_text().splitlines()) == 72001, f
        if f.suffix == ".png":
            assert f.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", f
    assert subprocess.run(cmd, cwd=ROOT, capture_output=True).returncode == 0
    data = json.loads((out / result).read_text())
    assert data["timing_s"]["per_case"] and not [p for p in out.iterdir() if p.name.endswith(".tmp")]
