"""Capytaine BEM for an axisymmetric spar: mesh, radiation and diffraction, A(omega), B(omega), X(omega)."""

import contextlib
import io
import logging
from dataclasses import dataclass

import numpy as np

from fowt_mdao.adapters import require
from fowt_mdao.physics.hydro_coefficients import HydroCoefficients
from fowt_mdao.physics.physics_errors import BEMError
from fowt_mdao.physics.spar_geometry import SparProfile
from fowt_mdao.physics.waves import wavelength

_DOF_NAMES = ("Surge", "Heave", "Pitch")


@dataclass(frozen=True)
class MeshSpec:
    """Axisymmetric panel mesh: meridian profile points (x, 0, z) and number of azimuthal sectors."""

    profile_points: np.ndarray
    n_azimuth: int

    @property
    def n_panels(self) -> int:
        """Number of panels of the full mesh."""
        return (len(self.profile_points) - 1) * self.n_azimuth


def panel_size_for(omega_max: float, water_depth: float, g: float, max_panel_size: float) -> float:
    """Panel size: at most a quarter of the shortest wavelength (four panels per wavelength)."""
    return min(max_panel_size, wavelength(omega_max, water_depth, g) / 4.0)


def mesh_spec(profile: SparProfile, panel_size: float, n_azimuth: int) -> MeshSpec:
    """Meridian points from the keel's axis outward, then up the side to the waterline.

    That order makes Capytaine's rotation of the profile produce normals pointing into the
    water on the bottom disk and on the side (checked in the tests). The azimuthal count is
    ``n_azimuth``, or more if the panel size requires it.
    """
    points = []
    n_r = max(3, int(np.ceil(3.0 * profile.r[0] / panel_size)))  # the keel disk sets heave added mass
    for x in np.linspace(0.0, profile.r[0], n_r + 1)[:-1]:
        points.append((x, 0.0, profile.z[0]))
    for z0, z1, r0, r1 in zip(profile.z[:-1], profile.z[1:], profile.r[:-1], profile.r[1:]):
        for t in _side_parameters(np.hypot(z1 - z0, r1 - r0), panel_size, z0 == profile.z[0]):
            points.append((r0 + t * (r1 - r0), 0.0, z0 + t * (z1 - z0)))
    points.append((profile.r[-1], 0.0, profile.z[-1]))
    n_az = max(n_azimuth, int(np.ceil(2.0 * np.pi * float(np.max(profile.r)) / panel_size)))
    return MeshSpec(profile_points=np.array(points), n_azimuth=n_az)


def _side_parameters(length: float, panel_size: float, at_keel: bool) -> np.ndarray:
    """Segment parameters in [0, 1): uniform panels, graded down to a quarter size near the keel edge."""
    if not at_keel:
        n = max(1, int(np.ceil(length / panel_size)))
        return np.linspace(0.0, 1.0, n + 1)[:-1]
    edges, pos, size = [0.0], 0.0, panel_size / 4.0
    while pos + size < length:
        pos += size
        edges.append(pos)
        size = min(panel_size, size * 1.5)
    return np.array(edges) / length


def capytaine_mesh(spec: MeshSpec):
    """The Capytaine :class:`RotationSymmetricMesh` of a :class:`MeshSpec`."""
    cpt = require("capytaine", "core")
    return cpt.RotationSymmetricMesh.from_profile_points(spec.profile_points, spec.n_azimuth)


def solve_bem(
    profile: SparProfile,
    omega: np.ndarray,
    water_depth: float,
    rho: float,
    g: float,
    panel_size: float,
    n_azimuth: int,
) -> HydroCoefficients:
    """Radiation and diffraction (heading 0) at every ``omega`` plus the infinite-frequency limit.

    Each frequency uses finite depth where the depth is below half a wavelength and infinite
    depth otherwise. Capytaine's exp(-i omega t) excitation is conjugated to exp(+i omega t).

    Raises
    ------
    BEMError
        If Capytaine fails or returns non-finite coefficients.

    """
    cpt = require("capytaine", "core")
    froude_krylov = require("capytaine.bem.airy_waves", "core").froude_krylov_force
    logging.getLogger("capytaine").setLevel(logging.ERROR)
    mesh = capytaine_mesh(mesh_spec(profile, panel_size, n_azimuth))
    body = cpt.FloatingBody(mesh=mesh, dofs=cpt.rigid_body_dofs(rotation_center=(0.0, 0.0, 0.0)))
    body = body.with_only_dofs(list(_DOF_NAMES))
    problems = []
    for w in list(omega) + [np.inf]:
        depth = water_depth if np.isfinite(w) and water_depth < wavelength(w, water_depth, g) / 2 else np.inf
        problems += [
            cpt.RadiationProblem(body=body, radiating_dof=d, omega=w, water_depth=depth, rho=rho, g=g)
            for d in _DOF_NAMES
        ]
        if np.isfinite(w):
            problems.append(
                cpt.DiffractionProblem(body=body, wave_direction=0.0, omega=w, water_depth=depth, rho=rho, g=g)
            )
    try:
        with contextlib.redirect_stdout(io.StringIO()), _seeded_prony():
            results = cpt.BEMSolver().solve_all(problems, progress_bar=False)
    except Exception as exc:  # Capytaine raises many types
        raise BEMError(f"Capytaine failed: {exc}") from exc
    return _collect(results, np.asarray(omega, float), froude_krylov)


PRONY_SEED = 20240101  # seed of the jitter in Capytaine's finite-depth Prony fits (any fixed value)


@contextlib.contextmanager
def _seeded_prony():
    """Make Capytaine's finite-depth Green function reproducible during one solve.

    Capytaine 3 fits the finite-depth Green function with a Prony decomposition whose sample range
    is jittered by up to 1 % from an unseeded module generator (``prony_decomposition.RNG``), so two
    runs of the same problem differ by up to 2e-6 of the added mass. A fixed seed per solve makes
    the coefficients a function of the hull and the frequencies alone; the fits are cached per
    solver instance, and every solve makes a new one.
    """
    prony = require("capytaine.tools.prony_decomposition", "core")
    saved = prony.RNG
    prony.RNG = np.random.default_rng(PRONY_SEED)
    try:
        yield
    finally:
        prony.RNG = saved


def _collect(results, omega: np.ndarray, froude_krylov) -> HydroCoefficients:
    n = omega.size
    index = {w: i for i, w in enumerate(omega)}
    a = np.zeros((n, 3, 3))
    b = np.zeros((n, 3, 3))
    x = np.zeros((n, 3), dtype=complex)
    a_inf = np.zeros((3, 3))
    for res in results:
        w = float(res.omega)
        if hasattr(res, "radiating_dof"):
            j = _DOF_NAMES.index(res.radiating_dof)
            for i, name in enumerate(_DOF_NAMES):
                if np.isinf(w):
                    a_inf[i, j] = res.added_mass[name]
                else:
                    a[index[w], i, j] = res.added_mass[name]
                    b[index[w], i, j] = res.radiation_damping[name]
        else:
            fk = froude_krylov(res.problem)
            for i, name in enumerate(_DOF_NAMES):
                x[index[w], i] = np.conj(res.forces[name] + fk[name])
    out = HydroCoefficients(omega=omega, added_mass=a, damping=b, excitation=x, added_mass_inf=a_inf)
    if not all(np.all(np.isfinite(v)) for v in (a, b, x, a_inf)):
        raise BEMError("Capytaine returned non-finite coefficients")
    return out
