"""Scaling of the BEM surrogate's targets per frequency: each coefficient standardised at each omega.

A single mean and standard deviation per coefficient, taken over all frequencies, measures the
network's error against the coefficient's largest values: the heave excitation at 0.05 rad/s
(~1e6 N/m) sets the scale of its error at 2.5 rad/s, where the coefficient is a few hundred N/m
on many spars, and the radiation damping that the Haskind relation makes of it grows with omega^3
at fixed error. Standardising at each dataset frequency over the training designs gives every
frequency the same relative weight in the loss. Between the dataset's frequencies the mean and
standard deviation are interpolated linearly; the scaling carries no design dependence, so it adds
nothing to the outputs' derivatives with respect to the design.
"""

from dataclasses import dataclass

import numpy as np

from fowt_mdao.surrogates.interpolation import interp_apply, interp_weights


@dataclass(frozen=True)
class FrequencyScaling:
    """Mean and standard deviation (n_grid, n_targets) of each target at each frequency of ``omega`` [rad/s]."""

    omega: np.ndarray
    mean: np.ndarray
    std: np.ndarray

    @classmethod
    def fit(cls, omega_rows: np.ndarray, y: np.ndarray) -> "FrequencyScaling":
        """Statistics of the target rows ``y`` (n, n_targets) grouped by their frequency ``omega_rows`` (n,).

        A target constant over the designs at a frequency keeps standard deviation 1 there.
        """
        grid, index = np.unique(omega_rows, return_inverse=True)
        mean = np.stack([y[index == k].mean(axis=0) for k in range(grid.size)])
        std = np.stack([y[index == k].std(axis=0) for k in range(grid.size)])
        return cls(omega=grid, mean=mean, std=np.where(std > 0.0, std, 1.0))

    def at(self, omega: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Mean and standard deviation (n, n_targets) at the frequencies ``omega`` (n,), linear in between.

        Outside the grid the end values hold; every column shares one search.
        """
        omega = np.asarray(omega, float)
        if self.omega.size == 1:
            return np.repeat(self.mean, omega.size, axis=0), np.repeat(self.std, omega.size, axis=0)
        i, w = interp_weights(omega, self.omega)
        return interp_apply(i, w, self.mean), interp_apply(i, w, self.std)

    def transform(self, y: np.ndarray, omega: np.ndarray) -> np.ndarray:
        """Scaled targets of rows ``y`` at frequencies ``omega``."""
        mean, std = self.at(omega)
        return (y - mean) / std

    def inverse(self, z: np.ndarray, omega: np.ndarray) -> np.ndarray:
        """Targets from scaled rows ``z`` at frequencies ``omega``."""
        mean, std = self.at(omega)
        return z * std + mean

    def to_dict(self) -> dict:
        """JSON-ready form (the model file's metadata)."""
        return {"omega": self.omega.tolist(), "mean": self.mean.tolist(), "std": self.std.tolist()}

    @classmethod
    def from_dict(cls, d: dict) -> "FrequencyScaling":
        """Inverse of :meth:`to_dict`."""
        return cls(
            omega=np.asarray(d["omega"], float), mean=np.asarray(d["mean"], float), std=np.asarray(d["std"], float)
        )
