"""Pydantic schemas of the design and cases files (units in the key names, SI throughout)."""

from typing import Literal

from pydantic import Field, model_validator

from fowt_mdao.config.base import StrictModel


class Environment(StrictModel):
    """Site and fluid constants."""

    water_depth_m: float = Field(gt=0)
    rho_water_kg_m3: float = Field(1025.0, gt=0)
    gravity_m_s2: float = Field(9.80665, gt=0)


class Hull(StrictModel):
    """Wetted hull: radii at stations from the keel (-draft) to the still waterline (0)."""

    draft_m: float = Field(gt=0)
    radii_m: list[float] = Field(min_length=2)
    stations_z_m: list[float] | None = None
    freeboard_m: float = Field(10.0, ge=0)


class AdditionalDamping(StrictModel):
    """Additional linear damping (OC3: surge 1.0e5 N s/m, heave 1.3e5 N s/m)."""

    surge_N_s_m: float = Field(0.0, ge=0)
    heave_N_s_m: float = Field(0.0, ge=0)
    pitch_N_m_s_rad: float = Field(0.0, ge=0)


class Platform(StrictModel):
    """Platform including ballast."""

    hull: Hull
    mass_kg: float = Field(gt=0)
    cg_z_m: float
    pitch_inertia_cg_kg_m2: float = Field(gt=0)
    drag_coefficient: float = Field(ge=0)
    additional_damping: AdditionalDamping = AdditionalDamping()


class RnaPart(StrictModel):
    """One mass of the rotor-nacelle assembly at its centre of gravity."""

    name: str
    mass_kg: float = Field(gt=0)
    x_m: float = Field(description="CG downwind of the tower axis [m]")
    z_m: float = Field(description="CG height above the still waterline [m]")


class Rna(StrictModel):
    """Rotor-nacelle assembly: its parts' masses and CGs, or one point mass, with rotary inertia."""

    parts: list[RnaPart] | None = Field(None, min_length=1, description="masses and CGs; else mass_kg and cg_z_m")
    mass_kg: float | None = Field(None, gt=0)
    cg_x_m: float | None = Field(None, description="CG downwind of the tower axis [m] (without parts; default 0)")
    cg_z_m: float | None = None
    pitch_inertia_cg_kg_m2: float = Field(0.0, ge=0)

    @model_validator(mode="after")
    def _one_description(self) -> "Rna":
        lumped = (self.mass_kg, self.cg_x_m, self.cg_z_m)
        if self.parts is not None and any(v is not None for v in lumped):
            raise ValueError("give either parts or mass_kg/cg_x_m/cg_z_m, not both")
        if self.parts is None and (self.mass_kg is None or self.cg_z_m is None):
            raise ValueError("needs parts, or mass_kg and cg_z_m")
        return self

    @property
    def total_mass(self) -> float:
        """RNA mass [kg]."""
        return sum(p.mass_kg for p in self.parts) if self.parts else self.mass_kg

    @property
    def cg_x(self) -> float:
        """RNA CG downwind of the tower axis [m]."""
        if self.parts:
            return sum(p.mass_kg * p.x_m for p in self.parts) / self.total_mass
        return self.cg_x_m or 0.0

    @property
    def cg_z(self) -> float:
        """RNA CG height [m]."""
        if self.parts:
            return sum(p.mass_kg * p.z_m for p in self.parts) / self.total_mass
        return self.cg_z_m


class Tower(StrictModel):
    """Tapered tubular steel tower; diameter and thickness linear between stations."""

    stations_z_m: list[float] = Field(min_length=2)
    outer_diameter_m: list[float] = Field(min_length=2)
    wall_thickness_m: list[float] = Field(min_length=2)
    material_density_kg_m3: float = Field(gt=0)


class Turbine(StrictModel):
    """Turbine above the platform."""

    hub_height_m: float = Field(gt=0)
    rna: Rna
    tower: Tower
    rotor_file: str = Field(description="rotor file, relative to the design file")
    aero_table: str = Field("aero_nrel5mw", description="shipped table name (fowt_mdao/data) or a .npz path")


class Chain(StrictModel):
    """Studless chain (Table 11): m = m2 d^2, EA = EA2 d^2 + EA3 d^3."""

    grade: str = "R3"
    nominal_diameter_m: float = Field(gt=0)
    mass_per_d2_kg_m3: float = Field(gt=0)
    ea_per_d2_N_m2: float = Field(gt=0)
    ea_per_d3_N_m3: float
    volumetric_diameter_ratio: float = Field(gt=0)
    normal_drag_coefficient: float = Field(ge=0)
    axial_drag_coefficient: float = Field(ge=0)
    normal_added_mass_coefficient: float = Field(ge=0)
    axial_added_mass_coefficient: float = Field(ge=0)


class Mooring(StrictModel):
    """Catenary lines of one chain type; anchor headings measured from +x."""

    line_headings_deg: list[float] = Field(min_length=3)
    fairlead_radius_m: float = Field(gt=0)
    fairlead_z_m: float
    anchor_radius_m: float = Field(gt=0)
    anchor_z_m: float = Field(lt=0)
    unstretched_length_m: float = Field(gt=0)
    chain: Chain


class Hydro(StrictModel):
    """Potential-flow settings: solver, BEM frequencies and mesh."""

    solver: Literal["capytaine", "surrogate"] | None = Field(
        None, description="potential-flow solver; unset: the model's (C1 capytaine, C2 surrogate)"
    )
    surrogate_model: str = Field("bem_surrogate", description="shipped model name (fowt_mdao/data) or a .npz path")
    fallback: Literal["none", "capytaine"] = "none"
    omega_rad_s: list[float] = Field(min_length=2)
    max_panel_size_m: float = Field(2.5, gt=0)
    n_azimuth: int = Field(64, ge=8, le=512)


class MooringLoads(StrictModel):
    """Time-domain fairlead loads of the upwind line: quasi-static MoorPy or the mooring surrogate."""

    method: Literal["quasi-static", "surrogate"] | None = Field(
        None, description="unset: the model's (C1 quasi-static, C2 surrogate)"
    )
    surrogate_model: str = Field("mooring_surrogate", description="shipped model name (fowt_mdao/data) or a .npz path")
    fallback: Literal["none", "quasi-static"] = "none"


class Design(StrictModel):
    """A complete FOWT design file."""

    name: str
    model: Literal["C1", "C2"] = Field("C1", description="C1 physics-based, C2 surrogate-augmented (Sec. 4)")
    environment: Environment
    platform: Platform
    turbine: Turbine
    mooring: Mooring
    hydro: Hydro
    mooring_loads: MooringLoads = MooringLoads()


class Analysis(StrictModel):
    """Settings shared by all cases of a cases file."""

    duration_s: float = Field(3600.0, gt=0)
    time_step_s: float = Field(0.05, gt=0)
    seed: int = Field(1, ge=0)
    omega_min_rad_s: float | None = Field(
        None,
        gt=0,
        description="lower end of the response band [rad/s]; unset: the record's fundamental 2 pi / duration_s",
    )
    omega_max_rad_s: float = Field(2.5, gt=0)
    viscous_rtol: float = Field(1e-4, gt=0, lt=0.1)
    borgman_velocity: Literal["total", "wave"] = Field(
        "total",
        description="velocity std of the Borgman drag linearisation: of the total motion (waves and wind), "
        "or of the wave-driven motion alone as the paper's Eq. 6",
    )


class Case(StrictModel):
    """One environmental condition (waves from JONSWAP, wind as mean speed and TI)."""

    description: str = ""
    hs_m: float | None = Field(None, gt=0)
    tp_s: float | None = Field(None, gt=0)
    gamma: float | None = Field(None, ge=1)
    wind_speed_m_s: float | None = Field(None, gt=0)
    turbulence_intensity: float | None = Field(None, gt=0, lt=1)
    seed: int | None = Field(None, ge=0)

    @property
    def has_waves(self) -> bool:
        """True when the case has a sea state."""
        return self.hs_m is not None

    @property
    def has_wind(self) -> bool:
        """True when the case has wind."""
        return self.wind_speed_m_s is not None


class CasesFile(StrictModel):
    """A cases file: analysis settings and named cases."""

    name: str
    analysis: Analysis = Analysis()
    cases: dict[str, Case] = Field(min_length=1)
