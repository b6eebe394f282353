"""MooringTensionSurrogate: the C2 time-domain fairlead loads from the windowed network (Sec. 4.2)."""

import warnings

import numpy as np
import openmdao.api as om

from fowt_mdao.components.mooring_tension import MooringTensionQuasiStatic
from fowt_mdao.physics.mooring import line_fairlead_motion, most_loaded_line
from fowt_mdao.surrogates.errors import SurrogateDomainError
from fowt_mdao.surrogates.mooring_surrogate import MooringPredictor
from fowt_mdao.surrogates.mooring_windows import layout_scalars


class MooringTensionSurrogate(MooringTensionQuasiStatic):
    """Same inputs and outputs as :class:`MooringTensionQuasiStatic`, predicted by the mooring surrogate.

    The most loaded line's fairlead motion x_F(t), z_F(t) in its own vertical plane and the line
    scalars (d, l, z, R) go through the trained network, which returns F_x(t), F_z(t) with the
    line's dynamics (drag, inertia) that the quasi-static table lacks; a residual model's output is
    added to this component's quasi-static loads. Line geometry outside the training DOE is an
    ``AnalysisError``, or with ``fallback='quasi-static'`` a warning and the quasi-static loads.
    """

    def initialize(self):
        super().initialize()
        self.options.declare("model_path", desc="trained mooring surrogate file (.npz)")
        self.options.declare("dt", types=float, desc="time step of the motion records [s]")
        self.options.declare(
            "fallback", default="none", values=("none", "quasi-static"), desc="action outside the training domain"
        )

    def setup(self):
        super().setup()  # the quasi-static component's contract
        self._surrogate = MooringPredictor.load(self.options["model_path"])

    def compute(self, inputs, outputs):
        layout = self.layout(inputs)
        motions = [inputs[name] for name in ("surge_ts", "heave_ts", "pitch_ts")]
        if not all(np.all(np.isfinite(m)) for m in motions):
            raise om.AnalysisError(f"{self.msginfo}: non-finite platform motions")
        scalars = layout_scalars(layout)
        try:
            self._surrogate.check_domain(scalars)
        except SurrogateDomainError as exc:
            if self.options["fallback"] != "quasi-static":
                raise om.AnalysisError(f"{self.msginfo}: {exc}") from exc
            warnings.warn(f"{exc}; falling back to the quasi-static mooring loads", stacklevel=2)
            super().compute(inputs, outputs)
            return
        baseline = None
        if self._surrogate.target == "residual":
            super().compute(inputs, outputs)  # quasi-static loads: the residual's baseline
            baseline = (outputs["fairlead_fx_ts"].copy(), outputs["fairlead_fz_ts"].copy())
        line = most_loaded_line(inputs["fairlead_tension"], layout.headings_deg)
        x_f, z_f = line_fairlead_motion(layout, *motions, line)
        fx, fz = self._surrogate.predict(layout, x_f, z_f, self.options["dt"], baseline)
        outputs["fairlead_fx_ts"] = fx
        outputs["fairlead_fz_ts"] = fz
        outputs["fairlead_tension_ts"] = np.hypot(fx, fz)
