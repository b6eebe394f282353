"""NaturalFrequencies: a decoupled system by hand, and its declared partials against the analytic slopes.

Assertions here without a measurement beside them are exact identities and closed forms: their
tolerance is floating-point round-off (measured at most 2.2e-16).
"""

import numpy as np
import openmdao.api as om
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.components.natural_frequencies import NaturalFrequencies

OMEGA = np.linspace(0.05, 1.0, 6)
M11, M33, M55 = 8.0e6, 8.0e6, 4.0e10
A11, A33, A55 = 8.0e6, 2.5e5, 3.0e10
K11, C33, C55 = 4.1e4, 3.3e5, 1.4e9


def problem() -> om.Problem:
    """Constant added mass, no surge-pitch coupling: each mode is sqrt(C / (M + A))."""
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("eig", NaturalFrequencies(n_bem=OMEGA.size), promotes=["*"])
    prob.setup()
    prob.set_val("bem_omega", OMEGA)
    for name, value in (("A11", A11), ("A33", A33), ("A55", A55)):
        prob.set_val(name, np.full(OMEGA.size, value))
    for name, value in (("m11", M11), ("m33", M33), ("m55", M55), ("c33", C33), ("c55_total", C55)):
        prob.set_val(name, value)
    prob.set_val("k_moor_11", K11)
    prob.run_model()
    return prob


def test_decoupled_modes_by_hand():
    prob = problem()
    for dof, c, m in (("surge", K11, M11 + A11), ("heave", C33, M33 + A33), ("pitch", C55, M55 + A55)):
        assert_near_equal(prob.get_val(f"natural_frequency_{dof}"), np.sqrt(c / m) / (2 * np.pi), 1e-10)


def test_declared_partials_against_the_analytic_slopes():
    """f = sqrt(C / (M + A)) / 2 pi: df/dC = f / 2C, df/dM = -f / 2(M + A), df/dA spread over the grid."""
    prob = problem()
    for dof, c_name, m_name, a_name, c, m in (
        ("surge", "k_moor_11", "m11", "A11", K11, M11 + A11),
        ("heave", "c33", "m33", "A33", C33, M33 + A33),
        ("pitch", "c55_total", "m55", "A55", C55, M55 + A55),
    ):
        of = f"natural_frequency_{dof}"
        f = prob.get_val(of).item()
        jac = prob.compute_totals(of=[of], wrt=[c_name, m_name, a_name])
        # central differences of a smooth function: measured relative error at most 2.8e-10, held at 6e-10
        assert_near_equal(jac[of, c_name].item(), f / (2 * c), 6e-10)
        assert_near_equal(jac[of, m_name].item(), -f / (2 * m), 6e-10)
        # A is interpolated at the mode's frequency: the grid entries' slopes sum to df/dA
        assert_near_equal(jac[of, a_name].sum(), -f / (2 * m), 6e-10)
