"""Published input schemas: a description and a unit on every field, and the README reference current."""

import json
import re
from pathlib import Path

import pytest

from fowt_mdao.cli import main
from fowt_mdao.config.published import SCHEMAS, all_reference_markdown, json_schema, unit_of

ROOT = Path(__file__).resolve().parents[2]
START, END = "<!-- input-reference:start -->", "<!-- input-reference:end -->"


@pytest.mark.parametrize("kind", list(SCHEMAS))
def test_every_field_has_a_description_and_a_unit(kind):
    schema = json_schema(kind)
    defs = schema.get("$defs", {})
    for definition in [schema, *defs.values()]:
        for name, prop in definition.get("properties", {}).items():
            refs = [o["$ref"] for o in prop.get("anyOf", [prop]) if "$ref" in o]
            text = prop.get("description") or (defs[refs[0].rsplit("/", 1)[-1]].get("description") if refs else "")
            assert text, f"{kind}: {definition.get('title')}.{name} has no description"
            assert prop["unit"], f"{kind}: {name} has no unit"


def test_units_come_from_the_key_names():
    assert unit_of("pitch_inertia_cg_kg_m2", {"type": "number"}) == "kg m^2"
    assert unit_of("pitch_N_m_s_rad", {"type": "number"}) == "N m s/rad"
    assert unit_of("wind_speed_m_s", {"type": "number"}) == "m/s"
    assert unit_of("name", {"type": "string"}) == "-"
    with pytest.raises(KeyError, match="without a unit"):
        unit_of("mystery", {"type": "number"})


def test_schema_command_prints_json_schema(capsys):
    assert main(["schema", "design"]) == 0
    schema = json.loads(capsys.readouterr().out)
    assert schema["$defs"]["Hull"]["properties"]["draft_m"]["unit"] == "m"


def test_readme_input_reference_is_generated():
    readme = (ROOT / "README.md").read_text()
    body = re.search(re.escape(START) + r"\n(.*)\n" + re.escape(END), readme, re.S)
    assert body is not None and body.group(1) == all_reference_markdown(), (
        "README input reference is stale: paste `fowt-mdao schema all --markdown` between the markers"
    )
