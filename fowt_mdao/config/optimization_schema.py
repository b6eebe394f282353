"""Schema of the mooring-cost optimisation file (paper Sec. 5, ``cases/mooring_optimization.yaml``)."""

from typing import Literal

from pydantic import Field

from fowt_mdao.config.base import StrictModel
from fowt_mdao.registry import MODEL_NAMES


class Bounds(StrictModel):
    """Lower and upper bound of a design variable."""

    lower: float
    """Lower bound, in the variable's unit."""
    upper: float
    """Upper bound, in the variable's unit."""


class DesignVariables(StrictModel):
    """The four design variables of Sec. 5 with bounds from Table 12."""

    alpha_moor: Bounds = Field(description="line-shape parameter (0 chord length, 1 span + height)")
    chain_diameter_m: Bounds
    """Nominal chain diameter."""
    anchor_radius_m: Bounds
    """Anchor radius."""
    fairlead_depth_ratio: Bounds = Field(description="fairlead depth below the waterline over the draft, -z_F / T")


class Cost(StrictModel):
    """Chain cost rate calibrated so that a reference line costs a reference price."""

    reference_cost_usd: float = Field(gt=0)
    """Price of the reference line."""
    reference_diameter_m: float = Field(gt=0)
    """Nominal diameter of the reference line."""
    reference_length_m: float = Field(gt=0)
    """Length of the reference line."""


class Constraints(StrictModel):
    """Limits at the rated case; unset: the initial design's value (the paper's choice)."""

    max_offset_m: float | None = Field(None, gt=0, description="mean + standard deviation of surge")
    tension_std_kN: float | None = Field(None, gt=0, description="standard deviation of the upwind-line tension")
    line_length_m: Bounds | None = Field(
        None, description="range of the unstretched length (e.g. Table 12's, the mooring surrogate's domain)"
    )


class DriverSettings(StrictModel):
    """IPOPT settings shared by the pyOptSparse and the cyipopt drivers; finite-difference totals."""

    optimizer: Literal["IPOPT"] = "IPOPT"
    """Optimiser (IPOPT)."""
    backend: Literal["auto", "pyoptsparse", "cyipopt"] = "auto"
    """pyOptSparse when importable (auto), else cyipopt; or either explicitly."""
    tol: float = Field(1e-4, gt=0)
    """IPOPT convergence tolerance."""
    acceptable_tol: float = Field(1e-3, gt=0)
    """IPOPT acceptable tolerance."""
    acceptable_iter: int = Field(15, ge=0, description="IPOPT: consecutive acceptable iterations to stop")
    acceptable_obj_change_tol: float = Field(
        1e20, gt=0, description="IPOPT: relative objective change below which an iterate is acceptable"
    )
    max_iter: int = Field(40, ge=1)
    """IPOPT iteration limit."""
    print_level: int = Field(0, ge=0, le=12)
    """IPOPT output level."""
    fd_step: float = Field(
        1e-2, gt=0, lt=1, description="relative finite-difference step (for mooring loads without partials)"
    )
    fd_form: Literal["forward", "central", "backward"] = "forward"
    """Finite-difference form of the total derivatives."""


class OptimizationFile(StrictModel):
    """A mooring-cost optimisation: design, rated case, variables, constraints, driver."""

    name: str
    """Name of the optimisation."""
    design: str = Field(description="design file, relative to this file")
    cases: str = Field(description="cases file holding the rated case, relative to this file")
    case: str = Field(description="id of the rated case in the cases file")
    model: Literal[MODEL_NAMES] = "C2"
    """C1 or C2."""
    cost: Cost
    """Chain cost calibration."""
    design_variables: DesignVariables
    """Design variables and bounds."""
    constraints: Constraints = Constraints()
    """Constraint limits."""
    driver: DriverSettings = DriverSettings()
    """IPOPT settings."""
    restrict_to_surrogate_domain: bool = Field(
        True,
        description="narrow alpha_moor and the line length to the mooring surrogate's trained domain (both models)",
    )
    statics_surge_bound_m: float = Field(
        60.0, gt=0, description="bound on the mean surge in the Broyden statics (the line changes during the run)"
    )
