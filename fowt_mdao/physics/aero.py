"""Rotor loads on the platform: the precomputed aero table, its lookup, and load geometry.

The table (paper Sec. 3.2) holds, over mean wind speed U, turbulence intensity TI and rotor
inclination (shaft tilt + mean platform pitch): the steady thrust and hub pitching moment,
dT/dU (aerodynamic damping) and the complex Fourier amplitudes of the fluctuating thrust of a
1 h turbulent record, T'(t) = Re sum_k a_k exp(i omega_k t), omega_k = 2 pi k / duration.
"""

from dataclasses import dataclass

import numpy as np


class AeroTableRangeError(ValueError):
    """A lookup outside the precomputed grid (no silent extrapolation)."""


@dataclass(frozen=True)
class AeroTable:
    """Precomputed rotor loads on a (U, TI, inclination) grid; see the module docstring."""

    wind_speed: np.ndarray  # (nu,) m/s
    turbulence_intensity: np.ndarray  # (nti,) -
    inclination_deg: np.ndarray  # (ni,) deg, added to the shaft tilt
    rotor_speed_rpm: np.ndarray  # (nu,) steady schedule
    pitch_deg: np.ndarray  # (nu,) steady schedule
    thrust: np.ndarray  # (nu, ni) N, along the shaft
    hub_moment: np.ndarray  # (nu, ni) N m, about the hub's y axis
    power: np.ndarray  # (nu, ni) W
    dthrust_du: np.ndarray  # (nu, ni) N s/m at fixed rotor speed and pitch
    thrust_fft: np.ndarray  # (nu, nti, ni, nk) complex, k = 1..nk
    duration: float  # s, record length of the fluctuations
    provenance: str  # JSON text: seed, grid, versions, method

    def check_range(self, wind_speed: float, ti: float) -> None:
        """Raise :class:`AeroTableRangeError` if U or TI lie outside the grid."""
        for name, v, grid in (
            ("wind speed", wind_speed, self.wind_speed),
            ("turbulence intensity", ti, self.turbulence_intensity),
        ):
            if not grid[0] <= v <= grid[-1]:
                raise AeroTableRangeError(f"{name} {v:g} outside the aero table range [{grid[0]:g}, {grid[-1]:g}]")


def _weights(grid: np.ndarray, x: float) -> tuple[int, float]:
    """Lower index and weight of linear interpolation on an ascending grid (x clipped to it)."""
    if grid.size == 1:
        return 0, 0.0
    x = float(np.clip(x, grid[0], grid[-1]))
    i = int(np.clip(np.searchsorted(grid, x, side="right") - 1, 0, grid.size - 2))
    return i, (x - grid[i]) / (grid[i + 1] - grid[i])


def _lerp(values: np.ndarray, axes: list[tuple[int, float]]) -> np.ndarray:
    """Multilinear interpolation over the leading axes of ``values``."""
    out = values
    for i, w in axes:
        j = min(i + 1, out.shape[0] - 1)
        out = (1.0 - w) * out[i] + w * out[j]
    return out


@dataclass(frozen=True)
class AeroPoint:
    """Interpolated rotor loads at one (U, TI, inclination)."""

    rotor_speed_rpm: float
    pitch_deg: float
    thrust: float
    hub_moment: float
    power: float
    dthrust_du: float
    thrust_fft: np.ndarray  # (nk,) complex


def lookup(table: AeroTable, wind_speed: float, ti: float, inclination_deg: float) -> AeroPoint:
    """Multilinear interpolation of the table (U and TI must lie inside; inclination is clipped).

    All records share one turbulence seed, so neighbouring grid points hold the same realisation
    rescaled and their complex amplitudes interpolate without losing energy to phase mixing.
    """
    table.check_range(wind_speed, ti)
    iu = _weights(table.wind_speed, wind_speed)
    it = _weights(table.turbulence_intensity, ti)
    ii = _weights(table.inclination_deg, inclination_deg)
    fft = _lerp(np.moveaxis(_lerp(table.thrust_fft, [iu]), 1, 0), [ii])  # (nti, nk) after the U, incl. axes
    return AeroPoint(
        rotor_speed_rpm=float(_lerp(table.rotor_speed_rpm, [iu])),
        pitch_deg=float(_lerp(table.pitch_deg, [iu])),
        thrust=float(_lerp(table.thrust, [iu, ii])),
        hub_moment=float(_lerp(table.hub_moment, [iu, ii])),
        power=float(_lerp(table.power, [iu, ii])),
        dthrust_du=float(_lerp(table.dthrust_du, [iu, ii])),
        thrust_fft=_lerp(fft, [it]),
    )


def band_dropped_variance(thrust_fft: np.ndarray, k_lo: int, k_hi: int) -> float:
    """Fraction of the fluctuating-thrust variance outside the FFT bins [k_lo, k_hi) of a response band.

    ``thrust_fft`` holds the amplitudes a_k for k = 1..nk (:func:`fourier_amplitudes`); each bin's
    variance is |a_k|^2 / 2.
    """
    power = np.abs(np.asarray(thrust_fft)) ** 2
    total = power.sum()
    if total <= 0.0:
        return 0.0
    k = np.arange(1, power.size + 1)
    return float(power[(k < k_lo) | (k >= k_hi)].sum() / total)


def fourier_amplitudes(x: np.ndarray, n_keep: int) -> np.ndarray:
    """Complex amplitudes a_k (k = 1..n_keep) with x(t) - mean = Re sum a_k exp(i omega_k t)."""
    spec = np.fft.rfft(np.asarray(x, float) - np.mean(x))
    return spec[1 : n_keep + 1] * (2.0 / x.size)


def rotor_force_on_platform(thrust, hub_moment, inclination_rad, hub_height: float, overhang: float):
    """Surge force, heave force and pitch moment about the origin of a shaft-axis thrust.

    The shaft points downwind at ``inclination`` below horizontal (tilt + platform pitch); the hub
    sits ``overhang`` upwind of the tower axis at ``hub_height``; the hub moment adds to pitch.
    """
    fx = thrust * np.cos(inclination_rad)
    fz = -thrust * np.sin(inclination_rad)
    my = hub_height * fx + overhang * fz + hub_moment
    return fx, fz, my


def aero_damping_matrix(dthrust_du: float, inclination_rad: float, hub_height: float) -> np.ndarray:
    """Quasi-steady aerodynamic damping from dT/dU and the fore-aft hub velocity (surge, pitch)."""
    c = np.cos(inclination_rad)
    b = dthrust_du * c
    return b * np.array([[1.0, 0.0, hub_height], [0.0, 0.0, 0.0], [hub_height, 0.0, hub_height**2]])
