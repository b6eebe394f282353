"""Load, validate and cross-check YAML inputs; every failure is one :class:`InputError`."""

import typing
from pathlib import Path
from typing import Any

import numpy as np
from pydantic import BaseModel, ValidationError

from fowt_mdao.config.bem_dataset_schema import BemDatasetConfig
from fowt_mdao.config.dlc_schema import DesignLoadCases
from fowt_mdao.config.errors import InputError
from fowt_mdao.config.mooring_dataset_schema import MooringDatasetConfig
from fowt_mdao.config.rotor_schema import Rotor
from fowt_mdao.config.schema import CasesFile, Design
from fowt_mdao.config.yaml_reader import read_yaml
from fowt_mdao.physics.mooring import check_line_reach
from fowt_mdao.physics.physics_errors import MooringGeometryError


def _key_path(loc: tuple) -> str:
    parts = []
    for item in loc:
        if isinstance(item, int):
            parts[-1 if parts else 0 :] = [f"{parts[-1] if parts else ''}[{item}]"]
        else:
            parts.append(str(item))
    return ".".join(parts)


def _lookup(data: Any, loc: tuple) -> Any:
    for item in loc:
        try:
            data = data[item]
        except (KeyError, IndexError, TypeError):
            return None
    return data


def _parse(path: Path, model: type[BaseModel]) -> BaseModel:
    data = read_yaml(path)
    if not isinstance(data, dict):
        raise InputError(path, "", data, f"the document must be a mapping with the keys of {model.__name__}")
    try:
        return model.model_validate(data)
    except ValidationError as exc:
        err = exc.errors()[0]
        loc = tuple(err["loc"])
        key = _key_path(loc)
        kind = err["type"]
        if kind == "extra_forbidden":
            parent = _model_at(model, loc[:-1])
            allowed = ", ".join(parent.model_fields) if parent else "see the documentation"
            msg = f"unknown key; allowed keys here: {allowed}"
            value = err.get("input")
        elif kind == "missing":
            msg, value = "required key is missing", None
        else:
            msg, value = err["msg"][0].lower() + err["msg"][1:], _lookup(data, loc)
        more = len(exc.errors()) - 1
        if more:
            msg += f" ({more} more problem{'s' if more > 1 else ''} in this file)"
        raise InputError(path, key, value, msg) from None


def _model_at(model: type[BaseModel], loc: tuple) -> type[BaseModel] | None:
    """The schema class at ``loc`` (through nested models and dict-of-model values)."""
    pending = None
    for item in loc:
        if pending is not None:
            model, pending = pending, None
            continue
        if isinstance(item, int) or item not in model.model_fields:
            return None
        ann = model.model_fields[item].annotation
        if typing.get_origin(ann) is dict:
            pending = typing.get_args(ann)[1]
            model = None
            continue
        if not (isinstance(ann, type) and issubclass(ann, BaseModel)):
            return None
        model = ann
    return model if pending is None else None


def _increasing(path: Path, key: str, values: list[float]) -> None:
    if np.any(np.diff(values) <= 0):
        raise InputError(path, key, values, "must be strictly increasing")


def _check_design(path: Path, d: Design) -> None:
    hull = d.platform.hull
    if any(r <= 0 for r in hull.radii_m):
        raise InputError(path, "platform.hull.radii_m", hull.radii_m, "every radius must be > 0")
    if hull.stations_z_m is not None:
        z = hull.stations_z_m
        if len(z) != len(hull.radii_m):
            raise InputError(
                path, "platform.hull.stations_z_m", z, f"needs {len(hull.radii_m)} values (one per radius)"
            )
        _increasing(path, "platform.hull.stations_z_m", z)
        if not np.isclose(z[0], -hull.draft_m) or not np.isclose(z[-1], 0.0):
            raise InputError(
                path, "platform.hull.stations_z_m", z, f"must run from the keel ({-hull.draft_m}) to the waterline (0)"
            )
    if hull.draft_m >= d.environment.water_depth_m:
        raise InputError(path, "platform.hull.draft_m", hull.draft_m, "must be less than environment.water_depth_m")
    if not -hull.draft_m < d.platform.cg_z_m < hull.freeboard_m:
        raise InputError(
            path,
            "platform.cg_z_m",
            d.platform.cg_z_m,
            f"must lie within the hull ({-hull.draft_m} to {hull.freeboard_m} m)",
        )
    tower = d.turbine.tower
    for key in ("outer_diameter_m", "wall_thickness_m"):
        vals = getattr(tower, key)
        if len(vals) != len(tower.stations_z_m):
            raise InputError(
                path, f"turbine.tower.{key}", vals, f"needs {len(tower.stations_z_m)} values (one per station)"
            )
        if any(v <= 0 for v in vals):
            raise InputError(path, f"turbine.tower.{key}", vals, "every value must be > 0")
    _increasing(path, "turbine.tower.stations_z_m", tower.stations_z_m)
    if any(2 * t >= dia for t, dia in zip(tower.wall_thickness_m, tower.outer_diameter_m)):
        raise InputError(
            path, "turbine.tower.wall_thickness_m", tower.wall_thickness_m, "must be less than half the outer diameter"
        )
    if d.turbine.hub_height_m <= tower.stations_z_m[-1]:
        raise InputError(
            path,
            "turbine.hub_height_m",
            d.turbine.hub_height_m,
            f"must be above the tower top ({tower.stations_z_m[-1]} m)",
        )
    _check_mooring(path, d)
    if any(w <= 0 for w in d.hydro.omega_rad_s):
        raise InputError(path, "hydro.omega_rad_s", d.hydro.omega_rad_s, "every frequency must be > 0")
    _increasing(path, "hydro.omega_rad_s", d.hydro.omega_rad_s)


def _check_mooring(path: Path, d: Design) -> None:
    m, hull = d.mooring, d.platform.hull
    if m.fairlead_z_m >= 0:
        raise InputError(path, "mooring.fairlead_z_m", m.fairlead_z_m, "must be below the waterline (< 0)")
    if m.fairlead_z_m <= -hull.draft_m:
        raise InputError(path, "mooring.fairlead_z_m", m.fairlead_z_m, f"must be above the keel (> {-hull.draft_m})")
    if not np.isclose(m.anchor_z_m, -d.environment.water_depth_m):
        raise InputError(
            path,
            "mooring.anchor_z_m",
            m.anchor_z_m,
            f"anchors sit on the seabed: must equal -water_depth_m = {-d.environment.water_depth_m}",
        )
    if m.anchor_radius_m <= m.fairlead_radius_m:
        raise InputError(
            path,
            "mooring.anchor_radius_m",
            m.anchor_radius_m,
            f"must exceed the fairlead radius ({m.fairlead_radius_m})",
        )
    try:  # a well-formed design whose line cannot hang: infeasible (exit 3), not bad input
        check_line_reach(m.unstretched_length_m, m.anchor_radius_m - m.fairlead_radius_m, m.fairlead_z_m - m.anchor_z_m)
    except MooringGeometryError as exc:
        raise MooringGeometryError(f"{path}: mooring.unstretched_length_m = {m.unstretched_length_m}: {exc}") from None
    if len(set(np.round(np.mod(m.line_headings_deg, 360.0), 6))) != len(m.line_headings_deg):
        raise InputError(path, "mooring.line_headings_deg", m.line_headings_deg, "headings must be distinct")
    chain = m.chain
    ea = chain.ea_per_d2_N_m2 * chain.nominal_diameter_m**2 + chain.ea_per_d3_N_m3 * chain.nominal_diameter_m**3
    if ea <= 0:
        raise InputError(
            path,
            "mooring.chain.nominal_diameter_m",
            chain.nominal_diameter_m,
            "gives EA <= 0 with these chain coefficients",
        )


def _check_cases(path: Path, c: CasesFile) -> None:
    a = c.analysis
    if a.time_step_s >= a.duration_s / 10:
        raise InputError(path, "analysis.time_step_s", a.time_step_s, "must be much smaller than duration_s")
    lowest = a.omega_min_rad_s if a.omega_min_rad_s is not None else 2.0 * np.pi / a.duration_s
    if a.omega_max_rad_s <= lowest:
        raise InputError(
            path, "analysis.omega_max_rad_s", a.omega_max_rad_s, f"must exceed the band's lower end {lowest:.4g} rad/s"
        )
    if a.omega_max_rad_s >= np.pi / a.time_step_s:
        raise InputError(
            path,
            "analysis.omega_max_rad_s",
            a.omega_max_rad_s,
            f"must be below the Nyquist frequency pi/time_step_s = {np.pi / a.time_step_s:.3f}",
        )
    for cid, case in c.cases.items():
        if (case.hs_m is None) != (case.tp_s is None):
            key = "tp_s" if case.tp_s is None else "hs_m"
            raise InputError(path, f"cases.{cid}.{key}", None, "hs_m and tp_s must be given together")
        if case.has_wind and case.turbulence_intensity is None:
            raise InputError(path, f"cases.{cid}.turbulence_intensity", None, "required with wind_speed_m_s")
        if not case.has_waves and not case.has_wind:
            raise InputError(
                path,
                f"cases.{cid}",
                case.model_dump(exclude_none=True),
                "a case needs waves (hs_m, tp_s) or wind (wind_speed_m_s)",
            )
        if case.has_waves and not lowest <= 2.0 * np.pi / case.tp_s <= a.omega_max_rad_s:
            raise InputError(
                path,
                f"cases.{cid}.tp_s",
                case.tp_s,
                f"its peak frequency 2 pi / Tp must lie in the response band {lowest:.4g}-{a.omega_max_rad_s:.4g} "
                f"rad/s (Tp {2.0 * np.pi / a.omega_max_rad_s:.3g}-{2.0 * np.pi / lowest:.4g} s)",
            )


def load_design(path: str | Path) -> Design:
    """Read and validate a design file.

    Raises
    ------
    InputError
        For unreadable files, unknown/missing keys, wrong types and non-physical values.

    """
    path = Path(path)
    design = _parse(path, Design)
    _check_design(path, design)
    return _resolve_turbine_files(path, design)


def _resolve_turbine_files(path: Path, design: Design) -> Design:
    """Make rotor_file and aero_table absolute (relative to the design file / the shipped data).

    A ``.npz`` table that does not exist yet is accepted here: only wind cases need it, and they
    refuse it when they load it (:func:`fowt_mdao.model.load_aero`).
    """
    t = design.turbine
    rotor = (path.parent / t.rotor_file).resolve()
    if not rotor.is_file():
        raise InputError(path, "turbine.rotor_file", t.rotor_file, f"file not found ({rotor})")
    if t.aero_table.endswith(".npz"):
        table = (path.parent / t.aero_table).resolve()
    else:
        table = Path(__file__).resolve().parents[1] / "data" / f"{t.aero_table}.npz"
    if not table.is_file() and not t.aero_table.endswith(".npz"):
        raise InputError(
            path,
            "turbine.aero_table",
            t.aero_table,
            f"no shipped aero table at {table}; run `fowt-mdao aero-precompute` or give a .npz path",
        )
    update = {"rotor_file": str(rotor), "aero_table": str(table)}
    h, m = design.hydro, design.mooring_loads
    bem = _surrogate_file(path, "hydro.surrogate_model", h.surrogate_model, "bem-train")
    moor = _surrogate_file(path, "mooring_loads.surrogate_model", m.surrogate_model, "mooring-train")
    return design.model_copy(
        update={
            "turbine": t.model_copy(update=update),
            "hydro": h.model_copy(update={"surrogate_model": str(bem)}),
            "mooring_loads": m.model_copy(update={"surrogate_model": str(moor)}),
        }
    )


def _surrogate_file(path: Path, key: str, value: str, command: str) -> Path:
    """A surrogate model file: a shipped name (fowt_mdao/data/NAME.npz) or a path relative to the design."""
    if value.endswith(".npz"):
        model = (path.parent / value).resolve()
    else:
        model = Path(__file__).resolve().parents[1] / "data" / f"{value}.npz"
    if not model.is_file():
        raise InputError(
            path, key, value, f"no trained surrogate at {model}; run `fowt-mdao {command}` or give a .npz path"
        )
    return model


def load_cases(path: str | Path) -> CasesFile:
    """Read and validate a cases file (see :func:`load_design` for errors)."""
    path = Path(path)
    cases = _parse(path, CasesFile)
    _check_cases(path, cases)
    return cases


def _check_rotor(path: Path, r: Rotor) -> None:
    geo = np.array(r.blade.stations_r_chord_twist)
    _increasing(path, "blade.stations_r_chord_twist", list(geo[:, 0]))
    if not (r.hub_radius_m < geo[0, 0] and geo[-1, 0] < r.tip_radius_m):
        raise InputError(
            path,
            "blade.stations_r_chord_twist",
            list(geo[[0, -1], 0]),
            f"stations must lie between hub_radius_m ({r.hub_radius_m}) and tip_radius_m ({r.tip_radius_m})",
        )
    for k, (_, name) in enumerate(r.blade.airfoil_zones):
        if name not in r.airfoils:
            raise InputError(
                path, f"blade.airfoil_zones[{k}]", name, f"unknown airfoil; defined: {', '.join(r.airfoils)}"
            )
    c = r.control
    if not c.cut_in_m_s < c.rated_m_s < c.cut_out_m_s:
        raise InputError(path, "control.rated_m_s", c.rated_m_s, "must lie between cut_in_m_s and cut_out_m_s")
    if c.min_rotor_speed_rpm >= c.max_rotor_speed_rpm:
        raise InputError(
            path, "control.min_rotor_speed_rpm", c.min_rotor_speed_rpm, "must be below max_rotor_speed_rpm"
        )
    ops = r.operating_points
    if not len(ops.wind_speed_m_s) == len(ops.pitch_deg) == len(ops.rotor_speed_rpm):
        raise InputError(path, "operating_points", len(ops.pitch_deg), "the three lists need equal lengths")


def load_rotor(path: str | Path) -> Rotor:
    """Read and validate a rotor file (see :func:`load_design` for errors)."""
    path = Path(path)
    rotor = _parse(path, Rotor)
    _check_rotor(path, rotor)
    return rotor


def _check_dlc(path: Path, dlc: DesignLoadCases) -> None:
    _check_cases(path, dlc)
    f, rose = dlc.fatigue, dlc.wave_rose
    for key in ("tower_base_curve", "fairlead_curve"):
        name = getattr(f, key)
        if name not in f.sn_curves:
            raise InputError(path, f"fatigue.{key}", name, f"unknown S-N curve; defined: {', '.join(f.sn_curves)}")
    if len(rose.directions_deg) != len(rose.probabilities):
        raise InputError(path, "wave_rose.probabilities", rose.probabilities, "needs one value per direction")
    if any(p < 0 for p in rose.probabilities) or abs(sum(rose.probabilities) - 1.0) > 1e-6:
        raise InputError(path, "wave_rose.probabilities", rose.probabilities, "must be >= 0 and sum to 1")
    fatigue = {cid: c for cid, c in dlc.cases.items() if c.kind == "fatigue"}
    if not fatigue:
        raise InputError(path, "cases", list(dlc.cases), "needs at least one fatigue case")
    for cid, c in dlc.cases.items():
        if c.kind == "fatigue" and c.probability is None:
            raise InputError(path, f"cases.{cid}.probability", None, "a fatigue case needs its probability")
        if c.kind == "ultimate" and c.probability is not None:
            raise InputError(path, f"cases.{cid}.probability", c.probability, "ultimate cases take no probability")
    total = sum(c.probability for c in fatigue.values())
    if abs(total - 1.0) > 1e-6:
        raise InputError(path, "cases.*.probability", round(total, 9), "fatigue probabilities must sum to 1")


def load_dlc(path: str | Path) -> DesignLoadCases:
    """Read and validate a design-load-case file (see :func:`load_design` for errors)."""
    path = Path(path)
    dlc = _parse(path, DesignLoadCases)
    _check_dlc(path, dlc)
    return dlc


def load_bem_dataset_config(path: str | Path) -> BemDatasetConfig:
    """Read and validate a BEM-dataset configuration."""
    path = Path(path)
    cfg = _parse(path, BemDatasetConfig)
    for key in ("draft_m", "radius_m"):
        lat = getattr(cfg, key)
        if not 0 < lat.min <= lat.max:
            raise InputError(path, f"{key}.min", lat.min, "must be > 0 and <= max")
    if cfg.draft_m.max >= cfg.water_depth_m:
        raise InputError(path, "draft_m.max", cfg.draft_m.max, "must be less than water_depth_m")
    for k, (a, b, step) in enumerate(cfg.omega_segments_rad_s):
        if not (0 < a <= b and step > 0):
            raise InputError(path, f"omega_segments_rad_s[{k}]", [a, b, step], "needs 0 < start <= stop and step > 0")
    return cfg


def load_mooring_dataset_config(path: str | Path) -> MooringDatasetConfig:
    """Read and validate a mooring-dataset configuration."""
    path = Path(path)
    cfg = _parse(path, MooringDatasetConfig)
    if not (path.parent / cfg.design).is_file():
        raise InputError(path, "design", cfg.design, "file not found (relative to this configuration)")
    if cfg.discard_s >= cfg.record_s:
        raise InputError(path, "discard_s", cfg.discard_s, "must be shorter than record_s")
    return cfg
