"""The base of every input schema: unknown keys are errors, validated objects are frozen."""

from pydantic import BaseModel, ConfigDict


class StrictModel(BaseModel):
    """Forbid unknown keys and non-finite numbers; freeze validated objects."""

    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)
