"""SparMass: the platform's mass, CG and pitch inertia from its hull, shell and ballast (floating at its draft)."""

import numpy as np

from fowt_mdao import om
from fowt_mdao.components._differences import complex_step
from fowt_mdao.physics.hydrostatics import MassItem, tower_mass_item
from fowt_mdao.physics.physics_errors import PhysicsError
from fowt_mdao.physics.platform_mass import floating_spar
from fowt_mdao.physics.spar_geometry import SparProfile

_HULL = ["hull_stations_z", "hull_radii", "shell_wall_thickness"]
_TURBINE_MASS = ["tower_stations_z", "tower_outer_diameter", "tower_wall_thickness", "tower_density", "rna_mass"]
_FLOATING = [*_HULL, "ballast_density", "still_water_mooring_force_heave", *_TURBINE_MASS]
_TARGET = [
    "hull_stations_z",
    "hull_radii",
    "still_water_mooring_force_heave",
    *_TURBINE_MASS,
]  # rho V - turbine + F / g
_DEPENDS = {  # output -> the inputs it depends on
    "platform_mass": _TARGET,
    "platform_cg_z": _FLOATING,
    "platform_pitch_inertia": _FLOATING,
    "shell_mass": _HULL,
    "ballast_mass": [*_TARGET, "shell_wall_thickness"],  # the target less the shell
    "ballast_height": _FLOATING,
    "system_metacentric_height": [*_FLOATING, "rna_cg_z"],
}
_INPUTS = [*_FLOATING, "rna_cg_z"]


class SparMass(om.ExplicitComponent):
    """Keel ballast that floats the system at its draft (:func:`~fowt_mdao.physics.platform_mass.floating_spar`).

    A design that cannot float at its draft (negative ballast, ballast above the waterline) or
    whose system GM is at or below ``gm_margin`` raises ``AnalysisError`` naming the physics error.
    """

    def initialize(self):
        self.options.declare("n_hull", types=int, desc="number of hull stations (keel to waterline)")
        self.options.declare("n_tower", types=int, desc="number of tower stations")
        self.options.declare("freeboard", types=float, desc="tower base above the waterline [m]")
        self.options.declare("shell_density", types=float, desc="hull steel density [kg/m^3]")
        self.options.declare("gm_margin", types=float, default=0.0, desc="smallest system GM accepted [m]")
        self.options.declare("rho", types=float, desc="water density [kg/m^3]")
        self.options.declare("g", types=float, desc="gravity [m/s^2]")

    def setup(self):
        nh, nt = self.options["n_hull"], self.options["n_tower"]
        self.add_input("hull_stations_z", np.linspace(-1, 0, nh), units="m", desc="hull station heights")
        self.add_input("hull_radii", np.ones(nh), units="m", desc="hull outer radius at the stations")
        self.add_input(
            "shell_wall_thickness",
            np.full(nh + 1, 0.03),
            units="m",
            desc="hull wall thickness at the hull stations and the freeboard top",
        )
        self.add_input("ballast_density", 1800.0, units="kg/m**3", desc="keel ballast density")
        self.add_input(
            "still_water_mooring_force_heave",
            0.0,
            units="N",
            desc="mooring force on the platform at zero offset, heave (negative: the lines pull down)",
        )
        self.add_input("tower_stations_z", np.linspace(0, 1, nt), units="m", desc="tower station heights")
        self.add_input("tower_outer_diameter", np.ones(nt), units="m", desc="tower outer diameter at the stations")
        self.add_input("tower_wall_thickness", np.full(nt, 0.01), units="m", desc="tower wall thickness")
        self.add_input("tower_density", 7850.0, units="kg/m**3", desc="tower material density")
        self.add_input("rna_mass", 0.0, units="kg", desc="rotor-nacelle assembly mass")
        self.add_input("rna_cg_z", 0.0, units="m", desc="RNA centre of gravity height")
        self.add_output("platform_mass", 1.0, units="kg", desc="platform mass, shell and ballast")
        self.add_output("platform_cg_z", 0.0, units="m", desc="platform centre of gravity height")
        self.add_output("platform_pitch_inertia", 0.0, units="kg*m**2", desc="platform pitch inertia about its CG")
        self.add_output("shell_mass", 0.0, units="kg", desc="hull steel mass")
        self.add_output("ballast_mass", 0.0, units="kg", desc="keel ballast mass")
        self.add_output("ballast_height", 0.0, units="m", desc="ballast top above the keel")
        self.add_output("system_metacentric_height", 0.0, units="m", desc="GM of platform, tower and RNA")
        # complex-step safe physics (physics/platform_mass): partials by complex step, sparsity of _DEPENDS
        for of, wrt in _DEPENDS.items():
            self.declare_partials(of, wrt)

    def compute(self, inputs, outputs, bracketed: float | None = None):
        o = self.options
        profile = SparProfile(z=np.array(inputs["hull_stations_z"]), r=np.array(inputs["hull_radii"]))
        tower = tower_mass_item(
            inputs["tower_stations_z"],
            inputs["tower_outer_diameter"],
            inputs["tower_wall_thickness"],
            inputs["tower_density"][0],
        )
        rna = MassItem(inputs["rna_mass"][0], inputs["rna_cg_z"][0])
        try:
            spar = floating_spar(
                profile,
                o["freeboard"],
                np.array(inputs["shell_wall_thickness"]),
                o["shell_density"],
                inputs["ballast_density"][0],
                [tower, rna],
                -inputs["still_water_mooring_force_heave"][0],
                o["rho"],
                o["g"],
                o["gm_margin"],
                bracketed,
            )
        except PhysicsError as exc:
            raise om.AnalysisError(f"{type(exc).__name__}: {exc}") from exc
        outputs["platform_mass"] = spar.platform.mass
        outputs["platform_cg_z"] = spar.platform.cg_z
        outputs["platform_pitch_inertia"] = spar.platform.pitch_inertia_cg
        outputs["shell_mass"] = spar.shell.mass
        outputs["ballast_mass"] = spar.ballast.mass
        outputs["ballast_height"] = spar.ballast_height
        outputs["system_metacentric_height"] = spar.metacentric_height

    def compute_partials(self, inputs, partials):
        real: dict = {}
        self.compute(inputs, real)  # the ballast height once; each complex step only polishes it

        def stepped(values, outputs):
            self.compute(values, outputs, bracketed=float(np.real(real["ballast_height"])))

        for (of, wrt), value in complex_step(stepped, inputs, _INPUTS).items():
            if wrt in _DEPENDS[of]:
                partials[of, wrt] = value
