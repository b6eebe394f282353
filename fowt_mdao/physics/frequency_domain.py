"""Frequency-domain equation of motion (Eq. 3) with Borgman-linearised viscous drag (Eqs 4-9).

Time dependence exp(+i omega t): Z(omega) = -omega^2 (M + A) + i omega B + C, eta = Z^-1 F.
"""

from dataclasses import dataclass

import numpy as np
import scipy.linalg

from fowt_mdao.physics.physics_errors import LinearisationError, UnstableDesignError


@dataclass(frozen=True)
class Excitation:
    """A stochastic load channel: complex force per unit input amplitude and the input's PSD."""

    force: np.ndarray  # (n_omega, 3) complex [N, N, N m] per unit amplitude
    psd: np.ndarray  # (n_omega,) one-sided PSD of the input amplitude


@dataclass(frozen=True)
class DragStrips:
    """Strip-theory drag: slice heights [m], lengths [m], diameters [m], drag coefficient, rho."""

    z: np.ndarray
    length: np.ndarray
    diameter: np.ndarray
    cd: float
    rho: float


@dataclass(frozen=True)
class MotionSolution:
    """Converged frequency-domain response."""

    raos: list[np.ndarray]  # per excitation channel, (n_omega, 3) complex
    psd: np.ndarray  # (n_omega, 3) total motion PSD
    viscous_damping: np.ndarray  # (3, 3) converged Borgman damping
    iterations: int


def impedance(omega: np.ndarray, m: np.ndarray, a: np.ndarray, b: np.ndarray, c: np.ndarray) -> np.ndarray:
    """Z(omega) for all frequencies: (n_omega, 3, 3) complex; ``a`` and ``b`` are (n_omega, 3, 3)."""
    w = omega[:, None, None]
    return -(w**2) * (m[None] + a) + 1j * w * b + c[None]


def solve_motions(z: np.ndarray, forces: list[np.ndarray]) -> list[np.ndarray]:
    """Complex response amplitudes eta (n_omega, 3) = Z^-1 F of each load channel F (n_omega, 3), solved at once."""
    if not forces:
        return []
    eta = np.linalg.solve(z, np.stack(forces, axis=-1))
    return [eta[..., k].copy() for k in range(len(forces))]


def borgman_damping(strips: DragStrips, velocity_std: np.ndarray) -> np.ndarray:
    """Linearised drag damping matrix from the std of the relative normal velocity per strip (Eq. 4, 9)."""
    b = 0.5 * strips.rho * strips.cd * strips.diameter * strips.length * np.sqrt(8.0 / np.pi) * velocity_std
    zz = strips.z
    return np.array(
        [
            [b.sum(), 0.0, (b * zz).sum()],
            [0.0, 0.0, 0.0],
            [(b * zz).sum(), 0.0, (b * zz**2).sum()],
        ]
    )


def strip_velocity_std(strips: DragStrips, omega: np.ndarray, raos: list[np.ndarray], psds: list) -> np.ndarray:
    """Std of the horizontal structural velocity at each strip (Eqs 5-8), wave kinematics ignored.

    The velocity at height z is i omega (x_1 + z x_5), so its variance is V_0 + 2 z V_1 + z^2 V_2
    with the three velocity moments of :func:`velocity_moments`, rather than one sum per strip.
    """
    v = velocity_moments(omega, raos, psds)
    var = v[0] + 2.0 * strips.z * v[1] + strips.z**2 * v[2]
    return np.sqrt(np.maximum(var, 0.0))  # round-off may leave -0 at a velocity node


def velocity_moments(omega: np.ndarray, raos: list[np.ndarray], psds: list[np.ndarray]) -> np.ndarray:
    """(T2) summed over the channels: (V_0, V_1, V_2)."""
    return moment_density(omega, raos, psds, None, None).sum(axis=0)


def moment_density(omega, raos, psds, draos, dpsds) -> np.ndarray:
    """Per-frequency terms (n, 3) of (T2), or of its change for dx (``draos``) and dS (``dpsds``).

    With ``draos`` and ``dpsds`` None the terms of V itself; otherwise those of dV, either part
    None (or a channel's entry None) meaning no change.
    """
    scale = omega**2 * np.gradient(omega)
    out = np.zeros((omega.size, 3))
    changes = draos is not None or dpsds is not None
    for k, (x, s) in enumerate(zip(raos, psds, strict=True)):
        x1, x5 = x[:, 0], x[:, 2]
        base = np.column_stack([np.abs(x1) ** 2, (x1 * x5.conj()).real, np.abs(x5) ** 2])
        if not changes:
            out += (scale * s)[:, None] * base
            continue
        if draos is not None and draos[k] is not None:
            d1, d5 = draos[k][:, 0], draos[k][:, 2]
            dbase = np.column_stack(
                [2.0 * (x1.conj() * d1).real, (d1 * x5.conj() + x1 * d5.conj()).real, 2.0 * (x5.conj() * d5).real]
            )
            out += (scale * s)[:, None] * dbase
        if dpsds is not None and dpsds[k] is not None:
            out += (scale * dpsds[k])[:, None] * base
    return out


def solve_linearised(
    omega: np.ndarray,
    m: np.ndarray,
    a: np.ndarray,
    b: np.ndarray,
    c: np.ndarray,
    excitations: list[Excitation],
    strips: DragStrips,
    rtol: float = 1e-4,
    max_iter: int = 50,
    drag_channels: tuple[int, ...] | None = None,
) -> MotionSolution:
    """Iterate motion response and Borgman viscous damping to a relative tolerance ``rtol``.

    ``drag_channels`` picks the excitations whose response sets the velocity std of Eq. (5) (default
    all: the wind-driven motion too, a deliberate deviation from the paper's wave-only Eq. 6).

    Raises
    ------
    LinearisationError
        If the viscous damping does not converge within ``max_iter`` iterations.

    """
    b_visc = np.zeros((3, 3))
    for it in range(1, max_iter + 1):  # noqa: B007 - the count is returned
        zmat = impedance(omega, m, a, b + b_visc[None], c)
        raos = solve_motions(zmat, [ex.force for ex in excitations])
        picked = range(len(excitations)) if drag_channels is None else drag_channels
        sigma = strip_velocity_std(strips, omega, [raos[k] for k in picked], [excitations[k].psd for k in picked])
        b_new = borgman_damping(strips, sigma)
        scale = max(np.abs(b_new).max(), 1e-30)
        change = np.abs(b_new - b_visc).max() / scale
        b_visc = b_new
        if change < rtol:
            break
    else:
        raise LinearisationError(f"viscous drag linearisation not converged after {max_iter} iterations")
    zmat = impedance(omega, m, a, b + b_visc[None], c)
    raos = solve_motions(zmat, [ex.force for ex in excitations])
    psd = sum(np.abs(r) ** 2 * ex.psd[:, None] for r, ex in zip(raos, excitations))
    return MotionSolution(raos=raos, psd=psd, viscous_damping=b_visc, iterations=it)


def natural_frequencies(
    m: np.ndarray, c: np.ndarray, omega: np.ndarray, a: np.ndarray, n_iter: int = 30
) -> dict[str, float]:
    """Undamped natural frequencies [rad/s] of surge, heave and pitch with A(omega_n) iterated.

    Modes are labelled by their eigenvectors: the one with the largest heave kinetic-energy
    share is heave; of the other two the lower is surge, the higher pitch.
    """
    if not (c[1, 1] > 0 and c[2, 2] > 0):
        raise UnstableDesignError("heave and pitch restoring must be positive for natural frequencies")

    def a_at(w: float) -> np.ndarray:
        return np.array([[np.interp(w, omega, a[:, i, j]) for j in range(3)] for i in range(3)])

    def modes(mm: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        lam, vec = scipy.linalg.eig(c, mm)
        lam, vec = np.real(lam), np.real(vec)
        order = np.argsort(lam)
        return lam[order], vec[:, order]

    def labels(mm: np.ndarray, vec: np.ndarray) -> dict[str, int]:
        ke = (vec**2) * np.diag(mm)[:, None]
        heave = int(np.argmax(ke[1] / ke.sum(axis=0)))
        others = [k for k in range(3) if k != heave]
        return {"surge": others[0], "heave": heave, "pitch": others[1]}

    lam, vec = modes(m + a_at(omega[0]))
    names = labels(m + a_at(omega[0]), vec)
    result = {}
    for name, k in names.items():
        w = np.sqrt(max(lam[k], 0.0))
        for _ in range(n_iter):
            mm = m + a_at(w)
            lam_k, vec_k = modes(mm)
            w_new = np.sqrt(max(lam_k[labels(mm, vec_k)[name]], 0.0))
            if abs(w_new - w) < 1e-10:
                break
            w = w_new
        result[name] = float(w)
    return result


def spectral_std(omega: np.ndarray, psd: np.ndarray) -> np.ndarray:
    """Standard deviation from a one-sided PSD on a (possibly non-uniform) grid."""
    return np.sqrt(np.trapezoid(psd, omega, axis=0))
