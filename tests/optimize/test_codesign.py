"""Spar and mooring co-design: a small C2 run lowers the cost within every limit; hull totals against differences.

Assertions here without a measurement beside them are identities: their tolerance is
floating-point round-off (measured 0).
"""

import json
from pathlib import Path

import numpy as np
import pytest
import yaml

from fowt_mdao.cli import main
from fowt_mdao.config import InputError
from fowt_mdao.config.codesign import load_codesign
from fowt_mdao.optimize.codesign import build_codesign, set_fatigue_limits
from fowt_mdao.workflows import run_model_named

pytest.importorskip("cyipopt")
ROOT = Path(__file__).resolve().parents[2]
CONFIG = ROOT / "cases" / "codesign.yaml"


def _config(tmp_path: Path, **changes) -> Path:
    doc = yaml.safe_load(CONFIG.read_text())
    doc["design"] = str(ROOT / "inputs" / "oc3_9radii.yaml")
    doc["cases"] = str(ROOT / "cases" / "design_load_cases.yaml")
    for key, value in changes.items():
        section, _, name = key.partition("__")
        if name:
            doc[section][name] = value
        else:
            doc[section] = value
    path = tmp_path / "codesign.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


@pytest.fixture(scope="module")
def small_codesign(tmp_path_factory, cache_dir) -> tuple[Path, Path]:
    """Two conditions (rated fatigue F05, ultimate U01), two IPOPT iterations from a feasible start.

    The offset limit is widened to 15 % of the depth so that the reference design starts feasible
    (its largest offset is 117 % of the 10 % limit in F05). Returns the file and the result.
    """
    tmp_path = tmp_path_factory.mktemp("codesign")
    cfg = _config(
        tmp_path,
        case_ids=["F05", "U01"],
        constraints__max_offset_fraction_of_depth=0.15,
        driver__max_iter=2,
        driver__backend="cyipopt",
    )
    out = tmp_path / "out"
    assert main(["--cache-dir", str(cache_dir), "optimize", str(cfg), "--out", str(out)]) == 0
    return cfg, out / "optimization.json"


def test_a_small_codesign_lowers_the_cost_within_every_limit(small_codesign):
    r = json.loads(small_codesign[1].read_text())
    first, last = r["initial"], r["final"]
    for point in (first, last):
        parts = point["cost_usd"]
        assert parts["hull_steel"] + parts["ballast"] + parts["mooring_lines"] == pytest.approx(
            parts["total"], rel=1e-15
        )
        assert len(point["design_variables"]["radii_m"]) == 9
    # measured: $3.707M to $3.357M (-9.5 %); held at a 5 % saving
    assert last["cost_usd"]["total"] < 0.95 * first["cost_usd"]["total"]
    # every limit state met within IPOPT's acceptable constraint violation (1e-2 of the scaled
    # constraints); measured largest 0.928 (tower-base fatigue)
    for name, c in last["constraints"].items():
        if name.endswith("_utilisation"):
            assert c["value"] <= 1.0 + 1e-2, name
    assert last["constraints"]["metacentric_height_m"]["margin"] > 0.0
    assert r["fatigue_damage_limits"]["tower_base"] == pytest.approx(first["lifetime_damage"]["tower_base"], rel=1e-15)
    assert r["cases"] == ["F05", "U01"] and r["iterations"] == 2 and r["kind"] == "codesign"
    assert len(r["history"]["total_cost_usd"]) == r["model_evaluations"]
    assert Path(r["history_plot"]).stat().st_size > 10_000  # the Fig. 38-like history figure


def test_the_verification_reports_every_limit_state(small_codesign, tmp_path, cache_dir):
    """C1 with Capytaine on each hull and MoorDyn on each case's loaded line, beside C2's values."""
    cfg, result = small_codesign
    out = tmp_path / "verification.md"
    args = ["--cache-dir", str(cache_dir), "optimize-report", str(cfg), "--result", f"C2={result}", "--out", str(out)]
    assert main(args) == 0
    table = json.loads(out.with_suffix(".json").read_text())
    text = out.read_text()
    for point in ("initial", "final"):
        model, verified = table[point]["point"]["constraints"], table[point]["verified"]["constraints"]
        assert set(verified) == {k for k in model if k.endswith("_utilisation")}
        for key, v in verified.items():
            # C2 against C1 + Capytaine + MoorDyn, relative: the fairlead fatigue measured +4.7 % and
            # +6.6 % (MoorDyn's tension cycles against the surrogate's, cubed by the S-N curve), held
            # at 10 %; the others at most 1.41 % (the tower-base fatigue at the optimum; the natural
            # periods 0.23 %), held at 1.5 %
            bound = {"fatigue_fairlead_utilisation": 0.10}.get(key, 0.015)
            assert abs(v["value"] / model[key]["value"] - 1.0) < bound, (point, key)
            assert v["met"] == (v["value"] <= 1.0) and v["margin"] == pytest.approx(1.0 - v["value"], rel=1e-15)
            if not v["met"]:
                assert "violated" in text


def test_hull_totals_match_central_differences(cache_dir):
    """Cost, GM, mass properties, natural periods and the smooth response statistics against 1 % differences.

    The rainflow damages and the records' peaks are not smooth in the design (cycles and peak
    samples change discretely) and are left to their components' own partial checks.
    """
    cfg, design, dlc = load_codesign(CONFIG)
    periods = cfg.constraints.model_copy(update={"min_natural_period_s": 25.0})
    cfg = cfg.model_copy(update={"case_ids": ["F05"], "constraints": periods})
    prob, _ = build_codesign(cfg, design, dlc, "C2", cache_dir=cache_dir)
    prob.set_val("draft", 110.0, units="m")  # inside the BEM surrogate's 75-120 m, for both steps
    run_model_named(prob)
    set_fatigue_limits(prob, cfg)
    run_model_named(prob)
    of = ["total_cost", "system_metacentric_height", "platform_mass", "platform_cg_z", "platform_pitch_inertia"]
    of += ["heave_period_utilisation", "pitch_period_utilisation"]
    of += [f"cases.case_F05.{name}" for name in ("mean_pitch", "mean_heave", "std_surge", "std_heave", "std_pitch")]
    data = prob.check_totals(
        of=of,
        wrt=["draft", "hull_radii"],
        method="fd",
        form="central",
        step=1e-2,
        step_calc="rel_avg",
        driver_scaling=True,
        out_stream=None,
    )
    rows: dict[str, float] = {}
    for (name, _), v in data.items():
        rows[name] = max(rows.get(name, 0.0), float(np.abs(v["J_fd"]).max()))
    worst = max(
        float(np.abs(v.get("J_fwd", v.get("J_rev")) - v["J_fd"]).max()) / rows[name] for (name, _), v in data.items()
    )
    # each response's row relative to its largest entry: the differences' truncation over 1 %
    # steps and the statics' and Borgman iteration's tolerances, measured 1.49e-3, held at twice
    # that. At the 120 m bound one step left the surrogate's domain (and, with the design's
    # Capytaine fallback, switched model): 1.1e-2 there, with an earlier BEM surrogate.
    assert worst < 3.0e-3


def test_bad_codesign_files_are_named(tmp_path):
    with pytest.raises(InputError, match="case_ids"):
        load_codesign(_config(tmp_path, case_ids=["F05", "X99"]))
    with pytest.raises(InputError, match="wall_thickness_m"):
        load_codesign(
            _config(tmp_path, hull={**yaml.safe_load(CONFIG.read_text())["hull"], "wall_thickness_m": [0.03] * 3})
        )
