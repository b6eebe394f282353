"""Commands import only what they use: no Capytaine when the BEM is cached or predicted, no torch, no MoorDyn.

Nor the modules that only cost start-up time: FLife and SciPy's signal and stats modules (the
spectral damages are closed forms; the test suite holds them against FLife), ``openmdao.api`` (whose
driver imports pull in matplotlib), and mpi4py outside ``mpiexec`` (installed with the ``mpi``
extra, and imported by OpenMDAO's ``Problem()`` unless told there is no MPI). matplotlib itself is
not on the list: MoorPy's line module imports pyplot.
"""

import json
import subprocess
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
DESIGN = str(ROOT / "inputs" / "oc3_reference.yaml")
HEAVY = ("capytaine", "torch", "moordyn", "FLife", "scipy.signal", "scipy.stats", "openmdao.api", "mpi4py")
PROBE = (
    "import json, sys\n"
    "from fowt_mdao.cli import main\n"
    "code = main(sys.argv[1:])\n"
    f"print(json.dumps({{'code': code, 'loaded': [m for m in {HEAVY!r} if m in sys.modules]}}))\n"
)


def _loaded(args: list[str]) -> list[str]:
    """The heavy modules a fresh process has imported after the command (which must succeed)."""
    done = subprocess.run([sys.executable, "-c", PROBE, "-q", *args], capture_output=True, text=True, cwd=ROOT)
    assert done.returncode == 0, done.stderr[-2000:]
    report = json.loads(done.stdout.strip().splitlines()[-1])
    assert report["code"] == 0
    return report["loaded"]


def test_run_with_a_cached_bem_and_c2_evaluate_import_no_bem_solver_or_training(tmp_path, cache_dir):
    path = tmp_path / "cases.yaml"
    path.write_text(yaml.safe_dump({"name": "one", "cases": {"w": {"hs_m": 1.0, "tp_s": 8.0}}}))
    run = ["--cache-dir", str(cache_dir), "run", str(path), "--design", DESIGN, "--out", str(tmp_path / "r")]
    _loaded(run)  # fills the cache if no other test has
    assert _loaded(run) == []
    dlc = tmp_path / "dlc.yaml"
    raw = yaml.safe_load((ROOT / "cases" / "design_load_cases.yaml").read_text())
    raw["cases"] = {"F01": raw["cases"]["F01"] | {"probability": 1.0}}
    dlc.write_text(yaml.safe_dump(raw))
    evaluate = ["evaluate", str(ROOT / "inputs" / "oc3_9radii.yaml"), "--dlc", str(dlc), "--model", "C2"]
    assert _loaded([*evaluate, "--out", str(tmp_path / "e")]) == []
