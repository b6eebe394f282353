"""The shipped BEM surrogate's test designs re-solved on the refined lidded mesh.

The shipped model is trained and scored on ``datasets/bem`` (uniform 2.5 m panels, no lid), whose
own error against the refined lidded mesh of ``datasets/bem_dataset_refined.yaml`` reaches 7 % of
B33's peak (``benchmarks/bem_dataset_mesh.py``). This solves each of the model's test designs
(its ``test_sample_ids``; the same draft, radii, mass and 113 frequencies) with that mesh rule
(``surrogates.bem_dataset.solve_design``), one file per design in ``datasets/bem_test_refined/``,
written atomically: a rerun, also after ``kill -9``, solves only the missing designs, and under
``mpiexec -n N`` rank r takes every N-th. The designs go in order of the shipped model's worst
NRMSE against the uniform mesh, the worst first. Run
``OMP_NUM_THREADS=1 .venv/bin/mpiexec -n 2 .venv/bin/python benchmarks/bem_test_refined.py``
(about 25 s a design on one core, 1.7 times the uniform mesh's solve).

``--report`` scores, per coefficient and never pooled across units (RMS difference over the
frequencies over the refined coefficient's peak |value|; the excitation as one complex coefficient
per mode): the uniform mesh against the refined one, and the shipped model against each mesh's
solution, with its damping from its excitation (Haskind) as it predicts it; it writes
``benchmarks/results_bem_test_refined.json``, and ``--render`` prints the README's table.
``tests/surrogates/test_bem_test_refined.py`` holds the shipped model to these scores.
"""

import argparse
import json
from pathlib import Path

import numpy as np

from fowt_mdao.config import load_bem_dataset_config
from fowt_mdao.io.files import write_npz
from fowt_mdao.parallel import world
from fowt_mdao.surrogates.bem_dataset import (
    DAMPINGS,
    MESH_KEYS,
    SOLUTION_COLUMNS,
    TARGETS,
    design_nrmse,
    frequency_grid,
    haskind_consistency,
    load_dataset,
    predicted_targets,
    solution_nrmse,
    solve_design,
)
from fowt_mdao.surrogates.bem_surrogate import BemPredictor

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / "datasets" / "bem_dataset_refined.yaml"
OUT = ROOT / "datasets" / "bem_test_refined"
MODEL = ROOT / "fowt_mdao" / "data" / "bem_surrogate.npz"
RESULTS = ROOT / "benchmarks" / "results_bem_test_refined.json"
#: the band below the dataset's two top frequencies (2.0 and 2.5 rad/s, wave periods of 3.1 and 2.5 s)
LOW_BAND_RAD_S = 1.5


def design_path(sample_id: int) -> Path:
    return OUT / f"design_{sample_id:05d}.npz"


def load_designs(folder: Path = OUT) -> dict[str, np.ndarray]:
    """Every solved design of ``folder`` (sorted by sample id): per-design arrays and the common omega."""
    parts = [dict(np.load(f)) for f in sorted(Path(folder).glob("design_*.npz"))]
    if not parts:
        raise FileNotFoundError(f"no designs in {folder}")
    data = {k: np.stack([p[k] for p in parts]) for k in parts[0] if k != "omega"}
    return data | {"omega": parts[0]["omega"]}


def order_of_work() -> list[int]:
    """The model's test sample ids, worst NRMSE against the uniform mesh first."""
    model = BemPredictor.load(MODEL)
    data = load_dataset(ROOT / "datasets" / "bem")
    keep = np.isin(data["sample_id"], model.metadata["dataset"]["test_sample_ids"])
    worst = design_nrmse(model, data["draft"][keep], data["radii"][keep], data["omega"], data["targets"][keep])
    return [int(i) for i in data["sample_id"][keep][np.argsort(-worst.max(axis=1), kind="stable")]]


def solve_missing() -> None:
    """Solve this rank's designs that have no file yet."""
    w = world()
    cfg = load_bem_dataset_config(CONFIG)
    uniform = load_dataset(ROOT / "datasets" / "bem")
    omega = frequency_grid(cfg)
    if not np.array_equal(omega, uniform["omega"]):
        raise SystemExit(f"{CONFIG.name}: its frequencies differ from datasets/bem's")
    OUT.mkdir(parents=True, exist_ok=True)
    mine = [i for i in order_of_work()[w.rank :: w.size] if not design_path(i).exists()]
    for n, i in enumerate(mine, 1):
        k = int(np.searchsorted(uniform["sample_id"], i))
        draft, radii = float(uniform["draft"][k]), uniform["radii"][k]
        targets, a_inf, seconds = solve_design(cfg, draft, radii, omega)
        write_npz(
            design_path(i),
            sample_id=np.int64(i),
            draft=np.float64(draft),
            radii=radii,
            omega=omega,
            targets=targets,
            added_mass_inf=a_inf,
            solve_time_s=np.float64(seconds),
            mesh=json.dumps(cfg.model_dump(include=set(MESH_KEYS))),
        )
        print(f"rank {w.rank}: design {n}/{len(mine)}: sample {i} ({seconds:.0f} s)", flush=True)


def both_meshes() -> tuple[dict, dict]:
    """The re-solved designs and the same designs of ``datasets/bem`` (checked to be the model's test designs)."""
    refined = load_designs()
    uniform = load_dataset(ROOT / "datasets" / "bem")
    rows = np.searchsorted(uniform["sample_id"], refined["sample_id"])
    uniform = {k: (v if k == "omega" else v[rows]) for k, v in uniform.items()}
    for key in ("sample_id", "draft", "radii", "omega"):
        if not np.array_equal(uniform[key], refined[key]):
            raise ValueError(f"{OUT}: {key} differs from datasets/bem's")
    return uniform, refined


def scores(model: BemPredictor, uniform: dict, refined: dict) -> dict[str, np.ndarray]:
    """NRMSE (designs, len(SOLUTION_COLUMNS)) of the uniform mesh and of the model against each mesh's solution."""
    predicted = predicted_targets(model, refined["draft"], refined["radii"], refined["omega"])
    low = refined["omega"] <= LOW_BAND_RAD_S
    return {
        "uniform mesh": solution_nrmse(uniform["targets"], refined["targets"]),
        "model against uniform": solution_nrmse(predicted, uniform["targets"]),
        "model against refined": solution_nrmse(predicted, refined["targets"]),
        "model against refined, to 1.5 rad/s": solution_nrmse(predicted[:, low], refined["targets"][:, low]),
    }


def _by_column(names, values: np.ndarray, ids: np.ndarray) -> dict:
    """Per column of ``values`` (designs, columns): median, worst and the worst design's sample id."""
    return {
        c: {"median": float(np.median(v)), "worst": float(v.max()), "worst_sample": int(ids[np.argmax(v)])}
        for c, v in zip(names, values.T, strict=True)
    }


def report() -> dict:
    """Scores of every re-solved design by column, the median over all and the designs with a column above 5 %."""
    model = BemPredictor.load(MODEL)
    uniform, refined = both_meshes()
    ids = refined["sample_id"]
    env = model.metadata["environment"]
    out = {"designs": int(ids.size), "test_designs": len(model.metadata["dataset"]["test_sample_ids"])}
    for name, values in scores(model, uniform, refined).items():
        out[name] = _by_column(SOLUTION_COLUMNS, values, ids) | {
            "median_all": float(np.median(values)),
            "designs_above_5_pct": int(np.sum(values.max(axis=1) > 0.05)),
        }
    for name, data in (("uniform", uniform), ("refined", refined)):
        own = haskind_consistency(refined["omega"], data["targets"], env)
        out[f"haskind consistency, {name}"] = _by_column(DAMPINGS, own, ids)
    out["b33_worst_point"] = worst_point(model, uniform, refined, "B33", out["uniform mesh"]["B33"]["worst_sample"])
    out["solve_time_s_median"] = float(np.median(refined["solve_time_s"]))
    return out


def worst_point(model: BemPredictor, uniform: dict, refined: dict, name: str, sample: int) -> dict:
    """Where one design's coefficient differs most between the meshes: each mesh's and the model's value there."""
    k = int(np.flatnonzero(refined["sample_id"] == sample)[0])
    j = TARGETS.index(name)
    ref, uni = refined["targets"][k][:, j], uniform["targets"][k][:, j]
    at = int(np.argmax(np.abs(uni - ref)))
    predicted = predicted_targets(model, refined["draft"][k : k + 1], refined["radii"][k : k + 1], refined["omega"])
    peak = np.abs(ref).max()
    return {
        "sample_id": sample, "coefficient": name, "omega_rad_s": float(refined["omega"][at]),
        "uniform_over_peak": float(uni[at] / peak), "refined_over_peak": float(ref[at] / peak),
        "model_over_peak": float(predicted[0][at, j] / peak),
    }  # fmt: skip


ROWS = {
    "the dataset's uniform mesh against the refined lidded mesh": "uniform mesh",
    "shipped surrogate against the uniform mesh (its training data)": "model against uniform",
    "shipped surrogate against the refined lidded mesh": "model against refined",
    "the same, frequencies up to 1.5 rad/s": "model against refined, to 1.5 rad/s",
}


def render(out: dict) -> str:
    """The README table: each coefficient's worst NRMSE over the designs, and the median over all."""
    lines = [
        f"| {out['designs']} test designs | median | " + " | ".join(SOLUTION_COLUMNS) + " | designs above 5 % |",
        "|---|---|" + "---|" * len(SOLUTION_COLUMNS) + "---|",
    ]
    for label, key in ROWS.items():
        cells = [f"{100 * out[key][c]['worst']:.1f} %" for c in SOLUTION_COLUMNS]
        above = out[key]["designs_above_5_pct"]
        lines.append(f"| {label} | {100 * out[key]['median_all']:.2f} % | " + " | ".join(cells) + f" | {above} |")
    return "\n".join(lines)


if __name__ == "__main__":
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--report", action="store_true", help="score the solved designs, write the JSON")
    parser.add_argument("--render", action="store_true", help="print the README table from the JSON")
    args = parser.parse_args()
    if args.render:
        print(render(json.loads(RESULTS.read_text())))
    elif args.report:
        RESULTS.write_text(json.dumps(report(), indent=2) + "\n")
        print(render(json.loads(RESULTS.read_text())))
    else:
        solve_missing()
