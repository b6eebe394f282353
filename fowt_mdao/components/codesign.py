"""Components of the spar and mooring co-design: hull stations, record peaks, system cost, limit states."""

import numpy as np

from fowt_mdao import om
from fowt_mdao.physics.mooring_design import minimum_breaking_load


class HullStations(om.ExplicitComponent):
    """Hull stations equally spaced from the keel (z = -draft) to the waterline (z = 0)."""

    def initialize(self):
        self.options.declare("n_hull", types=int, desc="number of hull stations")

    def setup(self):
        n = self.options["n_hull"]
        self.add_input("draft", 120.0, units="m", desc="platform draft")
        self.add_output("hull_stations_z", np.linspace(-120.0, 0.0, n), units="m", desc="hull station heights")
        self.declare_partials("hull_stations_z", "draft", val=np.linspace(-1.0, 0.0, n)[:, None])

    def compute(self, inputs, outputs):
        outputs["hull_stations_z"] = np.linspace(-1.0, 0.0, self.options["n_hull"]) * inputs["draft"]


class SeriesPeak(om.ExplicitComponent):
    """Largest sample (or magnitude) of a record; its derivative is that sample's (one-hot, almost everywhere)."""

    def initialize(self):
        self.options.declare("n_time", types=int, desc="samples per record")
        self.options.declare("absolute", types=bool, desc="peak of |x| instead of x")
        self.options.declare("units", default=None, allow_none=True, desc="units of the record")

    def setup(self):
        n, units = self.options["n_time"], self.options["units"]
        self.add_input("series", np.zeros(n), units=units, desc="record")
        self.add_output("peak", 0.0, units=units, desc="largest sample (magnitude if absolute)")
        self.declare_partials("peak", "series")

    def _argmax(self, x: np.ndarray) -> tuple[int, float]:
        x = np.real(x)  # a complex step leaves the peak at its sample
        values = np.abs(x) if self.options["absolute"] else x
        k = int(np.argmax(values))
        return k, float(np.sign(x[k])) if self.options["absolute"] else 1.0

    def compute(self, inputs, outputs):
        k, sign = self._argmax(inputs["series"])
        outputs["peak"] = sign * inputs["series"][k]

    def compute_partials(self, inputs, partials):
        k, sign = self._argmax(inputs["series"])
        row = np.zeros((1, self.options["n_time"]))
        row[0, k] = sign
        partials["peak", "series"] = row


class SystemCost(om.ExplicitComponent):
    """Material cost of the hull steel, the ballast and every mooring line (each rate an option)."""

    def initialize(self):
        self.options.declare("steel_usd_per_t", types=float, desc="hull steel cost rate [$/t]")
        self.options.declare("ballast_usd_per_t", types=float, desc="ballast cost rate [$/t]")
        self.options.declare("chain_usd_per_kg", types=float, desc="chain cost rate [$/kg]")
        self.options.declare("n_lines", types=int, desc="number of mooring lines")

    def setup(self):
        o = self.options
        self.add_input("shell_mass", 0.0, units="kg", desc="hull steel mass")
        self.add_input("ballast_mass", 0.0, units="kg", desc="keel ballast mass")
        self.add_input("line_mass", 0.0, units="kg", desc="chain mass of one line")
        rates = {
            "hull_cost": ("shell_mass", o["steel_usd_per_t"] / 1e3),
            "ballast_cost": ("ballast_mass", o["ballast_usd_per_t"] / 1e3),
            "mooring_cost": ("line_mass", o["chain_usd_per_kg"] * o["n_lines"]),
        }
        self._rates = rates
        self.add_output("total_cost", 0.0, units="USD", desc="hull steel + ballast + mooring lines")
        for out, (name, rate) in rates.items():
            self.add_output(out, 0.0, units="USD", desc=f"material cost from {name}")
            self.declare_partials(out, name, val=rate)
            self.declare_partials("total_cost", name, val=rate)

    def compute(self, inputs, outputs):
        total = 0.0
        for out, (name, rate) in self._rates.items():
            outputs[out] = rate * inputs[name]
            total = total + rate * inputs[name]
        outputs["total_cost"] = total


class LimitStates(om.ExplicitComponent):
    """Utilisations (<= 1 is met) of the fatigue, ultimate and serviceability limits over the cases.

    Fatigue: DFF x lifetime damage / limit at the tower base and the fairlead (the limits are
    inputs: 1, or an initial design's DFF x damage). With ``period_limit``: the heave and pitch
    natural periods no shorter than it (above the wave band). Per case (``*_utilisation_per_case``)
    and over all the cases (``*_utilisation``, their maximum): the largest fairlead tension x gamma
    / MBL(d) (R3 studless by default), the largest offset over its limit, the largest nacelle
    acceleration and pitch over theirs. The maximum's slope is the largest case's (one-hot, as a
    record's peak is its largest sample's), so a constraint on it is one reverse derivative seed
    however many cases there are.
    """

    def initialize(self):
        self.options.declare("n_cases", types=int, desc="number of load cases")
        self.options.declare("dff", types=dict, desc="location -> design fatigue factor")
        self.options.declare("tension_safety_factor", types=float, desc="gamma on the largest tension")
        self.options.declare("grade", types=str, default="R3", desc="chain grade for the MBL")
        self.options.declare("offset_limit", types=float, desc="largest offset allowed [m]")
        self.options.declare("acc_limit", types=float, desc="largest nacelle acceleration allowed [m/s^2]")
        self.options.declare("pitch_limit", types=float, desc="largest pitch allowed [rad]")
        self.options.declare(
            "period_limit", default=None, allow_none=True, desc="shortest heave and pitch natural period [s]"
        )

    def setup(self):
        n = self.options["n_cases"]
        for loc in ("tower_base", "fairlead"):
            self.add_input(f"lifetime_damage_{loc}", 0.0, desc=f"{loc} lifetime rainflow damage")
            self.add_input(f"damage_limit_{loc}", 1.0, desc=f"limit on DFF x {loc} lifetime damage")
            self.add_output(f"fatigue_{loc}_utilisation", 0.0, desc=f"DFF x {loc} damage / limit")
            self.declare_partials(f"fatigue_{loc}_utilisation", [f"lifetime_damage_{loc}", f"damage_limit_{loc}"])
        self.add_input("chain_diameter", 0.07, units="m", desc="nominal chain diameter")
        for name, units in (("tension", "N"), ("offset", "m"), ("acc", "m/s**2"), ("pitch", "rad")):
            self.add_output(f"{name}_utilisation", 0.0, desc=f"largest {name} of all the cases over its limit")
            self.add_output(
                f"{name}_utilisation_per_case", np.zeros(n), desc=f"each case's largest {name} over its limit"
            )
            for k in range(n):
                self.add_input(f"peak_{name}__{k}", 0.0, units=units, desc=f"largest {name} of case {k}")
                self.declare_partials(f"{name}_utilisation", f"peak_{name}__{k}")
                self.declare_partials(f"{name}_utilisation_per_case", f"peak_{name}__{k}", rows=[k], cols=[0])
        self.declare_partials(["tension_utilisation", "tension_utilisation_per_case"], "chain_diameter")
        if self.options["period_limit"] is not None:
            for dof in ("heave", "pitch"):
                self.add_input(f"natural_frequency_{dof}", 0.03, units="Hz", desc=f"{dof} natural frequency")
                self.add_output(f"{dof}_period_utilisation", 0.0, desc=f"period limit / {dof} natural period")
                partial = self.options["period_limit"]
                self.declare_partials(f"{dof}_period_utilisation", f"natural_frequency_{dof}", val=partial)

    def _limits(self, d: float) -> tuple[dict[str, float], float]:
        o = self.options
        mbl, slope = minimum_breaking_load(d, o["grade"])
        limits = {"tension": mbl / o["tension_safety_factor"], "offset": o["offset_limit"]}
        return limits | {"acc": o["acc_limit"], "pitch": o["pitch_limit"]}, slope / o["tension_safety_factor"]

    def compute(self, inputs, outputs):
        for loc in ("tower_base", "fairlead"):
            dff, limit = self.options["dff"][loc], inputs[f"damage_limit_{loc}"]
            outputs[f"fatigue_{loc}_utilisation"] = dff * inputs[f"lifetime_damage_{loc}"] / limit
        limits, _ = self._limits(inputs["chain_diameter"].item())
        for name, limit in limits.items():
            per_case = self._peaks(inputs, name) / limit
            outputs[f"{name}_utilisation_per_case"] = per_case
            outputs[f"{name}_utilisation"] = per_case.max()
        if self.options["period_limit"] is not None:
            for dof in ("heave", "pitch"):  # T_limit / T_n = T_limit f_n <= 1
                outputs[f"{dof}_period_utilisation"] = self.options["period_limit"] * inputs[f"natural_frequency_{dof}"]

    def _peaks(self, inputs, name: str) -> np.ndarray:
        return np.array([inputs[f"peak_{name}__{k}"].item() for k in range(self.options["n_cases"])])

    def compute_partials(self, inputs, partials):
        for loc in ("tower_base", "fairlead"):
            dff, limit = self.options["dff"][loc], inputs[f"damage_limit_{loc}"]
            partials[f"fatigue_{loc}_utilisation", f"lifetime_damage_{loc}"] = dff / limit
            damage = inputs[f"lifetime_damage_{loc}"]
            partials[f"fatigue_{loc}_utilisation", f"damage_limit_{loc}"] = -dff * damage / limit**2
        limits, slope = self._limits(inputs["chain_diameter"].item())
        for name, limit in limits.items():
            largest = int(np.argmax(np.real(self._peaks(inputs, name))))  # the maximum's slope: one-hot
            for k in range(self.options["n_cases"]):
                partials[f"{name}_utilisation_per_case", f"peak_{name}__{k}"] = 1.0 / limit
                partials[f"{name}_utilisation", f"peak_{name}__{k}"] = 1.0 / limit if k == largest else 0.0
        peaks = self._peaks(inputs, "tension")
        partials["tension_utilisation_per_case", "chain_diameter"] = -peaks * slope / limits["tension"] ** 2
        partials["tension_utilisation", "chain_diameter"] = -np.max(peaks) * slope / limits["tension"] ** 2
