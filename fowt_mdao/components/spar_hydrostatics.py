"""SparHydrostatics: hydrostatic restoring and the system mass matrix."""

import numpy as np

from fowt_mdao import om
from fowt_mdao.components._differences import complex_step
from fowt_mdao.physics.hydrostatics import (
    MassItem,
    gravitational_c55,
    hydrostatics,
    mass_matrix,
    net_buoyancy,
    tower_mass_item,
)
from fowt_mdao.physics.spar_geometry import SparProfile

_HULL = ["hull_stations_z", "hull_radii"]
_TOWER = ["tower_stations_z", "tower_outer_diameter", "tower_wall_thickness", "tower_density"]
_MASS = ["platform_mass", "rna_mass", *_TOWER]
_MOMENT = [*_MASS, "platform_cg_z", "rna_cg_z"]
_DEPENDS = {  # output -> the inputs it depends on
    "displaced_volume": _HULL,
    "cb_z": _HULL,
    "waterplane_area": ["hull_radii"],
    "c33": ["hull_radii"],
    "c55_hydrostatic": _HULL,
    "c55_gravitational": _MOMENT,
    "c55_total": _HULL + _MOMENT,
    "metacentric_height": [*_HULL, "platform_cg_z"],
    "total_mass": _MASS,
    "total_cg_z": _MOMENT,
    "tower_mass": _TOWER,
    "tower_cg_z": _TOWER[:3],  # the density cancels
    "m11": _MASS,
    "m15": _MOMENT,
    "m33": _MASS,
    "m55": [*_MOMENT, "platform_pitch_inertia", "rna_pitch_inertia"],
    "net_buoyancy": _HULL + _MASS,
    "weight_moment_pitch": ["rna_mass", "rna_cg_x"],
}


class SparHydrostatics(om.ExplicitComponent):
    """Displaced volume, CB, waterplane, C33, C55 (hydrostatic + gravitational) and the mass matrix."""

    def initialize(self):
        self.options.declare("n_hull", types=int, desc="number of hull stations")
        self.options.declare("n_tower", types=int, desc="number of tower stations")
        self.options.declare("rho", types=float, desc="water density [kg/m^3]")
        self.options.declare("g", types=float, desc="gravity [m/s^2]")

    def setup(self):
        nh, nt = self.options["n_hull"], self.options["n_tower"]
        self.add_input(
            "hull_stations_z", np.linspace(-1, 0, nh), units="m", desc="hull station heights, keel to waterline"
        )
        self.add_input("hull_radii", np.ones(nh), units="m", desc="hull outer radius at the stations")
        self.add_input("platform_mass", 1.0, units="kg", desc="platform mass including ballast")
        self.add_input("platform_cg_z", 0.0, units="m", desc="platform centre of gravity height")
        self.add_input("platform_pitch_inertia", 0.0, units="kg*m**2", desc="platform pitch inertia about its CG")
        self.add_input("rna_mass", 0.0, units="kg", desc="rotor-nacelle assembly mass")
        self.add_input("rna_cg_x", 0.0, units="m", desc="RNA centre of gravity downwind of the tower axis")
        self.add_input("rna_cg_z", 0.0, units="m", desc="RNA centre of gravity height")
        self.add_input("rna_pitch_inertia", 0.0, units="kg*m**2", desc="RNA pitch inertia about its CG")
        self.add_input("tower_stations_z", np.linspace(0, 1, nt), units="m", desc="tower station heights")
        self.add_input("tower_outer_diameter", np.ones(nt), units="m", desc="tower outer diameter at the stations")
        self.add_input(
            "tower_wall_thickness", np.full(nt, 0.01), units="m", desc="tower wall thickness at the stations"
        )
        self.add_input("tower_density", 7850.0, units="kg/m**3", desc="tower material density")

        self.add_output("displaced_volume", 0.0, units="m**3", desc="displaced volume of the undisplaced hull")
        self.add_output("cb_z", 0.0, units="m", desc="vertical centre of buoyancy")
        self.add_output("waterplane_area", 0.0, units="m**2", desc="waterplane area")
        self.add_output("c33", 0.0, units="N/m", desc="hydrostatic heave stiffness rho g A_wp")
        self.add_output(
            "c55_hydrostatic", 0.0, units="N*m/rad", desc="hydrostatic pitch stiffness rho g (I_wp + V z_B)"
        )
        self.add_output(
            "c55_gravitational",
            0.0,
            units="N*m/rad",
            desc="gravitational pitch stiffness -g sum(m z_G) of platform, tower, RNA",
        )
        self.add_output(
            "c55_total", 0.0, units="N*m/rad", desc="hydrostatic + gravitational pitch stiffness (no mooring)"
        )
        self.add_output("metacentric_height", 0.0, units="m", desc="platform metacentric height z_B - z_G + I_wp/V")
        self.add_output("total_mass", 0.0, units="kg", desc="platform + tower + RNA mass")
        self.add_output("total_cg_z", 0.0, units="m", desc="system centre of gravity height")
        self.add_output("tower_mass", 0.0, units="kg", desc="tower mass from its geometry")
        self.add_output("tower_cg_z", 0.0, units="m", desc="tower centre of gravity height")
        self.add_output("m11", 0.0, units="kg", desc="system mass matrix, surge-surge")
        self.add_output("m15", 0.0, units="kg*m", desc="system mass matrix, surge-pitch (sum m z)")
        self.add_output("m33", 0.0, units="kg", desc="system mass matrix, heave-heave")
        self.add_output("m55", 0.0, units="kg*m**2", desc="system pitch inertia about the origin")
        self.add_output("net_buoyancy", 0.0, units="N", desc="buoyancy minus weight at the undisplaced position")
        self.add_output(
            "weight_moment_pitch",
            0.0,
            units="N*m",
            desc="pitch moment of the RNA weight about the origin, g m_RNA x_RNA (CG off the tower axis)",
        )

        # pure numpy and complex-step safe (physics/hydrostatics, physics/spar_geometry): filled by
        # complex step in compute_partials, with the sparsity of _DEPENDS
        for of, wrt in _DEPENDS.items():
            self.declare_partials(of, wrt)

    def compute_partials(self, inputs, partials):
        names = sorted({w for wrt in _DEPENDS.values() for w in wrt})
        for (of, wrt), value in complex_step(self.compute, inputs, names).items():
            if wrt in _DEPENDS[of]:
                partials[of, wrt] = value

    def compute(self, inputs, outputs):
        rho, g = self.options["rho"], self.options["g"]
        profile = SparProfile(z=inputs["hull_stations_z"].copy(), r=inputs["hull_radii"].copy())
        hs = hydrostatics(profile, rho, g)
        tower = tower_mass_item(
            inputs["tower_stations_z"],
            inputs["tower_outer_diameter"],
            inputs["tower_wall_thickness"],
            inputs["tower_density"].item(),
        )
        platform = MassItem(
            inputs["platform_mass"].item(), inputs["platform_cg_z"].item(), inputs["platform_pitch_inertia"].item()
        )
        rna = MassItem(inputs["rna_mass"].item(), inputs["rna_cg_z"].item(), inputs["rna_pitch_inertia"].item())
        items = [platform, tower, rna]
        m = mass_matrix(items)
        outputs["displaced_volume"] = hs.volume
        outputs["cb_z"] = hs.cb_z
        outputs["waterplane_area"] = hs.waterplane_area
        outputs["c33"] = hs.c33
        outputs["c55_hydrostatic"] = hs.c55_hydrostatic
        outputs["c55_gravitational"] = gravitational_c55(items, g)
        outputs["c55_total"] = hs.c55_hydrostatic + gravitational_c55(items, g)
        outputs["metacentric_height"] = hs.metacentric_height(platform.cg_z)
        outputs["total_mass"] = m[0, 0]
        outputs["total_cg_z"] = m[0, 2] / m[0, 0]
        outputs["tower_mass"] = tower.mass
        outputs["tower_cg_z"] = tower.cg_z
        outputs["m11"], outputs["m15"], outputs["m33"], outputs["m55"] = m[0, 0], m[0, 2], m[1, 1], m[2, 2]
        outputs["net_buoyancy"] = net_buoyancy(hs, items, rho, g)[1]
        outputs["weight_moment_pitch"] = g * rna.mass * inputs["rna_cg_x"].item()
