"""A tiny BEM dataset (10 designs, 2 frequencies, a coarse mesh), solved once per test session."""

from pathlib import Path

import pytest
import yaml

from fowt_mdao.config.bem_dataset_schema import BemDatasetConfig
from fowt_mdao.surrogates.bem_dataset import generate

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def tiny_bem_dataset(tmp_path_factory) -> tuple[Path, BemDatasetConfig]:
    """A folder with the dataset in ``data/`` (model files go beside it) and its configuration."""
    tmp = tmp_path_factory.mktemp("tiny_bem")
    raw = yaml.safe_load((ROOT / "datasets" / "bem_dataset.yaml").read_text())
    raw.update(n_designs=10, shard_size=5, omega_segments_rad_s=[[0.4, 0.8, 0.4]], max_panel_size_m=12.0, n_azimuth=8)
    cfg = BemDatasetConfig.model_validate(raw)
    generate(cfg, tmp / "data")
    return tmp, cfg
