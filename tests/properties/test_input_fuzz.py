"""Property-based tests of the input schema: a malformed design or cases file is one named error, never a traceback."""

import copy
from pathlib import Path

import pytest
import yaml

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from fowt_mdao.cli import main  # noqa: E402
from fowt_mdao.config import InputError, load_cases, load_design  # noqa: E402
from fowt_mdao.physics.physics_errors import MooringGeometryError  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
DESIGN = yaml.safe_load((ROOT / "inputs" / "oc3_reference.yaml").read_text())
CASES = yaml.safe_load((ROOT / "cases" / "verification.yaml").read_text())
JUNK = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(-(10**9), 10**9),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=12),
    st.lists(st.floats(-1e3, 1e3), max_size=4),
    st.dictionaries(st.text(max_size=6), st.integers(), max_size=2),
)


def _paths(doc, prefix=()):
    """Every key path of a nested YAML document (dicts and lists)."""
    items = doc.items() if isinstance(doc, dict) else enumerate(doc) if isinstance(doc, list) else ()
    for key, value in items:
        yield (*prefix, key)
        yield from _paths(value, (*prefix, key))


@st.composite
def mutated(draw, base):
    """The document with 1-3 random edits: a value replaced by junk, a key deleted or an unknown key added."""
    doc = copy.deepcopy(base)
    paths = list(_paths(doc))
    for _ in range(draw(st.integers(1, 3))):
        path = draw(st.sampled_from(paths))
        parent = doc
        try:
            for key in path[:-1]:
                parent = parent[key]
            action = draw(st.sampled_from(["replace", "delete", "extra"]))
            if action == "replace":
                parent[path[-1]] = draw(JUNK)
            elif action == "delete" and isinstance(parent, dict):
                del parent[path[-1]]
            elif isinstance(parent, dict):
                parent[draw(st.text(min_size=1, max_size=8))] = draw(JUNK)
        except (KeyError, IndexError, TypeError):
            continue  # an earlier edit removed or replaced this path
    return doc


def _write(tmp_path_factory, doc) -> Path:
    path = tmp_path_factory.mktemp("fuzz") / "doc.yaml"
    path.write_text(yaml.safe_dump(doc, allow_unicode=True))
    (path.parent / "nrel5mw_rotor.yaml").write_text((ROOT / "inputs" / "nrel5mw_rotor.yaml").read_text())
    return path


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(doc=mutated(DESIGN))
def test_design_loads_or_fails_with_one_input_error(tmp_path_factory, doc):
    path = _write(tmp_path_factory, doc)
    try:
        load_design(path)
    except (InputError, MooringGeometryError) as exc:  # bad input (exit 2) or a line that cannot hang (exit 3)
        assert str(path) in str(exc) and ": " in str(exc)  # names the file, the key and what is allowed


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(doc=mutated(CASES))
def test_cases_load_or_fail_with_one_input_error(tmp_path_factory, doc):
    path = _write(tmp_path_factory, doc)
    try:
        load_cases(path)
    except InputError as exc:
        assert str(path) in str(exc)


@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(doc=mutated(CASES))
def test_cli_exit_2_and_one_line_for_bad_cases(tmp_path_factory, capsys, doc):
    """``fowt-mdao run`` on a broken cases file: exit 2 with one stderr line and no traceback (valid ones skipped)."""
    path = _write(tmp_path_factory, doc)
    try:
        load_cases(path)
    except InputError:
        code = main(["run", str(path), "--design", str(ROOT / "inputs" / "oc3_reference.yaml"), "--out", "unused"])
        err = capsys.readouterr().err.strip()
        assert code == 2 and err.startswith("error: ") and "Traceback" not in err and len(err.splitlines()) == 1


DESIGN_TEXT = (ROOT / "inputs" / "oc3_reference.yaml").read_text()


@st.composite
def corrupted_text(draw):
    """The design file's text with a random value made non-finite, a random line duplicated or bytes re-encoded."""
    lines = DESIGN_TEXT.splitlines(keepends=True)
    kind = draw(st.sampled_from(["non_finite", "duplicate", "encoding"]))
    numeric = [
        i
        for i, ln in enumerate(lines)
        if not ln.lstrip().startswith("#") and ": " in ln and ln.split(": ", 1)[1].strip()[:1] in "-0123456789"
    ]
    if kind == "non_finite":
        i = draw(st.sampled_from(numeric))
        key, _ = lines[i].split(": ", 1)
        lines[i] = f"{key}: {draw(st.sampled_from(['.inf', '-.inf', '.nan', '.NaN', '-.Inf']))}\n"
        return kind, "".join(lines).encode()
    if kind == "duplicate":
        i = draw(st.sampled_from(numeric))
        lines.insert(i + 1, lines[i])
        return kind, "".join(lines).encode()
    codec = draw(st.sampled_from(["latin-1", "utf-16", "cp1252"]))
    i = draw(st.sampled_from([k for k, ln in enumerate(lines) if ln.lstrip().startswith("#")]))
    lines[i] = lines[i].rstrip("\n") + " é\n"
    return kind, "".join(lines).encode(codec)


@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(case=corrupted_text())
def test_encodings_non_finite_values_and_duplicate_keys_are_input_errors(tmp_path_factory, case):
    kind, raw = case
    path = tmp_path_factory.mktemp("fuzz") / "doc.yaml"
    path.write_bytes(raw)
    (path.parent / "nrel5mw_rotor.yaml").write_text((ROOT / "inputs" / "nrel5mw_rotor.yaml").read_text())
    with pytest.raises(InputError) as info:
        load_design(path)
    text = str(info.value)
    assert str(path) in text and "\n" not in text
    expected = {"non_finite": "finite number", "duplicate": "key written twice", "encoding": "UTF-8"}[kind]
    assert expected in text
