"""Partials at a point do not depend on where the component ran last (check_totals and drivers move it)."""

import numpy as np
import openmdao.api as om

from fowt_mdao.components.mooring_statics import MooringStatics
from fowt_mdao.components.mooring_tension import MooringTensionQuasiStatic
from fowt_mdao.options import mooring_options
from tests.components.test_mooring_tension import geometry, record


def partials_at(comp, point: dict) -> dict:
    partials: dict = {}
    comp.compute_partials(point, partials)
    return {key: np.array(value, copy=True) for key, value in partials.items()}


def moved(point: dict) -> dict:
    """The same point with a 5 m longer line and a 2 m farther anchor."""
    return point | {"line_length": point["line_length"] + 5.0, "anchor_radius": point["anchor_radius"] + 2.0}


def outputs_of(comp, point: dict) -> dict:
    out: dict = {}
    comp.compute(point, out)
    return out


def assert_same_partials(comp, point: dict, tolerance: float) -> None:
    """Partials right after computing the point equal those after computing another point.

    Each block's largest difference relative to its largest entry must stay within ``tolerance``.
    """
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("c", comp)
    prob.setup()
    outputs_of(comp, point)
    fresh = partials_at(comp, point)
    outputs_of(comp, moved(point))
    stale = partials_at(comp, point)
    assert fresh.keys() == stale.keys()
    worst = max(np.abs(stale[k] - v).max() / (np.abs(v).max() or 1.0) for k, v in fresh.items())
    assert worst <= tolerance


def test_mooring_statics(design):
    comp = MooringStatics(**mooring_options(design))
    point = {k: np.array([v]) for k, v in geometry(design).items()}
    point |= {"mean_surge": np.array([12.0]), "mean_heave": np.array([-0.8]), "mean_pitch": np.array([0.05])}
    # the point's system is rebuilt, its catenary solves start afresh: measured 1.2e-6 of each
    # block's largest entry (MoorPy's tolerance; 0.12 before the rebuild), held at 2.4e-6
    assert_same_partials(comp, point, 2.4e-6)


def test_quasi_static_table(design):
    n = 400
    comp = MooringTensionQuasiStatic(n_time=n, **mooring_options(design))
    point = {k: np.array([v]) for k, v in geometry(design).items()} | record(n, 12.0)
    point["fairlead_tension"] = np.array([0.5, 1.0, 0.5])
    # the same table, rebuilt for the point: bit for bit (0.12 of a block before the rebuild)
    assert_same_partials(comp, point, 0.0)
