"""On-disk cache of BEM results keyed by a hash of geometry, frequencies, fluid and mesh settings."""

import hashlib
import json
import os
import tempfile
from collections.abc import Callable
from pathlib import Path

import numpy as np

from fowt_mdao.physics.hydro_coefficients import HydroCoefficients

CACHE_VERSION = 1


def default_cache_dir() -> Path:
    """``$FOWT_MDAO_CACHE`` or ``~/.cache/fowt_mdao``, subfolder ``bem``."""
    root = os.environ.get("FOWT_MDAO_CACHE") or Path.home() / ".cache" / "fowt_mdao"
    return Path(root) / "bem"


def cache_key(**parts) -> str:
    """SHA-256 of the JSON of ``parts`` (arrays rounded to 1e-9 relative via repr of floats)."""

    def norm(v):
        if isinstance(v, np.ndarray | list | tuple):
            return [norm(x) for x in np.asarray(v, float).ravel()]
        if isinstance(v, float | np.floating):
            return float(f"{float(v):.12g}")
        return v

    text = json.dumps({k: norm(v) for k, v in sorted(parts.items())} | {"v": CACHE_VERSION})
    return hashlib.sha256(text.encode()).hexdigest()[:32]


def cached(
    key: str, compute: Callable[[], HydroCoefficients], cache_dir: Path | None
) -> tuple[HydroCoefficients, bool]:
    """Return ``(coefficients, hit)``; a miss computes and writes the file atomically."""
    folder = Path(cache_dir) if cache_dir else default_cache_dir()
    path = folder / f"{key}.npz"
    if path.exists():
        with np.load(path) as f:
            return HydroCoefficients(**{k: f[k] for k in f.files}), True
    coeffs = compute()
    folder.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=folder, suffix=".tmp.npz")
    os.close(fd)
    np.savez(
        tmp,
        omega=coeffs.omega,
        added_mass=coeffs.added_mass,
        damping=coeffs.damping,
        excitation=coeffs.excitation,
        added_mass_inf=coeffs.added_mass_inf,
    )
    os.replace(tmp, path)
    return coeffs, False
