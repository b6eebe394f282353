"""The rooms' import rules, read from the source: data only flows down the layers.

- ``physics/`` imports nothing of the package but ``physics/``;
- ``adapters/``, ``surrogates/`` and ``config/`` never import ``components/``, ``groups/``, the model
  factory or the workflows;
- ``components/`` never imports ``groups/``, the model factory or the workflows;
- nothing imports the command line but its own ``cli_*`` parts.
"""

import ast
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "fowt_mdao"
WORKFLOWS = {"workflows", "optimize"}
ABOVE = {"components", "groups", "model", *WORKFLOWS}
FORBIDDEN = {
    "adapters": ABOVE,
    "surrogates": ABOVE,
    "config": ABOVE,
    "components": {"groups", "model", *WORKFLOWS},
}


def _imports(path: Path) -> list[str]:
    """The ``fowt_mdao`` modules a source file imports, at any level of the file (lazy imports too)."""
    found = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module and node.module.split(".")[0] == "fowt_mdao":
            found.append(node.module)
        elif isinstance(node, ast.Import):
            found += [a.name for a in node.names if a.name.split(".")[0] == "fowt_mdao"]
    return found


def _room(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else ""


SOURCES = sorted(PACKAGE.rglob("*.py"))


@pytest.mark.parametrize("path", SOURCES, ids=lambda p: str(p.relative_to(PACKAGE)))
def test_imports_flow_down(path):
    room = path.relative_to(PACKAGE).parts[0].removesuffix(".py")
    bad = []
    for module in _imports(path):
        target = _room(module)
        if room == "physics" and target != "physics":
            bad.append(module)
        if target in FORBIDDEN.get(room, set()):
            bad.append(module)
        if target == "cli" and not room.startswith("cli"):
            bad.append(module)
    assert not bad, f"{path.relative_to(PACKAGE)} imports {bad}"


def test_the_rule_reads_lazy_imports(tmp_path):
    """The reader finds imports inside functions, where the lazy ones live (the test can fail)."""
    src = tmp_path / "x.py"
    src.write_text("def f():\n    from fowt_mdao.model import build_problem\n")
    assert _imports(src) == ["fowt_mdao.model"]
