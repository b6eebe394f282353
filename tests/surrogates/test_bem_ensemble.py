"""An ensemble model file (``ensemble: init_seeds``): the mean of the single trainings it holds.

Trainings are deterministic per init seed (one thread, seeded), so the ensemble of seeds 1 and 2
must reproduce the mean of the networks trained alone with those seeds: to round-off in the
network's outputs (A and X) and their design Jacobian (held at 1e-15 of each one's peak). The
damping is Haskind's of the mean excitation, not the mean damping.
"""

from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("torch")
from fowt_mdao.surrogates.bem_surrogate import BemPredictor  # noqa: E402
from fowt_mdao.surrogates.bem_train import train_bem_surrogate  # noqa: E402
from fowt_mdao.surrogates.mlp import Ensemble, Mlp  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
TRAINING = dict(
    depth=[1], width=[8], activation=["sigmoid"], learning_rate=[0.01], max_epochs=5, batch_size=4, patience=5,
    seed=0, tolerance=0.05,
)  # fmt: skip


@pytest.fixture(scope="module")
def models(tiny_bem_dataset):
    tmp, cfg = tiny_bem_dataset
    out = {}
    for name, extra in {
        "ensemble": {"init_seeds": [1, 2], "ensemble": "init_seeds"},
        "seed1": {"init_seeds": [1]},
        "seed2": {"init_seeds": [2]},
    }.items():
        train_bem_surrogate(tmp / "data", cfg, TRAINING | extra, tmp / f"{name}.npz", echo=lambda _: None)
        out[name] = BemPredictor.load(tmp / f"{name}.npz")
    return out


def test_the_file_holds_both_members_and_says_so(models):
    ens = models["ensemble"]
    assert isinstance(ens.model, Ensemble) and len(ens.model.members) == 2
    assert all(isinstance(m, Mlp) for m in ens.model.members) and isinstance(models["seed1"].model, Mlp)
    assert ens.metadata["ensemble"]["init_seeds"] == [1, 2] and ens.metadata["ensemble"]["val_mse"] > 0.0


def test_the_ensemble_is_the_mean_of_the_single_trainings(models):
    ens, one, two = models["ensemble"], models["seed1"], models["seed2"]
    draft, radii = 100.0, np.array([6.0, 5.0, 7.0, 4.0, 5.0, 6.0, 8.0, 5.0, 6.0])
    omega = np.array([0.4, 0.6, 0.8])
    features = ens.features(draft, radii, omega)
    mean = 0.5 * (one.network_outputs(features) + two.network_outputs(features))
    got = ens.network_outputs(features)
    assert np.abs(got - mean).max() <= 1e-15 * np.abs(mean).max()  # measured 5.0e-19 of the peak
    columns = [k for k in range(14) if not 4 <= k < 8]  # A and X; the damping is Haskind's of the mean X
    jac = ens.output_jacobian(draft, radii, omega)[:, columns]
    jac_mean = 0.5 * (one.output_jacobian(draft, radii, omega) + two.output_jacobian(draft, radii, omega))[:, columns]
    assert np.abs(jac - jac_mean).max() <= 1e-15 * np.abs(jac_mean).max()  # measured 1.9e-16 of the peak
