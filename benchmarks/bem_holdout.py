"""Capytaine on spars the BEM surrogate never saw: the hold-out set its CI guard checks.

Draws ``N_DESIGNS`` spars from the Table 5 lattice of ``datasets/bem_dataset.yaml`` with a seed of
its own (``SEED``), refuses any that is in the local dataset (``datasets/bem``, when present) and
solves each with the dataset's own pipeline (``surrogates.bem_dataset.solve_design``: same mesh rule,
water depth and 113 frequencies). Writes ``tests/data/bem_holdout.npz`` (drafts, radii, omega,
targets in the dataset's column order, A_inf; provenance in ``metadata``), which
``tests/surrogates/test_bem_holdout.py`` compares with the shipped surrogate. Run
``.venv/bin/python benchmarks/bem_holdout.py`` (about a minute per design on one core).
"""

import json
import sys
from importlib import metadata
from pathlib import Path

import numpy as np

from fowt_mdao.config import load_bem_dataset_config
from fowt_mdao.io.files import write_npz
from fowt_mdao.surrogates.bem_dataset import frequency_grid, load_dataset, sample_designs, solve_design

ROOT = Path(__file__).resolve().parents[1]
SEED, N_DESIGNS = 20261215, 4
OUT = ROOT / "tests" / "data" / "bem_holdout.npz"


def main() -> None:
    cfg = load_bem_dataset_config(ROOT / "datasets" / "bem_dataset.yaml")
    drafts, radii = sample_designs(cfg.model_copy(update={"seed": SEED, "n_designs": N_DESIGNS, "draw_block": None}))
    try:
        seen = load_dataset(ROOT / "datasets" / "bem")
        known = {(float(d), *map(float, r)) for d, r in zip(seen["draft"], seen["radii"], strict=True)}
    except FileNotFoundError:
        known = set()
    for d, r in zip(drafts, radii, strict=True):
        if (float(d), *map(float, r)) in known:
            sys.exit(f"design {d}, {r} is in the training dataset; choose another seed")
    omega = frequency_grid(cfg)
    targets, a_inf = [], []
    for k, (d, r) in enumerate(zip(drafts, radii, strict=True)):
        y, ainf, seconds = solve_design(cfg, float(d), np.asarray(r, float), omega)
        targets.append(y)
        a_inf.append(ainf)
        print(f"  design {k + 1}/{N_DESIGNS}: draft {d:g} m, radii {r.tolist()} ({seconds:.0f} s)", flush=True)
    meta = {
        "seed": SEED,
        "lattice": "datasets/bem_dataset.yaml",
        "checked_against_dataset_designs": len(known),
        "capytaine": metadata.version("capytaine"),
    }
    write_npz(
        OUT,
        compressed=True,
        draft=drafts,
        radii=radii,
        omega=omega,
        targets=np.array(targets),
        a_inf=np.array(a_inf),
        metadata=json.dumps(meta),
    )
    print(f"wrote {OUT}")


if __name__ == "__main__":
    main()
