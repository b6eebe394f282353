"""The registry is the one source of the choices: schema, command line and groups read their names from it."""

import argparse

import openmdao.api as om
import pytest

from fowt_mdao import registry
from fowt_mdao.cli import build_parser
from fowt_mdao.config.optimization_schema import OptimizationFile
from fowt_mdao.config.schema import Design


@pytest.mark.parametrize(
    ("lookup", "names", "base"),
    [
        (registry.model_group, registry.MODEL_NAMES, om.Group),
        (registry.hydro_component, registry.HYDRO_SOLVER_NAMES, om.ExplicitComponent),
        (registry.mooring_loads_component, registry.MOORING_LOADS_NAMES, om.ExplicitComponent),
    ],
)
def test_every_name_resolves_to_its_class(lookup, names, base):
    for name in names:
        assert issubclass(lookup(name), base), name
    with pytest.raises(ValueError, match="allowed: " + ", ".join(names)):
        lookup("no-such-choice")


def _enum(prop: dict) -> list:
    return next(p["enum"] for p in prop.get("anyOf", [prop]) if "enum" in p)


def test_schema_enums_are_the_registry_names():
    defs = Design.model_json_schema()["$defs"]
    assert _enum(defs["Hydro"]["properties"]["solver"]) == list(registry.HYDRO_SOLVER_NAMES)
    assert _enum(defs["Hydro"]["properties"]["fallback"]) == list(registry.HYDRO_FALLBACKS)
    assert _enum(defs["MooringLoads"]["properties"]["method"]) == list(registry.MOORING_LOADS_NAMES)
    assert _enum(defs["MooringLoads"]["properties"]["fallback"]) == list(registry.MOORING_FALLBACKS)
    assert _enum(Design.model_json_schema()["properties"]["model"]) == list(registry.MODEL_NAMES)
    assert _enum(OptimizationFile.model_json_schema()["properties"]["model"]) == list(registry.MODEL_NAMES)


def _choices(parser: argparse.ArgumentParser) -> dict[tuple[str, str], tuple]:
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return {
        (command, action.dest): tuple(action.choices)
        for command, p in sub.choices.items()
        for action in p._actions
        if action.choices is not None and action.dest in ("model", "solver", "method")
    }


def test_command_line_choices_are_the_registry_names():
    choices = _choices(build_parser())
    expected = {
        "model": registry.MODEL_NAMES,
        "solver": registry.HYDRO_SOLVER_NAMES,
        "method": registry.MOORING_LOADS_NAMES,
    }
    assert {("run", "model"), ("evaluate", "model"), ("optimize", "model"), ("hydro", "solver")} <= set(choices)
    assert ("mooring-tension", "method") in choices
    for (command, dest), names in choices.items():
        assert names == expected[dest], (command, dest)
