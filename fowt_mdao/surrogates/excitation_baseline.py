"""A physics baseline under the BEM surrogate's excitation: the network learns only what it leaves.

With ``excitation_baseline: froude_krylov`` the targets X1, X3, X5 are trained as the BEM excitation
less the Froude-Krylov excitation of the same hull (:mod:`fowt_mdao.physics.froude_krylov`), and
the predictor adds it back. Froude-Krylov carries most of the heave excitation (the remainder peaks
at 6-15 % of max |X3| on the dataset's spars) and about half of surge and pitch (the diffraction
half of C_m = 2). The radiation damping, Haskind's 2 c |X3|^2 for heave, then rests on a residual
several times smaller than the excitation itself.
"""

from functools import lru_cache

import numpy as np

from fowt_mdao.physics.froude_krylov import froude_krylov_amplitudes
from fowt_mdao.physics.spar_geometry import COMPLEX_STEP, SparProfile, complex_step_profiles, make_profile
from fowt_mdao.physics.waves import wavenumbers

#: the baselines a training configuration may name
BASELINES = ("none", "froude_krylov")

#: target columns (of the 14) that the Froude-Krylov amplitudes enter: Im X1, Re X3, Im X5
COLUMNS = (9, 10, 13)


@lru_cache(maxsize=8)
def _wavenumbers_of(omega_bytes: bytes, depth: float, g: float) -> np.ndarray:
    """Wavenumbers of a frequency vector (one dispersion root each), kept per grid."""
    k = wavenumbers(np.frombuffer(omega_bytes, float), depth, g)
    k.setflags(write=False)
    return k


def _amplitudes(profile: SparProfile, omega: np.ndarray, env: dict) -> np.ndarray:
    key = np.ascontiguousarray(omega, float).tobytes()
    k = _wavenumbers_of(key, float(env["water_depth_m"]), float(env["g"]))
    return froude_krylov_amplitudes(profile, k, env["water_depth_m"], env["rho"], env["g"])


def baseline_columns(features: np.ndarray, n_radii: int, env: dict) -> np.ndarray:
    """The baseline's share (n, 14) of each target row for feature rows (draft, radii, ..., omega).

    Zero but in :data:`COLUMNS`; computed once per distinct design among the rows.
    """
    out = np.zeros((features.shape[0], 14))
    designs, index = np.unique(features[:, : 1 + n_radii], axis=0, return_inverse=True)
    for d, design in enumerate(designs):
        rows = np.flatnonzero(index == d)
        profile = make_profile(design[1:], design[0])
        out[np.ix_(rows, COLUMNS)] = _amplitudes(profile, features[rows, -1], env)
    return out


def baseline_jacobian(draft: float, radii: np.ndarray, omega: np.ndarray, env: dict) -> np.ndarray:
    """d(baseline columns) / d(draft, radii), (n_omega, 14, 1 + n_radii), by complex step."""
    jac = np.zeros((omega.size, 14, 1 + radii.size))
    for col, profile in enumerate(complex_step_profiles(draft, radii)):
        jac[:, COLUMNS, col] = _amplitudes(profile, omega, env).imag / COMPLEX_STEP
    return jac
