"""The Froude-Krylov excitation against Capytaine's, the closed forms of a cylinder and the long-wave limits."""

import numpy as np
import pytest
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.physics.froude_krylov import froude_krylov_amplitudes, froude_krylov_excitation
from fowt_mdao.physics.spar_geometry import (
    SparProfile,
    centre_of_buoyancy_z,
    displaced_volume,
    make_profile,
    waterplane_area,
    waterplane_inertia,
)
from fowt_mdao.physics.waves import wavenumber

RHO, G, DEPTH = 1025.0, 9.80665, 320.0
OMEGA = np.array([0.05, 0.3, 0.6, 1.0, 1.5, 2.0, 2.5])
# a wide keel under a slender shaft (sample 1057 of the BEM dataset) and a tapered OC3-like hull
HULLS = {
    "wide keel": (80.0, [9.0, 8.0, 4.0, 5.0, 4.0, 4.0, 4.0, 4.0, 4.0]),
    "tapered": (120.0, [4.7, 4.7, 4.7, 4.7, 4.7, 4.7, 4.1, 3.25, 3.25]),
}
# worst |ours - Capytaine| / max |Capytaine| over OMEGA per DOF (surge, heave, pitch) on a 1 m,
# 128-sector mesh. Capytaine takes the pressure at each panel's centre, so its error falls with the
# panel size (wide keel, 64 sectors, surge at 2.5 rad/s: 5.7 %, 2.2 %, 0.54 % at 4, 2, 1 m panels)
# and, for heave, as the square of the sector angle (0.64 %, 0.16 %, 0.04 % at 32, 64, 128
# sectors: the polygon's area).
MEASURED = {"wide keel": (5.7e-3, 4.0e-4, 4.0e-4), "tapered": (6.8e-3, 4.0e-4, 4.0e-4)}


def _k(omega: np.ndarray) -> np.ndarray:
    return np.array([wavenumber(w, DEPTH, G) for w in omega])


@pytest.mark.parametrize("name", list(HULLS))
def test_matches_capytaine_froude_krylov_force(name):
    cpt = pytest.importorskip("capytaine")
    from capytaine.bem.airy_waves import froude_krylov_force

    from fowt_mdao.adapters.capytaine_bem import capytaine_mesh, mesh_spec

    draft, radii = HULLS[name]
    profile = make_profile(np.array(radii), draft)
    mesh = capytaine_mesh(mesh_spec(profile, 1.0, 128))
    body = cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=(0.0, 0.0, 0.0)))
    theirs = np.array(
        [
            [np.conj(froude_krylov_force(problem)[d]) for d in ("Surge", "Heave", "Pitch")]
            for problem in (cpt.DiffractionProblem(body=body, omega=w, water_depth=DEPTH, rho=RHO, g=G) for w in OMEGA)
        ]
    )  # Capytaine's exp(-i omega t), conjugated
    ours = froude_krylov_excitation(profile, _k(OMEGA), DEPTH, RHO, G)
    error = np.abs(ours - theirs).max(axis=0) / np.abs(theirs).max(axis=0)
    # held at 1.5 times the measured worst
    assert np.all(error < 1.5 * np.array(MEASURED[name])), error


def test_uniform_cylinder_closed_forms_in_deep_water():
    """Deep water, radius R, draft d: X1 = 2 pi i rho g R J1(kR) (1 - e^-kd) / k, X3 = 2 pi rho g e^-kd R J1(kR) / k."""
    from scipy.special import jv

    r, d = 6.0, 60.0
    k = OMEGA**2 / G
    x = froude_krylov_excitation(make_profile(np.full(5, r), d), k, np.inf, RHO, G)
    surge = 2j * np.pi * RHO * G * r * jv(1, k * r) * (1.0 - np.exp(-k * d)) / k
    heave = 2.0 * np.pi * RHO * G * np.exp(-k * d) * r * jv(1, k * r) / k
    # pitch about the waterline: the side's int z e^kz dz and the keel disc's R^2 J2(kR) / k
    side = (np.exp(-k * d) * (1.0 + k * d) - 1.0) / k**2
    pitch = 2j * np.pi * RHO * G * (r * jv(1, k * r) * side + np.exp(-k * d) * r**2 * jv(2, k * r) / k)
    # Gauss-Legendre on smooth integrands: round-off (measured at most 1.9e-15)
    for got, exact in zip(x.T, (surge, heave, pitch), strict=True):
        assert_near_equal(got, exact, 1e-12)


@pytest.mark.parametrize("name", list(HULLS))
def test_long_wave_limits(name):
    """k -> 0: X3 -> rho g A_wp = C33 and X5 / (i k) -> rho g (I_wp + V z_B) = C55 (hydrostatic part)."""
    draft, radii = HULLS[name]
    profile = make_profile(np.array(radii), draft)
    k = np.array([1e-9])
    x = froude_krylov_excitation(profile, k, np.inf, RHO, G)[0]
    c33 = RHO * G * waterplane_area(profile)
    c55 = RHO * G * (waterplane_inertia(profile) + displaced_volume(profile) * centre_of_buoyancy_z(profile))
    # the next terms are O(k d), linear in k: measured at most 2.2e-7 (heave) and 8.2e-8 (pitch)
    assert_near_equal(x[1].real, c33, 3e-7)
    assert_near_equal((x[2] / (1j * k[0])).real, c55, 1.2e-7)


def test_amplitudes_are_real_and_complex_step_safe():
    draft, radii = HULLS["wide keel"]
    k = _k(OMEGA)
    base = froude_krylov_amplitudes(make_profile(np.array(radii), draft), k, DEPTH, RHO, G)
    assert base.dtype.kind == "f"
    r = np.array(radii, complex)
    r[2] += 1e-30j
    complex_profile = SparProfile(z=np.linspace(-draft, 0.0, r.size), r=r)
    step = froude_krylov_amplitudes(complex_profile, k, DEPTH, RHO, G).imag / 1e-30
    rp, rm = np.array(radii), np.array(radii)
    rp[2] += 1e-4
    rm[2] -= 1e-4
    central = (
        froude_krylov_amplitudes(make_profile(rp, draft), k, DEPTH, RHO, G)
        - froude_krylov_amplitudes(make_profile(rm, draft), k, DEPTH, RHO, G)
    ) / 2e-4
    # central differences' truncation: measured 2.9e-11 of the largest, held at 6e-11
    assert np.abs(step - central).max() < 6e-11 * np.abs(step).max()
