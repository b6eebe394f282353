"""Central differences that fall back to one side where a step leaves the model's domain.

Near a domain edge (a line stretched taut, a surrogate's training box) one of the two steps of a
central difference can fail; the slope then comes from the other side and the base point, so a
gradient fails only where both sides do (an ``AnalysisError``, from which the optimiser backs off).
"""

from collections.abc import Callable

import numpy as np
import openmdao.api as om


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
