"""Mass, CG and pitch inertia of a vertical circular member: steel shell, bulkheads and ballast fill.

The member is described as RAFT describes one (``rA``/``rB`` ends, stations, outer diameters,
wall thicknesses, ``l_fill``/``rho_fill`` per segment, caps). Along z the outer diameter and
the wall thickness vary linearly between stations; the shell is the annulus between the outer
and the inner diameter (outer minus twice the wall); the ballast of a segment fills the inner
diameter from the segment's lower station up to ``l_fill``; a cap is a disk of the inner
diameter (less its own hole) and of thickness ``cap_t`` centred on its station, or set inside
the member where the station is one of its ends (RAFT's OC3 keel plate). Every part is
integrated in thin slices (midpoint rule): a slice of radii r_o > r_i and mass dm contributes
dm (r_o^2 + r_i^2) / 4 + dm z^2 to the pitch inertia about the waterline.
"""

import dataclasses
from dataclasses import dataclass

import numpy as np

from fowt_mdao.physics.physics_errors import BallastError

_SLICES_PER_M = 50  # midpoint-rule slices per metre of member


@dataclass(frozen=True)
class MassProperties:
    """Mass [kg], CG height [m] (z up, waterline 0) and pitch inertia about the CG [kg m^2]."""

    mass: float
    cg_z: float
    pitch_inertia_cg: float

    def __add__(self, other: "MassProperties") -> "MassProperties":
        mass = self.mass + other.mass
        cg = (self.mass * self.cg_z + other.mass * other.cg_z) / mass
        inertia = sum(p.pitch_inertia_cg + p.mass * (p.cg_z - cg) ** 2 for p in (self, other))
        return MassProperties(mass, cg, inertia)


@dataclass(frozen=True)
class VerticalMember:
    """A vertical circular member between heights ``z`` [m] (increasing) with per-station geometry.

    ``outer_diameter`` and ``wall_thickness`` are per station [m]; ``fill_length`` [m] and
    ``fill_density`` [kg/m^3] per segment (between consecutive stations); ``caps`` are
    (z [m], thickness [m], hole diameter [m]) bulkheads.
    """

    z: np.ndarray
    outer_diameter: np.ndarray
    wall_thickness: np.ndarray
    shell_density: float
    fill_length: np.ndarray
    fill_density: np.ndarray
    caps: tuple[tuple[float, float, float], ...] = ()

    def inner_diameter(self, z: np.ndarray) -> np.ndarray:
        """Inner diameter [m] at heights ``z``."""
        return np.interp(z, self.z, self.outer_diameter) - 2.0 * np.interp(z, self.z, self.wall_thickness)


def _slices(z0: float, z1: float) -> tuple[np.ndarray, float]:
    n = max(1, int(np.ceil((z1 - z0) * _SLICES_PER_M)))
    dz = (z1 - z0) / n
    return z0 + dz * (np.arange(n) + 0.5), dz


def _annulus(z: np.ndarray, dz: float, r_out: np.ndarray, r_in: np.ndarray, density: float) -> MassProperties:
    dm = density * np.pi * (r_out**2 - r_in**2) * dz
    mass = float(dm.sum())
    if mass <= 0.0:
        return MassProperties(0.0, 0.0, 0.0)
    cg = float((dm * z).sum() / mass)
    inertia = float((dm * ((r_out**2 + r_in**2) / 4.0 + (z - cg) ** 2)).sum())
    return MassProperties(mass, cg, inertia)


def member_mass(m: VerticalMember) -> dict[str, MassProperties]:
    """Mass properties of the member's ``shell``, ``caps`` and ``ballast`` (parts with mass only).

    Raises
    ------
    ValueError
        If the geometry is inconsistent: stations not increasing, a wall thicker than the radius,
        a fill longer than its segment, a cap outside the member.

    """
    z = np.asarray(m.z, float)
    if z.ndim != 1 or z.size < 2 or np.any(np.diff(z) <= 0.0):
        raise ValueError("member stations must be at least two strictly increasing heights")
    if np.any(m.inner_diameter(z) < 0.0):
        raise ValueError("a wall thickness exceeds half the outer diameter")
    parts: dict[str, MassProperties] = {}
    zs, dz = _slices(float(z[0]), float(z[-1]))
    shell = _annulus(zs, dz, np.interp(zs, z, m.outer_diameter) / 2.0, m.inner_diameter(zs) / 2.0, m.shell_density)
    parts["shell"] = shell
    for zc, thickness, hole in m.caps:
        if not z[0] <= zc <= z[-1]:
            raise ValueError(f"cap at z = {zc} m lies outside the member ({z[0]} to {z[-1]} m)")
        lo = min(max(zc - thickness / 2.0, z[0]), z[-1] - thickness)  # kept inside the member
        hi = lo + thickness
        zc_s, dzc = _slices(lo, hi)
        r_in = np.full(zc_s.shape, hole / 2.0)
        cap = _annulus(zc_s, dzc, m.inner_diameter(zc_s) / 2.0, r_in, m.shell_density)
        parts["caps"] = parts["caps"] + cap if "caps" in parts else cap
    for k, (length, density) in enumerate(zip(m.fill_length, m.fill_density, strict=True)):
        if length <= 0.0 or density <= 0.0:
            continue
        if length > z[k + 1] - z[k] + 1e-9:
            raise ValueError(f"fill of segment {k} ({length} m) is longer than the segment ({z[k + 1] - z[k]} m)")
        zf, dzf = _slices(float(z[k]), float(z[k] + length))
        fill = _annulus(zf, dzf, m.inner_diameter(zf) / 2.0, np.zeros(zf.shape), density)
        parts["ballast"] = parts["ballast"] + fill if "ballast" in parts else fill
    return {k: v for k, v in parts.items() if v.mass > 0.0}


def total(parts: dict[str, MassProperties]) -> MassProperties:
    """The parts combined (parallel-axis theorem)."""
    values = list(parts.values())
    out = values[0]
    for p in values[1:]:
        out = out + p
    return out


def keel_filled(member: VerticalMember, height: float, density: float) -> VerticalMember:
    """The member with ballast of one density [kg/m^3] filling it from the keel up to ``height`` [m] above it."""
    z = np.asarray(member.z, float)
    lengths = np.clip(height - (z[:-1] - z[0]), 0.0, np.diff(z))
    return dataclasses.replace(member, fill_length=lengths, fill_density=np.where(lengths > 0.0, density, 0.0))


def float_with_ballast(
    member: VerticalMember, ballast_density: float, platform_mass: float
) -> tuple[VerticalMember, dict[str, MassProperties]]:
    """The member filled from the keel with ballast of one density until it weighs ``platform_mass`` [kg].

    ``platform_mass`` is what floats the system at its draft (the BEM dataset's rule: rho V minus
    the turbine's mass and the mooring's vertical load over g). The member's own fill is replaced;
    the fill height is found by bisection (to 1e-9 m) on the monotonic ballast mass.

    Raises
    ------
    BallastError
        If the shell and caps alone outweigh ``platform_mass``, or the ballast would have to rise
        to the waterline (z = 0) or the member's top.

    """
    z = np.asarray(member.z, float)
    dry = total(member_mass(keel_filled(member, 0.0, 0.0)))
    if dry.mass >= platform_mass:
        raise BallastError(
            f"negative ballast: the shell and caps weigh {dry.mass:.4g} kg, the spar may weigh {platform_mass:.4g} kg"
        )
    top = min(0.0, float(z[-1])) - float(z[0])  # the ballast stays below the waterline

    def mass(height: float) -> float:
        return total(member_mass(keel_filled(member, height, ballast_density))).mass

    if mass(top) < platform_mass:
        raise BallastError(
            f"ballast above the waterline: filled to the waterline at {ballast_density:g} kg/m^3 the spar weighs "
            f"{mass(top):.4g} kg of the {platform_mass:.4g} kg it must"
        )
    lo, hi = 0.0, top
    while hi - lo > 1e-9:
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if mass(mid) < platform_mass else (lo, mid)
    out = keel_filled(member, 0.5 * (lo + hi), ballast_density)
    return out, member_mass(out)
