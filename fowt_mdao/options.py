"""Validated design -> the physics objects that components and groups take as options."""

from fowt_mdao.config.schema import Design
from fowt_mdao.physics.mooring import ChainProperties, MooringLayout


def chain_properties(design: Design) -> ChainProperties:
    """Chain coefficients of a design (Table 11)."""
    c = design.mooring.chain
    return ChainProperties(c.mass_per_d2_kg_m3, c.ea_per_d2_N_m2, c.ea_per_d3_N_m3, c.volumetric_diameter_ratio)


def mooring_layout(design: Design) -> MooringLayout:
    """The physics mooring layout of a design."""
    m = design.mooring
    return MooringLayout(
        headings_deg=tuple(m.line_headings_deg),
        fairlead_radius=m.fairlead_radius_m,
        fairlead_z=m.fairlead_z_m,
        anchor_radius=m.anchor_radius_m,
        anchor_z=m.anchor_z_m,
        unstretched_length=m.unstretched_length_m,
        nominal_diameter=m.chain.nominal_diameter_m,
        chain=chain_properties(design),
    )
