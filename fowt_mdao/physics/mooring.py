"""Catenary mooring layout, studless-chain properties (Table 11, Eqs 25-26) and fairlead kinematics."""

import math
from dataclasses import dataclass

import numpy as np

from fowt_mdao.physics.physics_errors import MooringGeometryError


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

    Wind and waves travel towards +x. The loads of a case are taken on its most loaded line
    (:func:`most_loaded_line`, from the mean fairlead tensions); :attr:`upwind_line` is only the
    geometric default where no mean tensions are known. With OC3's headings (0, 120, 240 deg)
    lines 2 and 3 pull upwind at +-60 deg to the wind and share the largest tension.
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
        """Zero-based index of the line anchored farthest upwind (heading closest to 180 deg; first on ties)."""
        return int(np.argmin(np.round(np.cos(self.headings) + 1.0, 9)))


def most_loaded_line(tensions: np.ndarray, headings_deg: tuple[float, ...], rtol: float = 1e-3) -> int:
    """Zero-based index of the line with the largest fairlead tension.

    Lines within ``rtol`` of the largest tension count as equally loaded: 0.1 % (about 1 kN on the
    reference system) is the scale of the quasi-static catenary's own error (its mean tension differs
    from MoorDyn's by 0.9 kN), so smaller differences rank nothing. Of the equally loaded lines, the
    one anchored farthest upwind (anchor heading closest to 180 deg, wind and waves towards +x) is
    returned, the first on ties. With OC3's headings (0, 120, 240 deg) that is line 2 in still water
    and under any mean thrust.
    """
    t = np.asarray(tensions, float)
    if t.size == 0 or t.size != len(headings_deg) or not np.all(np.isfinite(t)):
        raise ValueError(f"need one finite fairlead tension per line ({len(headings_deg)}), got {t}")
    loaded = np.flatnonzero(t >= t.max() * (1.0 - rtol))
    upwind = np.round(np.cos(np.deg2rad(np.asarray(headings_deg, float)[loaded])), 9)
    return int(loaded[np.argmin(upwind)])


def taut_surge_limits(layout: MooringLayout, max_strain: float) -> tuple[float, float]:
    """Mean-surge range [m] within which no line is straight from anchor to fairlead at ``max_strain``.

    A line stretched by ``max_strain`` reaches its anchor in a straight chord; with the platform
    surged by s its fairlead-anchor horizontal span is hypot((R - r) cos(psi) - s, (R - r) sin(psi)).
    Lines pulling against positive surge (cos psi < 0) bound it from above, the others from below.
    """
    h = layout.fairlead_z - layout.anchor_z
    stretched = (1.0 + max_strain) * layout.unstretched_length
    reach = math.sqrt(max(stretched**2 - h**2, 0.0))
    base = layout.anchor_radius - layout.fairlead_radius
    lower, upper = -math.inf, math.inf
    for psi in layout.headings:
        across = base * math.sin(psi)
        along = math.sqrt(max(reach**2 - across**2, 0.0))
        upper = min(upper, base * math.cos(psi) + along)
        lower = max(lower, base * math.cos(psi) - along)
    return lower, upper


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
    x, y, z = _fairlead_xyz(layout, surge, heave, pitch, layout.upwind_line if line is None else line)
    return np.stack([x, np.full_like(x, y), z], axis=-1)


def _fairlead_xyz(layout: MooringLayout, surge, heave, pitch, line: int) -> tuple[np.ndarray, float, np.ndarray]:
    """Fairlead x(t), y (constant: in-plane motion) and z(t) [m] of ``line``."""
    psi = layout.headings[line]
    x0, y0, z0 = layout.fairlead_radius * math.cos(psi), layout.fairlead_radius * math.sin(psi), layout.fairlead_z
    pitch = np.asarray(pitch, float)
    cp, sp = np.cos(pitch), np.sin(pitch)
    x = np.asarray(surge, float) + x0 * cp + z0 * sp
    z = np.asarray(heave, float) - x0 * sp + z0 * cp
    return x, y0, z


def fairlead_span_height(
    layout: MooringLayout, surge: np.ndarray, heave: np.ndarray, pitch: np.ndarray, line: int | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Horizontal fairlead-anchor span and fairlead height [m] of a line, exactly, for 3-DOF motions.

    Parameters
    ----------
    layout : MooringLayout
        Mooring geometry (the fairleads move rigidly with the platform).
    surge, heave : np.ndarray
        Platform translations at the origin [m].
    pitch : np.ndarray
        Platform pitch [rad], positive moving points above the origin towards +x.
    line : int, optional
        Zero-based line index; the layout's upwind line by default.

    Returns
    -------
    span, z : np.ndarray
        Horizontal distance from the fairlead to its anchor and fairlead z (up) [m]: the fairlead's
        position in the line's own vertical plane, which is all a catenary on a flat seabed feels.

    """
    k = layout.upwind_line if line is None else line
    x, y, z = _fairlead_xyz(layout, surge, heave, pitch, k)
    psi = layout.headings[k]
    anchor_x, anchor_y = layout.anchor_radius * math.cos(psi), layout.anchor_radius * math.sin(psi)
    return np.hypot(anchor_x - x, anchor_y - y), z


def line_fairlead_motion(
    layout: MooringLayout, surge: np.ndarray, heave: np.ndarray, pitch: np.ndarray, line: int | None = None
) -> tuple[np.ndarray, np.ndarray]:
    """Surrogate inputs x_F(t), z_F(t) [m] of a line's fairlead (Table 13), in the line's vertical plane.

    x_F is the change of the horizontal fairlead-anchor span from rest (> 0 stretches the line),
    z_F the fairlead's height (:func:`fairlead_span_height`).
    """
    span, z = fairlead_span_height(layout, surge, heave, pitch, line)
    return span_stretch(layout, span), z


def span_stretch(layout: MooringLayout, span: np.ndarray) -> np.ndarray:
    """x_F [m] of :func:`line_fairlead_motion` from the fairlead-anchor span [m]: its change from rest."""
    return span - (layout.anchor_radius - layout.fairlead_radius)
