"""Schema of the rotor file (blade, airfoil polars, control limits, operating-point table)."""

from typing import Literal

from pydantic import Field

from fowt_mdao.config.base import StrictModel


class Control(StrictModel):
    """Operating envelope and the limits of the steady schedule (no dynamic controller)."""

    cut_in_m_s: float = Field(gt=0)
    """Cut-in wind speed."""
    rated_m_s: float = Field(gt=0)
    """Rated wind speed."""
    cut_out_m_s: float = Field(gt=0)
    """Cut-out wind speed."""
    rated_electrical_power_W: float = Field(gt=0)
    """Rated electrical power."""
    generator_efficiency: float = Field(gt=0, le=1)
    """Generator efficiency (electrical over shaft power)."""
    min_rotor_speed_rpm: float = Field(gt=0)
    """Lowest rotor speed of the schedule."""
    max_rotor_speed_rpm: float = Field(gt=0)
    """Highest rotor speed of the schedule."""
    design_tip_speed_ratio: float = Field(gt=0)
    """Tip-speed ratio tracked below rated (solved schedule)."""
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
    """Blade stations: radius from the rotor centre, chord, twist."""
    airfoil_zones: list[tuple[float, str]] = Field(min_length=1)
    """Airfoil zones: start as a fraction of the blade from hub to tip, airfoil name."""


class Airfoil(StrictModel):
    """One airfoil: relative thickness and polar rows [alpha (deg), cl, cd, cm]."""

    relative_thickness: float = Field(gt=0)
    """Thickness over chord."""
    polar: list[tuple[float, float, float, float]] = Field(min_length=10)
    """Polar rows: angle of attack, lift, drag and moment coefficients."""


class OperatingPoints(StrictModel):
    """The reference operating-point table (wind speed, blade pitch, rotor speed)."""

    wind_speed_m_s: list[float] = Field(min_length=2)
    """Wind speeds of the table, increasing."""
    pitch_deg: list[float] = Field(min_length=2)
    """Blade pitch at each wind speed."""
    rotor_speed_rpm: list[float] = Field(min_length=2)
    """Rotor speed at each wind speed."""


class Rotor(StrictModel):
    """A rotor file."""

    name: str
    """Name of the rotor."""
    n_blades: int = Field(ge=1)
    """Number of blades."""
    hub_radius_m: float = Field(gt=0)
    """Hub radius."""
    tip_radius_m: float = Field(gt=0)
    """Rotor (tip) radius."""
    precone_deg: float
    """Precone angle, CCBlade's sign (positive for an upwind rotor coned away from the tower)."""
    shaft_tilt_deg: float
    """Shaft tilt, CCBlade's sign (positive: rotor tilted up)."""
    overhang_m: float
    """Hub distance upwind of the tower axis."""
    air_density_kg_m3: float = Field(gt=0)
    """Air density."""
    air_viscosity_kg_m_s: float = Field(gt=0)
    """Dynamic viscosity of air."""
    shear_exponent: float = Field(ge=0)
    """Power-law wind shear exponent."""
    control: Control
    """Operating envelope and schedule limits."""
    blade: Blade
    """Blade geometry and airfoil zones."""
    airfoils: dict[str, Airfoil]
    """Airfoil polars by name."""
    operating_points: OperatingPoints
    """Reference operating-point table."""
