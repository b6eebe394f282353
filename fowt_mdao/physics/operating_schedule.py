"""Steady operating schedule of a variable-speed, pitch-regulated rotor (no dynamic controller).

Region 2: tip-speed-ratio tracking, rotor speed clipped to its limits, blade pitch 0.
Region 3: rated rotor speed, blade pitch (towards feather) for rated mechanical power.
Alternatively the operating point is read from a control look-up table (:func:`table_operating_point`).
"""

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike
from scipy.optimize import brentq

RPM = 2.0 * np.pi / 60.0


@dataclass(frozen=True)
class ScheduleLimits:
    """Rotor radius [m], design TSR, rotor-speed limits [rpm], rated mechanical power [W]."""

    tip_radius: float
    design_tsr: float
    min_rpm: float
    max_rpm: float
    rated_power: float


@dataclass(frozen=True)
class OperatingPoint:
    """Rotor speed [rpm] and blade pitch [deg] at a mean wind speed [m/s]."""

    wind_speed: float
    rotor_speed_rpm: float
    pitch_deg: float
    region: int


def region2_rotor_speed(wind_speed: float, lim: ScheduleLimits) -> float:
    """TSR-tracking rotor speed [rpm] inside the limits."""
    rpm = lim.design_tsr * wind_speed / lim.tip_radius / RPM
    return float(np.clip(rpm, lim.min_rpm, lim.max_rpm))


def operating_point(
    wind_speed: float, power: Callable[[float, float, float], float], lim: ScheduleLimits, max_pitch: float = 45.0
) -> OperatingPoint:
    """Steady operating point; ``power(U, rpm, pitch_deg)`` returns the aerodynamic power [W].

    Region 3 applies where the region-2 point would exceed rated power; the pitch is then the
    root of P(U, max_rpm, pitch) = rated_power on (0, max_pitch) deg.
    """
    rpm = region2_rotor_speed(wind_speed, lim)
    if power(wind_speed, rpm, 0.0) <= lim.rated_power:
        return OperatingPoint(wind_speed, rpm, 0.0, 2)
    pitch = brentq(lambda p: power(wind_speed, lim.max_rpm, p) - lim.rated_power, 0.0, max_pitch, xtol=1e-4)
    return OperatingPoint(wind_speed, lim.max_rpm, float(pitch), 3)


def rated_wind_speed(power: Callable[[float, float, float], float], lim: ScheduleLimits, lo: float, hi: float) -> float:
    """Lowest wind speed [m/s] at which rated power is reached with pitch 0 and maximum rotor speed."""
    return float(brentq(lambda u: power(u, region2_rotor_speed(u, lim), 0.0) - lim.rated_power, lo, hi, xtol=1e-4))


def table_operating_point(
    wind_speed: float, table_wind: ArrayLike, table_rpm: ArrayLike, table_pitch: ArrayLike
) -> OperatingPoint | None:
    """Operating point interpolated linearly in a control look-up table.

    Parameters
    ----------
    wind_speed : float
        Mean wind speed [m/s].
    table_wind : array_like
        Wind speeds of the table rows [m/s], strictly increasing.
    table_rpm : array_like
        Rotor speed of each row [rpm].
    table_pitch : array_like
        Blade pitch of each row [deg].

    Returns
    -------
    OperatingPoint or None
        The interpolated point (region 2 where the pitch is 0, else 3); ``None`` where
        ``wind_speed`` lies outside the table's wind-speed range (no extrapolation).

    Raises
    ------
    ValueError
        If the rows differ in length or the wind speeds do not strictly increase.

    """
    u, rpm, pitch = (np.asarray(a, float) for a in (table_wind, table_rpm, table_pitch))
    if not u.shape == rpm.shape == pitch.shape or u.ndim != 1:
        raise ValueError("table_wind, table_rpm and table_pitch need the same length")
    if np.any(np.diff(u) <= 0.0):
        raise ValueError(f"table wind speeds must strictly increase, got {u.tolist()}")
    if not u[0] <= wind_speed <= u[-1]:
        return None
    p = float(np.interp(wind_speed, u, pitch))
    return OperatingPoint(float(wind_speed), float(np.interp(wind_speed, u, rpm)), p, 2 if p == 0.0 else 3)
