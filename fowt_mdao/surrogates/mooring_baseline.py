"""Quasi-static baseline of the residual mooring surrogate: MoorPy's catenary on the fairlead's own path.

A residual model learns MoorDyn's loads minus quasi-static MoorPy's on the same fairlead motion,
i.e. only the line's dynamics (drag, inertia, seabed friction); predictions add the quasi-static
loads back. The quasi-static part of a catenary on a flat seabed depends on the motion only through
the horizontal fairlead-anchor span, R + x_F(t), and the fairlead height z_F(t) (see
:mod:`fowt_mdao.adapters.mooring_table`), so it is tabulated on exactly the path a record visits.
"""

from dataclasses import asdict, dataclass

import numpy as np

from fowt_mdao.physics.mooring import ChainProperties, MooringLayout

#: the training target of a model: MoorDyn's loads, or their residual over quasi-static MoorPy
TARGETS = ("moordyn", "residual")


@dataclass(frozen=True)
class BaselinePhysics:
    """Constants of the quasi-static baseline: chain coefficients (Table 11), water density, gravity."""

    chain: ChainProperties
    rho: float
    g: float

    def to_dict(self) -> dict:
        """Plain form for a model file's metadata."""
        return {"chain": asdict(self.chain), "rho": self.rho, "g": self.g}

    @classmethod
    def from_dict(cls, data: dict) -> "BaselinePhysics":
        """Inverse of :meth:`to_dict`."""
        return cls(ChainProperties(**data["chain"]), float(data["rho"]), float(data["g"]))


def sample_layout(values: dict[str, float], chain: ChainProperties) -> MooringLayout:
    """One-line layout (anchor on -x) of a dataset sample's mooring variables; the anchor lies on the seabed."""
    return MooringLayout(
        (180.0,),
        values["fairlead_radius_m"],
        values["fairlead_z_m"],
        values["anchor_radius_m"],
        values["anchor_z_m"],
        values["line_length_m"],
        values["chain_diameter_m"],
        chain,
    )


def quasi_static_loads(
    layout: MooringLayout, x_f: np.ndarray, z_f: np.ndarray, rho: float, g: float
) -> tuple[np.ndarray, np.ndarray]:
    """Quasi-static upwind-line F_x(t), F_z(t) [N] for fairlead motion x_F, z_F [m] (Table 13 inputs).

    The water depth is the anchor's depth. Raises :class:`~fowt_mdao.physics.physics_errors.MooringError`
    when MoorPy fails on the path.
    """
    from fowt_mdao.adapters.mooring_table import LineBox, MooringTable

    span = layout.anchor_radius - layout.fairlead_radius + np.asarray(x_f, float)  # x_F > 0 stretches the line
    z_f = np.asarray(z_f, float)
    table = MooringTable(layout, -layout.anchor_z, rho, g, LineBox.around(span, z_f, 0.5, (1.0, 0.5)))
    loads = table.at_coordinates(span, z_f)
    return loads.fx, loads.fz
