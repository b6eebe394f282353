"""C1Group and C2Group: design-level hydrostatics and BEM, then one CaseGroup per load case."""

from fowt_mdao import om
from fowt_mdao.components.bem import bem_variables
from fowt_mdao.components.fatigue_damage import LOCATIONS, SPECTRAL, LifetimeFatigue
from fowt_mdao.components.mooring_statics import MOORING_GEOMETRY, STATICS_PARTIALS
from fowt_mdao.components.natural_frequencies import NaturalFrequencies
from fowt_mdao.components.spar_hydrostatics import SparHydrostatics
from fowt_mdao.groups.case import CaseGroup
from fowt_mdao.groups.statics import StaticsGroup
from fowt_mdao.options import (
    bem_options,
    case_group_name,
    case_options,
    hydrostatics_options,
    mooring_options,
    statics_bounds,
)
from fowt_mdao.physics.time_series import fft_grid
from fowt_mdao.registry import HYDRO_SOLVER_NAMES, disciplines, hydro_component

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
        self.options.declare("hydro", default="capytaine", values=HYDRO_SOLVER_NAMES, desc="BEM solver")

    def setup(self):
        d, solver = self.options["design"], self.options["hydro"]
        self.add_subsystem("hydrostatics", SparHydrostatics(**hydrostatics_options(d)), promotes=["*"])
        bem = bem_options(d, solver, self.options["cache_dir"], self.options["progress"])
        self.add_subsystem("bem", hydro_component(solver)(**bem), promotes=["*"])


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
        self.options.declare(
            "aero_table", default=None, allow_none=True, recordable=False, desc="AeroTable (wind cases)"
        )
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
        self.options.declare(
            "statics_partials",
            default="full",
            values=STATICS_PARTIALS,
            desc="MooringStatics' declared partials: 'balance' for a model that computes no total derivatives",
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
        shared = MOORING_GEOMETRY + DYNAMICS_DESIGN_INPUTS + TOWER_DESIGN_INPUTS
        shared += ["net_buoyancy", "weight_moment_pitch"]
        shared += [name for name, *_ in bem_variables(len(d.hydro.omega_rad_s)) if name != "bem_omega"]
        cases = self.add_subsystem("cases", om.ParallelGroup())
        for cid, case in self.options["cases"].items():
            opts = case_options(
                d,
                a,
                grid,
                cid,
                case,
                choice["mooring_loads"],
                rotor=rotor,
                aero_table=self.options["aero_table"],
                fatigue=fatigue,
                bounds=self.options["bounds"],
                progress=progress,
                statics_partials=self.options["statics_partials"],
            )
            name = case_group_name(cid)
            cases.add_subsystem(name, CaseGroup(**opts))
            extra = ["tower_mass"] if opts["fatigue"] is not None else []
            self.promotes("cases", inputs=[(f"{name}.{v}", v) for v in shared + extra])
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
