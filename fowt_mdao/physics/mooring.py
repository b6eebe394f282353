"""Catenary mooring layout, studless-chain properties (Table 11, Eqs 25-26) and fairlead kinematics."""

import math
from dataclasses import dataclass

import numpy as np

from fowt_mdao.physics.errors import MooringGeometryError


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


def line_spans(layout: MooringLayout) -> tuple[float, float]:
    """Horizontal and vertical fairlead-to-anchor spans [m] of a line at rest."""
    return layout.anchor_radius - layout.fairlead_radius, layout.fairlead_z - layout.anchor_z


def check_line_reach(length: float, span_h: float, span_v: float) -> None:
    """Raise unless the line can hang as a catenary: chord < length < span_h + span_v [m].

    Raises
    ------
    MooringGeometryError
        A shorter line cannot reach its anchor; a longer one lies slack with no catenary restoring.

    """
    chord = math.hypot(span_h, span_v)
    if not length > chord:
        raise MooringGeometryError(
            f"line length {length:.2f} m must exceed the fairlead-anchor distance {chord:.2f} m "
            "(a shorter line cannot reach its anchor)"
        )
    if not length < span_h + span_v:
        raise MooringGeometryError(
            f"line length {length:.2f} m must be below {span_h + span_v:.2f} m (horizontal + vertical span); "
            "a longer line hangs slack with no catenary restoring"
        )


def fairlead_positions(
    layout: MooringLayout, surge: np.ndarray, heave: np.ndarray, pitch: np.ndarray, line: int | None = None
) -> np.ndarray:
    """Global fairlead positions (x, y, z) [m] of a line (default: upwind), shape (n, 3); rigid in-plane motion."""
    psi = layout.headings[layout.upwind_line if line is None else line]
    x0, y0, z0 = layout.fairlead_radius * math.cos(psi), layout.fairlead_radius * math.sin(psi), layout.fairlead_z
    pitch = np.asarray(pitch, float)
    cp, sp = np.cos(pitch), np.sin(pitch)
    x = np.asarray(surge, float) + x0 * cp + z0 * sp
    z = np.asarray(heave, float) - x0 * sp + z0 * cp
    return np.stack([x, np.full_like(x, y0), z], axis=-1)


def upwind_fairlead_motion(
    layout: MooringLayout, surge: np.ndarray, heave: np.ndarray, pitch: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Surrogate inputs x_F(t), z_F(t) [m] of the upwind fairlead (Table 13).

    x_F is the horizontal displacement away from the line's anchor in its vertical plane (0 at
    rest, > 0 stretches the line); z_F is the fairlead's height.
    """
    pos = fairlead_positions(layout, surge, heave, pitch)
    psi = layout.headings[layout.upwind_line]
    x_f = layout.fairlead_radius - (pos[:, 0] * np.cos(psi) + pos[:, 1] * np.sin(psi))
    return x_f, pos[:, 2]
