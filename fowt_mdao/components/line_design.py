"""Components of the mooring optimisation (Sec. 5): line shape, line cost, rated-case response."""

import numpy as np

from fowt_mdao import om
from fowt_mdao.physics.mooring_design import chain_mass, line_length, line_length_gradient


class MooringShape(om.ExplicitComponent):
    """Fairlead height and unstretched line length from alpha_moor and the fairlead depth ratio z_F / T."""

    def initialize(self):
        self.options.declare("anchor_z", types=float, desc="anchor height (negative) [m]")

    def setup(self):
        self.add_input("draft", 120.0, units="m", desc="platform draft T")
        self.add_input("alpha_moor", 0.5, desc="line-shape parameter: 0 shortest, 1 longest feasible length")
        self.add_input("fairlead_depth_ratio", 0.5, desc="fairlead depth below the waterline over the draft")
        self.add_input("anchor_radius", 800.0, units="m", desc="anchor radius from the spar axis")
        self.add_input("fairlead_radius", 5.0, units="m", desc="fairlead radius from the spar axis")
        self.add_output("fairlead_z", -70.0, units="m", desc="fairlead height (negative below the waterline)")
        self.add_output("line_length", 900.0, units="m", desc="unstretched line length")

    def setup_partials(self):
        self.declare_partials("fairlead_z", ["fairlead_depth_ratio", "draft"])
        self.declare_partials("line_length", "*")

    def _geometry(self, inputs) -> tuple[float, float, float]:
        z_f = -inputs["fairlead_depth_ratio"].item() * inputs["draft"].item()
        span = inputs["anchor_radius"].item() - inputs["fairlead_radius"].item()
        return z_f, span, z_f - self.options["anchor_z"]

    def compute(self, inputs, outputs):
        z_f, span, height = self._geometry(inputs)
        outputs["fairlead_z"] = z_f
        outputs["line_length"] = line_length(inputs["alpha_moor"].item(), span, height)

    def compute_partials(self, inputs, partials):
        _, span, height = self._geometry(inputs)
        ratio, draft = inputs["fairlead_depth_ratio"].item(), inputs["draft"].item()
        d_alpha, d_span, d_height = line_length_gradient(inputs["alpha_moor"].item(), span, height)
        partials["fairlead_z", "fairlead_depth_ratio"] = -draft
        partials["fairlead_z", "draft"] = -ratio
        partials["line_length", "alpha_moor"] = d_alpha
        partials["line_length", "anchor_radius"] = d_span
        partials["line_length", "fairlead_radius"] = -d_span
        partials["line_length", "fairlead_depth_ratio"] = -d_height * draft
        partials["line_length", "draft"] = -d_height * ratio


class MooringLineCost(om.ExplicitComponent):
    """Chain mass and material cost of one line (the objective of Sec. 5)."""

    def initialize(self):
        self.options.declare("mass_per_d2", types=float, desc="chain mass coefficient m2 [kg/m/m^2]")
        self.options.declare("cost_per_kg", types=float, desc="chain cost rate [$/kg]")

    def setup(self):
        self.add_input("chain_diameter", 0.07, units="m", desc="nominal chain diameter")
        self.add_input("line_length", 900.0, units="m", desc="unstretched line length")
        self.add_output("line_mass", 1e5, units="kg", desc="chain mass of one line")
        self.add_output("line_cost", 1e5, units="USD", desc="material cost of one line")

    def setup_partials(self):
        self.declare_partials("*", "*")

    def compute(self, inputs, outputs):
        m = chain_mass(inputs["chain_diameter"].item(), inputs["line_length"].item(), self.options["mass_per_d2"])
        outputs["line_mass"] = m
        outputs["line_cost"] = m * self.options["cost_per_kg"]

    def compute_partials(self, inputs, partials):
        d, length, m2 = inputs["chain_diameter"].item(), inputs["line_length"].item(), self.options["mass_per_d2"]
        for out, scale in (("line_mass", 1.0), ("line_cost", self.options["cost_per_kg"])):
            partials[out, "chain_diameter"] = scale * 2.0 * m2 * d * length
            partials[out, "line_length"] = scale * m2 * d**2


class RatedResponse(om.ExplicitComponent):
    """Constraint quantities of the rated case: maximum offset (mean + std surge) and tension std.

    ``*_ratio`` outputs divide by limits given as inputs (the reference design's values), so the
    constraints read ``ratio <= 1`` whatever the limits are.
    """

    def initialize(self):
        self.options.declare("n_time", types=int, desc="number of time steps")

    def setup(self):
        nt = self.options["n_time"]
        self.add_input("mean_surge", 0.0, units="m", desc="mean surge at static equilibrium")
        self.add_input("surge_ts", np.zeros(nt), units="m", desc="platform surge time series")
        self.add_input("fairlead_tension_ts", np.zeros(nt), units="N", desc="upwind-line fairlead tension")
        self.add_input("offset_limit", 1.0, units="m", desc="allowed mean + std offset")
        self.add_input("tension_std_limit", 1.0, units="N", desc="allowed tension standard deviation")
        self.add_output("max_offset", 0.0, units="m", desc="mean + standard deviation of the surge offset")
        self.add_output("tension_mean", 0.0, units="N", desc="mean upwind-line fairlead tension")
        self.add_output("tension_std", 0.0, units="N", desc="standard deviation of the upwind-line tension")
        self.add_output("offset_ratio", 0.0, desc="max_offset / offset_limit (constraint <= 1)")
        self.add_output("tension_std_ratio", 0.0, desc="tension_std / tension_std_limit (constraint <= 1)")

    def setup_partials(self):
        self.declare_partials("max_offset", ["mean_surge", "surge_ts"])
        self.declare_partials("tension_mean", "fairlead_tension_ts")
        self.declare_partials("tension_std", "fairlead_tension_ts")
        self.declare_partials("offset_ratio", ["mean_surge", "surge_ts", "offset_limit"])
        self.declare_partials("tension_std_ratio", ["fairlead_tension_ts", "tension_std_limit"])

    def compute(self, inputs, outputs):
        surge, tension = inputs["surge_ts"], inputs["fairlead_tension_ts"]
        outputs["max_offset"] = inputs["mean_surge"] + surge.std()
        outputs["tension_mean"] = tension.mean()
        outputs["tension_std"] = tension.std()
        outputs["offset_ratio"] = outputs["max_offset"] / inputs["offset_limit"]
        outputs["tension_std_ratio"] = outputs["tension_std"] / inputs["tension_std_limit"]

    def compute_partials(self, inputs, partials):
        n = self.options["n_time"]
        d_std = {}
        for name in ("surge_ts", "fairlead_tension_ts"):
            x = inputs[name]
            s = x.std()
            d_std[name] = (x - x.mean()) / (n * s) if s > 0 else np.zeros(n)
        lim_x, lim_t = inputs["offset_limit"].item(), inputs["tension_std_limit"].item()
        offset = inputs["mean_surge"].item() + inputs["surge_ts"].std()
        partials["max_offset", "mean_surge"] = 1.0
        partials["max_offset", "surge_ts"] = d_std["surge_ts"]
        partials["tension_mean", "fairlead_tension_ts"] = np.full(n, 1.0 / n)
        partials["tension_std", "fairlead_tension_ts"] = d_std["fairlead_tension_ts"]
        partials["offset_ratio", "mean_surge"] = 1.0 / lim_x
        partials["offset_ratio", "surge_ts"] = d_std["surge_ts"] / lim_x
        partials["offset_ratio", "offset_limit"] = -offset / lim_x**2
        partials["tension_std_ratio", "fairlead_tension_ts"] = d_std["fairlead_tension_ts"] / lim_t
        partials["tension_std_ratio", "tension_std_limit"] = -inputs["fairlead_tension_ts"].std() / lim_t**2
