"""Config strings to component classes, and the disciplines each model (C1, C2) uses by default."""

from fowt_mdao.components.bem import CapytaineBEM
from fowt_mdao.components.bem_surrogate import BEMSurrogate
from fowt_mdao.components.mooring_surrogate import MooringTensionSurrogate
from fowt_mdao.components.mooring_tension import MooringTensionQuasiStatic

HYDRO_SOLVERS = {"capytaine": CapytaineBEM, "surrogate": BEMSurrogate}
MOORING_LOADS = {"quasi-static": MooringTensionQuasiStatic, "surrogate": MooringTensionSurrogate}
# Sec. 4.2: C2 keeps MoorPy statics and stiffness and swaps the BEM solver and the time-domain tension.
MODEL_DEFAULTS = {
    "C1": {"hydro": "capytaine", "mooring_loads": "quasi-static"},
    "C2": {"hydro": "surrogate", "mooring_loads": "surrogate"},
}


def _pick(table: dict, kind: str, name: str) -> type:
    try:
        return table[name]
    except KeyError:
        raise ValueError(f"unknown {kind} {name!r}; allowed: {', '.join(table)}") from None


def hydro_component(name: str) -> type:
    """Component class for a ``hydro.solver`` value."""
    return _pick(HYDRO_SOLVERS, "hydro solver", name)


def mooring_loads_component(name: str) -> type:
    """Component class for a ``mooring_loads.method`` value."""
    return _pick(MOORING_LOADS, "mooring-loads method", name)


def disciplines(design, model: str | None = None) -> dict[str, str]:
    """The design's discipline choices: its explicit settings, else the defaults of ``model`` (or design.model)."""
    name = model or design.model
    defaults = _pick(MODEL_DEFAULTS, "model", name)
    return {
        "model": name,
        "hydro": design.hydro.solver or defaults["hydro"],
        "mooring_loads": design.mooring_loads.method or defaults["mooring_loads"],
    }
