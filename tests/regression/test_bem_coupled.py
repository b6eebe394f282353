"""C1 with the BEM surrogate against C1 with Capytaine on case 3.2 (the paper's Table 9 check, one case).

In the default suite (about 25 s, one Capytaine solve of ``inputs/oc3_9radii.yaml``). Measured with
the shipped model on the reference system (its damping from the predicted excitation by the Haskind
relation): the std differences of ``MEASURED_PCT`` (``benchmarks/bem_coupled.py``). The runs are
deterministic (same seed, same phases); each bound is its measured value plus a quarter, at least
0.1 %.
"""

from pathlib import Path

import numpy as np

from fowt_mdao.config import load_design
from fowt_mdao.workflows import SUMMARY_SERIES

DESIGN = Path(__file__).resolve().parents[2] / "inputs" / "oc3_9radii.yaml"

MEASURED_PCT = {  # surrogate - Capytaine, relative, case 3.2
    "surge_m": +0.063,
    "heave_m": +0.036,
    "pitch_deg": -0.012,
    "nacelle_acc_ms2": -0.079,
    "fairlead_tension_kN": +0.058,
    "tower_base_my_MNm": -0.021,
}
BOUND_PCT = {k: max(1.25 * abs(v), 0.1) for k, v in MEASURED_PCT.items()}
KEYS = {k: v for k, v in SUMMARY_SERIES.items() if k != "aero_thrust_kN"}  # summary.json key -> (output, scale)


def _std_case_3_2(design, cases, cache_dir) -> dict[str, float]:
    from fowt_mdao.model import build_problem

    prob = build_problem(design, cases, ["3.2"], model="C1", cache_dir=cache_dir)
    prob.run_model()
    return {k: float(np.std(prob.get_val(f"cases.case_3_2.{name}")) * scale) for k, (name, scale) in KEYS.items()}


def test_surrogate_std_within_tolerance_of_capytaine_case_3_2(cases, cache_dir):
    """The six stds of case 3.2 within their measured differences from Capytaine's plus a quarter (at least 0.1 %)."""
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
    assert all(abs(rel[k]) < BOUND_PCT[k] for k in KEYS), rel
