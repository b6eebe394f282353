"""C1Group and C2Group: design-level hydrostatics and BEM, then one CaseGroup per load case."""

import numpy as np
import openmdao.api as om

from fowt_mdao.components.bem import bem_variables
from fowt_mdao.components.fatigue import LOCATIONS, SPECTRAL, LifetimeFatigue
from fowt_mdao.components.hydrostatics import SparHydrostatics
from fowt_mdao.components.mooring_statics import MOORING_GEOMETRY
from fowt_mdao.components.natural_frequencies import NaturalFrequencies
from fowt_mdao.groups.case import CaseGroup
from fowt_mdao.groups.statics import StaticsGroup
from fowt_mdao.options import chain_properties, mooring_layout
from fowt_mdao.physics.mooring import taut_surge_limits
from fowt_mdao.physics.time_series import fft_grid
from fowt_mdao.registry import disciplines, hydro_component

DYNAMICS_DESIGN_INPUTS = [
    "hull_stations_z",
    "hull_radii",
    "m11",
    "m15",
    "m33",
    "m55",
    "c33",
    "c55_total",
    "additional_damping_surge",
    "additional_damping_heave",
    "additional_damping_pitch",
]
TOWER_DESIGN_INPUTS = [
    "tower_stations_z",
    "tower_outer_diameter",
    "tower_wall_thickness",
    "tower_density",
    "rna_mass",
    "rna_cg_x",
    "rna_cg_z",
    "rna_pitch_inertia",
]


class DesignGroup(om.Group):
    """Per-design computations: hydrostatics and mass, potential-flow coefficients."""

    def initialize(self):
        self.options.declare("design", desc="validated Design")
        self.options.declare("cache_dir", default=None, allow_none=True, desc="BEM cache folder")
        self.options.declare("progress", default=None, allow_none=True, desc="callback(label) when done")
        self.options.declare("hydro", default="capytaine", values=("capytaine", "surrogate"), desc="BEM solver")

    def setup(self):
        d, solver = self.options["design"], self.options["hydro"]
        env = d.environment
        n_hull, n_tower = len(d.platform.hull.radii_m), len(d.turbine.tower.stations_z_m)
        self.add_subsystem(
            "hydrostatics",
            SparHydrostatics(n_hull=n_hull, n_tower=n_tower, rho=env.rho_water_kg_m3, g=env.gravity_m_s2),
            promotes=["*"],
        )
        surrogate = dict(model_path=d.hydro.surrogate_model, fallback=d.hydro.fallback) if solver == "surrogate" else {}
        self.add_subsystem(
            "bem",
            hydro_component(solver)(
                **surrogate,
                n_hull=n_hull,
                omega=np.asarray(d.hydro.omega_rad_s, float),
                water_depth=env.water_depth_m,
                rho=env.rho_water_kg_m3,
                g=env.gravity_m_s2,
                max_panel_size=d.hydro.max_panel_size_m,
                n_azimuth=d.hydro.n_azimuth,
                cache_dir=self.options["cache_dir"],
                on_done=self.options["progress"],
            ),
            promotes=["*"],
        )


class HydroGroup(om.Group):
    """Design group plus still-water mooring equilibrium and natural frequencies (``fowt-mdao hydro``)."""

    def initialize(self):
        self.options.declare("design", desc="validated Design")
        self.options.declare("cache_dir", default=None, allow_none=True, desc="BEM cache folder")

    def setup(self):
        d = self.options["design"]
        hydro = disciplines(d)["hydro"]
        self.add_subsystem(
            "design", DesignGroup(design=d, cache_dir=self.options["cache_dir"], hydro=hydro), promotes=["*"]
        )
        self.add_subsystem(
            "statics", StaticsGroup(mooring=mooring_options(d), bounds=statics_bounds(d)), promotes=["*"]
        )
        self.add_subsystem("eigen", NaturalFrequencies(n_bem=len(d.hydro.omega_rad_s)), promotes=["*"])


def statics_bounds(d, max_strain: float = 0.02) -> dict:
    """Bounds on the mean offsets: surge within every line's taut limit at ``max_strain``.

    At those surges a line, stretched by ``max_strain`` (MoorPyMooring's limit), would be straight
    from anchor to fairlead (:func:`~fowt_mdao.physics.mooring.taut_surge_limits`); beyond them
    MoorPy fails, so Broyden's steps are kept inside.
    """
    return {
        "surge": taut_surge_limits(mooring_layout(d), max_strain),
        "heave": (-0.25 * d.platform.hull.draft_m, 0.25 * d.platform.hull.draft_m),
        "pitch": (-0.3, 0.3),
    }


def mooring_options(d) -> dict:
    """MooringStatics options of a design."""
    env = d.environment
    return dict(
        headings_deg=tuple(d.mooring.line_headings_deg),
        water_depth=env.water_depth_m,
        rho=env.rho_water_kg_m3,
        g=env.gravity_m_s2,
        chain=chain_properties(d),
    )


class C1Group(om.Group):
    """The physics-based model C1 for one design and a set of cases (waves, wind or both).

    Capytaine BEM and quasi-static MoorPy fairlead loads unless the design file overrides a
    discipline (``hydro.solver``, ``mooring_loads.method``). Options hold validated config objects;
    inputs are promoted with design-level names (hull_radii, platform_mass, chain_diameter, ...) so
    optimisers can drive them.
    """

    MODEL = "C1"

    def initialize(self):
        self.options.declare("design", desc="validated Design (fowt_mdao.config.schema.Design)")
        self.options.declare("cases", types=dict, desc="case id -> validated Case")
        self.options.declare("analysis", desc="validated Analysis settings")
        self.options.declare("rotor", default=None, allow_none=True, desc="validated Rotor (wind cases)")
        self.options.declare("aero_table", default=None, allow_none=True, desc="AeroTable (wind cases)")
        self.options.declare("cache_dir", default=None, allow_none=True, desc="BEM cache folder")
        self.options.declare("progress", default=None, allow_none=True, desc="callback(label) per finished step")
        self.options.declare(
            "fatigue",
            default=None,
            allow_none=True,
            desc="dict(case=FatigueDamage options, probabilities={id: p}, design_life_hours=h)",
        )
        self.options.declare(
            "bounds", default=None, allow_none=True, desc="statics bounds per DOF (default: statics_bounds(design))"
        )

    def setup(self):
        d, a, rotor = self.options["design"], self.options["analysis"], self.options["rotor"]
        fatigue = self.options["fatigue"]
        progress = self.options["progress"]
        choice = disciplines(d, self.MODEL)
        self.add_subsystem(
            "design",
            DesignGroup(design=d, cache_dir=self.options["cache_dir"], progress=progress, hydro=choice["hydro"]),
            promotes=["*"],
        )
        grid = fft_grid(a.duration_s, a.time_step_s, a.omega_min_rad_s, a.omega_max_rad_s)
        n_bem = len(d.hydro.omega_rad_s)
        rotor_geo = dict(
            hub_height=d.turbine.hub_height_m,
            overhang=rotor.overhang_m if rotor else 0.0,
            shaft_tilt_deg=rotor.shaft_tilt_deg if rotor else 0.0,
        )
        tower = dict(
            n_tower=len(d.turbine.tower.stations_z_m),
            rho_air=rotor.air_density_kg_m3 if rotor else 1.225,
            shear_exponent=rotor.shear_exponent if rotor else 0.2,
            g=d.environment.gravity_m_s2,
            **rotor_geo,
        )
        shared = MOORING_GEOMETRY + DYNAMICS_DESIGN_INPUTS + TOWER_DESIGN_INPUTS
        shared += ["net_buoyancy", "weight_moment_pitch"]
        shared += [name for name, *_ in bem_variables(n_bem)]
        cases = self.add_subsystem("cases", om.ParallelGroup())
        for cid, case in self.options["cases"].items():
            flags = dict(waves=case.has_waves, wind=case.has_wind)
            aero = dict(table=self.options["aero_table"], grid=grid, **rotor_geo) if case.has_wind else None
            dyn = dict(
                grid=grid,
                n_bem=n_bem,
                n_hull=len(d.platform.hull.radii_m),
                rho=d.environment.rho_water_kg_m3,
                drag_coefficient=d.platform.drag_coefficient,
                gamma=case.gamma,
                viscous_rtol=a.viscous_rtol,
                borgman_velocity=a.borgman_velocity,
                **rotor_geo,
                **flags,
            )
            ts = dict(
                grid=grid,
                seed=a.seed if case.seed is None else case.seed,
                hub_height=d.turbine.hub_height_m,
                label=cid,
                on_done=progress,
                **flags,
            )
            name = case_group_name(cid)
            fat = fatigue["case"] if fatigue and cid in fatigue["probabilities"] else None
            cases.add_subsystem(
                name,
                CaseGroup(
                    mooring=mooring_options(d),
                    aero=aero,
                    dynamics=dyn,
                    time_series=ts,
                    tower=tower,
                    fatigue=fat,
                    bounds=self.options["bounds"] or statics_bounds(d),
                    mooring_loads=mooring_loads_options(d, choice["mooring_loads"], grid.dt),
                ),
            )
            self.promotes("cases", inputs=[(f"{name}.{v}", v) for v in shared + (["tower_mass"] if fat else [])])
        if fatigue:
            probs = fatigue["probabilities"]
            self.add_subsystem(
                "lifetime",
                LifetimeFatigue(
                    probabilities={case_group_name(c): p for c, p in probs.items()},
                    design_life_hours=fatigue["design_life_hours"],
                ),
                promotes_outputs=["*"],
            )
            for cid in probs:
                name = case_group_name(cid)
                for loc in LOCATIONS:
                    for suffix in ("",) + tuple(f"_{m}" for m in SPECTRAL):
                        self.connect(
                            f"cases.{name}.damage_1h_{loc}{suffix}", f"lifetime.damage_1h_{loc}{suffix}__{name}"
                        )


class C2Group(C1Group):
    """The surrogate-augmented model C2 (Sec. 4.2): BEM surrogate and mooring-load surrogate.

    Statics and mooring stiffness stay MoorPy; the design file may still override a discipline.
    """

    MODEL = "C2"


def mooring_loads_options(d, method: str, dt: float) -> dict:
    """Options of the time-domain mooring-loads component beyond the mooring geometry."""
    if method == "quasi-static":
        return {"method": method}
    ml = d.mooring_loads
    return {"method": method, "model_path": ml.surrogate_model, "fallback": ml.fallback, "dt": dt}


def case_group_name(case_id: str) -> str:
    """Subsystem name of a case: '1.1' -> 'case_1_1'."""
    return "case_" + "".join(ch if ch.isalnum() else "_" for ch in case_id)
