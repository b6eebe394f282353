"""mooring-train on synthetic shards: Delta search, per-sample Table 15 metrics, the model predicts series."""

import numpy as np
import pytest

from fowt_mdao.surrogates.errors import SurrogateDomainError
from fowt_mdao.surrogates.mooring_dataset import VARIABLES

pytest.importorskip("torch")
from fowt_mdao.surrogates.mooring_surrogate import MooringSurrogate  # noqa: E402
from fowt_mdao.surrogates.mooring_train import train_mooring_surrogate  # noqa: E402


def _shards(path, n=30, n_t=400, dt=0.1):
    rng = np.random.default_rng(1)
    t = np.arange(n_t) * dt
    base = np.array([0.07, 5.2, -70.0, 845.2, -320.0, 902.2, -90.0, 11.4, 0.14, 2.0, 8.0])  # VARIABLES order
    variables = np.tile(base, (n, 1))
    variables[:, VARIABLES.index("line_length_m")] = rng.uniform(880, 920, n)
    amp = rng.uniform(0.5, 2.0, n)
    x_f = amp[:, None] * sum(np.sin(2 * np.pi * f * t[None, :] + rng.uniform(0, 6, (n, 1))) for f in (0.05, 0.13, 0.27))
    z_f = -70.0 + 0.2 * x_f
    stiff = (920.0 - variables[:, VARIABLES.index("line_length_m")])[:, None]  # shorter line: stiffer
    fx = (700.0 + 30.0 * stiff * np.roll(x_f, 20, axis=1)) * 1e3  # responds to the motion 2 s earlier
    fz = 0.8 * fx
    (path / "shards").mkdir(parents=True)
    np.savez(
        path / "shards" / "shard_00000.npz",
        sample_id=np.arange(n),
        variables=variables,
        x_f=x_f.astype(np.float32),
        z_f=z_f.astype(np.float32),
        fx=fx.astype(np.float32),
        fz=fz.astype(np.float32),
    )


DOMAIN = {
    "chain_diameter_m": [0.06, 0.08],
    "line_length_m": [880.0, 920.0],
    "height_m": [240.0, 260.0],
    "span_m": [830.0, 850.0],
}


def test_train_and_predict(tmp_path):
    _shards(tmp_path / "data")
    cfg = dict(
        delta_s=[0.1, 4.0],
        depth=[1],
        width=[32],
        activation=["relu"],
        learning_rate=[0.005],
        max_epochs=80,
        batch_size=256,
        patience=15,
        seed=0,
        tolerance=0.05,
        row_stride=2,
    )
    meta = train_mooring_surrogate(tmp_path / "data", cfg, 0.1, tmp_path / "m.npz", DOMAIN, echo=lambda _: None)
    assert meta["delta_s"] == 4.0  # a 2 s lag of broadband motion needs the wider window
    assert set(meta["test_metrics"]) == {"fx_mean", "fx_std", "fz_mean", "fz_std"}
    assert meta["test_metrics"]["fx_std"]["R2"] > 0.9
    sur = MooringSurrogate.load(tmp_path / "m.npz")
    fx, fz = sur.predict(np.array([0.07, 900.0, 250.0, 840.0]), np.zeros(50), np.full(50, -70.0), 0.05)
    assert fx.shape == (50,) and np.allclose(fz, 0.8 * fx, rtol=0.05)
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
    from fowt_mdao.reports import mooring_report

    _shards(tmp_path / "data")
    cfg = dict(
        delta_s=[1.0],
        depth=[1],
        width=[16],
        activation=["relu"],
        learning_rate=[0.005],
        max_epochs=10,
        batch_size=256,
        patience=5,
        seed=0,
        tolerance=0.05,
        row_stride=4,
    )
    train_mooring_surrogate(tmp_path / "data", cfg, 0.1, tmp_path / "m.npz", DOMAIN, echo=lambda _: None)
    metrics = mooring_report(tmp_path / "m.npz", tmp_path / "data", tmp_path / "r.md", tmp_path / "fig", n_examples=1)
    assert "| MAPE |" in (tmp_path / "r.md").read_text() and set(metrics) == {"fx_mean", "fx_std", "fz_mean", "fz_std"}
    assert len(list((tmp_path / "fig").glob("mooring_F*_sample*.png"))) == 2
