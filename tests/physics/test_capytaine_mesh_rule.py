"""The Capytaine mesh's waterline refinement and interior lid: geometry, normals and irregular frequencies.

The physics check is a truncated vertical cylinder (radius a = 5 m, draft T = 20 m, deep water,
2 m panels), whose interior Dirichlet problem has its first antisymmetric (surge, pitch)
eigenvalue at omega^2 = g (j_11 / a) coth(j_11 T / a), omega = 2.74 rad/s. The reference is the
Haskind relation (:mod:`fowt_mdao.physics.haskind`), which ties the damping to the excitation
exactly; at 2.6 rad/s the uniform mesh breaks it, the refined and lidded mesh keeps it.
"""

import numpy as np
import pytest
from openmdao.utils.assert_utils import assert_near_equal
from scipy.special import jn_zeros

from fowt_mdao import om
from fowt_mdao.adapters.capytaine_bem import (
    LID_DEPTH_IN_TOP_PANELS,
    capytaine_body,
    frequency_meshes,
    mesh_spec,
    solve_bem,
)
from fowt_mdao.components.bem import CapytaineBEM
from fowt_mdao.physics.haskind import haskind_damping, haskind_factor
from fowt_mdao.physics.spar_geometry import SparProfile, make_profile

RHO, G = 1025.0, 9.80665
CYLINDER = SparProfile(z=np.array([-20.0, 0.0]), r=np.array([5.0, 5.0]))
OMEGA = np.array([1.0, 2.6])  # regular; 0.14 rad/s below the first antisymmetric irregular frequency


def test_first_antisymmetric_irregular_frequency_of_the_cylinder():
    j11 = jn_zeros(1, 1)[0]
    k = j11 / 5.0 / np.tanh(j11 * 20.0 / 5.0)
    assert_near_equal(np.sqrt(G * k), 2.7414, 1e-4)


def test_refinement_halves_the_top_panel_and_the_lid_sits_inside_below_the_waterline():
    profile = make_profile(np.array([7.0, 4.0, 6.0, 5.0, 3.0, 3.0, 8.0, 6.0, 9.0]), 85.0)
    plain = mesh_spec(profile, 2.125, 64)
    spec = mesh_spec(profile, 2.125, 64, waterline_refinement=4, lid=True)
    top = np.diff(spec.profile_points[-6:, 2])[::-1]  # panel heights from the waterline down
    assert_near_equal(top[:4], np.diff(plain.profile_points[-2:, 2])[0] * np.array([1, 1, 2, 4]) / 16, 1e-12)
    lid = spec.lid_points
    assert lid[0, 2] == pytest.approx(-LID_DEPTH_IN_TOP_PANELS * top[0], rel=1e-12)
    assert np.all(lid[:, 2] == lid[0, 2]) and lid[0, 0] == 0.0
    side = spec.profile_points[spec.profile_points[:, 2] > profile.z[0]]
    assert lid[-1, 0] == pytest.approx(np.interp(lid[0, 2], side[:, 2], side[:, 0]), abs=1e-12)
    assert np.all(np.diff(lid[:, 0]) > 0) and np.diff(lid[:, 0]).max() <= 2.125 + 1e-12
    assert spec.n_panels == (len(spec.profile_points) - 1 + len(lid) - 1) * spec.n_azimuth


def test_normals_point_into_the_water_and_the_lid_normals_down():
    body = capytaine_body(mesh_spec(CYLINDER, 2.0, 64, waterline_refinement=4, lid=True))
    c, n = body.mesh.faces_centers, body.mesh.faces_normals
    bottom = np.isclose(c[:, 2], -20.0)
    assert np.all(n[bottom, 2] < -0.99)
    radial = (n[~bottom, 0] * c[~bottom, 0] + n[~bottom, 1] * c[~bottom, 1]) / np.hypot(c[~bottom, 0], c[~bottom, 1])
    assert np.all(radial > 0.99)
    assert np.all(body.lid_mesh.faces_normals[:, 2] < -0.99)


@pytest.fixture(scope="module")
def solutions():
    """Uniform and refined, lidded meshes of the cylinder at OMEGA (about 2 s each)."""
    return {
        lid: solve_bem(CYLINDER, OMEGA, np.inf, RHO, G, 2.0, 64, waterline_refinement=4 if lid else 0, lid=lid)
        for lid in (False, True)
    }


def _haskind_misfit(h) -> np.ndarray:
    """Damping over the Haskind damping of the same solution's excitation, less one: (n_omega, 3) for B11, B33, B55."""
    b = haskind_damping(haskind_factor(OMEGA, np.inf, RHO, G), h.excitation)
    return np.diagonal(h.damping, axis1=1, axis2=2)[:, [0, 2]] / np.diagonal(b, axis1=1, axis2=2)[:, [0, 2]] - 1.0


def test_uniform_mesh_breaks_the_haskind_relation_near_the_irregular_frequency(solutions):
    misfit = _haskind_misfit(solutions[False])
    assert abs(misfit[0, 0]) < 0.016  # measured 1.40 % at 1 rad/s
    assert misfit[1, 0] > 0.5 and misfit[1, 1] > 3.0  # measured +64 % (B11) and +463 % (B55) at 2.6 rad/s


def test_refined_lidded_mesh_keeps_it(solutions):
    misfit = _haskind_misfit(solutions[True])
    # measured 1.24 / 1.18 % at 1 rad/s and 5.8 / 9.5 % at 2.6 rad/s (4.5 panels a wavelength there)
    assert np.all(np.abs(misfit[0]) < 0.015)
    assert abs(misfit[1, 0]) < 0.07 and abs(misfit[1, 1]) < 0.115


def test_the_lid_leaves_the_regular_frequency_alone(solutions):
    """At 1 rad/s the two meshes agree: B11 within 0.05 % (measured 0.03 %), A11 0.1 % (0.05 %)."""
    plain, lidded = solutions[False], solutions[True]
    assert_near_equal(lidded.damping[0, 0, 0], plain.damping[0, 0, 0], 5e-4)
    assert_near_equal(lidded.added_mass[0, 0, 0], plain.added_mass[0, 0, 0], 1e-3)


def test_capytaine_component_solves_on_the_refined_lidded_mesh(solutions, tmp_path):
    def problem(**mesh):
        prob = om.Problem()
        prob.model.add_subsystem(
            "bem",
            CapytaineBEM(
                n_hull=2, omega=OMEGA, water_depth=np.inf, rho=RHO, g=G, max_panel_size=2.0, cache_dir=tmp_path, **mesh
            ),
            promotes=["*"],
        )
        prob.setup()
        prob.set_val("hull_stations_z", CYLINDER.z)
        prob.set_val("hull_radii", CYLINDER.r)
        prob.run_model()
        return prob

    prob = problem(waterline_refinement=4, lid=True)
    assert_near_equal(prob.get_val("B11"), solutions[True].damping[:, 0, 0], 1e-12)
    assert prob.model.bem.n_panels == mesh_spec(CYLINDER, 2.0, 64, 4, True).n_panels
    assert len(list(tmp_path.glob("*.npz"))) == 1
    plain = problem()  # another cache entry: the mesh rule is part of the key
    assert_near_equal(plain.get_val("B11"), solutions[False].damping[:, 0, 0], 1e-12)
    assert len(list(tmp_path.glob("*.npz"))) == 2
    split = problem(waterline_refinement=4, lid=True, min_panels_per_wavelength=8)  # 2.6 rad/s on 1.14 m panels
    direct = solve_bem(CYLINDER, OMEGA, np.inf, RHO, G, 2.0, 64, 4, True, 8)
    assert_near_equal(split.get_val("B11"), direct.damping[:, 0, 0], 1e-12)
    assert abs(split.get_val("B11")[1] - prob.get_val("B11")[1]) > 1e-3 * abs(prob.get_val("B11")[1])
    assert len(list(tmp_path.glob("*.npz"))) == 3


def test_frequencies_that_need_finer_panels_get_a_mesh_each():
    """Deep water: wavelength 2 pi g / omega^2, so 8 panels of 2 m take every frequency up to 1.96 rad/s."""
    groups = frequency_meshes(np.array([0.5, 1.0, 2.0, 2.6, 3.0]), 2.0, 8, np.inf, G)
    lam = 2 * np.pi * G / np.array([2.0, 2.6, 3.0]) ** 2
    assert list(groups) == [2.0, *(lam / 8)]
    assert [g.tolist() for g in groups.values()] == [[0.5, 1.0], [2.0], [2.6], [3.0]]
    assert list(frequency_meshes(np.array([2.6, 3.0]), 0.5, 4, np.inf, G)) == [0.5]  # already fine enough
    assert frequency_meshes(np.array([3.0]), 2.0, 8, np.inf, G)[2.0].size == 0  # only A_inf on the 2 m mesh


def test_a_frequency_on_its_own_mesh_is_that_mesh_solved_alone():
    """The split solve equals solving each group on its panel size; A_inf comes from the coarse mesh."""
    omega = np.array([1.0, 2.6])
    split = solve_bem(CYLINDER, omega, np.inf, RHO, G, 2.0, 64, 3, True, min_panels_per_wavelength=8)
    coarse = solve_bem(CYLINDER, omega[:1], np.inf, RHO, G, 2.0, 64, 3, True)
    fine = solve_bem(CYLINDER, omega[1:], np.inf, RHO, G, 2 * np.pi * G / 2.6**2 / 8, 64, 3, True)
    for name in ("added_mass", "damping", "excitation"):
        assert np.array_equal(getattr(split, name)[0], getattr(coarse, name)[0]), name
        assert np.array_equal(getattr(split, name)[1], getattr(fine, name)[0]), name
    assert np.array_equal(split.added_mass_inf, coarse.added_mass_inf)
