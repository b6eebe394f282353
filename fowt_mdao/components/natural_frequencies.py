"""NaturalFrequencies: undamped surge, heave and pitch natural frequencies of the moored system."""

import numpy as np
import openmdao.api as om

from fowt_mdao.components._dof import ALL_PAIRS, add_matrix_inputs, gather
from fowt_mdao.components.bem import add_bem_inputs, read_bem_inputs
from fowt_mdao.physics.errors import PhysicsError
from fowt_mdao.physics.frequency_domain import natural_frequencies


class NaturalFrequencies(om.ExplicitComponent):
    """Eigenvalues of C - w^2 (M + A(w)) with A at each mode's own frequency."""

    def initialize(self):
        self.options.declare("n_bem", types=int, desc="number of BEM frequencies")

    def setup(self):
        add_bem_inputs(self, self.options["n_bem"])
        for name, units in (("m11", "kg"), ("m15", "kg*m"), ("m33", "kg"), ("m55", "kg*m**2")):
            self.add_input(name, 0.0, units=units, desc=f"system mass matrix entry {name}")
        self.add_input("c33", 0.0, units="N/m", desc="hydrostatic heave stiffness")
        self.add_input("c55_total", 0.0, units="N*m/rad", desc="hydrostatic + gravitational pitch stiffness")
        add_matrix_inputs(self, "k_moor", "stiffness", ALL_PAIRS, "mooring stiffness at the mean position")
        for dof in ("surge", "heave", "pitch"):
            self.add_output(f"natural_frequency_{dof}", 0.0, units="Hz", desc=f"{dof} natural frequency")

    def compute(self, inputs, outputs):
        hydro = read_bem_inputs(inputs)
        m = np.array(
            [[inputs["m11"][0], 0, inputs["m15"][0]], [0, inputs["m33"][0], 0], [inputs["m15"][0], 0, inputs["m55"][0]]]
        )
        c = np.diag([0.0, inputs["c33"][0], inputs["c55_total"][0]]) + gather(inputs, "k_moor", ALL_PAIRS, False)
        try:
            freqs = natural_frequencies(m, c, hydro.omega, hydro.added_mass)
        except PhysicsError as exc:
            raise om.AnalysisError(f"{type(exc).__name__}: {exc}") from exc
        for dof, w in freqs.items():
            outputs[f"natural_frequency_{dof}"] = w / (2.0 * np.pi)
