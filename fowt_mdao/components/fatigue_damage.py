"""FatigueDamage (per case) and LifetimeFatigue (per design): Eqs (17)-(24) with rainflow and spectral methods."""

import numpy as np

from fowt_mdao import om
from fowt_mdao.adapters.rainflow import rainflow_cycle_points
from fowt_mdao.physics.fatigue import SNCurve, cycle_sum_gradient, damage_equivalent_load, miner_damage
from fowt_mdao.physics.periodogram import periodogram, periodogram_gradient
from fowt_mdao.physics.spectral_fatigue import spectral_damage, spectral_damage_slopes
from fowt_mdao.physics.stresses import TubeSection, chain_stress, corroded_chain_diameter, tower_base_stress

LOCATIONS = ("tower_base", "fairlead")
SPECTRAL = ("dirlik", "tovo_benasciutti", "narrow_band")
#: location -> its DEL output and the load series its stress is computed from
_LOADS = {
    "tower_base": ("del_tower_base_my", "tower_base_my_ts"),
    "fairlead": ("del_fairlead_tension", "fairlead_tension_ts"),
}


class FatigueDamage(om.ExplicitComponent):
    """Hotspot stress series, rainflow damage x R_mu and DELs, and spectral damage, for one 1 h condition."""

    def initialize(self):
        self.options.declare("n_time", types=int, desc="samples per record")
        self.options.declare("n_tower", types=int, desc="number of tower stations")
        self.options.declare("dt", types=float, desc="time step [s]")
        self.options.declare("curves", types=dict, desc="location -> SNCurve")
        self.options.declare("r_mu", types=float, desc="wave-directionality factor R_mu (Eq. 1)")
        self.options.declare("scf", types=float, desc="tower-base hotspot stress concentration factor")
        self.options.declare("corrosion_allowance", types=float, desc="chain diameter lost over the life [m]")
        self.options.declare("half_cycles", types=str, desc="rainflow residual handling: half | full | discard")
        self.options.declare("del_reference_cycles", types=float, desc="DEL reference cycles per record")
        self.options.declare("g", types=float, desc="gravity [m/s^2]")

    def setup(self):
        nt = self.options["n_time"]
        self.add_input("tower_base_my_ts", np.zeros(nt), units="N*m", desc="tower-base fore-aft moment")
        self.add_input("fairlead_tension_ts", np.zeros(nt), units="N", desc="upwind fairlead tension")
        self.add_input("mean_pitch", 0.0, units="rad", desc="mean platform pitch")
        nw = self.options["n_tower"]
        self.add_input("tower_outer_diameter", np.ones(nw), units="m", desc="tower outer diameters (base first)")
        self.add_input("tower_wall_thickness", np.full(nw, 0.01), units="m", desc="tower wall thicknesses")
        self.add_input("tower_mass", 0.0, units="kg", desc="tower mass (weight above the tower base)")
        self.add_input("rna_mass", 0.0, units="kg", desc="RNA mass")
        self.add_input("chain_diameter", 0.07, units="m", desc="nominal chain diameter")
        self.add_output("tower_base_stress_ts", np.zeros(nt), units="MPa", desc="tower-base hotspot stress (Eqs 21-24)")
        self.add_output("fairlead_stress_ts", np.zeros(nt), units="MPa", desc="chain nominal stress, corroded (Eq. 20)")
        for loc in LOCATIONS:
            self.add_output(f"damage_1h_{loc}", 0.0, desc=f"{loc} rainflow damage of the record x R_mu (Eq. 17)")
            for method in SPECTRAL:
                self.add_output(f"damage_1h_{loc}_{method}", 0.0, desc=f"{loc} {method} spectral damage x R_mu")
        self.add_output("del_tower_base_my", 0.0, units="N*m", desc="damage-equivalent tower-base moment range")
        self.add_output("del_fairlead_tension", 0.0, units="N", desc="damage-equivalent fairlead tension range")
        # Analytic: the stresses are linear in the series; a rainflow count's damage moves with each
        # cycle's two end samples (physics/fatigue.cycle_sum_gradient); a spectral damage with the
        # periodogram's moments (physics/spectral_fatigue.spectral_damage_slopes). A constant
        # offset (the weight above the tower base) moves no range and no PSD bin.
        diagonal, first = np.arange(nt), np.zeros(nt, int)
        self.declare_partials("tower_base_stress_ts", "tower_base_my_ts", rows=diagonal, cols=diagonal)
        self.declare_partials("tower_base_stress_ts", ["mean_pitch", "tower_mass", "rna_mass"])
        damages = {loc: [f"damage_1h_{loc}"] + [f"damage_1h_{loc}_{m}" for m in SPECTRAL] for loc in LOCATIONS}
        for name in ("tower_outer_diameter", "tower_wall_thickness"):  # the base station alone
            self.declare_partials("tower_base_stress_ts", name, rows=diagonal, cols=first)
            self.declare_partials(damages["tower_base"], name, rows=[0], cols=[0])
        self.declare_partials("fairlead_stress_ts", "fairlead_tension_ts", rows=diagonal, cols=diagonal)
        self.declare_partials(["fairlead_stress_ts", *damages["fairlead"]], "chain_diameter")
        self.declare_partials([*damages["tower_base"], "del_tower_base_my"], "tower_base_my_ts")
        self.declare_partials([*damages["fairlead"], "del_fairlead_tension"], "fairlead_tension_ts")

    def _section(self, inputs) -> TubeSection:
        return TubeSection(inputs["tower_outer_diameter"][0], inputs["tower_wall_thickness"][0])

    def compute_partials(self, inputs, partials):
        o = self.options
        my, tension = inputs["tower_base_my_ts"], inputs["fairlead_tension_ts"]
        pitch, mass = inputs["mean_pitch"].item(), inputs["tower_mass"].item() + inputs["rna_mass"].item()
        section = self._section(inputs)
        # tower base: sigma = SCF (r My / I - M g cos(p) / A) [MPa]
        bend = o["scf"] * 0.5 * section.diameter / section.second_moment / 1e6
        partials["tower_base_stress_ts", "tower_base_my_ts"] = np.full(my.size, bend)
        partials["tower_base_stress_ts", "mean_pitch"] = o["scf"] * mass * o["g"] * np.sin(pitch) / section.area / 1e6
        partials["tower_base_stress_ts", "tower_mass"] = -o["scf"] * o["g"] * np.cos(pitch) / section.area / 1e6
        partials["tower_base_stress_ts", "rna_mass"] = partials["tower_base_stress_ts", "tower_mass"]
        h = 1e-30
        damage, grad = self._rainflow(my * bend, o["curves"]["tower_base"])
        spectral, spectral_grads = self._spectral(my * bend, o["curves"]["tower_base"], "tower_base")
        for k, name in enumerate(("tower_outer_diameter", "tower_wall_thickness")):
            d, t = complex(section.diameter), complex(section.thickness)
            step = TubeSection(d + 1j * h, t) if k == 0 else TubeSection(d, t + 1j * h)
            sigma = tower_base_stress(my, step, mass, pitch, o["g"], o["scf"]) / 1e6
            partials["tower_base_stress_ts", name] = sigma.imag / h
            bend_step = (o["scf"] * 0.5 * step.diameter / step.second_moment / 1e6).imag / h
            # ranges (and the PSD's square root) scale with the bending factor: D ~ bend^m
            for key, value in spectral.items():
                partials[key, name] = o["curves"]["tower_base"].m * value / bend * bend_step
            partials["damage_1h_tower_base", name] = o["curves"]["tower_base"].m * damage / bend * bend_step
        # tower-base damage and DEL against the moment series
        partials["damage_1h_tower_base", "tower_base_my_ts"] = grad * bend
        for key, value in spectral_grads.items():
            partials[key, "tower_base_my_ts"] = value * bend
        partials["del_tower_base_my", "tower_base_my_ts"] = self._del_gradient(my, o["curves"]["tower_base"].m)
        # fairlead: sigma = T / area(d - corrosion) [MPa]
        d_c = corroded_chain_diameter(inputs["chain_diameter"].item(), o["corrosion_allowance"], 1.0)
        area_inv = 1.0 / (2.0 * np.pi * d_c**2 / 4.0) / 1e6
        partials["fairlead_stress_ts", "fairlead_tension_ts"] = np.full(tension.size, area_inv)
        partials["fairlead_stress_ts", "chain_diameter"] = -2.0 * tension * area_inv / d_c
        damage, grad = self._rainflow(tension * area_inv, o["curves"]["fairlead"])
        partials["damage_1h_fairlead", "fairlead_tension_ts"] = grad * area_inv
        partials["damage_1h_fairlead", "chain_diameter"] = -o["curves"]["fairlead"].m * damage * 2.0 / d_c
        spectral, spectral_grads = self._spectral(tension * area_inv, o["curves"]["fairlead"], "fairlead")
        for key, value in spectral.items():
            partials[key, "fairlead_tension_ts"] = spectral_grads[key] * area_inv
            partials[key, "chain_diameter"] = -o["curves"]["fairlead"].m * value * 2.0 / d_c
        partials["del_fairlead_tension", "fairlead_tension_ts"] = self._del_gradient(tension, o["curves"]["fairlead"].m)

    def _rainflow(self, stress: np.ndarray, curve: SNCurve) -> tuple[float, np.ndarray]:
        """Rainflow damage x R_mu of a stress series [MPa] and its gradient in the samples."""
        starts, ends, counts = rainflow_cycle_points(stress, self.options["half_cycles"])
        total, grad = cycle_sum_gradient(stress, starts, ends, counts, curve.m)
        scale = self.options["r_mu"] / curve.a
        return total * scale, grad * scale

    def _spectral(self, stress: np.ndarray, curve: SNCurve, loc: str) -> tuple[dict, dict]:
        """Spectral damages x R_mu of a stress series [MPa] (up to a constant) and their gradients."""
        o = self.options
        freq, psd = periodogram(stress, o["dt"])
        duration = o["n_time"] * o["dt"]
        values = spectral_damage(freq, psd, curve, duration)
        slopes = spectral_damage_slopes(freq, psd, curve, duration)
        damages, grads = {}, {}
        for method in SPECTRAL:
            key = f"damage_1h_{loc}_{method}"
            damages[key] = values[method] * o["r_mu"]
            grads[key] = periodogram_gradient(stress, o["dt"], slopes[method]) * o["r_mu"]
        return damages, grads

    def _del_gradient(self, series: np.ndarray, m: float) -> np.ndarray:
        """D DEL / d samples: DEL = (sum n S^m / n_ref)^(1/m)."""
        starts, ends, counts = rainflow_cycle_points(series, self.options["half_cycles"])
        total, grad = cycle_sum_gradient(series, starts, ends, counts, m)
        if total == 0.0:
            return np.zeros(series.size)
        n_ref = self.options["del_reference_cycles"]
        return (total / n_ref) ** (1.0 / m - 1.0) * grad / (m * n_ref)

    def compute(self, inputs, outputs):
        o = self.options
        section = TubeSection(inputs["tower_outer_diameter"][0], inputs["tower_wall_thickness"][0])
        mass_above = inputs["tower_mass"].item() + inputs["rna_mass"].item()
        stress = {
            "tower_base": tower_base_stress(
                inputs["tower_base_my_ts"], section, mass_above, inputs["mean_pitch"].item(), o["g"], o["scf"]
            )
            / 1e6,
            "fairlead": chain_stress(
                inputs["fairlead_tension_ts"],
                corroded_chain_diameter(inputs["chain_diameter"].item(), o["corrosion_allowance"], 1.0),
            )
            / 1e6,
        }
        duration = o["n_time"] * o["dt"]
        for loc in LOCATIONS:
            curve: SNCurve = o["curves"][loc]
            # each stress is affine in its load series, so one rainflow count of the load gives the
            # cycles of both: the damage's stress ranges and the DEL's load ranges at the same samples
            del_name, load_name = _LOADS[loc]
            load = np.asarray(inputs[load_name])
            starts, ends, counts = rainflow_cycle_points(load, o["half_cycles"])
            ranges = np.abs(stress[loc][ends] - stress[loc][starts])
            outputs[f"damage_1h_{loc}"] = miner_damage(ranges, counts, curve) * o["r_mu"]
            load_ranges = np.abs(load[ends] - load[starts])
            outputs[del_name] = damage_equivalent_load(load_ranges, counts, curve.m, o["del_reference_cycles"])
            freq, psd = periodogram(stress[loc], o["dt"])
            spectral = spectral_damage(freq, psd, curve, duration)
            for method in SPECTRAL:
                outputs[f"damage_1h_{loc}_{method}"] = spectral[method] * o["r_mu"]
        outputs["tower_base_stress_ts"] = stress["tower_base"]
        outputs["fairlead_stress_ts"] = stress["fairlead"]


class LifetimeFatigue(om.ExplicitComponent):
    """Eq. (18): lifetime damage = design life [h] x sum over fatigue cases of p x D_1h."""

    def initialize(self):
        self.options.declare("probabilities", types=dict, desc="fatigue case id -> probability")
        self.options.declare("design_life_hours", types=float, desc="design life [h]")

    def setup(self):
        for tag in self.options["probabilities"]:
            for loc in LOCATIONS:
                for suffix in ("",) + tuple(f"_{m}" for m in SPECTRAL):
                    self.add_input(f"damage_1h_{loc}{suffix}__{tag}", 0.0, desc=f"1 h damage of case {tag}")
        for loc in LOCATIONS:
            self.add_output(f"lifetime_damage_{loc}", 0.0, desc=f"{loc} lifetime rainflow damage (Eq. 18)")
            for method in SPECTRAL:
                self.add_output(f"lifetime_damage_{loc}_{method}", 0.0, desc=f"{loc} lifetime {method} damage")
        hours = self.options["design_life_hours"]
        for tag, p in self.options["probabilities"].items():  # linear: constant partials
            for loc in LOCATIONS:
                for suffix in ("",) + tuple(f"_{m}" for m in SPECTRAL):
                    self.declare_partials(
                        f"lifetime_damage_{loc}{suffix}", f"damage_1h_{loc}{suffix}__{tag}", val=hours * p
                    )

    def compute(self, inputs, outputs):
        hours = self.options["design_life_hours"]
        for loc in LOCATIONS:
            for suffix in ("",) + tuple(f"_{m}" for m in SPECTRAL):
                total = sum(
                    p * inputs[f"damage_1h_{loc}{suffix}__{tag}"].item()
                    for tag, p in self.options["probabilities"].items()
                )
                outputs[f"lifetime_damage_{loc}{suffix}"] = hours * total
