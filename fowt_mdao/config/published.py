"""The published input schemas: JSON Schema of each input file, a description and a unit on every field.

Units follow from the key names' suffixes (``_m``, ``_kg_m2``, ``_N_s_m``, ...); fields without one
are listed in ``NAMED_UNITS`` (``1`` for a dimensionless number, a tuple's units in order for a
table row); a field that is not a quantity (text, a choice, a switch, a section) has unit ``-``.
"""

from typing import Any

from pydantic import BaseModel

from fowt_mdao.config.codesign_schema import CodesignFile
from fowt_mdao.config.dlc_schema import DesignLoadCases
from fowt_mdao.config.optimization_schema import OptimizationFile
from fowt_mdao.config.rotor_schema import Rotor
from fowt_mdao.config.schema import CasesFile, Design

SCHEMAS: dict[str, type[BaseModel]] = {
    "design": Design,
    "cases": CasesFile,
    "rotor": Rotor,
    "dlc": DesignLoadCases,
    "optimization": OptimizationFile,
    "codesign": CodesignFile,
}
SUFFIX_UNITS = (  # longest first
    ("_usd_per_t", "USD/t"),
    ("_N_m_s_rad", "N m s/rad"),
    ("_mm_per_year", "mm/year"),
    ("_cycles_per_hour", "1/h"),
    ("_N_s_m", "N s/m"),
    ("_kg_m_s", "kg/(m s)"),
    ("_kg_m2", "kg m^2"),
    ("_kg_m3", "kg/m^3"),
    ("_N_m2", "N/m^2"),
    ("_N_m3", "N/m^3"),
    ("_m_s2", "m/s^2"),
    ("_rad_s", "rad/s"),
    ("_m_s", "m/s"),
    ("_years", "year"),
    ("_usd", "USD"),
    ("_deg", "deg"),
    ("_rpm", "rpm"),
    ("_kN", "kN"),
    ("_kg", "kg"),
    ("_W", "W"),
    ("_N", "N"),
    ("_m", "m"),
    ("_s", "s"),
)
NAMED_UNITS = {
    "gamma": "1",
    "turbulence_intensity": "1",
    "drag_coefficient": "1",
    "volumetric_diameter_ratio": "1",
    "normal_drag_coefficient": "1",
    "axial_drag_coefficient": "1",
    "normal_added_mass_coefficient": "1",
    "axial_added_mass_coefficient": "1",
    "n_azimuth": "1",
    "waterline_refinement": "1",
    "min_panels_per_wavelength": "1",
    "seed": "1",
    "viscous_rtol": "1",
    "generator_efficiency": "1",
    "design_tip_speed_ratio": "1",
    "shear_exponent": "1",
    "relative_thickness": "1",
    "n_blades": "1",
    "hours_per_year": "h/year",
    "tower_base_scf": "1",
    "probability": "1",
    "probabilities": "1",
    "m": "1",
    "a": "MPa^m (cycles at 1 MPa)",
    "stations_r_chord_twist": "m, m, deg",
    "airfoil_zones": "1 (fraction of the blade from hub to tip), -",
    "polar": "deg, 1, 1, 1",
    "lower": "the variable's",
    "upper": "the variable's",
    "alpha_moor": "1",
    "fairlead_depth_ratio": "1",
    "tol": "1",
    "acceptable_tol": "1",
    "acceptable_iter": "1",
    "acceptable_obj_change_tol": "1",
    "max_iter": "1",
    "print_level": "1",
    "fd_step": "1",
    "value": "the key's",
    "dff": "1",
    "limit": "1",
    "tension_safety_factor": "1",
    "max_offset_fraction_of_depth": "1",
}
_QUANTITY_TYPES = {"number", "integer"}


def _types(prop: dict) -> set[str]:
    """JSON types of a property (through anyOf and array items)."""
    out: set[str] = set()
    for option in prop.get("anyOf", [prop]):
        kind = option.get("type")
        if kind == "array":
            items = option.get("items", option.get("prefixItems", {}))
            for item in items if isinstance(items, list) else [items]:
                out |= _types(item)
        elif kind is not None:
            out.add(kind)
    return out


def unit_of(name: str, prop: dict) -> str:
    """The unit of one field (``-`` for a field that is not a quantity).

    Raises
    ------
    KeyError
        A number without a unit suffix or an entry in ``NAMED_UNITS``.

    """
    if name in NAMED_UNITS:
        return NAMED_UNITS[name]
    for suffix, unit in SUFFIX_UNITS:
        if name.endswith(suffix):
            return unit
    if _types(prop) & _QUANTITY_TYPES:
        raise KeyError(f"field {name!r} is a number without a unit")
    return "-"


def json_schema(kind: str) -> dict[str, Any]:
    """The JSON Schema of an input file kind, with ``unit`` added to every property."""
    schema = SCHEMAS[kind].model_json_schema()
    for definition in [schema, *schema.get("$defs", {}).values()]:
        for name, prop in definition.get("properties", {}).items():
            prop["unit"] = unit_of(name, prop)
    return schema


def reference_markdown(kind: str) -> str:
    """A markdown table of every field of an input file kind: key path, unit, default, description.

    ``a.<id>.b``: field b of every entry of the mapping a; ``a[].b``: of every item of the list a.
    """
    schema = json_schema(kind)
    defs = schema.get("$defs", {})
    rows = ["| key | unit | default | description |", "|---|---|---|---|"]

    def walk(definition: dict, prefix: str) -> None:
        for name, prop in definition.get("properties", {}).items():
            key = f"{prefix}{name}"
            default = prop.get("default", "required" if name in definition.get("required", []) else "")
            if isinstance(default, dict):
                shown = ""  # a section's defaults are listed field by field
            else:
                shown = "unset" if default is None else "required" if default == "required" else f"`{default}`"
            refs = _refs(prop)
            text = prop.get("description") or (defs[refs[0]].get("description", "") if refs else "")
            rows.append(f"| `{key}` | {prop['unit']} | {shown} | {text} |")
            for ref in refs:
                child = defs[ref]
                walk(child, f"{key}.<id>." if _is_map(prop) else f"{key}[]." if _is_list(prop) else f"{key}.")

    walk(schema, "")
    return "\n".join(rows)


def all_reference_markdown() -> str:
    """Every input file kind's table, as the README's input reference (``fowt-mdao schema all --markdown``)."""
    return "\n\n".join(f"**{kind}**\n\n{reference_markdown(kind)}" for kind in SCHEMAS)


def _refs(prop: dict) -> list[str]:
    out = []
    for option in prop.get("anyOf", [prop]):
        target = option.get("additionalProperties", option.get("items", option))
        if isinstance(target, dict) and "$ref" in target:
            out.append(target["$ref"].rsplit("/", 1)[-1])
    return out


def _is_list(prop: dict) -> bool:
    return any(o.get("type") == "array" for o in prop.get("anyOf", [prop]))


def _is_map(prop: dict) -> bool:
    return any(isinstance(o.get("additionalProperties"), dict) for o in prop.get("anyOf", [prop]))
