"""Training with PyTorch: hold-out split by design, hyperparameter search, the paper's selection rule.

Hold-out (Sec. 4.1.2): train / validation / test sets share no design. Every configuration of the
grid is trained with Adam on the MSE of standardised targets (optionally halving the learning rate
on a validation plateau), with early stopping on the validation MSE; the chosen network is the
smallest (fewest parameters) whose validation MSE is within ``tolerance`` (5 %) of the best. Seeds
are fixed; a GPU is used when present.
"""

import hashlib
import multiprocessing
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import asdict, dataclass

import numpy as np

from fowt_mdao.adapters import require
from fowt_mdao.surrogates.mlp import Mlp, Scaler


@dataclass(frozen=True)
class Hyper:
    """One point of the hyperparameter grid."""

    depth: int
    width: int
    activation: str
    learning_rate: float
    max_epochs: int = 300
    batch_size: int = 512
    patience: int = 25
    lr_patience: int | None = None  # halve the learning rate after this many epochs without improvement
    min_lr: float = 1e-5
    init_seed: int | None = None  # weights' initialisation and batch order; None: the search's seed


@dataclass(frozen=True)
class Trial:
    """Result of training one configuration."""

    hyper: Hyper
    val_mse: float
    best_epoch: int
    n_parameters: int
    model: Mlp
    final_lr: float | None = None  # learning rate at the end (below the initial one after plateaus)


def content_hash(arrays: dict[str, np.ndarray]) -> str:
    """SHA-256 of named arrays (names, dtypes, shapes and bytes, in name order): a dataset's identity."""
    digest = hashlib.sha256()
    for name in sorted(arrays):
        a = np.ascontiguousarray(arrays[name])
        digest.update(f"{name}|{a.dtype.str}|{a.shape}|".encode())
        digest.update(a.tobytes())
    return digest.hexdigest()


def sample_ids_by_split(sample_id: np.ndarray, groups: np.ndarray, split: tuple[np.ndarray, ...]) -> dict[str, list]:
    """The sample ids of the train, validation and test rows (each sorted)."""
    names = ("train_sample_ids", "validation_sample_ids", "test_sample_ids")
    return {name: [int(v) for v in np.unique(sample_id[groups[rows]])] for name, rows in zip(names, split, strict=True)}


def split_by_group(groups: np.ndarray, fractions=(0.8, 0.1, 0.1), seed: int = 0) -> tuple[np.ndarray, ...]:
    """Row indices of train / validation / test with each group (design) in exactly one set."""
    unique = np.random.default_rng(seed).permutation(np.unique(groups))
    n_tr = int(round(fractions[0] * unique.size))
    n_va = max(1, int(round(fractions[1] * unique.size)))
    sets = (unique[:n_tr], unique[n_tr : n_tr + n_va], unique[n_tr + n_va :])
    return tuple(np.flatnonzero(np.isin(groups, s)) for s in sets)


def _device():
    torch = require("torch", "train")
    return torch.device("cuda" if torch.cuda.is_available() else "cpu")


def _one_thread() -> None:
    """Worker initialiser: one torch thread per process."""
    require("torch", "train").set_num_threads(1)


def train(z_tr: np.ndarray, t_tr: np.ndarray, z_va: np.ndarray, t_va: np.ndarray, hyper: Hyper, seed: int = 0) -> Trial:
    """Train one network on standardised data; keep the weights of the best validation epoch."""
    torch = require("torch", "train")
    torch.manual_seed(seed)
    dev = _device()
    act = {"relu": torch.nn.ReLU, "sigmoid": torch.nn.Sigmoid}[hyper.activation]
    layers, n_in = [], z_tr.shape[1]
    for _ in range(hyper.depth):
        layers += [torch.nn.Linear(n_in, hyper.width), act()]
        n_in = hyper.width
    layers.append(torch.nn.Linear(n_in, t_tr.shape[1]))
    net = torch.nn.Sequential(*layers).to(dev)  # float32: twice as fast for the deeper networks
    opt = torch.optim.Adam(net.parameters(), lr=hyper.learning_rate)
    plateau = (
        None
        if hyper.lr_patience is None
        else torch.optim.lr_scheduler.ReduceLROnPlateau(
            opt, factor=0.5, patience=hyper.lr_patience, min_lr=hyper.min_lr
        )
    )
    xt, yt = (torch.as_tensor(a, dtype=torch.float32, device=dev) for a in (z_tr, t_tr))
    xv, yv = (torch.as_tensor(a, dtype=torch.float32, device=dev) for a in (z_va, t_va))
    gen = torch.Generator(device="cpu").manual_seed(seed)
    best, best_epoch, best_state, stale = np.inf, 0, None, 0
    for epoch in range(1, hyper.max_epochs + 1):
        net.train()
        for idx in torch.randperm(xt.shape[0], generator=gen).split(hyper.batch_size):
            opt.zero_grad()
            loss = torch.mean((net(xt[idx]) - yt[idx]) ** 2)
            loss.backward()
            opt.step()
        net.eval()
        with torch.no_grad():
            val = float(torch.mean((net(xv) - yv) ** 2))
        if plateau is not None:
            plateau.step(val)
        if val < best:
            best, best_epoch, stale = val, epoch, 0
            best_state = {k: v.detach().cpu().clone() for k, v in net.state_dict().items()}
        else:
            stale += 1
            if stale >= hyper.patience:
                break
    net.load_state_dict(best_state)
    linears = [m for m in net if isinstance(m, torch.nn.Linear)]
    model = Mlp(
        weights=[m.weight.detach().cpu().numpy().astype(np.float64) for m in linears],
        biases=[m.bias.detach().cpu().numpy().astype(np.float64) for m in linears],
        activation=hyper.activation,
    )
    return Trial(
        hyper=hyper,
        val_mse=best,
        best_epoch=best_epoch,
        n_parameters=model.n_parameters,
        model=model,
        final_lr=float(opt.param_groups[0]["lr"]),
    )


def select(trials: list[Trial], tolerance: float = 0.05) -> Trial:
    """The smallest network whose validation MSE is within ``tolerance`` of the best (Sec. 4.1.2)."""
    best = min(t.val_mse for t in trials)
    eligible = [t for t in trials if t.val_mse <= (1.0 + tolerance) * best]
    return min(eligible, key=lambda t: (t.n_parameters, t.val_mse))


@dataclass(frozen=True)
class SearchResult:
    """Chosen network, scalers, split and the whole search table."""

    chosen: Trial
    trials: list[Trial]
    x_scaler: Scaler
    y_scaler: Scaler
    split: tuple[np.ndarray, np.ndarray, np.ndarray]

    def table(self) -> list[dict]:
        """One row per configuration (for the report)."""
        return [
            asdict(t.hyper)
            | {"val_mse": t.val_mse, "best_epoch": t.best_epoch, "n_parameters": t.n_parameters, "final_lr": t.final_lr}
            for t in self.trials
        ]


def _init_seed(hyper: Hyper, seed: int) -> int:
    return seed if hyper.init_seed is None else hyper.init_seed


def search(
    x: np.ndarray,
    y: np.ndarray,
    groups: np.ndarray,
    grid: list[Hyper],
    seed: int = 0,
    tolerance: float = 0.05,
    progress: Callable[[int, int, Trial], None] | None = None,
    workers: int = 1,
) -> SearchResult:
    """Hold-out split, scalers fitted on the training set, every configuration trained, then :func:`select`.

    The split comes from ``seed``, and so does every network's initialisation unless its
    configuration names its own ``init_seed``. With ``workers`` > 1 the configurations train in that
    many processes of one thread each (the same seeds, so the same networks as one process of one
    thread); ``progress`` then follows the order in which they finish.
    """
    tr, va, te = split_by_group(groups, seed=seed)
    xs, ys = Scaler.fit(x[tr]), Scaler.fit(y[tr])
    data = (xs.transform(x[tr]), ys.transform(y[tr]), xs.transform(x[va]), ys.transform(y[va]))
    trials: list[Trial | None] = [None] * len(grid)
    if workers <= 1:
        for k, hyper in enumerate(grid):
            trials[k] = train(*data, hyper, _init_seed(hyper, seed))
            if progress is not None:
                progress(k + 1, len(grid), trials[k])
    else:
        context = multiprocessing.get_context("spawn")  # torch is not fork-safe
        with ProcessPoolExecutor(workers, mp_context=context, initializer=_one_thread) as pool:
            jobs = {pool.submit(train, *data, hyper, _init_seed(hyper, seed)): k for k, hyper in enumerate(grid)}
            for done, job in enumerate(as_completed(jobs), start=1):
                trials[jobs[job]] = job.result()
                if progress is not None:
                    progress(done, len(grid), trials[jobs[job]])
    return SearchResult(chosen=select(trials, tolerance), trials=trials, x_scaler=xs, y_scaler=ys, split=(tr, va, te))
