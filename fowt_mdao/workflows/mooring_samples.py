"""``fowt-mdao mooring-dataset``: simulate the DOE's samples (C1 fairlead motion, MoorDyn loads) in shards.

For each sample the base design gets the sample's mooring geometry and platform CG; the C1 model
(cached BEM, shipped aero table) gives the 1 h platform motion in the sample's environment; the
first ``record_s`` seconds, ramped in from the mean position, drive MoorDyn at the fairlead of the
most loaded line (at the mean offsets), in that line's own vertical plane. Stored per sample: the
features of Table 13 and the targets of Table 14. Shards are written atomically and skipped on a
re-run; under ``mpiexec`` each rank takes every size-th shard. The folder's manifest
(:func:`dataset_manifest`) keeps a run with another configuration or base design out of it.
"""

import hashlib
import json
from pathlib import Path

import numpy as np

from fowt_mdao.config import InputError, load_design
from fowt_mdao.config.mooring_dataset_schema import MooringDatasetConfig
from fowt_mdao.config.schema import CasesFile
from fowt_mdao.io.files import remove_stale_temporaries, write_npz
from fowt_mdao.parallel import World
from fowt_mdao.physics.mooring import line_fairlead_motion, most_loaded_line
from fowt_mdao.physics.physics_errors import PhysicsError
from fowt_mdao.surrogates.manifest import MANIFEST, claim_folder
from fowt_mdao.surrogates.mooring_dataset import VARIABLES, design_variant, feasible, sample_doe


def simulate_sample(cfg: MooringDatasetConfig, base, values: dict, cache_dir=None, comm=None) -> dict[str, np.ndarray]:
    """Features and targets of one sample (raises PhysicsError when the physics fails); ``comm`` for OpenMDAO."""
    from fowt_mdao.adapters.moordyn_sim import simulate_fairlead_loads
    from fowt_mdao.model import build_problem
    from fowt_mdao.options import mooring_layout

    design = design_variant(base, values)
    case = {"hs_m": values["hs_m"], "tp_s": values["tp_s"]}
    if values["wind_speed_m_s"] > 0.0:  # a wind speed level of 0 is a wave-only sea
        case |= {"wind_speed_m_s": values["wind_speed_m_s"], "turbulence_intensity": values["turbulence_intensity"]}
    cases = CasesFile.model_validate({"name": "sample", "cases": {"s": case}})
    prob = build_problem(design, cases, cache_dir=cache_dir, comm=comm)
    try:
        prob.run_model()
    except Exception as exc:  # OpenMDAO AnalysisError wraps the named physics error
        raise PhysicsError(str(exc)) from exc
    get = lambda n: np.asarray(prob.get_val(f"cases.case_s.{n}"))  # noqa: E731
    time = get("time")
    keep = time <= cfg.record_s
    t = time[keep]
    ramp = np.clip(t / cfg.ramp_s, 0.0, 1.0) if cfg.ramp_s > 0 else np.ones_like(t)
    motion = [
        get(f"mean_{d}")[0] + ramp * (get(f"{d}_ts")[keep] - get(f"mean_{d}")[0]) for d in ("surge", "heave", "pitch")
    ]
    layout = mooring_layout(design)
    line = most_loaded_line(prob.get_val("cases.case_s.fairlead_tension"), layout.headings_deg)
    env = design.environment
    loads = simulate_fairlead_loads(
        layout,
        env.water_depth_m,
        env.rho_water_kg_m3,
        env.gravity_m_s2,
        t,
        *motion,
        chain=design.mooring.chain.model_dump(),
        line=line,
    )
    x_f, z_f = line_fairlead_motion(layout, *motion, line)
    stride = max(1, int(round(cfg.sample_dt_s / (t[1] - t[0]))))
    sel = np.flatnonzero(t >= cfg.discard_s)[::stride]
    return {
        "x_f": x_f[sel],
        "z_f": z_f[sel],
        "fx": loads.fx[sel],
        "fz": loads.fz[sel],
        "time": t[sel] - t[sel][0],
    }


def _shard(out: Path, k: int) -> Path:
    return Path(out) / "shards" / f"shard_{k:05d}.npz"


def dataset_manifest(cfg: MooringDatasetConfig, config_path: Path) -> dict:
    """The folder manifest (:mod:`~fowt_mdao.surrogates.manifest`) of a configuration.

    The configuration less its name, with the SHA-256 of its base design file in place of that file's path.
    """
    design = (Path(config_path).parent / cfg.design).resolve()
    digest = hashlib.sha256(design.read_bytes()).hexdigest()
    return cfg.model_dump(mode="json", exclude={"name", "design"}) | {"design_sha256": digest}


def generate(
    cfg: MooringDatasetConfig, config_path: Path, out: Path, w: World | None = None, cache_dir=None, progress=None
) -> dict[str, int]:
    """Simulate the missing shards of this rank (of ``w``, default serial); returns counts of kept and dropped samples.

    Under ``mpiexec`` each rank takes every size-th shard and builds its C1 problems on ``MPI.COMM_SELF``.
    A folder of shards simulated with another configuration is refused (:func:`dataset_manifest`).
    """
    claim_folder(out, dataset_manifest(cfg, config_path))
    w = World() if w is None else w
    rank, size = w.rank, w.size
    base = load_design((config_path.parent / cfg.design).resolve())
    doe = sample_doe(cfg)
    n_shards = -(-doe.shape[0] // cfg.shard_size)
    counts = {"kept": 0, "infeasible": 0, "failed": 0}
    mine = [k for k in range(rank, n_shards, size) if not _shard(out, k).exists()]
    for k in mine:  # this rank's shards only: another rank may be writing its own
        remove_stale_temporaries(_shard(out, k).parent, _shard(out, k).name)
    for done, k in enumerate(mine):
        if _shard(out, k).exists():  # another process finished it meanwhile
            continue
        rows = range(k * cfg.shard_size, min((k + 1) * cfg.shard_size, doe.shape[0]))
        kept, status = [], []
        for i in rows:
            values = dict(zip(VARIABLES, doe[i], strict=True))
            if not feasible(values, cfg.alpha_moor_range):
                status.append("infeasible")
                continue
            try:
                kept.append((i, simulate_sample(cfg, base, values, cache_dir, w.local_comm)))
                status.append("kept")
            except (PhysicsError, InputError):
                status.append("failed")
        for s in status:
            counts[s] += 1
        arrays = {
            "sample_id": np.array([i for i, _ in kept], dtype=np.int64),
            "variables": doe[[i for i, _ in kept]] if kept else np.zeros((0, len(VARIABLES))),
            "status_rows": np.array(list(rows)),
            "status": np.array(status),
        }
        for key in ("x_f", "z_f", "fx", "fz"):
            arrays[key] = (
                np.stack([s[key] for _, s in kept]).astype(np.float32) if kept else np.zeros((0, 0), np.float32)
            )
        write_npz(_shard(out, k), compressed=True, **arrays)
        if progress is not None:
            progress(done + 1, len(mine), counts)
    return counts


#: manifest keys that every folder a mooring surrogate trains on shares with the training's dataset config
TRAINING_KEYS = ("sample_dt_s", "design_sha256")


def check_training_folders(cfg: MooringDatasetConfig, config_path: Path, data_dirs: list[Path]) -> None:
    """Raise :class:`InputError` if a folder's shards were sampled at another step or from another base design.

    ``mooring-train`` takes the sampling step and the line physics from one dataset config; folders
    generated with other DOEs or seas combine, but not with another step or design. A folder without
    a manifest passes.
    """
    expected = dataset_manifest(cfg, config_path)
    for folder in data_dirs:
        path = Path(folder) / MANIFEST
        if path.exists():
            have = json.loads(path.read_text())
            for key in TRAINING_KEYS:
                if have.get(key) != expected[key]:
                    raise InputError(
                        path, key, have.get(key),
                        f"the training's dataset config {config_path} has {expected[key]!r}; train these folders apart",
                    )  # fmt: skip
