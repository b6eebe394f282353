"""OpenMDAO plugin entry points: every component, group and driver of the package is listed and loads."""

import importlib.metadata
import inspect

import openmdao.api as om
import pytest
from openmdao.core.driver import Driver

import fowt_mdao

KINDS = {"openmdao_component": om.ExplicitComponent, "openmdao_group": om.Group, "openmdao_driver": Driver}


def _ours(group: str) -> list:
    return [e for e in importlib.metadata.entry_points(group=group) if e.value.startswith("fowt_mdao.")]


@pytest.mark.parametrize(("group", "base"), list(KINDS.items()))
def test_entry_points_load_the_classes(group, base):
    entries = _ours(group)
    assert entries
    for entry in entries:
        cls = entry.load()
        assert issubclass(cls, base) and cls.__module__ == entry.value.split(":")[0]


def test_every_class_of_the_package_is_registered():
    """A new component, group or driver class in the package must get its entry point."""
    registered = {e.value for g in KINDS for e in _ours(g)}
    import pkgutil

    missing = []
    for info in pkgutil.walk_packages(fowt_mdao.__path__, "fowt_mdao."):
        if info.name.split(".")[1] not in ("components", "groups", "optimize"):
            continue
        module = importlib.import_module(info.name)
        for name, cls in inspect.getmembers(module, inspect.isclass):
            if cls.__module__ == info.name and not name.startswith("_") and issubclass(cls, tuple(KINDS.values())):
                if f"{info.name}:{name}" not in registered:
                    missing.append(f"{info.name}:{name}")
    assert not missing, missing
