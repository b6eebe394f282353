"""``fowt-mdao`` surrogate commands: datasets, training and reports of the BEM and mooring surrogates."""

import argparse
import logging
from pathlib import Path

from fowt_mdao.parallel import world

log = logging.getLogger("fowt_mdao")

#: the shipped mooring model's datasets, in order
SHIPPED_MOORING_DATA = ("datasets/mooring", "datasets/mooring_taut", "datasets/mooring_swell")


def _cmd_bem_dataset(args) -> int:
    from tqdm import tqdm

    from fowt_mdao.config import load_bem_dataset_config
    from fowt_mdao.surrogates.bem_dataset import dataset_manifest, generate
    from fowt_mdao.surrogates.manifest import check_manifest

    cfg = load_bem_dataset_config(args.config)
    check_manifest(Path(args.out), dataset_manifest(cfg))  # before the progress bar: a refusal prints one line
    w = world()
    rank, size = w.rank, w.size
    bar = tqdm(desc=f"bem-dataset rank {rank}/{size} (shards)", disable=rank != 0 and not args.verbose)

    def progress(done: int, total: int) -> None:
        bar.total, bar.n = total, done
        bar.refresh()

    Path(args.out).mkdir(parents=True, exist_ok=True)
    written = generate(cfg, Path(args.out), rank=rank, size=size, progress=progress)
    bar.close()
    log.info(f"rank {rank}: {len(written)} shards written to {args.out}/shards")
    return 0


def _cmd_bem_train(args) -> int:
    from fowt_mdao.config import load_bem_dataset_config
    from fowt_mdao.surrogates.bem_train import load_bem_training_config, train_bem_surrogate, write_report

    meta = train_bem_surrogate(
        Path(args.data),
        load_bem_dataset_config(args.dataset_config),
        load_bem_training_config(Path(args.config)),
        Path(args.out),
        workers=args.workers,
    )
    if args.report:
        write_report(meta, Path(args.report))
    return 0


def _cmd_bem_report(args) -> int:
    from fowt_mdao.workflows.reports import bem_report

    res = bem_report(Path(args.model), Path(args.data), Path(args.out), Path(args.figures))
    worst = min(v["R2"] for v in res["by_column"].values())
    log.info(f"written {args.out} and figures in {args.figures}; minimum test R2 over coefficients {worst:.5f}")
    return 0


def _cmd_mooring_dataset(args) -> int:
    from tqdm import tqdm

    from fowt_mdao.config import load_mooring_dataset_config
    from fowt_mdao.workflows.mooring_samples import generate

    cfg = load_mooring_dataset_config(args.config)
    w = world()
    rank, size = w.rank, w.size
    bar = tqdm(desc=f"mooring-dataset rank {rank}/{size} (shards)", disable=rank != 0)

    def progress(done: int, total: int, counts: dict) -> None:
        bar.total = total
        bar.set_postfix(counts)
        bar.update(1)

    counts = generate(cfg, Path(args.config), Path(args.out), w, cache_dir=args.cache_dir, progress=progress)
    bar.close()
    log.info(
        f"rank {rank}: samples kept {counts['kept']}, dropped infeasible {counts['infeasible']}, "
        f"dropped failed {counts['failed']}; shards in {args.out}/shards"
    )
    return 0


def _cmd_mooring_train(args) -> int:
    from fowt_mdao.config import load_mooring_dataset_config
    from fowt_mdao.surrogates.mooring_train import train_from_files
    from fowt_mdao.workflows.mooring_samples import check_training_folders

    data = [Path(d) for d in args.data or SHIPPED_MOORING_DATA]
    check_training_folders(load_mooring_dataset_config(args.dataset_config), Path(args.dataset_config), data)
    train_from_files(data, Path(args.dataset_config), Path(args.config), Path(args.out), args.workers)
    return 0


def _cmd_mooring_report(args) -> int:
    from fowt_mdao.surrogates.mooring_surrogate import MooringPredictor
    from fowt_mdao.workflows.reports import mooring_report

    trained_on = MooringPredictor.load(args.model).metadata.get("data", SHIPPED_MOORING_DATA)
    data = [Path(d) for d in args.data or trained_on]
    m = mooring_report(Path(args.model), data, Path(args.out), Path(args.figures))
    log.info(f"written {args.out}; test R2 of per-sample std: Fx {m['fx_std']['R2']:.3f}, Fz {m['fz_std']['R2']:.3f}")
    return 0


def add_surrogate_parsers(sub: argparse._SubParsersAction) -> None:
    """Register the dataset, training and report subcommands."""
    b = sub.add_parser("bem-dataset", help="Capytaine dataset for the BEM surrogate (resumable, MPI-parallel)")
    b.add_argument("config")
    b.add_argument("--out", required=True)
    b.add_argument("--verbose", action="store_true", help="progress bars on every MPI rank")
    b.set_defaults(func=_cmd_bem_dataset)
    t = sub.add_parser("bem-train", help="train the BEM surrogate (PyTorch) and write the model file")
    t.add_argument("--data", default="datasets/bem")
    t.add_argument("--dataset-config", default="datasets/bem_dataset.yaml")
    t.add_argument("--config", default="datasets/bem_training.yaml")
    t.add_argument("--out", default="fowt_mdao/data/bem_surrogate.npz")
    t.add_argument("--report", default="docs/bem_surrogate_metrics.json")
    t.add_argument("--workers", type=int, default=1, help="configurations trained at once (one CPU thread each)")
    t.set_defaults(func=_cmd_bem_train)
    r = sub.add_parser("bem-report", help="verification report of the BEM surrogate (docs + figures)")
    r.add_argument("--model", default="fowt_mdao/data/bem_surrogate.npz")
    r.add_argument("--data", default="datasets/bem")
    r.add_argument("--out", default="docs/bem_surrogate.md")
    r.add_argument("--figures", default="docs/figures")
    r.set_defaults(func=_cmd_bem_report)
    md = sub.add_parser("mooring-dataset", help="MoorDyn dataset for the mooring surrogate (resumable, MPI)")
    md.add_argument("config")
    md.add_argument("--out", required=True)
    md.set_defaults(func=_cmd_mooring_dataset)
    mt = sub.add_parser("mooring-train", help="train the windowed mooring-load surrogate")
    mt.add_argument(
        "--data", action="append", help=f"dataset folder (repeat to combine; default {' '.join(SHIPPED_MOORING_DATA)})"
    )
    mt.add_argument("--dataset-config", default="datasets/mooring_dataset.yaml")
    mt.add_argument("--config", default="datasets/mooring_training_residual.yaml")
    mt.add_argument("--out", default="fowt_mdao/data/mooring_surrogate.npz")
    mt.add_argument("--workers", type=int, default=1, help="configurations trained at once (one CPU thread each)")
    mt.set_defaults(func=_cmd_mooring_train)
    mr = sub.add_parser("mooring-report", help="verification report of the mooring surrogate")
    mr.add_argument("--model", default="fowt_mdao/data/mooring_surrogate.npz")
    mr.add_argument(
        "--data", action="append", help="dataset folder(s) used in training (default: those the model names)"
    )
    mr.add_argument("--out", default="docs/mooring_surrogate.md")
    mr.add_argument("--figures", default="docs/figures")
    mr.set_defaults(func=_cmd_mooring_report)


PARALLEL_SURROGATE_COMMANDS = {_cmd_bem_dataset, _cmd_mooring_dataset}
