"""Atomic writers: write to a temporary file in the target folder, then rename.

Interruption tests set ``FOWT_MDAO_KILL_AT`` to a file name: the process then SIGKILLs itself at the
most delicate point of writing that file, its temporary complete but not yet renamed, so that a
test knows exactly where the run was interrupted.
"""

import json
import os
import signal
import tempfile
from collections.abc import Callable
from pathlib import Path

import numpy as np

KILL_AT = "FOWT_MDAO_KILL_AT"


def file_version(path: str | Path) -> tuple[str, int, int]:
    """(absolute path, modification time [ns], size) of a file: a cache key that changes when it is rewritten."""
    st = os.stat(path)
    return str(Path(path).resolve()), st.st_mtime_ns, st.st_size


def atomic_write(path: Path, write: Callable[[Path], None]) -> Path:
    """Call ``write(tmp_path)`` then move the temporary file onto ``path``."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    os.close(fd)
    try:
        write(Path(tmp))
        if os.environ.get(KILL_AT) == path.name:
            os.kill(os.getpid(), signal.SIGKILL)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp creates 0600; give the file the usual permissions
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return path


def remove_stale_temporaries(folder: Path, name: str = "*") -> int:
    """Delete the hidden temporaries that an interrupted :func:`atomic_write` of ``name`` (glob) left in ``folder``."""
    folder = Path(folder)
    stale = list(folder.glob(f".{name}.*.tmp")) if folder.is_dir() else []
    for path in stale:
        path.unlink(missing_ok=True)
    return len(stale)


def write_npz(path: Path, compressed: bool = False, **arrays) -> Path:
    """Atomically write arrays as an ``.npz`` file."""
    save = np.savez_compressed if compressed else np.savez

    def write(p: Path) -> None:
        with p.open("wb") as fh:
            save(fh, **arrays)

    return atomic_write(path, write)


def write_yaml(path: Path, data: dict, header: str = "") -> Path:
    """Atomically write ``data`` as block-style YAML (keys in order) under a ``#`` comment header."""
    import textwrap

    import yaml

    comment = "".join(f"# {line}\n" for part in header.splitlines() for line in textwrap.wrap(part, 96) or [""])
    plain = json.loads(json.dumps(data, default=_jsonable))  # numpy scalars and arrays as Python numbers
    text = comment + yaml.safe_dump(plain, sort_keys=False, default_flow_style=None, width=110)
    return atomic_write(path, lambda p: p.write_text(text, encoding="utf-8"))


def write_json(path: Path, data: dict) -> Path:
    """Atomically write ``data`` as indented JSON."""
    return atomic_write(path, lambda p: p.write_text(json.dumps(data, indent=2, default=_jsonable) + "\n"))


def write_csv(path: Path, columns: dict[str, np.ndarray], fmt: str = "%.6g") -> Path:
    """Atomically write equal-length columns with a header row."""
    names = list(columns)
    table = np.column_stack([np.asarray(columns[n], float) for n in names])
    row = ",".join([fmt] * len(names)) + "\n"
    text = ",".join(names) + "\n" + (row * len(table)) % tuple(table.ravel().tolist())  # as np.savetxt, 1.4x faster
    return atomic_write(path, lambda p: p.write_text(text))


def _jsonable(obj):
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, np.floating | np.integer):
        return obj.item()
    raise TypeError(f"not JSON serialisable: {type(obj).__name__}")
