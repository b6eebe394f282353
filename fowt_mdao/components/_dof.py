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


def add_mass_stiffness_inputs(comp) -> None:
    """Inputs of the moored system's mass and restoring: m11..m55, c33, c55_total, k_moor_ij."""
    for name, units in (("m11", "kg"), ("m15", "kg*m"), ("m33", "kg"), ("m55", "kg*m**2")):
        comp.add_input(name, 0.0, units=units, desc=f"system mass matrix entry {name}")
    comp.add_input("c33", 0.0, units="N/m", desc="hydrostatic heave stiffness")
    comp.add_input("c55_total", 0.0, units="N*m/rad", desc="hydrostatic + gravitational pitch stiffness")
    add_matrix_inputs(comp, "k_moor", "stiffness", ALL_PAIRS, "mooring stiffness at the mean position")


def mass_and_stiffness(inputs) -> tuple[np.ndarray, np.ndarray]:
    """3x3 mass matrix and total restoring (hydrostatic + gravitational + mooring)."""
    m11, m15, m33, m55 = (inputs[k][0] for k in ("m11", "m15", "m33", "m55"))
    m = np.array([[m11, 0.0, m15], [0.0, m33, 0.0], [m15, 0.0, m55]])
    c = np.diag([0.0, inputs["c33"][0], inputs["c55_total"][0]]) + gather(inputs, "k_moor", ALL_PAIRS, False)
    return m, c
