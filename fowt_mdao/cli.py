"""``fowt-mdao`` command line: parse, call a workflow, print. Exit codes: 0 ok, 2 bad input, 3 physics."""

import argparse
import logging
import sys
import warnings
from pathlib import Path

from fowt_mdao.adapters import MissingDependencyError
from fowt_mdao.config import InputError
from fowt_mdao.physics.errors import PhysicsError


def _table(summary: dict) -> str:
    rows = [
        f"{'case':>5} {'Hs [m]':>7} {'Tp [s]':>7} {'surge std [m]':>14} {'heave std [m]':>14} "
        f"{'pitch std [deg]':>16} {'nac. acc. std [m/s2]':>21} {'time [s]':>9}"
    ]
    for cid, c in summary["cases"].items():
        s = c["std"]
        t = summary["timing_s"]["per_case"].get(cid) or 0.0
        rows.append(
            f"{cid:>5} {c['environment']['hs_m']:7.2f} {c['environment']['tp_s']:7.2f} {s['surge_m']:14.4f} "
            f"{s['heave_m']:14.4f} {s['pitch_deg']:16.4f} {s['nacelle_acc_ms2']:21.4f} {t:9.2f}"
        )
    return "\n".join(rows)


def _cmd_run(args) -> int:
    from fowt_mdao.workflows import run_cases

    print(f"fowt-mdao run {args.cases} (design {args.design}, model {args.model})")
    summary = run_cases(args.cases, args.design, args.out, model=args.model, cache_dir=args.cache_dir)
    print(_table(summary))
    print(f"total {summary['timing_s']['total']:.2f} s; results in {args.out}/summary.json")
    return 0


def _cmd_hydro(args) -> int:
    from fowt_mdao.io.files import write_json
    from fowt_mdao.workflows import hydro_report

    report = hydro_report(args.design, solver=args.solver, cache_dir=args.cache_dir)
    write_json(Path(args.out), report)
    hs, nf = report["hydrostatics"], report["natural_frequencies_hz"]
    print(
        f"V = {hs['displaced_volume_m3']:.1f} m3, CB = {hs['cb_z_m']:.2f} m, C33 = {hs['c33_N_per_m']:.4g} N/m, "
        f"C55 = {hs['c55_total_Nm_per_rad']:.4g} N m/rad"
    )
    print("natural frequencies [Hz]: " + ", ".join(f"{k} {v:.4f}" for k, v in nf.items()))
    print(f"written {args.out}")
    return 0


def _cmd_n2(args) -> int:
    import openmdao.api as om

    from fowt_mdao.config import load_design
    from fowt_mdao.config.schema import CasesFile
    from fowt_mdao.model import build_problem

    design = load_design(args.design)
    example = CasesFile.model_validate({"name": "n2 example", "cases": {"example": {"hs_m": 2.0, "tp_s": 10.0}}})
    prob = build_problem(design, example, model=args.model, cache_dir=args.cache_dir)
    prob.final_setup()
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    om.n2(prob, outfile=args.out, show_browser=False, display_in_notebook=False)
    print(f"written {args.out} (model {args.model}, one example wave case)")
    return 0


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``fowt-mdao``."""
    p = argparse.ArgumentParser(prog="fowt-mdao", description=__doc__)
    p.add_argument(
        "--cache-dir", default=None, help="BEM cache folder (default $FOWT_MDAO_CACHE or ~/.cache/fowt_mdao)"
    )
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="run the cases of a cases file")
    r.add_argument("cases")
    r.add_argument("--design", default="inputs/oc3_reference.yaml")
    r.add_argument("--model", default="C1", choices=["C1"])
    r.add_argument("--out", default="results/run")
    r.set_defaults(func=_cmd_run)
    h = sub.add_parser("hydro", help="hydrostatics, natural frequencies and BEM coefficients")
    h.add_argument("design")
    h.add_argument("--solver", default=None, choices=["capytaine"])
    h.add_argument("--out", required=True)
    h.set_defaults(func=_cmd_hydro)
    n = sub.add_parser("n2", help="OpenMDAO n2 diagram of the model")
    n.add_argument("design")
    n.add_argument("--model", default="C1", choices=["C1"])
    n.add_argument("--out", default="n2.html")
    n.set_defaults(func=_cmd_n2)
    return p


def main(argv: list[str] | None = None) -> int:
    """Entry point; returns the exit code."""
    args = build_parser().parse_args(argv)
    logging.getLogger("capytaine").setLevel(logging.ERROR)
    warnings.filterwarnings("ignore", module="openmdao")
    try:
        return args.func(args)
    except InputError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except PhysicsError as exc:
        print(f"physics failure ({type(exc).__name__}): {exc}", file=sys.stderr)
        return 3
    except MissingDependencyError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
