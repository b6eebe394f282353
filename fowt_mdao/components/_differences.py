"""Central differences that fall back to one side where a step leaves the model's domain.

Near a domain edge (a line stretched taut, a surrogate's training box) one of the two steps of a
central difference can fail; the slope then comes from the other side and the base point, so a
gradient fails only where both sides do (an ``AnalysisError``, from which the optimiser backs off).
"""

from collections.abc import Callable

import numpy as np

from fowt_mdao import om


def slope(evaluate: Callable[[float], np.ndarray], step: float, base: Callable[[], np.ndarray], errors, what: str):
    """D evaluate / d x at 0 from ``evaluate(+step)`` and ``evaluate(-step)``, one-sided if one fails.

    ``base`` gives the value at 0 (called only for a one-sided difference); ``errors`` are the
    exception types that mean "outside the domain"; ``what`` names the variable in the error.
    """
    ends = []
    for sign in (1.0, -1.0):
        try:
            ends.append(np.asarray(evaluate(sign * step)))
        except errors:
            ends.append(None)
    if ends[0] is not None and ends[1] is not None:
        return (ends[0] - ends[1]) / (2.0 * step)
    if ends[0] is None and ends[1] is None:
        raise om.AnalysisError(f"no derivative in {what}: both steps of {step:g} leave the model's domain")
    if ends[0] is not None:
        return (ends[0] - np.asarray(base())) / step
    return (np.asarray(base()) - ends[1]) / step


CS_STEP = 1e-30  # complex step: exact to round-off for complex-step-safe numpy


def complex_step(compute: Callable[[dict, dict], None], inputs, names: list[str]) -> dict[tuple[str, str], np.ndarray]:
    """(output, input) -> d output / d input (size_out, size_in) by complex step through ``compute``.

    ``compute(inputs, outputs)`` is a component's own compute on plain dictionaries; each column
    perturbs one entry of one input by 1e-30 i. Done here rather than declared as ``method="cs"``:
    OpenMDAO would otherwise allocate complex vectors for the whole model (55 MB for ``run``).
    """
    base = {name: np.array(inputs[name], dtype=complex) for name in inputs.keys()}
    out: dict[tuple[str, str], np.ndarray] = {}
    for name in names:
        x = base[name]
        for j in range(x.size):
            moved = dict(base)
            moved[name] = x.copy()
            moved[name].flat[j] += 1j * CS_STEP
            result: dict = {}
            compute(moved, result)
            for of, value in result.items():
                column = np.imag(np.atleast_1d(value)).ravel() / CS_STEP
                out.setdefault((of, name), np.zeros((column.size, x.size)))[:, j] = column
    return out
