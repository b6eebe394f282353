"""Mooring dataset: DOE without replacement, feasibility filter, C1 motion -> MoorDyn loads, resumable shards."""

from pathlib import Path

import numpy as np
import pytest
import yaml

from fowt_mdao.config import InputError, load_mooring_dataset_config
from fowt_mdao.surrogates.manifest import claim_folder
from fowt_mdao.surrogates.mooring_dataset import VARIABLES, feasible, sample_doe
from fowt_mdao.workflows.mooring_samples import check_training_folders, dataset_manifest, generate

ROOT = Path(__file__).resolve().parents[2]


def _cfg(tmp_path: Path, **changes) -> Path:
    raw = yaml.safe_load((ROOT / "datasets" / "mooring_dataset.yaml").read_text())
    raw.update(design=str(ROOT / "inputs" / "oc3_reference.yaml"), **changes)
    path = tmp_path / "cfg.yaml"
    path.write_text(yaml.safe_dump(raw))
    return path


def test_doe_is_a_subset_of_the_full_factorial(tmp_path):
    cfg = load_mooring_dataset_config(_cfg(tmp_path, n_samples=3000))
    doe = sample_doe(cfg)
    assert doe.shape == (3000, len(VARIABLES)) and np.unique(doe, axis=0).shape[0] == 3000
    assert np.isclose(doe[:, 0].min(), 0.056) and np.isclose(doe[:, 0].max(), 0.084)
    taut = dict(zip(VARIABLES, doe[0], strict=True)) | {"line_length_m": 100.0}
    assert not feasible(taut)


def test_samples_run_and_shards_resume(tmp_path, cache_dir):
    pytest.importorskip("moordyn")
    path = _cfg(tmp_path, n_samples=4, shard_size=2, record_s=120.0, discard_s=30.0, ramp_s=10.0)
    cfg = load_mooring_dataset_config(path)
    counts = generate(cfg, path, tmp_path / "out", cache_dir=cache_dir)
    assert sum(counts.values()) == 4
    shards = sorted((tmp_path / "out" / "shards").glob("shard_*.npz"))
    assert len(shards) == 2
    with np.load(shards[0]) as f:
        n = f["sample_id"].size
        assert f["fx"].shape[0] == n and (n == 0 or f["fx"].shape[1] == 900)  # 90 s at 10 Hz
        if n:
            assert np.all(f["fx"] > 0) and np.all(np.abs(f["x_f"]) < 100)
    again = generate(cfg, path, tmp_path / "out", cache_dir=cache_dir)  # resumes: nothing left to do
    assert sum(again.values()) == 0


def test_fairlead_motion_sign_follows_the_mean_offset(tmp_path, cache_dir):
    """Rated wind pushes the platform downwind: the most loaded fairlead moves away from its anchor (x_F > 0)."""
    pytest.importorskip("moordyn")
    from fowt_mdao.config import load_design
    from fowt_mdao.workflows.mooring_samples import simulate_sample

    cfg = load_mooring_dataset_config(_cfg(tmp_path, record_s=120.0, discard_s=30.0, ramp_s=10.0))
    base = load_design(ROOT / "inputs" / "oc3_reference.yaml")
    values = dict(
        chain_diameter_m=0.07,
        fairlead_radius_m=5.2,
        fairlead_z_m=-70.0,
        anchor_radius_m=845.2,
        anchor_z_m=-320.0,
        line_length_m=902.2,
        platform_cg_z_m=-89.92,
        wind_speed_m_s=11.4,
        turbulence_intensity=0.14,
        hs_m=1.87,
        tp_s=7.48,
    )
    s = simulate_sample(cfg, base, values, cache_dir)
    # mean surge 27.3 m and pitch 4.9 deg at the 70 m deep fairlead, seen by line 2 at 60 deg to the
    # motion: x_F ~ (27.3 - 70 * 0.085) cos 60 deg = 10.7 m (measured 10.5 m)
    assert 9.0 < s["x_f"].mean() < 12.0
    assert s["fx"].mean() > 1.0e6  # the most loaded line (1,260 kN mean tension in case 3.2)


@pytest.mark.parametrize(
    ("key", "levels", "message"),
    [
        ("hs_m", {"min": 0.0, "max": 8.0, "count": 4}, "min 0 must be > 0"),
        ("wind_speed_m_s", {"min": -1.0, "max": 25.0, "count": 4}, "min -1 must be >= 0"),
        ("tp_s", {"min": 12.0, "max": 6.0, "count": 3}, "max 6 is below min 12"),
    ],
)
def test_environment_levels_are_checked_at_load(tmp_path, key, levels, message):
    from fowt_mdao.config import InputError

    path = _cfg(tmp_path, **{key: levels})
    with pytest.raises(InputError, match=message) as err:
        load_mooring_dataset_config(path)
    assert str(path) in str(err.value) and key in str(err.value)


def test_a_zero_wind_level_is_a_wave_only_sea(tmp_path, cache_dir):
    """wind_speed_m_s level 0 simulates the sea without wind (the swell dataset's wave-only samples)."""
    cfg = load_mooring_dataset_config(ROOT / "datasets" / "mooring_dataset_swell.yaml")
    assert cfg.wind_speed_m_s.min == 0.0 and cfg.tp_s.max == 32.0
    path = _cfg(
        tmp_path,
        n_samples=1,
        shard_size=1,
        wind_speed_m_s={"min": 0.0, "max": 0.0, "count": 1},
        tp_s={"min": 32.0, "max": 32.0, "count": 1},
        hs_m={"min": 1.0, "max": 1.0, "count": 1},
        chain_diameter_m={"min": 0.07, "max": 0.07, "count": 1},
        fairlead_radius_m={"min": 5.2, "max": 5.2, "count": 1},
        fairlead_z_m={"min": -70.0, "max": -70.0, "count": 1},
        anchor_radius_m={"min": 845.2, "max": 845.2, "count": 1},
        anchor_z_m={"min": -320.0, "max": -320.0, "count": 1},
        line_length_m={"min": 902.2, "max": 902.2, "count": 1},
        platform_cg_z_m={"min": -78.0, "max": -78.0, "count": 1},
        record_s=200.0,
    )
    counts = generate(load_mooring_dataset_config(path), path, tmp_path / "out", cache_dir=cache_dir)
    assert counts == {"kept": 1, "infeasible": 0, "failed": 0}
    shard = np.load(tmp_path / "out" / "shards" / "shard_00000.npz")
    assert np.all(np.isfinite(shard["fx"])) and np.std(shard["z_f"]) > 0.0


def test_a_folder_takes_only_shards_of_its_own_configuration(tmp_path):
    """Another seed or base design is refused before a sample is simulated."""
    path = _cfg(tmp_path, n_samples=4)
    cfg, out = load_mooring_dataset_config(path), tmp_path / "out"
    claim_folder(out, dataset_manifest(cfg, path))
    with pytest.raises(InputError, match=r"manifest.json: seed = 20\d+: the shards here were generated with this"):
        generate(cfg.model_copy(update={"seed": cfg.seed + 1}), path, out)
    edited = tmp_path / "edited.yaml"  # the same design with a comment: another file
    edited.write_text((ROOT / "inputs" / "oc3_reference.yaml").read_text() + "\n# edited\n")
    with pytest.raises(InputError, match="design_sha256"):
        generate(cfg.model_copy(update={"design": str(edited)}), path, out)
    assert not (out / "shards").exists()


def test_training_folders_share_the_step_and_the_base_design(tmp_path):
    """Folders of other DOEs and seas train together; one sampled at another step is refused by name."""
    path = _cfg(tmp_path, n_samples=4)
    cfg = load_mooring_dataset_config(path)
    same, other_doe, other_step = (tmp_path / name for name in ("same", "other_doe", "other_step"))
    claim_folder(same, dataset_manifest(cfg, path))
    claim_folder(other_doe, dataset_manifest(cfg.model_copy(update={"seed": cfg.seed + 1}), path))
    claim_folder(other_step, dataset_manifest(cfg.model_copy(update={"sample_dt_s": 0.05}), path))
    check_training_folders(cfg, path, [same, other_doe, tmp_path / "no_manifest"])
    with pytest.raises(InputError, match=r"other_step/manifest.json: sample_dt_s = 0.05: the training"):
        check_training_folders(cfg, path, [same, other_step])
