"""MooringTensionSurrogate: the C2 time-domain fairlead loads from the windowed network (Sec. 4.2)."""

import numpy as np
import openmdao.api as om

from fowt_mdao.components.mooring_tension import MooringTensionQuasiStatic
from fowt_mdao.physics.mooring import line_fairlead_motion, most_loaded_line
from fowt_mdao.registry import MOORING_FALLBACKS
from fowt_mdao.surrogates.errors import SurrogateDomainError
from fowt_mdao.surrogates.mooring_surrogate import MooringPredictor, surrogate_fairlead_loads


class MooringTensionSurrogate(MooringTensionQuasiStatic):
    """Same inputs and outputs as :class:`MooringTensionQuasiStatic`, predicted by the mooring surrogate.

    The most loaded line's fairlead motion x_F(t), z_F(t) in its own vertical plane and the line
    scalars (d, l, z, R) go through the trained network, which returns F_x(t), F_z(t) with the
    line's dynamics (drag, inertia) that the quasi-static table lacks; a residual model's output is
    added to this component's quasi-static loads. Line geometry outside the training DOE is an
    ``AnalysisError``, or with ``fallback='quasi-static'`` a warning and the quasi-static loads.
    """

    DECLARES_PARTIALS = False  # exact totals through this component (optimize/problem.exact_totals)

    def initialize(self):
        super().initialize()
        self.options.declare("model_path", desc="trained mooring surrogate file (.npz)")
        self.options.declare("dt", types=float, desc="time step of the motion records [s]")
        self.options.declare(
            "fallback", default="none", values=MOORING_FALLBACKS, desc="action outside the training domain"
        )

    def setup(self):
        super().setup()  # the quasi-static component's contract
        self._surrogate = MooringPredictor.load(self.options["model_path"])

    def declare_load_partials(self) -> None:
        """None yet: the windowed network's products with motion records are still to be written."""

    def compute_partials(self, inputs, partials):
        """No partials (see :meth:`declare_load_partials`)."""

    def compute(self, inputs, outputs):
        layout = self.layout(inputs)
        motions = [inputs[name] for name in ("surge_ts", "heave_ts", "pitch_ts")]
        if not all(np.all(np.isfinite(m)) for m in motions):
            raise om.AnalysisError(f"{self.msginfo}: non-finite platform motions")

        def quasi_static():
            super(MooringTensionSurrogate, self).compute(inputs, outputs)
            return tuple(outputs[f"fairlead_{k}_ts"].copy() for k in ("tension", "fx", "fz"))

        line = most_loaded_line(inputs["fairlead_tension"], layout.headings_deg)
        x_f, z_f = line_fairlead_motion(layout, *motions, line)
        try:
            loads = surrogate_fairlead_loads(
                self._surrogate, layout, x_f, z_f, self.options["dt"], quasi_static, self.options["fallback"]
            )
        except SurrogateDomainError as exc:
            raise om.AnalysisError(f"{self.msginfo}: {exc}") from exc
        for key, value in zip(("tension", "fx", "fz"), loads, strict=True):
            outputs[f"fairlead_{key}_ts"] = value
