"""Eq. (3) solver, Borgman damping and natural frequencies against closed forms.

Assertions here without a measurement beside them are exact identities and closed forms: their
tolerance is floating-point round-off (measured at most 3.7e-16).
"""

import numpy as np
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.physics.frequency_domain import (
    DragStrips,
    Excitation,
    borgman_damping,
    impedance,
    natural_frequencies,
    solve_linearised,
    solve_motions,
)

M = np.array([[2e7, 0, -1e9], [0, 8e6, 0], [-1e9, 0, 1e11]])
C = np.array([[4e4, 0, -2e6], [0, 3.3e5, 0], [-2e6, 0, 1.5e9]])


def test_static_limit_is_f_over_c():
    w = np.array([1e-6])
    f = np.array([[1e5, 2e5, 3e7]], dtype=complex)
    (eta,) = solve_motions(impedance(w, M, np.zeros((1, 3, 3)), np.zeros((1, 3, 3)), C), [f])
    assert_near_equal(eta[0].real, np.linalg.solve(C, f[0].real), 7e-10)  # inertia at 1e-6 rad/s: 3.4e-10


def test_single_dof_resonance_amplitude_is_f_over_b_omega():
    m, k, b, f = np.diag([1.0, 2.0, 3.0]), np.diag([4.0, 8.0, 27.0]), np.diag([0.1, 0.2, 0.3]), 1.0
    wn = np.array([2.0])
    (eta,) = solve_motions(impedance(wn, m, np.zeros((1, 3, 3)), b[None], k), [np.array([[f, 0, 0]], dtype=complex)])
    assert_near_equal(abs(eta[0, 0]), f / (0.1 * 2.0), 1e-12)


def test_borgman_damping_of_a_uniform_column():
    z = np.linspace(-99.5, -0.5, 100)
    strips = DragStrips(z=z, length=np.ones(100), diameter=np.full(100, 8.0), cd=0.6, rho=1025.0)
    sigma = np.full(100, 0.2)
    b = borgman_damping(strips, sigma)
    per_m = 0.5 * 1025 * 0.6 * 8.0 * np.sqrt(8 / np.pi) * 0.2
    assert_near_equal(b[0, 0], per_m * 100, 1e-12)
    assert_near_equal(b[0, 2], per_m * z.sum(), 1e-12)
    assert_near_equal(b[2, 2], per_m * (z**2).sum(), 1e-12)


def test_linearisation_converges_and_damping_grows_with_sea_state():
    w = np.linspace(0.05, 2.0, 400)
    zero = np.zeros((w.size, 3, 3))
    strips = DragStrips(
        z=np.linspace(-100, 0, 50), length=np.full(50, 2.0), diameter=np.full(50, 9.0), cd=0.6, rho=1025.0
    )
    force = np.tile(np.array([1e5, 3e5, -5e6], dtype=complex), (w.size, 1))
    small = solve_linearised(w, M, zero, zero, C, [Excitation(force, np.full(w.size, 0.01))], strips)
    large = solve_linearised(w, M, zero, zero, C, [Excitation(force, np.full(w.size, 0.04))], strips)
    assert small.iterations < 50
    # B_v ~ sigma_u ~ sqrt(PSD) at fixed RAO shape: 4x the PSD gives about 2x the damping or less
    assert 1.0 < large.viscous_damping[0, 0] / small.viscous_damping[0, 0] < 2.0


def test_natural_frequencies_of_uncoupled_system():
    m = np.diag([10.0, 20.0, 30.0])
    c = np.diag([1.0, 80.0, 3000.0])
    w = np.array([0.01, 10.0])
    a = np.zeros((2, 3, 3))
    f = natural_frequencies(m, c, w, a)
    assert_near_equal([f["surge"], f["heave"], f["pitch"]], [np.sqrt(0.1), 2.0, 10.0], 1e-9)


def test_channels_solved_at_once_equal_each_solved_alone():
    """One factorisation for every channel gives each channel's own solve, bit for bit."""
    rng = np.random.default_rng(3)
    z = rng.normal(size=(40, 3, 3)) + 1j * rng.normal(size=(40, 3, 3)) + 5.0 * np.eye(3)
    forces = [rng.normal(size=(40, 3)) + 1j * rng.normal(size=(40, 3)) for _ in range(3)]
    for eta, f in zip(solve_motions(z, forces), forces, strict=True):
        assert np.array_equal(eta, np.linalg.solve(z, f[..., None])[..., 0]) and eta.flags.c_contiguous
    assert solve_motions(z, []) == []
