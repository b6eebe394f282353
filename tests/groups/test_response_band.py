"""The response band: the turbulent thrust keeps its energy down to the record's fundamental."""

import warnings

import numpy as np
import openmdao.api as om
import pytest
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.components.aero_lookup import AeroLookup
from fowt_mdao.components.time_synthesis import TimeSeries
from fowt_mdao.config import load_cases
from fowt_mdao.io.aero_table_file import read_aero_table
from fowt_mdao.model import BandWarning, build_problem
from fowt_mdao.physics.aero import band_dropped_variance, lookup
from fowt_mdao.physics.time_series import fft_grid

U, TI = 11.4, 0.14


@pytest.fixture(scope="module")
def table(design):
    return read_aero_table(design.turbine.aero_table)


def fixed_platform_thrust(table, omega_min) -> np.ndarray:
    """Thrust series of the aero lookup and time-series synthesis with the platform held still (RAOs 0)."""
    grid = fft_grid(3600.0, 0.05, omega_min, 2.5)
    prob = om.Problem(reports=False)
    geo = dict(hub_height=90.0, overhang=5.0, shaft_tilt_deg=5.0)
    prob.model.add_subsystem("aero", AeroLookup(table=table, grid=grid, **geo), promotes=["*"])
    prob.model.add_subsystem(
        "ts", TimeSeries(grid=grid, seed=1, hub_height=90.0, waves=False, wind=True), promotes=["*"]
    )
    prob.setup()
    prob.set_val("wind_speed", U)
    prob.set_val("turbulence_intensity", TI)
    prob.run_model()
    return prob.get_val("thrust_ts")


def test_fixed_platform_thrust_std_equals_the_tables(table):
    """Full band: the thrust std equals the table's turbulent-thrust std (all its bins up to 0.5 Hz).

    Measured -0.03 % (the band ends at 2.5 rad/s = 0.40 Hz, leaving out 0.06 % of the variance);
    tolerance 1 %. Starting the band at 0.01 rad/s instead drops FFT bins 1-5: 27 % of the variance
    at 11.4 m/s (33 % at 8.5 m/s, 22 % at 15.1 m/s).
    """
    amp = lookup(table, U, TI, 0.0).thrust_fft
    table_std = np.sqrt(np.sum(np.abs(amp) ** 2) / 2.0)
    full = fixed_platform_thrust(table, None)
    assert_near_equal(full.std(), table_std, 6e-4)  # measured 2.9e-4 (the 0.06 % of variance above 2.5 rad/s)
    cut = fixed_platform_thrust(table, 0.01)
    dropped = band_dropped_variance(amp, fft_grid(3600.0, 0.05, 0.01, 2.5).k_lo, len(amp) + 1)
    assert_near_equal(cut.var() / full.var(), 1.0 - dropped, 4.5e-4)  # measured 2.1e-4
    assert 0.2 < dropped < 0.35


def test_a_band_that_drops_thrust_energy_warns(tmp_path, design):
    """A cases file with omega_min 0.01 rad/s warns with the share of the thrust variance left out."""
    text = (
        "name: t\nanalysis: {omega_min_rad_s: 0.01}\n"
        f"cases:\n  w: {{wind_speed_m_s: {U}, turbulence_intensity: {TI}}}\n"
    )
    (tmp_path / "c.yaml").write_text(text)
    cases = load_cases(tmp_path / "c.yaml")
    with pytest.warns(BandWarning, match=r"case w: the response band .* leaves out \d+\.\d% of the turbulent"):
        build_problem(design, cases)
    full = load_cases(tmp_path / "c.yaml").model_copy(
        update={"analysis": cases.analysis.model_copy(update={"omega_min_rad_s": None})}
    )
    with warnings.catch_warnings():
        warnings.simplefilter("error", BandWarning)
        build_problem(design, full)
