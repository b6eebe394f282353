"""Windowed features of the mooring-load surrogate (paper Sec. 4.2.2).

At time t the inputs are the four line scalars (d, l, z, R) and the fairlead motion x_F, z_F over
[t - Delta, t + Delta]; the outputs are F_x(t), F_z(t). The record ends are padded by repeating the
first and last samples, so every time step of a record gets a prediction.
"""

import numpy as np
from scipy import fft

SCALAR_NAMES = ("chain_diameter_m", "line_length_m", "height_m", "span_m")


#: how a window enters the features: its values, or its centre value and the others' offsets from it
WINDOW_FORMS = ("absolute", "relative")


def window_features(
    scalars: np.ndarray,
    x_f: np.ndarray,
    z_f: np.ndarray,
    half_width: int,
    rows: np.ndarray | slice | None = None,
    form: str = "absolute",
) -> np.ndarray:
    """Feature rows [d, l, z, R, x_F window, z_F window] of one record at the time indices ``rows``.

    With ``form="relative"`` each window is its centre value followed by the other samples minus
    the centre: the same information, but after per-column scaling the wave-frequency motion of a
    few centimetres per step is no longer swamped by the mean offset of tens of metres. The rows
    are filled column by column into one array (a 1 h record at 10 Hz and Delta = 8 s is 36,000
    rows of 326 features).
    """
    if isinstance(rows, slice):
        rows = range(*rows.indices(x_f.size))
    n = x_f.size if rows is None else len(rows)
    width = 2 * half_width + 1
    out = np.empty((n, len(scalars) + 2 * width), order="F")
    out[:, : len(scalars)] = scalars
    order = list(range(width))
    if form == "relative":
        order = [half_width, *(j for j in order if j != half_width)]
    for k, series in enumerate((x_f, z_f)):
        padded = np.pad(np.asarray(series, float), half_width, mode="edge")
        centre = _shifted(padded, half_width, n, rows)
        first = len(scalars) + k * width
        for c, j in enumerate(order):
            col = _shifted(padded, j, n, rows)
            out[:, first + c] = col if form == "absolute" or c == 0 else col - centre
    return out


def _shifted(padded: np.ndarray, j: int, n: int, rows: np.ndarray | range | None) -> np.ndarray:
    """Window column ``j`` (sample t - half_width + j) of every row (a view for all rows or a range)."""
    if rows is None:
        return padded[j : j + n]
    if isinstance(rows, range) and rows.step == 1:
        return padded[rows.start + j : rows.stop + j]
    return padded[np.asarray(rows) + j]


def line_scalars(
    d: float, length: float, fairlead_z: float, anchor_z: float, fairlead_r: float, anchor_r: float
) -> np.ndarray:
    """Table 13 scalars: diameter, length, fairlead-to-anchor height z and radius R [m]."""
    return np.array([d, length, fairlead_z - anchor_z, anchor_r - fairlead_r])


def layout_scalars(layout) -> np.ndarray:
    """Table 13 scalars of a :class:`~fowt_mdao.physics.mooring.MooringLayout`."""
    return line_scalars(
        layout.nominal_diameter,
        layout.unstretched_length,
        layout.fairlead_z,
        layout.anchor_z,
        layout.fairlead_radius,
        layout.anchor_radius,
    )


def window_taps(columns: np.ndarray, half_width: int, form: str = "absolute") -> np.ndarray:
    """A dense layer's weights on one motion's window columns -> weights per window sample (n_out, width).

    ``columns`` are the layer's columns of that motion in :func:`window_features` order. In the
    relative form the centre sample carries its own column less all the offsets' columns.
    """
    if form != "relative":
        return columns.copy()
    taps = np.empty_like(columns)
    others = [j for j in range(2 * half_width + 1) if j != half_width]
    taps[:, others] = columns[:, 1:]
    taps[:, half_width] = columns[:, 0] - columns[:, 1:].sum(axis=1)
    return taps


class WindowLayer:
    """A first dense layer on :func:`window_features`, evaluated without building the features.

    The features are linear in the motion samples, so each output unit's pre-activation is a
    constant (bias and scalars) plus a correlation of each edge-padded motion with that unit's
    window taps (:func:`window_taps`). With both motions' spectra summed, a record costs two real
    FFTs and one inverse per unit instead of a (n, 2 width + 4) feature matrix times the layer;
    the taps' spectra are kept per FFT length. Each motion's mean is taken out first and added back
    exactly, so the correlation only carries the fluctuation (8e-13 of the loads against the
    feature matrix on a 1 h record).
    """

    def __init__(self, weights: np.ndarray, bias: np.ndarray, n_scalars: int, half_width: int, form: str):
        width = 2 * half_width + 1
        self.weights, self.bias, self.n_scalars, self.half_width = weights, bias, n_scalars, half_width
        self.taps = [
            window_taps(weights[:, n_scalars + k * width : n_scalars + (k + 1) * width], half_width, form)
            for k in range(2)
        ]
        self._spectra: dict[int, list[np.ndarray]] = {}  # reversed taps (correlation), per FFT length
        self._taps_spectra: dict[int, list[np.ndarray]] = {}  # taps (convolution), per FFT length

    def __call__(self, scalars: np.ndarray, x_f: np.ndarray, z_f: np.ndarray) -> np.ndarray:
        """Pre-activations (n, n_out) of every time step of the record."""
        return self.pre_activations(scalars, x_f, z_f).T

    def pre_activations(self, scalars: np.ndarray, x_f: np.ndarray, z_f: np.ndarray) -> np.ndarray:
        """The same, unit by unit: (n_out, n), contiguous per unit."""
        return self._apply(scalars, x_f, z_f, self.bias)

    def linear(self, scalars: np.ndarray, x_f: np.ndarray, z_f: np.ndarray) -> np.ndarray:
        """The layer without its bias (n_out, n): the pre-activations' change for changes of scalars and motions."""
        return self._apply(scalars, x_f, z_f, 0.0)

    def transpose(self, bar: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Adjoint of :meth:`linear`: weights (n_out, n) on the pre-activations -> on the scalars, x_F and z_F.

        Each motion's weights are the convolution of every unit's weights with its taps (one FFT
        per unit), summed over the units and folded back from the edge padding.
        """
        n, h = bar.shape[1], self.half_width
        size = fft.next_fast_len(n + 2 * h, real=True)  # the full convolution, unwrapped
        if size not in self._taps_spectra:
            self._taps_spectra[size] = [fft.rfft(t, size, axis=1) for t in self.taps]
        spectrum = fft.rfft(bar, size, axis=1)
        out = []
        for taps_spectrum in self._taps_spectra[size]:
            padded = fft.irfft(np.einsum("uf,uf->f", spectrum, taps_spectrum), size)[: n + 2 * h]
            series = padded[h : h + n].copy()
            series[0] += padded[:h].sum()
            series[-1] += padded[h + n :].sum()
            out.append(series)
        return self.weights[:, : self.n_scalars].T @ bar.sum(axis=1), out[0], out[1]

    def _apply(self, scalars: np.ndarray, x_f: np.ndarray, z_f: np.ndarray, bias) -> np.ndarray:
        n, h = x_f.size, self.half_width
        width = 2 * h + 1
        size = fft.next_fast_len(n + 2 * h + width - 1, real=True)
        if size not in self._spectra:
            self._spectra[size] = [fft.rfft(t[:, ::-1], size, axis=1) for t in self.taps]
        constant = bias + self.weights[:, : self.n_scalars] @ scalars
        spectrum = None  # (n_out, size // 2 + 1), summed in place: each term is ~19 MB on a 1 h record
        for series, taps, taps_spectrum in zip((x_f, z_f), self.taps, self._spectra[size], strict=True):
            mean = float(np.mean(series))
            constant = constant + mean * taps.sum(axis=1)
            padded = fft.rfft(np.pad(np.asarray(series, float) - mean, h, mode="edge"), size)
            if spectrum is None:
                spectrum = taps_spectrum * padded
            else:
                spectrum += taps_spectrum * padded
        out = fft.irfft(spectrum, size, axis=1, overwrite_x=True)[:, width - 1 : width - 1 + n]
        out += constant[:, None]
        return out
