"""mooring-train on synthetic shards: Delta search, per-sample Table 15 metrics, the model predicts series."""

from pathlib import Path

import numpy as np
import pytest
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.config.errors import InputError
from fowt_mdao.physics.mooring import ChainProperties
from fowt_mdao.surrogates.domain_errors import SurrogateDomainError
from fowt_mdao.surrogates.mooring_baseline import BaselinePhysics, quasi_static_loads, sample_layout
from fowt_mdao.surrogates.mooring_dataset import VARIABLES

pytest.importorskip("torch")
from fowt_mdao.surrogates.mooring_surrogate import MooringPredictor  # noqa: E402
from fowt_mdao.surrogates.mooring_train import load_records, train_mooring_surrogate  # noqa: E402
from fowt_mdao.surrogates.training import content_hash  # noqa: E402

#: OC3's chain (Table 11, ``inputs/oc3_reference.yaml``) and sea water: the quasi-static baseline's constants
PHYSICS = BaselinePhysics(ChainProperties(2.0e4, 85.6e9, -3.93e7, 1.8), 1025.0, 9.80665)


def _motions(n: int, n_t: int, dt: float, lengths: tuple[float, float]):
    rng = np.random.default_rng(1)
    t = np.arange(n_t) * dt
    base = np.array([0.07, 5.2, -70.0, 845.2, -320.0, 902.2, -90.0, 11.4, 0.14, 2.0, 8.0])  # VARIABLES order
    variables = np.tile(base, (n, 1))
    variables[:, VARIABLES.index("line_length_m")] = rng.uniform(*lengths, n)
    amp = rng.uniform(0.5, 2.0, n)
    x_f = amp[:, None] * sum(np.sin(2 * np.pi * f * t[None, :] + rng.uniform(0, 6, (n, 1))) for f in (0.05, 0.13, 0.27))
    return variables, x_f, -70.0 + 0.2 * x_f


def _write(path, variables, x_f, z_f, fx, fz):
    (path / "shards").mkdir(parents=True)
    np.savez(
        path / "shards" / "shard_00000.npz",
        sample_id=np.arange(variables.shape[0]),
        variables=variables,
        x_f=x_f.astype(np.float32),
        z_f=z_f.astype(np.float32),
        fx=fx.astype(np.float32),
        fz=fz.astype(np.float32),
    )


def _shards(path, n=30, n_t=400, dt=0.1):
    """Synthetic loads: a linear spring on the motion 2 s earlier, stiffer for shorter lines."""
    variables, x_f, z_f = _motions(n, n_t, dt, (880.0, 920.0))
    stiff = (920.0 - variables[:, VARIABLES.index("line_length_m")])[:, None]  # shorter line: stiffer
    fx = (700.0 + 30.0 * stiff * np.roll(x_f, 20, axis=1)) * 1e3  # responds to the motion 2 s earlier
    _write(path, variables, x_f, z_f, fx, 0.8 * fx)


def _config(**over) -> dict:
    """A small training configuration (keys as in datasets/mooring_training*.yaml)."""
    base = dict(depth=[1], activation=["relu"], learning_rate=[0.005], batch_size=256, seed=0, tolerance=0.05)
    return base | over


DOMAIN = {
    "chain_diameter_m": [0.06, 0.08],
    "line_length_m": [880.0, 920.0],
    "height_m": [240.0, 260.0],
    "span_m": [830.0, 850.0],
}


def test_train_and_predict(tmp_path):
    _shards(tmp_path / "data")
    cfg = _config(delta_s=[0.1, 4.0], width=[32], max_epochs=80, patience=15, row_stride=2)
    meta = train_mooring_surrogate(
        tmp_path / "data", cfg, 0.1, tmp_path / "m.npz", DOMAIN, PHYSICS, echo=lambda _: None
    )
    assert meta["delta_s"] == 4.0  # a 2 s lag of broadband motion needs the wider window
    # the model file names its dataset: every sample in exactly one split, and the content's hash
    recs = load_records(tmp_path / "data")
    splits = [set(meta[f"{s}_sample_ids"]) for s in ("train", "validation", "test")]
    assert set.union(*splits) == set(recs["sample_id"].tolist()) and sum(map(len, splits)) == recs["sample_id"].size
    assert meta["content_sha256"] == content_hash(recs)
    assert set(meta["test_metrics"]) == {"fx_mean", "fx_std", "fz_mean", "fz_std"}
    assert meta["test_metrics"]["fx_std"]["R2"] > 0.9
    sur = MooringPredictor.load(tmp_path / "m.npz")
    layout = sample_layout(dict(zip(VARIABLES, [0.07, 5.2, -70.0, 845.2, -320.0, 900.0], strict=False)), PHYSICS.chain)
    fx, fz = sur.predict(layout, np.zeros(50), np.full(50, -70.0), 0.05)
    # the synthetic samples' fz = 0.8 fx, learned to 0.84 % (seeded training), held at twice that
    assert fx.shape == (50,) and np.allclose(fz, 0.8 * fx, rtol=0.017)
    dom = sur.metadata["domain"]
    assert {k: dom[k] for k in DOMAIN} == DOMAIN
    lo, hi = dom["alpha_moor"]  # line shapes of the samples: L 880-920 m, R 840 m, z 250 m
    assert 0.0 < lo < 0.05 and 0.15 < hi < 0.21
    with pytest.raises(SurrogateDomainError, match="line shape alpha_moor"):
        sur.check_domain(np.array([0.07, 881.0, 250.0, 845.0]))  # inside the box, tauter than any sample
    sur.check_domain(np.array([0.07, 900.0, 250.0, 840.0]))
    with pytest.raises(SurrogateDomainError, match="line_length_m 950 outside"):
        sur.check_domain(np.array([0.07, 950.0, 250.0, 840.0]))


def test_report(tmp_path):
    from fowt_mdao.workflows.reports import mooring_report

    _shards(tmp_path / "data")
    cfg = _config(delta_s=[1.0], width=[16], max_epochs=10, patience=5, row_stride=4)
    train_mooring_surrogate(tmp_path / "data", cfg, 0.1, tmp_path / "m.npz", DOMAIN, PHYSICS, echo=lambda _: None)
    metrics = mooring_report(tmp_path / "m.npz", tmp_path / "data", tmp_path / "r.md", tmp_path / "fig", n_examples=1)
    assert "| MAPE |" in (tmp_path / "r.md").read_text() and set(metrics) == {"fx_mean", "fx_std", "fz_mean", "fz_std"}
    assert len(list((tmp_path / "fig").glob("mooring_F*_sample*.png"))) == 2


def test_report_on_other_records(tmp_path, caplog):
    """The same samples with other values are reported on with a warning; one sample missing is refused."""
    from fowt_mdao.workflows.reports import mooring_report

    _shards(tmp_path / "data")
    cfg = _config(delta_s=[1.0], width=[16], max_epochs=3, patience=5, row_stride=4)
    train_mooring_surrogate(tmp_path / "data", cfg, 0.1, tmp_path / "m.npz", DOMAIN, PHYSICS, echo=lambda _: None)
    shard = tmp_path / "data" / "shards" / "shard_00000.npz"
    arrays = dict(np.load(shard))
    arrays["fx"][0, 0] += 1.0  # one value changed after training
    np.savez(shard, **arrays)
    args = (tmp_path / "data", tmp_path / "r.md", tmp_path / "fig")
    with caplog.at_level("WARNING", logger="fowt_mdao"):
        mooring_report(tmp_path / "m.npz", *args, n_examples=0)
    assert "not bit for bit the records it was trained on" in caplog.text and (tmp_path / "r.md").exists()
    np.savez(shard, **{k: v[1:] for k, v in arrays.items()})  # its first sample gone
    with pytest.raises(InputError, match=r"sample ids = '1 of 30 missing, 0 others': not the samples"):
        mooring_report(tmp_path / "m.npz", tmp_path / "data", tmp_path / "r2.md", tmp_path / "fig", n_examples=0)
    assert not (tmp_path / "r2.md").exists()


def test_residual_target_learns_only_the_dynamics(tmp_path):
    """MoorDyn-like loads = quasi-static MoorPy + a drag-like term in the fairlead velocity.

    The residual model learns the drag term; its predictions add MoorPy's loads back, with or
    without the baseline given, and at rest reduce to the quasi-static catenary.
    """
    n, n_t, dt = 24, 300, 0.1
    variables, x_f, z_f = _motions(n, n_t, dt, (905.0, 930.0))
    layouts = [sample_layout(dict(zip(VARIABLES, row, strict=False)), PHYSICS.chain) for row in variables]
    qs = [quasi_static_loads(lay, x_f[k], z_f[k], PHYSICS.rho, PHYSICS.g) for k, lay in enumerate(layouts)]
    drag = 60e3 * np.gradient(x_f, dt, axis=1)  # N, up to ~150 kN
    fx = np.array([q[0] for q in qs]) + drag
    fz = np.array([q[1] for q in qs]) + 0.3 * drag
    _write(tmp_path / "data", variables, x_f, z_f, fx, fz)
    over = dict(delta_s=[0.5], depth=[2], width=[32], max_epochs=150, batch_size=128, patience=20, row_stride=1)
    cfg = _config(**over, target="residual")
    domain = DOMAIN | {"line_length_m": [900.0, 935.0]}
    meta = train_mooring_surrogate(tmp_path / "data", cfg, dt, tmp_path / "m.npz", domain, PHYSICS, echo=lambda _: None)
    assert meta["target"] == "residual"
    assert BaselinePhysics.from_dict(meta["baseline"]) == PHYSICS
    assert meta["test_metrics"]["fx_std"]["R2"] > 0.9 and meta["test_metrics"]["fx_mean"]["R2"] > 0.99
    sur = MooringPredictor.load(tmp_path / "m.npz")
    k = int(meta["test_sample_ids"][0])
    given = sur.predict(layouts[k], x_f[k], z_f[k], dt, qs[k])
    own = sur.predict(layouts[k], x_f[k], z_f[k], dt)
    np.testing.assert_allclose(own, given, rtol=1e-9)
    assert np.std(given[0] - fx[k]) < 0.25 * np.std(drag[k])  # the drag term is learned, not ignored
    rest = np.zeros(40), np.full(40, -70.0)
    fx_rest, _ = sur.predict(layouts[k], *rest, dt)
    fx_static, _ = quasi_static_loads(layouts[k], *rest, PHYSICS.rho, PHYSICS.g)
    assert_near_equal(fx_rest.mean(), fx_static.mean(), 4.1e-3)  # residual ~0 at rest; measured 2.0e-3


@pytest.mark.parametrize(
    ("change", "hint"),
    [({"target": "loads"}, "allowed: moordyn, residual"), ({"window": 3}, "unknown key"), ({"delta_s": None}, "")],
)
def test_bad_training_config_is_an_input_error(tmp_path, capsys, change, hint):
    """mooring-train names the file and key of a bad training config (exit 2) before reading any data."""
    import yaml

    from fowt_mdao.cli import main

    root = Path(__file__).resolve().parents[2]
    cfg = yaml.safe_load((root / "datasets" / "mooring_training_residual.yaml").read_text())
    cfg = {k: v for k, v in (cfg | change).items() if v is not None}
    path = tmp_path / "train.yaml"
    path.write_text(yaml.safe_dump(cfg))
    args = ["mooring-train", "--data", str(tmp_path / "none"), "--config", str(path), "--out", str(tmp_path / "m.npz")]
    assert main([*args, "--dataset-config", str(root / "datasets" / "mooring_dataset.yaml")]) == 2
    err = capsys.readouterr().err
    assert str(path) in err and next(iter(change)) in err and hint in err
    assert not (tmp_path / "m.npz").exists()
