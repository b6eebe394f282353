"""Config strings to component classes (``hydro: capytaine`` now; surrogates register here later)."""

from fowt_mdao.components.bem import CapytaineBEM
from fowt_mdao.components.bem_surrogate import BEMSurrogate

HYDRO_SOLVERS = {"capytaine": CapytaineBEM, "surrogate": BEMSurrogate}


def hydro_component(name: str) -> type:
    """Component class for a ``hydro.solver`` value."""
    try:
        return HYDRO_SOLVERS[name]
    except KeyError:
        raise ValueError(f"unknown hydro solver {name!r}; allowed: {', '.join(HYDRO_SOLVERS)}") from None
