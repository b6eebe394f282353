"""Fully connected network evaluated with numpy (no PyTorch needed to predict) and standard scalers."""

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Scaler:
    """Zero-mean, unit-variance scaling of columns."""

    mean: np.ndarray
    std: np.ndarray

    @classmethod
    def fit(cls, x: np.ndarray) -> "Scaler":
        """Column means and standard deviations (constant columns keep std 1)."""
        std = x.std(axis=0)
        return cls(mean=x.mean(axis=0), std=np.where(std > 0, std, 1.0))

    def transform(self, x: np.ndarray) -> np.ndarray:
        """Scale."""
        return (x - self.mean) / self.std

    def inverse(self, z: np.ndarray) -> np.ndarray:
        """Unscale."""
        return z * self.std + self.mean


_ACTIVATIONS = {"relu": lambda z: np.maximum(z, 0.0), "sigmoid": lambda z: 1.0 / (1.0 + np.exp(-z))}


@dataclass(frozen=True)
class Mlp:
    """Dense layers y = W x + b with a hidden activation and a linear output layer."""

    weights: list[np.ndarray]  # (n_out, n_in) per layer, as torch.nn.Linear
    biases: list[np.ndarray]
    activation: str

    def __call__(self, z: np.ndarray) -> np.ndarray:
        """Forward pass on scaled inputs (n, n_in) -> scaled outputs (n, n_out)."""
        act = _ACTIVATIONS[self.activation]
        for k, (w, b) in enumerate(zip(self.weights, self.biases, strict=True)):
            z = z @ w.T + b
            if k < len(self.weights) - 1:
                z = act(z)
        return z

    @property
    def n_parameters(self) -> int:
        """Number of weights and biases."""
        return int(sum(w.size + b.size for w, b in zip(self.weights, self.biases, strict=True)))
