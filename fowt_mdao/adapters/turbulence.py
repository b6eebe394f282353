"""Turbulent inflow with PyConTurb: IEC 61400-1 Kaimal spectrum and exponential coherence over the rotor.

Only the longitudinal component u is generated. The field follows the IEC normal turbulence
model: one standard deviation ``ti * u_mean`` and one Kaimal spectrum (length scale from the hub
height) at every point, the IEC exponential coherence between points, and a power-law mean shear.

Two PyConTurb 2.7 details are handled here rather than left to the caller:

- ``gen_turb`` re-seeds NumPy's *global* random generator; its state is saved and restored.
- With ``1 < nf_chunk < n_f`` the frequency-chunk loop of ``gen_turb`` uses a stale coherence
  matrix at every frequency index that is a multiple of ``nf_chunk``. Only ``nf_chunk = 1``
  (slow: one coherence matrix per call) and ``nf_chunk >= n_f`` (one chunk) are exact; this
  module uses one chunk whenever the coherence array fits in :data:`MAX_COHERENCE_BYTES`.
"""

from dataclasses import dataclass

import numpy as np

from fowt_mdao.adapters import require

MAX_COHERENCE_BYTES = 1 << 30  # one-chunk coherence array (n_f, n_pts, n_pts) float64 above which nf_chunk = 1


@dataclass(frozen=True)
class TurbulenceBox:
    """Longitudinal wind speed on a square grid in the rotor plane, with the inputs that made it.

    Points are ordered y-major: point ``i`` lies at ``(y[i], z[i])``; the hub is :attr:`hub_index`.
    """

    time: np.ndarray  # (n,) [s], starting at 0
    y: np.ndarray  # (n_pts,) lateral position, hub at 0 [m]
    z: np.ndarray  # (n_pts,) height above the still waterline [m]
    u: np.ndarray  # (n, n_pts) longitudinal wind speed including the mean [m/s]
    u_mean: float  # mean wind speed at hub height [m/s]
    ti: float  # hub-height turbulence intensity sigma_u / u_mean [-]
    seed: int
    hub_height: float  # [m]
    rotor_radius: float  # half-width of the grid [m]
    dt: float  # [s]
    shear_exponent: float  # power-law exponent alpha [-]

    @property
    def hub_index(self) -> int:
        """Index of the grid point at the hub."""
        return int(np.argmin(np.hypot(self.y, self.z - self.hub_height)))

    @property
    def u_hub(self) -> np.ndarray:
        """Longitudinal wind speed at the hub, shape (n,) [m/s]."""
        return self.u[:, self.hub_index]


def iec_length_scale(hub_height: float) -> float:
    """IEC 61400-1 longitudinal turbulence scale parameter Lambda_1 [m] (0.7 z_hub, at most 42 m)."""
    return 0.7 * hub_height if hub_height < 60.0 else 42.0


def _kaimal_at_hub(f: np.ndarray, spat_df, z_ref: float, **kwargs) -> np.ndarray:
    """PyConTurb's Kaimal spectrum with every point's length scale taken at hub height ``z_ref``.

    PyConTurb's ``kaimal_spectrum`` evaluates Lambda_1 at each point's own height; IEC 61400-1
    defines it from the hub height, which also keeps the spectrum identical over the grid.
    """
    spectral_models = require("pyconturb.spectral_models", "core")
    at_hub = spat_df.copy()
    at_hub.loc["z"] = z_ref
    return spectral_models.kaimal_spectrum(f, at_hub, **kwargs)


def rotor_turbulence(
    u_mean: float,
    ti: float,
    hub_height: float,
    rotor_radius: float,
    duration: float,
    dt: float,
    seed: int,
    n_grid: int = 7,
    shear_exponent: float = 0.2,
) -> TurbulenceBox:
    """Longitudinal turbulence over a square grid spanning the rotor (PyConTurb ``gen_turb``).

    IEC 61400-1 normal turbulence model for the u component: Kaimal spectrum with length scale
    ``8.1 * Lambda_1(hub_height)``, IEC exponential coherence with ``L_c = 8.1 * Lambda_1``,
    standard deviation ``ti * u_mean`` at every point (PyConTurb's ``constant_sig``; its ``iec_sig``
    would impose the class reference intensity ``I_ref (0.75 U + 5.6) / U`` instead of ``ti``), and
    the mean profile ``u_mean * (z / hub_height) ** shear_exponent`` (``power_profile``).

    The hub point is simulated first, so the first row of the coherence Cholesky factor is a unit
    vector and the hub series has deterministic Fourier magnitudes: its sample standard deviation
    (``ddof=1``) is ``ti * u_mean`` and its sample mean is ``u_mean`` exactly. The other points have
    the same ensemble statistics but scatter from record to record.

    Parameters
    ----------
    u_mean
        Mean wind speed at hub height [m/s].
    ti
        Turbulence intensity at hub height, sigma_u / u_mean [-].
    hub_height
        Hub height above the still waterline [m]; must exceed ``rotor_radius``.
    rotor_radius
        Half-width of the square grid [m]; the grid spans ``[-R, R]`` laterally and vertically.
    duration
        Record length [s]; an integer multiple of ``dt``. The series is periodic with this period.
    dt
        Time step [s].
    seed
        Random seed (0 to 2**32 - 1); the same inputs and seed give the same box.
    n_grid
        Points per side, odd so that the hub is a grid point.
    shear_exponent
        Power-law shear exponent alpha [-].

    Returns
    -------
    TurbulenceBox
        Time vector, grid coordinates and u with shape ``(duration / dt, n_grid ** 2)``.

    """
    _check_inputs(u_mean, ti, hub_height, rotor_radius, duration, dt, n_grid)
    pyconturb = require("pyconturb", "core")
    sig_models = require("pyconturb.sig_models", "core")
    n_t = round(duration / dt)

    offsets = np.linspace(-rotor_radius, rotor_radius, n_grid)
    spat_df = pyconturb.gen_spat_grid(offsets, hub_height + offsets, comps=[0])
    y, z = (spat_df.loc[name].to_numpy(dtype=float) for name in ("y", "z"))
    hub = int(np.argmin(np.hypot(y, z - hub_height)))
    order = np.r_[hub, np.delete(np.arange(y.size), hub)]  # hub first: exact hub statistics

    n_f = n_t // 2 + 1
    one_chunk = n_f * y.size**2 * 8 <= MAX_COHERENCE_BYTES
    rng_state = np.random.get_state()  # noqa: NPY002 - gen_turb calls np.random.seed; undo that
    try:
        turb_df = pyconturb.gen_turb(
            spat_df.iloc[:, order],
            T=duration,
            nt=n_t,
            seed=seed,
            coh_model="iec",
            wsp_func=require("pyconturb.wind_profiles", "core").power_profile,
            sig_func=sig_models.constant_sig,
            spec_func=_kaimal_at_hub,
            nf_chunk=n_f if one_chunk else 1,
            u_ref=u_mean,
            z_ref=hub_height,
            alpha=shear_exponent,
            l_c=8.1 * iec_length_scale(hub_height),
            sig_vals=[ti * u_mean],
            comps=[0],
        )
    finally:
        np.random.set_state(rng_state)  # noqa: NPY002

    u = np.empty((n_t, y.size))
    u[:, order] = turb_df.to_numpy(dtype=float)
    return TurbulenceBox(
        time=np.arange(n_t) * dt,
        y=y,
        z=z,
        u=u,
        u_mean=float(u_mean),
        ti=float(ti),
        seed=int(seed),
        hub_height=float(hub_height),
        rotor_radius=float(rotor_radius),
        dt=float(dt),
        shear_exponent=float(shear_exponent),
    )


def rotor_disk_mask(box: TurbulenceBox, rotor_radius: float, hub_radius: float = 0.0) -> np.ndarray:
    """Grid points with ``hub_radius <= r <= rotor_radius`` from the hub (boundary included), shape (n_pts,)."""
    r = np.hypot(box.y, box.z - box.hub_height)
    tol = 1e-9 * rotor_radius
    return (r >= hub_radius - tol) & (r <= rotor_radius + tol)


def rotor_effective_wind(box: TurbulenceBox, rotor_radius: float, hub_radius: float = 0.0) -> np.ndarray:
    """Rotor-effective longitudinal wind speed: the disk average of u, shape (n,) [m/s].

    Equal weights over the grid points in the annulus ``hub_radius <= r <= rotor_radius`` (points
    on the circle included, points outside excluded). Every point of the uniform square grid stands
    for the same cell area, so this is the area-weighted disk average by the midpoint rule; it is
    not weighted by aerodynamic load (which grows towards the blade tips).

    Parameters
    ----------
    box
        Turbulence box from :func:`rotor_turbulence`.
    rotor_radius
        Outer radius of the disk [m].
    hub_radius
        Inner radius excluded from the average [m].

    Returns
    -------
    numpy.ndarray
        Rotor-effective wind speed at ``box.time`` [m/s].

    """
    if not 0.0 <= hub_radius < rotor_radius:
        raise ValueError(f"need 0 <= hub_radius < rotor_radius, got {hub_radius} and {rotor_radius}")
    inside = rotor_disk_mask(box, rotor_radius, hub_radius)
    if not inside.any():
        raise ValueError(f"no grid point lies between r = {hub_radius} m and {rotor_radius} m")
    return box.u[:, inside].mean(axis=1)


def _check_inputs(
    u_mean: float, ti: float, hub_height: float, rotor_radius: float, duration: float, dt: float, n_grid: int
) -> None:
    if u_mean <= 0.0 or ti <= 0.0 or dt <= 0.0 or duration <= 0.0:
        raise ValueError(f"u_mean, ti, dt and duration must be positive, got {u_mean}, {ti}, {dt}, {duration}")
    if not 0.0 < rotor_radius < hub_height:
        raise ValueError(f"need 0 < rotor_radius < hub_height, got {rotor_radius} and {hub_height}")
    if n_grid < 3 or n_grid % 2 == 0:
        raise ValueError(f"n_grid must be odd and at least 3 so that the hub is a grid point, got {n_grid}")
    n_t = round(duration / dt)
    if n_t < 2 or abs(n_t * dt - duration) > 1e-9 * duration:
        raise ValueError(f"duration ({duration} s) must be an integer multiple (>= 2) of dt ({dt} s)")
