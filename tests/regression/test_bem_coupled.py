"""C1 with the BEM surrogate against C1 with Capytaine on case 3.2 (the paper's Table 9 check).

Measured by ``benchmarks/bem_coupled.py`` (``docs/bem_coupled_check.md``) on ``inputs/oc3_9radii.yaml``:
in case 3.2 the std differences are surge -1.88 %, heave +0.12 %, pitch -1.07 %, nacelle acceleration
+0.20 %, fairlead tension -2.38 %, tower-base My -0.16 %, so all six meet the issue's 3 % target with
at least 0.6 points to spare (the runs are deterministic: same seed, same phases). Not covered here:
in case 3.1 the fairlead tension misses the target at -3.17 % (0.17 points over; surge -2.58 %), almost
all of it from the surrogate's B11 at 0.05 rad/s (1.8e4 N s/m against Capytaine's 4 N s/m), at the
wind-driven surge resonance.
"""

from pathlib import Path

import numpy as np
import pytest

from fowt_mdao.config import load_design

DESIGN = Path(__file__).resolve().parents[2] / "inputs" / "oc3_9radii.yaml"

TOLERANCE_PCT = 3.0
KEYS = {  # summary.json key -> (time-series output, scale)
    "surge_m": ("surge_ts", 1.0),
    "heave_m": ("heave_ts", 1.0),
    "pitch_deg": ("pitch_ts", 180.0 / np.pi),
    "nacelle_acc_ms2": ("nacelle_acc_ts", 1.0),
    "fairlead_tension_kN": ("fairlead_tension_ts", 1e-3),
    "tower_base_my_MNm": ("tower_base_my_ts", 1e-6),
}


def _std_case_3_2(design, cases, cache_dir) -> dict[str, float]:
    from fowt_mdao.model import build_problem

    prob = build_problem(design, cases, ["3.2"], model="C1", cache_dir=cache_dir)
    prob.run_model()
    return {k: float(np.std(prob.get_val(f"cases.case_3_2.{name}")) * scale) for k, (name, scale) in KEYS.items()}


@pytest.mark.slow
def test_surrogate_std_within_tolerance_of_capytaine_case_3_2(cases, cache_dir):
    """Every std of case 3.2 within 3 % of Capytaine's (measured at most 2.38 %, fairlead tension)."""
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
