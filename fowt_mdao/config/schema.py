"""Pydantic schemas of the design and cases files (units in the key names, SI throughout)."""

from typing import Literal

from pydantic import Field, model_validator

from fowt_mdao.config.base import PanelMesh, StrictModel
from fowt_mdao.registry import HYDRO_FALLBACKS, HYDRO_SOLVER_NAMES, MODEL_NAMES, MOORING_FALLBACKS, MOORING_LOADS_NAMES


class Environment(StrictModel):
    """Site and fluid constants."""

    water_depth_m: float = Field(gt=0)
    """Still-water depth at the site; the anchors lie on a flat seabed at minus this."""
    rho_water_kg_m3: float = Field(1025.0, gt=0)
    """Sea-water density."""
    gravity_m_s2: float = Field(9.80665, gt=0)
    """Gravitational acceleration."""


class Hull(StrictModel):
    """Wetted hull: radii at stations from the keel (-draft) to the still waterline (0)."""

    draft_m: float = Field(gt=0)
    """Depth of the keel below the still waterline."""
    radii_m: list[float] = Field(min_length=2)
    """Hull radius at each station, keel first; linear between stations."""
    stations_z_m: list[float] | None = None
    """Station heights from the keel (-draft) to the waterline (0); unset: equally spaced."""
    freeboard_m: float = Field(10.0, ge=0)
    """Height of the hull top (the tower base) above the waterline."""


class AdditionalDamping(StrictModel):
    """Additional linear damping (OC3: surge 1.0e5 N s/m, heave 1.3e5 N s/m)."""

    surge_N_s_m: float = Field(0.0, ge=0)
    """Additional linear surge damping."""
    heave_N_s_m: float = Field(0.0, ge=0)
    """Additional linear heave damping."""
    pitch_N_m_s_rad: float = Field(0.0, ge=0)
    """Additional linear pitch damping."""


class Platform(StrictModel):
    """Platform including ballast."""

    hull: Hull
    """Wetted hull geometry."""
    mass_kg: float = Field(gt=0)
    """Platform mass including ballast (tower and RNA excluded)."""
    cg_z_m: float
    """Height of the platform's centre of gravity (negative below the waterline)."""
    pitch_inertia_cg_kg_m2: float = Field(gt=0)
    """Platform pitch moment of inertia about its own centre of gravity."""
    drag_coefficient: float = Field(ge=0)
    """Transverse drag coefficient of the hull (Borgman linearisation, Sec. 3.2)."""
    additional_damping: AdditionalDamping = AdditionalDamping()
    """Additional linear damping per DOF."""


class RnaPart(StrictModel):
    """One mass of the rotor-nacelle assembly at its centre of gravity."""

    name: str
    """Label of the part."""
    mass_kg: float = Field(gt=0)
    """Mass of the part."""
    x_m: float = Field(description="CG downwind of the tower axis [m]")
    z_m: float = Field(description="CG height above the still waterline [m]")


class Rna(StrictModel):
    """Rotor-nacelle assembly: its parts' masses and CGs, or one point mass, with rotary inertia."""

    parts: list[RnaPart] | None = Field(None, min_length=1, description="masses and CGs; else mass_kg and cg_z_m")
    mass_kg: float | None = Field(None, gt=0)
    """RNA mass, without parts."""
    cg_x_m: float | None = Field(None, description="CG downwind of the tower axis [m] (without parts; default 0)")
    cg_z_m: float | None = None
    """RNA CG height above the waterline, without parts."""
    pitch_inertia_cg_kg_m2: float = Field(0.0, ge=0)
    """RNA pitch moment of inertia about its centre of gravity."""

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
    """Tower station heights above the waterline, base first."""
    outer_diameter_m: list[float] = Field(min_length=2)
    """Outer diameter at each station."""
    wall_thickness_m: list[float] = Field(min_length=2)
    """Wall thickness at each station."""
    material_density_kg_m3: float = Field(gt=0)
    """Effective steel density (including paint, bolts and flanges)."""


class Turbine(StrictModel):
    """Turbine above the platform."""

    hub_height_m: float = Field(gt=0)
    """Hub height above the waterline."""
    rna: Rna
    """Rotor-nacelle assembly masses."""
    tower: Tower
    """Tubular steel tower."""
    rotor_file: str = Field(description="rotor file, relative to the design file")
    aero_table: str = Field("aero_nrel5mw", description="shipped table name (fowt_mdao/data) or a .npz path")


class Chain(StrictModel):
    """Studless chain (Table 11): m = m2 d^2, EA = EA2 d^2 + EA3 d^3."""

    grade: str = "R3"
    """Chain grade (R3: the MBL and S-N curve of studless R3 chain)."""
    nominal_diameter_m: float = Field(gt=0)
    """Nominal chain diameter d."""
    mass_per_d2_kg_m3: float = Field(gt=0)
    """Mass per length over d^2 (Eq. 25)."""
    ea_per_d2_N_m2: float = Field(gt=0)
    """Axial stiffness coefficient of d^2 (Eq. 26)."""
    ea_per_d3_N_m3: float
    """Axial stiffness coefficient of d^3 (Eq. 26)."""
    volumetric_diameter_ratio: float = Field(gt=0)
    """Volume-equivalent (buoyancy and drag) diameter over the nominal diameter."""
    normal_drag_coefficient: float = Field(ge=0)
    """Transverse drag coefficient of the line (MoorDyn)."""
    axial_drag_coefficient: float = Field(ge=0)
    """Tangential drag coefficient of the line (MoorDyn)."""
    normal_added_mass_coefficient: float = Field(ge=0)
    """Transverse added-mass coefficient of the line (MoorDyn)."""
    axial_added_mass_coefficient: float = Field(ge=0)
    """Tangential added-mass coefficient of the line (MoorDyn)."""


class Mooring(StrictModel):
    """Catenary lines of one chain type; anchor headings measured from +x."""

    line_headings_deg: list[float] = Field(min_length=3)
    """Anchor heading of each line, from +x (the wind and wave direction) counter-clockwise."""
    fairlead_radius_m: float = Field(gt=0)
    """Horizontal distance of the fairleads from the spar axis."""
    fairlead_z_m: float
    """Fairlead height (negative below the waterline)."""
    anchor_radius_m: float = Field(gt=0)
    """Horizontal distance of the anchors from the spar axis."""
    anchor_z_m: float = Field(lt=0)
    """Anchor height (minus the water depth on a flat seabed)."""
    unstretched_length_m: float = Field(gt=0)
    """Unstretched length of each line."""
    chain: Chain
    """Chain of every line."""


class Hydro(PanelMesh):
    """Potential-flow settings: solver, BEM frequencies and mesh."""

    solver: Literal[HYDRO_SOLVER_NAMES] | None = Field(
        None, description="potential-flow solver; unset: the model's (C1 capytaine, C2 surrogate)"
    )
    surrogate_model: str = Field("bem_surrogate", description="shipped model name (fowt_mdao/data) or a .npz path")
    fallback: Literal[HYDRO_FALLBACKS] = "none"
    """Outside the BEM surrogate's domain: none (an error) or capytaine."""
    omega_rad_s: list[float] = Field(min_length=2)
    """BEM frequencies, increasing; coefficients are interpolated between them."""


class MooringLoads(StrictModel):
    """Time-domain fairlead loads of the most loaded line: quasi-static MoorPy, MoorDyn or the mooring surrogate."""

    method: Literal[MOORING_LOADS_NAMES] | None = Field(
        None, description="unset: the model's (C1 quasi-static, C2 surrogate); moordyn simulates the line"
    )
    surrogate_model: str = Field("mooring_surrogate", description="shipped model name (fowt_mdao/data) or a .npz path")
    fallback: Literal[MOORING_FALLBACKS] = "none"
    """Outside the mooring surrogate's domain: none (an error) or quasi-static."""


class Design(StrictModel):
    """A complete FOWT design file."""

    name: str
    """Name of the design."""
    model: Literal[MODEL_NAMES] = Field("C1", description="C1 physics-based, C2 surrogate-augmented (Sec. 4)")
    environment: Environment
    """Site and fluid constants."""
    platform: Platform
    """Floating platform."""
    turbine: Turbine
    """Turbine above the platform."""
    mooring: Mooring
    """Catenary mooring."""
    hydro: Hydro
    """Potential-flow settings."""
    mooring_loads: MooringLoads = MooringLoads()
    """Time-domain fairlead loads."""


class Analysis(StrictModel):
    """Settings shared by all cases of a cases file."""

    duration_s: float = Field(3600.0, gt=0)
    """Length of each time record (the aero table's record length for wind cases)."""
    time_step_s: float = Field(0.05, gt=0)
    """Time step of the records."""
    seed: int = Field(1, ge=0)
    """Seed of the random wave phases (a case may override it)."""
    omega_min_rad_s: float | None = Field(
        None,
        gt=0,
        description="lower end of the response band [rad/s]; unset: the record's fundamental 2 pi / duration_s",
    )
    omega_max_rad_s: float = Field(2.5, gt=0)
    """Upper end of the response band."""
    viscous_rtol: float = Field(1e-4, gt=0, lt=0.1)
    """Relative tolerance of the drag-linearisation iteration."""
    borgman_velocity: Literal["total", "wave"] = Field(
        "total",
        description="velocity std of the Borgman drag linearisation: of the total motion (waves and wind), "
        "or of the wave-driven motion alone as the paper's Eq. 6",
    )


class Case(StrictModel):
    """One environmental condition (waves from JONSWAP, wind as mean speed and TI)."""

    description: str = ""
    """Free text."""
    hs_m: float | None = Field(None, gt=0)
    """Significant wave height (JONSWAP); unset: no waves."""
    tp_s: float | None = Field(None, gt=0)
    """Peak period (JONSWAP)."""
    gamma: float | None = Field(None, ge=1)
    """JONSWAP peak-enhancement factor; unset: the DNV-RP-C205 rule from Hs and Tp."""
    wind_speed_m_s: float | None = Field(None, gt=0)
    """Mean wind speed at hub height; unset: no wind."""
    turbulence_intensity: float | None = Field(None, gt=0, lt=1)
    """Turbulence intensity (standard deviation over mean wind speed)."""
    seed: int | None = Field(None, ge=0)
    """Seed of this case's wave phases; unset: the analysis seed."""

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
    """Name of the cases file."""
    analysis: Analysis = Analysis()
    """Settings shared by all cases."""
    cases: dict[str, Case] = Field(min_length=1)
    """Cases by id."""
