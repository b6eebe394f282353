"""Independent cross-check of the Capytaine coefficients against HAMS (pyHAMS) at omega = 1 rad/s."""

import numpy as np
import pytest
from openmdao.utils.assert_utils import assert_near_equal

pytest.importorskip("pyhams")

from hams_reference import hams_coefficients  # noqa: E402  (test-support module beside this file)


@pytest.fixture(scope="module")
def hams(profile):
    # Deep water: at 1 rad/s kh = 33 in 320 m, so both codes solve the infinite-depth problem.
    # 512 HAMS panels are converged here (A11 7.94e6 vs 7.935e6 with 2,016 panels).
    return hams_coefficients(profile.z, profile.r, np.array([1.0]), np.inf, panel_size=2.0)


@pytest.mark.parametrize(
    ("ours", "theirs", "i", "j", "tol"),
    [
        ("A11", "A11", 0, 0, 0.04),
        ("A33", "A33", 1, 1, 0.04),
        ("A55", "A55", 2, 2, 0.04),
        ("A15", "A15", 0, 2, 0.04),
        ("B11", "B11", 0, 0, 0.06),
        ("B33", "B33", 1, 1, 0.06),
        ("B55", "B55", 2, 2, 0.06),
    ],
)
def test_radiation_coefficients_agree_with_hams(hydro_problem, hams, ours, theirs, i, j, tol):
    k = int(np.argmin(np.abs(hydro_problem.get_val("bem_omega") - 1.0)))
    assert_near_equal(hydro_problem.get_val(ours)[k], hams[theirs][0], tol)


@pytest.mark.parametrize("dof", ["1", "3", "5"])
def test_excitation_agrees_with_hams_in_amplitude_and_phase(hydro_problem, hams, dof):
    k = int(np.argmin(np.abs(hydro_problem.get_val("bem_omega") - 1.0)))
    x = hydro_problem.get_val(f"X{dof}_re")[k] + 1j * hydro_problem.get_val(f"X{dof}_im")[k]
    ref = hams[f"X{dof}"][0]  # WAMIT convention exp(+i omega t), as ours
    assert_near_equal(abs(x), abs(ref), 0.03)
    assert abs(np.angle(x / ref)) < np.deg2rad(3.0)
