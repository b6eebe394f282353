"""Schema of the rotor file (blade, airfoil polars, control limits, operating-point table)."""

from typing import Literal

from pydantic import Field

from fowt_mdao.config.base import StrictModel


class Control(StrictModel):
    """Operating envelope and the limits of the steady schedule (no dynamic controller)."""

    cut_in_m_s: float = Field(gt=0)
    rated_m_s: float = Field(gt=0)
    cut_out_m_s: float = Field(gt=0)
    rated_electrical_power_W: float = Field(gt=0)
    generator_efficiency: float = Field(gt=0, le=1)
    min_rotor_speed_rpm: float = Field(gt=0)
    max_rotor_speed_rpm: float = Field(gt=0)
    design_tip_speed_ratio: float = Field(gt=0)
    operating_point: Literal["table", "solved"] = Field(
        "table",
        description="rotor speed and pitch per wind speed: table = interpolated in operating_points "
        "(the solved schedule outside its wind-speed range); solved = the CCBlade schedule "
        "(TSR tracking, then the pitch for rated mechanical power)",
    )

    @property
    def rated_mechanical_power(self) -> float:
        """Aerodynamic (shaft) power at rated [W]: electrical power / generator efficiency."""
        return self.rated_electrical_power_W / self.generator_efficiency


class Blade(StrictModel):
    """Blade stations [r (m), chord (m), twist (deg)] and airfoil zones [start fraction, name]."""

    stations_r_chord_twist: list[tuple[float, float, float]] = Field(min_length=3)
    airfoil_zones: list[tuple[float, str]] = Field(min_length=1)


class Airfoil(StrictModel):
    """One airfoil: relative thickness and polar rows [alpha (deg), cl, cd, cm]."""

    relative_thickness: float = Field(gt=0)
    polar: list[tuple[float, float, float, float]] = Field(min_length=10)


class OperatingPoints(StrictModel):
    """The reference operating-point table (wind speed, blade pitch, rotor speed)."""

    wind_speed_m_s: list[float] = Field(min_length=2)
    pitch_deg: list[float] = Field(min_length=2)
    rotor_speed_rpm: list[float] = Field(min_length=2)


class Rotor(StrictModel):
    """A rotor file."""

    name: str
    n_blades: int = Field(ge=1)
    hub_radius_m: float = Field(gt=0)
    tip_radius_m: float = Field(gt=0)
    precone_deg: float
    shaft_tilt_deg: float
    overhang_m: float
    air_density_kg_m3: float = Field(gt=0)
    air_viscosity_kg_m_s: float = Field(gt=0)
    shear_exponent: float = Field(ge=0)
    control: Control
    blade: Blade
    airfoils: dict[str, Airfoil]
    operating_points: OperatingPoints
