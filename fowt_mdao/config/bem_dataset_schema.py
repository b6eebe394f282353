"""Schema of a BEM-surrogate dataset configuration (paper Sec. 4.1.1, Table 5)."""

from pydantic import Field

from fowt_mdao.config.base import PanelMesh, StrictModel


class Lattice(StrictModel):
    """Evenly spaced levels min, min + step, ..., max."""

    min: float
    max: float
    step: float = Field(gt=0)


class MassRule(StrictModel):
    """Platform mass = rho V - (turbine mass + mooring vertical load / g): a freely floating spar."""

    turbine_mass_kg: float = Field(ge=0)
    mooring_vertical_load_N: float = Field(ge=0)


class BemDatasetConfig(PanelMesh):
    """Designs (draft + n_radii radii equally spaced along the draft) sampled without replacement."""

    name: str
    seed: int = Field(ge=0)
    n_designs: int = Field(gt=0)
    draw_block: int | None = Field(
        None,
        gt=0,
        description="designs are drawn in blocks of this size, each from its own seed stream, so that "
        "raising n_designs keeps every design drawn before (None: one block of n_designs)",
    )
    shard_size: int = Field(5, gt=0)
    draft_m: Lattice
    radius_m: Lattice
    n_radii: int = Field(9, ge=2)
    omega_segments_rad_s: list[tuple[float, float, float]] = Field(min_length=1, description="[start, stop, step]")
    water_depth_m: float = Field(gt=0)
    rho_water_kg_m3: float = Field(1025.0, gt=0)
    gravity_m_s2: float = Field(9.80665, gt=0)
    mass: MassRule
