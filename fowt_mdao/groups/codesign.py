"""CodesignGroup: hull and line geometry -> floating mass -> C1/C2 over the load cases -> cost and limit states."""

from fowt_mdao import om
from fowt_mdao.components._dof import ALL_PAIRS, entry_name
from fowt_mdao.components.codesign import HullStations, LimitStates, SeriesPeak, SystemCost
from fowt_mdao.components.line_design import MooringLineCost, MooringShape
from fowt_mdao.components.mooring_statics import MOORING_GEOMETRY, MooringStatics
from fowt_mdao.components.natural_frequencies import NaturalFrequencies
from fowt_mdao.components.spar_mass import SparMass

#: limit-state quantity -> (record of a case, absolute peak, units)
PEAK_RECORDS = {
    "offset": ("surge_ts", True, "m"),
    "tension": ("fairlead_tension_ts", False, "N"),
    "acc": ("nacelle_acc_ts", True, "m/s**2"),
    "pitch": ("pitch_ts", True, "rad"),
}


class CodesignGroup(om.Group):
    """Spar and mooring co-design around a model group holding the load cases (with lifetime fatigue).

    The hull's draft and radii and the four line variables of Sec. 5 are the inputs an optimiser
    drives; the platform's mass, CG and inertia come from :class:`SparMass` (ballast floating the
    system at its draft, with the lines' still-water vertical load from a MoorPy statics at zero
    offset), and the limit states from the cases' records.
    """

    def initialize(self):
        self.options.declare("model", types=om.Group, recordable=False, desc="C1Group or C2Group with the cases")
        self.options.declare("case_paths", types=list, desc="paths of the CaseGroups inside the model")
        self.options.declare("n_time", types=int, desc="time steps per case")
        self.options.declare("n_hull", types=int, desc="hull stations")
        self.options.declare("mass", types=dict, desc="SparMass options except n_hull")
        self.options.declare("statics", types=dict, desc="MooringStatics options (still water)")
        self.options.declare("anchor_z", types=float, desc="anchor height [m]")
        self.options.declare("mass_per_d2", types=float, desc="chain mass coefficient [kg/m/m^2]")
        self.options.declare("cost", types=dict, desc="SystemCost options")
        self.options.declare("limits", types=dict, desc="LimitStates options except n_cases")
        self.options.declare("n_bem", types=int, desc="BEM frequencies (natural periods, if limited)")

    def setup(self):
        o = self.options
        self.add_subsystem("hull", HullStations(n_hull=o["n_hull"]), promotes=["*"])
        self.add_subsystem("shape", MooringShape(anchor_z=o["anchor_z"]), promotes=["*"])
        self.add_subsystem(
            "still_water",
            MooringStatics(**o["statics"]),
            promotes_inputs=MOORING_GEOMETRY,
            promotes_outputs=[("mooring_force_heave", "still_water_mooring_force_heave")],
        )
        self.add_subsystem("mass", SparMass(n_hull=o["n_hull"], **o["mass"]), promotes=["*"])
        self.add_subsystem("model", o["model"], promotes=["*"])
        self.add_subsystem(
            "line_cost",
            MooringLineCost(mass_per_d2=o["mass_per_d2"], cost_per_kg=o["cost"]["chain_usd_per_kg"]),
            promotes=["*"],
        )
        self.add_subsystem("cost", SystemCost(**o["cost"]), promotes=["*"])
        for k, path in enumerate(o["case_paths"]):
            for quantity, (record, absolute, units) in PEAK_RECORDS.items():
                name = f"peak_{quantity}_{k}"
                self.add_subsystem(name, SeriesPeak(n_time=o["n_time"], absolute=absolute, units=units))
                self.connect(f"{path}.{record}", f"{name}.series")
                self.connect(f"{name}.peak", f"limits.peak_{quantity}__{k}")
        if o["limits"].get("period_limit") is not None:
            # still water: the system's mass, A(omega), restoring and the zero-offset mooring stiffness
            stiffness = [entry_name("k_moor", i, j) for i, j in ALL_PAIRS]
            bem = ["bem_omega", "A*", "B*", "X*", "m11", "m15", "m33", "m55", "c33", "c55_total"]
            eigen = NaturalFrequencies(n_bem=o["n_bem"])
            self.add_subsystem("eigen", eigen, promotes_inputs=bem, promotes_outputs=["*"])
            for name in stiffness:
                self.connect(f"still_water.{name}", f"eigen.{name}")
        self.add_subsystem("limits", LimitStates(n_cases=len(o["case_paths"]), **o["limits"]))
        promoted = ["chain_diameter", "lifetime_damage_*", "damage_limit_*", "*_utilisation", "*_utilisation_per_case"]
        if o["limits"].get("period_limit") is not None:
            promoted.append("natural_frequency_*")
        self.promotes("limits", any=promoted)
