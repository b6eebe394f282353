"""The inputs of the frequency-domain dynamics as perturbation families of (T1) for its partials.

Each input (or input array) changes the impedance Z, a channel's force F or a channel's input PSD
S in a known way (:mod:`~fowt_mdao.physics.response_tangents`). A family holds that change per
unit of the input at every response frequency; inputs given on the BEM grid (or per response
frequency) also hold the sparse map from their entries to the response frequencies.
"""

from dataclasses import dataclass

import numpy as np

from fowt_mdao.physics.aero import aero_damping_matrix, rotor_force_on_platform
from fowt_mdao.physics.hydro_coefficients import RADIATION_PAIRS
from fowt_mdao.physics.waves import jonswap

DOF_TAGS = ("1", "3", "5")


@dataclass(frozen=True)
class Projection:
    """Sparse (n_omega, size) map from an input array's entries to the response frequencies (COO)."""

    rows: np.ndarray
    cols: np.ndarray
    vals: np.ndarray
    size: int

    @classmethod
    def dense(cls, weights: np.ndarray) -> "Projection":
        rows, cols = np.nonzero(weights)
        return cls(rows, cols, weights[rows, cols], weights.shape[1])

    @classmethod
    def identity(cls, n: int) -> "Projection":
        idx = np.arange(n)
        return cls(idx, idx, np.ones(n), n)

    def column_sums(self, density: np.ndarray) -> np.ndarray:
        """sum_j density[j, ...] P[j, k] for each entry k: shape (size,) + density.shape[1:]."""
        terms = density[self.rows] * self.vals.reshape((-1,) + (1,) * (density.ndim - 1))
        out = np.zeros((self.size,) + density.shape[1:])
        np.add.at(out, self.cols, terms)
        return out


@dataclass(frozen=True)
class Family:
    """Change per unit input: dZ (n, 3, 3), per-channel dF (n, 3) and dS (n,); None entries: none."""

    name: str
    dz: np.ndarray | None = None
    forces: tuple | None = None
    psds: tuple | None = None
    projection: Projection | None = None  # None: a scalar input

    def moves_rao(self, channel: int) -> bool:
        """Whether the family changes the RAO of a channel."""
        return self.dz is not None or (self.forces is not None and self.forces[channel] is not None)

    def moves_psd(self, n_channels: int) -> bool:
        """Whether the family changes any response PSD."""
        return any(self.moves_rao(k) for k in range(n_channels)) or (
            self.psds is not None and any(p is not None for p in self.psds)
        )


def _unit(i: int, j: int, symmetric: bool = True) -> np.ndarray:
    e = np.zeros((3, 3))
    e[i, j] = 1.0
    if symmetric:
        e[j, i] = 1.0
    return e


def _per_channel(n_channels: int, index: int | None, value) -> tuple | None:
    if index is None:
        return None
    return tuple(value if k == index else None for k in range(n_channels))


def families(options, inputs, omega: np.ndarray, weights: dict, amplitude: np.ndarray | None) -> list[Family]:
    """Every differentiable input of the dynamics as a family (not the drag strips or the Borgman damping).

    ``options`` are the component's, ``weights`` :func:`~fowt_mdao.physics.hydro_coefficients.
    interpolation_weights` to ``omega`` and ``amplitude`` the complex thrust amplitudes (wind).
    """
    n = omega.size
    w = omega[:, None, None]
    wave = 0 if options["waves"] else None
    wind = (1 if options["waves"] else 0) if options["wind"] else None
    n_ch = int(options["waves"]) + int(options["wind"])
    out = []
    for name, (i, j) in (("m11", (0, 0)), ("m15", (0, 2)), ("m33", (1, 1)), ("m55", (2, 2))):
        out.append(Family(name, dz=-(w**2) * _unit(i, j)))
    heave_limit = np.zeros((n, 3), complex)
    heave_limit[:, 1] = weights["long_wave"]  # the omega -> 0 heave excitation rho g A_wp = C33
    out.append(Family("c33", dz=np.broadcast_to(_unit(1, 1), (n, 3, 3)), forces=_per_channel(n_ch, wave, heave_limit)))
    out.append(Family("c55_total", dz=np.broadcast_to(_unit(2, 2), (n, 3, 3))))
    for i in range(3):
        for j in range(3):
            name = f"k_moor_{DOF_TAGS[i]}{DOF_TAGS[j]}"
            out.append(Family(name, dz=np.broadcast_to(_unit(i, j, symmetric=False), (n, 3, 3))))
    for k, dof in enumerate(("surge", "heave", "pitch")):
        out.append(Family(f"additional_damping_{dof}", dz=1j * w * _unit(k, k)))
    for i, j in RADIATION_PAIRS:
        tag = f"{DOF_TAGS[i]}{DOF_TAGS[j]}"
        e = _unit(i, j)
        out.append(Family(f"A{tag}", dz=-(w**2) * e, projection=Projection.dense(weights["added_mass"])))
        out.append(Family(f"B{tag}", dz=1j * w * e, projection=Projection.dense(weights["damping"])))
    if wave is not None:
        for i in range(3):
            for part, unit in (("re", 1.0), ("im", 1j)):
                force = np.zeros((n, 3), complex)
                force[:, i] = unit
                out.append(
                    Family(
                        f"X{DOF_TAGS[i]}_{part}",
                        forces=_per_channel(n_ch, wave, force),
                        projection=Projection.dense(weights["excitation"]),
                    )
                )
        hs, tp = inputs["hs"].item(), inputs["tp"].item()
        for name, grad in (
            ("hs", _central(lambda h: jonswap(omega, h, tp, options["gamma"]), hs)),
            ("tp", _central(lambda t: jonswap(omega, hs, t, options["gamma"]), tp)),
        ):
            out.append(Family(name, psds=_per_channel(n_ch, wave, grad)))
    if wind is not None:
        incl = np.deg2rad(options["shaft_tilt_deg"]) + inputs["mean_pitch"].item()
        dtdu, hub = inputs["dthrust_du"].item(), options["hub_height"]
        h = 1e-20
        unit = np.array(rotor_force_on_platform(1.0, 0.0, incl + 1j * h, hub, options["overhang"])).imag / h
        b_incl = aero_damping_matrix(dtdu, incl + 1j * h, hub).imag / h
        out.append(Family("dthrust_du", dz=1j * w * aero_damping_matrix(1.0, incl, hub)))
        out.append(
            Family("mean_pitch", dz=1j * w * b_incl, forces=_per_channel(n_ch, wind, np.tile(unit + 0j, (n, 1))))
        )
        d_omega = 2.0 * np.pi / (options["grid"].n_time * options["grid"].dt)
        for part, value in (("re", amplitude.real), ("im", amplitude.imag)):
            # S = |a|^2 / (2 d_omega): dS / d a_part = a_part / d_omega at each frequency
            out.append(
                Family(
                    f"thrust_amp_{part}",
                    psds=_per_channel(n_ch, wind, value / d_omega),
                    projection=Projection.identity(n),
                )
            )
    return out


def _central(fn, x: float, rel: float = 1e-6) -> np.ndarray:
    """Central difference of a smooth spectrum in one scalar (JONSWAP in Hs or Tp, gamma included)."""
    h = rel * abs(x)
    return (fn(x + h) - fn(x - h)) / (2.0 * h)
