"""Nominal and hotspot stresses for fatigue: tower base (Eqs 21-24) and fairlead chain (Eqs 19-20).

Complex-step safe (no casts to float).
"""

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class TubeSection:
    """Thin-walled circular section: outer diameter [m] and wall thickness [m]."""

    diameter: float
    thickness: float

    @property
    def area(self) -> float:
        """Cross-section area [m^2]."""
        inner = self.diameter - 2.0 * self.thickness
        return np.pi / 4.0 * (self.diameter**2 - inner**2)

    @property
    def second_moment(self) -> float:
        """Second moment of area about a diameter [m^4]."""
        inner = self.diameter - 2.0 * self.thickness
        return np.pi / 64.0 * (self.diameter**4 - inner**4)


def tower_base_stress(
    my: np.ndarray, section: TubeSection, mass_above: float, mean_pitch: float, g: float, scf: float
) -> np.ndarray:
    """Hotspot stress at the tower base [Pa] on the extreme fibre that the fore-aft moment puts in tension.

    sigma = SCF (r My / I - M g cos(mean pitch) / A): bending (Eq. 22) minus the axial compression of
    the weight above (Eq. 23) as Eq. (21), times the stress concentration factor (Eq. 24).
    """
    bending = 0.5 * section.diameter * np.asarray(my) / section.second_moment
    compression = mass_above * g * np.cos(mean_pitch) / section.area
    return scf * (bending - compression)


def corroded_chain_diameter(nominal_diameter: float, corrosion_rate: float, years: float) -> float:
    """Eq. (19): d_corr = d - rate * years [m]."""
    d = nominal_diameter - corrosion_rate * years
    if d <= 0:
        raise ValueError(
            f"corrosion allowance {corrosion_rate * years} m consumes the chain diameter {nominal_diameter} m"
        )
    return d


def chain_stress(tension: np.ndarray, corroded_diameter: float) -> np.ndarray:
    """Eq. (20): tension-tension nominal stress on the two link legs, T / (2 pi d_corr^2 / 4) [Pa]."""
    return np.asarray(tension) / (2.0 * np.pi * corroded_diameter**2 / 4.0)
