"""The shipped BEM surrogate on four spars it never saw, against Capytaine (``tests/data/bem_holdout.npz``).

NRMSE of a coefficient: RMS error over the 113 frequencies over the coefficient's peak |value| in
Capytaine's solution, per design and per coefficient (never pooled across coefficients of
different units). The hold-out set comes from ``benchmarks/bem_holdout.py`` (its own seed, checked
against the 1,800 dataset designs). Each coefficient's worst NRMSE may grow by at most half its
measured value, so a retrained or damaged model file that is worse on any coefficient fails here.
"""

import json
from pathlib import Path

import numpy as np
import pytest

from fowt_mdao.surrogates.bem_dataset import TARGETS, design_nrmse
from fowt_mdao.surrogates.bem_surrogate import BemPredictor

ROOT = Path(__file__).resolve().parents[2]
# worst NRMSE over the four designs, measured with the shipped model (damping from its excitation by
# the Haskind relation; the networks' own damping outputs had B33 11.4 %, B11 0.5 %, B15 0.3 %,
# B55 0.3 %, and B33 went down to -19 % of its peak; an earlier network's to -33 %)
MEASURED_WORST = {
    "A11": 0.0026, "A15": 0.0028, "A33": 0.0063, "A55": 0.0036,
    "B11": 0.0130, "B15": 0.0111, "B33": 0.0247, "B55": 0.0114,
    "X1_re": 0.0055, "X1_im": 0.0014, "X3_re": 0.0101, "X3_im": 0.0143, "X5_re": 0.0053, "X5_im": 0.0021,
}  # fmt: skip
MEASURED_MEDIAN = 0.0036


@pytest.fixture(scope="module")
def holdout():
    data = np.load(ROOT / "tests" / "data" / "bem_holdout.npz")
    assert json.loads(str(data["metadata"]))["seed"] != 20261213  # not the training dataset's draw
    sur = BemPredictor.load(ROOT / "fowt_mdao" / "data" / "bem_surrogate.npz")
    nrmse = design_nrmse(sur, data["draft"], data["radii"], data["omega"], data["targets"])
    predictions = [sur.predict(float(d), r, data["omega"]) for d, r in zip(data["draft"], data["radii"], strict=True)]
    return nrmse, predictions


def test_nrmse_per_coefficient_on_unseen_spars(holdout):
    nrmse, _ = holdout
    assert np.median(nrmse) < 1.5 * MEASURED_MEDIAN
    worst = dict(zip(TARGETS, nrmse.max(axis=0), strict=True))
    bad = {k: round(v, 4) for k, v in worst.items() if v > 1.5 * MEASURED_WORST[k]}
    assert not bad, f"coefficients worse than 1.5x their measured worst NRMSE: {bad}"


def test_predicted_radiation_damping_is_not_negative(holdout):
    """Haskind's damping is non-negative by construction (the network's own went down to -33 % of the peak)."""
    _, predictions = holdout
    for h in predictions:
        for i in range(3):
            b = h.damping[:, i, i]
            assert b.min() >= 0.0


def test_haskind_damping_beats_the_networks_own(holdout):
    """The networks' own damping outputs, kept but unused: B33 worst 11.4 % and down to -19 % of its
    peak on these spars, against Haskind's 2.5 % (4.6x); held at Haskind's being 2x better."""
    _, predictions = holdout
    data = np.load(ROOT / "tests" / "data" / "bem_holdout.npz")
    sur = BemPredictor.load(ROOT / "fowt_mdao" / "data" / "bem_surrogate.npz")
    k = TARGETS.index("B33")
    own, haskind, lowest = 0.0, 0.0, 0.0
    for d, r, t, h in zip(data["draft"], data["radii"], data["targets"], predictions, strict=True):
        y, peak = sur.network_outputs(sur.features(float(d), r, data["omega"]))[:, k], np.abs(t[:, k]).max()
        own = max(own, np.sqrt(np.mean((y - t[:, k]) ** 2)) / peak)
        haskind = max(haskind, np.sqrt(np.mean((h.damping[:, 1, 1] - t[:, k]) ** 2)) / peak)
        lowest = min(lowest, y.min() / peak)
    assert own > 2.0 * haskind and lowest < 0.0
