"""Infeasible designs: each class gives its named error and exit 3 in ``run`` and ``evaluate``, no result file.

The line-length and unstable-ballast designs are caught before any solve; the light chain is a real
failure of the Broyden statics (the mooring cannot hold the rated thrust). MoorPy's catenary solver
itself almost never fails on valid input, so its failure is injected by making ``Line.staticSolve``
raise MoorPy's own ``CatenaryError``: that checks the path from a MoorPy exception to exit 3.
"""

from pathlib import Path

import openmdao.api as om
import pytest
import yaml

from fowt_mdao.cli import main
from fowt_mdao.components.mooring_statics import MooringStatics
from fowt_mdao.options import mooring_options

ROOT = Path(__file__).resolve().parents[1]
RATED = {"wind_speed_m_s": 11.4, "turbulence_intensity": 0.14, "hs_m": 1.87, "tp_s": 7.48}

# (design edits, error class, words of the message)
INFEASIBLE = {
    "line_too_short": ({"mooring.unstretched_length_m": 850.0}, "MooringGeometryError", "cannot reach its anchor"),
    "line_too_long": ({"mooring.unstretched_length_m": 1150.0}, "MooringGeometryError", "hangs slack"),
    "negative_pitch_stiffness": ({"platform.cg_z_m": -20.0}, "UnstableDesignError", "pitch C55"),
    "no_static_equilibrium": ({"mooring.chain.nominal_diameter_m": 0.01}, "EquilibriumError", "no static equilibrium"),
    "moorpy_failure": ({}, "MooringError", "MoorPy catenary solve failed"),
    "outside_the_bem_surrogate": (
        {"hydro.solver": "surrogate", "hydro.fallback": "none"},
        "SurrogateDomainError",
        "BEM surrogate: hull stations must be equally spaced",
    ),
    "capytaine_failure": ({}, "BEMError", "Capytaine failed"),
    "drag_linearisation": ({}, "LinearisationError", "viscous drag linearisation not converged"),
}


def _design(tmp_path: Path, edits: dict) -> Path:
    data = yaml.safe_load((ROOT / "inputs" / "oc3_reference.yaml").read_text())
    data["turbine"]["rotor_file"] = str(ROOT / "inputs" / "nrel5mw_rotor.yaml")
    for dotted, value in edits.items():
        node, keys = data, dotted.split(".")
        for k in keys[:-1]:
            node = node[k]
        node[keys[-1]] = value
    path = tmp_path / "design.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def _cases_args(tmp_path: Path, command: str) -> list[str]:
    path = tmp_path / f"{command}.yaml"
    if command == "run":
        path.write_text(yaml.safe_dump({"name": "rated", "cases": {"r": RATED}}))
        return ["run", str(path), "--design"]
    dlc = yaml.safe_load((ROOT / "cases" / "design_load_cases.yaml").read_text())
    dlc["cases"] = {"F05": dlc["cases"]["F05"] | {"probability": 1.0}}
    path.write_text(yaml.safe_dump(dlc))
    return ["evaluate", "--dlc", str(path)]


@pytest.fixture
def failing_moorpy(monkeypatch):
    """MoorPy's static line solve raising its own CatenaryError."""
    moorpy_line = pytest.importorskip("moorpy.line")
    from moorpy.helpers import CatenaryError

    def fail(self, *args, **kwargs):
        raise CatenaryError("catenary solution did not converge (injected)")

    monkeypatch.setattr(moorpy_line.Line, "staticSolve", fail)


@pytest.fixture
def failing_capytaine(monkeypatch):
    """Capytaine's solver raising, as it does on a degenerate mesh; the BEM cache is bypassed."""
    capytaine = pytest.importorskip("capytaine")

    def fail(self, *args, **kwargs):
        raise RuntimeError("mesh has degenerate panels (injected)")

    monkeypatch.setattr(capytaine.BEMSolver, "solve_all", fail)


@pytest.fixture
def unconverging_drag(monkeypatch):
    """A Borgman iteration limit of one step: the drag linearisation cannot reach its tolerance."""
    from fowt_mdao.physics import frequency_domain

    real = frequency_domain.solve_linearised
    monkeypatch.setattr(
        "fowt_mdao.components.dynamics.solve_linearised", lambda *a, **k: real(*a, **(k | {"max_iter": 1}))
    )


FIXTURES = {
    "moorpy_failure": "failing_moorpy",
    "capytaine_failure": "failing_capytaine",
    "drag_linearisation": "unconverging_drag",
}


@pytest.mark.parametrize("command", ["run", "evaluate"])
@pytest.mark.parametrize("kind", list(INFEASIBLE))
def test_infeasible_design_exits_3_with_its_named_error(tmp_path, cache_dir, capsys, request, command, kind):
    edits, error, words = INFEASIBLE[kind]
    if kind in FIXTURES:
        request.getfixturevalue(FIXTURES[kind])
    if kind == "capytaine_failure":
        cache_dir = tmp_path / "empty_cache"  # a cached BEM would not call Capytaine
    design, out = _design(tmp_path, edits), tmp_path / "out"
    args = _cases_args(tmp_path, command)
    if command == "run":
        args = [*args, str(design)]
    else:
        args = [args[0], str(design), *args[1:]]
    code = main(["--cache-dir", str(cache_dir), *args, "--out", str(out)])
    err = capsys.readouterr().err
    assert code == 3, err
    assert f"({error})" in err and words in err and "Traceback" not in err and len(err.splitlines()) == 1
    assert not (out / "summary.json").exists() and not (out / "evaluation.json").exists()
    if error == "MooringGeometryError":
        assert str(design) in err and "mooring.unstretched_length_m" in err  # names the file and the key


@pytest.mark.parametrize(("length", "words"), [(876.0, "cannot reach"), (1095.0, "hangs slack")])
def test_mooring_statics_turns_an_impossible_line_into_an_analysis_error(design, length, words):
    """Inside an optimisation the same check is an AnalysisError, on which IPOPT backs off."""
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("m", MooringStatics(**mooring_options(design)), promotes=["*"])
    prob.setup()
    for name, val in dict(fairlead_radius=5.2, fairlead_z=-70.0, anchor_radius=845.2, line_length=length).items():
        prob.set_val(name, val)
    with pytest.raises(om.AnalysisError, match=words):
        prob.run_model()
