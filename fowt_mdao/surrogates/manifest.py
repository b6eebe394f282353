"""A dataset folder's manifest: what its shards were generated with, checked before a run adds to them.

Shards are skipped on a re-run when they exist, so a run with another configuration into the same
folder would take the old shards as its own. ``manifest.json`` holds the generating configuration;
a run whose configuration differs is refused with one :class:`InputError` naming the first
differing key, before anything is solved.
"""

import json
from pathlib import Path

from fowt_mdao.config.errors import InputError
from fowt_mdao.io.files import write_json

MANIFEST = "manifest.json"


def check_manifest(out: Path, manifest: dict) -> None:
    """Raise :class:`InputError` if the shards in ``out`` were generated with another ``manifest``.

    A folder without a manifest (none written yet) passes.
    """
    path = Path(out) / MANIFEST
    if not path.exists():
        return
    have = json.loads(path.read_text())
    for key in sorted(set(have) | set(manifest)):
        if have.get(key) != manifest.get(key):
            raise InputError(
                path, key, have.get(key), f"the shards here were generated with this, the configuration asks for "
                f"{manifest.get(key)!r}; use the shards' configuration or another folder",
            )  # fmt: skip


def claim_folder(out: Path, manifest: dict) -> None:
    """:func:`check_manifest`, then write the manifest if the folder has none (MPI ranks write the same, atomically)."""
    check_manifest(out, manifest)
    if not (Path(out) / MANIFEST).exists():
        write_json(Path(out) / MANIFEST, manifest)
