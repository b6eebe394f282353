"""README tables that quote benchmark results are the benchmarks' own renderings of their JSON files."""

import importlib.util
import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _module(name: str):
    spec = importlib.util.spec_from_file_location(name, ROOT / "benchmarks" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_speed_table_is_rendered_from_results_speed_json():
    result = json.loads((ROOT / "benchmarks" / "results_speed.json").read_text())
    assert _module("bench_speed").render(result) in (ROOT / "README.md").read_text()


def test_mpi_table_is_rendered_from_the_mpi_results():
    results = {k: json.loads((ROOT / "benchmarks" / f"results_mpi_{k}.json").read_text()) for k in ("run", "evaluate")}
    assert _module("bench_mpi").render(results) in (ROOT / "README.md").read_text()


def test_optimisation_runs_table_is_rendered_from_results_optimize_json():
    result = json.loads((ROOT / "benchmarks" / "results_optimize.json").read_text())
    assert _module("bench_optimize").render(result) in (ROOT / "README.md").read_text()


def test_codesign_table_is_rendered_from_results_codesign_json():
    result = json.loads((ROOT / "benchmarks" / "results_codesign.json").read_text())
    assert _module("bench_codesign").render(result) in (ROOT / "README.md").read_text()


def test_bem_learning_curve_table_is_rendered_from_its_json():
    result = json.loads((ROOT / "benchmarks" / "results_bem_learning_curve.json").read_text())
    assert _module("bem_learning_curve").render(result) in (ROOT / "README.md").read_text()


def test_bem_mesh_rule_table_is_rendered_from_its_json():
    result = json.loads((ROOT / "benchmarks" / "results_bem_mesh_rule.json").read_text())
    assert _module("bem_mesh_rule").render(result) in (ROOT / "README.md").read_text()


def test_bem_top_frequency_table_is_rendered_from_its_json():
    result = json.loads((ROOT / "benchmarks" / "results_bem_top_frequency.json").read_text())
    assert _module("bem_top_frequency").render(result) in (ROOT / "README.md").read_text()


def test_bem_test_refined_table_is_rendered_from_its_json():
    result = json.loads((ROOT / "benchmarks" / "results_bem_test_refined.json").read_text())
    assert _module("bem_test_refined").render(result) in (ROOT / "README.md").read_text()
