"""BEMSurrogate: the CapytaineBEM contract predicted by the trained network (``hydro: surrogate``)."""

import warnings

import numpy as np

from fowt_mdao import om
from fowt_mdao.components.bem import CapytaineBEM, bem_variables, write_bem_outputs
from fowt_mdao.physics.hydro_coefficients import RADIATION_PAIRS
from fowt_mdao.registry import HYDRO_FALLBACKS
from fowt_mdao.surrogates.bem_surrogate import BemPredictor, SurrogateDomainError


def _output_columns() -> list[str]:
    """Contract outputs per network output column (A, A_inf, B per pair; X re, im per DOF)."""
    tags = [f"{2 * i + 1}{2 * j + 1}" for i, j in RADIATION_PAIRS]
    cols = [f"A{t}" for t in tags] + [f"B{t}" for t in tags]
    cols += [f"X{2 * i + 1}_{p}" for i in range(3) for p in ("re", "im")]
    return cols


class BEMSurrogate(CapytaineBEM):
    """Same inputs and outputs as :class:`CapytaineBEM`, predicted by the trained network.

    Geometry outside the training domain is an error, or with ``fallback='capytaine'`` a warning
    and the Capytaine solve.
    """

    def initialize(self):
        super().initialize()
        self.options.declare("model_path", desc="trained surrogate model file (.npz)")
        self.options.declare("fallback", default="none", values=HYDRO_FALLBACKS, desc="out-of-domain action")

    def setup(self):
        super().setup()  # the same inputs and outputs as CapytaineBEM
        self._surrogate = BemPredictor.load(self.options["model_path"])

    def declare_bem_partials(self) -> None:
        """Analytic through the network: every output against the radii and the keel station (the draft)."""
        n = self.options["omega"].size
        for name, size, *_ in bem_variables(n):
            if name != "bem_omega":
                self.declare_partials(name, "hull_radii")
                self.declare_partials(name, "hull_stations_z", rows=np.arange(size), cols=np.zeros(size, int))
        self._fell_back = False

    def compute_partials(self, inputs, partials):
        if self._fell_back:
            raise om.AnalysisError(f"{self.msginfo}: no derivatives outside the BEM surrogate's domain")
        z, r = inputs["hull_stations_z"], inputs["hull_radii"]
        jac = self._surrogate.output_jacobian(-float(z[0]), r.copy(), self.options["omega"])
        for col, name in enumerate(_output_columns()):  # jac rows: the BEM frequencies, then A_inf's
            targets = [(name, jac[:-1, col])] + ([(f"{name}_inf", jac[-1:, col])] if name.startswith("A") else [])
            for target, rows in targets:
                partials[target, "hull_radii"] = rows[:, 1:]
                partials[target, "hull_stations_z"] = -rows[:, 0]  # draft = -z_keel

    def compute(self, inputs, outputs):
        self._fell_back = False
        z, r = inputs["hull_stations_z"], inputs["hull_radii"]
        draft = -float(z[0])
        try:
            if not np.allclose(z, np.linspace(-draft, 0.0, z.size), atol=1e-6):
                raise SurrogateDomainError("BEM surrogate: hull stations must be equally spaced from keel to waterline")
            coeffs = self._surrogate.predict(draft, r.copy(), self.options["omega"])
        except SurrogateDomainError as exc:
            if self.options["fallback"] != "capytaine":
                raise om.AnalysisError(str(exc)) from exc
            warnings.warn(f"{exc}; falling back to Capytaine", stacklevel=2)
            self._fell_back = True
            super().compute(inputs, outputs)
            return
        write_bem_outputs(outputs, coeffs)
        if self.options["on_done"] is not None:
            self.options["on_done"](self.options["label"])
