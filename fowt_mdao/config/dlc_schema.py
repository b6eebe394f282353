"""Schema of a design-load-case file: fatigue and ultimate conditions, wave rose, fatigue settings."""

from typing import Literal

from pydantic import Field

from fowt_mdao.config.base import StrictModel
from fowt_mdao.config.schema import Analysis, Case


class SNCurveParameters(StrictModel):
    """Single-slope S-N curve log N = log a - m log(stress range in MPa)."""

    m: float = Field(gt=0)
    """Inverse slope of the S-N curve."""
    a: float = Field(gt=0)
    """Intercept: cycles to failure at a stress range of 1 MPa."""


class FatigueSettings(StrictModel):
    """Fatigue assessment settings (paper Sec. 3.4)."""

    design_life_years: float = Field(25.0, gt=0)
    """Design life."""
    hours_per_year: float = Field(8766.0, gt=0)
    """Hours in a year."""
    half_cycles: Literal["half", "full", "discard"] = "half"
    """Rainflow residue: half cycles, full cycles or discarded."""
    sn_curves: dict[str, SNCurveParameters] = Field(min_length=1)
    """S-N curves by name."""
    tower_base_curve: str = "dnv_c1_air"
    """S-N curve of the tower-base hotspot (a key of sn_curves)."""
    fairlead_curve: str = "dnv_studless_chain"
    """S-N curve of the fairlead chain (a key of sn_curves)."""
    tower_base_scf: float = Field(1.22, gt=0)
    """Stress concentration factor of the tower-base hotspot."""
    chain_corrosion_mm_per_year: float = Field(0.1, ge=0)
    """Chain diameter lost to corrosion per year (fatigue on the end-of-life diameter)."""
    del_reference_cycles_per_hour: float = Field(3600.0, gt=0)
    """Reference cycle rate of the damage-equivalent loads."""


class WaveRose(StrictModel):
    """Probability of each mean wave direction (for R_mu, Eq. 1)."""

    directions_deg: list[float] = Field(min_length=1)
    """Mean wave directions relative to the analysed heading."""
    probabilities: list[float] = Field(min_length=1)
    """Probability of each direction (sum 1)."""


class DlcCase(Case):
    """A design load case: a fatigue condition with its probability, or the ultimate condition."""

    kind: Literal["fatigue", "ultimate"]
    """fatigue (with a probability) or ultimate."""
    probability: float | None = Field(None, ge=0, le=1)
    """Probability of occurrence of a fatigue condition."""


class DesignLoadCases(StrictModel):
    """A design-load-case file."""

    name: str
    """Name of the load-case file."""
    analysis: Analysis = Analysis()
    """Settings shared by all conditions."""
    fatigue: FatigueSettings
    """Fatigue assessment settings."""
    wave_rose: WaveRose
    """Wave directions and their probabilities (R_mu, Eq. 1)."""
    cases: dict[str, DlcCase] = Field(min_length=1)
    """Conditions by id."""
