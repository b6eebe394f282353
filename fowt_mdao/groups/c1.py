"""C1Group: design-level hydrostatics and BEM, then one subgroup per load case."""

import numpy as np
import openmdao.api as om

from fowt_mdao.components.bem import bem_variables
from fowt_mdao.components.dynamics import FrequencyDomainDynamics
from fowt_mdao.components.equilibrium import StaticEquilibrium
from fowt_mdao.components.hydrostatics import SparHydrostatics
from fowt_mdao.components.mooring_statics import MOORING_GEOMETRY, MooringStatics
from fowt_mdao.components.natural_frequencies import NaturalFrequencies
from fowt_mdao.components.time_series import TimeSeries
from fowt_mdao.physics.mooring import ChainProperties
from fowt_mdao.physics.time_series import fft_grid
from fowt_mdao.registry import hydro_component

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


class StaticsGroup(om.Group):
    """Eq. (2): MooringStatics and StaticEquilibrium residuals balanced by mean offsets (Broyden)."""

    def initialize(self):
        self.options.declare("mooring", types=dict, desc="MooringStatics options")

    def setup(self):
        balance = om.BalanceComp()
        for dof, units, force in (("surge", "m", "N"), ("heave", "m", "N"), ("pitch", "rad", "N*m")):
            balance.add_balance(
                f"mean_{dof}",
                val=0.0,
                units=units,
                lhs_name=f"residual_{dof}",
                rhs_val=0.0,
                res_ref=1e5,
                eq_units=force,
                desc=f"mean {dof} at static equilibrium",
            )
        self.add_subsystem("balance", balance, promotes=["*"])
        self.add_subsystem("mooring", MooringStatics(**self.options["mooring"]), promotes=["*"])
        self.add_subsystem("equilibrium", StaticEquilibrium(), promotes=["*"])
        self.nonlinear_solver = om.BroydenSolver(
            state_vars=["mean_surge", "mean_heave", "mean_pitch"],
            compute_jacobian=True,
            maxiter=30,
            atol=1e-4,
            rtol=1e-12,
            iprint=-1,
            err_on_non_converge=True,
        )
        self.linear_solver = om.DirectSolver()


class WaveCaseGroup(om.Group):
    """One wave case: statics cycle, frequency-domain dynamics, time series."""

    def initialize(self):
        self.options.declare("mooring", types=dict, desc="MooringStatics options")
        self.options.declare("dynamics", types=dict, desc="FrequencyDomainDynamics options")
        self.options.declare("time_series", types=dict, desc="TimeSeries options")

    def setup(self):
        self.add_subsystem("statics", StaticsGroup(mooring=self.options["mooring"]), promotes=["*"])
        self.add_subsystem("dynamics", FrequencyDomainDynamics(**self.options["dynamics"]), promotes=["*"])
        self.add_subsystem("time_series", TimeSeries(**self.options["time_series"]), promotes=["*"])


class DesignGroup(om.Group):
    """Per-design computations: hydrostatics and mass, potential-flow coefficients."""

    def initialize(self):
        self.options.declare("design", desc="validated Design")
        self.options.declare("cache_dir", default=None, allow_none=True, desc="BEM cache folder")
        self.options.declare("progress", default=None, allow_none=True, desc="callback(label) when done")

    def setup(self):
        d = self.options["design"]
        env = d.environment
        n_hull, n_tower = len(d.platform.hull.radii_m), len(d.turbine.tower.stations_z_m)
        self.add_subsystem(
            "hydrostatics",
            SparHydrostatics(n_hull=n_hull, n_tower=n_tower, rho=env.rho_water_kg_m3, g=env.gravity_m_s2),
            promotes=["*"],
        )
        self.add_subsystem(
            "bem",
            hydro_component(d.hydro.solver)(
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
        self.add_subsystem("design", DesignGroup(design=d, cache_dir=self.options["cache_dir"]), promotes=["*"])
        self.add_subsystem("statics", StaticsGroup(mooring=mooring_options(d)), promotes=["*"])
        self.add_subsystem("eigen", NaturalFrequencies(n_bem=len(d.hydro.omega_rad_s)), promotes=["*"])


def mooring_options(d) -> dict:
    """MooringStatics options of a design."""
    env, chain = d.environment, d.mooring.chain
    return dict(
        headings_deg=tuple(d.mooring.line_headings_deg),
        water_depth=env.water_depth_m,
        rho=env.rho_water_kg_m3,
        g=env.gravity_m_s2,
        chain=ChainProperties(
            chain.mass_per_d2_kg_m3, chain.ea_per_d2_N_m2, chain.ea_per_d3_N_m3, chain.volumetric_diameter_ratio
        ),
    )


class C1Group(om.Group):
    """The physics-based model C1 for one design and a set of wave cases.

    Options hold validated config objects; inputs are promoted with design-level names
    (hull_radii, platform_mass, chain_diameter, ...) so optimisers can drive them.
    """

    def initialize(self):
        self.options.declare("design", desc="validated Design (fowt_mdao.config.schema.Design)")
        self.options.declare("cases", types=dict, desc="case id -> validated Case")
        self.options.declare("analysis", desc="validated Analysis settings")
        self.options.declare("cache_dir", default=None, allow_none=True, desc="BEM cache folder")
        self.options.declare("progress", default=None, allow_none=True, desc="callback(label) per finished step")

    def setup(self):
        d, a = self.options["design"], self.options["analysis"]
        rho = d.environment.rho_water_kg_m3
        n_hull = len(d.platform.hull.radii_m)
        omega_bem = np.asarray(d.hydro.omega_rad_s, float)

        progress = self.options["progress"]
        self.add_subsystem(
            "design", DesignGroup(design=d, cache_dir=self.options["cache_dir"], progress=progress), promotes=["*"]
        )
        mooring = mooring_options(d)
        grid = fft_grid(a.duration_s, a.time_step_s, a.omega_min_rad_s, a.omega_max_rad_s)
        bem_names = [name for name, *_ in bem_variables(omega_bem.size)]
        cases = self.add_subsystem("cases", om.ParallelGroup())
        for cid, case in self.options["cases"].items():
            dyn = dict(
                grid=grid,
                n_bem=omega_bem.size,
                n_hull=n_hull,
                rho=rho,
                drag_coefficient=d.platform.drag_coefficient,
                hub_height=d.turbine.hub_height_m,
                gamma=case.gamma,
                viscous_rtol=a.viscous_rtol,
            )
            ts = dict(
                grid=grid,
                seed=a.seed if case.seed is None else case.seed,
                hub_height=d.turbine.hub_height_m,
                label=cid,
                on_done=progress,
            )
            cases.add_subsystem(case_group_name(cid), WaveCaseGroup(mooring=mooring, dynamics=dyn, time_series=ts))
            for name in MOORING_GEOMETRY + DYNAMICS_DESIGN_INPUTS + bem_names + ["net_buoyancy"]:
                self.promotes("cases", inputs=[(f"{case_group_name(cid)}.{name}", name)])


def case_group_name(case_id: str) -> str:
    """Subsystem name of a case: '1.1' -> 'case_1_1'."""
    return "case_" + "".join(ch if ch.isalnum() else "_" for ch in case_id)
