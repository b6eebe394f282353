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
    """Axisymmetric panel mesh: meridian profile points (x, 0, z), azimuthal sectors and an optional lid.

    ``lid_points`` are the meridian points (x, 0, z) of a horizontal disk just below the waterline
    inside the hull, from the axis outward (None: no lid).
    """

    profile_points: np.ndarray
    n_azimuth: int
    lid_points: np.ndarray | None = None

    @property
    def n_panels(self) -> int:
        """Number of panels of the full mesh, the lid's included."""
        lid = 0 if self.lid_points is None else len(self.lid_points) - 1
        return (len(self.profile_points) - 1 + lid) * self.n_azimuth


def panel_size_for(omega_max: float, water_depth: float, g: float, max_panel_size: float) -> float:
    """Panel size: at most a quarter of the shortest wavelength (four panels per wavelength)."""
    return min(max_panel_size, wavelength(omega_max, water_depth, g) / 4.0)


def frequency_meshes(
    omega: np.ndarray, panel_size: float, min_panels_per_wavelength: int, water_depth: float, g: float
) -> dict[float, np.ndarray]:
    """The frequencies solved on each panel size, ``panel_size`` first (possibly none of them).

    ``panel_size`` takes the frequencies whose wavelength it divides at least
    ``min_panels_per_wavelength`` times; each other frequency gets a mesh of that many panels per
    its wavelength. With the default four and ``panel_size`` from :func:`panel_size_for`, every
    frequency is on the one mesh.
    """
    omega = np.asarray(omega, float)
    lam = np.array([wavelength(w, water_depth, g) for w in omega])
    own = lam / min_panels_per_wavelength < panel_size
    groups = {panel_size: omega[~own]}
    for size in sorted(set((lam[own] / min_panels_per_wavelength).tolist()), reverse=True):
        groups[size] = omega[own][lam[own] / min_panels_per_wavelength == size]
    return groups


#: the lid's depth below the waterline, in heights of the hull's top panel
LID_DEPTH_IN_TOP_PANELS = 1.0 / 3.0


def mesh_spec(
    profile: SparProfile, panel_size: float, n_azimuth: int, waterline_refinement: int = 0, lid: bool = False
) -> MeshSpec:
    """Meridian points from the keel's axis outward, then up the side to the waterline.

    That order makes Capytaine's rotation of the profile produce normals pointing into the
    water on the bottom disk and on the side (checked in the tests). The azimuthal count is
    ``n_azimuth``, or more if the panel size requires it. ``waterline_refinement`` halves the
    top panel that many times towards the waterline, where the radiated waves' source strength
    varies fastest; ``lid`` adds :func:`lid_points` against the irregular frequencies.
    """
    points = []
    n_r = max(3, int(np.ceil(3.0 * profile.r[0] / panel_size)))  # the keel disk sets heave added mass
    for x in np.linspace(0.0, profile.r[0], n_r + 1)[:-1]:
        points.append((x, 0.0, profile.z[0]))
    for z0, z1, r0, r1 in zip(profile.z[:-1], profile.z[1:], profile.r[:-1], profile.r[1:]):
        for t in _side_parameters(np.hypot(z1 - z0, r1 - r0), panel_size, z0 == profile.z[0]):
            points.append((r0 + t * (r1 - r0), 0.0, z0 + t * (z1 - z0)))
    below = np.array(points[-1])
    top = np.array((profile.r[-1], 0.0, profile.z[-1]))
    points += [tuple(below + (1.0 - 0.5**j) * (top - below)) for j in range(1, waterline_refinement + 1)]
    points.append(tuple(top))
    n_az = max(n_azimuth, int(np.ceil(2.0 * np.pi * float(np.max(profile.r)) / panel_size)))
    hull = np.array(points)
    return MeshSpec(
        profile_points=hull,
        n_azimuth=n_az,
        lid_points=lid_points(hull, panel_size, waterline_refinement) if lid else None,
    )


def lid_points(hull: np.ndarray, panel_size: float, rim_refinement: int) -> np.ndarray:
    """Meridian points of a lid closing the hull's interior free surface (the extended boundary condition).

    Without a lid, the hull's source distribution fails at the irregular frequencies of the
    interior Dirichlet problem (for a cylinder of waterline radius a and draft T at
    omega^2 = g (j / a) coth(j T / a), j a zero of J_0 or J_1: 1.6 rad/s for a = 9 m). The lid is a
    disk at :data:`LID_DEPTH_IN_TOP_PANELS` of the hull's top panel below the waterline, as wide
    as the hull there, with radial panels of at most ``panel_size`` halved ``rim_refinement``
    times towards the rim, as the hull's are towards the waterline. It has the hull's sectors, so
    the solve keeps its rotation symmetry.
    """
    z_top = hull[-1, 2]
    z = z_top - LID_DEPTH_IN_TOP_PANELS * (z_top - hull[-2, 2])
    side = hull[np.flatnonzero(hull[:, 2] == hull[0, 2])[-1] :]  # from the keel's edge up to the waterline
    radius = float(np.interp(z, side[:, 2], side[:, 0]))
    n = max(2, int(np.ceil(radius / panel_size)))
    r = list(np.linspace(0.0, radius, n + 1)[:-1])
    r += [r[-1] + (1.0 - 0.5**j) * (radius - r[-1]) for j in range(1, rim_refinement + 1)]
    return np.array([(x, 0.0, z) for x in [*r, radius]])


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
    """The Capytaine :class:`RotationSymmetricMesh` of a :class:`MeshSpec`'s hull."""
    cpt = require("capytaine", "core")
    return cpt.RotationSymmetricMesh.from_profile_points(spec.profile_points, spec.n_azimuth)


def capytaine_body(spec: MeshSpec):
    """The Capytaine floating body (surge, heave, pitch about the origin) of a :class:`MeshSpec`, lid included.

    Capytaine turns the lid's normals downward itself.
    """
    cpt = require("capytaine", "core")
    lid = {}
    if spec.lid_points is not None:
        lid["lid_mesh"] = cpt.RotationSymmetricMesh.from_profile_points(spec.lid_points, spec.n_azimuth)
    body = cpt.FloatingBody(mesh=capytaine_mesh(spec), dofs=cpt.rigid_body_dofs(rotation_center=(0.0, 0.0, 0.0)), **lid)
    return body.with_only_dofs(list(_DOF_NAMES))


def solve_bem(
    profile: SparProfile,
    omega: np.ndarray,
    water_depth: float,
    rho: float,
    g: float,
    panel_size: float,
    n_azimuth: int,
    waterline_refinement: int = 0,
    lid: bool = False,
    min_panels_per_wavelength: int = 4,
) -> HydroCoefficients:
    """Radiation and diffraction (heading 0) at every ``omega`` plus the infinite-frequency limit.

    Each frequency uses finite depth where the depth is below half a wavelength and infinite
    depth otherwise. Capytaine's exp(-i omega t) excitation is conjugated to exp(+i omega t).
    The mesh is :func:`mesh_spec`'s, with ``waterline_refinement`` and ``lid``; a frequency whose
    wavelength spans fewer than ``min_panels_per_wavelength`` panels of ``panel_size`` is solved on a
    finer mesh of its own (:func:`frequency_meshes`), after the others, and the infinite-frequency
    limit on the ``panel_size`` mesh.

    Raises
    ------
    BEMError
        If Capytaine fails or returns non-finite coefficients.

    """
    cpt = require("capytaine", "core")
    froude_krylov = require("capytaine.bem.airy_waves", "core").froude_krylov_force
    logging.getLogger("capytaine").setLevel(logging.ERROR)
    groups = frequency_meshes(omega, panel_size, min_panels_per_wavelength, water_depth, g)
    problems = []
    for size, group in groups.items():
        body = capytaine_body(mesh_spec(profile, size, n_azimuth, waterline_refinement, lid))
        for w in [*group, np.inf] if size == panel_size else group:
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
