"""TowerBaseLoads: tower-base fore-aft bending moment time series (Eqs 13-15)."""

import numpy as np

from fowt_mdao import om
from fowt_mdao.components._differences import complex_step
from fowt_mdao.physics.tower_loads import (
    MomentCoefficients,
    moment_coefficients,
    moment_from_coefficients,
    moment_records,
    tower_base_moment_slopes,
    tower_drag_moment,
    tower_strips,
)

_SERIES = {"thrust": "thrust_ts", "surge_acc": "surge_acc_ts", "pitch_acc": "pitch_acc_ts", "pitch": "pitch_ts"}
_SERIES_ORDER = ("pitch_ts", "surge_acc_ts", "pitch_acc_ts", "thrust_ts")  # moment_records' arguments
_TOWER = ["tower_stations_z", "tower_outer_diameter", "tower_wall_thickness", "tower_density"]
_RNA = ["rna_mass", "rna_cg_x", "rna_cg_z", "rna_pitch_inertia"]
_SCALARS = ["aero_hub_moment", "wind_speed", *_TOWER, *_RNA]
_DRAG = ["wind_speed", *_TOWER[:2]]  # what the mean tower drag depends on


class TowerBaseLoads(om.ExplicitComponent):
    """My(t) from rotor thrust, mean tower drag, inertia of tower and RNA and inclined weight."""

    def initialize(self):
        self.options.declare("n_time", types=int, desc="samples per record")
        self.options.declare("n_tower", types=int, desc="number of tower stations")
        self.options.declare("hub_height", types=float, desc="hub height [m]")
        self.options.declare("overhang", types=float, desc="hub upwind of the tower axis [m]")
        self.options.declare("shaft_tilt_deg", types=float, desc="shaft tilt [deg]")
        self.options.declare("rho_air", types=float, desc="air density [kg/m^3]")
        self.options.declare("shear_exponent", types=float, default=0.2, desc="tower drag wind shear exponent")
        self.options.declare("g", types=float, desc="gravity [m/s^2]")

    def setup(self):
        nt, ntw = self.options["n_time"], self.options["n_tower"]
        for name, units, desc in (
            ("pitch_ts", "rad", "platform pitch"),
            ("surge_acc_ts", "m/s**2", "surge acceleration"),
            ("pitch_acc_ts", "rad/s**2", "pitch acceleration"),
            ("thrust_ts", "N", "rotor thrust"),
        ):
            self.add_input(name, np.zeros(nt), units=units, desc=desc + " time series")
        self.add_input("aero_hub_moment", 0.0, units="N*m", desc="mean rotor pitching moment about the hub")
        self.add_input("wind_speed", 0.0, units="m/s", desc="mean hub-height wind speed (tower drag)")
        self.add_input("tower_stations_z", np.linspace(0, 1, ntw), units="m", desc="tower station heights")
        self.add_input("tower_outer_diameter", np.ones(ntw), units="m", desc="tower outer diameter")
        self.add_input("tower_wall_thickness", np.full(ntw, 0.01), units="m", desc="tower wall thickness")
        self.add_input("tower_density", 7850.0, units="kg/m**3", desc="tower material density")
        self.add_input("rna_mass", 0.0, units="kg", desc="RNA mass")
        self.add_input("rna_cg_x", 0.0, units="m", desc="RNA CG downwind of the tower axis")
        self.add_input("rna_cg_z", 0.0, units="m", desc="RNA CG height")
        self.add_input("rna_pitch_inertia", 0.0, units="kg*m**2", desc="RNA pitch inertia about its CG")
        self.add_output("tower_base_my_ts", np.zeros(nt), units="N*m", desc="tower-base fore-aft bending moment")
        self.add_output("tower_drag_moment", 0.0, units="N*m", desc="mean tower-base moment of the tower drag")
        diagonal = np.arange(nt)
        self.declare_partials("tower_base_my_ts", list(_SERIES.values()), rows=diagonal, cols=diagonal)
        # the scalars by complex step in compute_partials (physics/tower_loads is complex-step safe)
        self.declare_partials("tower_base_my_ts", _SCALARS)
        self.declare_partials("tower_drag_moment", _DRAG)

    def _strips(self, inputs):
        z = inputs["tower_stations_z"]
        return tower_strips(
            z, inputs["tower_outer_diameter"], inputs["tower_wall_thickness"], inputs["tower_density"].item()
        )

    def _coefficients(self, inputs, outputs) -> None:
        """The mean tower drag and the moment's coefficients (complex-step safe: plain dictionaries)."""
        o = self.options
        z = inputs["tower_stations_z"]
        strips = self._strips(inputs)
        drag = tower_drag_moment(
            strips, z[0], inputs["wind_speed"].item(), o["hub_height"], o["shear_exponent"], o["rho_air"]
        )
        outputs["tower_drag_moment"] = drag
        outputs["coefficients"] = moment_coefficients(
            inputs["aero_hub_moment"].item(),
            strips,
            inputs["rna_mass"].item(),
            inputs["rna_cg_x"].item(),
            inputs["rna_cg_z"].item(),
            inputs["rna_pitch_inertia"].item(),
            z[0],
            o["hub_height"],
            o["overhang"],
            np.deg2rad(o["shaft_tilt_deg"]),
            drag,
            o["g"],
        ).as_array()

    def compute_partials(self, inputs, partials):
        scratch: dict = {}
        self._coefficients(inputs, scratch)
        c = MomentCoefficients(*scratch["coefficients"])
        slopes = tower_base_moment_slopes(inputs["pitch_ts"], c)
        for key, name in _SERIES.items():
            partials["tower_base_my_ts", name] = slopes[key]
        # My is linear in the coefficients: the scalars' columns are the records times their slopes
        records = moment_records(*(inputs[name] for name in _SERIES_ORDER))
        for (of, wrt), value in complex_step(self._coefficients, inputs, _SCALARS).items():
            if of == "coefficients":
                partials["tower_base_my_ts", wrt] = records @ value
            elif wrt in _DRAG:
                partials[of, wrt] = value

    def compute(self, inputs, outputs):
        scratch: dict = {}
        self._coefficients(inputs, scratch)
        outputs["tower_drag_moment"] = scratch["tower_drag_moment"]
        c = MomentCoefficients(*scratch["coefficients"])
        outputs["tower_base_my_ts"] = moment_from_coefficients(c, *(inputs[name] for name in _SERIES_ORDER))
