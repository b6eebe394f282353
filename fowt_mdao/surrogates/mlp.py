"""Fully connected network evaluated with numpy (no PyTorch needed to predict) and standard scalers."""

import copy
import functools
import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fowt_mdao.io.files import file_version, write_npz

FORMAT_VERSION = 1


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


#: hidden activations overwriting z (an intermediate array of the caller's own)
_IN_PLACE = {
    "relu": lambda z: np.maximum(z, 0.0, out=z),
    "sigmoid": lambda z: np.reciprocal(np.add(np.exp(np.negative(z, out=z), out=z), 1.0, out=z), out=z),
}


def _on_a_copy(activation):
    return lambda z: activation(np.array(z))  # np.array copies


#: the same on a copy of z: max(z, 0) and 1 / (1 + exp(-z))
_ACTIVATIONS = {name: _on_a_copy(f) for name, f in _IN_PLACE.items()}
#: their derivatives at the pre-activation z (ReLU's at 0 taken as 0, as torch does; a boolean mask)
_SLOPES = {
    "relu": lambda z: z > 0.0,
    "sigmoid": lambda z: np.exp(-z) / (1.0 + np.exp(-z)) ** 2,
}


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

    def after_first_layer(self, pre: np.ndarray, overwrite: bool = False) -> np.ndarray:
        """The outputs (n_out, n) from the first layer's pre-activations (n_hidden, n), unit by unit.

        With ``overwrite`` the first activation is applied in place of ``pre``, which the caller gives up.
        """
        z = _IN_PLACE[self.activation](pre) if overwrite else _ACTIVATIONS[self.activation](pre)
        for k, (w, b) in enumerate(zip(self.weights[1:], self.biases[1:], strict=True)):
            z = w @ z
            z += b[:, None]  # in place: a 1 h record's layer is 64 x 36,000 values
            if k < len(self.weights) - 2:
                z = _IN_PLACE[self.activation](z)
        return z

    def jacobian(self, z: np.ndarray) -> np.ndarray:
        """D outputs / d inputs (n, n_out, n_in) at scaled inputs z (n, n_in): forward-mode products."""
        tangent = np.broadcast_to(np.eye(z.shape[1]), (z.shape[0],) + (z.shape[1],) * 2)  # d z / d z
        for k, (w, b) in enumerate(zip(self.weights, self.biases, strict=True)):
            z = z @ w.T + b
            tangent = w @ tangent  # (n, n_out_k, n_in)
            if k < len(self.weights) - 1:
                slope = _SLOPES[self.activation](z)
                z = _ACTIVATIONS[self.activation](z)
                tangent = slope[:, :, None] * tangent
        return tangent

    def hidden_slopes(self, pre: np.ndarray) -> tuple[np.ndarray, ...]:
        """Each hidden activation's slope (n_hidden, n) from the first layer's pre-activations (n_hidden, n).

        Unit by unit (the transpose of the forward pass's layout, each unit contiguous), as the
        products (:meth:`tangent_after_first`, :meth:`adjoint_to_first`) reuse them at one point;
        ReLU's slopes are kept as boolean masks.
        """
        act, slope = _ACTIVATIONS[self.activation], _SLOPES[self.activation]
        slopes, z = [], pre
        for k in range(1, len(self.weights)):
            slopes.append(slope(z))
            if k < len(self.weights) - 1:
                z = self.weights[k] @ act(z) + self.biases[k][:, None]
        return tuple(slopes)

    def tangent_after_first(self, slopes: tuple[np.ndarray, ...], dpre: np.ndarray) -> np.ndarray:
        """Forward product: output changes (n_out, n) for first-layer pre-activation changes (n_hidden, n)."""
        for k, s in enumerate(slopes, start=1):
            dpre = self.weights[k] @ (s * dpre)
        return dpre

    def adjoint_to_first(self, slopes: tuple[np.ndarray, ...], bar: np.ndarray) -> np.ndarray:
        """Reverse product: weights (n_hidden, n) on the first layer's pre-activations for output weights (n_out, n)."""
        for k in range(len(slopes), 0, -1):
            bar = (self.weights[k].T @ bar) * slopes[k - 1]
        return bar

    def with_input_scaling(self, scaler: Scaler) -> "Mlp":
        """The same network on unscaled inputs: the scaler folded into the first layer's weights and bias."""
        w = self.weights[0] / scaler.std
        b = self.biases[0] - w @ scaler.mean
        return Mlp([w, *self.weights[1:]], [b, *self.biases[1:]], self.activation)

    @property
    def n_parameters(self) -> int:
        """Number of weights and biases."""
        return int(sum(w.size + b.size for w, b in zip(self.weights, self.biases, strict=True)))


@dataclass(frozen=True)
class Ensemble:
    """The mean of networks of one architecture trained from different initialisations.

    Their outputs and input Jacobians are averaged; each member alone is an :class:`Mlp`.
    """

    members: tuple[Mlp, ...]

    def __call__(self, z: np.ndarray) -> np.ndarray:
        """The members' mean output on scaled inputs."""
        return sum(m(z) for m in self.members) / len(self.members)

    def jacobian(self, z: np.ndarray) -> np.ndarray:
        """The members' mean d(scaled outputs) / d(scaled inputs), as :meth:`Mlp.jacobian`."""
        return sum(m.jacobian(z) for m in self.members) / len(self.members)

    @property
    def n_parameters(self) -> int:
        """Weights and biases of all members."""
        return sum(m.n_parameters for m in self.members)


def _layer_arrays(model: Mlp, prefix: str = "") -> dict[str, np.ndarray]:
    return {f"{prefix}w{k}": w for k, w in enumerate(model.weights)} | {
        f"{prefix}b{k}": b for k, b in enumerate(model.biases)
    }


def save_network(path: str | Path, model: Mlp | Ensemble, x_scaler: Scaler, y_scaler: Scaler, metadata: dict) -> None:
    """Write weights, scalers and metadata (JSON) to one compressed .npz file, atomically.

    An :class:`Ensemble`'s member i has its layers under ``m{i}_w{k}``, ``m{i}_b{k}``.
    """
    first = model.members[0] if isinstance(model, Ensemble) else model
    if isinstance(model, Ensemble):
        arrays = {k: v for i, m in enumerate(model.members) for k, v in _layer_arrays(m, f"m{i}_").items()}
        members = {"n_members": len(model.members)}
    else:
        arrays, members = _layer_arrays(model), {}
    meta = metadata | members
    meta |= {"format_version": FORMAT_VERSION, "n_layers": len(first.weights), "activation": first.activation}
    write_npz(
        Path(path),
        compressed=True,
        x_mean=x_scaler.mean,
        x_std=x_scaler.std,
        y_mean=y_scaler.mean,
        y_std=y_scaler.std,
        metadata=json.dumps(meta),
        **arrays,
    )


def load_network(path: str | Path) -> tuple[Mlp | Ensemble, Scaler, Scaler, dict]:
    """Read a file written by :func:`save_network` (once per file version in a process)."""
    model, x_scaler, y_scaler, meta = _load_network(*file_version(path))
    return model, x_scaler, y_scaler, copy.deepcopy(meta)


@functools.lru_cache(maxsize=8)
def _load_network(path: str, _mtime_ns: int, _size: int) -> tuple[Mlp | Ensemble, Scaler, Scaler, dict]:
    with np.load(Path(path)) as f:
        meta = json.loads(str(f["metadata"]))
        if meta.get("format_version") != FORMAT_VERSION:
            raise ValueError(f"{path}: network format {meta.get('format_version')}, expected {FORMAT_VERSION}")
        n = meta["n_layers"]
        arrays = {k: f[k] for k in f.files if k != "metadata"}
        for array in arrays.values():
            array.setflags(write=False)  # one network per file, shared by every reader

        def mlp(prefix: str) -> Mlp:
            layers = range(n)
            w, b = [arrays[f"{prefix}w{k}"] for k in layers], [arrays[f"{prefix}b{k}"] for k in layers]
            return Mlp(w, b, meta["activation"])

        members = meta.get("n_members")
        model = mlp("") if members is None else Ensemble(tuple(mlp(f"m{i}_") for i in range(members)))
        return model, Scaler(arrays["x_mean"], arrays["x_std"]), Scaler(arrays["y_mean"], arrays["y_std"]), meta
