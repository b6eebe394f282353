"""BEMSurrogate: the CapytaineBEM contract predicted by the trained network (``hydro: surrogate``)."""

import warnings

import numpy as np
import openmdao.api as om

from fowt_mdao.components.bem import CapytaineBEM, write_bem_outputs
from fowt_mdao.registry import HYDRO_FALLBACKS
from fowt_mdao.surrogates.bem_surrogate import BemPredictor, SurrogateDomainError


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

    def compute(self, inputs, outputs):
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
            super().compute(inputs, outputs)
            return
        write_bem_outputs(outputs, coeffs)
        if self.options["on_done"] is not None:
            self.options["on_done"](self.options["label"])
