"""The Froude-Krylov baseline under the BEM surrogate's excitation: its columns and their design derivatives."""

import numpy as np

from fowt_mdao.physics.froude_krylov import froude_krylov_excitation
from fowt_mdao.physics.spar_geometry import make_profile
from fowt_mdao.physics.waves import wavenumber
from fowt_mdao.surrogates.bem_dataset import TARGETS
from fowt_mdao.surrogates.excitation_baseline import baseline_columns, baseline_jacobian

ENV = {"rho": 1025.0, "g": 9.80665, "water_depth_m": 320.0}
OMEGA = np.array([0.05, 0.4, 1.1, 2.5])
DESIGNS = [(80.0, np.array([9.0, 8.0, 4.0, 5.0, 4.0, 4.0, 4.0, 4.0, 4.0])), (110.0, np.linspace(8.0, 5.0, 9))]


def _rows(draft: float, radii: np.ndarray) -> np.ndarray:
    """Feature rows (draft, radii, mass, cb_z, omega); mass and cb_z do not enter the baseline."""
    n = OMEGA.size
    return np.column_stack([np.full(n, draft), np.tile(radii, (n, 1)), np.zeros((n, 2)), OMEGA])


def test_columns_are_the_froude_krylov_excitation_row_by_row():
    rows = np.vstack([_rows(*DESIGNS[1]), _rows(*DESIGNS[0])])
    cols = baseline_columns(rows[::-1], 9, ENV)[::-1]  # any row order: one computation per design
    k = np.array([wavenumber(w, ENV["water_depth_m"], ENV["g"]) for w in OMEGA])
    for block, (draft, radii) in zip((cols[: OMEGA.size], cols[OMEGA.size :]), DESIGNS[::-1], strict=True):
        fk = froude_krylov_excitation(make_profile(radii, draft), k, ENV["water_depth_m"], ENV["rho"], ENV["g"])
        x = block[:, 8::2] + 1j * block[:, 9::2]
        np.testing.assert_array_equal(x, fk)  # the same arithmetic: exact
        others = [i for i, name in enumerate(TARGETS) if not name.startswith("X")]
        assert not block[:, others].any()  # the added mass and damping columns get nothing


def test_jacobian_against_central_differences():
    draft, radii = DESIGNS[0]
    jac = baseline_jacobian(draft, radii, OMEGA, ENV)
    h = 1e-4
    for col in range(1 + radii.size):
        ends = []
        for sign in (1.0, -1.0):
            d, r = draft, radii.copy()
            if col == 0:
                d += sign * h
            else:
                r[col - 1] += sign * h
            ends.append(baseline_columns(_rows(d, r), 9, ENV))
        slope = (ends[0] - ends[1]) / (2.0 * h)
        # central differences' truncation: measured at most 7.1e-11 of the largest entry, held at 1.5e-10
        assert np.abs(jac[:, :, col] - slope).max() <= 1.5e-10 * np.abs(jac).max(), col
