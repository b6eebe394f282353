"""The 12 verification cases of the reference design against the committed golden summary (relative 1e-6).

The golden file is ``make demo``'s summary.json without timings (``benchmarks/verification_table.py
--update-golden``); the README's C1 table is generated from it, which the second test checks.
"""

import importlib.util
import json
from pathlib import Path

import pytest

from fowt_mdao.model import build_problem
from fowt_mdao.workflows import case_statistics, run_model_named

ROOT = Path(__file__).resolve().parents[2]
GOLDEN = ROOT / "tests" / "regression" / "golden_summary.json"


def _table_module():
    spec = importlib.util.spec_from_file_location("verification_table", ROOT / "benchmarks" / "verification_table.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _flatten(tree, prefix=""):
    if isinstance(tree, dict):
        for k, v in tree.items():
            yield from _flatten(v, f"{prefix}{k}.")
    else:
        yield prefix[:-1], tree


@pytest.fixture(scope="module")
def golden():
    return json.loads(GOLDEN.read_text())


def _scale(cases: dict, key: str) -> float:
    """Magnitude a statistic is compared at: |mean| + std of its quantity in its case, else the value."""
    parts = key.split(".")
    if len(parts) == 3 and parts[1] in ("mean", "std", "max"):
        c = cases[parts[0]]
        return abs(c["mean"][parts[2]]) + c["std"][parts[2]]
    return 0.0


def test_verification_cases_match_the_golden_summary(design, cases, cache_dir, golden):
    """Every statistic within 1e-6 of the golden value, relative to the value or to its quantity's scale.

    A maximum near zero (heave in a wave-only case) is compared at its quantity's |mean| + std, so
    that round-off of the 1 h record at 1e-8 m does not count as a change.
    """
    prob = build_problem(design, cases, cache_dir=cache_dir)
    run_model_named(prob)
    now = {cid: case_statistics(prob, cid, case) for cid, case in cases.cases.items()}
    ref = dict(_flatten(golden["cases"]))
    got = dict(_flatten(now))
    assert got.keys() == ref.keys()
    bad = []
    for key, want in ref.items():
        have = got[key]
        if isinstance(want, float):
            if abs(have - want) > 1e-6 * max(abs(want), _scale(golden["cases"], key)) + 1e-12:
                bad.append(f"{key}: {have!r} != {want!r}")
        elif have != want:
            bad.append(f"{key}: {have!r} != {want!r}")
    assert not bad, "\n".join(bad)


def test_readme_table_is_generated_from_the_golden_summary(golden):
    table = _table_module()
    readme = (ROOT / "README.md").read_text()
    assert table.replace_table(readme, table.render(golden)) == readme
