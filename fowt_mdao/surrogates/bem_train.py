"""``fowt-mdao bem-train``: hyperparameter search on the BEM dataset and the shipped model file."""

import importlib.metadata
import itertools
import time
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path

import numpy as np

from fowt_mdao.config import InputError
from fowt_mdao.config.bem_dataset_schema import BemDatasetConfig
from fowt_mdao.io.files import remove_stale_temporaries, write_json
from fowt_mdao.surrogates.bem_dataset import (
    INPUTS,
    MESH_KEYS,
    TARGETS,
    dataset_manifest,
    feature_table,
    first_designs,
    load_dataset,
)
from fowt_mdao.surrogates.bem_surrogate import BemPredictor
from fowt_mdao.surrogates.excitation_baseline import BASELINES, baseline_columns
from fowt_mdao.surrogates.frequency_scaling import FrequencyScaling
from fowt_mdao.surrogates.manifest import check_manifest
from fowt_mdao.surrogates.metrics import metrics_by_column, metrics_by_mode
from fowt_mdao.surrogates.mlp import Ensemble, Mlp
from fowt_mdao.surrogates.training import (
    Hyper,
    SearchResult,
    content_hash,
    sample_ids_by_split,
    search,
    split_by_group,
)

#: how the targets are standardised before training: per coefficient over all frequencies, or per
#: coefficient and frequency (:class:`FrequencyScaling`)
TARGET_SCALINGS = ("column", "frequency")

#: the network written to the model file: the chosen training alone, or the mean of the chosen
#: configuration's trainings from every init seed (:class:`~fowt_mdao.surrogates.mlp.Ensemble`)
ENSEMBLES = ("none", "init_seeds")

#: the dataset arrays whose hash the model file records (its identity: designs, frequencies, targets)
DATASET_ARRAYS = ("sample_id", "draft", "radii", "omega", "targets")


def grid_from(cfg: dict) -> list[Hyper]:
    """Every combination of depth, width, activation, learning rate (and ``init_seeds``) of a training configuration.

    Without ``init_seeds`` every network starts from the configuration's ``seed``; with them each
    combination is trained once per initialisation seed, and the selection sees every training.
    """
    seeds = cfg.get("init_seeds", [None])
    combos = itertools.product(cfg["depth"], cfg["width"], cfg["activation"], cfg["learning_rate"], seeds)
    return [
        Hyper(
            d,
            w,
            a,
            lr,
            max_epochs=cfg["max_epochs"],
            batch_size=cfg["batch_size"],
            patience=cfg["patience"],
            lr_patience=cfg.get("lr_patience"),
            min_lr=cfg.get("min_lr", 1e-5),
            init_seed=s,
        )
        for d, w, a, lr, s in combos
    ]


def train_bem_surrogate(
    data_dir: Path,
    dataset_cfg: BemDatasetConfig,
    train_cfg: dict,
    out: Path,
    echo: Callable[[str], None] = print,
    workers: int = 1,
) -> dict:
    """Search, select, evaluate on the held-out test designs and write the model file; returns the report."""
    remove_stale_temporaries(Path(out).parent, Path(out).name)  # of an interrupted earlier write
    check_manifest(data_dir, dataset_manifest(dataset_cfg))  # the model file records its mesh and domain
    t0 = time.perf_counter()
    data = first_designs(load_dataset(data_dir), train_cfg.get("n_designs"), data_dir)
    x, y, groups = feature_table(data)
    grid = grid_from(train_cfg)
    echo(
        f"bem-train: {data['draft'].size} designs x {data['omega'].size} frequencies = {x.shape[0]} samples; "
        f"{len(grid)} configurations"
    )

    def progress(k: int, n: int, trial) -> None:
        h = trial.hyper
        echo(
            f"  [{k}/{n}] depth {h.depth} width {h.width} {h.activation} lr {h.learning_rate}"
            + ("" if h.init_seed is None else f" init seed {h.init_seed}")
            + ": "
            f"val MSE {trial.val_mse:.3e} (epoch {trial.best_epoch}, {trial.n_parameters} parameters)"
        )

    env = {
        "rho": dataset_cfg.rho_water_kg_m3,
        "g": dataset_cfg.gravity_m_s2,
        "water_depth_m": dataset_cfg.water_depth_m,
    }
    baseline = train_cfg.get("excitation_baseline", "none")
    base = baseline_columns(x, dataset_cfg.n_radii, env) if baseline != "none" else np.zeros_like(y)
    scaling = None
    if train_cfg.get("target_scaling", "column") == "frequency":  # fitted on the training designs only
        rows = split_by_group(groups, seed=train_cfg["seed"])[0]
        scaling = FrequencyScaling.fit(x[rows, -1], y[rows] - base[rows])
    fitted = y - base if scaling is None else scaling.transform(y - base, x[:, -1])
    res = search(
        x, fitted, groups, grid, seed=train_cfg["seed"], tolerance=train_cfg["tolerance"], progress=progress,
        workers=workers,
    )  # fmt: skip
    tr, va, te = res.split
    model, seeds = shipped_network(res, train_cfg.get("ensemble", "none"))
    members = {} if isinstance(model, Mlp) else {"init_seeds": seeds, "val_mse": _val_mse(res, model, x, fitted)}
    pred = res.y_scaler.inverse(model(res.x_scaler.transform(x[te])))
    if scaling is not None:
        pred = scaling.inverse(pred, x[te, -1])
    pred += base[te]
    by_col, by_mode = metrics_by_column(y[te], pred, TARGETS), metrics_by_mode(y[te], pred, TARGETS)
    meta = {
        "inputs": list(INPUTS),
        "targets": list(TARGETS),
        "domain": {
            "draft_m": [dataset_cfg.draft_m.min, dataset_cfg.draft_m.max],
            "radius_m": [dataset_cfg.radius_m.min, dataset_cfg.radius_m.max],
            "n_radii": dataset_cfg.n_radii,
            "omega_rad_s": [float(data["omega"].min()), float(data["omega"].max())],
        },
        "mass_rule": dataset_cfg.mass.model_dump(),
        "environment": env,
        "mesh": dataset_cfg.model_dump(include=set(MESH_KEYS)),
        "dataset": {
            "name": dataset_cfg.name,
            "n_designs": int(data["draft"].size),
            "n_frequencies": int(data["omega"].size),
            "n_train_designs": int(np.unique(groups[tr]).size),
            "n_validation_designs": int(np.unique(groups[va]).size),
            "n_test_designs": int(np.unique(groups[te]).size),
            **sample_ids_by_split(data["sample_id"], groups, res.split),
            "content_sha256": content_hash({k: data[k] for k in DATASET_ARRAYS}),
            "mean_solve_time_s_per_design": float(np.mean(data["solve_time_s"])),
        },
        **({} if scaling is None else {"target_scaling": scaling.to_dict()}),
        **({} if baseline == "none" else {"excitation_baseline": baseline}),
        **({"ensemble": members} if members else {}),
        "chosen": res.table()[res.trials.index(res.chosen)],
        "search": res.table(),
        "test_metrics": {"by_column": by_col, "by_mode": by_mode},
        "fowt_mdao": importlib.metadata.version("fowt_mdao"),
        "torch": importlib.metadata.version("torch"),
        "training_time_s": time.perf_counter() - t0,
    }
    BemPredictor(model, res.x_scaler, res.y_scaler, meta).save(out)
    worst = min(v["R2"] for v in by_col.values())
    echo(f"chosen: {meta['chosen']}; test R2 min over targets {worst:.5f}; written {out}")
    return meta


def shipped_network(res: SearchResult, ensemble: str) -> tuple[Mlp | Ensemble, list[int | None]]:
    """The network to ship and the init seeds in it.

    The chosen training, or with ``init_seeds`` the mean of every training of the chosen
    configuration that differs from it only in its init seed.
    """
    if ensemble == "none":
        return res.chosen.model, [res.chosen.hyper.init_seed]
    same = [t for t in res.trials if replace(t.hyper, init_seed=None) == replace(res.chosen.hyper, init_seed=None)]
    return Ensemble(tuple(t.model for t in same)), [t.hyper.init_seed for t in same]


def _val_mse(res: SearchResult, model, x: np.ndarray, fitted: np.ndarray) -> float:
    """Validation MSE of ``model`` in the scaled targets, as each training's ``val_mse``."""
    va = res.split[1]
    return float(np.mean((model(res.x_scaler.transform(x[va])) - res.y_scaler.transform(fitted[va])) ** 2))


def load_training_config(
    path: Path, required_extra: tuple[str, ...] = (), choices: dict | None = None, counts: tuple[str, ...] = ()
) -> dict:
    """The training configuration (YAML): grid, epochs, batch size, patience, seed, tolerance, LR halving.

    ``required_extra`` are further required keys, ``choices`` optional keys with their allowed
    values (the mooring surrogate's window widths, row stride and target) and ``counts`` optional
    positive integers (the BEM surrogate's ``n_designs``).
    """
    from fowt_mdao.config.yaml_reader import read_yaml

    cfg = read_yaml(Path(path))
    required = (
        "depth",
        "width",
        "activation",
        "learning_rate",
        "max_epochs",
        "batch_size",
        "patience",
        "seed",
        "tolerance",
        *required_extra,
    )
    choices = choices or {}
    optional = ("lr_patience", "min_lr", "init_seeds", *choices, *counts)
    if not isinstance(cfg, dict):
        raise InputError(path, "(document)", cfg, "must be a mapping of training settings")
    for key in required:
        if key not in cfg:
            raise InputError(path, key, None, "missing")
    for key in cfg:
        if key not in required + optional:
            raise InputError(path, key, cfg[key], f"unknown key; allowed: {', '.join(required + optional)}")
    seeds = cfg.get("init_seeds")
    if seeds is not None and not (
        isinstance(seeds, list) and seeds and all(type(s) is int for s in seeds) and len(set(seeds)) == len(seeds)
    ):
        raise InputError(path, "init_seeds", seeds, "must be a non-empty list of distinct integers")
    for key in counts:
        if key in cfg and not (type(cfg[key]) is int and cfg[key] > 0):
            raise InputError(path, key, cfg[key], "must be a positive integer")
    for key, allowed in choices.items():
        if key in cfg and cfg[key] not in allowed:
            raise InputError(path, key, cfg[key], f"allowed: {', '.join(allowed)}")
    return cfg


def load_bem_training_config(path: Path) -> dict:
    """A BEM-surrogate training configuration: :func:`load_training_config` with four optional keys.

    They are ``n_designs``, ``target_scaling`` (:data:`TARGET_SCALINGS`, default ``column``),
    ``excitation_baseline`` (:data:`~fowt_mdao.surrogates.excitation_baseline.BASELINES`, default
    ``none``) and ``ensemble`` (:data:`ENSEMBLES`, default ``none``).
    """
    choices = {"target_scaling": TARGET_SCALINGS, "excitation_baseline": BASELINES, "ensemble": ENSEMBLES}
    return load_training_config(path, choices=choices, counts=("n_designs",))


def write_report(meta: dict, path: Path) -> None:
    """The test metrics and search table as JSON (docs), written atomically."""
    remove_stale_temporaries(Path(path).parent, Path(path).name)  # of an interrupted earlier write
    write_json(Path(path), {k: meta[k] for k in ("dataset", "chosen", "test_metrics", "search")})
