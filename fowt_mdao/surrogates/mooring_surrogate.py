"""The mooring-load surrogate: windowed network from fairlead motion to upwind-line F_x(t), F_z(t)."""

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fowt_mdao.surrogates.mlp import Mlp, Scaler, load_network, save_network
from fowt_mdao.surrogates.mooring_windows import window_features


@dataclass(frozen=True)
class MooringSurrogate:
    """Network, scalers and metadata (window half-width, sampling step, training domain, metrics)."""

    model: Mlp
    x_scaler: Scaler
    y_scaler: Scaler
    metadata: dict

    @classmethod
    def load(cls, path: str | Path) -> "MooringSurrogate":
        """Read a model file."""
        return cls(*load_network(path))

    def save(self, path: str | Path) -> None:
        """Write the model file."""
        save_network(path, self.model, self.x_scaler, self.y_scaler, self.metadata)

    def predict(self, scalars: np.ndarray, x_f: np.ndarray, z_f: np.ndarray, dt: float) -> tuple[np.ndarray, ...]:
        """F_x(t), F_z(t) [N] for fairlead motion sampled at ``dt`` (resampled to the training step)."""
        step = self.metadata["sample_dt_s"]
        t = np.arange(x_f.size) * dt
        grid = np.arange(0.0, t[-1] + 1e-9, step)
        xs, zs = np.interp(grid, t, x_f), np.interp(grid, t, z_f)
        feats = window_features(np.asarray(scalars, float), xs, zs, int(self.metadata["half_width"]))
        y = self.y_scaler.inverse(self.model(self.x_scaler.transform(feats))) * 1e3  # kN -> N
        return np.interp(t, grid, y[:, 0]), np.interp(t, grid, y[:, 1])
