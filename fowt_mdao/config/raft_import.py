"""A RAFT design file as fowt_mdao design, rotor and cases documents, or one clear refusal.

The 3-DOF spar model represents a single vertical circular spar on the platform axis with a
catenary mooring of equal, single-segment lines of one type, and any rotor whose blade has no
precurve or presweep; wind and waves along +x. Anything else is refused with an
:class:`~fowt_mdao.config.errors.InputError` naming the RAFT key. The documents are plain
dictionaries in the layout of our YAML files (units in the keys); the caller validates them with
the schemas and writes them.

Sign conventions: RAFT's ``precone`` and ``shaft_tilt`` are negative for an upwind rotor that is
coned and tilted away from the tower, CCBlade's (ours) positive; RAFT's ``overhang`` is the hub's
x (negative upwind), ours the distance upwind. RAFT places the RNA CG on the tilted shaft,
``xCG_RNA`` from the hub minus the overhang; its x and z are our ``cg_x_m`` (downwind positive)
and ``cg_z_m``. The platform mass, CG and pitch inertia come from the member's shell, caps and ballast
(:mod:`fowt_mdao.physics.spar_mass`, equal to RAFT's own to 1e-7).
"""

from pathlib import Path
from typing import Any

import numpy as np

from fowt_mdao.config.errors import InputError
from fowt_mdao.physics.spar_mass import VerticalMember, member_mass, total

TABLE11_MASS_PER_D2 = 2.0e4  # kg/m^3, studless R3 chain: m = 2.0e4 d^2 (paper Table 11)


class _Reader:
    """Looks up RAFT keys and refuses with the file and the dotted key."""

    def __init__(self, path: Path, doc: Any):
        self.path = Path(path)
        if not isinstance(doc, dict):
            raise InputError(self.path, "", type(doc).__name__, "a RAFT design must be a YAML mapping")
        self.doc = doc

    def refuse(self, key: str, value: Any, allowed: str) -> InputError:
        return InputError(self.path, key, value, allowed)

    def get(self, node: dict, key: str, where: str, default: Any = ...) -> Any:
        if isinstance(node, dict) and key in node:
            return node[key]
        if default is ...:
            raise self.refuse(f"{where}.{key}" if where else key, "<missing>", "required by the import")
        return default

    def number(self, node: dict, key: str, where: str, default: Any = ...) -> float:
        value = self.get(node, key, where, default)
        try:
            return float(value)
        except (TypeError, ValueError):
            raise self.refuse(f"{where}.{key}", value, "a number") from None


def _per_station(reader: _Reader, value: Any, n: int, key: str, per: str = "station") -> np.ndarray:
    """A scalar or a list of one value per station (or per segment) as an array of n."""
    arr = np.atleast_1d(np.asarray(value, dtype=object))
    if arr.size == 1:
        arr = np.repeat(arr, n)
    if arr.size != n or any(isinstance(v, list | tuple) for v in arr):
        raise reader.refuse(key, value, f"a number or one number per {per} ({n}); circular sections only")
    return arr.astype(float)


def _vertical_member(reader: _Reader, m: dict, key: str) -> tuple[np.ndarray, dict]:
    """Station heights [m] and the raw member of a vertical circular member on the z axis."""
    if reader.get(m, "shape", key, "circ") != "circ":
        raise reader.refuse(f"{key}.shape", m.get("shape"), "circ (the spar model is axisymmetric)")
    ra, rb = (np.asarray(reader.get(m, end, key), float) for end in ("rA", "rB"))
    if ra.shape != (3,) or rb.shape != (3,) or np.any(np.abs(np.r_[ra[:2], rb[:2]]) > 1e-9) or rb[2] <= ra[2]:
        raise reader.refuse(f"{key}.rA", [ra.tolist(), rb.tolist()], "a vertical member on the axis, rA below rB")
    if "heading" in m and np.atleast_1d(m["heading"]).size > 1:
        raise reader.refuse(f"{key}.heading", m["heading"], "one member (no repeated headings)")
    s = np.asarray(reader.get(m, "stations", key), float)
    if s.ndim != 1 or s.size < 2 or np.any(np.diff(s) <= 0.0):
        raise reader.refuse(f"{key}.stations", m["stations"], "at least two increasing stations")
    return ra[2] + (s - s[0]) / (s[-1] - s[0]) * (rb[2] - ra[2]), m


def _mass(reader: _Reader, z: np.ndarray, m: dict, key: str) -> VerticalMember:
    n = z.size
    fill = lambda name: _per_station(reader, m.get(name, 0.0), n - 1, f"{key}.{name}", "segment")  # noqa: E731
    caps = m.get("cap_stations") or []
    s = np.asarray(m["stations"], float)
    cap_z = [z[0] + (c - s[0]) / (s[-1] - s[0]) * (z[-1] - z[0]) for c in np.atleast_1d(caps)]
    cap_t = _per_station(reader, m.get("cap_t", 0.0), len(cap_z), f"{key}.cap_t") if caps else []
    cap_d = _per_station(reader, m.get("cap_d_in", 0.0), len(cap_z), f"{key}.cap_d_in") if caps else []
    return VerticalMember(
        z=z,
        outer_diameter=_per_station(reader, reader.get(m, "d", key), n, f"{key}.d"),
        wall_thickness=_per_station(reader, reader.get(m, "t", key), n, f"{key}.t"),
        shell_density=reader.number(m, "rho_shell", key),
        fill_length=fill("l_fill"),
        fill_density=fill("rho_fill"),
        caps=tuple(zip(cap_z, cap_t, cap_d, strict=True)),
    )


def _platform(reader: _Reader) -> dict:
    members = reader.get(reader.get(reader.doc, "platform", ""), "members", "platform")
    if not isinstance(members, list) or len(members) != 1:
        n = len(members) if isinstance(members, list) else members
        raise reader.refuse("platform.members", n, "exactly one member: a single vertical spar")
    key = "platform.members[0]"
    z, m = _vertical_member(reader, members[0], key)
    if not z[0] < 0.0 < z[-1]:
        raise reader.refuse(f"{key}.rA", [z[0], z[-1]], "a member from below the waterline to above it")
    member = _mass(reader, z, m, key)
    try:
        props = total(member_mass(member))
    except ValueError as exc:  # inconsistent shell, fill or caps
        raise reader.refuse(key, m.get("name", "member"), f"a consistent member: {exc}") from None
    cd = _per_station(reader, m.get("Cd", 0.8), z.size, f"{key}.Cd")
    if np.ptp(cd) > 0.0:
        raise reader.refuse(f"{key}.Cd", m["Cd"], "one transverse drag coefficient for the whole spar")
    wet = z < 0.0
    r0 = float(np.interp(0.0, z, member.outer_diameter)) / 2.0
    return {
        "hull": {
            "draft_m": float(-z[0]),
            "stations_z_m": [*map(float, z[wet]), 0.0],
            "radii_m": [*(float(d) / 2.0 for d in member.outer_diameter[wet]), r0],
            "freeboard_m": float(z[-1]),
        },
        "mass_kg": props.mass,
        "cg_z_m": props.cg_z,
        "pitch_inertia_cg_kg_m2": props.pitch_inertia_cg,
        "drag_coefficient": float(cd[0]),
    }


def _mooring(reader: _Reader) -> tuple[dict, float]:
    moor = reader.get(reader.doc, "mooring", "")
    depth = reader.number(moor, "water_depth", "mooring")
    points = {p["name"]: p for p in reader.get(moor, "points", "mooring")}
    types = {t["name"]: t for t in reader.get(moor, "line_types", "mooring")}
    lines = reader.get(moor, "lines", "mooring")
    if not isinstance(lines, list) or len(lines) < 3:
        raise reader.refuse(
            "mooring.lines", lines if not isinstance(lines, list) else len(lines), "three or more lines"
        )
    rows = []
    for k, line in enumerate(lines):
        key = f"mooring.lines[{k}]"
        ends = [points.get(line.get(e)) for e in ("endA", "endB")]
        kinds = [p.get("type") if p else None for p in ends]
        if sorted(map(str, kinds)) != ["fixed", "vessel"]:
            allowed = "one fixed anchor and one vessel fairlead (single-segment lines)"
            raise reader.refuse(f"{key}.endA", [line.get("endA"), line.get("endB")], allowed)
        anchor, fair = (ends[0], ends[1]) if kinds[0] == "fixed" else (ends[1], ends[0])
        a, f = np.asarray(anchor["location"], float), np.asarray(fair["location"], float)
        heading = np.degrees(np.arctan2(a[1], a[0])) % 360.0
        if abs((np.degrees(np.arctan2(f[1], f[0])) % 360.0) - heading) > 1e-3:
            raise reader.refuse(f"{key}.endB", f.tolist(), "a fairlead on its anchor's radial line")
        rows.append((heading, np.hypot(*a[:2]), a[2], np.hypot(*f[:2]), f[2], float(line["length"]), line.get("type")))
    if len({r[6] for r in rows}) > 1:
        raise reader.refuse("mooring.lines[*].type", sorted({str(r[6]) for r in rows}), "one line type for all lines")
    for col, name in ((1, "anchor radius"), (2, "anchor z"), (3, "fairlead radius"), (4, "fairlead z"), (5, "length")):
        vals = [r[col] for r in rows]
        if np.ptp(vals) > 1e-3 * max(1.0, abs(float(np.mean(vals)))):
            raise reader.refuse("mooring.lines", [round(v, 3) for v in vals], f"equal lines (the {name} differs)")
    if abs(rows[0][2] + depth) > 1e-3:
        raise reader.refuse("mooring.points", rows[0][2], f"anchors on the seabed at z = -{depth:g} m")
    lt = types.get(rows[0][6])
    if lt is None:
        raise reader.refuse("mooring.line_types", rows[0][6], "a line type named by the lines")
    mass, ea, d_vol = (reader.number(lt, k, "mooring.line_types") for k in ("mass_density", "stiffness", "diameter"))
    d = float(np.sqrt(mass / TABLE11_MASS_PER_D2))
    chain = {
        "grade": "R3",
        "nominal_diameter_m": d,
        "mass_per_d2_kg_m3": mass / d**2,
        "ea_per_d2_N_m2": ea / d**2,
        "ea_per_d3_N_m3": 0.0,
        "volumetric_diameter_ratio": d_vol / d,
        "normal_drag_coefficient": float(lt.get("transverse_drag", 1.333)),
        "axial_drag_coefficient": float(lt.get("tangential_drag", 0.639)),
        "normal_added_mass_coefficient": float(lt.get("transverse_added_mass", 1.0)),
        "axial_added_mass_coefficient": float(lt.get("tangential_added_mass", 0.5)),
    }
    mooring = {
        "line_headings_deg": [round(float(r[0]), 6) for r in rows],  # the points carry ~1e-7 deg of rounding
        "fairlead_radius_m": float(rows[0][3]),
        "fairlead_z_m": float(rows[0][4]),
        "anchor_radius_m": float(rows[0][1]),
        "anchor_z_m": float(rows[0][2]),
        "unstretched_length_m": float(rows[0][5]),
        "chain": chain,
    }
    return mooring, depth


def _turbine(reader: _Reader) -> tuple[dict, dict]:
    """Our turbine section (without rotor_file and aero_table) and the rotor document."""
    if "turbines" in reader.doc and "turbine" not in reader.doc:
        raise reader.refuse("turbines", "<list>", "one turbine (a 'turbine' section)")
    t = reader.get(reader.doc, "turbine", "")
    z, tower = _vertical_member(reader, reader.get(t, "tower", "turbine"), "turbine.tower")
    n = z.size
    hub = reader.number(t, "hHub", "turbine", t.get("Zhub", ...))
    # RAFT puts the RNA CG on the tilted shaft, xCG_RNA from its reference point (the hub minus the overhang)
    tilt = np.radians(reader.number(t, "shaft_tilt", "turbine", 0.0))
    x_cg, overhang = reader.number(t, "xCG_RNA", "turbine", 0.0), reader.number(t, "overhang", "turbine", 0.0)
    turbine = {
        "hub_height_m": hub,
        "rna": {
            "mass_kg": reader.number(t, "mRNA", "turbine"),
            "cg_x_m": float(np.cos(tilt) * x_cg),
            "cg_z_m": float(hub + np.sin(tilt) * (x_cg - overhang)),
            "pitch_inertia_cg_kg_m2": reader.number(t, "IrRNA", "turbine", 0.0),
        },
        "tower": {
            "stations_z_m": [float(v) for v in z],
            "outer_diameter_m": [float(v) for v in _per_station(reader, tower["d"], n, "turbine.tower.d")],
            "wall_thickness_m": [float(v) for v in _per_station(reader, tower["t"], n, "turbine.tower.t")],
            "material_density_kg_m3": reader.number(tower, "rho_shell", "turbine.tower"),
        },
    }
    return turbine, _rotor(reader, t)


def _rotor(reader: _Reader, t: dict) -> dict:
    blade = reader.get(t, "blade", "turbine")
    if isinstance(blade, list):
        raise reader.refuse("turbine.blade", "<list>", "one blade definition")
    geo = np.asarray(reader.get(blade, "geometry", "turbine.blade"), float)
    if geo.ndim != 2 or geo.shape[1] < 3:
        raise reader.refuse("turbine.blade.geometry", "<table>", "rows [r, chord, theta, precurve, presweep]")
    if geo.shape[1] > 3 and np.any(np.abs(geo[:, 3:]) > 0.0):
        raise reader.refuse("turbine.blade.geometry", "precurve/presweep", "a straight blade (none of either)")
    env = t.get("env", {})
    site = reader.doc.get("site", {})
    ops = reader.get(t, "wt_ops", "turbine")
    v, pitch, omega = (np.asarray(reader.get(ops, k, "turbine.wt_ops"), float) for k in ("v", "pitch_op", "omega_op"))
    r_tip = reader.number(blade, "Rtip", "turbine.blade")
    below = (pitch <= 1e-6) & (omega < omega.max() * 0.99) & (omega > omega.min() * 1.01)
    tsr = float(np.median(omega[below] * np.pi / 30.0 * r_tip / v[below])) if below.any() else 7.0
    pitched = np.nonzero(pitch > 1e-6)[0]
    rated = float(v[pitched[0]]) if pitched.size else float(v[-1])
    airfoils = {}
    for k, af in enumerate(reader.get(t, "airfoils", "turbine")):
        data = np.asarray(af["data"], float)
        if data.ndim != 2 or data.shape[1] < 3:
            raise reader.refuse(f"turbine.airfoils[{k}].data", af.get("name"), "rows [alpha, cl, cd, cm]")
        if data.shape[1] == 3:
            data = np.column_stack([data, np.zeros(len(data))])
        airfoils[str(af["name"])] = {
            "relative_thickness": float(af["relative_thickness"]),
            "polar": [[float(x) for x in row[:4]] for row in data],
        }
    zones = [[float(z[0]), str(z[1])] for z in reader.get(blade, "airfoils", "turbine.blade")]
    return {
        "name": str(reader.doc.get("name", "imported rotor")),
        "n_blades": int(reader.number(t, "nBlades", "turbine")),
        "hub_radius_m": reader.number(t, "Rhub", "turbine"),
        "tip_radius_m": r_tip,
        "precone_deg": -reader.number(t, "precone", "turbine", 0.0),
        "shaft_tilt_deg": -reader.number(t, "shaft_tilt", "turbine", 0.0),
        "overhang_m": -reader.number(t, "overhang", "turbine", 0.0),
        "air_density_kg_m3": float(env.get("rho", site.get("rho_air", 1.225))),
        "air_viscosity_kg_m_s": float(env.get("mu", site.get("mu_air", 1.81e-5))),
        "shear_exponent": float(env.get("shearExp", site.get("shearExp", 0.12))),
        "control": {
            "cut_in_m_s": float(v[0]),
            "rated_m_s": rated,
            "cut_out_m_s": float(v[-1]),
            "rated_electrical_power_W": 1.0,  # set by the import workflow from the table (CCBlade)
            "generator_efficiency": 1.0,
            "min_rotor_speed_rpm": float(omega.min()),
            "max_rotor_speed_rpm": float(omega.max()),
            "design_tip_speed_ratio": tsr,
            "operating_point": "table",
        },
        "blade": {
            "stations_r_chord_twist": [[float(r), float(c), float(th)] for r, c, th in geo[:, :3]],
            "airfoil_zones": zones,
        },
        "airfoils": airfoils,
        "operating_points": {
            "wind_speed_m_s": v.tolist(),
            "pitch_deg": pitch.tolist(),
            "rotor_speed_rpm": omega.tolist(),
        },
    }


def _cases(reader: _Reader) -> tuple[dict, list[str]]:
    """Our cases, named by their row in RAFT's table (1, 2, ...), and the rows left out (why).

    Headings and yaw other than 0 are refused; a row the load model has no counterpart for
    (a parked or idling rotor in wind, a unit or other spectrum, a named turbulence class) is
    left out with its reason.
    """
    table = reader.get(reader.doc, "cases", "")
    keys = list(reader.get(table, "keys", "cases"))
    out, skipped = {}, []
    for k, row in enumerate(reader.get(table, "data", "cases")):
        c = dict(zip(keys, row, strict=False))
        key = f"cases.data[{k}]"
        for name in ("wind_heading", "yaw_misalign", "wave_heading"):
            if float(c.get(name, 0.0) or 0.0) != 0.0:
                raise reader.refuse(f"{key}.{name}", c[name], "0 (wind and waves along +x, no yaw)")
        case: dict[str, Any] = {"description": f"RAFT case {k + 1}"}
        spectrum = str(c.get("wave_spectrum", "still")).lower()
        speed = float(c.get("wind_speed", 0.0) or 0.0)
        status = str(c.get("turbine_status", "operating")).lower()
        ti = c.get("turbulence", 0.0)
        why = None
        if spectrum not in ("still", "none", "jonswap"):
            why = f"{key}.wave_spectrum = {c['wave_spectrum']!r}: only JONSWAP sea states"
        elif speed > 0.0 and status != "operating":
            why = f"{key}.turbine_status = {c['turbine_status']!r}: wind acts on the operating rotor only"
        elif speed > 0.0 and isinstance(ti, str):
            why = f"{key}.turbulence = {ti!r}: a turbulence intensity as a number"
        if why is not None:
            skipped.append(why)
            continue
        if spectrum == "jonswap" and float(c.get("wave_height", 0.0)) > 0.0:
            case["hs_m"], case["tp_s"] = float(c["wave_height"]), float(c["wave_period"])
            if float(c.get("wave_gamma", 0.0) or 0.0) > 0.0:
                case["gamma"] = float(c["wave_gamma"])
        if speed > 0.0:
            case["wind_speed_m_s"], case["turbulence_intensity"] = speed, float(ti) / (100.0 if ti >= 1.0 else 1.0)
        if "hs_m" not in case and "wind_speed_m_s" not in case:
            skipped.append(f"{key}: neither waves nor wind")
            continue
        out[str(k + 1)] = case
    return out, skipped


def raft_documents(path: str | Path, doc: Any) -> tuple[dict, dict, dict, list[str]]:
    """Design, rotor and cases documents of a loaded RAFT file (``doc``, read from ``path``), and skipped cases.

    The design's ``turbine.rotor_file``, ``aero_table`` and ``hydro`` and the rotor's rated power
    are left to the caller. Raises :class:`InputError` naming the RAFT key of anything the model
    cannot represent.
    """
    reader = _Reader(path, doc)
    mooring, depth = _mooring(reader)
    site = reader.doc.get("site", {})
    turbine, rotor = _turbine(reader)
    design = {
        "name": str(reader.doc.get("name", Path(path).stem)),
        "environment": {
            "water_depth_m": depth,
            "rho_water_kg_m3": float(site.get("rho_water", 1025.0)),
            "gravity_m_s2": float(site.get("g", 9.81)),
        },
        "platform": _platform(reader),
        "turbine": turbine,
        "mooring": mooring,
    }
    cases, skipped = _cases(reader) if "cases" in reader.doc else ({}, [])
    return design, rotor, cases, skipped
