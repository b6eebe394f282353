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
    fx, fz, _ = rotor_force_on_platform(thrust, 0.0, shaft_tilt, hub_height - z_base, overhang)
    rotor = (hub_height - z_base) * fx + overhang * fz + hub_moment
    z_all = np.concatenate([strips.z, [rna_z]])
    m_all = np.concatenate([strips.mass, [rna_mass]])
    arm = z_all - z_base
    inertia = -(np.sum(m_all * arm) * surge_acc + np.sum(m_all * arm * z_all) * pitch_acc) - rna_inertia * pitch_acc
    gravity = g * np.sum(m_all * arm) * np.sin(pitch) + g * rna_mass * rna_x * np.cos(pitch)
    return rotor + drag_moment + inertia + gravity


def tower_base_moment_slopes(
    pitch: np.ndarray,
    strips: TowerStrips,
    rna_mass: float,
    rna_x: float,
    rna_z: float,
    rna_inertia: float,
    z_base: float,
    hub_height: float,
    overhang: float,
    shaft_tilt: float,
    g: float,
) -> dict[str, np.ndarray]:
    """Derivatives of :func:`tower_base_moment` with respect to its time series, sample by sample.

    My is linear in thrust and the accelerations and depends on the pitch through the inclined
    weight alone; returns d My / d (thrust, surge_acc, pitch_acc, pitch), each of the pitch's shape.
    """
    fx, fz, _ = rotor_force_on_platform(1.0, 0.0, shaft_tilt, hub_height - z_base, overhang)
    z_all = np.concatenate([strips.z, [rna_z]])
    m_all = np.concatenate([strips.mass, [rna_mass]])
    first = np.sum(m_all * (z_all - z_base))
    second = np.sum(m_all * (z_all - z_base) * z_all) + rna_inertia
    ones = np.ones_like(pitch)
    return {
        "thrust": ((hub_height - z_base) * fx + overhang * fz) * ones,
        "surge_acc": -first * ones,
        "pitch_acc": -second * ones,
        "pitch": g * first * np.cos(pitch) - g * rna_mass * rna_x * np.sin(pitch),
    }
