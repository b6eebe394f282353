"""A spar hull that floats at its draft: shell steel, keel ballast and the system's stability.

The hull (its stations from the keel to the waterline, then a freeboard section of the waterline
radius up to the tower base) is a :class:`~fowt_mdao.physics.spar_mass.VerticalMember` with a wall
thickness per station. It is filled from the keel with ballast of one density until the platform
weighs what floats the system at its draft (the BEM dataset's rule)::

    m_platform = rho V - (m_tower + m_RNA) - F_z,moor / g,

with F_z,moor the mooring's downward vertical load at zero offset. The platform's CG and pitch
inertia follow from its shell and ballast; the system's metacentric height from the platform,
tower and RNA::

    GM = z_B + I_wp / V - z_G,system   [m].

Every function takes complex values (complex-step derivatives), as the mass model does.
"""

from dataclasses import dataclass

import numpy as np

from fowt_mdao.physics.hydrostatics import MassItem, hydrostatics
from fowt_mdao.physics.physics_errors import UnstableDesignError
from fowt_mdao.physics.spar_geometry import SparProfile
from fowt_mdao.physics.spar_mass import MassProperties, VerticalMember, float_with_ballast, total


@dataclass(frozen=True)
class FloatingSpar:
    """Mass properties [kg, m, kg m^2] of a spar floating at its draft, and its ballast and stability."""

    platform: MassProperties  # shell + ballast, inertia about the platform CG
    shell: MassProperties
    ballast: MassProperties
    ballast_height: float  # ballast top above the keel [m]
    metacentric_height: float  # of the system (platform, tower, RNA) [m]


def hull_member(profile: SparProfile, freeboard: float, wall_thickness: np.ndarray, shell_density: float):
    """The hull as a member: its stations, then the tower base at ``freeboard`` [m] with the waterline radius.

    ``wall_thickness`` has one value per station of the member (the profile's stations and the
    freeboard station) [m]; ``shell_density`` [kg/m^3].
    """
    z = np.append(profile.z, 0.0 * profile.z[-1] + freeboard)
    d = 2.0 * np.append(profile.r, profile.r[-1])
    wall = np.asarray(wall_thickness)
    if wall.shape != z.shape:
        raise ValueError(
            f"wall thickness needs one value per hull station and the freeboard ({z.size}), got {wall.size}"
        )
    n = z.size - 1
    return VerticalMember(z, d, wall, shell_density, np.zeros(n), np.zeros(n))


def floating_spar(
    profile: SparProfile,
    freeboard: float,
    wall_thickness: np.ndarray,
    shell_density: float,
    ballast_density: float,
    turbine: list[MassItem],
    mooring_vertical_load: float,
    rho: float,
    g: float,
    gm_margin: float = 0.0,
    bracketed: float | None = None,
) -> FloatingSpar:
    """Fill the hull with keel ballast until the system floats at its draft; mass properties and GM.

    ``turbine`` are the tower and RNA as mass items on the axis; ``mooring_vertical_load`` is the
    lines' downward force on the platform at zero offset [N]; ``gm_margin`` the smallest system
    metacentric height accepted [m]; ``bracketed`` the real inputs' ballast height, for complex
    steps (:func:`~fowt_mdao.physics.spar_mass.float_with_ballast`).

    Raises
    ------
    BallastError
        Negative ballast (the shell alone is too heavy) or ballast above the waterline.
    UnstableDesignError
        A system metacentric height at or below ``gm_margin`` (and never above zero).

    """
    hs = hydrostatics(profile, rho, g)
    target = rho * hs.volume - sum(item.mass for item in turbine) - mooring_vertical_load / g
    member, parts = float_with_ballast(
        hull_member(profile, freeboard, wall_thickness, shell_density), ballast_density, target, bracketed
    )
    platform = total(parts)
    mass = platform.mass + sum(item.mass for item in turbine)
    cg = (platform.mass * platform.cg_z + sum(item.mass * item.cg_z for item in turbine)) / mass
    gm = hs.metacentric_height(cg)
    if not np.real(gm) > max(gm_margin, 0.0):
        raise UnstableDesignError(
            f"the system's metacentric height is {np.real(gm):.3f} m (must exceed {max(gm_margin, 0.0):g} m)"
        )
    return FloatingSpar(platform, parts["shell"], parts["ballast"], sum(member.fill_length), gm)
