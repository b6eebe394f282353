"""MPI rank and size from mpi4py when it is installed and the job runs under ``mpiexec`` (optional extra)."""

import importlib.util


def world() -> tuple[int, int]:
    """(rank, size) of MPI.COMM_WORLD, or (0, 1) without mpi4py."""
    if importlib.util.find_spec("mpi4py") is None:
        return 0, 1
    from mpi4py import MPI

    return MPI.COMM_WORLD.Get_rank(), MPI.COMM_WORLD.Get_size()
