"""Frequency grid of the FFT and the inverse-FFT synthesis of time series (Eqs 11-12)."""

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class FftGrid:
    """Frequencies omega_k = k * d_omega for k in [k_lo, k_hi) of an N-point record."""

    n_time: int
    dt: float
    k_lo: int
    k_hi: int

    @property
    def d_omega(self) -> float:
        """Frequency spacing [rad/s]."""
        return 2.0 * np.pi / (self.n_time * self.dt)

    @property
    def omega(self) -> np.ndarray:
        """Band frequencies [rad/s]."""
        return np.arange(self.k_lo, self.k_hi) * self.d_omega

    @property
    def time(self) -> np.ndarray:
        """Sample times [s]."""
        return np.arange(self.n_time) * self.dt


def fft_grid(duration: float, dt: float, omega_min: float | None, omega_max: float) -> FftGrid:
    """Band of the FFT grid of a record of ``duration`` at ``dt`` between omega_min and omega_max.

    ``omega_min`` None starts the band at the record's fundamental 2 pi / duration (k = 1).
    """
    n = int(round(duration / dt))
    n += n % 2
    d_omega = 2.0 * np.pi / (n * dt)
    k_lo = 1 if omega_min is None else max(1, int(np.ceil(omega_min / d_omega)))
    k_hi = min(n // 2, int(np.floor(omega_max / d_omega)) + 1)
    return FftGrid(n_time=n, dt=dt, k_lo=k_lo, k_hi=k_hi)


def random_phases(n: int, seed: int) -> np.ndarray:
    """Uniform random phases on [0, 2 pi) from a seeded generator."""
    return np.random.default_rng(seed).uniform(0.0, 2.0 * np.pi, n)


def complex_amplitudes(psd: np.ndarray, d_omega: float, phases: np.ndarray) -> np.ndarray:
    """Complex amplitudes sqrt(2 S d_omega) exp(i phi) (Eq. 11)."""
    return np.sqrt(2.0 * psd * d_omega) * np.exp(1j * phases)


def synthesize(grid: FftGrid, amplitudes: np.ndarray) -> np.ndarray:
    """Time series x(t_n) = Re sum_k a_k exp(i omega_k t_n) by inverse real FFT (Eq. 12).

    ``amplitudes`` has shape (n_band,) or (n_band, m); the result has shape (n_time,) or (n_time, m).
    """
    amplitudes = np.asarray(amplitudes)
    spec = np.zeros((grid.n_time // 2 + 1,) + amplitudes.shape[1:], dtype=complex)
    spec[grid.k_lo : grid.k_hi] = amplitudes
    return np.fft.irfft(spec, n=grid.n_time, axis=0) * (grid.n_time / 2.0)
