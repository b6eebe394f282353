"""Rotor thrust at the table operating point versus the solved CCBlade schedule (11.4 and 15.1 m/s, TI 0.14).

For each wind speed and each ``control.operating_point`` choice (``table``: interpolated in the rotor
file's operating-point table; ``solved``: TSR tracking, then the pitch for rated mechanical power):
rotor speed, pitch, the steady thrust along the shaft (shaft tilt only: the table's 0-deg added
inclination), dT/dU (central difference, as the precompute), and the quasi-steady mean of the
turbulent thrust, mean of T(U + u'_eff(t)) over the 1 h record, with u'_eff the rotor-effective
fluctuation of the same pyconturb box the precompute uses (seed, grid and step from the shipped
table's provenance). The aero-table lookups (shipped table; the table built with the solved schedule,
if given) are listed beside. At rated, the thrust is compared with the paper's Table 2 value and the
rotor weight's component along the tilted shaft is printed as a check only (not an aerodynamic load).

Run ``.venv/bin/python benchmarks/aero_operating_point.py`` (about 10 s). Not a test.
"""

import argparse
import json
from pathlib import Path

import numpy as np

from fowt_mdao.adapters.ccblade_rotor import CCBladeRotor
from fowt_mdao.adapters.turbulence import rotor_effective_wind, rotor_turbulence
from fowt_mdao.config import load_rotor
from fowt_mdao.io.aero_table_file import provenance, read_aero_table
from fowt_mdao.physics.aero import lookup
from fowt_mdao.workflows.aero_precompute import operating_point_of, schedule_limits

ROOT = Path(__file__).resolve().parents[1]
WIND = (11.4, 15.1)
TI = 0.14
PAPER_RATED_THRUST = 805.11e3  # N, paper Table 2
GRAVITY = 9.80665


def rotor_part_mass() -> float:
    """Rotor (blades + hub) mass [kg] of the reference design's RNA parts (NREL 5 MW definition)."""
    from fowt_mdao.config import load_design

    parts = load_design(ROOT / "inputs" / "oc3_reference.yaml").turbine.rna.parts
    return next(p.mass_kg for p in parts if p.name == "rotor")


def quasi_steady_mean(rotor: CCBladeRotor, u: float, rpm: float, pitch: float, fluct: np.ndarray) -> float:
    """Mean of T(u + fluct(t)) at a fixed operating point, through a 41-point thrust curve."""
    span = 6.0 * max(fluct.std(), 0.05 * u) + 0.5
    grid = np.linspace(max(0.5, u - span), u + span, 41)
    curve = rotor.loads(grid, np.full_like(grid, rpm), np.full_like(grid, pitch)).thrust
    return float(np.interp(u + fluct, grid, curve).mean())


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rotor", default=str(ROOT / "inputs" / "nrel5mw_rotor.yaml"))
    ap.add_argument("--table", default=str(ROOT / "fowt_mdao" / "data" / "aero_nrel5mw.npz"))
    ap.add_argument("--solved-table", default="/tmp/aero_nrel5mw_solved.npz", help="table built with 'solved'")
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results_aero_operating_point.json"))
    args = ap.parse_args()
    cfg = load_rotor(args.rotor)
    tables = {"table": read_aero_table(Path(args.table))}
    if Path(args.solved_table).exists():
        tables["solved"] = read_aero_table(Path(args.solved_table))
    prov = provenance(tables["table"])
    rotor, lim = CCBladeRotor(cfg, prov["hub_height"]), schedule_limits(cfg)
    rows = []
    for u in WIND:
        box = rotor_turbulence(
            u,
            TI,
            prov["hub_height"],
            cfg.tip_radius_m,
            prov["duration"],
            prov["dt"],
            prov["seed"],
            n_grid=prov["n_grid"],
            shear_exponent=cfg.shear_exponent,
        )
        u_eff = rotor_effective_wind(box, cfg.tip_radius_m, cfg.hub_radius_m)
        fluct = u_eff - u_eff.mean()
        for choice in ("table", "solved"):
            op, source = operating_point_of(rotor, lim, u, choice)
            h = 0.05 * u
            t_plus, t_minus = (rotor.loads(u + s * h, op.rotor_speed_rpm, op.pitch_deg).thrust for s in (1, -1))
            table = tables.get(choice)
            rows.append(
                dict(
                    wind_speed=u,
                    choice=choice,
                    source=source,
                    rotor_speed_rpm=op.rotor_speed_rpm,
                    pitch_deg=op.pitch_deg,
                    thrust_steady_N=rotor.loads(u, op.rotor_speed_rpm, op.pitch_deg).thrust,
                    thrust_turbulent_mean_N=quasi_steady_mean(rotor, u, op.rotor_speed_rpm, op.pitch_deg, fluct),
                    dthrust_du_N_s_m=(t_plus - t_minus) / (2 * h),
                    thrust_table_lookup_N=None if table is None else lookup(table, u, TI, 0.0).thrust,
                    u_eff_std_m_s=float(fluct.std()),
                )
            )
    rated = next(r for r in rows if r["wind_speed"] == 11.4 and r["choice"] == "table")
    rotor_mass = rotor_part_mass()
    weight_along_shaft = rotor_mass * GRAVITY * np.sin(np.deg2rad(cfg.shaft_tilt_deg))
    check = dict(
        paper_rated_thrust_N=PAPER_RATED_THRUST,
        rated_thrust_steady_N=rated["thrust_steady_N"],
        ratio_to_paper=rated["thrust_steady_N"] / PAPER_RATED_THRUST,
        rotor_mass_kg=rotor_mass,
        rotor_weight_along_shaft_N=float(weight_along_shaft),
        steady_plus_weight_N=float(rated["thrust_steady_N"] + weight_along_shaft),
    )
    Path(args.out).write_text(json.dumps(dict(ti=TI, inclination_added_deg=0.0, rows=rows, rated=check), indent=2))
    print(
        "| U [m/s] | choice | rpm | pitch [deg] | T steady [kN] | mean T(U_eff) [kN] | dT/dU [kN s/m] | lookup [kN] |"
    )
    print("|---|---|---|---|---|---|---|---|")
    for r in rows:
        lk = "-" if r["thrust_table_lookup_N"] is None else f"{r['thrust_table_lookup_N'] / 1e3:.1f}"
        print(
            f"| {r['wind_speed']:g} | {r['choice']} | {r['rotor_speed_rpm']:.3f} | {r['pitch_deg']:.3f} | "
            f"{r['thrust_steady_N'] / 1e3:.1f} | {r['thrust_turbulent_mean_N'] / 1e3:.1f} | "
            f"{r['dthrust_du_N_s_m'] / 1e3:.1f} | {lk} |"
        )
    print(
        f"\nrated (11.4 m/s, table): thrust along the shaft {check['rated_thrust_steady_N'] / 1e3:.1f} kN = "
        f"{check['ratio_to_paper']:.3f} x paper Table 2 ({PAPER_RATED_THRUST / 1e3:.2f} kN); check only: rotor "
        f"weight along the {cfg.shaft_tilt_deg:g} deg shaft {weight_along_shaft / 1e3:.1f} kN "
        f"(sum {check['steady_plus_weight_N'] / 1e3:.1f} kN)"
    )
    print(f"written {args.out}")


if __name__ == "__main__":
    main()
