"""A component's last evaluation, recognised by its inputs' bytes.

OpenMDAO's Broyden solver runs its group's components several times at the same point within one
iteration (the line search's residual, the subsystems' solve, the solver's own residual): the
mooring statics five times per point. A component that keeps its last evaluation gives back the
same outputs without solving again; its result is the solve's, bit for bit.
"""

from typing import Any

import numpy as np


class LastPoint:
    """The inputs' key, outputs and any solver state of the last evaluation of one component."""

    def __init__(self, input_names: list[str]):
        self.input_names = list(input_names)
        self.clear()

    def clear(self) -> None:
        """Forget the last evaluation (after a reset of the component's warm starts)."""
        self._key: bytes | None = None
        self._outputs: dict[str, np.ndarray] = {}
        self.state: Any = None

    def key(self, inputs) -> bytes:
        """The inputs as one key: their values' bytes, so a complex or moved input never matches."""
        return b"".join(np.asarray(inputs[name]).tobytes() for name in self.input_names)

    def matches(self, key: bytes) -> bool:
        """Whether ``key`` is the last evaluation's."""
        return key == self._key

    def recall(self, key: bytes, outputs) -> bool:
        """Write the last evaluation's outputs if ``key`` is its key; whether it was."""
        if not self.matches(key):
            return False
        for name, value in self._outputs.items():
            outputs[name] = value
        return True

    def store(self, key: bytes, outputs, state: Any = None) -> None:
        """Keep copies of every output and ``state`` under ``key``."""
        self._key, self.state = key, state
        self._outputs = {name: np.array(outputs[name], copy=True) for name in outputs.keys()}
