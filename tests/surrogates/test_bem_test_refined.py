"""The shipped BEM surrogate's test designs re-solved on the refined lidded mesh (``datasets/bem_test_refined``).

The designs were solved by ``benchmarks/bem_test_refined.py`` with the mesh rule of
``datasets/bem_dataset_refined.yaml``; nothing is solved here. Scores as the benchmark's
(:func:`solution_nrmse`: per design and coefficient, over the reference's peak, the excitation as one
complex coefficient), measured on the committed files: the dataset's uniform mesh against the
refined one is a property of the two solutions and held to 1 % of its measured worst; the shipped
model may grow by at most a fifth of its measured worst and a tenth of its median, as in
``test_bem_test_designs.py``.
"""

import json
from pathlib import Path

import numpy as np
import pytest

from fowt_mdao.config import load_bem_dataset_config
from fowt_mdao.surrogates.bem_dataset import (
    DAMPINGS,
    MESH_KEYS,
    SOLUTION_COLUMNS,
    haskind_consistency,
    load_dataset,
    predicted_targets,
    solution_nrmse,
)
from fowt_mdao.surrogates.bem_surrogate import BemPredictor

ROOT = Path(__file__).resolve().parents[2]
# measured on the 180 designs: the uniform mesh's worst NRMSE per column and its sample id (B33:
# sample 1082, whose B33 at 2.0 rad/s is 0.055 of its peak on the uniform mesh, 0.815 on the refined)
UNIFORM_MESH_WORST = {
    "A11": (0.0025, 112), "A15": (0.0005, 1466), "A33": (0.0034, 1070), "A55": (0.0005, 162),
    "B11": (0.0263, 760), "B15": (0.0078, 1748), "B33": (0.0715, 1082), "B55": (0.0043, 1070),
    "X1": (0.0139, 760), "X3": (0.0114, 174), "X5": (0.0037, 1466),
}  # fmt: skip
# the shipped model against the refined mesh: worst and median per column
MODEL_WORST = {
    "A11": 0.0063, "A15": 0.0117, "A33": 0.0356, "A55": 0.0127, "B11": 0.0249, "B15": 0.0186,
    "B33": 0.0679, "B55": 0.0155, "X1": 0.0139, "X3": 0.0139, "X5": 0.0044,
}  # fmt: skip
MODEL_MEDIAN = {
    "A11": 0.0016, "A15": 0.0015, "A33": 0.0041, "A55": 0.0022, "B11": 0.0127, "B15": 0.0096,
    "B33": 0.0172, "B55": 0.0083, "X1": 0.0034, "X3": 0.0039, "X5": 0.0013,
}  # fmt: skip
# each damping's Haskind gap (haskind_consistency), worst over the designs, on either mesh
REFINED_HASKIND_WORST = {"B11": 0.0131, "B15": 0.0117, "B33": 0.0343, "B55": 0.0114}
UNIFORM_HASKIND_WORST = {"B11": 0.0197, "B15": 0.0126, "B33": 0.0708, "B55": 0.0114}


@pytest.fixture(scope="module")
def meshes():
    """The shipped model, its test designs on the uniform mesh (datasets/bem) and on the refined one."""
    model = BemPredictor.load(ROOT / "fowt_mdao" / "data" / "bem_surrogate.npz")
    parts = [dict(np.load(f)) for f in sorted((ROOT / "datasets" / "bem_test_refined").glob("design_*.npz"))]
    refined = {k: np.stack([p[k] for p in parts]) for k in parts[0]}
    uniform = load_dataset(ROOT / "datasets" / "bem")
    rows = np.searchsorted(uniform["sample_id"], refined["sample_id"])
    return model, {k: (v if k == "omega" else v[rows]) for k, v in uniform.items()}, refined


def test_the_designs_are_the_model_test_designs_on_the_refined_rule(meshes):
    model, uniform, refined = meshes
    assert refined["sample_id"].tolist() == sorted(model.metadata["dataset"]["test_sample_ids"])
    for key in ("sample_id", "draft", "radii"):
        assert np.array_equal(refined[key], uniform[key]), key
    assert all(np.array_equal(om, uniform["omega"]) for om in refined["omega"])
    rule = load_bem_dataset_config(ROOT / "datasets" / "bem_dataset_refined.yaml").model_dump(include=set(MESH_KEYS))
    assert {json.loads(str(m)) == rule for m in refined["mesh"]} == {True}


def test_the_uniform_mesh_against_the_refined_one(meshes):
    _, uniform, refined = meshes
    nrmse = solution_nrmse(uniform["targets"], refined["targets"])
    ids = refined["sample_id"]
    found = {c: (round(float(v.max()), 4), int(ids[np.argmax(v)])) for c, v in zip(SOLUTION_COLUMNS, nrmse.T)}
    for name, (worst, sample) in UNIFORM_MESH_WORST.items():
        assert abs(found[name][0] - worst) <= 0.01 * worst + 5e-5 and found[name][1] == sample, (name, found[name])


def test_the_shipped_model_against_the_refined_mesh(meshes):
    model, _, refined = meshes
    predicted = predicted_targets(model, refined["draft"], refined["radii"], refined["omega"][0])
    nrmse = solution_nrmse(predicted, refined["targets"])
    worse = {
        name: (round(float(v.max()), 4), round(float(np.median(v)), 4))
        for name, v in zip(SOLUTION_COLUMNS, nrmse.T, strict=True)
        if v.max() > 1.2 * MODEL_WORST[name] or np.median(v) > 1.1 * MODEL_MEDIAN[name]
    }
    assert not worse, f"(worst, median) NRMSE above 1.2x / 1.1x their measured values: {worse}"


def test_the_refined_mesh_is_consistent_where_the_uniform_one_is_not(meshes):
    """Each damping's Haskind gap (against the Haskind damping of the mesh's own excitation), worst over the designs."""
    model, uniform, refined = meshes
    env = model.metadata["environment"]
    for data, measured in ((refined, REFINED_HASKIND_WORST), (uniform, UNIFORM_HASKIND_WORST)):
        worst = haskind_consistency(refined["omega"][0], data["targets"], env).max(axis=0)
        for j, name in enumerate(DAMPINGS):
            assert abs(worst[j] - measured[name]) <= 0.01 * measured[name], (name, worst[j])
