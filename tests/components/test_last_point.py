"""A component's last evaluation is reused at the same inputs, bit for bit, and never at others."""

import numpy as np
import openmdao.api as om
import pytest

from fowt_mdao.adapters.moorpy_statics import MoorPyMooring
from fowt_mdao.components import aero_lookup
from fowt_mdao.components._memo import LastPoint
from fowt_mdao.components.mooring_statics import MooringStatics
from fowt_mdao.model import build_problem
from fowt_mdao.options import mooring_options
from tests.components.test_aero_lookup_component import PITCH, TI, U
from tests.components.test_mooring_tension import geometry


def test_a_key_tells_moved_and_complex_inputs_apart():
    last = LastPoint(["a", "b"])
    point = {"a": np.array([1.0]), "b": np.array([2.0, 3.0])}
    key = last.key(point)
    last.store(key, {"y": np.array([5.0])}, state="solved")
    assert last.matches(last.key({k: v.copy() for k, v in point.items()}))
    assert not last.matches(last.key(point | {"b": np.array([2.0, 3.0 + 1e-15])}))
    assert not last.matches(last.key(point | {"a": np.array([1.0 + 0j])}))
    out: dict = {}
    assert last.recall(key, out) and out == {"y": np.array([5.0])} and last.state == "solved"
    last.clear()
    assert not last.recall(key, {})


def _set_up(comp):
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("c", comp)
    prob.setup()
    return comp


def _counting(monkeypatch, owner, name: str) -> list:
    calls: list = []
    original = getattr(owner, name)

    def counted(*args, **kwargs):
        calls.append(args)
        return original(*args, **kwargs)

    monkeypatch.setattr(owner, name, counted)
    return calls


def test_mooring_statics_solves_each_point_once(design, monkeypatch):
    """Compute, compute again and linearise at one point: one MoorPy solve, the same outputs as a fresh one."""
    point = {k: np.array([v]) for k, v in geometry(design).items()}
    point |= {"mean_surge": np.array([12.0]), "mean_heave": np.array([-0.8]), "mean_pitch": np.array([0.05])}
    comp = _set_up(MooringStatics(**mooring_options(design), partials="balance"))
    solves = _counting(monkeypatch, MoorPyMooring, "state")
    first: dict = {}
    comp.compute(point, first)
    again: dict = {}
    comp.compute({k: v.copy() for k, v in point.items()}, again)
    partials: dict = {}
    comp.compute_partials(point, partials)
    assert len(solves) == 1
    assert all(np.array_equal(first[k], again[k]) for k in first)
    assert np.array_equal(partials["mooring_force_surge", "mean_surge"], -first["k_moor_11"])
    comp.compute(point | {"mean_surge": np.array([12.5])}, {})
    assert len(solves) == 2
    comp.reset_warm_start()
    comp.compute(point, {})
    assert len(solves) == 3


def test_aero_lookup_looks_up_each_point_once(design, monkeypatch):
    from fowt_mdao.io.aero_table_file import read_aero_table
    from fowt_mdao.physics.time_series import fft_grid

    table = read_aero_table(design.turbine.aero_table)
    grid = fft_grid(table.duration, 0.05, None, 2.5)
    comp = _set_up(aero_lookup.AeroLookup(table=table, grid=grid, hub_height=90.0, overhang=5.0, shaft_tilt_deg=5.0))
    lookups = _counting(monkeypatch, aero_lookup, "lookup")
    point = {"wind_speed": np.array([U]), "turbulence_intensity": np.array([TI]), "mean_pitch": np.array([PITCH])}
    outputs: list[dict] = [{}, {}, {}]
    comp.compute(point, outputs[0])
    comp.compute(point, outputs[1])
    assert len(lookups) == 1
    assert all(np.array_equal(outputs[0][k], outputs[1][k]) for k in outputs[0])
    comp.compute(point | {"mean_pitch": np.array([PITCH + 1e-4])}, outputs[2])
    assert len(lookups) == 2 and outputs[2]["aero_thrust"] != outputs[0]["aero_thrust"]


@pytest.mark.parametrize("case_id", ["1.1", "3.2"])
def test_broyden_statics_give_the_results_of_solving_every_call(design, cases, cache_dir, monkeypatch, case_id):
    """A wave-only and the rated case: the statics with the memo equal those that solve at every call.

    With the memo the statics solve once per point Broyden visits (measured: 2 and 5 solves for the
    8 and 23 calls of compute and linearisation).
    """
    names = ["mean_surge", "mean_heave", "mean_pitch", "loaded_fairlead_tension", "k_moor_11"]
    solves = _counting(monkeypatch, MooringStatics, "_system")  # called by each MoorPy solve of the statics
    points: set = set()
    calls: list = []
    compute = MooringStatics.compute

    def recorded(self, inputs, outputs):
        points.add(tuple(float(inputs[n][0]) for n in names[:3]))
        calls.append(None)
        compute(self, inputs, outputs)

    monkeypatch.setattr(MooringStatics, "compute", recorded)
    prob = build_problem(design, cases, [case_id], cache_dir=cache_dir)
    prob.run_model()
    path = f"cases.case_{case_id.replace('.', '_')}."
    memo = {n: prob.get_val(path + n).copy() for n in names}
    assert len(solves) == len(points) < len(calls)
    monkeypatch.setattr(LastPoint, "matches", lambda self, key: False)
    fresh = build_problem(design, cases, [case_id], cache_dir=cache_dir)
    fresh.run_model()
    assert all(np.array_equal(memo[n], fresh.get_val(path + n)) for n in names)
