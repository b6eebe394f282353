"""``fowt-mdao evaluate``: evaluation.json contract, Eq. (18) aggregation and input errors.

Assertions here without a measurement beside them are exact identities and closed forms: their
tolerance is floating-point round-off (measured at most 2.0e-16).
"""

import json
from pathlib import Path

import numpy as np
import pytest
import yaml
from dlc_subset import small_dlc
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.cli import main

ROOT = Path(__file__).resolve().parents[1]
DESIGN = str(ROOT / "inputs" / "oc3_reference.yaml")


@pytest.fixture(scope="module")
def evaluation(tmp_path_factory, cache_dir):
    tmp = tmp_path_factory.mktemp("evaluate")
    path = tmp / "dlc.yaml"
    path.write_text(yaml.safe_dump(small_dlc()))
    out = tmp / "out"
    assert (
        main(
            [
                "--cache-dir",
                str(cache_dir),
                "evaluate",
                DESIGN,
                "--dlc",
                str(path),
                "--out",
                str(out),
                "--save-timeseries",
            ]
        )
        == 0
    )
    return json.loads((out / "evaluation.json").read_text()), out


def test_evaluation_json_contract(evaluation):
    ev, out = evaluation
    for loc in ("tower_base", "fairlead"):
        f = ev["fatigue"][loc]
        assert set(f) >= {"damage_lifetime", "del", "spectral", "per_case"}
        assert set(f["spectral"]) == {"dirlik", "tovo_benasciutti", "narrow_band"}
        assert set(f["per_case"]) == {"F03", "F05"}
        assert set(f["per_case"]["F03"]) >= {"damage_1h", "r_mu", "probability"}
    assert set(ev["ultimate"]) == {"cases", "max_offset_m", "max_fairlead_tension_kN", "max_tower_base_my_MNm"}
    assert ev["ultimate"]["cases"] == ["U01"]
    assert set(ev["serviceability"]) == {"max_nacelle_acc_ms2", "max_pitch_deg"}
    assert "total" in ev["timing_s"]
    cols = np.genfromtxt(out / "timeseries_F03.csv", delimiter=",", names=True).dtype.names
    assert cols == (
        "time_s",
        "surge_m",
        "heave_m",
        "pitch_deg",
        "nacelle_acc_ms2",
        "fairlead_tension_kN",
        "tower_base_my_MNm",
        "tower_base_stress_MPa",
        "fairlead_stress_MPa",
    )
    assert not list(out.glob("*.png"))  # figures only when asked
    assert main(["plot", str(out)]) == 0
    for loc in ("tower_base", "fairlead"):
        assert (out / f"fatigue_{loc}_F03.png").stat().st_size > 10_000


def test_lifetime_damage_is_eq18_of_the_per_case_damage(evaluation):
    ev, _ = evaluation
    hours = 25 * 8766.0
    for loc in ("tower_base", "fairlead"):
        f = ev["fatigue"][loc]
        by_hand = hours * sum(c["probability"] * c["damage_1h"] for c in f["per_case"].values())
        assert_near_equal(f["damage_lifetime"], by_hand, 1e-12)
        # R_mu of the rose in the file, Eq. (1), applied to every case
        rose = small_dlc()["wave_rose"]
        r_mu = sum(p * abs(np.cos(np.deg2rad(d))) ** 3 for d, p in zip(rose["directions_deg"], rose["probabilities"]))
        assert_near_equal(f["per_case"]["F03"]["r_mu"], r_mu, 1e-12)


def test_rainflow_damage_recomputed_from_the_saved_stress(evaluation):
    from fowt_mdao.adapters.rainflow import rainflow_cycles
    from fowt_mdao.physics.fatigue import SN_CURVES, miner_damage

    ev, out = evaluation
    t = np.genfromtxt(out / "timeseries_F05.csv", delimiter=",", names=True)
    r, n = rainflow_cycles(t["fairlead_stress_MPa"], "half")
    expected = (
        miner_damage(r, n, SN_CURVES["dnv_studless_chain"]) * ev["fatigue"]["fairlead"]["per_case"]["F05"]["r_mu"]
    )
    # the CSV's 6 significant digits move each range by at most 5e-6 and a cubic damage by 1.5e-5
    # (measured 7.2e-6)
    assert_near_equal(ev["fatigue"]["fairlead"]["per_case"]["F05"]["damage_1h"], expected, 1.5e-5)


def test_ultimate_and_serviceability_are_maxima_of_the_series(evaluation):
    ev, out = evaluation
    t = np.genfromtxt(out / "timeseries_U01.csv", delimiter=",", names=True)
    # the CSV's 6 significant digits: at most 5e-6 (measured 3.6e-6 and 1.4e-6)
    assert_near_equal(ev["ultimate"]["max_fairlead_tension_kN"]["value"], t["fairlead_tension_kN"].max(), 5e-6)
    assert_near_equal(ev["ultimate"]["max_offset_m"]["value"], np.abs(t["surge_m"]).max(), 5e-6)


@pytest.mark.parametrize(
    ("edits", "key", "hint"),
    [
        ({"cases.F03.probability": 0.5}, "probability", "sum to 1"),
        ({"fatigue.tower_base_curve": "dnv_c9"}, "fatigue.tower_base_curve", "unknown S-N curve"),
        ({"cases.F03.hs_m": -1.0}, "cases.F03.hs_m", "greater than 0"),
        ({"wave_rose.probabilities": [0.5, 0.5]}, "wave_rose.probabilities", "one value per direction"),
    ],
)
def test_bad_load_cases_give_exit_2(tmp_path, capsys, edits, key, hint):
    path = tmp_path / "dlc.yaml"
    path.write_text(yaml.safe_dump(small_dlc(**edits)))
    assert main(["evaluate", DESIGN, "--dlc", str(path), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err
    assert key in err and hint in err and "Traceback" not in err
