"""The Haskind relation against Capytaine's own damping, its deep-water limit and its linearisation.

Assertions here without a measurement beside them are exact identities and closed forms: their
tolerance is floating-point round-off (measured at most 1.7e-16).
"""

from pathlib import Path

import numpy as np
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.physics.haskind import haskind_damping, haskind_damping_tangent, haskind_factor
from fowt_mdao.surrogates.bem_dataset import TARGETS

ROOT = Path(__file__).resolve().parents[2]
RHO, G, DEPTH = 1025.0, 9.80665, 320.0
# worst NRMSE (RMS over frequency / peak) over the four hold-out spars: Capytaine's B against the
# Haskind damping of Capytaine's X on the same mesh (64 sectors); the mesh's own inconsistency
MEASURED_WORST = {"B11": 0.0134, "B15": 0.0124, "B33": 0.0099, "B55": 0.0088}


def test_reproduces_capytaine_damping_on_unseen_spars():
    data = np.load(ROOT / "tests" / "data" / "bem_holdout.npz")
    omega = data["omega"]
    c = haskind_factor(omega, DEPTH, RHO, G)
    worst = dict.fromkeys(MEASURED_WORST, 0.0)
    for t in data["targets"]:
        x = np.column_stack([t[:, TARGETS.index(f"X{d}_re")] + 1j * t[:, TARGETS.index(f"X{d}_im")] for d in (1, 3, 5)])
        b = haskind_damping(c, x)
        for name, (i, j) in zip(MEASURED_WORST, ((0, 0), (0, 2), (1, 1), (2, 2)), strict=True):
            true = t[:, TARGETS.index(name)]
            worst[name] = max(worst[name], np.sqrt(np.mean((b[:, i, j] - true) ** 2)) / np.abs(true).max())
    # held at twice the measured worst
    assert all(worst[k] < 2.0 * MEASURED_WORST[k] for k in worst), worst


def test_deep_water_limit():
    """c = omega^3 / (4 rho g^3) without a bottom, and at 320 m once kh > 20 (omega > 0.78 rad/s)."""
    omega = np.linspace(0.8, 2.5, 30)
    deep = omega**3 / (4.0 * RHO * G**3)
    assert_near_equal(haskind_factor(omega, np.inf, RHO, G), deep, 1e-12)  # identity, round-off
    assert_near_equal(haskind_factor(omega, DEPTH, RHO, G), deep, 1e-12)
    # finite depth at long waves: C_g -> sqrt(g h), k -> omega / sqrt(g h); the next term of the
    # long-wave expansion is O((kh)^2): measured 1.67e-3 at kh = 0.05
    w = 0.05 * np.sqrt(G / DEPTH)
    shallow = (w / np.sqrt(G * DEPTH)) / (8.0 * RHO * G * np.sqrt(G * DEPTH))
    assert_near_equal(haskind_factor(np.array([w]), DEPTH, RHO, G), np.array([shallow]), 2e-3)


def test_positive_semi_definite_and_linearisation():
    rng = np.random.default_rng(4)
    n, m = 40, 3
    omega = np.linspace(0.05, 2.5, n)
    c = haskind_factor(omega, DEPTH, RHO, G)
    x = rng.normal(size=(n, 3)) + 1j * rng.normal(size=(n, 3))
    b = haskind_damping(c, x)
    assert np.all(np.linalg.eigvalsh(b) >= -1e-12 * np.abs(b).max())
    dx = rng.normal(size=(n, 3, m)) + 1j * rng.normal(size=(n, 3, m))
    db = haskind_damping_tangent(c, x, dx)
    h = 1e-6
    for col in range(m):
        fd = (haskind_damping(c, x + h * dx[:, :, col]) - haskind_damping(c, x - h * dx[:, :, col])) / (2 * h)
        # quadratic: central differences are exact up to round-off, measured 1.03e-10
        assert_near_equal(db[..., col], fd, 2.1e-10)
