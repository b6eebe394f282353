"""Windowed features of the mooring-load surrogate (paper Sec. 4.2.2).

At time t the inputs are the four line scalars (d, l, z, R) and the fairlead motion x_F, z_F over
[t - Delta, t + Delta]; the outputs are F_x(t), F_z(t). The record ends are padded by repeating the
first and last samples, so every time step of a record gets a prediction.
"""

import numpy as np
from numpy.lib.stride_tricks import sliding_window_view

SCALAR_NAMES = ("chain_diameter_m", "line_length_m", "height_m", "span_m")


def padded_windows(series: np.ndarray, half_width: int) -> np.ndarray:
    """(n, 2 half_width + 1) windows centred on every sample, edges padded with the end values."""
    padded = np.pad(np.asarray(series, float), half_width, mode="edge")
    return sliding_window_view(padded, 2 * half_width + 1)


#: how a window enters the features: its values, or its centre value and the others' offsets from it
WINDOW_FORMS = ("absolute", "relative")


def window_features(
    scalars: np.ndarray,
    x_f: np.ndarray,
    z_f: np.ndarray,
    half_width: int,
    rows: np.ndarray | None = None,
    form: str = "absolute",
) -> np.ndarray:
    """Feature rows [d, l, z, R, x_F window, z_F window] of one record at the time indices ``rows``.

    With ``form="relative"`` each window is its centre value followed by the other samples minus
    the centre: the same information, but after per-column scaling the wave-frequency motion of a
    few centimetres per step is no longer swamped by the mean offset of tens of metres.
    """
    rows = np.arange(x_f.size) if rows is None else rows
    parts = [np.tile(scalars, (rows.size, 1))]
    for series in (x_f, z_f):
        w = padded_windows(series, half_width)[rows]
        if form == "relative":
            centre = w[:, half_width : half_width + 1]
            w = np.column_stack([centre, np.delete(w, half_width, axis=1) - centre])
        parts.append(w)
    return np.column_stack(parts)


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
