"""The axisymmetric lid against the interior problem's irregular frequencies, on the dataset's worst design.

Sample 202 (draft 85 m, a 9 m waterline radius) has, in the committed shards, a negative heave
damping at 2.5 rad/s, next to an irregular frequency (``test_haskind_consistency.py``). Solved
again at the dataset's three top frequencies with the dataset's own mesh (one Capytaine solve each,
about a second), measured: without a lid the shard's values to 4e-15 of each coefficient's peak;
with the lid B33 = 142.7, 100.4 and 67.4 kN s/m at 1.5, 2.0 and 2.5 rad/s against the shard's 138.8,
101.2 and -28.5, and 67.0 kN s/m at 2.5 rad/s on a finer mesh (1.6 m panels) with the lid.
"""

from pathlib import Path

import numpy as np
import pytest

from fowt_mdao.adapters.capytaine_bem import LID_DEPTH_PANELS, lid_mesh, mesh_spec, panel_size_for, solve_bem
from fowt_mdao.config import load_bem_dataset_config
from fowt_mdao.physics.spar_geometry import make_profile
from fowt_mdao.surrogates.bem_dataset import TARGETS, load_dataset, target_columns

ROOT = Path(__file__).resolve().parents[2]
CFG = load_bem_dataset_config(ROOT / "datasets" / "bem_dataset.yaml")
PANEL = panel_size_for(2.5, CFG.water_depth_m, CFG.gravity_m_s2, CFG.max_panel_size_m)


@pytest.fixture(scope="module")
def sample_202():
    data = load_dataset(ROOT / "datasets" / "bem")
    k = int(np.flatnonzero(data["sample_id"] == 202)[0])
    top = data["omega"] > 1.24
    return make_profile(data["radii"][k], float(data["draft"][k])), data["omega"][top], data["targets"][k]


def _solve(profile, omega, lid: bool, panel: float = PANEL) -> np.ndarray:
    env = (CFG.water_depth_m, CFG.rho_water_kg_m3, CFG.gravity_m_s2)
    return target_columns(solve_bem(profile, omega, *env, panel, CFG.n_azimuth, lid=lid))


def test_the_lid_is_a_whole_disk_just_below_the_waterline(sample_202):
    profile, _, _ = sample_202
    spec = mesh_spec(profile, PANEL, CFG.n_azimuth)
    lid = lid_mesh(spec, PANEL)
    z = -LID_DEPTH_PANELS * PANEL
    radius = np.interp(z, profile.z, profile.r)
    assert np.allclose(lid.vertices[:, 2], z, rtol=0, atol=1e-12)
    assert np.hypot(lid.vertices[:, 0], lid.vertices[:, 1]).max() == pytest.approx(radius, rel=1e-12)
    # a regular 64-gon's area: pi r^2 sin(2 pi / 64) / (2 pi / 64), 0.16 % below the circle's
    n = spec.n_azimuth
    assert lid.faces_areas.sum() == pytest.approx(np.pi * radius**2 * np.sin(2 * np.pi / n) / (2 * np.pi / n), rel=1e-9)
    assert np.allclose(np.abs(lid.faces_normals[:, 2]), 1.0)


def test_the_lid_restores_the_heave_damping_at_the_irregular_frequency(sample_202):
    profile, omega, shard = sample_202
    b33 = TARGETS.index("B33")
    plain = _solve(profile, omega, lid=False)
    peak = np.abs(shard).max(axis=0)
    assert np.max(np.abs(plain - shard[-omega.size :]) / peak) < 1e-12  # measured 4e-15
    lidded = _solve(profile, omega, lid=True)[:, b33]
    finer = _solve(profile, omega[-1:], lid=True, panel=1.6)[0, b33]
    assert plain[-1, b33] < 0 < lidded[-1]
    # mesh convergence at 2.5 rad/s with the lid: measured 0.6 %, held at 1 %; without it the
    # shard's value is 57 % of B33's peak away
    assert abs(lidded[-1] / finer - 1.0) < 0.01
    assert abs(shard[-1, b33] - finer) > 0.5 * peak[b33]
