"""The mooring surrogate against its physics baseline: quasi-static MoorPy on the same fairlead motion.

Run ``.venv/bin/python benchmarks/mooring_baseline.py [--data datasets/mooring]`` (about 30 s; the
dataset is gitignored, see the README). For each test sample of the shipped model's split, the
upwind line's quasi-static F_x(t) comes from a MoorPy table (:class:`MooringTable`) over the
sample's own fairlead span and height, and is compared with MoorDyn's (the target) and the
network's: R² and MAPE of the per-sample mean and standard deviation, as in Table 15. Written to
``benchmarks/results_mooring_baseline.json``. Not a test.
"""

import argparse
import json
import os
from pathlib import Path

import numpy as np

from fowt_mdao.adapters.mooring_table import LineBox, MooringTable
from fowt_mdao.physics.mooring import MooringLayout
from fowt_mdao.surrogates.metrics import metrics
from fowt_mdao.surrogates.mooring_dataset import VARIABLES
from fowt_mdao.surrogates.mooring_surrogate import MooringSurrogate
from fowt_mdao.surrogates.mooring_train import load_records, record_scalars

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--data", default=str(ROOT / "datasets" / "mooring"))
    parser.add_argument("--model", default=str(ROOT / "fowt_mdao" / "data" / "mooring_surrogate.npz"))
    parser.add_argument("--out", default=str(ROOT / "benchmarks" / "results_mooring_baseline.json"))
    args = parser.parse_args()
    from fowt_mdao.config import load_design
    from fowt_mdao.model import mooring_layout

    chain = mooring_layout(load_design(ROOT / "inputs" / "oc3_reference.yaml")).chain  # Table 11 coefficients
    sur = MooringSurrogate.load(args.model)
    recs = load_records(Path(args.data))
    scalars = record_scalars(recs["variables"])
    test = set(sur.metadata["test_sample_ids"])
    stats = {k: [] for k in ("moordyn", "quasi_static", "network")}
    for k in np.flatnonzero([i in test for i in recs["sample_id"]]):
        v = dict(zip(VARIABLES, recs["variables"][k], strict=True))
        layout = MooringLayout(
            (180.0, 300.0, 60.0),
            v["fairlead_radius_m"],
            v["fairlead_z_m"],
            v["anchor_radius_m"],
            v["anchor_z_m"],
            v["line_length_m"],
            v["chain_diameter_m"],
            chain,
        )
        x_f, z_f = recs["x_f"][k].astype(float), recs["z_f"][k].astype(float)
        span = v["anchor_radius_m"] - v["fairlead_radius_m"] + x_f  # x_f > 0 moves away from the anchor
        table = MooringTable(layout, -v["anchor_z_m"], 1025.0, 9.80665, LineBox.around(span, z_f, 0.5, (1.0, 0.5)))
        series = {
            "moordyn": recs["fx"][k].astype(float),
            "quasi_static": table.at_coordinates(span, z_f).fx,
            "network": sur.predict(scalars[k], x_f, z_f, sur.metadata["sample_dt_s"])[0],
        }
        for key, fx in series.items():
            stats[key].append((fx.mean() / 1e3, fx.std() / 1e3))
    ref = np.array(stats["moordyn"])
    shown = {k: os.path.relpath(Path(getattr(args, k)).resolve(), ROOT) for k in ("model", "data")}
    result = {"n_test_samples": len(ref), **shown}
    for key in ("quasi_static", "network"):
        pred = np.array(stats[key])
        result[key] = {
            f"fx_{name}": metrics(ref[:, j], pred[:, j]) | {"MAPE": float(np.mean(np.abs(pred[:, j] / ref[:, j] - 1)))}
            for j, name in enumerate(("mean", "std"))
        }
    result["median_dynamic_share_of_std"] = float(np.median(1.0 - np.array(stats["quasi_static"])[:, 1] / ref[:, 1]))
    Path(args.out).write_text(json.dumps(result, indent=2) + "\n")
    for key in ("quasi_static", "network"):
        s, m = result[key]["fx_std"], result[key]["fx_mean"]
        print(f"{key:12s}: per-sample std R2 {s['R2']:.3f} (MAPE {s['MAPE']:.3f}), mean R2 {m['R2']:.4f}")
    print(f"median share of the std that quasi-static misses: {result['median_dynamic_share_of_std']:.3f}")


if __name__ == "__main__":
    main()
