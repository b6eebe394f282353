"""MooringTensionSurrogate: the C2 time-domain fairlead loads from the windowed network (Sec. 4.2)."""

import numpy as np

from fowt_mdao import om
from fowt_mdao.components.mooring_statics import MOORING_GEOMETRY
from fowt_mdao.components.mooring_tension import (
    LOAD_INPUTS,
    LOAD_OUTPUTS,
    MOTIONS,
    MooringTensionQuasiStatic,
    inputs_key,
    motion_slopes,
)
from fowt_mdao.physics.mooring import line_fairlead_motion, most_loaded_line, span_stretch
from fowt_mdao.registry import MOORING_FALLBACKS
from fowt_mdao.surrogates.domain_errors import SurrogateDomainError
from fowt_mdao.surrogates.mooring_surrogate import MooringPredictor, surrogate_fairlead_loads
from fowt_mdao.surrogates.mooring_windows import SCALAR_NAMES, layout_scalars

#: geometry input -> d(d, l, z, R)/d input of the network's line scalars (Table 13)
_SCALAR_SLOPES = {
    "chain_diameter": (1.0, 0.0, 0.0, 0.0),
    "fairlead_radius": (0.0, 0.0, 0.0, -1.0),
    "fairlead_z": (0.0, 0.0, 1.0, 0.0),
    "anchor_radius": (0.0, 0.0, 0.0, 1.0),
    "line_length": (0.0, 1.0, 0.0, 0.0),
}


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
        self._computed: tuple[bytes, dict] | None = None  # the last compute's inputs and loads

    def compute_partials(self, inputs, partials):
        """None: see :meth:`compute_jacvec_product`."""

    def compute_jacvec_product(self, inputs, d_inputs, d_outputs, mode):
        """Products with the motion records and the geometry, exact through the network.

        The motions reach the network through the fairlead's path x_F, z_F (sample by sample), the
        resampling, the windows and the network (:meth:`MooringPredictor.tangent`,
        :meth:`MooringPredictor.adjoint`); a residual model adds the quasi-static table's slopes,
        and T = hypot(F_x, F_z). The geometry reaches the network through its line scalars (d, l,
        z, R: linear in the inputs) and through x_F = span - (R - r_F), z_F, which the position
        inputs move (:meth:`position_slopes`); a residual model adds the table's own slopes
        (:meth:`table_slopes`). So each product is one pass through the network, whatever
        it seeds. Outside the domain with the quasi-static fallback the products are the table's.
        """
        lin = self._linearise(inputs)
        geometry = [g for g in MOORING_GEOMETRY if g in d_inputs]
        if mode == "fwd":
            dm = [d_inputs[m] if m in d_inputs else 0.0 for m in MOTIONS]
            d = self._tangent(lin, dm, {g: d_inputs[g].item() for g in geometry})
            for k, key in enumerate(LOAD_OUTPUTS):
                if key in d_outputs:
                    d_outputs[key] += d[k]
            return
        n = self.options["n_time"]
        bar = [d_outputs[k] if k in d_outputs else np.zeros(n) for k in LOAD_OUTPUTS]
        motions, weight = self._adjoint(lin, bar)
        for m, value in zip(MOTIONS, motions, strict=True):
            if m in d_inputs:
                d_inputs[m] += value
        for g in geometry:
            d_inputs[g] += weight(g)

    def _tangent(self, lin: dict, dm: list, dg: dict[str, float]) -> list[np.ndarray]:
        """D(tension, fx, fz) for motion changes ``dm`` and geometry changes ``dg``."""
        qs, geo, n = lin["table"], lin["table_geometry"], self.options["n_time"]
        if lin["network"] is None:  # the quasi-static fallback
            return [
                sum(qs[key, m] * v for m, v in zip(MOTIONS, dm, strict=True))
                + sum(geo[g][k] * v for g, v in dg.items())
                + np.zeros(n)
                for k, key in enumerate(LOAD_OUTPUTS)
            ]
        d_scalars = sum((np.array(_SCALAR_SLOPES[g], float) * v for g, v in dg.items()), np.zeros(len(SCALAR_NAMES)))
        dx = sum(lin["path"][0][m] * v for m, v in zip(MOTIONS, dm, strict=True)) + np.zeros(n) - d_scalars[3]
        dz = sum(lin["path"][1][m] * v for m, v in zip(MOTIONS, dm, strict=True)) + np.zeros(n)
        for g, v in dg.items():
            if g in lin["positions"]:
                dx = dx + lin["positions"][g][0] * v
                dz = dz + lin["positions"][g][1] * v
        dfx, dfz = self._surrogate.tangent(lin["network"], d_scalars, dx, dz)
        if qs is not None:  # residual model: the quasi-static baseline's slopes
            dfx = dfx + sum(qs["fairlead_fx_ts", m] * v for m, v in zip(MOTIONS, dm, strict=True))
            dfz = dfz + sum(qs["fairlead_fz_ts", m] * v for m, v in zip(MOTIONS, dm, strict=True))
            for g, v in dg.items():
                dfx, dfz = dfx + geo[g][1] * v, dfz + geo[g][2] * v
        fx, fz, t = lin["loads"]
        return [(fx * dfx + fz * dfz) / t, dfx, dfz]

    def _adjoint(self, lin: dict, bar: list[np.ndarray]):
        """Weights on the motions, and a function giving a geometry input's weight (:meth:`_tangent` transposed)."""
        qs, geo = lin["table"], lin["table_geometry"]
        if lin["network"] is None:
            motions = [sum(qs[k, m] * b for k, b in zip(LOAD_OUTPUTS, bar, strict=True)) for m in MOTIONS]
            return motions, lambda g: sum(np.dot(geo[g][k], bar[k]) for k in range(3))
        fx, fz, t = lin["loads"]
        bfx, bfz = bar[1] + bar[0] * fx / t, bar[2] + bar[0] * fz / t
        bar_s, bx, bz = self._surrogate.adjoint(lin["network"], bfx, bfz)
        motions = [lin["path"][0][m] * bx + lin["path"][1][m] * bz for m in MOTIONS]
        if qs is not None:
            motions = [
                o + qs["fairlead_fx_ts", m] * bfx + qs["fairlead_fz_ts", m] * bfz for o, m in zip(motions, MOTIONS)
            ]

        def weight(g: str) -> float:
            d_scalars = np.array(_SCALAR_SLOPES[g], float)
            w = float(bar_s @ d_scalars) - d_scalars[3] * bx.sum()
            if g in lin["positions"]:
                w += np.dot(lin["positions"][g][0], bx) + np.dot(lin["positions"][g][1], bz)
            if geo is not None:
                w += np.dot(geo[g][1], bfx) + np.dot(geo[g][2], bfz)
            return w

        return motions, weight

    def _linearise(self, inputs) -> dict:
        """What the products need at the current inputs, computed once per point."""
        key = inputs_key(inputs)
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
        if self._computed is None or self._computed[0] != key:
            self.compute(values, {k: np.zeros(self.options["n_time"]) for k in LOAD_OUTPUTS})
        out = self._computed[1]  # and the current table (the baseline or fallback)
        with_table = not inside or self._surrogate.target == "residual"
        table, table_geometry = self.table_slopes(values) if with_table else (None, None)
        lin = {"key": key, "table": table, "table_geometry": table_geometry, "network": None}
        if inside:
            x_f, z_f = line_fairlead_motion(layout, *motions, line)
            lin["network"] = self._surrogate.linearise(scalars, x_f, z_f, self.options["dt"])
            slopes = motion_slopes(lambda *m: line_fairlead_motion(layout, *m, line), motions)
            lin["path"] = tuple({m: per[j] for m, per in slopes.items()} for j in range(2))
            lin["loads"] = (out["fairlead_fx_ts"], out["fairlead_fz_ts"], out["fairlead_tension_ts"])
            lin["positions"] = self.position_slopes(values)
        self._linear = lin
        return lin

    def compute(self, inputs, outputs):
        layout = self.layout(inputs)
        if not all(np.all(np.isfinite(inputs[name])) for name in MOTIONS):
            raise om.AnalysisError(f"{self.msginfo}: non-finite platform motions")
        coordinates = self.line_coordinates(inputs)  # the line, its fairlead's span and height

        def quasi_static():
            self.compute_at(inputs, outputs, coordinates)
            return tuple(outputs[k].copy() for k in LOAD_OUTPUTS)

        x_f, z_f = span_stretch(layout, coordinates[1]), coordinates[2]
        try:
            loads = surrogate_fairlead_loads(
                self._surrogate, layout, x_f, z_f, self.options["dt"], quasi_static, self.options["fallback"]
            )
        except SurrogateDomainError as exc:
            raise om.AnalysisError(f"{self.msginfo}: {exc}") from exc
        for key, value in zip(LOAD_OUTPUTS, loads, strict=True):
            outputs[key] = value
        self._computed = (inputs_key(inputs), {k: np.array(outputs[k], copy=True) for k in LOAD_OUTPUTS})
