"""MooringOptimizationGroup: line shape -> C1/C2 model of the rated case -> line cost and constraint quantities."""

from fowt_mdao import om
from fowt_mdao.components.line_design import MooringLineCost, MooringShape, RatedResponse


class MooringOptimizationGroup(om.Group):
    """The problem of Sec. 5 around a model group holding one (rated) case."""

    def initialize(self):
        self.options.declare("model", types=om.Group, recordable=False, desc="C1Group or C2Group with the rated case")
        self.options.declare("case_path", types=str, desc="path of the rated CaseGroup inside the model")
        self.options.declare("n_time", types=int, desc="time steps of the rated case")
        self.options.declare("anchor_z", types=float, desc="anchor height [m]")
        self.options.declare("mass_per_d2", types=float, desc="chain mass coefficient [kg/m/m^2]")
        self.options.declare("cost_per_kg", types=float, desc="chain cost rate [$/kg]")

    def setup(self):
        o = self.options
        self.add_subsystem("shape", MooringShape(anchor_z=o["anchor_z"]), promotes=["*"])
        self.add_subsystem("model", o["model"], promotes=["*"])
        self.add_subsystem(
            "cost", MooringLineCost(mass_per_d2=o["mass_per_d2"], cost_per_kg=o["cost_per_kg"]), promotes=["*"]
        )
        self.add_subsystem(
            "response",
            RatedResponse(n_time=o["n_time"]),
            promotes_inputs=["offset_limit", "tension_std_limit"],
            promotes_outputs=["*"],
        )
        for name in ("mean_surge", "surge_ts", "fairlead_tension_ts"):
            self.connect(f"{o['case_path']}.{name}", f"response.{name}")
