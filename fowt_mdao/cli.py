"""``fowt-mdao`` command line: parse, call a workflow, print. Exit codes: 0 ok, 2 bad input, 3 physics."""

import argparse
import logging
import os
import sys
import warnings
from pathlib import Path

# The command line only writes figures to files. Naming matplotlib's file backend (unless the user
# named one) also spares every command the pyplot import that OpenMDAO's driver imports trigger
# when they ask matplotlib for its backend. The library itself leaves the backend alone.
os.environ.setdefault("MPLBACKEND", "Agg")

from fowt_mdao.adapters import MissingDependencyError
from fowt_mdao.cli_optimize import add_optimization_parsers
from fowt_mdao.cli_surrogates import PARALLEL_SURROGATE_COMMANDS, add_surrogate_parsers
from fowt_mdao.config import InputError
from fowt_mdao.parallel import launched_size, serial_only, world
from fowt_mdao.physics.physics_errors import PhysicsError
from fowt_mdao.registry import HYDRO_SOLVER_NAMES, MODEL_NAMES, MOORING_LOADS_NAMES

log = logging.getLogger("fowt_mdao")


class _OutputHandler(logging.StreamHandler):
    """Messages to standard output; a reader that stopped reading (``| head``) silences the rest."""

    def handleError(self, record: logging.LogRecord) -> None:  # noqa: N802 - logging's name
        if isinstance(sys.exc_info()[1], BrokenPipeError):
            self.setStream(open(os.devnull, "w"))  # noqa: SIM115 - lives as long as the handler
            return
        super().handleError(record)


def _table(summary: dict) -> str:
    def num(v, fmt):
        return format(v, fmt) if v is not None else "-"

    head = (
        f"{'case':>5} {'Hs':>5} {'Tp':>6} {'U':>5} | {'surge mean/std [m]':>18} | {'pitch mean/std [deg]':>20} | "
        f"{'T_fair mean/std [kN]':>20} | {'My mean/std [MNm]':>18} | {'acc std':>7} | {'t [s]':>5}"
    )
    rows = [head]
    for cid, c in summary["cases"].items():
        e, m, s = c["environment"], c["mean"], c["std"]
        t = summary["timing_s"]["per_case"].get(cid) or 0.0
        rows.append(
            f"{cid:>5} {num(e['hs_m'], '5.2f')} {num(e['tp_s'], '6.2f')} {num(e['wind_speed_m_s'], '5.1f')} | "
            f"{m['surge_m']:9.3f}{s['surge_m']:9.3f} | {m['pitch_deg']:10.3f}{s['pitch_deg']:10.3f} | "
            f"{m['fairlead_tension_kN']:10.1f}{s['fairlead_tension_kN']:10.2f} | "
            f"{m['tower_base_my_MNm']:9.2f}{s['tower_base_my_MNm']:9.2f} | {s['nacelle_acc_ms2']:7.4f} | {t:5.2f}"
        )
    return "\n".join(rows)


def _cmd_run(args) -> int:
    from fowt_mdao.workflows import run_cases

    if world().root:  # under mpiexec the other ranks print their progress only
        log.info(f"fowt-mdao run {args.cases} (design {args.design}, model {args.model})")
    summary = run_cases(
        args.cases,
        args.design,
        args.out,
        model=args.model,
        cache_dir=args.cache_dir,
        plots=args.plots,
        echo=log.info,
        record=args.record,
        save_timeseries=args.save_timeseries,
    )
    if summary is None:
        return 0
    log.info(_table(summary))
    log.info(f"total {summary['timing_s']['total']:.2f} s; results in {args.out}/summary.json")
    if not (args.plots or args.save_timeseries):
        log.info("time series: not saved (use --save-timeseries for timeseries_<case>.csv)")
    log.info(_figures_hint(args.out, args.plots))
    return 0


def _figures_hint(out: str, drawn: bool) -> str:
    if drawn:
        return f"figures (PNG) in {out}/"
    return f"figures: not drawn (use --plots, or later `fowt-mdao plot {out}`)"


def _cmd_plot(args) -> int:
    from fowt_mdao.io.result_plots import plot_results

    folder = Path(args.results)
    written = plot_results(folder)
    log.info(f"{len(written)} figures written in {args.results}/")
    if (folder / "summary.json").is_file() and not list(folder.glob("timeseries_*.csv")):
        log.info("no time-series figures: the run saved no time series (run ... --save-timeseries)")
    return 0


def _cmd_hydro(args) -> int:
    from fowt_mdao.io.files import write_json
    from fowt_mdao.io.netcdf import hydro_dataset, write_netcdf
    from fowt_mdao.workflows import hydro_report

    report = hydro_report(args.design, solver=args.solver, cache_dir=args.cache_dir)
    write_json(Path(args.out), report)
    write_netcdf(Path(args.out).with_suffix(".nc"), hydro_dataset(report))
    hs, nf = report["hydrostatics"], report["natural_frequencies_hz"]
    log.info(
        f"V = {hs['displaced_volume_m3']:.1f} m3, CB = {hs['cb_z_m']:.2f} m, C33 = {hs['c33_N_per_m']:.4g} N/m, "
        f"C55 = {hs['c55_total_Nm_per_rad']:.4g} N m/rad"
    )
    log.info("natural frequencies [Hz]: " + ", ".join(f"{k} {v:.4f}" for k, v in nf.items()))
    log.info(f"written {args.out} and {Path(args.out).with_suffix('.nc')}")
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
    log.info(f"written {args.out} (model {args.model}, one example wave case)")
    return 0


def _cmd_evaluate(args) -> int:
    from fowt_mdao.workflows.evaluate import evaluate

    if world().root:
        log.info(f"fowt-mdao evaluate {args.design} (load cases {args.dlc}, model {args.model})")
    r = evaluate(
        args.design,
        args.dlc,
        args.out,
        model=args.model,
        save_timeseries=args.save_timeseries,
        cache_dir=args.cache_dir,
        plots=args.plots,
        echo=log.info,
        record=args.record,
    )
    if r is None:
        return 0
    for loc, f in r["fatigue"].items():
        spec = ", ".join(f"{k} {v:.3g}" for k, v in f["spectral"].items())
        log.info(
            f"  {loc:10s} lifetime damage {f['damage_lifetime']:.4g} (rainflow; spectral: {spec}); "
            f"DEL {f['del']['value']:.4g} {f['del']['units']} (m = {f['del']['m']:g})"
        )
    u, sv = r["ultimate"], r["serviceability"]
    log.info(
        f"  ultimate: max offset {u['max_offset_m']['value']:.2f} m, max fairlead tension "
        f"{u['max_fairlead_tension_kN']['value']:.0f} kN, max My {u['max_tower_base_my_MNm']['value']:.1f} MN m"
    )
    log.info(
        f"  serviceability: max nacelle acc. {sv['max_nacelle_acc_ms2']['value']:.3f} m/s2 "
        f"(case {sv['max_nacelle_acc_ms2']['case']}), max pitch {sv['max_pitch_deg']['value']:.2f} deg"
    )
    log.info(f"total {r['timing_s']['total']:.2f} s; results in {args.out}/evaluation.json")
    if args.plots or args.save_timeseries:
        log.info(_figures_hint(args.out, args.plots))
    return 0


def _cmd_mooring_tension(args) -> int:
    from fowt_mdao.workflows.tension_records import mooring_tension

    cols = mooring_tension(args.motion, args.design, args.method, args.out)
    t = cols["tension_kN"]
    log.info(
        f"{args.method}: most loaded fairlead (line {cols['line'] + 1}) tension mean {t.mean():.1f} kN, "
        f"std {t.std():.2f} kN; written {args.out}"
    )
    return 0


def _cmd_import_raft(args) -> int:
    from fowt_mdao.workflows.raft import import_raft

    log.info(f"fowt-mdao import-raft {args.raft} -> {args.out}")
    written = import_raft(args.raft, args.out, aero_table=args.aero_table, echo=log.info)
    log.info("wrote " + ", ".join(str(p) for p in written.values()))
    return 0


def _cmd_export_raft(args) -> int:
    from fowt_mdao.workflows.raft import export_raft

    log.info(f"fowt-mdao export-raft {args.design} -> {args.out}")
    export_raft(args.design, args.out, cases_path=args.cases, echo=log.info)
    log.info(f"wrote {args.out}")
    return 0


def _cmd_schema(args) -> int:
    import json

    from fowt_mdao.config.published import all_reference_markdown, json_schema, reference_markdown

    if args.kind == "all":
        if not args.markdown:
            raise InputError("<command line>", "kind", "all", "all needs --markdown (JSON Schema: one kind at a time)")
        print(all_reference_markdown())
    elif args.markdown:
        print(reference_markdown(args.kind))
    else:
        print(json.dumps(json_schema(args.kind), indent=2))
    return 0


def _cmd_aero_precompute(args) -> int:
    from fowt_mdao.config import load_rotor
    from fowt_mdao.io.aero_table_file import provenance
    from fowt_mdao.workflows.aero_precompute import precompute

    rotor = load_rotor(args.rotor)
    wind = tuple(float(v) for v in args.wind.split(",")) if args.wind else None
    extra = {"wind": wind} if wind else {}
    table = precompute(
        rotor,
        Path(args.out),
        Path(args.work),
        args.hub_height,
        duration=args.duration,
        dt=args.dt,
        seed=args.seed,
        n_grid=args.n_grid,
        operating_point=args.operating_point,
        **extra,
    )
    log.info(
        f"written {args.out}: {table.wind_speed.size} wind speeds x {table.turbulence_intensity.size} TI x "
        f"{table.inclination_deg.size} inclinations, {table.thrust_fft.shape[-1]} Fourier bins"
    )
    prov = provenance(table)
    solved = [f"{u:g}" for u, s in zip(table.wind_speed, prov["operating_point_source"]) if s == "solved"]
    if prov["operating_point"] == "table" and solved:
        where = ", ".join(solved)
        log.info(f"operating point: solved CCBlade schedule at {where} m/s (outside the rotor file's table)")
    return 0


def _version() -> str:
    import importlib.metadata

    return importlib.metadata.version("fowt_mdao")


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``fowt-mdao``."""
    p = argparse.ArgumentParser(prog="fowt-mdao", description=__doc__)
    p.add_argument("--version", action="version", version=f"%(prog)s {_version()}")
    loud = p.add_mutually_exclusive_group()
    loud.add_argument("-v", "--verbose", action="store_true", help="also print debug messages")
    loud.add_argument("-q", "--quiet", action="store_true", help="print warnings and errors only")
    p.add_argument(
        "--cache-dir", default=None, help="BEM cache folder (default $FOWT_MDAO_CACHE or ~/.cache/fowt_mdao)"
    )
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="run the cases of a cases file")
    r.add_argument("cases")
    r.add_argument("--design", default="inputs/oc3_reference.yaml")
    r.add_argument("--model", default=None, choices=MODEL_NAMES, help="default: the design file's model")
    r.add_argument("--out", default="results/run")
    r.add_argument("--save-timeseries", action="store_true", help="write each case's 1 h time series as CSV")
    r.add_argument("--plots", action="store_true", help="also draw the figures (saves the time series)")
    r.add_argument("--record", action="store_true", help="OpenMDAO recorder of the final case: OUT/cases.sql")
    r.set_defaults(func=_cmd_run)
    pl = sub.add_parser("plot", help="draw the figures of a run or evaluate results folder from its files")
    pl.add_argument("results", help="folder with summary.json (run) or evaluation.json (evaluate)")
    pl.set_defaults(func=_cmd_plot)
    h = sub.add_parser("hydro", help="hydrostatics, natural frequencies and BEM coefficients")
    h.add_argument("design")
    h.add_argument("--solver", default=None, choices=HYDRO_SOLVER_NAMES)
    h.add_argument("--out", required=True)
    h.set_defaults(func=_cmd_hydro)
    n = sub.add_parser("n2", help="OpenMDAO n2 diagram of the model")
    n.add_argument("design")
    n.add_argument("--model", default=None, choices=MODEL_NAMES, help="default: the design file's model")
    n.add_argument("--out", default="n2.html")
    n.set_defaults(func=_cmd_n2)
    e = sub.add_parser("evaluate", help="fatigue, ultimate and serviceability over design load cases")
    e.add_argument("design")
    e.add_argument("--dlc", default="cases/design_load_cases.yaml")
    e.add_argument("--model", default=None, choices=MODEL_NAMES, help="default: the design file's model")
    e.add_argument("--out", default="results/evaluation")
    e.add_argument("--save-timeseries", action="store_true", help="write each case's time series as CSV")
    e.add_argument("--plots", action="store_true", help="also draw the fatigue figures (saves the time series)")
    e.add_argument("--record", action="store_true", help="OpenMDAO recorder of the final case: OUT/cases.sql")
    e.set_defaults(func=_cmd_evaluate)
    add_optimization_parsers(sub)
    m = sub.add_parser("mooring-tension", help="most loaded line's fairlead loads for a motion record (CSV)")
    m.add_argument("motion", help="CSV with time_s, surge_m, heave_m, pitch_deg")
    m.add_argument("--design", default="inputs/oc3_reference.yaml")
    m.add_argument("--method", default="quasi-static", choices=MOORING_LOADS_NAMES)
    m.add_argument("--out", required=True)
    m.set_defaults(func=_cmd_mooring_tension)
    add_surrogate_parsers(sub)
    sc = sub.add_parser("schema", help="JSON Schema of an input file (a description and a unit on every field)")
    sc.add_argument("kind", choices=["design", "cases", "rotor", "dlc", "optimization", "codesign", "all"])
    sc.add_argument("--markdown", action="store_true", help="the README's reference table instead")
    sc.set_defaults(func=_cmd_schema)
    r = sub.add_parser("import-raft", help="a RAFT design file as our design, rotor and cases YAML")
    r.add_argument("raft", help="RAFT 2.0 design YAML (one vertical spar, catenary lines)")
    r.add_argument("--out", required=True, help="folder for design.yaml, rotor.yaml, cases.yaml")
    r.add_argument("--aero-table", default=None, help="shipped table name or .npz for the rotor (default: to build)")
    r.set_defaults(func=_cmd_import_raft)
    x = sub.add_parser("export-raft", help="a design (and its cases) as a RAFT 2.0 input file")
    x.add_argument("design")
    x.add_argument("--cases", default=None, help="cases file to include as RAFT's cases table")
    x.add_argument("--out", required=True, help="RAFT YAML to write")
    x.set_defaults(func=_cmd_export_raft)
    a = sub.add_parser("aero-precompute", help="precompute the rotor aero table (CCBlade + pyconturb)")
    a.add_argument("--rotor", default="inputs/nrel5mw_rotor.yaml")
    a.add_argument("--hub-height", type=float, default=90.0)
    a.add_argument("--out", default="fowt_mdao/data/aero_nrel5mw.npz")
    a.add_argument("--work", default="results/aero_work", help="shard folder (resumable)")
    a.add_argument("--wind", default=None, help="comma-separated mean wind speeds (default 3-25 m/s)")
    a.add_argument("--duration", type=float, default=3600.0)
    a.add_argument("--dt", type=float, default=0.25)
    a.add_argument("--seed", type=int, default=1)
    a.add_argument("--n-grid", type=int, default=7)
    op_help = "rotor speed and pitch: the rotor file's table or the solved CCBlade schedule (default: the file's)"
    a.add_argument("--operating-point", choices=["table", "solved"], default=None, help=op_help)
    a.set_defaults(func=_cmd_aero_precompute)
    return p


def main(argv: list[str] | None = None) -> int:
    """Entry point; returns the exit code."""
    args = build_parser().parse_args(argv)
    if args.func not in _PARALLEL_COMMANDS and serial_only():
        return 0  # under mpiexec, commands without parallel work run on rank 0 alone
    logging.getLogger("capytaine").setLevel(logging.ERROR)
    warnings.filterwarnings("ignore", module="openmdao")
    handler = _OutputHandler(sys.stdout)  # the stream of this call (tests capture it)
    handler.setFormatter(logging.Formatter("%(message)s"))
    log.addHandler(handler)
    log.setLevel(logging.DEBUG if args.verbose else logging.WARNING if args.quiet else logging.INFO)
    log.propagate = False
    _skip_report_plugins()
    _no_mpi_probe()
    try:
        return args.func(args)
    except InputError as exc:
        return _fail(exc, f"error: {exc}", 2)
    except PhysicsError as exc:
        return _fail(exc, f"physics failure ({type(exc).__name__}): {exc}", 3)
    except MissingDependencyError as exc:
        return _fail(exc, f"error: {exc}", 2)
    except BrokenPipeError:  # the reader stopped reading (``| head``): the rest of the output is not wanted
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
    finally:
        log.removeHandler(handler)


def _skip_report_plugins() -> None:
    """Mark OpenMDAO's report plugins as loaded: every problem a command builds has ``reports=False``.

    ``Problem()`` otherwise imports each plugin once per process, and the optimisation report's
    import of matplotlib costs about 0.36 s of a command's start-up. The flag is OpenMDAO's own
    once-per-process guard; a library user's problems are left alone.
    """
    from openmdao.utils import reports_system

    reports_system._plugins_loaded = True


def _no_mpi_probe() -> None:
    """Outside ``mpiexec``, tell OpenMDAO that there is no MPI (``OPENMDAO_USE_MPI=0``, unless the user set it).

    Its ``Problem()`` otherwise imports mpi4py, where installed, to look for a communicator: 0.14 s
    of a serial command's start-up. Under ``mpiexec`` the commands give their problems a
    communicator of their own (:mod:`fowt_mdao.parallel`).
    """
    if launched_size() <= 1:
        os.environ.setdefault("OPENMDAO_USE_MPI", "0")


_PARALLEL_COMMANDS = {_cmd_run, _cmd_evaluate, *PARALLEL_SURROGATE_COMMANDS}


def _fail(exc: Exception, message: str, code: int) -> int:
    """Print ``message`` on stderr, unless ``exc`` stands for another MPI rank's failure (that rank prints it)."""
    if getattr(exc, "from_rank", None) is None:
        print(message, file=sys.stderr)
    return code


if __name__ == "__main__":
    sys.exit(main())
