"""Loading and checking the optimisation file (paths, case, bounds against the initial design)."""

from pathlib import Path

from fowt_mdao.config.errors import InputError
from fowt_mdao.config.loader import _parse, load_cases, load_design
from fowt_mdao.config.optimization_schema import OptimizationFile
from fowt_mdao.config.schema import CasesFile, Design


def named_files(path: Path, doc) -> dict[str, Path]:
    """The ``design`` and ``cases`` files an optimisation file names, relative to it (InputError if missing)."""
    files = {}
    for key in ("design", "cases"):
        target = (path.parent / getattr(doc, key)).resolve()
        if not target.is_file():
            raise InputError(path, key, getattr(doc, key), f"file not found ({target})")
        files[key] = target
    return files


def load_optimization(path: str | Path) -> tuple[OptimizationFile, Design, CasesFile]:
    """Read and validate an optimisation file and the design and cases files it names."""
    path = Path(path)
    opt = _parse(path, OptimizationFile)
    files = named_files(path, opt)
    design, cases = load_design(files["design"]), load_cases(files["cases"])
    if opt.case not in cases.cases:
        raise InputError(path, "case", opt.case, f"not a case of {files['cases']} ({', '.join(cases.cases)})")
    if not (cases.cases[opt.case].has_wind or cases.cases[opt.case].has_waves):
        raise InputError(path, "case", opt.case, "needs waves or wind")
    for name, b in opt.design_variables:
        if not b.lower < b.upper:
            raise InputError(path, f"design_variables.{name}", [b.lower, b.upper], "lower must be below upper")
    return opt.model_copy(update={"design": str(files["design"]), "cases": str(files["cases"])}), design, cases
