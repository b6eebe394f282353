"""The CSV tables of a results folder, read and laid out without matplotlib (the run's critical path)."""

from pathlib import Path

import numpy as np

from fowt_mdao.config import InputError


def read_columns(path: Path) -> dict[str, np.ndarray]:
    """Columns of a CSV written by :func:`fowt_mdao.io.files.write_csv`, by header name."""
    if not path.is_file():
        raise InputError(path, "", str(path), "file not found (the results folder is incomplete)")
    with path.open() as fh:
        names = fh.readline().strip().split(",")
    table = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: table[:, k] for k, name in enumerate(names)}


def spectra_columns(omega: np.ndarray, psds: dict[str, np.ndarray], raos: dict[str, np.ndarray]) -> dict:
    """The ``spectra_<case>.csv`` columns: omega, PSDs (``psd_<name>``) and complex RAOs (``rao_<dof>_re/im``)."""
    cols = {"omega_rad_s": omega} | {f"psd_{k}": v for k, v in psds.items()}
    for dof, r in raos.items():
        cols[f"rao_{dof}_re"], cols[f"rao_{dof}_im"] = r.real, r.imag
    return cols
