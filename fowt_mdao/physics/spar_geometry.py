"""Axisymmetric spar hull: a piecewise-linear radius profile from the keel to the still waterline.

The integrals are complex-step safe (no casts to float), so components may differentiate them with ``cs``.
"""

from dataclasses import dataclass

import numpy as np

# Three-point Gauss-Legendre rule: exact for the cubic integrands z * r(z)^2 of a linear r(z).
_GAUSS_X = np.array([-np.sqrt(3.0 / 5.0), 0.0, np.sqrt(3.0 / 5.0)])
_GAUSS_W = np.array([5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0])


@dataclass(frozen=True)
class SparProfile:
    """Wetted hull profile.

    Attributes
    ----------
    z : ndarray
        Station heights [m], strictly increasing from the keel (``-draft``) to the waterline (0).
    r : ndarray
        Outer radius at each station [m]; linear in between.

    """

    z: np.ndarray
    r: np.ndarray

    @property
    def draft(self) -> float:
        """Draft [m]."""
        return -self.z[0]

    @property
    def waterline_radius(self) -> float:
        """Radius at the still waterline [m]."""
        return self.r[-1]


def make_profile(radii: np.ndarray, draft: float, stations_z: np.ndarray | None = None) -> SparProfile:
    """Build a profile from radii at stations; stations default to equal spacing keel to waterline."""
    radii = np.asarray(radii, dtype=float)
    if stations_z is None:
        stations_z = np.linspace(-draft, 0.0, radii.size)
    return SparProfile(z=np.asarray(stations_z, dtype=float), r=radii)


#: the complex step of :func:`complex_step_profiles`
COMPLEX_STEP = 1e-30


def complex_step_profiles(draft: float, radii: np.ndarray) -> list[SparProfile]:
    """Equally spaced profiles of (draft, radii) with the draft, then each radius, moved by i h.

    One profile per design variable, h = :data:`COMPLEX_STEP`: a function of the profile that is
    complex-step safe gives its derivative in each as ``f(profile).imag / h``.
    """
    out = []
    for col in range(1 + len(radii)):
        d, r = complex(draft), np.asarray(radii).astype(complex)
        if col == 0:
            d += 1j * COMPLEX_STEP
        else:
            r[col - 1] += 1j * COMPLEX_STEP
        out.append(SparProfile(z=np.linspace(-d, 0.0, r.size), r=r))
    return out


def _segment_integral(profile: SparProfile, integrand) -> float:
    """Integrate ``integrand(z, r)`` over the wetted length, exactly for polynomials up to degree 5."""
    total = 0.0
    for z0, z1, r0, r1 in zip(profile.z[:-1], profile.z[1:], profile.r[:-1], profile.r[1:]):
        half = 0.5 * (z1 - z0)
        t = 0.5 * (1.0 + _GAUSS_X)
        zq = z0 + (z1 - z0) * t
        rq = r0 + (r1 - r0) * t
        total += half * np.sum(_GAUSS_W * integrand(zq, rq))
    return total


def displaced_volume(profile: SparProfile) -> float:
    """Displaced volume of the undisplaced hull [m^3]."""
    return _segment_integral(profile, lambda z, r: np.pi * r**2)


def centre_of_buoyancy_z(profile: SparProfile) -> float:
    """Vertical centre of buoyancy [m], negative below the waterline."""
    return _segment_integral(profile, lambda z, r: np.pi * r**2 * z) / displaced_volume(profile)


def waterplane_area(profile: SparProfile) -> float:
    """Waterplane area [m^2]."""
    return np.pi * profile.waterline_radius**2


def waterplane_inertia(profile: SparProfile) -> float:
    """Second moment of the waterplane area about the y axis [m^4]."""
    return np.pi * profile.waterline_radius**4 / 4.0


def drag_strips(profile: SparProfile, max_length: float = 1.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Horizontal slices for strip-theory drag.

    Returns
    -------
    z_mid, length, diameter : ndarray
        Slice mid-heights [m], slice lengths [m] and local diameters at the mid-heights [m].

    """
    z_mid, length, diameter = [], [], []
    for z0, z1, r0, r1 in zip(profile.z[:-1], profile.z[1:], profile.r[:-1], profile.r[1:]):
        n = max(1, int(np.ceil(np.real(z1 - z0) / max_length)))  # real: complex-step safe
        edges = np.linspace(z0, z1, n + 1)
        mids = 0.5 * (edges[:-1] + edges[1:])
        z_mid.append(mids)
        length.append(np.diff(edges))
        diameter.append(2.0 * (r0 + (r1 - r0) * (mids - z0) / (z1 - z0)))
    return np.concatenate(z_mid), np.concatenate(length), np.concatenate(diameter)
