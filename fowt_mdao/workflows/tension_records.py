"""``fowt-mdao mooring-tension``: fairlead loads of the most loaded line for any platform motion record."""

from pathlib import Path

import numpy as np

from fowt_mdao.adapters.mooring_table import FairleadLoads, MooringTable
from fowt_mdao.config import InputError, load_design
from fowt_mdao.io.files import write_csv
from fowt_mdao.options import mooring_layout
from fowt_mdao.physics.mooring import line_fairlead_motion, most_loaded_line
from fowt_mdao.registry import MOORING_LOADS_NAMES

COLUMNS = ("time_s", "surge_m", "heave_m", "pitch_deg")
METHODS = MOORING_LOADS_NAMES


def read_motion(path: Path) -> dict[str, np.ndarray]:
    """Motion CSV with columns time_s, surge_m, heave_m, pitch_deg (platform reference point)."""
    try:
        table = np.genfromtxt(path, delimiter=",", names=True)
    except (OSError, ValueError) as exc:
        raise InputError(path, "", str(path), f"cannot read the motion CSV ({exc})") from None
    names = table.dtype.names or ()
    missing = [c for c in COLUMNS if c not in names]
    if missing:
        raise InputError(path, "header", list(names), f"needs the columns {', '.join(COLUMNS)}")
    data = {c: np.atleast_1d(table[c]).astype(float) for c in COLUMNS}
    if data["time_s"].size < 3 or not np.all(np.isfinite(np.column_stack(list(data.values())))):
        raise InputError(path, "rows", data["time_s"].size, "needs at least 3 rows of finite numbers")
    dt = np.diff(data["time_s"])
    if np.any(dt <= 0) or np.ptp(dt) > 1e-6 * dt.mean():
        raise InputError(path, "time_s", f"steps {dt.min():g}..{dt.max():g} s", "must increase in a constant step")
    return data


def record_loaded_line(args: tuple, motion: dict, pitch: np.ndarray) -> int:
    """Zero-based most loaded line at the record's mean position; ``args`` = (layout, water depth, rho, g)."""
    from fowt_mdao.adapters.moorpy_statics import MoorPyMooring

    mean = np.array([motion["surge_m"].mean(), motion["heave_m"].mean(), pitch.mean()])
    return most_loaded_line(MoorPyMooring(*args).state(mean).fairlead_tension, args[0].headings_deg)


def mooring_tension(motion_path: str, design_path: str, method: str, out: str) -> dict:
    """Fairlead loads of the most loaded line for the motion record; writes time_s, fx_kN, fz_kN, tension_kN.

    The line is the one with the largest fairlead tension at the record's mean position; the result
    holds the written columns and ``line`` (zero-based).
    """
    design = load_design(design_path)
    motion = read_motion(Path(motion_path))
    layout = mooring_layout(design)
    env = design.environment
    pitch = np.deg2rad(motion["pitch_deg"])
    args = (layout, env.water_depth_m, env.rho_water_kg_m3, env.gravity_m_s2)
    line = record_loaded_line(args, motion, pitch)
    if method == "quasi-static":
        loads = _quasi_static_loads(args, motion, pitch, line)
    elif method == "moordyn":
        from fowt_mdao.adapters.moordyn_sim import simulate_fairlead_loads

        loads = simulate_fairlead_loads(
            *args,
            motion["time_s"],
            motion["surge_m"],
            motion["heave_m"],
            pitch,
            chain=design.mooring.chain.model_dump(),
            line=line,
        )
    else:
        loads = _surrogate_loads(args, motion, pitch, line, design.mooring_loads)
    columns = {
        "time_s": motion["time_s"],
        "fx_kN": loads.fx / 1e3,
        "fz_kN": loads.fz / 1e3,
        "tension_kN": loads.tension / 1e3,
    }
    write_csv(Path(out), columns)
    return columns | {"line": line}


def _quasi_static_loads(args: tuple, motion: dict, pitch: np.ndarray, line: int) -> FairleadLoads:
    """Tabulated MoorPy of line ``line`` along the record; ``args`` = (layout, water depth, rho, g)."""
    surge, heave = motion["surge_m"], motion["heave_m"]
    return MooringTable.for_motions(*args, surge, heave, pitch, line=line)(surge, heave, pitch)


def _surrogate_loads(args: tuple, motion: dict, pitch: np.ndarray, line: int, settings) -> FairleadLoads:
    """The design's mooring surrogate on line ``line``'s fairlead motion, exactly as the C2 component runs it.

    ``settings`` is the design's ``mooring_loads``: its model file and fallback. A line outside the
    training domain raises :class:`~fowt_mdao.surrogates.domain_errors.SurrogateDomainError` (exit 3), or
    with ``fallback: quasi-static`` warns and returns the quasi-static loads.
    """
    from fowt_mdao.surrogates.mooring_surrogate import MooringPredictor, surrogate_fairlead_loads

    def quasi_static():
        qs = _quasi_static_loads(args, motion, pitch, line)
        return qs.tension, qs.fx, qs.fz

    layout = args[0]
    x_f, z_f = line_fairlead_motion(layout, motion["surge_m"], motion["heave_m"], pitch, line)
    dt = float(motion["time_s"][1] - motion["time_s"][0])
    predictor = MooringPredictor.load(settings.surrogate_model)
    tension, fx, fz = surrogate_fairlead_loads(predictor, layout, x_f, z_f, dt, quasi_static, settings.fallback)
    return FairleadLoads(tension=tension, fx=fx, fz=fz)
