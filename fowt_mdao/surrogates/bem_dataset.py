"""BEM-surrogate dataset: Capytaine on spar designs sampled from the Table 5 lattice.

Designs are drawn without replacement from the full factorial lattice (draft x radius^n_radii) by
a seeded generator, so the sample list is fixed by the configuration. Sample i belongs to shard
i // shard_size; a shard is written atomically once all its designs are solved, so an interrupted
run (even kill -9) loses at most the shards in progress and never duplicates a sample. Under MPI
(``mpiexec -n N``) rank r solves shards r, r + N, ... The folder's manifest records the
configuration its shards were solved with (:func:`dataset_manifest`), so a run with another mesh,
lattice or frequency grid cannot add its shards to them.
"""

import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from fowt_mdao.adapters.capytaine_bem import mesh_spec, panel_size_for, solve_bem
from fowt_mdao.config.bem_dataset_schema import BemDatasetConfig, Lattice
from fowt_mdao.config.errors import InputError
from fowt_mdao.io.files import remove_stale_temporaries, write_npz
from fowt_mdao.physics.haskind import haskind_damping, haskind_factor
from fowt_mdao.physics.hydro_coefficients import RADIATION_PAIRS
from fowt_mdao.physics.hydrostatics import hydrostatics
from fowt_mdao.physics.spar_geometry import make_profile
from fowt_mdao.surrogates.manifest import claim_folder

#: Names of the 13 inputs and 14 targets (Table 6), in column order.
INPUTS = ("draft",) + tuple(f"radius_{k + 1}" for k in range(9)) + ("mass", "cb_z", "omega")
TARGETS = (
    tuple(f"A{2 * i + 1}{2 * j + 1}" for i, j in RADIATION_PAIRS)
    + tuple(f"B{2 * i + 1}{2 * j + 1}" for i, j in RADIATION_PAIRS)
    + ("X1_re", "X1_im", "X3_re", "X3_im", "X5_re", "X5_im")
)


def levels(lat: Lattice) -> np.ndarray:
    """Lattice levels min..max in steps (inclusive)."""
    n = int(round((lat.max - lat.min) / lat.step)) + 1
    return lat.min + lat.step * np.arange(n)


def frequency_grid(cfg: BemDatasetConfig) -> np.ndarray:
    """The non-uniform frequency vector: each [start, stop, step] segment, stop inclusive."""
    parts = [np.arange(a, b + 0.5 * s, s) for a, b, s in cfg.omega_segments_rad_s]
    return np.unique(np.round(np.concatenate(parts), 6))


def _draw(cfg: BemDatasetConfig, n_total: int) -> np.ndarray:
    """Lattice indices of the designs, shape (n_designs,).

    One block (``draw_block`` unset) is ``choice(n_total, n_designs, replace=False)`` of the seed.
    With blocks of size b, block 0 is that draw of b and block j > 0 that of the seed stream
    ``(seed, j)``, less the designs drawn before; blocks are added until n_designs are drawn, so a
    larger n_designs extends the list and leaves its start as it was.
    """
    block = cfg.draw_block or cfg.n_designs
    drawn: list[int] = []
    seen: set[int] = set()
    j = 0
    while len(drawn) < cfg.n_designs:
        rng = np.random.default_rng(cfg.seed if j == 0 else [cfg.seed, j])
        for index in rng.choice(n_total, size=min(block, n_total), replace=False).tolist():
            if index not in seen and len(drawn) < cfg.n_designs:
                seen.add(index)
                drawn.append(index)
        j += 1
    return np.array(drawn, dtype=np.int64)


def sample_designs(cfg: BemDatasetConfig) -> tuple[np.ndarray, np.ndarray]:
    """Drafts (n,) and radii (n, n_radii) of the sampled designs, without replacement from the lattice."""
    drafts, radii = levels(cfg.draft_m), levels(cfg.radius_m)
    n_total = drafts.size * radii.size**cfg.n_radii
    if cfg.n_designs > n_total:
        raise ValueError(f"n_designs {cfg.n_designs} exceeds the lattice size {n_total}")
    flat = _draw(cfg, n_total)
    digits = np.empty((cfg.n_designs, cfg.n_radii), dtype=np.int64)
    rest = flat.copy()
    for k in range(cfg.n_radii):
        digits[:, k] = rest % radii.size
        rest //= radii.size
    return drafts[rest], radii[digits]


def design_features(cfg: BemDatasetConfig, draft: float, radii: np.ndarray) -> tuple[float, float]:
    """Dependent inputs: platform mass [kg] (freely floating, see MassRule) and CB height [m]."""
    profile = make_profile(radii, draft)
    hs = hydrostatics(profile, cfg.rho_water_kg_m3, cfg.gravity_m_s2)
    mass = (
        cfg.rho_water_kg_m3 * hs.volume - cfg.mass.turbine_mass_kg - cfg.mass.mooring_vertical_load_N / cfg.gravity_m_s2
    )
    return float(mass), float(hs.cb_z)


def solve_design(
    cfg: BemDatasetConfig, draft: float, radii: np.ndarray, omega: np.ndarray
) -> tuple[np.ndarray, np.ndarray, float]:
    """Targets (n_omega, 14), infinite-frequency A11, A15, A33, A55 (4,) of one design, and the solve time [s]."""
    profile = make_profile(radii, draft)
    panel = panel_size_for(float(omega.max()), cfg.water_depth_m, cfg.gravity_m_s2, cfg.max_panel_size_m)
    t0 = time.perf_counter()
    h = solve_bem(
        profile, omega, cfg.water_depth_m, cfg.rho_water_kg_m3, cfg.gravity_m_s2, panel, cfg.n_azimuth,
        cfg.waterline_refinement, cfg.lid, cfg.min_panels_per_wavelength,
    )  # fmt: skip
    seconds = time.perf_counter() - t0
    a_inf = np.array([h.added_mass_inf[i, j] for i, j in RADIATION_PAIRS])
    return target_columns(h), a_inf, seconds


def target_columns(h) -> np.ndarray:
    """The 14 targets (n_omega, 14) of a BEM solution or prediction, in :data:`TARGETS` order."""
    cols = [h.added_mass[:, i, j] for i, j in RADIATION_PAIRS] + [h.damping[:, i, j] for i, j in RADIATION_PAIRS]
    for k in range(3):
        cols += [h.excitation[:, k].real, h.excitation[:, k].imag]
    return np.column_stack(cols)


def predicted_targets(predictor, drafts, radii, omega: np.ndarray) -> np.ndarray:
    """A surrogate's targets (designs, n_omega, 14) in :data:`TARGETS` order (``predict(draft, radii, omega)``)."""
    designs = zip(drafts, radii, strict=True)
    return np.stack([target_columns(predictor.predict(float(d), r, omega)) for d, r in designs])


def _nrmse(pred: np.ndarray, true: np.ndarray) -> np.ndarray:
    """RMS of |pred - true| over the frequencies (axis 1) over the peak |true|: (designs, columns)."""
    return np.sqrt(np.mean(np.abs(pred - true) ** 2, axis=1)) / np.max(np.abs(true), axis=1)


def _complex_excitation(targets: np.ndarray) -> np.ndarray:
    return targets[..., 8::2] + 1j * targets[..., 9::2]


def design_nrmse(predictor, drafts, radii, omega: np.ndarray, targets: np.ndarray) -> np.ndarray:
    """NRMSE (designs, 14) of a predictor against solved targets, per design and per coefficient.

    The RMS error over the frequencies over the peak |value| of the solved coefficient; never pooled
    across coefficients. ``targets`` are (designs, n_omega, 14) in :data:`TARGETS` order.
    """
    return _nrmse(predicted_targets(predictor, drafts, radii, omega), np.asarray(targets))


#: the excitation scored as one complex coefficient per DOF (:func:`excitation_nrmse`)
EXCITATIONS = ("X1", "X3", "X5")


def excitation_nrmse(predictor, drafts, radii, omega: np.ndarray, targets: np.ndarray) -> np.ndarray:
    """NRMSE (designs, 3) of the complex excitation X1, X3, X5: RMS of |X_pred - X| over the frequencies / max |X|.

    The excitation is one complex coefficient per DOF; its real and imaginary parts, scored apart
    by :func:`design_nrmse`, are each measured against their own peak, which for the heave of some
    spars is a fraction of a percent of the coefficient's modulus.
    """
    pred = predicted_targets(predictor, drafts, radii, omega)
    return _nrmse(_complex_excitation(pred), _complex_excitation(np.asarray(targets)))


#: the columns of :func:`solution_nrmse`: added mass and damping, then the complex excitations
SOLUTION_COLUMNS = (*TARGETS[:8], *EXCITATIONS)


def solution_nrmse(targets: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """NRMSE (designs, 11) of targets (designs, n_omega, 14) against a reference for the same designs.

    In :data:`SOLUTION_COLUMNS` order: A and B as :func:`design_nrmse`, X as :func:`excitation_nrmse`;
    e.g. one mesh's solutions against another's, or a surrogate's :func:`predicted_targets`.
    """
    t, r = np.asarray(targets), np.asarray(reference)
    return np.hstack([_nrmse(t[..., :8], r[..., :8]), _nrmse(_complex_excitation(t), _complex_excitation(r))])


#: the damping coefficients and their (row, column) in the 3 x 3 surge-heave-pitch matrix
DAMPINGS = {"B11": (0, 0), "B15": (0, 2), "B33": (1, 1), "B55": (2, 2)}


def haskind_targets(omega: np.ndarray, targets: np.ndarray, env: dict) -> np.ndarray:
    """``targets`` (designs, n_omega, 14) with the damping replaced by the Haskind damping of their excitation.

    ``env`` has ``water_depth_m``, ``rho`` and ``g``.
    """
    c = haskind_factor(omega, env["water_depth_m"], env["rho"], env["g"])
    out = np.array(targets, float)
    for t in out:
        b = haskind_damping(c, t[:, 8::2] + 1j * t[:, 9::2])
        for name, (p, q) in DAMPINGS.items():
            t[:, TARGETS.index(name)] = b[:, p, q]
    return out


def haskind_consistency(omega: np.ndarray, targets: np.ndarray, env: dict) -> np.ndarray:
    """NRMSE (designs, 4) of the Haskind damping of each solution's own excitation against its damping.

    The consistency of the BEM solutions themselves, in :data:`DAMPINGS` order, over the peak of
    the solved damping: zero for an exact solution, about 1 % for the dataset's mesh, more where
    the irregular frequencies of the interior problem spoil the solution. A surrogate whose damping
    is the Haskind damping of its predicted excitation carries it in its error against these targets.
    """
    cols = [TARGETS.index(name) for name in DAMPINGS]
    true, haskind = np.asarray(targets)[:, :, cols], haskind_targets(omega, targets, env)[:, :, cols]
    return np.sqrt(np.mean((haskind - true) ** 2, axis=1)) / np.max(np.abs(true), axis=1)


def n_panels(cfg: BemDatasetConfig, draft: float, radii: np.ndarray, omega: np.ndarray) -> int:
    """Panel count of a design's mesh (the one of most frequencies; see ``solve_bem``)."""
    panel = panel_size_for(float(omega.max()), cfg.water_depth_m, cfg.gravity_m_s2, cfg.max_panel_size_m)
    return mesh_spec(make_profile(radii, draft), panel, cfg.n_azimuth, cfg.waterline_refinement, cfg.lid).n_panels


#: the configuration keys of a dataset's mesh rule (recorded in model files)
MESH_KEYS = ("max_panel_size_m", "n_azimuth", "waterline_refinement", "lid", "min_panels_per_wavelength")


def _write_shard(path: Path, **arrays) -> None:
    write_npz(path, **arrays)


def shard_path(out: Path, k: int) -> Path:
    """File of shard k."""
    return Path(out) / "shards" / f"shard_{k:05d}.npz"


#: configuration fields the shards do not depend on: a label, and the design count (raising it keeps
#: every design drawn before, see ``draw_block``)
_NOT_IN_MANIFEST = {"name", "n_designs"}


def dataset_manifest(cfg: BemDatasetConfig) -> dict:
    """The folder manifest (:mod:`~fowt_mdao.surrogates.manifest`): the configuration less name and design count."""
    return cfg.model_dump(mode="json", exclude=_NOT_IN_MANIFEST)


def generate(
    cfg: BemDatasetConfig, out: Path, rank: int = 0, size: int = 1, progress: Callable[[int, int], None] | None = None
) -> list[int]:
    """Solve the missing shards assigned to this rank; returns the shard numbers written now.

    ``progress(done, total)`` is called with 0 first, then after each shard of the rank's ``total``.

    Raises
    ------
    InputError
        If the folder's shards were solved with another configuration (:func:`dataset_manifest`).

    """
    claim_folder(out, dataset_manifest(cfg))
    omega = frequency_grid(cfg)
    drafts, radii = sample_designs(cfg)
    n_shards = -(-cfg.n_designs // cfg.shard_size)
    mine = [k for k in range(rank, n_shards, size) if not shard_path(out, k).exists()]
    for k in mine:  # this rank's shards only: another rank may be writing its own
        remove_stale_temporaries(shard_path(out, k).parent, shard_path(out, k).name)
    if progress is not None:
        progress(0, len(mine))
    written = []
    for done, k in enumerate(mine):
        if shard_path(out, k).exists():  # another process finished it meanwhile
            continue
        ids = np.arange(k * cfg.shard_size, min((k + 1) * cfg.shard_size, cfg.n_designs))
        feats, targets, a_inf, seconds = [], [], [], []
        for i in ids:
            mass, cb = design_features(cfg, drafts[i], radii[i])
            y, ainf, t = solve_design(cfg, drafts[i], radii[i], omega)
            feats.append([mass, cb])
            targets.append(y)
            a_inf.append(ainf)
            seconds.append(t)
        _write_shard(
            shard_path(out, k),
            sample_id=ids,
            draft=drafts[ids],
            radii=radii[ids],
            mass=np.array(feats)[:, 0],
            cb_z=np.array(feats)[:, 1],
            omega=omega,
            targets=np.stack(targets),
            added_mass_inf=np.array(a_inf),
            solve_time_s=np.array(seconds),
        )
        written.append(k)
        if progress is not None:
            progress(done + 1, len(mine))
    return written


def load_dataset(out: Path) -> dict[str, np.ndarray]:
    """All shards concatenated (sorted by sample id): per-design arrays plus the common omega."""
    files = sorted((Path(out) / "shards").glob("shard_*.npz"))
    if not files:
        raise FileNotFoundError(f"no shards in {out}/shards")
    parts = [dict(np.load(f)) for f in files]
    data = {k: np.concatenate([p[k] for p in parts]) for k in parts[0] if k != "omega"}
    order = np.argsort(data["sample_id"])
    data = {k: v[order] for k, v in data.items()}
    data["omega"] = parts[0]["omega"]
    if np.unique(data["sample_id"]).size != data["sample_id"].size:
        raise ValueError(f"{out}: duplicated samples across shards")
    return data


def first_designs(data: dict[str, np.ndarray], n: int | None, source: Path) -> dict[str, np.ndarray]:
    """The designs of sample ids 0 .. n-1 (a training set fixed while the dataset grows); all for None.

    Raises
    ------
    InputError
        If any of those ids is missing from the dataset in ``source``.

    """
    if n is None:
        return data
    ids = data["sample_id"]  # sorted and unique: ids 0 .. k-1 lead exactly when ids[i] == i
    gapless = int(np.sum(ids == np.arange(ids.size)))
    if n > gapless:
        raise InputError(source, "n_designs", n, f"at most {gapless}, the designs of sample ids 0 to {gapless - 1}")
    keep = ids < n
    return {k: (v if k == "omega" else v[keep]) for k, v in data.items()}


def feature_table(data: dict[str, np.ndarray]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Flatten designs x frequencies into (X (n, 13), Y (n, 14), design index (n,))."""
    n_d, n_w = data["draft"].size, data["omega"].size
    x = np.column_stack(
        [
            np.repeat(data["draft"], n_w),
            np.repeat(data["radii"], n_w, axis=0),
            np.repeat(data["mass"], n_w),
            np.repeat(data["cb_z"], n_w),
            np.tile(data["omega"], n_d),
        ]
    )
    return x, data["targets"].reshape(n_d * n_w, -1), np.repeat(np.arange(n_d), n_w)
