"""``fowt-mdao optimize``: a short C2 run writes optimization.json and the history plot; bad files exit 2.

Assertions here without a measurement beside them are exact identities and closed forms: their
tolerance is floating-point round-off (measured 0).
"""

import copy
import json
from pathlib import Path

import numpy as np
import pytest
import yaml
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.cli import main

pytest.importorskip("cyipopt")
ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / "cases" / "mooring_optimization.yaml"


def _config(tmp_path, **changes) -> Path:
    doc = yaml.safe_load(CONFIG.read_text())
    doc["design"] = str(ROOT / "inputs" / "oc3_9radii.yaml")
    doc["cases"] = str(ROOT / "cases" / "verification.yaml")
    for key, value in changes.items():
        section, _, name = key.partition("__")
        if name:
            doc[section][name] = value
        else:
            doc[section] = value
    path = tmp_path / "opt.yaml"
    path.write_text(yaml.safe_dump(doc))
    return path


def test_short_c2_run(tmp_path, cache_dir):
    cfg = _config(tmp_path, driver__max_iter=2)
    out = tmp_path / "out"
    assert main(["--cache-dir", str(cache_dir), "optimize", str(cfg), "--model", "C2", "--out", str(out)]) == 0
    r = json.loads((out / "optimization.json").read_text())
    assert r["model"] == "C2" and r["disciplines"] == {"hydro": "surrogate", "mooring_loads": "surrogate"}
    assert_near_equal(r["initial"]["cost_usd"], 139745.0, 1e-9)  # the calibrated reference line
    assert r["final"]["cost_usd"] < r["initial"]["cost_usd"]
    init = r["initial"]["constraints"]
    assert init["max_offset_m"]["value"] == init["max_offset_m"]["limit"]  # limits: the initial design's values
    for key in ("success", "iterations", "model_evaluations", "wall_time_s", "driver"):
        assert key in r
    assert r["iterations"] <= 2 and r["driver"].startswith(("IpoptDriver", "pyOptSparseDriver"))
    assert (out / "history_C2.png").stat().st_size > 10_000


def _narrowed_surrogate_design(tmp_path, lower_d: float) -> Path:
    """The nine-radius design with a copy of the shipped mooring surrogate whose domain starts at ``lower_d``."""
    from fowt_mdao.config import load_design
    from fowt_mdao.surrogates.mooring_surrogate import MooringPredictor

    sur = MooringPredictor.load(load_design(ROOT / "inputs" / "oc3_9radii.yaml").mooring_loads.surrogate_model)
    meta = copy.deepcopy(sur.metadata)
    meta["domain"]["chain_diameter_m"][0] = lower_d
    MooringPredictor(sur.model, sur.x_scaler, sur.y_scaler, meta).save(tmp_path / "narrow.npz")
    doc = yaml.safe_load((ROOT / "inputs" / "oc3_9radii.yaml").read_text())
    doc["mooring_loads"] = {"method": "surrogate", "surrogate_model": str(tmp_path / "narrow.npz")}
    doc["turbine"]["rotor_file"] = str(ROOT / "inputs" / doc["turbine"]["rotor_file"])
    path = tmp_path / "design.yaml"
    path.write_text(yaml.safe_dump(doc))
    return path


_RUNS: dict[str, dict] = {}


def _failing_run(backend: str, tmp_path_factory, cache_dir) -> dict:
    """optimization.json of a 3-iteration C2 run whose surrogate domain starts at 66 mm (once per backend)."""
    if backend not in _RUNS:
        tmp_path = tmp_path_factory.mktemp(backend)
        cfg = _config(tmp_path, driver__max_iter=3, driver__backend=backend)
        doc = yaml.safe_load(cfg.read_text())
        doc["design"] = str(_narrowed_surrogate_design(tmp_path, 0.066))
        cfg.write_text(yaml.safe_dump(doc))
        out = tmp_path / "out"
        assert main(["--cache-dir", str(cache_dir), "optimize", str(cfg), "--model", "C2", "--out", str(out)]) == 0
        _RUNS[backend] = json.loads((out / "optimization.json").read_text())
    return _RUNS[backend]


@pytest.mark.parametrize("backend", ["cyipopt", "pyoptsparse"])
def test_failed_evaluations_are_flagged_and_the_optimiser_goes_on(backend, tmp_path_factory, cache_dir):
    """The C2 optimum's chain (60.4 mm) lies below a surrogate domain cut at 66 mm: IPOPT steps there,
    such evaluations fail with a flagged domain error (others with a line stretched taut), IPOPT backs
    off and continues, and ends inside the domain."""
    if backend == "pyoptsparse":
        pytest.importorskip("pyoptsparse")
    r = _failing_run(backend, tmp_path_factory, cache_dir)
    assert r["driver"].startswith({"cyipopt": "IpoptDriver", "pyoptsparse": "pyOptSparseDriver"}[backend])
    assert r["failed_evaluations"] == len(r["failures"]) > 0 and r["iterations"] == 3
    assert all(list(f) == ["evaluation", "design_variables", "error"] for f in r["failures"])
    assert all(f["evaluation"] is not None and 0 < f["evaluation"] < r["model_evaluations"] for f in r["failures"])
    domain = [f for f in r["failures"] if "chain_diameter_m" in f["error"]]
    assert domain and all(f["design_variables"]["chain_diameter_m"] < 0.066 for f in domain)
    for failure in r["failures"]:
        assert failure in domain or "taut" in failure["error"]  # each flagged with its named cause
        assert all(np.isfinite(v) for v in failure["design_variables"].values())
    final = r["final"]
    assert 0.066 <= final["design_variables"]["chain_diameter_m"] and final["cost_usd"] < r["initial"]["cost_usd"]
    assert all(np.isfinite(c["value"]) and c["margin"] > -0.01 * c["limit"] for c in final["constraints"].values())


def test_both_drivers_give_the_same_failure_record(tmp_path_factory, cache_dir):
    """The same IPOPT on the same model: the same evaluations fail, with the same errors, on both paths."""
    pytest.importorskip("pyoptsparse")
    ours, theirs = (_failing_run(b, tmp_path_factory, cache_dir) for b in ("cyipopt", "pyoptsparse"))
    assert [(f["evaluation"], f["error"]) for f in ours["failures"]] == [
        (f["evaluation"], f["error"]) for f in theirs["failures"]
    ]
    for a, b in zip(ours["failures"], theirs["failures"], strict=True):
        # the two interfaces hand IPOPT the same numbers, to round-off in its iterates: measured
        # 2.2e-9 to 9.4e-9 over the failed evaluations (the largest at the first failed trial step,
        # each back-off halving it), held at twice the largest
        assert_near_equal(list(a["design_variables"].values()), list(b["design_variables"].values()), 2e-8)
    assert ours["model_evaluations"] == theirs["model_evaluations"]


def test_bad_bounds_exit_2(tmp_path, capsys):
    cfg = _config(tmp_path, design_variables__chain_diameter_m={"lower": 0.09, "upper": 0.08})
    assert main(["optimize", str(cfg), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert "design_variables.chain_diameter_m" in err and "lower must be below upper" in err
    assert not (tmp_path / "o" / "optimization.json").exists()


def test_initial_design_outside_bounds_exit_2(tmp_path, capsys):
    cfg = _config(tmp_path, design_variables__anchor_radius_m={"lower": 900.0, "upper": 929.72})
    assert main(["optimize", str(cfg), "--out", str(tmp_path / "o")]) == 2
    assert "anchor_radius_m" in capsys.readouterr().err
    assert not (tmp_path / "o").exists()  # nothing written
