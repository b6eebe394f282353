"""The shipped BEM surrogate on its own held-out test designs, against their committed Capytaine solutions.

The model file names its dataset (``n_designs``, the sample ids of each split and a hash of the
arrays it was trained on); the test designs' Capytaine targets come from ``datasets/bem/shards``,
so no Capytaine runs here. NRMSE as in ``test_bem_holdout.py``: RMS error over the 113 frequencies
over the coefficient's peak |value|, per design and per coefficient, the damping from the predicted
excitation (Haskind). Each coefficient's worst may grow by at most a fifth of its measured value,
the median by a tenth: a retrained or damaged model file that is worse on any coefficient fails.
"""

from pathlib import Path

import numpy as np
import pytest

from fowt_mdao.surrogates.bem_dataset import TARGETS, design_nrmse, first_designs, load_dataset
from fowt_mdao.surrogates.bem_surrogate import BemPredictor
from fowt_mdao.surrogates.bem_train import DATASET_ARRAYS
from fowt_mdao.surrogates.training import content_hash

ROOT = Path(__file__).resolve().parents[2]
# measured with the shipped model on its test designs: worst and median NRMSE over the designs
# (120 designs); the worst X3_im comes from one design, sample id 1057
MEASURED_WORST = {
    "A11": 0.0088, "A15": 0.0112, "A33": 0.0754, "A55": 0.0324,
    "B11": 0.0263, "B15": 0.0198, "B33": 0.1661, "B55": 0.0233,
    "X1_re": 0.0261, "X1_im": 0.0086, "X3_re": 0.0179, "X3_im": 0.3152, "X5_re": 0.0273, "X5_im": 0.0078,
}  # fmt: skip
MEASURED_MEDIAN = {
    "A11": 0.0019, "A15": 0.0025, "A33": 0.0077, "A55": 0.0038,
    "B11": 0.0112, "B15": 0.0102, "B33": 0.0244, "B55": 0.0092,
    "X1_re": 0.0055, "X1_im": 0.0027, "X3_re": 0.0043, "X3_im": 0.0154, "X5_re": 0.0052, "X5_im": 0.0022,
}  # fmt: skip


@pytest.fixture(scope="module")
def shipped():
    model = BemPredictor.load(ROOT / "fowt_mdao" / "data" / "bem_surrogate.npz")
    data = first_designs(load_dataset(ROOT / "datasets" / "bem"), model.metadata["dataset"]["n_designs"], "shards")
    return model, data


def test_model_file_names_the_committed_dataset(shipped):
    model, data = shipped
    ds = model.metadata["dataset"]
    assert ds["content_sha256"] == content_hash({k: data[k] for k in DATASET_ARRAYS})
    splits = [set(ds[f"{name}_sample_ids"]) for name in ("train", "validation", "test")]
    assert sum(map(len, splits)) == len(set().union(*splits)) == data["sample_id"].size


def test_nrmse_per_coefficient_on_the_test_designs(shipped):
    model, data = shipped
    rows = np.flatnonzero(np.isin(data["sample_id"], model.metadata["dataset"]["test_sample_ids"]))
    nrmse = design_nrmse(model, data["draft"][rows], data["radii"][rows], data["omega"], data["targets"][rows])
    worse = {
        name: (round(float(nrmse[:, j].max()), 4), round(float(np.median(nrmse[:, j])), 4))
        for j, name in enumerate(TARGETS)
        if nrmse[:, j].max() > 1.2 * MEASURED_WORST[name] or np.median(nrmse[:, j]) > 1.1 * MEASURED_MEDIAN[name]
    }
    assert not worse, f"(worst, median) NRMSE above 1.2x / 1.1x their measured values: {worse}"
