"""CaseGroup: one environmental condition from statics to time-domain loads."""

from fowt_mdao import om
from fowt_mdao.components.dynamics import FrequencyDomainDynamics, ViscousDamping
from fowt_mdao.components.fatigue_damage import FatigueDamage
from fowt_mdao.components.mooring_statics import STATICS_PARTIALS
from fowt_mdao.components.time_synthesis import TimeSeries
from fowt_mdao.components.tower_base_loads import TowerBaseLoads
from fowt_mdao.groups.statics import StaticsGroup
from fowt_mdao.registry import mooring_loads_component


class CaseGroup(om.Group):
    """Statics cycle, Borgman damping, frequency-domain response, time series, fairlead and tower-base loads."""

    def initialize(self):
        self.options.declare("mooring", types=dict, desc="MooringStatics options")
        self.options.declare(
            "aero", default=None, allow_none=True, recordable=False, desc="AeroLookup options (wind cases)"
        )
        self.options.declare("dynamics", types=dict, desc="ViscousDamping and FrequencyDomainDynamics options")
        self.options.declare("time_series", types=dict, desc="TimeSeries options")
        self.options.declare("tower", types=dict, desc="TowerBaseLoads options")
        self.options.declare("fatigue", default=None, allow_none=True, desc="FatigueDamage options (evaluate)")
        self.options.declare("bounds", types=dict, default={}, desc="bounds of the mean offsets (StaticsGroup)")
        self.options.declare(
            "statics_partials", default="full", values=STATICS_PARTIALS, desc="MooringStatics' declared partials"
        )
        self.options.declare(
            "mooring_loads",
            types=dict,
            default={"method": "quasi-static"},
            desc="time-domain fairlead loads: method and the surrogate's options (model_path, fallback, dt)",
        )

    def setup(self):
        o = self.options
        self.add_subsystem(
            "statics",
            StaticsGroup(mooring=o["mooring"], aero=o["aero"], bounds=o["bounds"], partials=o["statics_partials"]),
            promotes=["*"],
        )
        self.add_subsystem("viscous", ViscousDamping(**o["dynamics"]), promotes=["*"])
        self.add_subsystem("dynamics", FrequencyDomainDynamics(**o["dynamics"]), promotes=["*"])
        self.add_subsystem("time_series", TimeSeries(**o["time_series"]), promotes=["*"])
        n_time = o["time_series"]["grid"].n_time
        loads = dict(o["mooring_loads"])
        tension = mooring_loads_component(loads.pop("method"))
        self.add_subsystem("mooring_tension", tension(n_time=n_time, **o["mooring"], **loads), promotes=["*"])
        self.add_subsystem("tower_loads", TowerBaseLoads(n_time=n_time, **o["tower"]), promotes=["*"])
        if o["fatigue"] is not None:
            self.add_subsystem("fatigue", FatigueDamage(n_time=n_time, **o["fatigue"]), promotes=["*"])
