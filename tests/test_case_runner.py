"""CaseRunner: cases of one structure share a problem, and a case's result does not depend on what ran before."""

import numpy as np

from fowt_mdao.model import build_problem
from fowt_mdao.options import case_group_name
from fowt_mdao.workflows.case_runner import CaseRunner, run_model_named

OUTPUTS = ("mean_surge", "mean_pitch", "fairlead_tension_ts", "surge_ts", "tower_base_my_ts")


def _values(prob, slot: str) -> dict[str, np.ndarray]:
    return {name: prob.get_val(f"cases.{case_group_name(slot)}.{name}").copy() for name in OUTPUTS}


def test_cases_of_one_structure_share_a_problem_and_match_fresh_problems(design, cases, cache_dir):
    """1.1 and 1.3 (waves) run on one problem, 2.2 (wind) on another; each equals its own fresh problem.

    2.2 after 1.3 and 1.3 after 2.2 and 1.1: the static equilibrium, MoorPy and Broyden's Jacobian
    restart as after set-up, so the values are bit for bit those of a problem built for the case alone.
    """
    runner = CaseRunner(design, cases, cache_dir=cache_dir)
    got = {}
    for cid in ("1.1", "1.3", "2.2"):
        prob, slot = runner.run(cid)
        got[cid] = (id(prob), slot, _values(prob, slot))
    assert got["1.1"][0] == got["1.3"][0] and got["1.3"][1] == "1.1"  # the slot of the first wave case
    assert got["2.2"][0] != got["1.1"][0] and got["2.2"][1] == "2.2"
    for cid in ("1.3", "2.2"):
        fresh = build_problem(design, cases, [cid], cache_dir=cache_dir, statics_partials="balance")
        run_model_named(fresh)
        for name, value in _values(fresh, cid).items():
            np.testing.assert_array_equal(got[cid][2][name], value, err_msg=f"case {cid}: {name}")


def test_the_balance_partials_alone_give_the_full_models_results(design, cases, cache_dir):
    """A problem that only runs declares only dF/d(eta) = -K of the mooring statics: the same solve.

    The static balance's Jacobian is the same; only the linear system around it is smaller, so the
    values agree to round-off: case 1.3's fairlead tension by 3.3e-15 of its peak, mean surge by
    1.4e-16 (case 2.2 bit for bit); held at 1e-14 of each output's peak.
    """
    values = {}
    for partials in ("full", "balance"):
        prob = build_problem(design, cases, ["1.3"], cache_dir=cache_dir, statics_partials=partials)
        run_model_named(prob)
        values[partials] = _values(prob, "1.3")
    for name in OUTPUTS:
        full = values["full"][name]
        assert np.max(np.abs(values["balance"][name] - full)) <= 1e-14 * np.max(np.abs(full)), name


def test_a_case_run_twice_gives_the_same_result(design, cases, cache_dir):
    runner = CaseRunner(design, cases, cache_dir=cache_dir)
    first = _values(*runner.run("2.3"))
    second = _values(*runner.run("2.3"))
    for name in OUTPUTS:
        np.testing.assert_array_equal(first[name], second[name], err_msg=name)
