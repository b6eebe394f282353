"""Adapters: one external library each, imported lazily so a missing extra gives a clear message."""

import importlib
from types import ModuleType


class MissingDependencyError(ImportError):
    """An optional library needed for the requested model is not installed."""


def require(module: str, extra: str) -> ModuleType:
    """Import ``module`` or raise :class:`MissingDependencyError` naming the pip extra."""
    try:
        return importlib.import_module(module)
    except ImportError as exc:  # pragma: no cover - depends on the environment
        raise MissingDependencyError(
            f"'{module}' is required for this model; install it with: pip install 'fowt_mdao[{extra}]'"
        ) from exc
