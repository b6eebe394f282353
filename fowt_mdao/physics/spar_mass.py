"""Mass, CG and pitch inertia of a vertical circular member: steel shell, bulkheads and ballast fill.

The member is described as RAFT describes one (``rA``/``rB`` ends, stations, outer diameters,
wall thicknesses, ``l_fill``/``rho_fill`` per segment, caps). Along z the outer diameter and
the wall thickness vary linearly between stations; the shell is the annulus between the outer
and the inner diameter (outer minus twice the wall); the ballast of a segment fills the inner
diameter from the segment's lower station up to ``l_fill``; a cap is a disk of the inner
diameter (less its own hole) and of thickness ``cap_t`` centred on its station, or set inside
the member where the station is one of its ends (RAFT's OC3 keel plate). A part of radii
r_o(z) > r_i(z) and density rho has, per unit height, the mass dm = rho pi (r_o^2 - r_i^2) dz and
adds dm (r_o^2 + r_i^2) / 4 + dm z^2 to the pitch inertia about the waterline. Between stations
these integrands are polynomials in z of degree at most four, so each piece between stations is
integrated exactly by three-point Gauss-Legendre quadrature.

Every function takes complex values (complex-step derivatives): branches look at real parts only.
"""

import dataclasses
from dataclasses import dataclass

import numpy as np

from fowt_mdao.physics.physics_errors import BallastError

_GAUSS_X, _GAUSS_W = np.polynomial.legendre.leggauss(3)  # exact to degree 5 on [-1, 1]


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
        """Inner diameter [m] at heights ``z`` (real heights)."""
        return np.interp(z, self.z, self.outer_diameter) - 2.0 * np.interp(z, self.z, self.wall_thickness)


def _linear(z, stations, values, k: int):
    """Value at heights ``z`` of the piecewise-linear ``values`` on segment k (complex-safe)."""
    z0, z1 = stations[k], stations[k + 1]
    return values[k] + (values[k + 1] - values[k]) * (z - z0) / (z1 - z0)


def _moments(pieces, density) -> MassProperties:
    """Mass properties of radial profiles integrated over height intervals.

    ``pieces`` are (z0, z1, r_out(z), r_in(z)) with radii callables polynomial in z of degree at
    most two on [z0, z1] (so three Gauss points integrate every term exactly).
    """
    mass = first = second = radial = 0.0
    for z0, z1, r_out, r_in in pieces:
        half = (z1 - z0) / 2.0
        z = (z0 + z1) / 2.0 + half * _GAUSS_X
        ro2, ri2 = r_out(z) ** 2, r_in(z) ** 2
        dm = density * np.pi * (ro2 - ri2) * _GAUSS_W * half
        mass, first, second = mass + dm.sum(), first + (dm * z).sum(), second + (dm * z**2).sum()
        radial = radial + (dm * (ro2 + ri2) / 4.0).sum()
    if np.real(mass) <= 0.0:
        return MassProperties(0.0, 0.0, 0.0)
    cg = first / mass
    return MassProperties(mass, cg, radial + second - mass * cg**2)


def _pieces(m: VerticalMember, z0, z1, hole_radius=None) -> list:
    """The interval [z0, z1] split at the member's stations, with the outer and inner radius of each piece.

    With ``hole_radius`` the piece's outer radius is the member's inner radius and its inner radius
    that constant (a cap; a fill has 0): the shell otherwise.
    """
    z = m.z
    out = []
    for k in range(z.size - 1):
        lo, hi = _clip_interval(z0, z1, z[k], z[k + 1])
        if np.real(hi - lo) <= 0.0:
            continue
        outer = lambda s, k=k: _linear(s, z, m.outer_diameter, k) / 2.0  # noqa: E731
        inner = lambda s, k=k, outer=outer: outer(s) - _linear(s, z, m.wall_thickness, k)  # noqa: E731
        if hole_radius is None:
            out.append((lo, hi, outer, inner))
        else:
            out.append((lo, hi, inner, lambda s, r=hole_radius: np.zeros_like(s) + r))
    return out


def _clip_interval(z0, z1, a, b):
    """[z0, z1] intersected with [a, b], by real parts (the values keep their imaginary parts)."""
    lo = z0 if np.real(z0) > np.real(a) else a
    hi = z1 if np.real(z1) < np.real(b) else b
    return lo, hi


def member_mass(m: VerticalMember) -> dict[str, MassProperties]:
    """Mass properties of the member's ``shell``, ``caps`` and ``ballast`` (parts with mass only).

    Raises
    ------
    ValueError
        If the geometry is inconsistent: stations not increasing, a wall thicker than the radius,
        a fill longer than its segment, a cap outside the member.

    """
    z = np.asarray(m.z)
    zr = np.real(z)
    if z.ndim != 1 or z.size < 2 or np.any(np.diff(zr) <= 0.0):
        raise ValueError("member stations must be at least two strictly increasing heights")
    if np.any(np.real(m.outer_diameter) - 2.0 * np.real(m.wall_thickness) < 0.0):
        raise ValueError("a wall thickness exceeds half the outer diameter")
    parts: dict[str, MassProperties] = {"shell": _moments(_pieces(m, z[0], z[-1]), m.shell_density)}
    for zc, thickness, hole in m.caps:
        if not zr[0] <= np.real(zc) <= zr[-1]:
            raise ValueError(f"cap at z = {np.real(zc)} m lies outside the member ({zr[0]} to {zr[-1]} m)")
        lo = zc - thickness / 2.0  # kept inside the member
        lo = z[0] if np.real(lo) < zr[0] else lo
        lo = z[-1] - thickness if np.real(lo) > zr[-1] - np.real(thickness) else lo
        cap = _moments(_pieces(m, lo, lo + thickness, hole / 2.0), m.shell_density)
        parts["caps"] = parts["caps"] + cap if "caps" in parts else cap
    for k, (length, density) in enumerate(zip(m.fill_length, m.fill_density, strict=True)):
        if np.real(length) <= 0.0 or np.real(density) <= 0.0:
            continue
        if np.real(length) > zr[k + 1] - zr[k] + 1e-9:
            raise ValueError(
                f"fill of segment {k} ({np.real(length)} m) is longer than the segment ({zr[k + 1] - zr[k]} m)"
            )
        fill = _moments(_pieces(m, z[k], z[k] + length, 0.0), density)
        parts["ballast"] = parts["ballast"] + fill if "ballast" in parts else fill
    return {k: v for k, v in parts.items() if np.real(v.mass) > 0.0}


def total(parts: dict[str, MassProperties]) -> MassProperties:
    """The parts combined (parallel-axis theorem)."""
    values = list(parts.values())
    out = values[0]
    for p in values[1:]:
        out = out + p
    return out


def keel_filled(member: VerticalMember, height: float, density: float) -> VerticalMember:
    """The member with ballast of one density [kg/m^3] filling it from the keel up to ``height`` [m] above it."""
    z = np.asarray(member.z)
    raw = height - (z[:-1] - z[0])
    segment = np.diff(z)
    lengths = np.where(np.real(raw) <= 0.0, 0.0 * raw, np.where(np.real(raw) >= np.real(segment), segment, raw))
    density = np.where(np.real(lengths) > 0.0, density, 0.0 * density)
    return dataclasses.replace(member, fill_length=lengths, fill_density=density)


def _inner_area(member: VerticalMember, z_top) -> complex:
    """Inner cross-section area [m^2] at height ``z_top`` (d ballast mass / d fill height per unit density)."""
    z = np.asarray(member.z)
    k = int(np.clip(np.searchsorted(np.real(z), np.real(z_top)) - 1, 0, z.size - 2))
    radius = _linear(z_top, z, member.outer_diameter, k) / 2.0 - _linear(z_top, z, member.wall_thickness, k)
    return np.pi * radius**2


def float_with_ballast(
    member: VerticalMember, ballast_density: float, platform_mass: float, bracketed: float | None = None
) -> tuple[VerticalMember, dict[str, MassProperties]]:
    """The member filled from the keel with ballast of one density until it weighs ``platform_mass`` [kg].

    ``platform_mass`` is what floats the system at its draft (the BEM dataset's rule: rho V minus
    the turbine's mass and the mooring's vertical load over g). The member's own fill is replaced.
    The fill height is bracketed by bisection (to 1e-9 m) on the monotonic ballast mass and then
    polished by two Newton steps (slope: density x the inner area at the fill's top), which also
    carry complex-step perturbations of the inputs into the height. ``bracketed`` is a fill
    height [m] already bisected for the real parts of these inputs (the columns of a complex step
    share it): only the Newton steps are taken.

    Raises
    ------
    BallastError
        If the shell and caps alone outweigh ``platform_mass``, or the ballast would have to rise
        to the waterline (z = 0) or the member's top.

    """
    z = np.asarray(member.z)
    dry = total(member_mass(keel_filled(member, 0.0, 0.0)))
    if np.real(dry.mass) >= np.real(platform_mass):
        raise BallastError(
            f"negative ballast: the shell and caps weigh {np.real(dry.mass):.4g} kg, "
            f"the spar may weigh {np.real(platform_mass):.4g} kg"
        )
    top = (0.0 if np.real(z[-1]) > 0.0 else z[-1]) - z[0]  # the ballast stays below the waterline

    def excess(height) -> complex:
        return total(member_mass(keel_filled(member, height, ballast_density))).mass - platform_mass

    if np.real(excess(top)) < 0.0:
        raise BallastError(
            f"ballast above the waterline: filled to the waterline at {np.real(ballast_density):g} kg/m^3 the spar "
            f"weighs {np.real(excess(top) + platform_mass):.4g} kg of the {np.real(platform_mass):.4g} kg it must"
        )
    if bracketed is None:
        lo, hi = 0.0, float(np.real(top))
        while hi - lo > 1e-9:
            mid = 0.5 * (lo + hi)
            lo, hi = (mid, hi) if np.real(excess(mid)) < 0.0 else (lo, mid)
        height = 0.5 * (lo + hi)
    else:
        height = bracketed
    for _ in range(2):
        height = height - excess(height) / (ballast_density * _inner_area(member, z[0] + height))
    out = keel_filled(member, height, ballast_density)
    return out, member_mass(out)
