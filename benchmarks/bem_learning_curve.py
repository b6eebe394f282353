"""Learning curve of the BEM surrogate: accuracy on unseen spars against dataset size and network.

The designs of ``datasets/bem`` are split once (seeded by design): a fixed tenth is the test set
for every point of the curve; the training pools are nested, the first N of the rest in the
dataset's draw order (150, 300, 600 and all), each with its own tenth for validation. Every
network of ``GRID`` trains on every pool with the shipped model's settings
(``datasets/bem_training_quick.yaml``: Adam, learning rate halved on plateaus, early stopping).
Accuracy is the issue's measure, per design and coefficient (never pooled across units): the RMS
error over the 113 frequencies over the coefficient's peak |value| in Capytaine's solution, with
the damping from the predicted excitation (Haskind) as the shipped model predicts it; the
committed hold-out spars (``tests/data/bem_holdout.npz``) are scored as well. Writes
``benchmarks/results_bem_learning_curve.json`` (median and worst NRMSE per coefficient, training
time) and ``docs/figures/bem_learning_curve.png``. Run
``OMP_NUM_THREADS=1 .venv/bin/python benchmarks/bem_learning_curve.py`` (seconds to minutes per
network and pool on one core); ``--render`` prints the README's table, ``--plot`` redraws the
figure. Not a test.
"""

import json
import sys
import time
from pathlib import Path

import numpy as np

from fowt_mdao.surrogates.bem_dataset import TARGETS, design_nrmse, feature_table, load_dataset
from fowt_mdao.surrogates.bem_surrogate import BemPredictor
from fowt_mdao.surrogates.bem_train import grid_from, load_bem_training_config
from fowt_mdao.surrogates.mlp import Scaler
from fowt_mdao.surrogates.training import train

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results_bem_learning_curve.json"
FIGURE = ROOT / "docs" / "figures" / "bem_learning_curve.png"
SIZES = (150, 300, 600)  # then every training design
GRID = ((1, 128, "sigmoid"), (2, 128, "sigmoid"), (2, 256, "sigmoid"))  # the shipped network, deeper, wider
SEED = 1


def summary(values: np.ndarray) -> dict:
    return {
        "median": float(np.median(values)),
        "worst": float(values.max()),
        "worst_by_coefficient": dict(zip(TARGETS, map(float, values.max(axis=0)), strict=True)),
        "median_by_coefficient": dict(zip(TARGETS, map(float, np.median(values, axis=0)), strict=True)),
    }


def main() -> None:
    cfg = load_bem_training_config(ROOT / "datasets" / "bem_training_quick.yaml")
    shipped = BemPredictor.load(ROOT / "fowt_mdao" / "data" / "bem_surrogate.npz")
    data = load_dataset(ROOT / "datasets" / "bem")
    x, y, groups = feature_table(data)
    n = data["draft"].size
    order = np.random.default_rng(SEED).permutation(n)
    test = np.sort(order[: n // 10])
    pool = np.setdiff1d(np.arange(n), test)  # in draw order (sample ids ascending)
    holdout = np.load(ROOT / "tests" / "data" / "bem_holdout.npz")
    rows = []
    for size in (*SIZES, pool.size):
        designs = pool[:size]
        val = np.sort(np.random.default_rng(SEED).permutation(designs)[: max(1, size // 10)])
        tr = np.setdiff1d(designs, val)
        in_tr, in_va = np.isin(groups, tr), np.isin(groups, val)
        xs, ys = Scaler.fit(x[in_tr]), Scaler.fit(y[in_tr])
        for depth, width, activation in GRID:
            one = {"depth": [depth], "width": [width], "activation": [activation], "learning_rate": [0.005]}
            (hyper,) = grid_from({k: v for k, v in cfg.items() if k != "init_seeds"} | one)  # one training each
            start = time.perf_counter()
            trial = train(
                xs.transform(x[in_tr]), ys.transform(y[in_tr]), xs.transform(x[in_va]), ys.transform(y[in_va]), hyper
            )
            seconds = time.perf_counter() - start
            predictor = BemPredictor(trial.model, xs, ys, shipped.metadata)
            scores = design_nrmse(
                predictor, data["draft"][test], data["radii"][test], data["omega"], data["targets"][test]
            )
            unseen = design_nrmse(predictor, holdout["draft"], holdout["radii"], holdout["omega"], holdout["targets"])
            row = {
                "train_designs": int(tr.size),
                "validation_designs": int(val.size),
                "network": f"{depth} x {width} {activation}",
                "parameters": trial.n_parameters,
                "val_mse": trial.val_mse,
                "best_epoch": trial.best_epoch,
                "training_time_s": seconds,
                "test": summary(scores),
                "holdout": summary(unseen),
            }
            rows.append(row)
            print(
                f"{tr.size:4d} designs, {row['network']}: test NRMSE median {row['test']['median']:.4f}, "
                f"worst {row['test']['worst']:.4f}; hold-out median {row['holdout']['median']:.4f}, "
                f"worst {row['holdout']['worst']:.4f} ({seconds:.0f} s)",
                flush=True,
            )
    out = {"dataset_designs": int(n), "test_designs": int(test.size), "seed": SEED, "rows": rows}
    RESULTS.write_text(json.dumps(out, indent=2) + "\n")
    plot(out)


def render(out: dict) -> str:
    """The README's learning-curve table from ``results_bem_learning_curve.json``."""
    rows = [
        "| training designs | network | test median | test worst (coefficient) | hold-out median | "
        "hold-out worst (coefficient) | training |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in out["rows"]:
        cells = []
        for key in ("test", "holdout"):
            worst = r[key]["worst_by_coefficient"]
            name = max(worst, key=worst.get)
            cells += [f"{100 * r[key]['median']:.2f} %", f"{100 * worst[name]:.1f} % ({name})"]
        rows.append(
            f"| {r['train_designs']} | {r['network']} | " + " | ".join(cells) + f" | {r['training_time_s']:.0f} s |"
        )
    return "\n".join(rows)


def plot(out: dict) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, key in zip(axes, ("median", "worst"), strict=True):
        for network in dict.fromkeys(r["network"] for r in out["rows"]):
            rows = [r for r in out["rows"] if r["network"] == network]
            sizes = [r["train_designs"] for r in rows]
            ax.loglog(sizes, [r["test"][key] for r in rows], "o-", label=f"{network}, test designs")
            ax.loglog(sizes, [r["holdout"][key] for r in rows], "s--", label=f"{network}, hold-out spars")
        ax.axhline(0.01 if key == "median" else 0.05, color="k", lw=0.8, ls=":", label="target")
        ax.set_xlabel("training designs")
        ax.set_title(f"{key} NRMSE over designs and coefficients")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("NRMSE (RMS error / peak |value|)")
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(FIGURE, dpi=120)


if __name__ == "__main__":
    if "--render" in sys.argv:
        print(render(json.loads(RESULTS.read_text())))
    elif "--plot" in sys.argv:
        plot(json.loads(RESULTS.read_text()))
    else:
        main()
