"""Mooring-line design parametrisation and material cost for the optimisation of Sec. 5.

The line-shape parameter alpha_moor in [0, 1] maps to an unstretched length between the shortest
and the longest length the fairlead and anchor positions allow (span R = anchor radius - fairlead
radius, height h = fairlead z - anchor z, both at zero offset):

* alpha = 0: the straight chord, L = sqrt(R^2 + h^2) (a taut line; only chain stretch gives sag);
* alpha = 1: L = R + h, the line hangs vertically and lies on the seabed (zero horizontal tension).

L = L_min + alpha (L_max - L_min). Both ends are degenerate (infinite or zero stiffness); designs
near them fail the catenary checks, which the optimiser treats as failed evaluations.
"""

import numpy as np


def line_length_limits(span: float, height: float) -> tuple[float, float]:
    """Shortest (chord) and longest (R + h) unstretched length [m] for a span and height [m]."""
    if span <= 0 or height <= 0:
        raise ValueError(f"span {span} m and height {height} m must be positive")
    return float(np.hypot(span, height)), float(span + height)


def line_length(alpha: float, span: float, height: float) -> float:
    """Unstretched length [m] of the line-shape parameter ``alpha``."""
    lo, hi = line_length_limits(span, height)
    return lo + alpha * (hi - lo)


def line_length_gradient(alpha: float, span: float, height: float) -> tuple[float, float, float]:
    """dL/dalpha, dL/dspan, dL/dheight."""
    chord = np.hypot(span, height)
    return (
        float(span + height - chord),
        float((1.0 - alpha) * span / chord + alpha),
        float((1.0 - alpha) * height / chord + alpha),
    )


def shape_parameter(length: float, span: float, height: float) -> float:
    """alpha_moor of an unstretched length (the inverse of :func:`line_length`)."""
    lo, hi = line_length_limits(span, height)
    return (length - lo) / (hi - lo)


def chain_mass(diameter: float, length: float, mass_per_d2: float) -> float:
    """Chain mass [kg] of one line: m2 d^2 L (Eq. 25)."""
    return mass_per_d2 * diameter**2 * length


def cost_rate(reference_cost: float, diameter: float, length: float, mass_per_d2: float) -> float:
    """Cost per kg of chain [$/kg] that gives a reference line its reference cost."""
    return reference_cost / chain_mass(diameter, length, mass_per_d2)


#: DNV-OS-E302 grade factors c of studless offshore chain: MBL [kN] = c d^2 (44 - 0.08 d), d in mm
MBL_GRADE_FACTORS = {"R3": 0.0223, "R3S": 0.0249, "R4": 0.0274, "R4S": 0.0304, "R5": 0.0320}


def minimum_breaking_load(diameter: float, grade: str = "R3") -> tuple[float, float]:
    """Minimum breaking load [N] of studless chain of nominal ``diameter`` [m] and its slope [N/m].

    DNV-OS-E302's formula, MBL = c d^2 (44 - 0.08 d) kN with d in mm (c from
    :data:`MBL_GRADE_FACTORS`); 70 mm R3 chain breaks at 4,196 kN.
    """
    if grade not in MBL_GRADE_FACTORS:
        raise ValueError(f"chain grade {grade!r}: one of {', '.join(MBL_GRADE_FACTORS)}")
    c, d = MBL_GRADE_FACTORS[grade], diameter * 1e3
    return c * d**2 * (44.0 - 0.08 * d) * 1e3, c * (88.0 * d - 0.24 * d**2) * 1e6
