"""The base of every input schema: unknown keys are errors, validated objects are frozen."""

from pydantic import BaseModel, ConfigDict, Field


class StrictModel(BaseModel):
    """Forbid unknown keys and non-finite numbers; freeze validated objects.

    A field's docstring (the string under it) is its description in the published JSON Schema.
    """

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False, use_attribute_docstrings=True)


class PanelMesh(StrictModel):
    """Capytaine's axisymmetric panel mesh of a spar hull."""

    max_panel_size_m: float = Field(2.5, gt=0)
    """Largest panel of the Capytaine mesh (also at most a quarter of the shortest wavelength)."""
    n_azimuth: int = Field(64, ge=8, le=512)
    """Azimuthal sectors of the axisymmetric mesh."""
    waterline_refinement: int = Field(0, ge=0, le=8)
    """Times the hull's top panel is halved towards the waterline (0: uniform panels up the side)."""
    lid: bool = False
    """A lid over the hull's interior free surface, against the interior problem's irregular frequencies."""
    min_panels_per_wavelength: int = Field(4, ge=4, le=24)
    """Panels per wavelength at every frequency: one that the mesh resolves less finely is solved on a finer mesh."""
