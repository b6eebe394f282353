"""C2Group and discipline selection: the surrogates replace BEM and time-domain tension, statics stay MoorPy."""

from pathlib import Path

import numpy as np
import pytest
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.components.bem import CapytaineBEM
from fowt_mdao.components.hydro_surrogate import BEMSurrogate
from fowt_mdao.components.mooring_loads_surrogate import MooringTensionSurrogate
from fowt_mdao.components.mooring_statics import MooringStatics
from fowt_mdao.components.mooring_tension import MooringTensionQuasiStatic
from fowt_mdao.config import load_design
from fowt_mdao.model import build_problem
from fowt_mdao.registry import disciplines

NINE = Path(__file__).resolve().parents[2] / "inputs" / "oc3_9radii.yaml"


def _with(design, **sections):
    return design.model_copy(update={k: getattr(design, k).model_copy(update=v) for k, v in sections.items()})


def test_model_defaults_and_overrides(design):
    assert disciplines(design) == {"model": "C1", "hydro": "capytaine", "mooring_loads": "quasi-static"}
    assert disciplines(design, "C2") == {"model": "C2", "hydro": "surrogate", "mooring_loads": "surrogate"}
    mixed = _with(design, mooring_loads={"method": "surrogate"})
    assert disciplines(mixed)["mooring_loads"] == "surrogate" and disciplines(mixed)["hydro"] == "capytaine"
    assert disciplines(_with(design, hydro={"solver": "capytaine"}), "C2")["hydro"] == "capytaine"
    with pytest.raises(ValueError, match="unknown model 'C3'"):
        disciplines(design, "C3")


@pytest.fixture(scope="module")
def nine():
    return load_design(NINE)


def _components(prob):
    case = prob.model.cases.case_3_2
    return type(prob.model.design.bem), type(case.mooring_tension), type(case.statics.mooring)


def test_c2_against_c1_on_the_nine_radius_spar(nine, cases, cache_dir):
    """Same statics and motions; the tension differs only by the mooring model (rated case 3.2).

    C1 here is given the surrogate BEM so the comparison isolates the mooring loads.
    Measured: mean tension -0.08 %, tension std +0.21 % (the residual surrogate adds the line dynamics,
    small at rated: MoorDyn's std is 0.1 % above quasi-static on the reference design). Tolerances
    twice those.
    """
    c2 = build_problem(nine, cases, ["3.2"], model="C2", cache_dir=cache_dir)
    c1 = build_problem(_with(nine, hydro={"solver": "surrogate"}), cases, ["3.2"], model="C1", cache_dir=cache_dir)
    assert _components(c2) == (BEMSurrogate, MooringTensionSurrogate, MooringStatics)
    assert _components(c1) == (BEMSurrogate, MooringTensionQuasiStatic, MooringStatics)
    for prob in (c1, c2):
        prob.run_model()
    get = lambda p, n: np.asarray(p.get_val(f"cases.case_3_2.{n}"))  # noqa: E731
    np.testing.assert_allclose(get(c2, "surge_ts"), get(c1, "surge_ts"), rtol=1e-10, atol=1e-10)
    t1, t2 = get(c1, "fairlead_tension_ts"), get(c2, "fairlead_tension_ts")
    assert_near_equal(t2.mean(), t1.mean(), 0.0016)
    assert_near_equal(t2.std(), t1.std(), 0.0042)


def test_c1_default_on_reference_is_capytaine(design, cases, cache_dir):
    prob = build_problem(design, cases, ["1.2"], cache_dir=cache_dir)
    assert type(prob.model.design.bem) is CapytaineBEM
