"""A record's one-sided periodogram and the gradient of a linear functional of it in the samples.

The periodogram is that of ``scipy.signal.periodogram(x, fs, detrend="constant")`` (boxcar
window, one-sided density), computed here with numpy's real FFT so that a run need not import
``scipy.signal`` (0.7 s)::

    X_k = sum_n (x_n - mean x) exp(-2 pi i k n / N),    G_k = s_k |X_k|^2,
    s_k = 2 / (fs N),  and 1 / (fs N) at k = 0 and at the Nyquist bin of an even N,

at f_k = k fs / N [Hz]. For a functional ``L = sum_k c_k G_k`` with fixed weights c_k::

    dL/dx_n = 2 Re sum_k c_k s_k X_k exp(+2 pi i k n / N),

one inverse real FFT. The mean's removal changes X_0 alone, which is zero, so it drops out.
Spectral moments ``m_i = int (2 pi f)^i G df`` by the trapezoidal rule are such functionals,
with ``c_k = w_k (2 pi f_k)^i`` (:func:`trapezoid_moment_weights`).
"""

import numpy as np


def trapezoid_moment_weights(freq_hz: np.ndarray, order: float) -> np.ndarray:
    """Weights c_k with ``sum c_k G_k = trapz((2 pi f)^order G, f)`` on the given frequencies."""
    f = np.asarray(freq_hz, float)
    w = np.zeros(f.size)
    step = np.diff(f)
    w[:-1] += 0.5 * step
    w[1:] += 0.5 * step
    return w * (2.0 * np.pi * f) ** order


def _density_scale(n: int, dt: float, size: int) -> np.ndarray:
    """The one-sided density scale s_k on the ``size`` bins of an N-sample record."""
    scale = np.full(size, 2.0 * dt / n)
    scale[0] = dt / n
    if n % 2 == 0:
        scale[-1] = dt / n
    return scale


def periodogram(series: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """One-sided periodogram G_k of a record, its mean removed.

    Parameters
    ----------
    series : numpy.ndarray
        Record x, shape (N,).
    dt : float
        Sample interval [s].

    Returns
    -------
    tuple of numpy.ndarray
        Frequencies f_k [Hz] and G_k [unit^2/Hz], each of shape (N // 2 + 1,).

    """
    x = np.asarray(series, float)
    n = x.size
    spectrum = np.fft.rfft(x - x.mean())
    power = spectrum.real**2 + spectrum.imag**2
    return np.fft.rfftfreq(n, dt), _density_scale(n, dt, spectrum.size) * power


def periodogram_gradient(series: np.ndarray, dt: float, weights: np.ndarray) -> np.ndarray:
    """Gradient of ``sum_k weights_k G_k`` in the samples of ``series``.

    Parameters
    ----------
    series : numpy.ndarray
        Record x, shape (N,).
    dt : float
        Sample interval [s].
    weights : numpy.ndarray
        Weights c_k on the periodogram bins, shape (N // 2 + 1,) [per unit of G].

    Returns
    -------
    numpy.ndarray
        dL/dx_n, shape (N,).

    """
    x = np.asarray(series, float)
    n = x.size
    spectrum = np.fft.rfft(x - x.mean())
    product = np.asarray(weights, float) * _density_scale(n, dt, spectrum.size) * spectrum
    # irfft counts bins 1..N/2-1 twice and the first (and an even N's last) once: undo the halving
    product[0] *= 2.0
    if n % 2 == 0:
        product[-1] *= 2.0
    return n * np.fft.irfft(product, n)
