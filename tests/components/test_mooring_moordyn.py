"""MooringTensionMoorDyn: the registered ``moordyn`` mooring-loads method, against the quasi-static loads."""

import numpy as np
import openmdao.api as om
import pytest
from openmdao.utils.assert_utils import assert_check_partials, assert_near_equal

from fowt_mdao.components.mooring_moordyn import MooringTensionMoorDyn
from fowt_mdao.components.mooring_tension import MooringTensionQuasiStatic
from fowt_mdao.options import mooring_loads_options, mooring_options
from fowt_mdao.registry import disciplines, mooring_loads_component
from tests.components.test_dynamics_component import scaled
from tests.components.test_mooring_tension import geometry

DT = 0.5
STEP_M, STEP_RAD = 3e-4, 3e-6  # the check's steps of the motion records
N_TIME = 241  # 120 s


def slow_record() -> dict:
    """A 400 s surge oscillation of 3 m: slow enough for the line to stay quasi-static."""
    t = np.arange(N_TIME) * DT
    ramp = np.clip(t / 60.0, 0.0, 1.0)
    return {
        "surge_ts": 3.0 * ramp * np.sin(2 * np.pi * t / 400.0),
        "heave_ts": np.zeros(N_TIME),
        "pitch_ts": np.zeros(N_TIME),
    }


def run(component, design) -> dict:
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("t", component, promotes=["*"])
    prob.setup()
    for name, value in geometry(design).items():
        prob.set_val(name, value)
    for name, value in slow_record().items():
        prob.set_val(name, value)
    prob.set_val("fairlead_tension", [1.0, 0.5, 0.5])  # line 0 (upwind, heading 180 deg) is picked
    prob.run_model()
    return {k: prob.get_val(f"fairlead_{k}_ts").copy() for k in ("tension", "fx", "fz")}


def test_moordyn_is_a_registered_method(design):
    assert mooring_loads_component("moordyn") is MooringTensionMoorDyn
    opts = mooring_loads_options(design, "moordyn", DT)
    assert opts["dt"] == DT and set(opts["line_hydro"]) == {
        "normal_drag_coefficient",
        "axial_drag_coefficient",
        "normal_added_mass_coefficient",
        "axial_added_mass_coefficient",
    }
    changed = design.model_copy(update={"mooring_loads": design.mooring_loads.model_copy(update={"method": "moordyn"})})
    assert disciplines(changed, "C1")["mooring_loads"] == "moordyn"


def test_slow_motion_matches_the_quasi_static_loads(design):
    """A slowly moved line carries its catenary tension: MoorDyn equals MoorPy within line-dynamics noise."""
    pytest.importorskip("moordyn")
    opts = mooring_loads_options(design, "moordyn", DT)
    opts.pop("method")
    dyn = run(MooringTensionMoorDyn(n_time=N_TIME, **mooring_options(design), **opts), design)
    qs = run(MooringTensionQuasiStatic(n_time=N_TIME, **mooring_options(design)), design)
    assert np.all(np.isfinite(dyn["tension"]))
    settled = slice(int(20 / DT), None)  # past MoorDyn's start-up transient
    # relative error over the record (norm), measured 0.18 % (tension) and 0.16 % (fz), 1.0 % at the
    # worst sample: line drag and seabed contact at 0.05 m/s; held at twice the measured
    assert_near_equal(dyn["tension"][settled], qs["tension"][settled], tolerance=3.5e-3)
    assert_near_equal(dyn["fz"][settled], qs["fz"][settled], tolerance=3.2e-3)


def test_partials_against_central_differences(design):
    """Forward products (two MoorDyn runs each) and reverse (the full Jacobian) against central differences."""
    pytest.importorskip("moordyn")
    n, dt = 11, 0.5
    opts = mooring_loads_options(design, "moordyn", dt)
    opts.pop("method")
    comp = MooringTensionMoorDyn(n_time=n, **mooring_options(design), **opts)
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("t", comp, promotes=["*"])
    prob.setup()
    for name, value in geometry(design).items():
        prob.set_val(name, value)
    t = np.arange(n) * dt
    prob.set_val("surge_ts", 2.0 * np.sin(2 * np.pi * t / 8.0))
    prob.set_val("heave_ts", 0.5 * np.sin(2 * np.pi * t / 6.0))
    prob.set_val("pitch_ts", 0.02 * np.sin(2 * np.pi * t / 7.0))
    prob.set_val("fairlead_tension", [1.0, 0.5, 0.5])
    prob.run_model()
    # the check's own steps differ from the component's (1 mm, 1e-5 rad, the geometry steps) and
    # sit where its truncation and MoorDyn's round-off are both small
    for wrt, step in (
        (["surge_ts", "heave_ts"], STEP_M),
        (["fairlead_radius", "fairlead_z", "anchor_radius", "line_length"], 1e-3),
        (["pitch_ts"], STEP_RAD),
        (["chain_diameter"], 3e-4),
    ):
        comp.set_check_partial_options(wrt=wrt, step=step, form="central")
    data = prob.check_partials(method="fd", form="central", step=1e-6, out_stream=None)
    assert not any(np.any(v["J_fwd"]) for (_, wrt), v in data["t"].items() if wrt == "fairlead_tension")
    # per block relative to its largest entry: measured at most 8.4e-5 (fz against the fairlead
    # height), held at 1.7e-4; the reverse products are the same differences, transposed
    assert_check_partials(scaled(data), atol=1.7e-4, rtol=0.0)


def test_reverse_mode_on_a_long_record_is_refused_by_name(design):
    """A reverse product of a 1 h record would need a 373 GB Jacobian: a clear error, before any run."""
    n = 72000
    opts = mooring_loads_options(design, "moordyn", 0.05)
    opts.pop("method")
    comp = MooringTensionMoorDyn(n_time=n, **mooring_options(design), **opts)
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("t", comp, promotes=["*"])
    prob.setup()
    inputs = {name: prob.get_val(name) for name in (*geometry(design), "surge_ts", "heave_ts", "pitch_ts")}
    inputs["fairlead_tension"] = np.array([1.0, 0.5, 0.5])
    with pytest.raises(RuntimeError, match="forward mode"):
        comp._full_jacobian(inputs)
