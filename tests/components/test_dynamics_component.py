"""ViscousDamping and FrequencyDomainDynamics: physics limits and their analytic partials on a short band.

Assertions here without a measurement beside them are exact identities and closed forms: their
tolerance is floating-point round-off (measured at most 3.1e-15).
"""

import numpy as np
import openmdao.api as om
import pytest
from openmdao.utils.assert_utils import assert_check_partials, assert_near_equal

from fowt_mdao.components.dynamics import VISCOUS, FrequencyDomainDynamics, ViscousDamping
from fowt_mdao.physics.frequency_domain import impedance, solve_motions, velocity_moments
from fowt_mdao.physics.response_tangents import borgman_entries, viscous_matrix
from fowt_mdao.physics.time_series import fft_grid

BEM_OMEGA = np.array([0.1, 0.3, 0.6, 1.0, 1.5])
GRID = fft_grid(200.0, 0.5, 0.05, 1.6)  # 50 response frequencies, some beyond the BEM grid's ends


def bem_values() -> dict:
    """Smooth OC3-like coefficients on the BEM grid."""
    w = BEM_OMEGA
    return {
        "bem_omega": w,
        "A11": 8.0e6 + 1.0e5 * w,
        "A15": -5.0e8 + 2.0e6 * w,
        "A33": 2.5e5 + 1.0e4 * w,
        "A55": 3.0e10 + 1.0e8 * w,
        "B11": 2.0e5 * w**2 * np.exp(-w),
        "B15": -1.0e7 * w**2 * np.exp(-w),
        "B33": 1.0e3 * w**3,
        "B55": 5.0e8 * w**2 * np.exp(-w),
        "X1_re": 1.0e6 * w * np.exp(-w),
        "X1_im": 2.0e5 * w,
        "X3_re": 3.3e5 * np.exp(-2 * w),
        "X3_im": 1.0e4 * w,
        "X5_re": -4.0e7 * w * np.exp(-w),
        "X5_im": -8.0e6 * w,
    }


SYSTEM = {
    "m11": 8.07e6,
    "m15": -6.3e8,
    "m33": 8.07e6,
    "m55": 6.0e10,
    "c33": 3.3e5,
    "c55_total": 1.4e9,
    "k_moor_11": 4.1e4,
    "k_moor_15": -2.8e6,
    "k_moor_51": -2.8e6,
    "k_moor_55": 3.1e8,
    "k_moor_33": 1.2e4,
    # small couplings with heave: no entry at zero, where a relative difference step would vanish
    "k_moor_13": 2.0e3,
    "k_moor_31": 2.0e3,
    "k_moor_35": -3.0e4,
    "k_moor_53": -3.0e4,
    "additional_damping_surge": 1.0e5,
    "additional_damping_heave": 1.3e5,
    "additional_damping_pitch": 1.0e7,
    # segment lengths off whole metres: the drag strips' count (1 m strips) is constant near them
    "hull_stations_z": np.array([-120.3, -12.2, -4.1, 0.0]),
    "hull_radii": np.array([4.7, 4.7, 3.25, 3.25]),
    "hs": 6.0,
    "tp": 10.0,
    "mean_pitch": 0.05,
    "dthrust_du": 1.2e5,
}


def problem(waves: bool, wind: bool, rtol: float = 1e-13) -> om.Problem:
    opts = dict(
        grid=GRID,
        bem_omega=BEM_OMEGA,
        n_hull=4,
        rho=1025.0,
        drag_coefficient=0.6,
        hub_height=90.0,
        overhang=5.0,
        shaft_tilt_deg=5.0,
        viscous_rtol=rtol,
        waves=waves,
        wind=wind,
    )
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("viscous", ViscousDamping(**opts), promotes=["*"])
    prob.model.add_subsystem("dynamics", FrequencyDomainDynamics(**opts), promotes=["*"])
    prob.setup(force_alloc_complex=True)
    names = prob.model.dynamics._var_rel_names["input"] + prob.model.viscous._var_rel_names["input"]
    for name, value in (bem_values() | SYSTEM).items():
        if name in names:
            prob.set_val(name, value)
    if wind:
        rng = np.random.default_rng(4)
        n = GRID.k_hi - GRID.k_lo
        prob.set_val("thrust_amp_re", rng.normal(0.0, 2.0e4, n))
        prob.set_val("thrust_amp_im", rng.normal(0.0, 2.0e4, n))
    prob.run_model()
    return prob


def scaled(data: dict) -> dict:
    """Each block of check_partials' data divided by its largest finite-difference entry.

    The outputs span 1e-12 (RAOs per newton) to 1e9 (damping): one absolute tolerance fits them all
    once each block is relative to its own scale.
    """
    out = {}
    for comp, pairs in data.items():
        out[comp] = {}
        for key, v in pairs.items():
            scale = np.abs(v["J_fd"]).max() or 1.0
            out[comp][key] = {k: (np.asarray(v[k]) / scale if k in ("J_fwd", "J_rev", "J_fd") else v[k]) for k in v}
    return out


@pytest.mark.parametrize(("waves", "wind"), [(True, False), (False, True), (True, True)])
def test_partials_against_central_differences(waves, wind):
    prob = problem(waves, wind)
    # B33 moves the surge and pitch terms only weakly, and at a relative step of 1e-4 the model's
    # convergence noise dominated those blocks (3.0e-3 of their scale; 2.4e-4 at 1e-3, falling
    # with the step): it gets 1e-3. Tp keeps 1e-4, where JONSWAP's curvature stays small.
    for comp in (prob.model.dynamics, prob.model.viscous):
        comp.set_check_partial_options(wrt="B33", method="fd", form="central", step=1e-3, step_calc="rel_avg")
    data = prob.check_partials(method="fd", form="central", step=1e-4, step_calc="rel_avg", out_stream=None)
    # analytic against central differences of the converged (rtol 1e-13) model, per block relative
    # to its largest entry: measured at most 8.1e-4 (the nacelle acceleration's std against Tp
    # with wind and waves), all of it the differences' own error; held at 1.2e-3
    assert_check_partials(scaled(data), atol=1.2e-3, rtol=0.0)


def test_viscous_damping_is_the_fixed_point():
    """The converged damping reproduces itself: Borgman's formula on the response it damps (Eqs 4-9)."""
    prob = problem(True, True)
    b = np.array([prob.get_val(n).item() for n in VISCOUS])
    comp = prob.model.viscous
    inputs = {name: prob.get_val(name) for name in comp._var_rel_names["input"]}
    st = comp._state(inputs)
    zmat = impedance(st.omega, st.m, st.a, st.b + viscous_matrix(*b)[None], st.c)
    raos = solve_motions(zmat, [ch.force for ch in st.channels])
    moments = velocity_moments(st.omega, raos, [ch.psd for ch in st.channels])
    strips = comp._strips(inputs["hull_stations_z"], inputs["hull_radii"])
    assert_near_equal(borgman_entries(strips, moments), b, 1e-12)
    assert b[0] > 0.0 and b[2] > 0.0 and b[1] ** 2 < b[0] * b[2]
    # the component's outputs are the response at that damping
    assert_near_equal(prob.get_val("rao_pitch_re"), raos[0][:, 2].real, 1e-12)
