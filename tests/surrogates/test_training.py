"""Training utilities: split by design, selection rule, numpy predictor equal to the torch network.

Assertions here without a measurement beside them are exact identities and closed forms: their
tolerance is floating-point round-off (measured at most 2.8e-16).
"""

from pathlib import Path

import numpy as np
import pytest
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.surrogates.metrics import metrics
from fowt_mdao.surrogates.mlp import Mlp, Scaler

ROOT = Path(__file__).resolve().parents[2]
torch = pytest.importorskip("torch")
from fowt_mdao.surrogates.training import Hyper, Trial, search, select, split_by_group  # noqa: E402


def test_split_shares_no_group():
    groups = np.repeat(np.arange(50), 7)
    tr, va, te = split_by_group(groups, seed=3)
    sets = [set(groups[i]) for i in (tr, va, te)]
    assert sets[0].isdisjoint(sets[1]) and sets[0].isdisjoint(sets[2]) and sets[1].isdisjoint(sets[2])
    assert len(tr) + len(va) + len(te) == groups.size and len(sets[0]) == 40


def _trial(params, mse):
    return Trial(Hyper(1, params, "relu", 1e-3), mse, 1, params, Mlp([], [], "relu"))


def test_selection_takes_the_smallest_within_five_percent():
    trials = [_trial(1000, 1.00), _trial(100, 1.04), _trial(10, 1.2), _trial(500, 1.01)]
    assert select(trials).n_parameters == 100
    assert select(trials, tolerance=0.0).n_parameters == 1000


def test_search_learns_a_smooth_function_and_numpy_matches_torch():
    rng = np.random.default_rng(0)
    groups = np.repeat(np.arange(60), 20)
    x = np.column_stack([np.repeat(rng.uniform(0, 1, 60), 20), np.tile(np.linspace(0, 1, 20), 60)])
    y = np.column_stack([np.sin(3 * x[:, 0]) * x[:, 1], x[:, 0] ** 2 + 0.5 * x[:, 1]])
    grid = [
        Hyper(1, 16, "sigmoid", 0.01, max_epochs=150, batch_size=128, patience=20),
        Hyper(2, 32, "relu", 0.005, max_epochs=150, batch_size=128, patience=20),
    ]
    res = search(x, y, groups, grid, seed=1)
    tr, va, te = res.split
    pred = res.y_scaler.inverse(res.chosen.model(res.x_scaler.transform(x[te])))
    assert metrics(y[te, 0], pred[:, 0])["R2"] > 0.98 and metrics(y[te, 1], pred[:, 1])["R2"] > 0.98
    # the numpy forward pass reproduces a torch network with the same weights
    m = res.chosen.model
    net = torch.nn.Sequential(
        *sum(
            (
                [
                    torch.nn.Linear(w.shape[1], w.shape[0]),
                    torch.nn.Sigmoid() if m.activation == "sigmoid" else torch.nn.ReLU(),
                ]
                for w in m.weights
            ),
            [],
        )[:-1]
    ).double()
    lin = [layer for layer in net if isinstance(layer, torch.nn.Linear)]
    for layer, w, b in zip(lin, m.weights, m.biases, strict=True):
        layer.weight.data, layer.bias.data = torch.tensor(w), torch.tensor(b)
    z = res.x_scaler.transform(x[:5])
    assert_near_equal(net(torch.tensor(z)).detach().numpy(), m(z), 1e-12)


def test_plateaus_halve_the_learning_rate_and_parallel_search_equals_serial():
    rng = np.random.default_rng(2)
    groups = np.repeat(np.arange(40), 15)
    x = rng.uniform(-1, 1, (600, 2))
    y = np.column_stack([np.sin(3 * x[:, 0]) * x[:, 1]])
    base = dict(max_epochs=60, batch_size=64, patience=60)
    grid = [Hyper(1, 8, "sigmoid", 0.05, **base), Hyper(1, 8, "sigmoid", 0.05, lr_patience=2, **base)]
    serial, parallel = search(x, y, groups, grid, seed=0), search(x, y, groups, grid, seed=0, workers=2)
    constant, halved = serial.trials
    assert constant.final_lr == 0.05 and 1e-5 <= halved.final_lr <= 0.05 / 2
    for a, b in zip(serial.trials, parallel.trials, strict=True):
        assert a.val_mse == b.val_mse and all(np.array_equal(u, v) for u, v in zip(a.model.weights, b.model.weights))


@pytest.mark.parametrize(
    ("edit", "key"),
    [({"depth": None}, "depth"), ({"dropout": 0.1}, "dropout"), ({"target_scaling": "octave"}, "target_scaling")],
)
def test_training_config_errors_name_the_file_and_key(tmp_path, edit, key):
    import yaml

    from fowt_mdao.config import InputError
    from fowt_mdao.surrogates.bem_train import load_bem_training_config

    cfg = yaml.safe_load((ROOT / "datasets" / "bem_training_quick.yaml").read_text()) | edit
    cfg = {k: v for k, v in cfg.items() if v is not None}
    path = tmp_path / "train.yaml"
    path.write_text(yaml.safe_dump(cfg))
    with pytest.raises(InputError, match=key) as err:
        load_bem_training_config(path)
    assert str(path) in str(err.value)
    assert load_bem_training_config(ROOT / "datasets" / "bem_training_quick.yaml")["lr_patience"] == 10


def test_init_seeds_train_each_configuration_from_each_initialisation(tmp_path):
    """A configuration's own init seed replaces the search's for its weights only; the split stays."""
    import yaml

    from fowt_mdao.config import InputError
    from fowt_mdao.surrogates.bem_train import grid_from, load_bem_training_config

    rng = np.random.default_rng(4)
    groups = np.repeat(np.arange(30), 10)
    x = rng.uniform(-1, 1, (300, 2))
    y = np.column_stack([np.sin(3 * x[:, 0]) * x[:, 1]])
    base = dict(max_epochs=20, batch_size=64, patience=20)
    grid = [Hyper(1, 8, "sigmoid", 0.05, **base, init_seed=s) for s in (None, 0, 5)]
    own, same, other = search(x, y, groups, grid, seed=0).trials
    assert all(np.array_equal(u, v) for u, v in zip(own.model.weights, same.model.weights, strict=True))
    assert not np.array_equal(own.model.weights[0], other.model.weights[0])
    cfg = yaml.safe_load((ROOT / "datasets" / "bem_training_quick.yaml").read_text())
    expanded = grid_from(cfg)
    assert len(expanded) == len(grid_from(cfg | {"init_seeds": [1]})) * len(cfg["init_seeds"])
    assert [h.init_seed for h in expanded[: len(cfg["init_seeds"])]] == cfg["init_seeds"]
    path = tmp_path / "train.yaml"
    path.write_text(yaml.safe_dump(cfg | {"init_seeds": [1, 1]}))
    with pytest.raises(InputError, match="init_seeds = \\[1, 1\\]: must be a non-empty list of distinct integers"):
        load_bem_training_config(path)


def test_n_designs_fixes_the_training_set(tmp_path):
    """``n_designs`` keeps sample ids 0 .. n-1 of the committed shards; more than the gapless ids is an input error."""
    import yaml

    from fowt_mdao.config import InputError
    from fowt_mdao.surrogates.bem_dataset import first_designs, load_dataset
    from fowt_mdao.surrogates.bem_train import load_bem_training_config

    data = load_dataset(ROOT / "datasets" / "bem")
    kept = first_designs(data, 40, ROOT / "datasets" / "bem")
    assert np.array_equal(kept["sample_id"], np.arange(40)) and kept["targets"].shape[0] == 40
    assert np.array_equal(kept["omega"], data["omega"]) and first_designs(data, None, "x") is data
    with pytest.raises(InputError, match="n_designs") as err:
        first_designs(data, data["sample_id"].size + 1, ROOT / "datasets" / "bem")
    assert f"at most {data['sample_id'].size}" in str(err.value)
    cfg = yaml.safe_load((ROOT / "datasets" / "bem_training_quick.yaml").read_text()) | {"n_designs": 0}
    path = tmp_path / "train.yaml"
    path.write_text(yaml.safe_dump(cfg))
    with pytest.raises(InputError, match="n_designs = 0: must be a positive integer"):
        load_bem_training_config(path)


def test_metrics_by_hand():
    m = metrics(np.array([1.0, 2.0, 3.0]), np.array([1.0, 2.0, 4.0]))
    assert_near_equal([m["MSE"], m["MAE"], m["R2"]], [1 / 3, 1 / 3, 1 - 1 / 2], 1e-12)
    assert_near_equal(m["NRMSE_range"], np.sqrt(1 / 3) / 2, 1e-12)
    assert_near_equal(Scaler.fit(np.array([[1.0], [3.0]])).transform(np.array([[3.0]])), [[1.0]], 1e-12)


def test_input_scaling_folds_into_the_first_layer():
    """Mlp(scaler(x)) == Mlp.with_input_scaling(scaler)(x) for a random network and scaler."""
    rng = np.random.default_rng(3)
    net = Mlp([rng.normal(size=(5, 3)), rng.normal(size=(2, 5))], [rng.normal(size=5), rng.normal(size=2)], "sigmoid")
    x = rng.normal(10.0, 4.0, size=(7, 3))
    scaler = Scaler.fit(x)
    np.testing.assert_allclose(net.with_input_scaling(scaler)(x), net(scaler.transform(x)), rtol=1e-12, atol=1e-12)
