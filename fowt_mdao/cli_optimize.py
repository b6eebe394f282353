"""``fowt-mdao`` optimisation commands: the mooring-cost problem of Sec. 5, co-design, verification reports."""

import argparse
import logging
from pathlib import Path

from fowt_mdao.config import InputError
from fowt_mdao.registry import MODEL_NAMES

log = logging.getLogger("fowt_mdao")
DEFAULT_REPORT = "docs/mooring_optimization.md"


def is_codesign(path: str) -> bool:
    """Whether an optimisation file is a co-design file (``kind: codesign``); a broken file is not."""
    import yaml

    try:
        doc = yaml.safe_load(Path(path).read_text())
    except (OSError, yaml.YAMLError):
        return False  # the optimisation loader names the problem
    return isinstance(doc, dict) and doc.get("kind") == "codesign"


def _cmd_codesign(args) -> int:
    from fowt_mdao.optimize.codesign_run import optimize_codesign

    r = optimize_codesign(args.config, args.out, model=args.model, cache_dir=args.cache_dir, echo=log.info)
    for label in ("initial", "final"):
        p = r[label]
        worst = max((v["value"], k) for k, v in p["constraints"].items() if k.endswith("_utilisation"))
        c = p["cost_usd"]
        log.info(
            f"  {label:7s}: cost ${c['total']:,.0f} (hull ${c['hull_steel']:,.0f}, ballast ${c['ballast']:,.0f}, "
            f"lines ${c['mooring_lines']:,.0f}); draft {p['design_variables']['draft_m']:.2f} m; "
            f"largest utilisation {worst[1]} {worst[0]:.3f}"
        )
    log.info(
        f"  {r['driver']}: success {r['success']} ({r['message']}); {r['iterations']} iterations, "
        f"{r['model_evaluations']} evaluations ({r['failed_evaluations']} failed), {r['wall_time_s']:.1f} s"
    )
    log.info(f"written {args.out}/optimization.json")
    return 0


def _codesign_report(args, results: dict[str, Path]) -> int:
    from fowt_mdao.optimize.codesign_verify import verify_codesign

    if len(results) != 1:
        raise InputError("--result", "result", list(results), "one LABEL=PATH: the co-design's optimization.json")
    out = Path(args.out if args.out != DEFAULT_REPORT else "docs/codesign_verification.md")
    table = verify_codesign(args.config, next(iter(results.values())), out, cache_dir=args.cache_dir)
    for label, row in table.items():
        worst = max((v["value"], k) for k, v in row["verified"]["constraints"].items())
        log.info(f"  {label}: verified largest utilisation {worst[1]} {worst[0]:.3f}")
    log.info(f"written {out}")
    return 0


def _cmd_optimize(args) -> int:
    from fowt_mdao.optimize.run import optimize

    log.info(f"fowt-mdao optimize {args.config} (model {args.model or 'from the file'})")
    if is_codesign(args.config):
        return _cmd_codesign(args)
    r = optimize(args.config, args.out, model=args.model, cache_dir=args.cache_dir, echo=log.info)
    for label in ("initial", "final"):
        p = r[label]
        dv = ", ".join(f"{k} {v:.4g}" for k, v in p["design_variables"].items())
        c = p["constraints"]
        log.info(
            f"  {label:7s}: cost ${p['cost_usd']:,.0f}; {dv}; offset {c['max_offset_m']['value']:.2f} "
            f"(<= {c['max_offset_m']['limit']:.2f}) m; tension std {c['tension_std_kN']['value']:.1f} "
            f"(<= {c['tension_std_kN']['limit']:.1f}) kN"
        )
    log.info(
        f"  {r['driver']}: success {r['success']} ({r['message']}); {r['iterations']} iterations, "
        f"{r['model_evaluations']} evaluations ({r['failed_evaluations']} failed), {r['wall_time_s']:.1f} s"
    )
    log.info(f"written {args.out}/optimization.json")
    return 0


def _cmd_optimize_report(args) -> int:
    from fowt_mdao.optimize.verify import verify_optima

    results = {}
    for item in args.result:
        label, sep, path = item.partition("=")
        if not sep or not Path(path).is_file():
            raise InputError("--result", "result", item, "must be LABEL=PATH to an existing optimization.json")
        results[label] = Path(path)
    if is_codesign(args.config):
        return _codesign_report(args, results)
    table = verify_optima(args.config, results, Path(args.out), cache_dir=args.cache_dir)
    for label, row in table.items():
        log.info(
            f"  {label}: cost ${row['cost_usd']:,.0f}, offset {row['max_offset_m']:.2f} m, tension std "
            f"MoorDyn {row['tension_std_kN']['moordyn']:.1f} kN (limit {row['limits']['tension_std_kN']:.1f})"
        )
    log.info(f"written {args.out}")
    return 0


def add_optimization_parsers(sub: argparse._SubParsersAction) -> None:
    """Register the optimisation subcommands."""
    o = sub.add_parser("optimize", help="IPOPT: the mooring cost of Sec. 5, or a co-design file (kind: codesign)")
    o.add_argument("config")
    o.add_argument("--model", default=None, choices=MODEL_NAMES, help="default: the file's model")
    o.add_argument("--out", default="results/optimization")
    o.set_defaults(func=_cmd_optimize)
    orp = sub.add_parser("optimize-report", help="verify optima with Capytaine + MoorDyn (like Table 17)")
    orp.add_argument("config")
    orp.add_argument("--result", action="append", required=True, metavar="LABEL=optimization.json")
    orp.add_argument("--out", default=DEFAULT_REPORT, help="(a co-design: docs/codesign_verification.md)")
    orp.set_defaults(func=_cmd_optimize_report)
