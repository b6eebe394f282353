"""MooringTensionMoorDyn: the most loaded line's fairlead loads simulated by MoorDyn (``mooring_loads: moordyn``)."""

import logging

import numpy as np

from fowt_mdao import om
from fowt_mdao.components._differences import slope as difference
from fowt_mdao.components.mooring_statics import GEOMETRY_STEPS, MOORING_GEOMETRY
from fowt_mdao.components.mooring_tension import (
    LOAD_INPUTS,
    LOAD_OUTPUTS,
    MOTIONS,
    MooringTensionQuasiStatic,
    inputs_key,
)
from fowt_mdao.physics.mooring import most_loaded_line
from fowt_mdao.physics.physics_errors import MooringError

_LOG = logging.getLogger(__name__)
#: differentiated input -> its largest change in a difference: 1 mm and 1e-5 rad of motion, ten
#: times the table's steps (a MoorDyn record's std against a uniform 0.1 mm shift is 0.8 % off)
_STEPS = dict(zip(MOTIONS, (1e-3, 1e-3, 1e-5), strict=True)) | dict(zip(MOORING_GEOMETRY, GEOMETRY_STEPS, strict=True))


class MooringTensionMoorDyn(MooringTensionQuasiStatic):
    """Same inputs and outputs as :class:`MooringTensionQuasiStatic`, from a lumped-mass MoorDyn run.

    The line picked by the mean fairlead tensions is simulated with the platform motion record
    prescribed at its fairlead (:func:`~fowt_mdao.adapters.moordyn_sim.simulate_fairlead_loads`,
    20 segments, started from MoorDyn's own equilibrium at the first sample), so line drag and
    inertia are in the loads. This is the reference the mooring surrogate is trained on; it costs
    seconds to minutes per hour of record, where the quasi-static table costs milliseconds.
    MoorDyn failures (no initial equilibrium, a blow-up) are ``AnalysisError``.

    Derivatives are matrix-free central differences of whole MoorDyn runs: a forward product
    J v costs two runs, along v scaled so that no input moves by more than its step (1 mm of
    motion, 1e-5 rad of pitch, the geometry steps of the mooring statics). A reverse product
    needs the whole Jacobian, two runs per motion sample and geometry input, built once per
    linearisation point and refused above 1 GB (a 1 h record would need 373 GB): use forward mode
    (the optimisation sets it up so).
    """

    DERIVATIVE_MODE = "fwd"  # reverse products cost a full Jacobian of MoorDyn runs

    def initialize(self):
        super().initialize()
        self.options.declare("dt", types=float, desc="time step of the motion records [s]")
        self.options.declare("line_hydro", types=dict, desc="chain drag and added-mass coefficients (Table 11)")

    def declare_load_partials(self) -> None:
        """None declared: the products are matrix-free (:meth:`compute_jacvec_product`)."""
        self._full_jacobian_at: tuple[bytes, dict] | None = None

    def compute_partials(self, inputs, partials):
        """Nothing to store: see :meth:`compute_jacvec_product`."""

    def compute_jacvec_product(self, inputs, d_inputs, d_outputs, mode):
        """Forward: one directional difference (two MoorDyn runs); reverse: the transposed Jacobian."""
        if mode == "fwd":
            direction = {name: np.asarray(d_inputs[name]) for name in _STEPS if name in d_inputs}
            product = self._directional(inputs, direction)
            for out, value in zip(LOAD_OUTPUTS, product, strict=True):
                if out in d_outputs:
                    d_outputs[out] += value
            return
        zero = np.zeros(self.options["n_time"])
        bar = np.stack([d_outputs[out] if out in d_outputs else zero for out in LOAD_OUTPUTS])
        for name, columns in self._full_jacobian(inputs).items():
            if name in d_inputs:
                d_inputs[name] += np.einsum("kt,kts->s", bar, columns)

    def _directional(self, inputs, direction: dict[str, np.ndarray]) -> np.ndarray:
        """J v of (tension, fx, fz), shape (3, n_time), by central differences along v."""
        sizes = {name: np.abs(v).max() for name, v in direction.items() if np.any(v)}
        if not sizes:
            return np.zeros((len(LOAD_OUTPUTS), self.options["n_time"]))
        step = min(_STEPS[name] / size for name, size in sizes.items())
        values = {name: np.array(inputs[name], copy=True) for name in LOAD_INPUTS}

        def moved(h: float) -> np.ndarray:
            return self._loads({n: v + h * direction[n] if n in sizes else v for n, v in values.items()})

        return difference(moved, step, lambda: self._loads(values), om.AnalysisError, "the MoorDyn loads")

    def _loads(self, values: dict) -> np.ndarray:
        """(tension, fx, fz) of a MoorDyn run at ``values`` (scratch outputs)."""
        res = {out: np.zeros(self.options["n_time"]) for out in LOAD_OUTPUTS}
        self.compute(values, res)
        return np.stack([res[out] for out in LOAD_OUTPUTS])

    def _full_jacobian(self, inputs) -> dict[str, np.ndarray]:
        """Input -> d(tension, fx, fz)/d input, shape (3, n_time, size), column by column (cached per point)."""
        key = inputs_key(inputs)
        if self._full_jacobian_at is not None and self._full_jacobian_at[0] == key:
            return self._full_jacobian_at[1]
        runs = 2 * sum(np.size(inputs[name]) for name in _STEPS)
        size_gb = len(LOAD_OUTPUTS) * self.options["n_time"] * runs / 2 * 8 / 1e9
        if size_gb > 1.0:
            raise RuntimeError(
                f"{self.msginfo}: reverse-mode derivatives need MoorDyn's full Jacobian ({runs} runs, "
                f"{size_gb:.3g} GB); set the problem up in forward mode (setup(mode='fwd'))"
            )
        _LOG.info("%s: reverse-mode products need the full Jacobian: %d MoorDyn runs", self.msginfo, runs)
        jac = {}
        for name in _STEPS:
            size = np.size(inputs[name])
            columns = np.empty((len(LOAD_OUTPUTS), self.options["n_time"], size))
            for j in range(size):
                unit = np.zeros(size)
                unit[j] = 1.0
                columns[:, :, j] = self._directional(inputs, {name: unit})
            jac[name] = columns
        self._full_jacobian_at = (key, jac)
        return jac

    def compute(self, inputs, outputs):
        from fowt_mdao.adapters.moordyn_sim import simulate_fairlead_loads

        o = self.options
        layout = self.layout(inputs)
        motions = [inputs[name] for name in MOTIONS]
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
