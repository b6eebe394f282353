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

from fowt_mdao.surrogates.bem_dataset import (
    EXCITATIONS,
    TARGETS,
    design_nrmse,
    excitation_nrmse,
    first_designs,
    load_dataset,
)
from fowt_mdao.surrogates.bem_surrogate import BemPredictor
from fowt_mdao.surrogates.bem_train import DATASET_ARRAYS
from fowt_mdao.surrogates.training import content_hash

ROOT = Path(__file__).resolve().parents[2]
# measured with the shipped model on its test designs: worst and median NRMSE over the designs
# (180 designs); the worst B33 is sample 1628's, the worst X3_im (a component near zero) 1057's
MEASURED_WORST = {
    "A11": 0.0068, "A15": 0.0117, "A33": 0.0355, "A55": 0.0126,
    "B11": 0.0233, "B15": 0.0136, "B33": 0.0665, "B55": 0.0139,
    "X1_re": 0.0138, "X1_im": 0.0049, "X3_re": 0.0138, "X3_im": 0.4248, "X5_re": 0.0134, "X5_im": 0.0037,
}  # fmt: skip
MEASURED_MEDIAN = {
    "A11": 0.0014, "A15": 0.0016, "A33": 0.0038, "A55": 0.0022,
    "B11": 0.0111, "B15": 0.0092, "B33": 0.0154, "B55": 0.0084,
    "X1_re": 0.0029, "X1_im": 0.0010, "X3_re": 0.0027, "X3_im": 0.0081, "X5_re": 0.0025, "X5_im": 0.0008,
}  # fmt: skip
# the excitation as one complex coefficient per DOF (excitation_nrmse): worst and median
MEASURED_COMPLEX_WORST = {"X1": 0.0050, "X3": 0.0138, "X5": 0.0037}
MEASURED_COMPLEX_MEDIAN = {"X1": 0.0012, "X3": 0.0027, "X5": 0.0008}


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


@pytest.mark.parametrize(
    ("score", "names", "worst", "median"),
    [
        (design_nrmse, TARGETS, MEASURED_WORST, MEASURED_MEDIAN),
        (excitation_nrmse, EXCITATIONS, MEASURED_COMPLEX_WORST, MEASURED_COMPLEX_MEDIAN),
    ],
    ids=["per-coefficient", "complex-excitation"],
)
def test_nrmse_on_the_test_designs(shipped, score, names, worst, median):
    """Per column (the 14 targets, or X1, X3, X5 as complex coefficients): worst and median, as measured."""
    model, data = shipped
    rows = np.flatnonzero(np.isin(data["sample_id"], model.metadata["dataset"]["test_sample_ids"]))
    nrmse = score(model, data["draft"][rows], data["radii"][rows], data["omega"], data["targets"][rows])
    worse = {
        name: (round(float(nrmse[:, j].max()), 4), round(float(np.median(nrmse[:, j])), 4))
        for j, name in enumerate(names)
        if nrmse[:, j].max() > 1.2 * worst[name] or np.median(nrmse[:, j]) > 1.1 * median[name]
    }
    assert not worse, f"(worst, median) NRMSE above 1.2x / 1.1x their measured values: {worse}"
