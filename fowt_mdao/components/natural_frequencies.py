"""NaturalFrequencies: undamped surge, heave and pitch natural frequencies of the moored system."""

import numpy as np

from fowt_mdao import om
from fowt_mdao.components._dof import add_mass_stiffness_inputs, mass_and_stiffness
from fowt_mdao.components.bem import add_bem_inputs, read_bem_inputs
from fowt_mdao.physics.frequency_domain import natural_frequencies
from fowt_mdao.physics.physics_errors import PhysicsError


class NaturalFrequencies(om.ExplicitComponent):
    """Eigenvalues of C - w^2 (M + A(w)) with A at each mode's own frequency."""

    def initialize(self):
        self.options.declare("n_bem", types=int, desc="number of BEM frequencies")

    def setup(self):
        add_bem_inputs(self, self.options["n_bem"])
        add_mass_stiffness_inputs(self)
        for dof in ("surge", "heave", "pitch"):
            self.add_output(f"natural_frequency_{dof}", 0.0, units="Hz", desc=f"{dof} natural frequency")
        # an eigenvalue problem iterated on A(omega): central differences, declared here
        wrt = ["A11", "A15", "A33", "A55", "m11", "m15", "m33", "m55", "c33", "c55_total", "k_moor_*"]
        self.declare_partials("*", wrt, method="fd", form="central", step=1e-6, step_calc="rel_avg")

    def compute(self, inputs, outputs):
        hydro = read_bem_inputs(inputs)
        m, c = mass_and_stiffness(inputs)
        try:
            freqs = natural_frequencies(m, c, hydro.omega, hydro.added_mass)
        except PhysicsError as exc:
            raise om.AnalysisError(f"{type(exc).__name__}: {exc}") from exc
        for dof, w in freqs.items():
            outputs[f"natural_frequency_{dof}"] = w / (2.0 * np.pi)
