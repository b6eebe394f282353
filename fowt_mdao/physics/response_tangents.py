"""First-order changes of the frequency-domain response (Eq. 3) and of its Borgman damping (Eqs 4-9).

Convention as :mod:`~fowt_mdao.physics.frequency_domain`: Z = -w^2 (M + A) + i w B + C and x = Z^-1 F
per excitation channel. Differentiating Z x = F, a change dZ, dF moves the response by

    dx = Z^-1 (dF - dZ x)                                                       (T1)

at every frequency on its own. The Borgman damping sees the response only through three velocity
moments per channel (:func:`~fowt_mdao.physics.frequency_domain.velocity_moments`),

    V = sum_w w^2 S dw (|x_1|^2, Re x_1 conj(x_5), |x_5|^2),                    (T2)

with the strip variances V_0 + 2 z V_1 + z^2 V_2; b = sum_s k_s sigma_s (1, z_s, z_s^2) with
k_s = rho c_d D_s L_s sqrt(8 / pi) / 2 gives the entries (b11, b15, b55). The converged damping
b* = G(b*, p) then changes by db* = (I - dG/db)^-1 dG/dp (implicit functions).
"""

import numpy as np

from fowt_mdao.physics.frequency_domain import DragStrips

#: the Borgman damping's independent entries (b11, b15 = b51, b55) as 3x3 unit matrices
VISCOUS_BASIS = np.zeros((3, 3, 3))
VISCOUS_BASIS[0, 0, 0] = 1.0
VISCOUS_BASIS[1, 0, 2] = VISCOUS_BASIS[1, 2, 0] = 1.0
VISCOUS_BASIS[2, 2, 2] = 1.0


def viscous_matrix(b11: float, b15: float, b55: float) -> np.ndarray:
    """The 3x3 Borgman damping from its entries."""
    return np.array([[b11, 0.0, b15], [0.0, 0.0, 0.0], [b15, 0.0, b55]])


def response_tangent(z_inv: np.ndarray, raos: list[np.ndarray], dz, forces) -> list[np.ndarray]:
    """(T1) per channel: dx (n, 3) for dZ (n, 3, 3) or None and per-channel dF (n, 3) or None."""
    out = []
    for k, x in enumerate(raos):
        rhs = np.zeros_like(x) if forces is None or forces[k] is None else np.asarray(forces[k], complex)
        if dz is not None:
            rhs = rhs - np.einsum("nij,nj->ni", dz, x)
        out.append(np.einsum("nij,nj->ni", z_inv, rhs))
    return out


def borgman_entries(strips: DragStrips, moments: np.ndarray) -> np.ndarray:
    """(b11, b15, b55) of the Borgman damping for velocity moments V (complex-step safe in the strips)."""
    var = moments[0] + 2.0 * strips.z * moments[1] + strips.z**2 * moments[2]
    sigma = np.sqrt(np.where(var.real > 0.0, var, 0.0))
    b = 0.5 * strips.rho * strips.cd * strips.diameter * strips.length * np.sqrt(8.0 / np.pi) * sigma
    return np.array([b.sum(), (b * strips.z).sum(), (b * strips.z**2).sum()])


def borgman_moment_jacobian(strips: DragStrips, moments: np.ndarray) -> np.ndarray:
    """d(b11, b15, b55) / d(V_0, V_1, V_2), (3, 3); strips at zero velocity contribute nothing."""
    z = strips.z
    var = moments[0] + 2.0 * z * moments[1] + z**2 * moments[2]
    k = 0.5 * strips.rho * strips.cd * strips.diameter * strips.length * np.sqrt(8.0 / np.pi)
    half = np.where(var > 0.0, k / (2.0 * np.sqrt(np.where(var > 0.0, var, 1.0))), 0.0)
    rows = np.stack([np.ones_like(z), z, z**2])  # b entries
    cols = np.stack([np.ones_like(z), 2.0 * z, z**2])  # dvar / dV
    return (rows * half) @ cols.T
