"""Names and units of 3-DOF (surge, heave, pitch) matrix entries as separate OpenMDAO variables."""

import numpy as np

DOFS = ("surge", "heave", "pitch")
_FORCE = ("N", "N", "N*m")
_DISP = ("m", "m", "rad")
_KIND_SUFFIX = {"stiffness": "", "damping": "*s", "mass": "*s**2"}


def entry_units(kind: str, i: int, j: int) -> str:
    """Units of entry (i, j) of a stiffness, damping or mass matrix (force_i per displacement_j)."""
    return f"{_FORCE[i]}{_KIND_SUFFIX[kind]}/{_DISP[j]}"


def entry_name(prefix: str, i: int, j: int) -> str:
    """Variable name ``prefix_ij`` with 1-based DOF numbers 1, 3, 5 (surge, heave, pitch)."""
    return f"{prefix}_{2 * i + 1}{2 * j + 1}"


def add_matrix_inputs(comp, prefix: str, kind: str, pairs, desc: str, shape=1) -> None:
    """Declare one input per (i, j) pair."""
    for i, j in pairs:
        comp.add_input(
            entry_name(prefix, i, j),
            val=np.zeros(shape),
            units=entry_units(kind, i, j),
            desc=f"{desc}, {DOFS[i]}-{DOFS[j]}",
        )


def add_matrix_outputs(comp, prefix: str, kind: str, pairs, desc: str, shape=1) -> None:
    """Declare one output per (i, j) pair."""
    for i, j in pairs:
        comp.add_output(
            entry_name(prefix, i, j),
            val=np.zeros(shape),
            units=entry_units(kind, i, j),
            desc=f"{desc}, {DOFS[i]}-{DOFS[j]}",
        )


ALL_PAIRS = tuple((i, j) for i in range(3) for j in range(3))


def gather(inputs, prefix: str, pairs, symmetric: bool) -> np.ndarray:
    """Assemble a 3x3 (or (n, 3, 3) for array entries) matrix from entry variables."""
    first = np.asarray(inputs[entry_name(prefix, *pairs[0])])
    out = np.zeros(first.shape[:1] + (3, 3) if first.size > 1 else (3, 3), dtype=first.dtype)
    for i, j in pairs:
        val = np.asarray(inputs[entry_name(prefix, i, j)])
        val = val if first.size > 1 else val.item()
        out[..., i, j] = val
        if symmetric:
            out[..., j, i] = val
    return out
