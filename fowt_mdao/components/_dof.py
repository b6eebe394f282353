"""Names and units of 3-DOF (surge, heave, pitch) matrix entries as separate OpenMDAO variables."""

import numpy as np

DOFS = ("surge", "heave", "pitch")
ALL_PAIRS = tuple((i, j) for i in range(3) for j in range(3))
_FORCE = ("N", "N", "N*m")
_DISP = ("m", "m", "rad")


def entry_name(prefix: str, i: int, j: int) -> str:
    """Variable name ``prefix_ij`` with 1-based DOF numbers 1, 3, 5 (surge, heave, pitch)."""
    return f"{prefix}_{2 * i + 1}{2 * j + 1}"


def add_stiffness_vars(add, prefix: str, desc: str) -> None:
    """Declare the nine entries of a stiffness matrix with ``add`` (a component's add_input or add_output).

    Entry (i, j) has the units of force_i per displacement_j (N/m, N/rad, N*m/m, N*m/rad).
    """
    for i, j in ALL_PAIRS:
        add(entry_name(prefix, i, j), val=0.0, units=f"{_FORCE[i]}/{_DISP[j]}", desc=f"{desc}, {DOFS[i]}-{DOFS[j]}")


def stiffness_matrix(inputs, prefix: str) -> np.ndarray:
    """Assemble the 3x3 matrix from its nine entry variables (complex-step safe)."""
    entries = [inputs[entry_name(prefix, i, j)][0] for i, j in ALL_PAIRS]
    return np.array(entries).reshape(3, 3)


def add_mass_stiffness_inputs(comp) -> None:
    """Inputs of the moored system's mass and restoring: m11..m55, c33, c55_total, k_moor_ij."""
    for name, units in (("m11", "kg"), ("m15", "kg*m"), ("m33", "kg"), ("m55", "kg*m**2")):
        comp.add_input(name, 0.0, units=units, desc=f"system mass matrix entry {name}")
    comp.add_input("c33", 0.0, units="N/m", desc="hydrostatic heave stiffness")
    comp.add_input("c55_total", 0.0, units="N*m/rad", desc="hydrostatic + gravitational pitch stiffness")
    add_stiffness_vars(comp.add_input, "k_moor", "mooring stiffness at the mean position")


def mass_and_stiffness(inputs) -> tuple[np.ndarray, np.ndarray]:
    """3x3 mass matrix and total restoring (hydrostatic + gravitational + mooring)."""
    m11, m15, m33, m55 = (inputs[k][0] for k in ("m11", "m15", "m33", "m55"))
    m = np.array([[m11, 0.0, m15], [0.0, m33, 0.0], [m15, 0.0, m55]])
    c = np.diag([0.0, inputs["c33"][0], inputs["c55_total"][0]]) + stiffness_matrix(inputs, "k_moor")
    return m, c
