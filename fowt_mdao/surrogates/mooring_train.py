"""``fowt-mdao mooring-train``: windowed network over the MoorDyn dataset, Delta and architecture search."""

import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from fowt_mdao.physics.mooring import ChainProperties, MooringLayout
from fowt_mdao.surrogates.bem_train import grid_from
from fowt_mdao.surrogates.metrics import load_statistics, table15
from fowt_mdao.surrogates.mooring_baseline import BaselinePhysics, quasi_static_loads, sample_layout
from fowt_mdao.surrogates.mooring_dataset import VARIABLES
from fowt_mdao.surrogates.mooring_surrogate import MooringPredictor, sample_support, shape_coverage
from fowt_mdao.surrogates.mooring_windows import line_scalars, window_features
from fowt_mdao.surrogates.training import content_hash, sample_ids_by_split, search, select


def load_records(data_dirs: Path | list[Path]) -> dict[str, np.ndarray]:
    """Kept samples of all shards of one or more datasets: variables (n, 11), motions and loads (n, n_t).

    Sample ids of the k-th dataset are offset by k * 1,000,000 so they stay unique.
    """
    dirs = [data_dirs] if isinstance(data_dirs, str | Path) else list(data_dirs)
    parts = []
    for k, data_dir in enumerate(dirs):
        for f in sorted((Path(data_dir) / "shards").glob("shard_*.npz")):
            part = dict(np.load(f))
            if part["sample_id"].size:
                part["sample_id"] = part["sample_id"] + k * 1_000_000
                parts.append(part)
    if not parts:
        raise FileNotFoundError(f"no kept samples in {', '.join(str(d) for d in dirs)}")
    return {k: np.concatenate([p[k] for p in parts]) for k in ("sample_id", "variables", "x_f", "z_f", "fx", "fz")}


def record_scalars(variables: np.ndarray) -> np.ndarray:
    """Table 13 scalars of every sample."""
    v = {name: variables[:, k] for k, name in enumerate(VARIABLES)}
    return np.column_stack(
        [
            line_scalars(*row)
            for row in zip(
                v["chain_diameter_m"],
                v["line_length_m"],
                v["fairlead_z_m"],
                v["anchor_z_m"],
                v["fairlead_radius_m"],
                v["anchor_radius_m"],
                strict=True,
            )
        ]
    ).T


def record_layouts(variables: np.ndarray, chain: ChainProperties) -> list[MooringLayout]:
    """One-line layout of every sample (the chain coefficients of the dataset's design)."""
    return [sample_layout(dict(zip(VARIABLES, row, strict=True)), chain) for row in variables]


def record_baselines(
    recs: dict, layouts: list[MooringLayout], physics: BaselinePhysics, echo: Callable[[str], None] = print
) -> tuple[np.ndarray, np.ndarray]:
    """Quasi-static F_x, F_z [N] of every record on its own fairlead path, shape (n, n_t) each."""
    fx, fz = np.empty(recs["fx"].shape), np.empty(recs["fz"].shape)
    t0, n = time.perf_counter(), len(layouts)
    for k, layout in enumerate(layouts):
        fx[k], fz[k] = quasi_static_loads(layout, recs["x_f"][k], recs["z_f"][k], physics.rho, physics.g)
        if (k + 1) % 100 == 0 or k + 1 == n:
            echo(f"  quasi-static baseline: {k + 1}/{n} records ({time.perf_counter() - t0:.0f} s)")
    return fx, fz


def _rows(recs: dict, scalars: np.ndarray, half: int, stride: int, form: str) -> tuple[np.ndarray, ...]:
    xs, ys, groups = [], [], []
    for k in range(recs["x_f"].shape[0]):
        rows = np.arange(0, recs["x_f"].shape[1], stride)
        xs.append(window_features(scalars[k], recs["x_f"][k], recs["z_f"][k], half, rows, form))
        ys.append(np.column_stack([recs["fx"][k, rows], recs["fz"][k, rows]]) / 1e3)
        groups.append(np.full(rows.size, k))
    return np.concatenate(xs), np.concatenate(ys), np.concatenate(groups)


def train_mooring_surrogate(
    data_dir: Path | list[Path],
    train_cfg: dict,
    sample_dt: float,
    out: Path,
    domain: dict[str, list[float]],
    physics: BaselinePhysics,
    echo: Callable[[str], None] = print,
    workers: int = 1,
) -> dict:
    """Search Delta x architecture; test metrics of per-sample mean and std (Table 15); write the model.

    ``domain`` is the line-scalar box of the dataset's DOE (:func:`scalar_domain`), stored with the
    model together with the line shapes the samples cover (:func:`shape_coverage`). ``physics`` are
    the dataset design's chain and environment constants. With ``target: residual`` in ``train_cfg``
    the network learns MoorDyn's loads minus quasi-static MoorPy's (:mod:`mooring_baseline`);
    ``window_form: relative`` gives it each window relative to its centre (:func:`window_features`).
    """
    t0 = time.perf_counter()
    recs = load_records(data_dir)
    scalars = record_scalars(recs["variables"])
    layouts = record_layouts(recs["variables"], physics.chain)
    target, form = train_cfg.get("target", "moordyn"), train_cfg.get("window_form", "absolute")
    baselines = record_baselines(recs, layouts, physics, echo) if target == "residual" else None
    learned = recs if baselines is None else recs | {"fx": recs["fx"] - baselines[0], "fz": recs["fz"] - baselines[1]}
    grid = grid_from(train_cfg)
    best = []
    for delta in train_cfg["delta_s"]:
        half = int(round(delta / sample_dt))
        x, y, groups = _rows(learned, scalars, half, train_cfg["row_stride"], form)
        res = search(x, y, groups, grid, seed=train_cfg["seed"], tolerance=train_cfg["tolerance"], workers=workers)
        echo(f"  Delta {delta:g} s: best val MSE {min(t.val_mse for t in res.trials):.3e}")
        best.append((delta, half, res))
    chosen_trial = select([r.chosen for _, _, r in best], train_cfg["tolerance"])
    delta, half, res = next(b for b in best if b[2].chosen is chosen_trial)
    test = np.unique(groups[res.split[2]])  # the rows' records are the same for every Delta
    first = {"half_width": half, "delta_s": delta, "sample_dt_s": sample_dt, "target": target, "window_form": form}
    sur = MooringPredictor(res.chosen.model, res.x_scaler, res.y_scaler, first | {"baseline": physics.to_dict()})
    stats, truth = [], []
    for k in test:
        given = None if baselines is None else (baselines[0][k], baselines[1][k])
        fx, fz = sur.predict(layouts[k], recs["x_f"][k], recs["z_f"][k], sample_dt, given)
        stats.append(load_statistics(fx, fz))
        truth.append(load_statistics(recs["fx"][k], recs["fz"][k]))
    table = table15(np.array(truth) / 1e3, np.array(stats) / 1e3)
    meta = sur.metadata | {
        "n_samples": int(recs["x_f"].shape[0]),
        "data": [str(d) for d in ([data_dir] if isinstance(data_dir, str | Path) else data_dir)],
        "n_test_samples": int(test.size),
        **sample_ids_by_split(recs["sample_id"], groups, res.split),
        "content_sha256": content_hash(recs),
        "chosen": res.table()[res.trials.index(res.chosen)],
        "test_metrics": table,
        "training_time_s": time.perf_counter() - t0,
        "domain": domain | {"alpha_moor": shape_coverage(scalars)},
        "support": sample_support(scalars[np.isin(np.arange(scalars.shape[0]), test, invert=True)], domain),
    }
    MooringPredictor(sur.model, sur.x_scaler, sur.y_scaler, meta).save(out)
    echo(
        f"chosen Delta {delta:g} s, {meta['chosen']}; test R2 of per-sample std: Fx "
        f"{table['fx_std']['R2']:.3f}, Fz {table['fz_std']['R2']:.3f}; written {out}"
    )
    return meta


def train_from_files(
    data_dirs: list[Path], dataset_config: Path, train_config: Path, out: Path, workers: int = 1
) -> dict:
    """``mooring-train``: the dataset config gives the sampling step, the DOE box and the design's physics."""
    from fowt_mdao.config import load_design, load_mooring_dataset_config
    from fowt_mdao.io.files import remove_stale_temporaries
    from fowt_mdao.options import mooring_layout
    from fowt_mdao.surrogates.bem_train import load_training_config
    from fowt_mdao.surrogates.mooring_baseline import TARGETS
    from fowt_mdao.surrogates.mooring_dataset import training_domain
    from fowt_mdao.surrogates.mooring_windows import WINDOW_FORMS

    dataset = load_mooring_dataset_config(dataset_config)
    design = load_design((dataset_config.parent / dataset.design).resolve())
    env = design.environment
    physics = BaselinePhysics(mooring_layout(design).chain, env.rho_water_kg_m3, env.gravity_m_s2)
    choices = {"target": TARGETS, "window_form": WINDOW_FORMS}
    cfg = load_training_config(train_config, ("delta_s", "row_stride"), choices)
    remove_stale_temporaries(Path(out).parent, Path(out).name)  # of an interrupted earlier write
    return train_mooring_surrogate(
        data_dirs, cfg, dataset.sample_dt_s, out, training_domain(dataset), physics, workers=workers
    )
