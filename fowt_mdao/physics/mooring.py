"""Catenary mooring layout and studless-chain properties (Table 11, Eqs 25-26)."""

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class ChainProperties:
    """Chain coefficients per nominal diameter (Table 11)."""

    mass_per_d2: float  # kg/m/m^2
    ea_per_d2: float  # N/m^2
    ea_per_d3: float  # N/m^3
    volumetric_diameter_ratio: float  # volume-equivalent / nominal diameter

    def mass_per_length(self, d: float) -> float:
        """Linear mass density m = m2 d^2 [kg/m] (Eq. 25)."""
        return self.mass_per_d2 * d**2

    def axial_stiffness(self, d: float) -> float:
        """Extensional stiffness EA = EA2 d^2 + EA3 d^3 [N] (Eq. 26)."""
        return self.ea_per_d2 * d**2 + self.ea_per_d3 * d**3

    def volumetric_diameter(self, d: float) -> float:
        """Volume-equivalent diameter for buoyancy and drag [m]."""
        return self.volumetric_diameter_ratio * d


@dataclass(frozen=True)
class MooringLayout:
    """Catenary system of identical lines at given anchor headings (0 deg = anchor on +x).

    Wind and waves travel towards +x, so the upwind (most loaded) line is the one whose
    anchor lies closest to the -x axis; with OC3's headings (0, 120, 240 deg) that is line 2.
    """

    headings_deg: tuple[float, ...]
    fairlead_radius: float
    fairlead_z: float
    anchor_radius: float
    anchor_z: float
    unstretched_length: float
    nominal_diameter: float
    chain: ChainProperties

    @property
    def headings(self) -> np.ndarray:
        """Anchor headings [rad]."""
        return np.deg2rad(np.asarray(self.headings_deg, float))

    @property
    def upwind_line(self) -> int:
        """Zero-based index of the upwind line (anchor heading closest to 180 deg; first on ties)."""
        return int(np.argmin(np.round(np.cos(self.headings) + 1.0, 9)))
