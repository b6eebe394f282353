"""Our design, rotor and cases documents as a RAFT 2.0 design (a plain dictionary for ``yaml``).

Works on the documents as read from our YAML files (plain dictionaries), with numpy only, so a
RAFT virtualenv can use it without our dependencies. The inverse of
:mod:`fowt_mdao.config.raft_import` (signs in its docstring), with two choices RAFT forces:

- RAFT derives the platform's mass from its member. The spar gets a steel shell
  (``shell_thickness_m``, ``shell_density_kg_m3``) and a ballast that fills it from the keel, whose
  height and density are solved so that RAFT's mass and CG are ours; the pitch inertia then
  follows from the geometry and is reported beside ours.
- RAFT places the RNA CG on the tilted shaft at ``xCG_RNA`` from its reference point; that
  ``xCG_RNA`` gives our CG x (``cg_x / cos(tilt)``), and RAFT's CG height follows.
"""

from typing import Any

import numpy as np

from fowt_mdao.physics.spar_mass import MassProperties, VerticalMember, keel_filled, member_mass, total

CASE_KEYS = [
    "wind_speed",
    "wind_heading",
    "turbulence",
    "turbine_status",
    "yaw_misalign",
    "wave_spectrum",
    "wave_period",
    "wave_height",
    "wave_heading",
    "wave_gamma",
]


def rna_mass_cg(design: dict[str, Any]) -> tuple[float, float, float]:
    """RNA mass [kg], CG x downwind of the tower axis [m] and CG height [m] (parts or lumped)."""
    rna = design["turbine"]["rna"]
    parts = rna.get("parts")
    if parts:
        mass = sum(float(p["mass_kg"]) for p in parts)
        return (
            mass,
            sum(float(p["mass_kg"]) * float(p["x_m"]) for p in parts) / mass,
            sum(float(p["mass_kg"]) * float(p["z_m"]) for p in parts) / mass,
        )
    return float(rna["mass_kg"]), float(rna.get("cg_x_m") or 0.0), float(rna["cg_z_m"])


def line_properties(chain: dict[str, Any]) -> dict[str, float]:
    """Nominal and volume-equivalent diameters [m], mass per length [kg/m] and EA [N] of our chain."""
    d = float(chain["nominal_diameter_m"])
    return {
        "d_nom": d,
        "d_vol": float(chain["volumetric_diameter_ratio"]) * d,
        "m": float(chain["mass_per_d2_kg_m3"]) * d**2,
        "EA": float(chain["ea_per_d2_N_m2"]) * d**2 + float(chain["ea_per_d3_N_m3"]) * d**3,
    }


def raft_mooring(design: dict[str, Any]) -> dict[str, Any]:
    """Our mooring as RAFT's ``mooring`` section: line i (1-based, our order) is ``line{i}``."""
    m, chain = design["mooring"], design["mooring"]["chain"]
    props = line_properties(chain)
    points, lines = [], []
    r_a, r_f = float(m["anchor_radius_m"]), float(m["fairlead_radius_m"])
    for i, heading in enumerate(m["line_headings_deg"], start=1):
        c, s = np.cos(np.radians(heading)), np.sin(np.radians(heading))
        points.append({"name": f"line{i}_anchor", "type": "fixed", "location": [r_a * c, r_a * s, m["anchor_z_m"]]})
        points.append({"name": f"line{i}_vessel", "type": "vessel", "location": [r_f * c, r_f * s, m["fairlead_z_m"]]})
        lines.append(
            {
                "name": f"line{i}",
                "endA": f"line{i}_anchor",
                "endB": f"line{i}_vessel",
                "type": "chain",
                "length": float(m["unstretched_length_m"]),
            }
        )
    line_type = {
        "name": "chain",
        "diameter": props["d_vol"],
        "mass_density": props["m"],
        "stiffness": props["EA"],
        "transverse_drag": float(chain["normal_drag_coefficient"]),
        "tangential_drag": float(chain["axial_drag_coefficient"]),
        "transverse_added_mass": float(chain["normal_added_mass_coefficient"]),
        "tangential_added_mass": float(chain["axial_added_mass_coefficient"]),
    }
    depth = float(design["environment"]["water_depth_m"])
    return {"water_depth": depth, "points": points, "lines": lines, "line_types": [line_type]}


def _spar_stations(hull: dict[str, Any]) -> tuple[np.ndarray, np.ndarray]:
    z = np.asarray(hull.get("stations_z_m") or np.linspace(-hull["draft_m"], 0.0, len(hull["radii_m"])), float)
    d = 2.0 * np.asarray(hull["radii_m"], float)
    top = float(hull.get("freeboard_m", 10.0))
    if top > 0.0:
        z, d = np.append(z, top), np.append(d, d[-1])  # the waterline section up to the tower base
    return z, d


def _ballast(z, d, t, rho_shell, mass, cg_z) -> tuple[np.ndarray, np.ndarray, dict]:
    """Per-segment fill lengths and one density that give the member ``mass`` [kg] and ``cg_z`` [m]."""
    empty = VerticalMember(z, d, np.full(z.size, t), rho_shell, np.zeros(z.size - 1), np.zeros(z.size - 1))
    shell = total(member_mass(empty))
    m_b = mass - shell.mass
    if m_b <= 0.0:
        raise ValueError(f"the shell alone ({shell.mass:.4g} kg) outweighs the platform ({mass:.4g} kg)")
    z_b = (mass * cg_z - shell.mass * shell.cg_z) / m_b  # the ballast's CG

    def ballast(height: float) -> MassProperties:  # at unit density: its CG does not depend on the density
        return member_mass(keel_filled(empty, height, 1.0))["ballast"]

    lo, hi = 1e-6, float(-z[0])  # the ballast stays below the waterline
    if not ballast(lo).cg_z <= z_b <= ballast(hi).cg_z:
        raise ValueError(f"no keel ballast puts the CG at {cg_z:.3f} m with this shell (ballast CG {z_b:.3f} m)")
    for _ in range(60):  # bisection: the ballast CG rises with its height
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if ballast(mid).cg_z < z_b else (lo, mid)
    height = 0.5 * (lo + hi)
    member = keel_filled(empty, height, m_b / ballast(height).mass)
    check = total(member_mass(member))
    props = {"mass": check.mass, "cg_z": check.cg_z, "pitch_inertia_cg": check.pitch_inertia_cg}
    return member.fill_length, member.fill_density, props


def raft_platform(design: dict[str, Any], shell_thickness_m: float, shell_density_kg_m3: float) -> tuple[dict, dict]:
    """RAFT's ``platform`` section and the mass properties RAFT will compute from it."""
    plat = design["platform"]
    z, d = _spar_stations(plat["hull"])
    lengths, densities, props = _ballast(
        z, d, shell_thickness_m, shell_density_kg_m3, float(plat["mass_kg"]), float(plat["cg_z_m"])
    )
    member = {
        "name": "spar",
        "type": "rigid",
        "rA": [0.0, 0.0, float(z[0])],
        "rB": [0.0, 0.0, float(z[-1])],
        "shape": "circ",
        "gamma": 0.0,
        "potMod": False,
        "stations": [float(v) for v in z],
        "d": [float(v) for v in d],
        "t": shell_thickness_m,
        "Cd": float(plat["drag_coefficient"]),
        "Ca": 1.0,
        "CdEnd": 0.6,
        "CaEnd": 0.6,
        "rho_shell": shell_density_kg_m3,
        "l_fill": [float(v) for v in lengths],
        "rho_fill": [float(v) for v in densities],
    }
    return {"potModMaster": 1, "members": [member]}, props


def raft_turbine(design: dict[str, Any], rotor: dict[str, Any]) -> dict:
    """RAFT's ``turbine`` section: RNA, tower member and the rotor's blade, airfoils and schedule."""
    t = design["turbine"]
    tilt = float(rotor["shaft_tilt_deg"])  # ours positive; RAFT's is minus this
    mass, cg_x, _ = rna_mass_cg(design)
    tower = t["tower"]
    z = [float(v) for v in tower["stations_z_m"]]
    geo = rotor["blade"]["stations_r_chord_twist"]
    ops = rotor["operating_points"]
    inertia = float(t["rna"].get("pitch_inertia_cg_kg_m2") or 0.0)
    return {
        "mRNA": mass,
        "IxRNA": inertia,
        "IrRNA": inertia,
        "xCG_RNA": cg_x / np.cos(np.radians(tilt)),
        "hHub": float(t["hub_height_m"]),
        "Fthrust": 0.0,
        "I_drivetrain": 0.0,
        "nBlades": int(rotor["n_blades"]),
        "Zhub": float(t["hub_height_m"]),
        "Rhub": float(rotor["hub_radius_m"]),
        "precone": -float(rotor["precone_deg"]),
        "shaft_tilt": -tilt,
        "overhang": -float(rotor["overhang_m"]),
        "aeroServoMod": 1,
        "env": {
            "rho": float(rotor["air_density_kg_m3"]),
            "mu": float(rotor["air_viscosity_kg_m_s"]),
            "shearExp": float(rotor["shear_exponent"]),
        },
        "blade": {
            "precurveTip": 0.0,
            "presweepTip": 0.0,
            "Rtip": float(rotor["tip_radius_m"]),
            "geometry": [[float(r), float(c), float(tw), 0.0, 0.0] for r, c, tw in geo],
            "airfoils": [[float(a), str(n)] for a, n in rotor["blade"]["airfoil_zones"]],
        },
        "airfoils": [
            {"name": name, "relative_thickness": float(af["relative_thickness"]), "data": af["polar"]}
            for name, af in rotor["airfoils"].items()
        ],
        "wt_ops": {"v": ops["wind_speed_m_s"], "pitch_op": ops["pitch_deg"], "omega_op": ops["rotor_speed_rpm"]},
        "gear_ratio": 1,
        # RAFT reads controller gains in every run; our rotor files carry none and aeroServoMod 1
        # (aerodynamics without the control loop) leaves them unused
        "pitch_control": {"GS_Angles": [0.0, 0.5], "GS_Kp": [0.0, 0.0], "GS_Ki": [0.0, 0.0], "Fl_Kp": 0.0},
        "torque_control": {"VS_KP": 0.0, "VS_KI": 0.0},
        "tower": {
            "name": "tower",
            "type": "rigid",
            "rA": [0.0, 0.0, z[0]],
            "rB": [0.0, 0.0, z[-1]],
            "shape": "circ",
            "gamma": 0.0,
            "stations": z,
            "d": [float(v) for v in tower["outer_diameter_m"]],
            "t": [float(v) for v in tower["wall_thickness_m"]],
            "Cd": 0.0,
            "Ca": 0.0,
            "CdEnd": 0.0,
            "CaEnd": 0.0,
            "rho_shell": float(tower["material_density_kg_m3"]),
            "l_fill": 0.0,
            "rho_fill": 0.0,
        },
    }


def raft_cases(cases: dict[str, dict[str, Any]]) -> dict:
    """RAFT's ``cases`` table of our cases (waves JONSWAP or still, wind on the operating rotor)."""
    rows = []
    for c in cases.values():
        wind = c.get("wind_speed_m_s")
        waves = c.get("hs_m") is not None
        rows.append(
            [
                float(wind or 0.0),
                0.0,
                float(c.get("turbulence_intensity") or 0.0),
                "operating" if wind else "parked",
                0.0,
                "JONSWAP" if waves else "still",
                float(c["tp_s"]) if waves else 0.0,
                float(c["hs_m"]) if waves else 0.0,
                0.0,
                float(c.get("gamma") or 0.0),
            ]
        )
    return {"keys": CASE_KEYS, "data": rows}


def raft_design(
    design: dict[str, Any],
    rotor: dict[str, Any],
    cases: dict[str, dict[str, Any]] | None = None,
    shell_thickness_m: float = 0.027,
    shell_density_kg_m3: float = 8500.0,
    min_freq_hz: float = 0.001,
) -> tuple[dict, dict]:
    """The RAFT design dictionary and the platform mass properties RAFT will derive from it."""
    platform, props = raft_platform(design, shell_thickness_m, shell_density_kg_m3)
    env = design["environment"]
    out = {
        "type": "input file for RAFT",
        "name": str(design["name"]),
        "settings": {"min_freq": min_freq_hz, "max_freq": 0.4, "XiStart": 0, "nIter": 10},
        "site": {
            "water_depth": float(env["water_depth_m"]),
            "rho_water": float(env.get("rho_water_kg_m3", 1025.0)),
            "rho_air": float(rotor["air_density_kg_m3"]),
            "mu_air": float(rotor["air_viscosity_kg_m_s"]),
            "shearExp": float(rotor["shear_exponent"]),
        },
        "turbine": raft_turbine(design, rotor),
        "platform": platform,
        "mooring": raft_mooring(design),
    }
    if cases:
        out["cases"] = raft_cases(cases)
    return out, props
