"""Input schemas and loading: the only place that reads YAML."""

from fowt_mdao.config.errors import InputError
from fowt_mdao.config.loader import (
    load_bem_dataset_config,
    load_cases,
    load_design,
    load_dlc,
    load_mooring_dataset_config,
    load_rotor,
)

__all__ = [
    "InputError",
    "load_bem_dataset_config",
    "load_cases",
    "load_design",
    "load_dlc",
    "load_mooring_dataset_config",
    "load_rotor",
]
