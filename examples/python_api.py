"""The Python API in one script: inputs, the C1 problem, its results, the same case in C2, the n2 diagram.

Run from the repository root: ``.venv/bin/python examples/python_api.py [OUT_DIR]``. The first run
solves the reference spar's BEM with Capytaine (about 30 s) and caches it; later runs take seconds.
"""

import sys
from pathlib import Path

import openmdao.api as om

from fowt_mdao import api

ROOT = Path(__file__).resolve().parents[1]


def main(out: Path, cache_dir: Path | None = None) -> dict:
    """Run the rated case 3.2 with C1 on the reference design and with C2 on its nine-radius twin.

    ``cache_dir``: the BEM cache folder (default ``$FOWT_MDAO_CACHE`` or ``~/.cache/fowt_mdao``).
    """
    out.mkdir(parents=True, exist_ok=True)
    design = api.load_design(ROOT / "inputs" / "oc3_reference.yaml")  # validated, units in the keys
    cases = api.load_cases(ROOT / "cases" / "verification.yaml")
    case = cases.cases["3.2"]

    # a set-up om.Problem holding the design's values
    c1 = api.build_problem(design, cases, ["3.2"], model="C1", cache_dir=cache_dir)
    api.run_model_named(c1)  # a failure is raised as its named physics error (api.PhysicsError)
    surge = c1.get_val("cases.case_3_2.surge_ts", units="m")  # 1 h record at 0.05 s
    tension = c1.get_val("cases.case_3_2.fairlead_tension_ts", units="kN")  # the most loaded line's
    stats = api.case_statistics(c1, "3.2", case)  # the case's entry of summary.json
    print(f"C1: surge mean {surge.mean():.2f} m, std {surge.std():.3f} m; fairlead tension std {tension.std():.1f} kN")
    line, my_std = stats["loaded_line"]["number"], stats["std"]["tower_base_my_MNm"]
    print(f"    most loaded line {line}, tower-base My std {my_std:.2f} MN m")

    nine = api.load_design(ROOT / "inputs" / "oc3_9radii.yaml")  # the BEM surrogate's parametrisation
    c2 = api.build_problem(nine, cases, ["3.2"], model="C2", cache_dir=cache_dir)  # BEM and mooring surrogates
    api.run_model_named(c2)
    c2_stats = api.case_statistics(c2, "3.2", case)
    print(
        f"C2: surge std {c2_stats['std']['surge_m']:.3f} m, tension std {c2_stats['std']['fairlead_tension_kN']:.1f} kN"
    )

    om.n2(c2, outfile=str(out / "n2_c2.html"), show_browser=False, display_in_notebook=False)
    return {"C1": stats, "C2": c2_stats}


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "results" / "api_example")
