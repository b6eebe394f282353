"""MooringTensionSurrogate: the quasi-static component's contract, physics limits, domain and fallback."""

import contextlib

import numpy as np
import openmdao.api as om
import pytest
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.components.mooring_loads_surrogate import MooringTensionSurrogate
from fowt_mdao.components.mooring_statics import MOORING_GEOMETRY
from fowt_mdao.components.mooring_tension import MooringTensionQuasiStatic
from fowt_mdao.options import mooring_layout, mooring_options

DT = 0.05
N_TIME = 12000  # 600 s


def geometry(design, **override) -> dict:
    m = design.mooring
    values = [m.chain.nominal_diameter_m, m.fairlead_radius_m, m.fairlead_z_m, m.anchor_radius_m]
    return dict(zip(MOORING_GEOMETRY, [*values, m.unstretched_length_m], strict=True)) | override


def harmonic(period: float, surge_amp: float) -> dict:
    """Surge/heave/pitch oscillation about a loaded mean (15 m, 4 deg), ramped in over 30 s."""
    t = np.arange(N_TIME) * DT
    s = np.clip(t / 30.0, 0.0, 1.0) * np.sin(2 * np.pi * t / period)
    return {"surge_ts": 15.0 + surge_amp * s, "heave_ts": 0.1 * s, "pitch_ts": np.deg2rad(4.0 + 0.5 * s)}


def run(design, cls, rec, fallback="none", **geo):
    kw = {} if cls is MooringTensionQuasiStatic else dict(model_path=design.mooring_loads.surrogate_model, dt=DT)
    if fallback != "none":
        kw["fallback"] = fallback
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("c", cls(n_time=N_TIME, **mooring_options(design), **kw), promotes=["*"])
    prob.setup()
    for name, value in (geometry(design, **geo) | rec).items():
        prob.set_val(name, value)
    prob.run_model()
    return prob


def stats(prob) -> tuple[float, float]:
    t = prob.get_val("fairlead_tension_ts")[2000:]  # after the ramp
    return float(t.mean()), float(t.std())


def test_contract_matches_quasi_static(design):
    """Same input and output names, shapes, units and descriptions as the component it replaces."""
    meta = {}
    for cls in (MooringTensionQuasiStatic, MooringTensionSurrogate):
        prob = run(design, cls, harmonic(60.0, 1.0))
        io = prob.model.c.get_io_metadata(metadata_keys=["shape", "units", "desc"])
        meta[cls] = {k: (v["shape"], v["units"], v["desc"]) for k, v in io.items()}
    assert meta[MooringTensionSurrogate] == meta[MooringTensionQuasiStatic]


def test_slow_motion_is_quasi_static(design):
    """At a 200 s period the line is quasi-static: the surrogate agrees with MoorPy (measured -0.03 %, -0.78 %)."""
    rec = harmonic(200.0, 3.0)
    qs_mean, qs_std = stats(run(design, MooringTensionQuasiStatic, rec))
    su_mean, su_std = stats(run(design, MooringTensionSurrogate, rec))
    assert_near_equal(su_mean, qs_mean, 6e-4)  # measured -3.0e-4, held at twice (as the std: -0.78 %)
    assert_near_equal(su_std, qs_std, 0.016)


def test_wave_frequency_dynamics_follow_moordyn(design):
    """At a 10 s period drag and inertia multiply the tension std over quasi-static; the surrogate adds dynamics.

    Line 2 of OC3's layout (the most loaded one), which sees the surge at 60 deg. Measured: quasi-static
    5.4 kN, MoorDyn 12.5 kN, surrogate 14.3 kN. The network, trained on irregular seas, over-predicts
    a pure sinusoid by 15 % (a narrow-band input off its training manifold); on the reference
    design's own 1 h records it is within 13 % of MoorDyn in every verification case
    (tests/regression/test_mooring_surrogate_cases.py). Held here: the dynamics more than double the
    quasi-static std, the surrogate adds dynamics over quasi-static, and its mean is MoorDyn's.
    """
    pytest.importorskip("moordyn")
    from fowt_mdao.adapters.moordyn_sim import simulate_fairlead_loads

    rec = harmonic(10.0, 1.0)
    env = design.environment
    loads = simulate_fairlead_loads(
        mooring_layout(design),
        env.water_depth_m,
        env.rho_water_kg_m3,
        env.gravity_m_s2,
        np.arange(N_TIME) * DT,
        rec["surge_ts"],
        rec["heave_ts"],
        rec["pitch_ts"],
        chain=design.mooring.chain.model_dump(),
    )
    md_std = loads.tension[2000:].std()
    _, qs_std = stats(run(design, MooringTensionQuasiStatic, rec))
    su_mean, su_std = stats(run(design, MooringTensionSurrogate, rec))
    assert qs_std < 0.5 * md_std  # measured 0.43
    assert su_std > 2.0 * qs_std
    assert_near_equal(su_mean, loads.tension[2000:].mean(), 0.002)  # measured +0.11 %


def test_outside_training_domain(design):
    """A chain outside the DOE is an AnalysisError naming the variable; with the fallback, the quasi-static loads."""
    rec = harmonic(60.0, 1.0)
    with pytest.raises(om.AnalysisError, match="chain_diameter_m 0.1 outside"):
        run(design, MooringTensionSurrogate, rec, chain_diameter=0.1)
    with pytest.warns(UserWarning, match="falling back to the quasi-static"):
        fb = run(design, MooringTensionSurrogate, rec, fallback="quasi-static", chain_diameter=0.1)
    qs = run(design, MooringTensionQuasiStatic, rec, chain_diameter=0.1)
    np.testing.assert_array_equal(fb.get_val("fairlead_tension_ts"), qs.get_val("fairlead_tension_ts"))


@pytest.mark.parametrize("fallback", [False, True])
def test_matrix_free_products(design, fallback):
    """Forward and reverse products against central differences, inside the domain and on the fallback."""
    from openmdao.utils.assert_utils import assert_check_partials

    from tests.components.test_dynamics_component import scaled

    n = 160  # 8 s: the products' structure, not the record's length (a window is 16 s)
    t = np.arange(n) * DT
    rng = np.random.default_rng(2)
    rec = {
        "surge_ts": 12.0 + 1.5 * np.sin(0.7 * t) + 0.02 * rng.normal(size=n),
        "heave_ts": 0.2 * np.sin(0.5 * t + 1.0),
        "pitch_ts": np.deg2rad(4.0 + 0.8 * np.sin(0.7 * t + 0.4)),
    }
    geo = dict(chain_diameter=0.03) if fallback else {}  # outside the DOE: the quasi-static loads
    comp = MooringTensionSurrogate(
        n_time=n,
        **mooring_options(design),
        model_path=design.mooring_loads.surrogate_model,
        dt=DT,
        fallback="quasi-static" if fallback else "none",
    )
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("c", comp, promotes=["*"])
    prob.setup()
    for name, value in (geometry(design, **geo) | rec).items():
        prob.set_val(name, value)
    prob.set_val("fairlead_tension", [1.0, 0.5, 0.5])
    with pytest.warns(UserWarning) if fallback else contextlib.nullcontext():
        prob.run_model()
        fine = prob.check_partials(method="fd", form="central", step=1e-8, step_calc="abs", out_stream=None)
        wide = prob.check_partials(method="fd", form="central", step=1e-3, step_calc="abs", out_stream=None)
    # per block relative to its largest entry. The motions against 1e-8 steps (few ReLU kinks
    # crossed): measured at most 4.4e-6 inside, 6.4e-6 on the fallback (round-off), held at 1.3e-5.
    # The geometry against 1 mm steps: on the fallback 3.3e-8 (the table alone), held at 7e-8;
    # inside 9.9e-3 (exact through the network; the differences cross its ReLU kinks in the line
    # scalars, and MoorPy's ~1e-4 m tolerance enters the rebuilt baseline tables), held at 1.6e-2
    motions = {"c": {k: v for k, v in fine["c"].items() if k[1].endswith("_ts")}}
    shape = {"c": {k: v for k, v in wide["c"].items() if k[1] in MOORING_GEOMETRY}}
    assert_check_partials(scaled(motions), atol=1.3e-5, rtol=0.0)
    assert_check_partials(scaled(shape), atol=7e-8 if fallback else 1.6e-2, rtol=0.0)
