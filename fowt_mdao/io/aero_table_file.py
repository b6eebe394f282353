"""Read and write the aero table (one .npz; provenance as JSON text inside)."""

import functools
import json
from pathlib import Path

import numpy as np

from fowt_mdao.io.files import atomic_write, file_version
from fowt_mdao.physics.aero import AeroTable

FORMAT_VERSION = 1
_ARRAYS = (
    "wind_speed",
    "turbulence_intensity",
    "inclination_deg",
    "rotor_speed_rpm",
    "pitch_deg",
    "thrust",
    "hub_moment",
    "power",
    "dthrust_du",
    "thrust_fft",
)


def write_aero_table(path: Path, table: AeroTable) -> Path:
    """Atomically write ``table``; the fluctuation amplitudes are stored as complex64."""
    arrays = {k: getattr(table, k) for k in _ARRAYS}
    arrays["thrust_fft"] = arrays["thrust_fft"].astype(np.complex64)

    def write(p: Path) -> None:
        with p.open("wb") as fh:
            np.savez_compressed(
                fh, duration=table.duration, provenance=table.provenance, format_version=FORMAT_VERSION, **arrays
            )

    return atomic_write(Path(path), write)


def read_aero_table(path: Path) -> AeroTable:
    """Load a table written by :func:`write_aero_table` (once per file version in a process)."""
    return _read_aero_table(*file_version(path))


@functools.lru_cache(maxsize=4)
def _read_aero_table(path: str, _mtime_ns: int, _size: int) -> AeroTable:
    with np.load(Path(path)) as f:
        if int(f["format_version"]) != FORMAT_VERSION:
            raise ValueError(f"{path}: aero table format {int(f['format_version'])}, expected {FORMAT_VERSION}")
        data = {k: f[k] for k in _ARRAYS}
        data["thrust_fft"] = data["thrust_fft"].astype(complex)
        for array in data.values():
            array.setflags(write=False)  # one table per file, shared by every reader
        return AeroTable(duration=float(f["duration"]), provenance=str(f["provenance"]), **data)


def provenance(table: AeroTable) -> dict:
    """The provenance record of a table."""
    return json.loads(table.provenance)
