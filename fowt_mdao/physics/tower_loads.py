"""Tower-base fore-aft bending moment in the time domain (paper Eqs 13-15).

My(t) about the tower base, positive for a downwind (+x) load above it, in the tower-fixed
frame (the tower pitches with the platform):

    My = rotor (thrust at the hub, shaft tilt, overhang, hub moment)
       + mean tower drag (Eq. 13, c_d = 1, power-law shear)
       - sum m_i a_i z_i - I_RNA pitch_acc        (inertia, Eq. 14, d'Alembert sign)
       + g sum m_i z_i sin(pitch)                 (inclined weight, Eq. 15 incl. its mean)
       + g m_RNA x_RNA cos(pitch)                 (RNA weight off the tower axis)

with z_i measured from the tower base and a_i = surge_acc + z_i,global * pitch_acc. The functions
are complex-step safe.
"""

from dataclasses import dataclass

import numpy as np

from fowt_mdao.physics.aero import rotor_force_on_platform
from fowt_mdao.physics.hydrostatics import linear_interp


@dataclass(frozen=True)
class TowerStrips:
    """Tower discretised in strips: global heights [m], masses [kg], outer diameters [m]."""

    z: np.ndarray
    mass: np.ndarray
    diameter: np.ndarray


def tower_strips(z: np.ndarray, d: np.ndarray, t: np.ndarray, density: float, n: int = 200) -> TowerStrips:
    """Midpoint strips of a tapered thin-walled tower (diameter and thickness linear between stations)."""
    edges = np.linspace(z[0], z[-1], n + 1)
    mid = 0.5 * (edges[:-1] + edges[1:])
    dd, tt = linear_interp(mid, z, d), linear_interp(mid, z, t)
    mass = density * np.pi * (dd * tt - tt**2) * np.diff(edges)
    return TowerStrips(z=mid, mass=mass, diameter=dd)


def tower_drag_moment(
    strips: TowerStrips,
    z_base: float,
    wind_speed: float,
    hub_height: float,
    shear: float,
    rho_air: float,
    cd: float = 1.0,
) -> float:
    """Mean tower-base moment of the tower drag (Eq. 13) [N m]."""
    dz = np.gradient(strips.z)
    q = 0.5 * rho_air * cd * wind_speed**2 * (strips.z / hub_height) ** (2.0 * shear)
    return np.sum(q * strips.diameter * dz * (strips.z - z_base))


@dataclass(frozen=True)
class MomentCoefficients:
    """My(t) = thrust T + constant + surge_acc a_x + pitch_acc a_theta + sin_pitch sin(theta) + cos_pitch cos(theta).

    Per unit of each record: [m] for T [N], [N m] for the constant, [kg m] for a_x [m/s^2],
    [kg m^2] for a_theta [rad/s^2], [N m] for the pitch terms. The moment is linear in these.
    """

    thrust: float
    constant: float
    surge_acc: float
    pitch_acc: float
    sin_pitch: float
    cos_pitch: float

    def as_array(self) -> np.ndarray:
        """The six coefficients in the field order."""
        return np.array([self.thrust, self.constant, self.surge_acc, self.pitch_acc, self.sin_pitch, self.cos_pitch])


def moment_coefficients(
    hub_moment: float,
    strips: TowerStrips,
    rna_mass: float,
    rna_x: float,
    rna_z: float,
    rna_inertia: float,
    z_base: float,
    hub_height: float,
    overhang: float,
    shaft_tilt: float,
    drag_moment: float,
    g: float,
) -> MomentCoefficients:
    """The coefficients of :func:`tower_base_moment` (see the module docstring)."""
    fx, fz, _ = rotor_force_on_platform(1.0, 0.0, shaft_tilt, hub_height - z_base, overhang)  # linear in T
    z_all = np.concatenate([strips.z, [rna_z]])
    m_all = np.concatenate([strips.mass, [rna_mass]])
    first = np.sum(m_all * (z_all - z_base))
    second = np.sum(m_all * (z_all - z_base) * z_all) + rna_inertia
    return MomentCoefficients(
        thrust=(hub_height - z_base) * fx + overhang * fz,
        constant=hub_moment + drag_moment,
        surge_acc=-first,
        pitch_acc=-second,
        sin_pitch=g * first,
        cos_pitch=g * rna_mass * rna_x,
    )


def moment_records(pitch: np.ndarray, surge_acc: np.ndarray, pitch_acc: np.ndarray, thrust: np.ndarray) -> np.ndarray:
    """The records the coefficients multiply (n, 6), in :class:`MomentCoefficients`' order."""
    return np.column_stack([thrust, np.ones_like(pitch), surge_acc, pitch_acc, np.sin(pitch), np.cos(pitch)])


def tower_base_moment(
    pitch: np.ndarray,
    surge_acc: np.ndarray,
    pitch_acc: np.ndarray,
    thrust: np.ndarray,
    hub_moment: float,
    strips: TowerStrips,
    rna_mass: float,
    rna_x: float,
    rna_z: float,
    rna_inertia: float,
    z_base: float,
    hub_height: float,
    overhang: float,
    shaft_tilt: float,
    drag_moment: float,
    g: float,
) -> np.ndarray:
    """Tower-base fore-aft moment time series [N m] (see the module docstring)."""
    c = moment_coefficients(
        hub_moment,
        strips,
        rna_mass,
        rna_x,
        rna_z,
        rna_inertia,
        z_base,
        hub_height,
        overhang,
        shaft_tilt,
        drag_moment,
        g,
    )
    return moment_from_coefficients(c, pitch, surge_acc, pitch_acc, thrust)


def moment_from_coefficients(
    c: MomentCoefficients, pitch: np.ndarray, surge_acc: np.ndarray, pitch_acc: np.ndarray, thrust: np.ndarray
) -> np.ndarray:
    """My(t) [N m] from its coefficients and the records."""
    return (
        c.thrust * thrust
        + c.constant
        + c.surge_acc * surge_acc
        + c.pitch_acc * pitch_acc
        + c.sin_pitch * np.sin(pitch)
        + c.cos_pitch * np.cos(pitch)
    )


def tower_base_moment_slopes(pitch: np.ndarray, c: MomentCoefficients) -> dict[str, np.ndarray]:
    """Derivatives of :func:`tower_base_moment` with respect to its time series, sample by sample.

    My is linear in thrust and the accelerations and depends on the pitch through the inclined
    weight alone; returns d My / d (thrust, surge_acc, pitch_acc, pitch), each of the pitch's shape.
    """
    ones = np.ones_like(pitch)
    return {
        "thrust": c.thrust * ones,
        "surge_acc": c.surge_acc * ones,
        "pitch_acc": c.pitch_acc * ones,
        "pitch": c.sin_pitch * np.cos(pitch) - c.cos_pitch * np.sin(pitch),
    }
