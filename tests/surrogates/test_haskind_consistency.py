"""The BEM solutions' own Haskind consistency: the identity, and the dataset's irregular frequencies.

The identities are exact (round-off). The dataset facts are measured on the committed shards and
restated here as found: on designs with a 9 m waterline, Capytaine's heave damping at 2.5 rad/s
is negative, next to the irregular frequency 2.45 rad/s of the interior problem (the second zero
of J_0, 5.52, over 9 m), while the Haskind damping of its own excitation is positive.
"""

import json
from pathlib import Path

import numpy as np
import pytest

from fowt_mdao.physics.haskind import haskind_damping, haskind_factor
from fowt_mdao.surrogates.bem_dataset import DAMPINGS, TARGETS, haskind_consistency, haskind_targets, load_dataset

ROOT = Path(__file__).resolve().parents[2]
ENV = {"water_depth_m": 320.0, "rho": 1025.0, "g": 9.80665}
# NRMSE of Capytaine's Haskind damping against its damping on the shipped model's 180 test
# designs: median and worst per coefficient, with the worst design (measured on the shards)
MEASURED_MEDIAN = {"B11": 0.0103, "B15": 0.0089, "B33": 0.0092, "B55": 0.0083}
MEASURED_WORST = {"B11": (0.0197, 100), "B15": (0.0126, 810), "B33": (0.0708, 202), "B55": (0.0114, 1748)}


@pytest.fixture(scope="module")
def shipped_test_designs():
    """The shipped model's test designs: frequencies, targets and sample ids."""
    meta = json.loads(str(np.load(ROOT / "fowt_mdao" / "data" / "bem_surrogate.npz")["metadata"]))
    data = load_dataset(ROOT / "datasets" / "bem")
    keep = np.isin(data["sample_id"], meta["dataset"]["test_sample_ids"])
    return data["omega"], data["targets"][keep], data["sample_id"][keep]


def test_haskind_targets_replace_only_the_damping_and_are_consistent(shipped_test_designs):
    omega, targets, _ = shipped_test_designs
    h = haskind_targets(omega, targets[:5], ENV)
    other = [k for k, name in enumerate(TARGETS) if name not in DAMPINGS]
    assert np.array_equal(h[:, :, other], targets[:5][:, :, other])
    x = targets[0][:, 8::2] + 1j * targets[0][:, 9::2]
    b = haskind_damping(haskind_factor(omega, ENV["water_depth_m"], ENV["rho"], ENV["g"]), x)
    assert np.array_equal(h[0][:, TARGETS.index("B15")], b[:, 0, 2])
    assert np.max(haskind_consistency(omega, h, ENV)) < 1e-15


def test_the_test_designs_consistency_and_its_worst_designs(shipped_test_designs):
    omega, targets, ids = shipped_test_designs
    nrmse = haskind_consistency(omega, targets, ENV)
    for j, name in enumerate(DAMPINGS):  # median within a tenth, worst within 1 % of the measured
        assert abs(np.median(nrmse[:, j]) - MEASURED_MEDIAN[name]) < 0.1 * MEASURED_MEDIAN[name], name
        worst, sample = MEASURED_WORST[name]
        assert abs(nrmse[:, j].max() - worst) < 0.01 * worst and ids[np.argmax(nrmse[:, j])] == sample, name


def test_negative_heave_damping_at_an_irregular_frequency(shipped_test_designs):
    omega, targets, ids = shipped_test_designs
    t = targets[list(ids).index(202)]
    assert omega[-1] == 2.5
    b33 = t[-1, TARGETS.index("B33")]
    haskind = haskind_targets(omega, t[None], ENV)[0][-1, TARGETS.index("B33")]
    assert b33 < -0.15 * np.abs(t[:, TARGETS.index("B33")]).max() < 0 < haskind
