"""Schema of a design-load-case file: fatigue and ultimate conditions, wave rose, fatigue settings."""

from typing import Literal

from pydantic import Field

from fowt_mdao.config.base import StrictModel
from fowt_mdao.config.schema import Analysis, Case


class SNCurveParameters(StrictModel):
    """Single-slope S-N curve log N = log a - m log(stress range in MPa)."""

    m: float = Field(gt=0)
    a: float = Field(gt=0)


class FatigueSettings(StrictModel):
    """Fatigue assessment settings (paper Sec. 3.4)."""

    design_life_years: float = Field(25.0, gt=0)
    hours_per_year: float = Field(8766.0, gt=0)
    half_cycles: Literal["half", "full", "discard"] = "half"
    sn_curves: dict[str, SNCurveParameters] = Field(min_length=1)
    tower_base_curve: str = "dnv_c1_air"
    fairlead_curve: str = "dnv_studless_chain"
    tower_base_scf: float = Field(1.22, gt=0)
    chain_corrosion_mm_per_year: float = Field(0.1, ge=0)
    del_reference_cycles_per_hour: float = Field(3600.0, gt=0)


class WaveRose(StrictModel):
    """Probability of each mean wave direction (for R_mu, Eq. 1)."""

    directions_deg: list[float] = Field(min_length=1)
    probabilities: list[float] = Field(min_length=1)


class DlcCase(Case):
    """A design load case: a fatigue condition with its probability, or the ultimate condition."""

    kind: Literal["fatigue", "ultimate"]
    probability: float | None = Field(None, ge=0, le=1)


class DesignLoadCases(StrictModel):
    """A design-load-case file."""

    name: str
    analysis: Analysis = Analysis()
    fatigue: FatigueSettings
    wave_rose: WaveRose
    cases: dict[str, DlcCase] = Field(min_length=1)
