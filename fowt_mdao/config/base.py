"""The base of every input schema: unknown keys are errors, validated objects are frozen."""

from pydantic import BaseModel, ConfigDict


class StrictModel(BaseModel):
    """Forbid unknown keys and non-finite numbers; freeze validated objects.

    A field's docstring (the string under it) is its description in the published JSON Schema.
    """

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False, use_attribute_docstrings=True)
