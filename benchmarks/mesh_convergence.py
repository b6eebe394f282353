"""Capytaine mesh convergence: A_inf and the heave and pitch RAOs against panel size and sector count.

Three hulls: the OC3 reference and two hulls of the Table 5 lattice (``LATTICE_HULLS``). A lattice
hull floats by the BEM dataset's rule (platform mass = rho V - turbine - mooring vertical load / g,
``datasets/bem_dataset.yaml``); its CG depth and radius of gyration are the reference's scaled
with the draft, an assumption of this study only. Every mesh of the grid ``PANEL_SIZES_M`` x
``SECTORS`` solves the design's 40 BEM frequencies, and the C1 chain then runs one sea state
(Hs 2 m, Tp 10 s, waves only) to the RAOs on the response band, with the design's drag
linearisation and damping. The finest mesh (1.25 m panels, 192 sectors) is the reference; a mesh's
error is max |RAO - RAO_ref| / max |RAO_ref| over the band, per DOF, and |A_inf - A_inf,ref| /
|A_inf,ref| per diagonal term. Run ``.venv/bin/python benchmarks/mesh_convergence.py`` (about 15
minutes); it writes ``benchmarks/results_mesh_convergence.json`` and ``docs/mesh_convergence.md``
(``--render``: the markdown again from the saved JSON).
Not a test.
"""

import os

for _var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"  # one core, set before numpy loads

import json  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
import yaml  # noqa: E402

from fowt_mdao.adapters.capytaine_bem import mesh_spec, panel_size_for  # noqa: E402
from fowt_mdao.config import load_bem_dataset_config, load_cases, load_design  # noqa: E402
from fowt_mdao.model import build_problem  # noqa: E402
from fowt_mdao.physics.spar_geometry import make_profile  # noqa: E402
from fowt_mdao.surrogates.bem_dataset import design_features  # noqa: E402
from fowt_mdao.workflows import run_model_named  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
PANEL_SIZES_M = (2.5, 1.75, 1.25)  # larger sizes give the 2.5 m mesh: lambda_min / 4 = 2.46 m at 2.5 rad/s caps them
SECTORS = (32, 64, 96, 128, 192)
LATTICE_HULLS = {  # draft [m], nine radii keel to waterline [m], on the Table 5 lattice
    "lattice A (draft 95 m)": (95.0, [8.0, 8.0, 8.0, 7.0, 7.0, 6.0, 5.0, 4.0, 4.0]),
    "lattice B (draft 110 m)": (110.0, [6.0, 6.0, 6.0, 6.0, 5.0, 5.0, 5.0, 4.0, 3.0]),
}
SEA_STATE = {"hs_m": 2.0, "tp_s": 10.0}
TOLERANCE = 0.01  # "within 1 % of the converged RAOs"


def hulls() -> dict:
    """Name -> Design: the reference and the lattice hulls with their floating mass and scaled CG and inertia."""
    ref = load_design(ROOT / "inputs" / "oc3_reference.yaml")
    cfg = load_bem_dataset_config(ROOT / "datasets" / "bem_dataset.yaml")
    plat, draft0 = ref.platform, ref.platform.hull.draft_m
    gyration2 = plat.pitch_inertia_cg_kg_m2 / plat.mass_kg
    out = {"OC3 reference": ref}
    for name, (draft, radii) in LATTICE_HULLS.items():
        mass, _ = design_features(cfg, draft, np.array(radii))
        scale = draft / draft0
        hull = plat.hull.model_copy(
            update={"draft_m": draft, "radii_m": radii, "stations_z_m": list(np.linspace(-draft, 0.0, len(radii)))}
        )
        platform = plat.model_copy(
            update={
                "hull": hull,
                "mass_kg": mass,
                "cg_z_m": plat.cg_z_m * scale,
                "pitch_inertia_cg_kg_m2": mass * gyration2 * scale**2,
            }
        )
        out[name] = ref.model_copy(update={"platform": platform})
    return out


def with_mesh(design, panel: float, sectors: int):
    """The design with the BEM mesh settings replaced."""
    hydro = design.hydro.model_copy(update={"max_panel_size_m": panel, "n_azimuth": sectors})
    return design.model_copy(update={"hydro": hydro})


def n_panels(design) -> int:
    """Panels of the design's Capytaine mesh."""
    hull, env, h = design.platform.hull, design.environment, design.hydro
    profile = make_profile(np.array(hull.radii_m), hull.draft_m, np.array(hull.stations_z_m))
    panel = panel_size_for(max(h.omega_rad_s), env.water_depth_m, env.gravity_m_s2, h.max_panel_size_m)
    return mesh_spec(profile, panel, h.n_azimuth).n_panels


def solve(design, cases, cache: Path) -> dict:
    """BEM (timed) and the sea state's RAOs through the C1 chain."""
    prob = build_problem(design, cases, ["s"], model="C1", cache_dir=cache)
    t0 = time.perf_counter()
    run_model_named(prob)
    seconds = time.perf_counter() - t0
    get = lambda name: np.asarray(prob.get_val(name))  # noqa: E731
    raos = {d: get(f"cases.case_s.rao_{d}_re") + 1j * get(f"cases.case_s.rao_{d}_im") for d in ("heave", "pitch")}
    a_inf = {k: float(get(f"A{k}_inf")[0]) for k in ("11", "33", "55")}
    return {"raos": raos, "a_inf": a_inf, "seconds": seconds, "n_panels": n_panels(design)}


def study(cases, tmp: Path) -> dict:
    """Every hull on every mesh, errors against the finest."""
    results = {}
    for name, design in hulls().items():
        runs = {}
        for panel in PANEL_SIZES_M:
            for sectors in SECTORS:
                cache = tmp / f"{len(results)}_{panel}_{sectors}"
                runs[(panel, sectors)] = solve(with_mesh(design, panel, sectors), cases, cache)
                print(f"  {name}: {panel} m, {sectors} sectors: {runs[(panel, sectors)]['seconds']:.1f} s", flush=True)
        ref = runs[(min(PANEL_SIZES_M), max(SECTORS))]
        rows = []
        for (panel, sectors), r in runs.items():
            rao_err = {
                d: float(np.max(np.abs(r["raos"][d] - ref["raos"][d])) / np.max(np.abs(ref["raos"][d])))
                for d in r["raos"]
            }
            a_err = {k: abs(v - ref["a_inf"][k]) / abs(ref["a_inf"][k]) for k, v in r["a_inf"].items()}
            rows.append(
                {
                    "panel_m": panel,
                    "sectors": sectors,
                    "n_panels": r["n_panels"],
                    "solve_and_case_s": r["seconds"],
                    "rao_error": rao_err,
                    "a_inf_error": a_err,
                    "within_tolerance": max(rao_err.values()) <= TOLERANCE,
                }
            )
        ok = [row for row in rows if row["within_tolerance"]]
        cheapest = min(ok, key=lambda row: row["n_panels"])
        results[name] = {"rows": rows, "cheapest_within_tolerance": cheapest}
    return results


def sector_extrapolation(rows: list[dict], panel: float) -> dict:
    """First-order fit of the error in the sector count n at one panel size: e(n) = C (1/n - 1/n_ref).

    With C from a least-squares fit over the meshes coarser than the reference, C / n estimates a
    mesh's error against n -> infinity (the reference's own: C / n_ref).
    """
    n_ref = max(SECTORS)
    sub = [r for r in rows if r["panel_m"] == panel and r["sectors"] < n_ref]
    x = np.array([1.0 / r["sectors"] - 1.0 / n_ref for r in sub])
    out = {}
    for name, key in (("pitch RAO", ("rao_error", "pitch")), ("A11∞", ("a_inf_error", "11"))):
        e = np.array([r[key[0]][key[1]] for r in sub])
        c = float(x @ e / (x @ x))
        out[name] = {"C": c, "fit_residual": float(np.max(np.abs(e - c * x))), "error_at": {n: c / n for n in SECTORS}}
    return out


def render(results: dict) -> str:
    """The markdown report."""
    lines = [
        "# Capytaine mesh convergence",
        "",
        "Generated by `benchmarks/mesh_convergence.py` (method in its docstring). Error: max |RAO − RAO_ref| /",
        "max |RAO_ref| over the response band for a Hs 2 m, Tp 10 s sea state, and |A∞ − A∞,ref| / |A∞,ref|,",
        "against the finest mesh (1.25 m panels, 192 sectors). Time: BEM of 40 frequencies plus the case, one core.",
        "Panel sizes above 2.5 m give the 2.5 m mesh: the mesh rule caps the panel at a quarter of the shortest",
        "wavelength, 2.46 m at the grid's 2.5 rad/s.",
        "",
    ]
    for name, res in results.items():
        c = res["cheapest_within_tolerance"]
        lines += [
            f"## {name}",
            "",
            "| panel [m] | sectors | panels | time [s] | heave RAO | pitch RAO | A11∞ | A33∞ | A55∞ |",
            "|---|---|---|---|---|---|---|---|---|",
        ]
        for row in res["rows"]:
            e, a = row["rao_error"], row["a_inf_error"]
            lines.append(
                f"| {row['panel_m']:g} | {row['sectors']} | {row['n_panels']} | {row['solve_and_case_s']:.1f} | "
                f"{e['heave']:.2%} | {e['pitch']:.2%} | {a['11']:.2%} | {a['33']:.2%} | {a['55']:.2%} |"
            )
        fit = sector_extrapolation(res["rows"], min(PANEL_SIZES_M))
        lines += [
            "",
            f"Cheapest mesh within {TOLERANCE:.0%} of the finest: {c['panel_m']:g} m panels, "
            f"{c['sectors']} sectors ({c['n_panels']} panels, {c['solve_and_case_s']:.1f} s).",
            "",
            "The errors fall as 1/n in the sector count n (first order); the fit e = C (1/n − 1/192) at "
            f"{min(PANEL_SIZES_M):g} m panels puts each mesh's error against n → ∞ at C/n:",
            "",
            "| quantity | C | fit residual | " + " | ".join(f"{n} sectors" for n in SECTORS) + " |",
            "|---|---|---|" + "---|" * len(SECTORS),
        ]
        for name, f in fit.items():
            cells = " | ".join(f"{f['error_at'][n]:.1%}" for n in SECTORS)
            lines.append(f"| {name} | {f['C']:.3g} | {f['fit_residual']:.2%} | {cells} |")
        lines.append("")
    fits = {name: sector_extrapolation(res["rows"], min(PANEL_SIZES_M))["pitch RAO"] for name, res in results.items()}
    default = {name: f["error_at"][64] for name, f in fits.items()}
    needed = {name: int(np.ceil(f["C"] / TOLERANCE)) for name, f in fits.items()}
    at = lambda rows, panel, n: next(r for r in rows if r["panel_m"] == panel and r["sectors"] == n)  # noqa: E731
    coarse, n_ref = max(PANEL_SIZES_M), max(SECTORS)
    panel_effect = {
        d: max(at(res["rows"], coarse, n_ref)["rao_error"][d] for res in results.values()) for d in ("heave", "pitch")
    }
    slower = max(
        at(res["rows"], coarse, n_ref)["solve_and_case_s"] / at(res["rows"], coarse, 64)["solve_and_case_s"]
        for res in results.values()
    )
    lines += [
        "## Choice",
        "",
        f"Panel size matters little (at {n_ref} sectors the {coarse:g} m cap is within {panel_effect['heave']:.2%} "
        f"in heave and {panel_effect['pitch']:.2%} in pitch of {min(PANEL_SIZES_M):g} m);",
        "the sector count decides. Against the extrapolated limit the shipped 64 sectors are "
        + ", ".join(f"{v:.1%}" for v in default.values())
        + " off in the pitch RAO ("
        + ", ".join(default)
        + "); 1 % would need about "
        + ", ".join(str(v) for v in needed.values())
        + " sectors. The designs keep 64 sectors: the BEM surrogate is trained on Capytaine at that mesh, so",
        f"changing it means a new dataset, and a {n_ref}-sector solve takes up to {slower:.1f} times as long. "
        "The errors are",
        "those of the rotation-symmetric flat-panel mesh converging at first order in 1/n.",
        "",
    ]
    return "\n".join(lines)


def main() -> None:
    results_file = ROOT / "benchmarks" / "results_mesh_convergence.json"
    if "--render" in os.sys.argv:  # the markdown again from the saved results
        (ROOT / "docs" / "mesh_convergence.md").write_text(render(json.loads(results_file.read_text())))
        return
    doc = yaml.safe_load((ROOT / "cases" / "verification.yaml").read_text())
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        path = tmp / "cases.yaml"
        path.write_text(yaml.safe_dump({"name": "mesh study", "analysis": doc["analysis"], "cases": {"s": SEA_STATE}}))
        results = study(load_cases(path), tmp)
    out = {
        name: {"rows": res["rows"], "cheapest_within_tolerance": res["cheapest_within_tolerance"]}
        for name, res in results.items()
    }
    results_file.write_text(json.dumps(out, indent=2) + "\n")
    (ROOT / "docs" / "mesh_convergence.md").write_text(render(results))
    for name, res in results.items():
        c = res["cheapest_within_tolerance"]
        mesh = f"{c['panel_m']} m, {c['sectors']} sectors, {c['n_panels']} panels"
        print(f"{name}: cheapest within {TOLERANCE:.0%}: {mesh}")


if __name__ == "__main__":
    main()
