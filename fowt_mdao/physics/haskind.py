"""Radiation damping of an axisymmetric body from its wave excitation (the Haskind relation).

For a body in water of depth h, the damping follows from the excitation by waves of every heading
beta (Newman 1977, Sec. 6.18)::

    B_ij = k / (8 pi rho g C_g) * Re int_0^2pi X_i(beta) conj(X_j(beta)) dbeta,

with k the wavenumber (omega^2 = g k tanh kh) and C_g = omega / (2k) (1 + 2kh / sinh 2kh) the
group velocity; X per unit wave amplitude. For an axisymmetric body and the surge, heave, pitch
excitation X_1, X_3, X_5 of waves along +x, X_1(beta) = X_1 cos beta, X_3(beta) = X_3 and
X_5(beta) = X_5 cos beta, so with c = k / (8 rho g C_g)::

    B_11 = c |X_1|^2,   B_33 = 2 c |X_3|^2,   B_55 = c |X_5|^2,   B_15 = c Re(X_1 conj X_5),

and B_13 = B_35 = 0. Each diagonal term is non-negative and B_11 B_55 >= B_15^2 (Cauchy-Schwarz):
the damping is positive semi-definite by construction. In deep water c = omega^3 / (4 rho g^3).
DOF order (surge, heave, pitch) as :mod:`fowt_mdao.physics.hydro_coefficients`.
"""

import numpy as np

from fowt_mdao.physics.waves import wavenumbers


def haskind_factor(omega: np.ndarray, depth: float, rho: float, g: float) -> np.ndarray:
    """c(omega) = k / (8 rho g C_g), shape (n,): damping [N s/m] per squared excitation [(N/m)^2].

    Parameters
    ----------
    omega : numpy.ndarray
        Positive frequencies [rad/s], shape (n,).
    depth : float
        Water depth [m] (``inf`` for deep water).
    rho, g : float
        Water density [kg/m^3] and gravity [m/s^2].

    """
    omega = np.asarray(omega, float)
    k = wavenumbers(omega, depth, g)
    kh = k * depth
    shallow = 2.0 * kh / np.sinh(np.minimum(2.0 * kh, 700.0)) if np.isfinite(depth) else np.zeros_like(k)
    group = omega / (2.0 * k) * (1.0 + shallow)
    return k / (8.0 * rho * g * group)


def haskind_damping(factor: np.ndarray, excitation: np.ndarray) -> np.ndarray:
    """Damping B (n, 3, 3) from the excitation (n, 3) complex [N/m, N/m, N m/m] and ``haskind_factor``."""
    x = np.asarray(excitation)
    b = np.zeros((x.shape[0], 3, 3))
    b[:, 0, 0] = factor * np.abs(x[:, 0]) ** 2
    b[:, 1, 1] = 2.0 * factor * np.abs(x[:, 1]) ** 2
    b[:, 2, 2] = factor * np.abs(x[:, 2]) ** 2
    b[:, 0, 2] = b[:, 2, 0] = factor * np.real(x[:, 0] * np.conj(x[:, 2]))
    return b


def haskind_damping_tangent(factor: np.ndarray, excitation: np.ndarray, tangent: np.ndarray) -> np.ndarray:
    """Linearisation of :func:`haskind_damping`: dB (n, 3, 3, m) for excitation changes ``tangent`` (n, 3, m)."""
    x, dx = np.asarray(excitation)[:, :, None], np.asarray(tangent)
    c = np.asarray(factor)[:, None]
    db = np.zeros((dx.shape[0], 3, 3, dx.shape[2]))
    db[:, 0, 0] = 2.0 * c * np.real(np.conj(x[:, 0]) * dx[:, 0])
    db[:, 1, 1] = 4.0 * c * np.real(np.conj(x[:, 1]) * dx[:, 1])
    db[:, 2, 2] = 2.0 * c * np.real(np.conj(x[:, 2]) * dx[:, 2])
    db[:, 0, 2] = db[:, 2, 0] = c * np.real(dx[:, 0] * np.conj(x[:, 2]) + x[:, 0] * np.conj(dx[:, 2]))
    return db
