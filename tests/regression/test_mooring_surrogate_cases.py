"""The shipped mooring surrogate on the reference design's own 1 h C1 motions, against MoorDyn.

Measured by ``benchmarks/mooring_case32.py`` (``benchmarks/results_mooring_case32.json``): fairlead
tension std of the most loaded line (line 2), quasi-static / MoorDyn / surrogate, case 3.2
69.05 / 69.11 / 69.28 kN (DEL 36.1 / 40.1 / 39.6 kN), wave-only case 1.2 0.64 / 3.41 / 3.20 kN,
swell case 1.5 (Tp 32 s, inside the swell dataset's DOE) 4.54 / 2.78 / 2.72 kN. The runs are
deterministic. Held here, at the measured error plus a quarter or about a point: in case 1.2
quasi-static misses most of MoorDyn's std and the surrogate is within 7 % of it (measured -6.2 %);
in case 3.2 the surrogate's std is within 0.3 % (measured +0.24 %) and its DEL within 2.5 %
(measured -1.2 %) of MoorDyn's; in case 1.5 quasi-static overshoots MoorDyn's std by more than 40 %
(measured +63 %) and the surrogate is within 3 % (measured -2.4 %).
"""

from pathlib import Path

import numpy as np
import pytest
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.adapters.rainflow import rainflow_cycles
from fowt_mdao.io.files import write_csv
from fowt_mdao.model import build_problem
from fowt_mdao.physics.fatigue import damage_equivalent_load
from fowt_mdao.workflows.tension_records import METHODS, mooring_tension

DESIGN = Path(__file__).resolve().parents[2] / "inputs" / "oc3_reference.yaml"

pytest.importorskip("moordyn")


@pytest.fixture(scope="module")
def tensions(design, cases, cache_dir, tmp_path_factory) -> dict[str, dict[str, np.ndarray]]:
    """Most loaded line's fairlead tension [kN] of cases 1.2, 1.5 and 3.2 by each method, from C1's 1 h motion."""
    prob = build_problem(design, cases, ["1.2", "1.5", "3.2"], cache_dir=cache_dir)
    prob.run_model()
    work = tmp_path_factory.mktemp("mooring_cases")
    out = {}
    for cid in ("1.2", "1.5", "3.2"):
        get = lambda n, c=cid: np.asarray(prob.get_val(f"cases.case_{c.replace('.', '_')}.{n}"))  # noqa: E731
        motion = write_csv(
            work / f"motion_{cid}.csv",
            {
                "time_s": get("time"),
                "surge_m": get("surge_ts"),
                "heave_m": get("heave_ts"),
                "pitch_deg": np.rad2deg(get("pitch_ts")),
            },
            fmt="%.12g",
        )
        out[cid] = {
            m: np.asarray(mooring_tension(str(motion), str(DESIGN), m, str(work / f"t_{cid}_{m}.csv"))["tension_kN"])
            for m in METHODS
        }
    return out


def test_wave_only_dynamics(tensions):
    t = tensions["1.2"]
    assert t["quasi-static"].std() < 0.3 * t["moordyn"].std()  # quasi-static misses most of it
    assert_near_equal(t["surrogate"].std(), t["moordyn"].std(), 0.07)


def test_swell_inside_the_trained_seas(tensions):
    t = tensions["1.5"]
    assert t["quasi-static"].std() > 1.4 * t["moordyn"].std()  # the line's dynamics damp the swell's tension
    assert_near_equal(t["surrogate"].std(), t["moordyn"].std(), 0.03)


def test_rated_case_std_and_del(tensions):
    t = tensions["3.2"]
    assert_near_equal(t["surrogate"].std(), t["moordyn"].std(), 3e-3)  # measured 2.4e-3
    dels = {m: damage_equivalent_load(*rainflow_cycles(v, "half"), 3.0, 3600.0) for m, v in t.items()}
    assert_near_equal(dels["surrogate"], dels["moordyn"], 0.025)
    assert dels["quasi-static"] < 0.95 * dels["moordyn"]  # misses the wave-frequency cycles (measured 0.90)
