"""OC3 reference design through the real chain (Capytaine, MoorPy): Table 1 checks and limits."""

import numpy as np
import pytest
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.adapters.capytaine_bem import capytaine_mesh, mesh_spec, panel_size_for


def test_mesh_normals_point_into_the_water(profile, design):
    spec = mesh_spec(profile, panel_size_for(2.5, 320.0, 9.80665, design.hydro.max_panel_size_m), 64)
    mesh = capytaine_mesh(spec)
    c, n = mesh.faces_centers, mesh.faces_normals
    bottom = np.isclose(c[:, 2], profile.z[0])
    assert np.all(n[bottom, 2] < -0.99)
    radial = (n[~bottom, 0] * c[~bottom, 0] + n[~bottom, 1] * c[~bottom, 1]) / np.hypot(c[~bottom, 0], c[~bottom, 1])
    assert np.all(radial > 0.5)
    # The panel rule: no panel edge longer than a quarter of the shortest wavelength (9.86 m at 2.5 rad/s).
    edges = np.linalg.norm(np.diff(spec.profile_points, axis=0), axis=1)
    assert edges.max() <= 9.86 / 4 + 1e-9


@pytest.mark.parametrize(("key", "table1"), [("11", 7.569e6), ("33", 2.35e5), ("55", 3.7e10), ("15", -4.71e8)])
def test_infinite_frequency_added_mass_vs_table1(hydro_problem, key, table1):
    # Within 5 % at the default mesh (64 sectors, ~3,700 panels): A11, A55 and A15 come out
    # 4.5 % high and converge slowly in the azimuthal count (A11: 8.27e6 at 16 sectors, 7.91e6 at
    # 64, 7.84e6 at 128), i.e. towards Table 1. A33 is 2.5 % high.
    assert_near_equal(hydro_problem.get_val(f"A{key}_inf")[0], table1, 0.05)


def test_heave_excitation_tends_to_the_froude_krylov_long_wave_limit(hydro_problem, profile):
    # Analytic long-wave heave force: rho g [A_keel cosh k(z_k+h)/cosh kh - A_taper cosh k(z_t+h)/cosh kh]
    # (the tapered annulus at -12..-4 m faces up). At 0.05 rad/s diffraction is negligible.
    from fowt_mdao.physics.waves import wavenumber

    w = hydro_problem.get_val("bem_omega")[0]
    k, h = wavenumber(w, 320.0, 9.80665), 320.0
    a_keel, a_ring = np.pi * 4.7**2, np.pi * (4.7**2 - 3.25**2)
    zt = np.linspace(-12, -4, 801)
    ring = np.trapezoid(np.cosh(k * (zt + h)), zt) / 8.0
    fk = 1025 * 9.80665 * (a_keel * np.cosh(k * (h - 120)) - a_ring * ring) / np.cosh(k * h)
    x3 = hydro_problem.get_val("X3_re")[0] + 1j * hydro_problem.get_val("X3_im")[0]
    # Froude-Krylov alone leaves out diffraction, which at the lowest frequency is measured 2.85e-3
    # of |X3|; held at twice that
    assert_near_equal(abs(x3), fk, 5.7e-3)


@pytest.mark.parametrize(
    ("dof", "table1", "tolerance"),
    [
        # measured +6.8 %: the reference chain's heavier wet weight stiffens surge; Table 1 prints one
        # significant figure, so 0.007 Hz stands for 0.0065-0.0075 Hz (+-7.1 %), the tolerance here
        ("surge", 0.007, 0.0714),
        ("heave", 0.032, 0.02),  # measured +1.6 %
        ("pitch", 0.034, 0.007),  # measured -0.35 %
    ],
)
def test_natural_frequencies_vs_table1(hydro_problem, dof, table1, tolerance):
    assert_near_equal(hydro_problem.get_val(f"natural_frequency_{dof}")[0], table1, tolerance)


def test_still_water_pretension_vs_table1_with_moorpys_chain_convention(design, cache_dir):
    """Table 1's 859 kN at the still-water equilibrium with MoorPy's studless buoyancy diameter (1.8 d).

    Measured -0.19 % (857.4 kN); tolerance twice that. The reference chain (1.0 d) gives 938 kN.
    """
    from fowt_mdao.model import build_hydro_problem

    chain = design.mooring.chain.model_copy(update={"volumetric_diameter_ratio": 1.8})
    moorpy = design.model_copy(update={"mooring": design.mooring.model_copy(update={"chain": chain})})
    prob = build_hydro_problem(moorpy, cache_dir=cache_dir)
    prob.run_model()
    assert_near_equal(prob.get_val("fairlead_tension"), np.full(3, 859.0e3), 0.004)


@pytest.fixture(scope="module")
def wave_case(design, cases, cache_dir, hydro_problem):
    from fowt_mdao.model import build_problem

    prob = build_problem(design, cases, ["1.1", "1.5"], cache_dir=cache_dir)
    prob.run_model()
    return prob


def test_heave_rao_tends_to_static_f_over_c(wave_case):
    # omega -> 0: RAO_3 = X3(0) / (C33 + K33_moor) with X3(0) = rho g A_wp (long-wave Froude-Krylov)
    base = "cases.case_1_5."
    rao0 = wave_case.get_val(base + "rao_heave_re")[0] + 1j * wave_case.get_val(base + "rao_heave_im")[0]
    c33 = wave_case.get_val("c33")[0]
    static = c33 / (c33 + wave_case.get_val(base + "k_moor_33")[0])
    assert wave_case.get_val(base + "omega")[0] < 0.011
    assert_near_equal(abs(rao0), static, 2e-5)  # measured 9.1e-6 at omega < 0.011 rad/s (inertia ~ omega^2)


def test_time_series_variance_equals_spectral_variance(wave_case):
    base = "cases.case_1_1."
    for dof in ("surge", "heave", "pitch"):
        ts = wave_case.get_val(base + f"{dof}_ts")
        assert_near_equal(ts.std(), wave_case.get_val(base + f"std_{dof}")[0], 9e-9)  # Parseval, measured 4.3e-9
    acc = wave_case.get_val(base + "nacelle_acc_ts")
    assert_near_equal(acc.std(), wave_case.get_val(base + "std_nacelle_acc")[0], 7e-7)  # measured 3.5e-7


def test_wave_response_scales_with_wave_height_within_drag_nonlinearity(design, cases, cache_dir, wave_case):
    from fowt_mdao.model import build_problem

    prob = build_problem(design, cases, ["1.2"], cache_dir=cache_dir)
    prob.run_model()
    s1 = wave_case.get_val("cases.case_1_1.std_surge")[0]
    s2 = prob.get_val("cases.case_1_2.std_surge")[0]
    # twice Hs: linear would be 2x; more drag damping makes it slightly less
    assert 1.8 < s2 / s1 <= 2.0
