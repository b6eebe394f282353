"""Schema of the mooring-surrogate dataset configuration (paper Sec. 4.2.1, Table 12)."""

from pydantic import Field, field_validator

from fowt_mdao.config.base import StrictModel


class Levels(StrictModel):
    """``count`` evenly spaced levels from min to max (inclusive)."""

    min: float
    max: float
    count: int = Field(ge=1)

    @field_validator("max")
    @classmethod
    def _ordered(cls, value: float, info) -> float:
        if "min" in info.data and value < info.data["min"]:
            raise ValueError(f"max {value:g} is below min {info.data['min']:g}")
        return value


class MooringDatasetConfig(StrictModel):
    """DOE of mooring and platform design variables and environments; targets from MoorDyn."""

    name: str
    seed: int = Field(ge=0)
    n_samples: int = Field(gt=0)
    shard_size: int = Field(10, gt=0)
    design: str = Field(description="base design file (hull, turbine, chain properties)")
    chain_diameter_m: Levels
    fairlead_radius_m: Levels
    fairlead_z_m: Levels
    anchor_radius_m: Levels
    anchor_z_m: Levels
    line_length_m: Levels
    platform_cg_z_m: Levels
    wind_speed_m_s: Levels
    turbulence_intensity: Levels
    hs_m: Levels
    tp_s: Levels
    record_s: float = Field(600.0, gt=0, description="length of the MoorDyn record taken from the 1 h C1 motion")
    ramp_s: float = Field(30.0, ge=0, description="the motion fluctuation is ramped in from the mean position")
    discard_s: float = Field(60.0, ge=0, description="start-up discarded from the stored record")
    sample_dt_s: float = Field(0.1, gt=0, description="stored sampling step")
    alpha_moor_range: tuple[float, float] = Field(
        (0.0, 1.0), description="line shapes simulated (0 chord, 1 span + height); others count as infeasible"
    )

    @field_validator("wind_speed_m_s")
    @classmethod
    def _wind(cls, value: Levels) -> Levels:
        if value.min < 0.0:
            raise ValueError(f"min {value.min:g} must be >= 0 (a level of 0 is a wave-only sea)")
        return value

    @field_validator("turbulence_intensity", "hs_m", "tp_s")
    @classmethod
    def _positive(cls, value: Levels) -> Levels:
        if value.min <= 0.0:
            raise ValueError(f"min {value.min:g} must be > 0")
        return value
