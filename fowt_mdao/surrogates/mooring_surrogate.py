"""The mooring-load surrogate: windowed network from fairlead motion to upwind F_x(t), F_z(t) or their residual."""

import warnings
from collections.abc import Callable
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np

from fowt_mdao.physics.mooring import MooringLayout
from fowt_mdao.physics.mooring_design import shape_parameter
from fowt_mdao.surrogates.domain_errors import SurrogateDomainError
from fowt_mdao.surrogates.interpolation import interp_apply, interp_transpose, interp_weights
from fowt_mdao.surrogates.mlp import Mlp, Scaler, load_network, save_network
from fowt_mdao.surrogates.mooring_baseline import BaselinePhysics, quasi_static_loads
from fowt_mdao.surrogates.mooring_windows import (
    SCALAR_NAMES,
    WindowLayer,
    layout_scalars,
)


def scalar_domain(levels: dict[str, tuple[float, float]]) -> dict[str, list[float]]:
    """Box of the Table 13 scalars spanned by the DOE ranges (min, max) of Table 12's variables.

    ``levels`` maps chain_diameter_m, line_length_m, fairlead_z_m, anchor_z_m, fairlead_radius_m and
    anchor_radius_m to their (min, max); z = fairlead_z - anchor_z and R = anchor_r - fairlead_r.
    """
    d, length = levels["chain_diameter_m"], levels["line_length_m"]
    fz, az, fr, ar = (levels[k] for k in ("fairlead_z_m", "anchor_z_m", "fairlead_radius_m", "anchor_radius_m"))
    return {
        "chain_diameter_m": [d[0], d[1]],
        "line_length_m": [length[0], length[1]],
        "height_m": [fz[0] - az[1], fz[1] - az[0]],
        "span_m": [ar[0] - fr[1], ar[1] - fr[0]],
    }


#: percentiles of the training samples' line-shape parameter that bound the surrogate's domain
SHAPE_COVERAGE = (1.0, 99.0)


def shape_coverage(scalars: np.ndarray) -> list[float]:
    """Range of alpha_moor (:func:`~fowt_mdao.physics.mooring_design.shape_parameter`) covered by samples.

    ``scalars`` are rows (d, l, z, R). The DOE's box contains regions with almost no feasible
    samples (nearly taut lines: 5 of 649 have alpha < 0.03), so the domain is cut to the central
    98 % of the samples' line shapes.
    """
    alpha = [shape_parameter(row[1], row[3], row[2]) for row in np.atleast_2d(scalars)]
    lo, hi = np.percentile(alpha, SHAPE_COVERAGE)
    return [float(lo), float(hi)]


#: the support check: distance to the k-th nearest training sample, bounded by this percentile of
#: the samples' own k-th-nearest distances (line scalars scaled to the DOE box)
SUPPORT_K, SUPPORT_PERCENTILE = 5, 99.0


def _unit(scalars: np.ndarray, box: dict[str, list[float]]) -> np.ndarray:
    lo = np.array([box[n][0] for n in SCALAR_NAMES])
    hi = np.array([box[n][1] for n in SCALAR_NAMES])
    return (np.atleast_2d(np.asarray(scalars, float)) - lo) / (hi - lo)


def sample_support(scalars: np.ndarray, box: dict[str, list[float]]) -> dict:
    """The training samples' line scalars in the unit DOE box, and the radius of the support check.

    The box and line-shape checks leave corners of the DOE where few samples lie (d, L and R near
    their minima together: nearly taut lines); a query counts as supported when its k-th nearest
    sample is no farther than that of 99 % of the samples themselves.
    """
    pts = _unit(scalars, box)
    dist = np.linalg.norm(pts[:, None, :] - pts[None, :, :], axis=-1)
    np.fill_diagonal(dist, np.inf)
    kth = np.sort(dist, axis=1)[:, SUPPORT_K - 1]
    return {
        "points": np.round(pts, 6).tolist(),
        "k": SUPPORT_K,
        "radius": float(np.percentile(kth, SUPPORT_PERCENTILE)),
    }


def support_distance(scalars: np.ndarray, box: dict[str, list[float]], support: dict) -> float:
    """Distance (unit DOE box) from the line scalars to their k-th nearest training sample."""
    gaps = np.linalg.norm(np.asarray(support["points"]) - _unit(scalars, box)[0], axis=1)
    return float(np.sort(gaps)[int(support["k"]) - 1])


@dataclass(frozen=True)
class MooringPredictor:
    """The mooring surrogate's predictor: network, scalers and metadata (window, step, target, domain, metrics).

    The OpenMDAO component around it is :class:`fowt_mdao.components.mooring_loads_surrogate.MooringTensionSurrogate`.
    """

    model: Mlp
    x_scaler: Scaler
    y_scaler: Scaler
    metadata: dict

    @classmethod
    def load(cls, path: str | Path) -> "MooringPredictor":
        """Read a model file."""
        return cls(*load_network(path))

    def save(self, path: str | Path) -> None:
        """Write the model file."""
        save_network(path, self.model, self.x_scaler, self.y_scaler, self.metadata)

    @cached_property
    def unscaled_model(self) -> Mlp:
        """The network on unscaled features (the input scaler folded into its first layer)."""
        return self.model.with_input_scaling(self.x_scaler)

    @cached_property
    def window_layer(self) -> WindowLayer:
        """The unscaled first layer as correlations over the motion records (:class:`WindowLayer`)."""
        m = self.unscaled_model
        form = self.metadata.get("window_form", "absolute")
        return WindowLayer(m.weights[0], m.biases[0], len(SCALAR_NAMES), int(self.metadata["half_width"]), form)

    def check_domain(self, scalars: np.ndarray) -> None:
        """Raise :class:`SurrogateDomainError` outside the DOE box, the covered line shapes or the support."""
        box = self.metadata.get("domain")
        if box is None:
            raise SurrogateDomainError("mooring surrogate: the model file has no training domain")
        bad = [
            f"{name} {value:g} outside [{box[name][0]:g}, {box[name][1]:g}]"
            for name, value in zip(SCALAR_NAMES, scalars, strict=True)
            if not box[name][0] - 1e-9 <= value <= box[name][1] + 1e-9
        ]
        if "alpha_moor" in box and not bad:
            alpha = shape_parameter(scalars[1], scalars[3], scalars[2])
            lo, hi = box["alpha_moor"]
            if not lo <= alpha <= hi:
                bad.append(f"line shape alpha_moor {alpha:.4f} outside the trained [{lo:.4f}, {hi:.4f}]")
        support = self.metadata.get("support")
        if support is not None and not bad:
            gap = support_distance(scalars, box, support)
            if gap > support["radius"]:
                bad.append(
                    f"line scalars {np.round(np.asarray(scalars, float), 3).tolist()} lie {gap:.3f} from their "
                    f"{support['k']}th-nearest training sample (DOE box scaled to 1), beyond the support radius "
                    f"{support['radius']:.3f}"
                )
        if bad:
            raise SurrogateDomainError("mooring surrogate: " + "; ".join(bad))

    @property
    def target(self) -> str:
        """What the network learned: ``moordyn`` loads, or their ``residual`` over quasi-static MoorPy."""
        return self.metadata.get("target", "moordyn")

    def predict(
        self,
        layout: MooringLayout,
        x_f: np.ndarray,
        z_f: np.ndarray,
        dt: float,
        baseline: tuple[np.ndarray, np.ndarray] | None = None,
    ) -> tuple[np.ndarray, np.ndarray]:
        """Upwind-line F_x(t), F_z(t) [N] for fairlead motion x_F, z_F [m] sampled at ``dt`` [s].

        A residual model adds its network's output to the quasi-static loads ``baseline`` (F_x, F_z
        at the same samples), computed with :func:`quasi_static_loads` when not given.
        """
        fx, fz = self.network_loads(layout_scalars(layout), x_f, z_f, dt)
        if self.target == "moordyn":
            return fx, fz
        if baseline is None:
            physics = BaselinePhysics.from_dict(self.metadata["baseline"])
            baseline = quasi_static_loads(layout, x_f, z_f, physics.rho, physics.g)
        return fx + baseline[0], fz + baseline[1]

    def linearise(self, scalars: np.ndarray, x_f: np.ndarray, z_f: np.ndarray, dt: float) -> "NetworkPoint":
        """The network along one record (motion sampled at ``dt``): what its products reuse."""
        step = self.metadata["sample_dt_s"]
        t = np.arange(x_f.size) * dt
        grid = np.arange(0.0, t[-1] + 1e-9, step)
        down, back = interp_weights(grid, t), interp_weights(t, grid)
        xs, zs = interp_apply(*down, x_f), interp_apply(*down, z_f)
        pre = self.window_layer.pre_activations(np.asarray(scalars, float), xs, zs)
        return NetworkPoint(x_f.size, down, back, self.unscaled_model.hidden_slopes(pre))

    def tangent(
        self, point: "NetworkPoint", d_scalars: np.ndarray, dx_f: np.ndarray, dz_f: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """Changes (dF_x, dF_z) [N] of :meth:`network_loads` at ``point`` for changes of the scalars and motion.

        Resampling, windows and output scaling are linear; the first layer is applied by FFT
        (:meth:`WindowLayer.linear`) and the hidden layers through their slopes at the point.
        """
        dpre = self.window_layer.linear(
            np.asarray(d_scalars, float), interp_apply(*point.down, dx_f), interp_apply(*point.down, dz_f)
        )
        dy = self.unscaled_model.tangent_after_first(point.slopes, dpre) * (self.y_scaler.std * 1e3)[:, None]
        return interp_apply(*point.back, dy[0]), interp_apply(*point.back, dy[1])

    def adjoint(
        self, point: "NetworkPoint", bar_fx: np.ndarray, bar_fz: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Weights on (scalars, x_F, z_F) for weights (bar F_x, bar F_z) on the loads (:meth:`tangent` transposed)."""
        n_grid = point.slopes[0].shape[1]
        bar_y = np.vstack([interp_transpose(*point.back, b, n_grid) for b in (bar_fx, bar_fz)])
        bar_pre = self.unscaled_model.adjoint_to_first(point.slopes, bar_y * (self.y_scaler.std * 1e3)[:, None])
        bar_s, bar_xs, bar_zs = self.window_layer.transpose(bar_pre)
        n = point.n_samples
        return bar_s, interp_transpose(*point.down, bar_xs, n), interp_transpose(*point.down, bar_zs, n)

    def network_loads(
        self, scalars: np.ndarray, x_f: np.ndarray, z_f: np.ndarray, dt: float
    ) -> tuple[np.ndarray, np.ndarray]:
        """The network's own output [N] (loads, or their residual) for motion sampled at ``dt``.

        The motion is resampled to the training step and the output interpolated back.
        """
        step = self.metadata["sample_dt_s"]
        t = np.arange(x_f.size) * dt
        grid = np.arange(0.0, t[-1] + 1e-9, step)
        xs, zs = np.interp(grid, t, x_f), np.interp(grid, t, z_f)
        pre = self.window_layer.pre_activations(np.asarray(scalars, float), xs, zs)
        y = self.y_scaler.inverse(self.unscaled_model.after_first_layer(pre, overwrite=True).T) * 1e3  # kN -> N
        return np.interp(t, grid, y[:, 0]), np.interp(t, grid, y[:, 1])


@dataclass(frozen=True)
class NetworkPoint:
    """The mooring network linearised along one record (:meth:`MooringPredictor.linearise`)."""

    n_samples: int  # samples of the record
    down: tuple[np.ndarray, np.ndarray]  # interpolation from the record to the training step
    back: tuple[np.ndarray, np.ndarray]  # and back
    slopes: tuple[np.ndarray, ...]  # each hidden layer's activation slopes (n_hidden, n_grid)


def surrogate_fairlead_loads(
    predictor: MooringPredictor,
    layout: MooringLayout,
    x_f: np.ndarray,
    z_f: np.ndarray,
    dt: float,
    quasi_static: Callable[[], tuple[np.ndarray, np.ndarray, np.ndarray]],
    fallback: str = "none",
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(tension, F_x, F_z) [N] of a line from the surrogate: domain check, fallback, baseline, prediction.

    The one predict path of the C2 component and of ``mooring-tension --method surrogate``.
    ``quasi_static`` returns the line's quasi-static (tension, F_x, F_z) at the same samples: the
    residual model's baseline, and the result outside the domain with ``fallback='quasi-static'``
    (with a warning; with ``'none'`` the :class:`SurrogateDomainError` propagates).
    """
    try:
        predictor.check_domain(layout_scalars(layout))
    except SurrogateDomainError as exc:
        if fallback != "quasi-static":
            raise
        warnings.warn(f"{exc}; falling back to the quasi-static mooring loads", stacklevel=2)
        return quasi_static()
    baseline = quasi_static()[1:] if predictor.target == "residual" else None
    fx, fz = predictor.predict(layout, x_f, z_f, dt, baseline)
    return np.hypot(fx, fz), fx, fz
