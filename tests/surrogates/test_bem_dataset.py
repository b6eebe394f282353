"""BEM dataset: lattice sampling without replacement, dependent features, kill -9 resume, no duplicates."""

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.config import InputError
from fowt_mdao.config.bem_dataset_schema import BemDatasetConfig
from fowt_mdao.surrogates.bem_dataset import (
    dataset_manifest,
    design_features,
    feature_table,
    frequency_grid,
    generate,
    levels,
    load_dataset,
    sample_designs,
)
from fowt_mdao.surrogates.manifest import MANIFEST, check_manifest

ROOT = Path(__file__).resolve().parents[2]


def tiny(n_designs=6, shard_size=2, draw_block=None) -> dict:
    cfg = yaml.safe_load((ROOT / "datasets" / "bem_dataset.yaml").read_text())
    cfg.update(
        n_designs=n_designs,
        draw_block=draw_block,
        shard_size=shard_size,
        omega_segments_rad_s=[[0.4, 0.8, 0.4]],
        max_panel_size_m=12.0,
        n_azimuth=8,
    )
    return cfg


def test_shipped_config_grid_has_113_frequencies():
    cfg = BemDatasetConfig.model_validate(yaml.safe_load((ROOT / "datasets" / "bem_dataset.yaml").read_text()))
    w = frequency_grid(cfg)
    assert w.size == 113 and w[0] == 0.05 and w[-1] == 2.5 and np.all(np.diff(w) > 0)


def test_sampling_is_without_replacement_on_the_lattice():
    cfg = BemDatasetConfig.model_validate(tiny(n_designs=2000))
    drafts, radii = sample_designs(cfg)
    assert np.isin(drafts, levels(cfg.draft_m)).all() and np.isin(radii, levels(cfg.radius_m)).all()
    rows = np.column_stack([drafts, radii])
    assert np.unique(rows, axis=0).shape[0] == 2000
    again = sample_designs(cfg)
    assert np.array_equal(again[0], drafts)  # the seed fixes the sample list


def test_blocks_extend_the_sample_list_and_keep_its_start():
    """Raising n_designs in blocks keeps the earlier designs; block 0 is the one-block draw."""
    one = sample_designs(BemDatasetConfig.model_validate(tiny(n_designs=300)))
    blocks = sample_designs(BemDatasetConfig.model_validate(tiny(n_designs=750, draw_block=300)))
    shorter = sample_designs(BemDatasetConfig.model_validate(tiny(n_designs=450, draw_block=300)))
    assert np.array_equal(blocks[0][:300], one[0]) and np.array_equal(blocks[1][:300], one[1])
    assert np.array_equal(blocks[0][:450], shorter[0]) and np.array_equal(blocks[1][:450], shorter[1])
    assert np.unique(np.column_stack(blocks), axis=0).shape[0] == 750


def test_the_shipped_dataset_is_the_start_of_the_sample_list():
    """The committed shards hold the designs the config's draw gives their sample ids."""
    cfg = BemDatasetConfig.model_validate(yaml.safe_load((ROOT / "datasets" / "bem_dataset.yaml").read_text()))
    data = load_dataset(ROOT / "datasets" / "bem")
    drafts, radii = sample_designs(cfg)
    assert np.array_equal(drafts[data["sample_id"]], data["draft"])
    assert np.array_equal(radii[data["sample_id"]], data["radii"])


def test_mass_rule_reproduces_the_reference_platform_mass():
    cfg = BemDatasetConfig.model_validate(tiny())
    # a 9-station spar close to OC3: 4.7 m below, 3.25 m at the waterline
    mass, cb = design_features(cfg, 120.0, np.array([4.7] * 8 + [3.25]))
    assert_near_equal(mass, 7.47e6, 6.7e-4)  # measured 1.2e-4; Table 1's three figures stand for +-6.7e-4
    assert -65 < cb < -55


def test_tiny_dataset_runs_and_gives_the_feature_table(tmp_path):
    """A tiny dataset through the CLI (interruption and resume: tests/test_interruption.py)."""
    cfg_path, out = tmp_path / "cfg.yaml", tmp_path / "run"
    cfg_path.write_text(yaml.safe_dump(tiny()))
    cmd = [sys.executable, "-m", "fowt_mdao.cli", "bem-dataset", str(cfg_path), "--out", str(out)]
    assert subprocess.run(cmd, env=dict(os.environ, OMP_NUM_THREADS="1"), capture_output=True).returncode == 0
    b = load_dataset(out)
    assert np.array_equal(b["sample_id"], np.arange(6))
    x, y, groups = feature_table(b)
    assert x.shape == (6 * 2, 13) and y.shape == (12, 14) and np.array_equal(np.unique(groups), np.arange(6))


def test_a_folder_takes_only_shards_of_its_own_configuration(tmp_path):
    """The manifest refuses another mesh before anything is solved; more designs are the same dataset."""
    cfg = BemDatasetConfig.model_validate(tiny(n_designs=2))
    generate(cfg, tmp_path)
    assert json.loads((tmp_path / MANIFEST).read_text()) == dataset_manifest(cfg)
    shards = sorted((tmp_path / "shards").iterdir())
    lidded = BemDatasetConfig.model_validate(tiny(n_designs=2) | {"lid": True})
    with pytest.raises(InputError, match=r"manifest.json: lid = False: the shards here were .* asks for True"):
        generate(lidded, tmp_path)
    assert sorted((tmp_path / "shards").iterdir()) == shards
    check_manifest(tmp_path, dataset_manifest(BemDatasetConfig.model_validate(tiny(n_designs=4))))


def test_the_committed_folder_matches_its_configuration():
    cfg = BemDatasetConfig.model_validate(yaml.safe_load((ROOT / "datasets" / "bem_dataset.yaml").read_text()))
    assert json.loads((ROOT / "datasets" / "bem" / MANIFEST).read_text()) == dataset_manifest(cfg)
    data = load_dataset(ROOT / "datasets" / "bem")
    drafts, radii = sample_designs(cfg)
    assert np.array_equal(drafts[data["sample_id"]], data["draft"])
    assert np.array_equal(radii[data["sample_id"]], data["radii"])


def test_the_committed_refined_folder_matches_its_configuration_and_the_test_designs():
    """``datasets/bem_refined`` (generated across several runs) holds its configuration's designs.

    The samples that are also the shipped model's test designs, solved separately into
    ``datasets/bem_test_refined`` with the same mesh rule, are the same solutions bit for bit.
    """
    cfg = BemDatasetConfig.model_validate(yaml.safe_load((ROOT / "datasets" / "bem_dataset_refined.yaml").read_text()))
    folder = ROOT / "datasets" / "bem_refined"
    assert json.loads((folder / MANIFEST).read_text()) == dataset_manifest(cfg)
    data = load_dataset(folder)
    ids = data["sample_id"]
    assert np.array_equal(ids, np.arange(ids.size))  # whole shards from the first, none twice
    drafts, radii = sample_designs(cfg)
    assert np.array_equal(drafts[ids], data["draft"]) and np.array_equal(radii[ids], data["radii"])
    shared = 0
    for path in sorted((ROOT / "datasets" / "bem_test_refined").glob("design_*.npz")):
        test = np.load(path)
        if int(test["sample_id"]) < ids.size:
            row = int(test["sample_id"])
            assert np.array_equal(test["targets"], data["targets"][row])
            assert np.array_equal(test["added_mass_inf"], data["added_mass_inf"][row])
            shared += 1
    assert shared > 0
