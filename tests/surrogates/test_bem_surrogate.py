"""BEMSurrogate: the CapytaineBEM contract (names, shapes, units), domain errors and the fallback."""

import warnings
from pathlib import Path

import numpy as np
import openmdao.api as om
import pytest
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.components.bem import CapytaineBEM

pytest.importorskip("torch")
from fowt_mdao.components.hydro_surrogate import BEMSurrogate  # noqa: E402
from fowt_mdao.surrogates.bem_dataset import frequency_grid  # noqa: E402
from fowt_mdao.surrogates.bem_train import train_bem_surrogate  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def tiny_model(tiny_bem_dataset):
    tmp, cfg = tiny_bem_dataset
    train_cfg = dict(
        depth=[1],
        width=[8],
        activation=["relu"],
        learning_rate=[0.01],
        max_epochs=5,
        batch_size=4,
        patience=5,
        seed=0,
        tolerance=0.05,
    )
    train_bem_surrogate(tmp / "data", cfg, train_cfg, tmp / "model.npz", echo=lambda _: None)
    return tmp / "model.npz", cfg


def test_model_file_names_its_dataset(tiny_model):
    """Train, validation and test design ids (disjoint, all designs) and the dataset's content hash."""
    from fowt_mdao.surrogates.bem_dataset import load_dataset
    from fowt_mdao.surrogates.bem_surrogate import BemPredictor
    from fowt_mdao.surrogates.bem_train import DATASET_ARRAYS
    from fowt_mdao.surrogates.training import content_hash

    path, _ = tiny_model
    ds = BemPredictor.load(path).metadata["dataset"]
    data = load_dataset(path.parent / "data")
    splits = [set(ds[f"{s}_sample_ids"]) for s in ("train", "validation", "test")]
    assert set.union(*splits) == set(data["sample_id"].tolist()) and sum(map(len, splits)) == data["sample_id"].size
    assert ds["content_sha256"] == content_hash({k: data[k] for k in DATASET_ARRAYS})


def _problem(comp):
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("bem", comp, promotes=["*"])
    prob.setup()
    prob.final_setup()
    return prob


def _options(cfg, omega):
    return dict(
        n_hull=9,
        omega=omega,
        water_depth=cfg.water_depth_m,
        rho=cfg.rho_water_kg_m3,
        g=cfg.gravity_m_s2,
        max_panel_size=cfg.max_panel_size_m,
        n_azimuth=cfg.n_azimuth,
    )


def test_outputs_match_the_capytaine_contract(tiny_model):
    path, cfg = tiny_model
    omega = frequency_grid(cfg)
    ref = _problem(CapytaineBEM(**_options(cfg, omega)))
    sur = _problem(BEMSurrogate(model_path=str(path), **_options(cfg, omega)))

    def meta(p, kind):
        listed = getattr(p.model.bem, f"list_{kind}")(shape=True, units=True, out_stream=None)
        return {n: (m["shape"], m["units"]) for n, m in listed}

    for kind in ("outputs", "inputs"):
        assert meta(ref, kind) == meta(sur, kind)


def _set(prob, draft, radius):
    prob.set_val("hull_stations_z", np.linspace(-draft, 0.0, 9))
    prob.set_val("hull_radii", np.full(9, radius))


def test_out_of_domain_is_an_error_or_falls_back_to_capytaine(tiny_model, tmp_path):
    path, cfg = tiny_model
    omega = frequency_grid(cfg)
    sur = _problem(BEMSurrogate(model_path=str(path), **_options(cfg, omega)))
    _set(sur, 60.0, 5.0)  # draft below the 75 m of the training lattice
    with pytest.raises(om.AnalysisError, match="draft 60 m outside"):
        sur.run_model()
    fb = _problem(
        BEMSurrogate(model_path=str(path), fallback="capytaine", cache_dir=str(tmp_path), **_options(cfg, omega))
    )
    ref = _problem(CapytaineBEM(cache_dir=str(tmp_path), **_options(cfg, omega)))
    for p in (fb, ref):
        _set(p, 60.0, 5.0)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        fb.run_model()
    assert any("falling back to Capytaine" in str(w.message) for w in caught)
    ref.run_model()
    assert np.allclose(fb.get_val("A11"), ref.get_val("A11"))


def test_unequal_stations_are_refused(tiny_model):
    path, cfg = tiny_model
    sur = _problem(BEMSurrogate(model_path=str(path), **_options(cfg, frequency_grid(cfg))))
    sur.set_val("hull_stations_z", np.array([-100, -90, -60, -50, -40, -30, -20, -10, 0.0]))
    sur.set_val("hull_radii", np.full(9, 5.0))
    with pytest.raises(om.AnalysisError, match="equally spaced"):
        sur.run_model()


def test_report_writes_tables_and_figures(tiny_model, tmp_path):
    from fowt_mdao.workflows.reports import bem_report

    path, _ = tiny_model
    res = bem_report(path, path.parent / "data", tmp_path / "report.md", tmp_path / "fig")
    text = (tmp_path / "report.md").read_text()
    assert "| R2 |" in text and set(res["by_mode"]) == {"surge", "heave", "pitch", "surge-pitch"}
    assert "own excitation" in text and res["haskind_consistency"].shape == res["damping_to_haskind"].shape
    for name in (
        "bem_true_vs_predicted",
        "bem_residuals_B33",
        "bem_residuals_X3_im",
        "bem_nrmse_vs_draft",
        "bem_nrmse_vs_waterline_radius",
    ):
        assert (tmp_path / "fig" / f"{name}.png").stat().st_size > 5_000


def test_complex_excitation_nrmse_combines_its_parts_over_the_modulus_peak(tiny_model):
    """RMS |X_pred - X| / max |X| = sqrt(RMS_re^2 + RMS_im^2) / max |X|, from design_nrmse's parts by hand."""
    from fowt_mdao.surrogates.bem_dataset import design_nrmse, excitation_nrmse, load_dataset
    from fowt_mdao.surrogates.bem_surrogate import BemPredictor

    path, _ = tiny_model
    sur, data = BemPredictor.load(path), load_dataset(path.parent / "data")
    args = (data["draft"], data["radii"], data["omega"], data["targets"])
    parts, whole = design_nrmse(sur, *args), excitation_nrmse(sur, *args)
    for k in range(3):
        true = data["targets"][:, :, 8 + 2 * k] + 1j * data["targets"][:, :, 9 + 2 * k]
        peak_part = np.abs(data["targets"][:, :, 8 + 2 * k : 10 + 2 * k]).max(axis=1)  # (designs, 2)
        scale = peak_part / np.abs(true).max(axis=1)[:, None]  # each part's error over max |X|
        rms_parts = parts[:, 8 + 2 * k : 10 + 2 * k] * scale
        assert_near_equal(whole[:, k], np.sqrt((rms_parts**2).sum(axis=1)), 1e-12)
