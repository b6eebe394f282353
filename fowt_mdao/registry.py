"""Every configurable choice as data: its names, the class behind each, and each model's defaults.

This is the one source of the names: the schema's allowed values, the command line's choices, the
groups' option values and the ``mooring-tension`` methods are read from here. Classes are named as
``module:Class`` and imported on first use, so the config layer reads the names without importing
a component.
"""

from importlib import import_module

#: model name -> its group (Sec. 4): C1 physics-based, C2 surrogate-augmented
MODELS = {"C1": "fowt_mdao.groups.c1:C1Group", "C2": "fowt_mdao.groups.c1:C2Group"}
#: ``hydro.solver`` -> potential-flow component
HYDRO_SOLVERS = {
    "capytaine": "fowt_mdao.components.bem:CapytaineBEM",
    "surrogate": "fowt_mdao.components.hydro_surrogate:BEMSurrogate",
}
#: ``mooring_loads.method`` -> time-domain fairlead-loads component
MOORING_LOADS = {
    "quasi-static": "fowt_mdao.components.mooring_tension:MooringTensionQuasiStatic",
    "moordyn": "fowt_mdao.components.mooring_moordyn:MooringTensionMoorDyn",
    "surrogate": "fowt_mdao.components.mooring_loads_surrogate:MooringTensionSurrogate",
}
#: what a surrogate does outside its training domain: fail, or run the physics it replaces
HYDRO_FALLBACKS = ("none", "capytaine")
MOORING_FALLBACKS = ("none", "quasi-static")
# Sec. 4.2: C2 keeps MoorPy statics and stiffness and swaps the BEM solver and the time-domain tension.
MODEL_DEFAULTS = {
    "C1": {"hydro": "capytaine", "mooring_loads": "quasi-static"},
    "C2": {"hydro": "surrogate", "mooring_loads": "surrogate"},
}

MODEL_NAMES = tuple(MODELS)
HYDRO_SOLVER_NAMES = tuple(HYDRO_SOLVERS)
MOORING_LOADS_NAMES = tuple(MOORING_LOADS)


def _pick(table: dict, kind: str, name: str) -> type:
    try:
        target = table[name]
    except KeyError:
        raise ValueError(f"unknown {kind} {name!r}; allowed: {', '.join(table)}") from None
    if isinstance(target, str):
        module, attr = target.split(":")
        return getattr(import_module(module), attr)
    return target


def model_group(name: str) -> type:
    """Group class of a model name (C1Group, C2Group)."""
    return _pick(MODELS, "model", name)


def hydro_component(name: str) -> type:
    """Component class for a ``hydro.solver`` value."""
    return _pick(HYDRO_SOLVERS, "hydro solver", name)


def mooring_loads_component(name: str) -> type:
    """Component class for a ``mooring_loads.method`` value."""
    return _pick(MOORING_LOADS, "mooring-loads method", name)


def disciplines(design, model: str | None = None) -> dict[str, str]:
    """The design's discipline choices: its explicit settings, else the defaults of ``model`` (or design.model)."""
    name = model or design.model
    if name not in MODEL_DEFAULTS:
        raise ValueError(f"unknown model {name!r}; allowed: {', '.join(MODEL_DEFAULTS)}")
    defaults = MODEL_DEFAULTS[name]
    return {
        "model": name,
        "hydro": design.hydro.solver or defaults["hydro"],
        "mooring_loads": design.mooring_loads.method or defaults["mooring_loads"],
    }
