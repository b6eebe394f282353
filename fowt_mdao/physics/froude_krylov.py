"""Froude-Krylov excitation of an axisymmetric spar: the incident-wave pressure integrated over the hull.

The incident wave of unit amplitude travels along +x in water of depth h; with time dependence
exp(+i omega t) its pressure is ``p = rho g P(z) exp(-i k x)``, P(z) = cosh k(z + h) / cosh kh.
The force and moment about the origin (still waterline, on the axis) are F = -int p n dS and
M = -int p (x × n) dS, n out of the hull into the water. On the side of a hull of radius r(z) the
normal is n dS = (cos t, sin t, -r') r dt dz, and the azimuthal integrals are Bessel functions
(int exp(-i a cos t) dt = 2 pi J0(a), int exp(-i a cos t) cos t dt = -2 pi i J1(a)); the flat keel
of radius R at z = -d adds its own disc. Per unit wave amplitude::

    X1 = 2 pi i rho g int P r J1(kr) dz
    X3 = 2 pi rho g [int P r r' J0(kr) dz + P(-d) R J1(kR) / k]
    X5 = 2 pi i rho g [int P (z + r r') r J1(kr) dz + P(-d) R^2 J2(kR) / k]

As k -> 0, X3 -> rho g A_wp = C33 and X5 -> i k C55 (the long wave's slope times the pitch
restoring). The diffraction part of the excitation, which a BEM adds, is not here. The integrals
are Gauss-Legendre per linear segment of the profile; every step is complex-step safe (the Bessel
functions through their derivative, since scipy's complex-argument routine loses a 1e-30 step).
"""

import numpy as np
from scipy import special
from scipy.special import jv, jvp

from fowt_mdao.physics.spar_geometry import SparProfile

#: Gauss-Legendre points per profile segment: at k = 0.64 rad/m (2.5 rad/s) over a 15 m segment the
#: integrands turn through a few radians, which 16 points integrate to round-off.
N_POINTS = 16
_NODES, _WEIGHTS = np.polynomial.legendre.leggauss(N_POINTS)


def _bessel(n: int, x: np.ndarray) -> np.ndarray:
    """J_n(x); for a complex-step argument x + i h, J_n(x) + i h J_n'(x) (exact to first order in h).

    J_0 and J_1 by SciPy's dedicated routines (about 40 times faster than ``jv`` on these arrays),
    with J_0' = -J_1 and J_1' = J_0 - J_1 / x (x > 0 here: k r with r > 0).
    """
    if n > 1:
        return jv(n, x.real) + 1j * x.imag * jvp(n, x.real) if np.iscomplexobj(x) else jv(n, x)
    re = x.real
    a, b = special.j0(re), special.j1(re)
    if not np.iscomplexobj(x):
        return a if n == 0 else b
    return (a - 1j * x.imag * b) if n == 0 else (b + 1j * x.imag * (a - b / re))


def _depth_profile(k: np.ndarray, z: np.ndarray, depth: float) -> np.ndarray:
    """P(z) = cosh k(z + h) / cosh kh, (n_k, n_z), in a form that does not overflow for large kh."""
    kz = k[:, None] * z[None, :]
    if not np.isfinite(depth):
        return np.exp(kz)
    kh = k[:, None] * depth
    return np.exp(kz) * (1.0 + np.exp(-2.0 * (kz + kh))) / (1.0 + np.exp(-2.0 * kh))


#: the phase of each column of :func:`froude_krylov_excitation` relative to its real amplitude
PHASES = np.array([1j, 1.0, 1j])


def froude_krylov_excitation(
    profile: SparProfile, wavenumbers: np.ndarray, depth: float, rho: float, g: float
) -> np.ndarray:
    """Froude-Krylov surge, heave, pitch excitation (n_k, 3), complex, exp(+i omega t), per unit amplitude.

    ``PHASES * froude_krylov_amplitudes(...)``; see the module's equations.
    """
    return PHASES * froude_krylov_amplitudes(profile, wavenumbers, depth, rho, g)


def froude_krylov_amplitudes(
    profile: SparProfile, wavenumbers: np.ndarray, depth: float, rho: float, g: float
) -> np.ndarray:
    """The real amplitudes (n_k, 3) of the Froude-Krylov excitation: X = :data:`PHASES` * amplitudes.

    Real for a real profile, so a complex step through ``profile`` gives their derivatives.

    Parameters
    ----------
    profile : SparProfile
        Hull from the keel to the waterline (radius linear between stations).
    wavenumbers : numpy.ndarray
        k [rad/m] of each frequency, shape (n_k,), positive (:func:`fowt_mdao.physics.waves.wavenumber`).
    depth : float
        Water depth h [m] (``inf`` for deep water).
    rho, g : float
        Water density [kg/m^3] and gravity [m/s^2].

    Returns
    -------
    numpy.ndarray
        Columns [N/m, N/m, N m/m]: surge force, heave force and pitch moment about the origin.

    """
    k = np.asarray(wavenumbers, float)
    z0, z1, r0, r1 = profile.z[:-1], profile.z[1:], profile.r[:-1], profile.r[1:]
    t = 0.5 * (1.0 + _NODES)
    zq = (z0[:, None] + (z1 - z0)[:, None] * t[None, :]).ravel()  # (segments * N_POINTS,)
    slope = (r1 - r0) / (z1 - z0)  # r' per segment
    rq = (r0[:, None] + (r1 - r0)[:, None] * t[None, :]).ravel()
    dr = np.repeat(slope, N_POINTS)
    wq = (0.5 * (z1 - z0)[:, None] * _WEIGHTS[None, :]).ravel()
    p = _depth_profile(k, zq, depth) * wq  # (n_k, n_q), quadrature weights included
    kr = k[:, None] * rq[None, :]
    j0, j1 = _bessel(0, kr), _bessel(1, kr)
    keel_r, keel_z = profile.r[0], profile.z[0]
    keel_p = _depth_profile(k, np.array([keel_z]), depth)[:, 0]
    k_keel = k * keel_r
    s1 = np.sum(p * rq * j1, axis=1)
    s3 = np.sum(p * rq * dr * j0, axis=1) + keel_p * keel_r * _bessel(1, k_keel) / k
    s5 = np.sum(p * (zq + rq * dr) * rq * j1, axis=1) + keel_p * keel_r**2 * _bessel(2, k_keel) / k
    return 2.0 * np.pi * rho * g * np.column_stack([s1, s3, s5])
