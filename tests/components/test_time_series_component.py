"""TimeSeries: a record's variance equals its spectrum's, and its matrix-free products (fwd and rev).

Assertions here without a measurement beside them are exact identities and closed forms: their
tolerance is floating-point round-off (measured at most 3.8e-16).
"""

import numpy as np
import openmdao.api as om
import pytest
from openmdao.utils.assert_utils import assert_check_partials, assert_near_equal

from fowt_mdao.components.time_synthesis import TimeSeries
from fowt_mdao.physics.time_series import fft_grid
from tests.components.test_dynamics_component import scaled

GRID = fft_grid(200.0, 0.5, 0.05, 1.6)


def problem(waves: bool, wind: bool) -> om.Problem:
    prob = om.Problem(reports=False)
    comp = TimeSeries(grid=GRID, seed=7, hub_height=90.0, waves=waves, wind=wind)
    prob.model.add_subsystem("ts", comp, promotes=["*"])
    prob.setup()
    rng = np.random.default_rng(11)
    n = GRID.k_hi - GRID.k_lo
    w = GRID.omega
    for dof, scale in (("surge", 1.0), ("heave", 0.3), ("pitch", 0.01)):
        prob.set_val(f"mean_{dof}", rng.normal())
        for part in ("re", "im"):
            if waves:
                prob.set_val(f"rao_{dof}_{part}", scale * rng.normal(size=n))
            if wind:
                prob.set_val(f"rao_thrust_{dof}_{part}", 1e-6 * scale * rng.normal(size=n))
    if waves:
        psd = 2.0 * np.exp(-((w - 0.6) ** 2) / 0.05) + 0.05  # no near-empty bins: dx / dS = x / 2S
        prob.set_val("wave_psd", psd)
    if wind:
        prob.set_val("thrust_amp_re", 1e4 * rng.normal(size=n))
        prob.set_val("thrust_amp_im", 1e4 * rng.normal(size=n))
        prob.set_val("aero_thrust", 6e5)
        prob.set_val("dthrust_du", 1.2e5)
    prob.run_model()
    return prob


def test_wave_record_variance_is_the_spectrum_moment():
    """Parseval on the band: var(eta) = sum S d_omega exactly for the random-phase synthesis (Eq. 12)."""
    prob = problem(True, False)
    eta = prob.get_val("wave_elevation")
    assert_near_equal(np.mean(eta), 0.0, 1e-12)
    assert_near_equal(np.var(eta), np.sum(prob.get_val("wave_psd")) * GRID.d_omega, 1e-12)


@pytest.mark.parametrize(("waves", "wind"), [(True, False), (False, True), (True, True)])
def test_matrix_free_products(waves, wind):
    prob = problem(waves, wind)
    # central differences (the inverse real FFT drops a complex step) of a map linear in all but the
    # PSD, per block relative to its largest entry: fwd and rev products measured within 2.6e-7 (the
    # differences' round-off on the small thrust RAOs), held at 5e-7; fwd and rev also agree
    data = prob.check_partials(method="fd", form="central", step=1e-4, step_calc="rel_element", out_stream=None)
    assert_check_partials(scaled(data), atol=5e-7, rtol=0.0)
