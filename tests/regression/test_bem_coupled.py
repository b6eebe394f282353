"""C1 with the BEM surrogate against C1 with Capytaine on case 3.2 (the paper's Table 9 check).

Measured by ``benchmarks/bem_coupled.py`` (``docs/bem_coupled_check.md``) on ``inputs/oc3_9radii.yaml``
with the shipped model (556 designs): in case 3.2 the std differences are surge -0.36 %, heave +0.92 %,
pitch -0.08 %, nacelle acceleration -0.30 %, fairlead tension -0.45 % and tower-base My -0.10 %
(largest over cases 3.1-3.3: heave +1.23 % in 3.3). The runs are deterministic (same seed, same
phases). The test holds all six to a 3 % target.
"""

from pathlib import Path

import numpy as np
import pytest

from fowt_mdao.config import load_design
from fowt_mdao.workflows import SUMMARY_SERIES

DESIGN = Path(__file__).resolve().parents[2] / "inputs" / "oc3_9radii.yaml"

TOLERANCE_PCT = 3.0
KEYS = {k: v for k, v in SUMMARY_SERIES.items() if k != "aero_thrust_kN"}  # summary.json key -> (output, scale)


def _std_case_3_2(design, cases, cache_dir) -> dict[str, float]:
    from fowt_mdao.model import build_problem

    prob = build_problem(design, cases, ["3.2"], model="C1", cache_dir=cache_dir)
    prob.run_model()
    return {k: float(np.std(prob.get_val(f"cases.case_3_2.{name}")) * scale) for k, (name, scale) in KEYS.items()}


@pytest.mark.slow
def test_surrogate_std_within_tolerance_of_capytaine_case_3_2(cases, cache_dir):
    """The six stds of case 3.2 within 3 % of Capytaine's."""
    design = load_design(DESIGN)
    hydro = {
        solver: design.model_copy(
            update={"hydro": design.hydro.model_copy(update={"solver": solver, "fallback": "none"})}
        )
        for solver in ("capytaine", "surrogate")
    }
    ref = _std_case_3_2(hydro["capytaine"], cases, cache_dir)
    sur = _std_case_3_2(hydro["surrogate"], cases, cache_dir)
    rel = {k: 100.0 * (sur[k] / ref[k] - 1.0) for k in KEYS}
    assert all(ref[k] > 0 for k in KEYS)
    assert all(abs(v) < TOLERANCE_PCT for v in rel.values()), rel
