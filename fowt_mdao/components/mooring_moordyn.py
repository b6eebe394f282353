"""MooringTensionMoorDyn: the most loaded line's fairlead loads simulated by MoorDyn (``mooring_loads: moordyn``)."""

import numpy as np
import openmdao.api as om

from fowt_mdao.components.mooring_tension import MooringTensionQuasiStatic
from fowt_mdao.physics.mooring import most_loaded_line
from fowt_mdao.physics.physics_errors import MooringError


class MooringTensionMoorDyn(MooringTensionQuasiStatic):
    """Same inputs and outputs as :class:`MooringTensionQuasiStatic`, from a lumped-mass MoorDyn run.

    The line picked by the mean fairlead tensions is simulated with the platform motion record
    prescribed at its fairlead (:func:`~fowt_mdao.adapters.moordyn_sim.simulate_fairlead_loads`,
    20 segments, started from MoorDyn's own equilibrium at the first sample), so line drag and
    inertia are in the loads. This is the reference the mooring surrogate is trained on; it costs
    seconds to minutes per hour of record, where the quasi-static table costs milliseconds.
    MoorDyn failures (no initial equilibrium, a blow-up) are ``AnalysisError``.
    """

    DECLARES_PARTIALS = False  # exact totals through this component (optimize/problem.exact_totals)

    def initialize(self):
        super().initialize()
        self.options.declare("dt", types=float, desc="time step of the motion records [s]")
        self.options.declare("line_hydro", types=dict, desc="chain drag and added-mass coefficients (Table 11)")

    def declare_load_partials(self) -> None:
        """None: each motion sample would need its own simulation (the reference, not an optimiser's model)."""

    def compute_partials(self, inputs, partials):
        """No partials (see :meth:`declare_load_partials`)."""

    def compute(self, inputs, outputs):
        from fowt_mdao.adapters.moordyn_sim import simulate_fairlead_loads

        o = self.options
        layout = self.layout(inputs)
        motions = [inputs[name] for name in ("surge_ts", "heave_ts", "pitch_ts")]
        if not all(np.all(np.isfinite(m)) for m in motions):
            raise om.AnalysisError(f"{self.msginfo}: non-finite platform motions")
        line = most_loaded_line(inputs["fairlead_tension"], layout.headings_deg)
        time = np.arange(o["n_time"]) * o["dt"]
        try:
            loads = simulate_fairlead_loads(
                layout, o["water_depth"], o["rho"], o["g"], time, *motions, chain=o["line_hydro"], line=line
            )
        except MooringError as exc:
            raise om.AnalysisError(f"{self.msginfo}: {type(exc).__name__}: {exc}") from exc
        outputs["fairlead_tension_ts"] = loads.tension
        outputs["fairlead_fx_ts"] = loads.fx
        outputs["fairlead_fz_ts"] = loads.fz
