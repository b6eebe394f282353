"""MooringTensionQuasiStatic: shapes and units, agreement with MoorPy, table reuse, failures, wiring."""

import numpy as np
import openmdao.api as om
import pytest
from openmdao.utils.assert_utils import assert_check_partials

from fowt_mdao.adapters.moorpy_statics import MoorPyMooring
from fowt_mdao.components.mooring_statics import MOORING_GEOMETRY
from fowt_mdao.components.mooring_tension import MooringTensionQuasiStatic
from fowt_mdao.components.time_synthesis import TimeSeries
from fowt_mdao.options import mooring_options
from fowt_mdao.physics.time_series import fft_grid
from tests.components.test_dynamics_component import scaled

N_TIME = 3000
OUTPUTS = ["fairlead_tension_ts", "fairlead_fx_ts", "fairlead_fz_ts"]


def geometry(design) -> dict:
    m = design.mooring
    values = [m.chain.nominal_diameter_m, m.fairlead_radius_m, m.fairlead_z_m, m.anchor_radius_m]
    return dict(zip(MOORING_GEOMETRY, [*values, m.unstretched_length_m]))


def record(n: int, mean_surge: float, seed: int = 0) -> dict:
    rng = np.random.default_rng(seed)
    t = np.arange(n) * 0.05
    sway = [np.sin(2 * np.pi * t / p + rng.uniform(0, 2 * np.pi)) for p in (100.0, 31.0, 9.0)]
    return {
        "surge_ts": mean_surge + 2.0 * sway[0] + 1.0 * sway[2],
        "heave_ts": 0.4 * sway[1],
        "pitch_ts": np.deg2rad(4.0 + 1.5 * sway[1] + 0.5 * sway[2]),
    }


def make_problem(design, n_time=N_TIME):
    prob = om.Problem(reports=False)
    comp = MooringTensionQuasiStatic(n_time=n_time, **mooring_options(design))
    prob.model.add_subsystem("tension", comp, promotes=["*"])
    prob.setup()
    for name, value in geometry(design).items():
        prob.set_val(name, value)
    return prob, comp


def moorpy_direct(design, comp) -> MoorPyMooring:
    """Direct MoorPy model of the component's geometry inputs."""
    o = comp.options
    inputs = {name: np.array(value) for name, value in geometry(design).items()}
    return MoorPyMooring(comp.layout(inputs), o["water_depth"], o["rho"], o["g"])


@pytest.fixture(scope="module")
def direct(design):
    return moorpy_direct(design, MooringTensionQuasiStatic(n_time=1, **mooring_options(design)))


def set_record(prob, rec):
    for name, value in rec.items():
        prob.set_val(name, value)


@pytest.mark.parametrize("mean_surge", [0.0, 15.0])
def test_oc3_record_matches_moorpy(design, direct, mean_surge):
    prob, _ = make_problem(design)
    rec = record(N_TIME, mean_surge)
    set_record(prob, rec)
    prob.run_model()
    up = direct.layout.upwind_line
    steps = np.arange(0, N_TIME, 25)
    ref = np.array([direct.state(np.array([rec[k][i] for k in rec])).fairlead_tension[up] for i in steps])
    got = prob.get_val("fairlead_tension_ts")
    assert got.shape == (N_TIME,)
    assert np.abs(got[steps] / ref - 1).max() < 5e-3  # the requirement; measured ~1e-6
    fx, fz = prob.get_val("fairlead_fx_ts"), prob.get_val("fairlead_fz_ts")
    assert np.all(fx > 0) and np.all(fz > 0)
    np.testing.assert_allclose(np.hypot(fx, fz), got, rtol=1e-5)


def test_outputs_carry_units_and_descriptions(design):
    prob, _ = make_problem(design, n_time=10)
    meta = prob.model.tension.get_io_metadata(metadata_keys=["units", "desc", "shape"])
    for name in OUTPUTS:
        assert meta[name]["units"] == "N" and meta[name]["desc"] and meta[name]["shape"] == (10,)
    assert meta["pitch_ts"]["units"] == "rad" and meta["surge_ts"]["units"] == "m"
    assert all(m["units"] and m["desc"] for m in meta.values())
    prob.set_val("surge_ts", 1000.0, units="mm")  # unit conversion on the way in
    prob.run_model()
    assert np.allclose(prob.get_val("fairlead_tension_ts", units="kN"), prob.get_val("fairlead_tension_ts")[0] / 1e3)


def test_table_is_reused_for_the_same_record_and_rebuilt_when_needed(design):
    prob, comp = make_problem(design)
    set_record(prob, record(N_TIME, 0.0))
    prob.run_model()
    first = comp._table
    prob.run_model()
    assert comp._table is first  # same inputs, same box: no MoorPy solves
    set_record(prob, record(N_TIME, 10.0))  # leaves the old table: rebuilt, not extrapolated
    prob.run_model()
    assert comp._table is not first and comp._table.covers(
        *(prob.get_val(k) for k in ("surge_ts", "heave_ts", "pitch_ts"))
    )
    before = prob.get_val("fairlead_tension_ts").copy()
    prob.set_val("line_length", geometry(design)["line_length"] - 2.0)  # shorter line: tauter, new table
    prob.run_model()
    assert np.all(prob.get_val("fairlead_tension_ts") > before)


@pytest.mark.parametrize("surge", [120.0, np.nan])
def test_failures_become_analysis_errors(design, surge):
    prob, _ = make_problem(design, n_time=5)
    prob.set_val("surge_ts", np.full(5, surge))
    with pytest.raises(om.AnalysisError):
        prob.run_model()


def test_wired_after_time_series(design):
    grid = fft_grid(600.0, 0.5, 0.05, 2.0)
    model = om.Group()
    model.add_subsystem("time_series", TimeSeries(grid=grid, seed=1, hub_height=90.0), promotes=["*"])
    model.add_subsystem(
        "tension", MooringTensionQuasiStatic(n_time=grid.n_time, **mooring_options(design)), promotes=["*"]
    )
    prob = om.Problem(model, reports=False)
    prob.setup()
    for name, value in geometry(design).items():
        prob.set_val(name, value)
    n = grid.k_hi - grid.k_lo
    prob.set_val("wave_psd", np.full(n, 0.5))
    prob.set_val("rao_surge_re", np.full(n, 1.0))
    prob.set_val("rao_pitch_re", np.full(n, 0.01))
    prob.set_val("mean_surge", 12.0)
    prob.set_val("mean_pitch", np.deg2rad(3.0))
    prob.run_model()
    tension = prob.get_val("fairlead_tension_ts")
    assert tension.shape == (grid.n_time,) and np.std(tension) > 0
    eta = [prob.get_val(k)[7] for k in ("surge_ts", "heave_ts", "pitch_ts")]
    direct = moorpy_direct(design, model.tension)
    state = direct.state(np.array(eta))
    assert abs(tension[7] / state.fairlead_tension[direct.layout.upwind_line] - 1) < 5e-3


def test_declared_partials(design):
    """Diagonal in time against the motions, central differences in the geometry (table rebuilt)."""
    prob, _ = make_problem(design, n_time=40)
    set_record(prob, {k: v[:40] for k, v in record(40, 8.0).items()})
    prob.set_val("fairlead_tension", [1.0, 0.5, 0.5])
    prob.run_model()
    data = prob.check_partials(method="fd", form="central", step=1e-3, step_calc="abs", out_stream=None)
    assert len(data["tension"]) == 3 * (3 + 5)  # the mean tensions only pick the line
    # per block relative to its largest entry: measured at most 4.2e-4 (the check's wider steps,
    # 1 mm and 1 mrad, across the table's spline against the component's), held at 8.5e-4
    assert_check_partials(scaled(data), atol=8.5e-4, rtol=0.0)
