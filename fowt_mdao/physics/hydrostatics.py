"""Hydrostatic and gravitational restoring and the rigid-body mass matrix (surge, heave, pitch).

Conventions: origin on the still waterline at the spar axis, z up, DOFs ordered
(surge [m], heave [m], pitch [rad]); positive pitch moves points above the origin towards +x.
"""

from dataclasses import dataclass

import numpy as np

from fowt_mdao.physics.physics_errors import UnstableDesignError
from fowt_mdao.physics.spar_geometry import (
    SparProfile,
    centre_of_buoyancy_z,
    displaced_volume,
    waterplane_area,
    waterplane_inertia,
)


@dataclass(frozen=True)
class MassItem:
    """A rigid mass on the axis: mass [kg], CG height [m], pitch inertia about its own CG [kg m^2]."""

    mass: float
    cg_z: float
    inertia_cg: float = 0.0


@dataclass(frozen=True)
class Hydrostatics:
    """Hydrostatic properties of the undisplaced hull."""

    volume: float
    cb_z: float
    waterplane_area: float
    waterplane_inertia: float
    c33: float
    c55_hydrostatic: float

    def metacentric_height(self, cg_z: float) -> float:
        """Metacentric height GM = z_B - z_G + I_wp / V [m] for a body with CG at ``cg_z``."""
        return self.cb_z - cg_z + self.waterplane_inertia / self.volume


def hydrostatics(profile: SparProfile, rho: float, g: float) -> Hydrostatics:
    """Displaced volume, centre of buoyancy, waterplane properties and hydrostatic C33, C55."""
    vol = displaced_volume(profile)
    cb = centre_of_buoyancy_z(profile)
    awp = waterplane_area(profile)
    iwp = waterplane_inertia(profile)
    return Hydrostatics(
        volume=vol,
        cb_z=cb,
        waterplane_area=awp,
        waterplane_inertia=iwp,
        c33=rho * g * awp,
        c55_hydrostatic=rho * g * (iwp + vol * cb),
    )


def linear_interp(x: np.ndarray, xp: np.ndarray, fp: np.ndarray) -> np.ndarray:
    """``np.interp`` inside [xp[0], xp[-1]] (its arithmetic, bit for bit) that also carries complex steps."""
    i = np.clip(np.searchsorted(xp.real, x.real, side="right") - 1, 0, xp.size - 2)
    slope = (fp[i + 1] - fp[i]) / (xp[i + 1] - xp[i])
    return np.where(x.real == xp[-1].real, fp[-1], slope * (x - xp[i]) + fp[i])


def tower_mass_item(z: np.ndarray, d: np.ndarray, t: np.ndarray, density: float) -> MassItem:
    """Mass, CG and pitch inertia about the CG of a tapered thin-walled circular tower.

    Outer diameter and wall thickness vary linearly between stations; the section's own
    rotary inertia (m (r_o^2 + r_i^2) / 4 per unit length) is included.
    """
    z = np.asarray(z)
    zz = np.linspace(z[0], z[-1], 2001)
    dd, tt = linear_interp(zz, z, np.asarray(d)), linear_interp(zz, z, np.asarray(t))
    ro, ri = dd / 2.0, dd / 2.0 - tt
    mpl = density * np.pi * (ro**2 - ri**2)
    mass = np.trapezoid(mpl, zz)
    cg = np.trapezoid(mpl * zz, zz) / mass
    inertia = np.trapezoid(mpl * ((zz - cg) ** 2 + (ro**2 + ri**2) / 4.0), zz)
    return MassItem(mass=mass, cg_z=cg, inertia_cg=inertia)


def mass_matrix(items: list[MassItem]) -> np.ndarray:
    """3x3 rigid-body mass matrix about the origin for masses on the axis."""
    m = sum(it.mass for it in items)
    s = sum(it.mass * it.cg_z for it in items)
    i55 = sum(it.inertia_cg + it.mass * it.cg_z**2 for it in items)
    return np.array([[m, 0.0, s], [0.0, m, 0.0], [s, 0.0, i55]])


def gravitational_c55(items: list[MassItem], g: float) -> float:
    """Gravitational pitch restoring -g * sum(m_i z_i) [N m/rad] (negative for masses above 0)."""
    return -g * sum(it.mass * it.cg_z for it in items)


def restoring_matrix(hs: Hydrostatics, items: list[MassItem], g: float) -> np.ndarray:
    """Linear hydrostatic plus gravitational restoring matrix (no mooring)."""
    c = np.zeros((3, 3))
    c[1, 1] = hs.c33
    c[2, 2] = hs.c55_hydrostatic + gravitational_c55(items, g)
    return c


def net_buoyancy(hs: Hydrostatics, items: list[MassItem], rho: float, g: float) -> np.ndarray:
    """Constant generalised force at the undisplaced position: buoyancy minus weight [N, N, N m]."""
    weight = g * sum(it.mass for it in items)
    return np.array([0.0, rho * g * hs.volume - weight, 0.0])


def check_stable(c_total: np.ndarray) -> None:
    """Raise :class:`UnstableDesignError` unless heave and pitch restoring are positive."""
    for i, name in ((1, "heave C33"), (2, "pitch C55")):
        if not c_total[i, i] > 0.0:
            raise UnstableDesignError(
                f"total {name} restoring is {c_total[i, i]:.4g} (must be > 0): the design is unstable"
            )
