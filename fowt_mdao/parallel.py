"""Load cases over MPI ranks: who runs which case, rank 0 first, shared errors, gathering on rank 0.

``fowt-mdao run`` and ``evaluate`` under ``mpiexec -n N`` give each rank a share of the cases and
build one OpenMDAO problem per rank on ``MPI.COMM_SELF``: OpenMDAO's own parallelism (a
``ParallelGroup`` or a parallel ``DOEDriver`` on ``COMM_WORLD``) needs petsc4py, which PyPI only
ships as a source build of PETSc. Cases are independent (each has its own statics solver), so a
case computed alone gives the same numbers as in the full problem. Without ``mpiexec`` (or with
one rank) every helper here is the identity and mpi4py is not imported.
"""

import functools
import importlib
import importlib.util
import os
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any, TypeVar

from fowt_mdao.adapters import MissingDependencyError

T = TypeVar("T")

# Set by mpiexec: the number of ranks (MPICH/Hydra, Intel MPI, MVAPICH: PMI_SIZE; Open MPI).
_SIZE_VARIABLES = ("PMI_SIZE", "OMPI_COMM_WORLD_SIZE", "MPI_LOCALNRANKS")
_RANK_VARIABLES = ("PMI_RANK", "OMPI_COMM_WORLD_RANK", "MPI_LOCALRANKID")


@dataclass(frozen=True)
class World:
    """The ranks of this run: ``comm`` is ``MPI.COMM_WORLD``, or None for a serial run."""

    comm: Any = None

    @property
    def rank(self) -> int:
        return 0 if self.comm is None else self.comm.Get_rank()

    @property
    def size(self) -> int:
        return 1 if self.comm is None else self.comm.Get_size()

    @property
    def root(self) -> bool:
        """True on rank 0, which writes the summary files."""
        return self.rank == 0

    @property
    def local_comm(self) -> Any:
        """``MPI.COMM_SELF`` for this rank's own OpenMDAO problem (None: OpenMDAO's default, serial)."""
        if self.comm is None:
            return None
        from mpi4py import MPI

        return MPI.COMM_SELF


def _announced(names: Sequence[str], default: int, environ: Mapping[str, str] | None) -> int:
    """The first of the environment variables ``names`` that holds a whole number, else ``default``."""
    env = os.environ if environ is None else environ
    values = [env.get(name, "") for name in names]
    return next((int(v) for v in values if v.isdigit()), default)


def launched_size(environ: Mapping[str, str] | None = None) -> int:
    """Number of ranks that ``mpiexec`` announced in the environment (1 without ``mpiexec``)."""
    return _announced(_SIZE_VARIABLES, 1, environ)


def launched_rank(environ: Mapping[str, str] | None = None) -> int:
    """The process's rank as ``mpiexec`` announced it in the environment (0 without ``mpiexec``)."""
    return _announced(_RANK_VARIABLES, 0, environ)


def serial_only(environ: dict[str, str] | None = None) -> bool:
    """For a command without parallel work under ``mpiexec -n N``: True on the ranks that should do nothing.

    Rank 0 runs the command alone: OpenMDAO is told not to use MPI (``OPENMDAO_USE_MPI=0``, set
    before it is imported), so its problems are serial and need no PETSc.
    """
    env = os.environ if environ is None else environ
    if launched_size(env) <= 1:
        return False
    env["OPENMDAO_USE_MPI"] = "0"
    return launched_rank(env) != 0


@functools.cache
def world() -> World:
    """The MPI world of this process; serial without ``mpiexec`` or with one rank.

    Raises
    ------
    MissingDependencyError
        Under ``mpiexec -n N`` (N > 1) without mpi4py, or when mpi4py's MPI library is not the
        one of ``mpiexec`` (each rank would then see one rank and run every case).

    """
    launched = launched_size()
    if launched <= 1:
        return World()
    if importlib.util.find_spec("mpi4py") is None:
        raise MissingDependencyError(
            f"started by mpiexec with {launched} ranks but mpi4py is not installed: pip install 'fowt_mdao[mpi]'"
        )
    from mpi4py import MPI

    comm = MPI.COMM_WORLD
    if comm.Get_size() != launched:
        raise MissingDependencyError(
            f"mpiexec started {launched} ranks but mpi4py sees {comm.Get_size()}: use the mpiexec of mpi4py's "
            f"MPI library ({MPI.Get_library_version().splitlines()[0].strip()}), e.g. .venv/bin/mpiexec"
        )
    return World(comm)


def distribute(case_ids: Sequence[str], size: int) -> list[list[str]]:
    """Case ids of each rank, dealt round-robin so that wave and wind cases mix on every rank.

    >>> distribute(["1.1", "1.2", "2.1", "2.2", "3.1"], 2)
    [['1.1', '2.1', '3.1'], ['1.2', '2.2']]
    """
    if size < 1:
        raise ValueError(f"size must be at least 1, got {size}")
    return [list(case_ids[r::size]) for r in range(size)]


def share(case_ids: Sequence[str], w: World) -> list[str]:
    """The case ids of this rank (all of them in a serial run; possibly none when ranks outnumber cases)."""
    return distribute(case_ids, w.size)[w.rank]


def rank_echo(w: World, echo: Callable[[str], None]) -> Callable[[str], None]:
    """``echo`` with a ``rank r:`` prefix when more than one rank prints."""
    if w.size == 1:
        return echo
    return lambda line: echo(f"rank {w.rank}: {line.lstrip()}")


def _rebuild(kind: str, message: str, rank: int) -> Exception:
    """An exception of class ``kind`` ('module:Qualname') and ``message`` standing for rank ``rank``'s failure.

    Its ``from_rank`` attribute names that rank, so the CLI leaves the printing to it.
    """
    module, _, name = kind.partition(":")
    try:
        cls = getattr(importlib.import_module(module), name)
    except (ImportError, AttributeError):
        cls = None
    if isinstance(cls, type) and issubclass(cls, Exception):
        exc = cls.__new__(cls)  # no __init__: the message is already formatted (e.g. InputError)
        exc.args = (message,)
    else:
        exc = RuntimeError(f"rank {rank}: {name}: {message}")
    exc.from_rank = rank
    return exc


def collective(w: World, fn: Callable[[], T]) -> T:
    """Run ``fn`` on every rank; if any rank raised, every rank raises the lowest failing rank's error.

    The failing rank re-raises its own exception (with its traceback); the others raise one of the
    same class and message with ``from_rank`` set, so the exit code (2 input, 3 physics) is the same
    on every rank, the message is printed once and no rank waits forever in a later collective call.
    """
    if w.comm is None:
        return fn()
    try:
        result, error = fn(), None
    except Exception as exc:  # shared with the other ranks, then re-raised
        result, error = None, exc
    tag = None if error is None else (f"{type(error).__module__}:{type(error).__qualname__}", str(error))
    failures = [(r, t) for r, t in enumerate(w.comm.allgather(tag)) if t is not None]
    if not failures:
        return result
    rank, (kind, message) = failures[0]
    if rank == w.rank:
        raise error
    raise _rebuild(kind, message, rank)


def root_first(w: World, fn: Callable[[], object]) -> None:
    """Run ``fn`` on rank 0 while the other ranks wait (e.g. fill the BEM cache once); errors as ``collective``.

    A serial run is rank 0 and runs ``fn``.
    """
    if w.comm is None:
        fn()
    else:
        collective(w, fn if w.root else lambda: None)


def gather(w: World, local: T) -> list[T] | None:
    """Each rank's ``local`` in rank order on rank 0 (None on the other ranks)."""
    if w.comm is None:
        return [local]
    return w.comm.gather(local, root=0)


def merge_cases(parts: Sequence[Mapping[str, T]], order: Sequence[str]) -> dict[str, T]:
    """Per-case dicts of all ranks as one dict in ``order`` (the cases file's order, as a serial run).

    Raises
    ------
    KeyError
        If a case of ``order`` is in no part.

    """
    merged: dict[str, T] = {}
    for part in parts:
        merged.update(part)
    return {cid: merged[cid] for cid in order}


def parallel_info(w: World, case_ids: Sequence[str]) -> dict:
    """The ``parallel`` entry of a result file: number of ranks and the cases of each (empty when serial)."""
    if w.size == 1:
        return {}
    return {"parallel": {"ranks": w.size, "cases_per_rank": distribute(case_ids, w.size)}}
