"""Shipped files are read once per process and version: the aero table and the networks, read-only when shared."""

import shutil
from pathlib import Path

import numpy as np
import pytest

from fowt_mdao.io.aero_table_file import read_aero_table
from fowt_mdao.surrogates.mlp import load_network

DATA = Path(__file__).resolve().parents[1] / "fowt_mdao" / "data"


def test_aero_table_is_read_once_per_file_version(tmp_path):
    path = tmp_path / "table.npz"
    shutil.copy(DATA / "aero_nrel5mw.npz", path)
    first = read_aero_table(path)
    assert read_aero_table(path) is first
    with pytest.raises(ValueError, match="read-only"):
        first.thrust_fft[0] = 0.0
    shutil.copy(DATA / "aero_nrel5mw.npz", path)  # rewritten: a new version, read again
    path.touch()
    again = read_aero_table(path)
    assert again is not first and np.array_equal(again.thrust_fft, first.thrust_fft)


def test_network_weights_are_shared_and_metadata_copied():
    a = load_network(DATA / "mooring_surrogate.npz")
    b = load_network(DATA / "mooring_surrogate.npz")
    assert a[0] is b[0]  # one network per file
    assert a[3] == b[3] and a[3] is not b[3]  # each caller its own metadata
    with pytest.raises(ValueError, match="read-only"):
        a[0].weights[0][0, 0] = 1.0
