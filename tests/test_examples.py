"""The example scripts run and give what they print (the documented Python API)."""

import importlib.util
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]


def test_python_api_example(tmp_path, cache_dir, hydro_problem):
    """examples/python_api.py: C1 on the reference design and C2 on its nine-radius twin, case 3.2, and an n2."""
    spec = importlib.util.spec_from_file_location("python_api", ROOT / "examples" / "python_api.py")
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    result = example.main(tmp_path, cache_dir)  # the session's BEM cache (hydro_problem fills it)
    c1, c2 = result["C1"], result["C2"]
    assert c1["loaded_line"]["number"] == 2 and set(c1["std"]) >= {"surge_m", "fairlead_tension_kN"}
    # the same rated case on the same spar: C2's surrogates stay close to C1 (measured -0.10 % and
    # +0.33 %: the mooring surrogate adds the line's dynamics to C1's quasi-static tension), held
    # at twice that
    assert np.isclose(c2["std"]["surge_m"], c1["std"]["surge_m"], rtol=2e-3)
    assert np.isclose(c2["std"]["fairlead_tension_kN"], c1["std"]["fairlead_tension_kN"], rtol=6.6e-3)
    assert (tmp_path / "n2_c2.html").stat().st_size > 10_000
