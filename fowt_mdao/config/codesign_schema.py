"""Schema of the spar and mooring co-design file (``cases/codesign.yaml``)."""

from typing import Literal

from pydantic import Field

from fowt_mdao.config.base import StrictModel
from fowt_mdao.config.optimization_schema import Bounds, Cost, DesignVariables, DriverSettings
from fowt_mdao.registry import MODEL_NAMES


class SourcedRate(StrictModel):
    """A cost rate with the reference it comes from."""

    value: float = Field(gt=0)
    """Rate, in the unit of its key."""
    source: str = Field(min_length=1, description="where the rate comes from")


class CodesignCost(StrictModel):
    """Material cost rates of the hull steel, the ballast and the chain."""

    hull_steel_usd_per_t: SourcedRate
    """Hull steel, fabricated."""
    ballast_usd_per_t: SourcedRate
    """Keel ballast."""
    chain: Cost = Field(description="chain cost rate [$/kg] calibrated on a reference line (Sec. 5)")
    chain_source: str = Field(min_length=1, description="where the chain calibration comes from")


class HullConstruction(StrictModel):
    """Shell and ballast of the hull: the spar mass model's inputs."""

    wall_thickness_m: float | list[float] = Field(
        description="hull wall thickness: one value, or one per hull station and the freeboard top"
    )
    steel_density_kg_m3: float = Field(gt=0)
    """Shell steel density (with outfitting)."""
    ballast_density_kg_m3: float = Field(gt=0)
    """Keel ballast density."""
    gm_min_m: float = Field(gt=0, description="smallest system metacentric height (a constraint)")


class HullVariables(StrictModel):
    """The hull's design variables: its draft and the radii at its stations (the BEM surrogate's)."""

    draft_m: Bounds
    """Draft."""
    radius_m: Bounds
    """Every station radius."""


class CodesignVariables(StrictModel):
    """Hull and line design variables."""

    hull: HullVariables
    """Draft and radii."""
    mooring: DesignVariables
    """The four line variables of Sec. 5."""


class FatigueLimit(StrictModel):
    """DFF x lifetime damage <= limit: 1, or the initial design's DFF x damage."""

    dff: float = Field(ge=1.0)
    """Design fatigue factor."""
    limit: float | Literal["initial"] = 1.0
    """Damage limit (1), or ``initial``: no worse than the initial design."""
    source: str = Field(min_length=1, description="where the DFF comes from")


class CodesignConstraints(StrictModel):
    """Limit states over the load cases; every one is met at <= 1 of its utilisation."""

    fatigue_tower_base: FatigueLimit
    """Tower-base fatigue."""
    fatigue_fairlead: FatigueLimit
    """Fairlead (chain) fatigue."""
    tension_safety_factor: float = Field(ge=1.0, description="gamma: max tension <= MBL / gamma")
    tension_safety_source: str = Field(min_length=1, description="where gamma comes from")
    max_offset_fraction_of_depth: float = Field(gt=0, le=1)
    """Largest offset over the water depth."""
    max_nacelle_acc_m_s2: float = Field(gt=0)
    """Largest nacelle fore-aft acceleration."""
    max_pitch_deg: float = Field(gt=0, lt=90)
    """Largest platform pitch."""
    line_length_m: Bounds | None = Field(None, description="range of the unstretched length")
    min_natural_period_s: float | None = Field(
        None, gt=0, description="heave and pitch natural periods at least this, above the wave band (unset: free)"
    )


class CodesignFile(StrictModel):
    """A co-design: design, load cases, hull construction, cost, variables, limit states, driver."""

    kind: Literal["codesign"]
    """Marks a co-design file for ``fowt-mdao optimize``."""
    name: str
    """Name of the co-design."""
    design: str = Field(description="initial design file, relative to this file")
    cases: str = Field(description="design-load-case file, relative to this file")
    case_ids: list[str] | None = Field(None, description="the cases to design for (default: all)")
    model: Literal[MODEL_NAMES] = "C2"
    """C1 or C2."""
    hull: HullConstruction
    """Shell and ballast."""
    cost: CodesignCost
    """Cost rates."""
    design_variables: CodesignVariables
    """Design variables and bounds."""
    constraints: CodesignConstraints
    """Limit states."""
    driver: DriverSettings = DriverSettings()
    """IPOPT settings."""
    restrict_to_surrogate_domain: bool = Field(True, description="narrow the line to the mooring surrogate's domain")
    statics_surge_bound_m: float = Field(60.0, gt=0, description="bound on the mean surge in the Broyden statics")
