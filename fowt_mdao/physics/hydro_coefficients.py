"""Potential-flow coefficients on a frequency grid and their interpolation to the response grid."""

from dataclasses import dataclass

import numpy as np

#: (i, j) DOF pairs of the 3-DOF model that the BEM solvers and surrogates provide (Table 6).
RADIATION_PAIRS = ((0, 0), (0, 2), (1, 1), (2, 2))


@dataclass(frozen=True)
class HydroCoefficients:
    """A(omega), B(omega) (n_omega, 3, 3), X(omega) (n_omega, 3) complex per unit wave amplitude.

    Convention: exp(+i omega t), waves travelling towards +x, DOFs (surge, heave, pitch) about
    the origin on the still waterline.
    """

    omega: np.ndarray
    added_mass: np.ndarray
    damping: np.ndarray
    excitation: np.ndarray
    added_mass_inf: np.ndarray

    def interpolate(self, omega_new: np.ndarray, c33_froude_krylov: float) -> "HydroCoefficients":
        """Linear interpolation to ``omega_new`` with the omega -> 0 limits appended.

        Below the lowest BEM frequency A is held constant, B goes linearly to 0 and X to its
        long-wave limit (0, rho g A_wp, 0); above the highest, A and B are held and X -> 0.
        X is interpolated in omega^2 (i.e. in deep-water wavenumber), in which the long-wave
        Froude-Krylov force is linear.
        """
        w = np.concatenate([[0.0], self.omega])
        a = np.concatenate([self.added_mass[:1], self.added_mass])
        b = np.concatenate([np.zeros((1, 3, 3)), self.damping])
        x0 = np.array([[0.0, c33_froude_krylov, 0.0]], dtype=complex)
        x = np.concatenate([x0, self.excitation])

        def interp(values: np.ndarray, right_zero: bool, squared: bool = False) -> np.ndarray:
            x_new, x_old = (omega_new**2, w**2) if squared else (omega_new, w)
            flat = values.reshape(values.shape[0], -1)
            cols = []
            for col in flat.T:
                right = 0.0 if right_zero else col[-1]
                if np.iscomplexobj(col):
                    cols.append(
                        np.interp(x_new, x_old, col.real, right=right)
                        + 1j * np.interp(x_new, x_old, col.imag, right=right)
                    )
                else:
                    cols.append(np.interp(x_new, x_old, col, right=right))
            return np.stack(cols, axis=-1).reshape((omega_new.size,) + values.shape[1:])

        return HydroCoefficients(
            omega=np.asarray(omega_new, float),
            added_mass=interp(a, False),
            damping=interp(b, False),
            excitation=interp(x, True, squared=True),
            added_mass_inf=self.added_mass_inf,
        )


def interpolation_weights(omega_new: np.ndarray, omega: np.ndarray) -> dict[str, np.ndarray]:
    """The linear maps of :meth:`HydroCoefficients.interpolate` from BEM-grid values to ``omega_new``.

    Returns ``added_mass``, ``damping`` and ``excitation`` (n_new, n) with value_new = W @ value
    for each coefficient entry, and ``long_wave`` (n_new,), the weight of the omega -> 0 excitation
    limit (rho g A_wp in heave).
    """
    n = omega.size
    w = np.concatenate([[0.0], omega])
    eye = np.eye(n)
    hold_a = np.concatenate([eye[:1], eye])  # A(0) = A(omega_1)
    zero_b = np.concatenate([np.zeros((1, n)), eye])  # B(0) = 0

    def interp(values: np.ndarray, x_new, x_old, right_zero: bool) -> np.ndarray:
        return np.stack(
            [np.interp(x_new, x_old, col, right=0.0 if right_zero else col[-1]) for col in values.T], axis=-1
        )

    x_weights = interp(np.eye(n + 1), omega_new**2, w**2, True)  # columns: the limit, then X
    return {
        "added_mass": interp(hold_a, omega_new, w, False),
        "damping": interp(zero_b, omega_new, w, False),
        "excitation": x_weights[:, 1:],
        "long_wave": x_weights[:, 0],
    }
