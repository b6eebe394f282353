"""MooringTensionSurrogate: the C2 time-domain fairlead loads from the windowed network (Sec. 4.2)."""

import numpy as np
import openmdao.api as om

from fowt_mdao.components.mooring_statics import MOORING_GEOMETRY
from fowt_mdao.components.mooring_tension import (
    LOAD_INPUTS,
    LOAD_OUTPUTS,
    MOTIONS,
    MooringTensionQuasiStatic,
    motion_slopes,
)
from fowt_mdao.physics.mooring import line_fairlead_motion, most_loaded_line
from fowt_mdao.registry import MOORING_FALLBACKS
from fowt_mdao.surrogates.domain_errors import SurrogateDomainError
from fowt_mdao.surrogates.mooring_surrogate import MooringPredictor, surrogate_fairlead_loads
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
            "fallback", default="none", values=MOORING_FALLBACKS, desc="action outside the training domain"
        )

    def setup(self):
        super().setup()  # the quasi-static component's contract
        self._surrogate = MooringPredictor.load(self.options["model_path"])

    def declare_load_partials(self) -> None:
        """None: the component is matrix-free (:meth:`compute_jacvec_product`)."""
        self._linear: dict | None = None

    def compute_partials(self, inputs, partials):
        """None: see :meth:`compute_jacvec_product`."""

    def compute_jacvec_product(self, inputs, d_inputs, d_outputs, mode):
        """Products with the motion records (exact through the network) and the geometry (central differences).

        The motions reach the network through the fairlead's path x_F, z_F (sample by sample), the
        resampling, the windows and the network (:meth:`MooringPredictor.network_product`); a
        residual model adds the quasi-static table's slopes, and T = hypot(F_x, F_z). Outside the
        domain with the quasi-static fallback the products are the table's. The five geometry
        columns are central differences of the whole component, computed once per linearisation.
        """
        lin = self._linearise(inputs)
        if mode == "fwd":
            dm = [d_inputs[m] if m in d_inputs else 0.0 for m in MOTIONS]
            d = self._motion_tangent(lin, dm)
            for g in MOORING_GEOMETRY:
                if g in d_inputs:
                    for k in range(3):
                        d[k] = d[k] + lin["geometry"][g][k] * d_inputs[g].item()
            for k, key in enumerate(LOAD_OUTPUTS):
                if key in d_outputs:
                    d_outputs[key] += d[k]
            return
        n = self.options["n_time"]
        bar = [d_outputs[k] if k in d_outputs else np.zeros(n) for k in LOAD_OUTPUTS]
        for m, value in zip(MOTIONS, self._motion_adjoint(lin, bar), strict=True):
            if m in d_inputs:
                d_inputs[m] += value
        for g in MOORING_GEOMETRY:
            if g in d_inputs:
                d_inputs[g] += sum(np.dot(lin["geometry"][g][k], bar[k]) for k in range(3))

    def _motion_tangent(self, lin: dict, dm: list) -> list[np.ndarray]:
        qs = lin["table"]
        if lin["network"] is None:  # the quasi-static fallback
            return [sum(qs[k, m] * v for m, v in zip(MOTIONS, dm, strict=True)) for k in LOAD_OUTPUTS]
        dx = sum(lin["path"][0][m] * v for m, v in zip(MOTIONS, dm, strict=True))
        dz = sum(lin["path"][1][m] * v for m, v in zip(MOTIONS, dm, strict=True))
        n = self.options["n_time"]
        dfx, dfz = self._surrogate.network_product(*lin["network"], tangent=(dx + np.zeros(n), dz + np.zeros(n)))
        if qs is not None:  # residual model: the quasi-static baseline's slopes
            dfx = dfx + sum(qs["fairlead_fx_ts", m] * v for m, v in zip(MOTIONS, dm, strict=True))
            dfz = dfz + sum(qs["fairlead_fz_ts", m] * v for m, v in zip(MOTIONS, dm, strict=True))
        fx, fz, t = lin["loads"]
        return [(fx * dfx + fz * dfz) / t, dfx, dfz]

    def _motion_adjoint(self, lin: dict, bar: list[np.ndarray]) -> list[np.ndarray]:
        qs = lin["table"]
        if lin["network"] is None:
            return [sum(qs[k, m] * b for k, b in zip(LOAD_OUTPUTS, bar, strict=True)) for m in MOTIONS]
        fx, fz, t = lin["loads"]
        bfx, bfz = bar[1] + bar[0] * fx / t, bar[2] + bar[0] * fz / t
        bx, bz = self._surrogate.network_product(*lin["network"], adjoint=(bfx, bfz))
        out = [lin["path"][0][m] * bx + lin["path"][1][m] * bz for m in MOTIONS]
        if qs is not None:
            out = [o + qs["fairlead_fx_ts", m] * bfx + qs["fairlead_fz_ts", m] * bfz for o, m in zip(out, MOTIONS)]
        return out

    def _linearise(self, inputs) -> dict:
        """What the products need at the current inputs, computed once per point."""
        key = tuple(np.asarray(inputs[name]).tobytes() for name in LOAD_INPUTS)
        if self._linear is not None and self._linear["key"] == key:
            return self._linear
        layout = self.layout(inputs)
        motions = [inputs[m].copy() for m in MOTIONS]
        line = most_loaded_line(inputs["fairlead_tension"], layout.headings_deg)
        scalars = layout_scalars(layout)
        try:
            self._surrogate.check_domain(scalars)
            inside = True
        except SurrogateDomainError:
            inside = False
        values = {name: np.array(inputs[name], copy=True) for name in LOAD_INPUTS}
        out = {k: np.zeros(self.options["n_time"]) for k in LOAD_OUTPUTS}
        self.compute(values, out)  # the current table (the baseline or fallback) and loads
        table = self.table_slopes(values) if (not inside or self._surrogate.target == "residual") else None
        lin = {"key": key, "table": table, "network": None, "geometry": {}}
        if inside:
            x_f, z_f = line_fairlead_motion(layout, *motions, line)
            lin["network"] = (scalars, x_f, z_f, self.options["dt"])
            slopes = motion_slopes(lambda *m: line_fairlead_motion(layout, *m, line), motions)
            lin["path"] = tuple({m: per[j] for m, per in slopes.items()} for j in range(2))
            lin["loads"] = (out["fairlead_fx_ts"], out["fairlead_fz_ts"], out["fairlead_tension_ts"])
        lin["geometry"] = {name: list(columns) for name, columns in self.geometry_slopes(values).items()}
        self._linear = lin
        return lin

    def compute(self, inputs, outputs):
        layout = self.layout(inputs)
        motions = [inputs[name] for name in MOTIONS]
        if not all(np.all(np.isfinite(m)) for m in motions):
            raise om.AnalysisError(f"{self.msginfo}: non-finite platform motions")

        def quasi_static():
            super(MooringTensionSurrogate, self).compute(inputs, outputs)
            return tuple(outputs[k].copy() for k in LOAD_OUTPUTS)

        line = most_loaded_line(inputs["fairlead_tension"], layout.headings_deg)
        x_f, z_f = line_fairlead_motion(layout, *motions, line)
        try:
            loads = surrogate_fairlead_loads(
                self._surrogate, layout, x_f, z_f, self.options["dt"], quasi_static, self.options["fallback"]
            )
        except SurrogateDomainError as exc:
            raise om.AnalysisError(f"{self.msginfo}: {exc}") from exc
        for key, value in zip(LOAD_OUTPUTS, loads, strict=True):
            outputs[key] = value
