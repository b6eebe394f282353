"""Loading and checking a co-design file (paths, cases, hull stations, wall thickness, bounds)."""

from pathlib import Path

import numpy as np

from fowt_mdao.config.codesign_schema import CodesignFile
from fowt_mdao.config.errors import InputError
from fowt_mdao.config.loader import _parse, load_design, load_dlc
from fowt_mdao.config.optimization import named_files
from fowt_mdao.config.schema import Design


def load_codesign(path: str | Path) -> tuple[CodesignFile, Design, object]:
    """Read and validate a co-design file and the design and load-case files it names."""
    path = Path(path)
    cfg = _parse(path, CodesignFile)
    files = named_files(path, cfg)
    design, dlc = load_design(files["design"]), load_dlc(files["cases"])
    unknown = [c for c in cfg.case_ids or [] if c not in dlc.cases]
    if unknown:
        raise InputError(path, "case_ids", unknown, f"cases of {files['cases']} ({', '.join(dlc.cases)})")
    hull = design.platform.hull
    n = len(hull.radii_m)
    if not np.allclose(hull.stations_z_m, np.linspace(-hull.draft_m, 0.0, n), atol=1e-9):
        raise InputError(
            files["design"], "platform.hull.stations_z_m", hull.stations_z_m, "equal spacing keel to waterline"
        )
    wall = cfg.hull.wall_thickness_m
    if isinstance(wall, list) and len(wall) != n + 1:
        raise InputError(
            path, "hull.wall_thickness_m", wall, f"one value or {n + 1} (the stations and the freeboard top)"
        )
    for name, b in [*cfg.design_variables.mooring, *cfg.design_variables.hull]:
        if not b.lower < b.upper:
            raise InputError(path, f"design_variables.{name}", [b.lower, b.upper], "lower must be below upper")
    return cfg.model_copy(update={"design": str(files["design"]), "cases": str(files["cases"])}), design, dlc
