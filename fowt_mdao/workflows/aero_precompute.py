"""``fowt-mdao aero-precompute``: the aero table from CCBlade and pyconturb turbulence (paper Sec. 3.2).

For each mean wind speed: the steady operating point (the rotor file's control look-up table, or
the CCBlade schedule; see :func:`operating_point_of`), one turbulence box
(IEC Kaimal + coherence, pyconturb, one seed for all speeds), the rotor-effective wind, and for
each rotor inclination the quasi-steady thrust T(U_eff(t)) at the fixed operating point. Only the
turbulence standard deviation depends on TI, so each box is generated once at a reference TI and
its fluctuation rescaled (exact for the linear spectral synthesis). Shards per wind speed are
written atomically and reused on a re-run, so an interrupted precompute resumes.
"""

import importlib.metadata
import json
from pathlib import Path

import numpy as np
from tqdm import tqdm

from fowt_mdao.adapters.ccblade_rotor import CCBladeRotor
from fowt_mdao.adapters.turbulence import rotor_effective_wind, rotor_turbulence
from fowt_mdao.config.rotor_schema import Rotor
from fowt_mdao.io.aero_table_file import write_aero_table
from fowt_mdao.io.files import atomic_write, remove_stale_temporaries
from fowt_mdao.physics.aero import AeroTable, fourier_amplitudes
from fowt_mdao.physics.operating_schedule import (
    OperatingPoint,
    ScheduleLimits,
    operating_point,
    table_operating_point,
)

DEFAULT_WIND = (3, 4, 5, 6, 7, 8, 9, 10, 11, 11.4, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25)
DEFAULT_TI = (0.12, 0.14, 0.16)
DEFAULT_INCLINATION = (-2.5, 0.0, 2.5, 5.0, 7.5, 10.0)


def _savez(path: Path, **arrays) -> None:
    with path.open("wb") as fh:
        np.savez(fh, **arrays)


def schedule_limits(rotor: Rotor) -> ScheduleLimits:
    """Schedule limits of a rotor file."""
    c = rotor.control
    return ScheduleLimits(
        rotor.tip_radius_m,
        c.design_tip_speed_ratio,
        c.min_rotor_speed_rpm,
        c.max_rotor_speed_rpm,
        c.rated_mechanical_power,
    )


def operating_point_of(rotor: CCBladeRotor, lim: ScheduleLimits, u: float, choice: str) -> tuple[OperatingPoint, str]:
    """Operating point at ``u`` and its source: ``table`` (the rotor file's table) or ``solved``.

    ``choice`` ``table`` falls back to the solved schedule outside the table's wind-speed range.
    """
    ops = rotor.rotor.operating_points
    if choice == "table":
        op = table_operating_point(u, ops.wind_speed_m_s, ops.rotor_speed_rpm, ops.pitch_deg)
        if op is not None:
            return op, "table"
    return operating_point(u, lambda uu, w, p: rotor.loads(uu, w, p).power, lim), "solved"


def _shard(rotor: CCBladeRotor, lim: ScheduleLimits, u: float, tis, incls, settings: dict) -> dict:
    """All table entries of one mean wind speed."""
    op, source = operating_point_of(rotor, lim, u, settings["operating_point"])
    ti_ref = max(tis)
    box = rotor_turbulence(
        u,
        ti_ref,
        settings["hub_height"],
        rotor.rotor.tip_radius_m,
        settings["duration"],
        settings["dt"],
        settings["seed"],
        n_grid=settings["n_grid"],
        shear_exponent=rotor.rotor.shear_exponent,
    )
    u_eff = rotor_effective_wind(box, rotor.rotor.tip_radius_m, rotor.rotor.hub_radius_m)
    fluct = u_eff - u_eff.mean()
    n_keep = int(round(settings["f_max"] * settings["duration"]))
    span = 6.0 * ti_ref * u * max(1.0, fluct.std() / (ti_ref * u)) + 0.5
    u_curve = np.linspace(max(0.5, u - span), u + span, 41)
    out = {k: [] for k in ("thrust", "hub_moment", "power", "dthrust_du")}
    fft = np.zeros((len(tis), len(incls), n_keep), dtype=complex)
    for j, incl in enumerate(incls):
        steady = rotor.loads(u, op.rotor_speed_rpm, op.pitch_deg, incl)
        h = 0.05 * u
        tp = rotor.loads(u + h, op.rotor_speed_rpm, op.pitch_deg, incl).thrust
        tm = rotor.loads(u - h, op.rotor_speed_rpm, op.pitch_deg, incl).thrust
        curve = rotor.loads(
            u_curve, np.full_like(u_curve, op.rotor_speed_rpm), np.full_like(u_curve, op.pitch_deg), incl
        ).thrust
        out["thrust"].append(steady.thrust)
        out["hub_moment"].append(steady.hub_moment)
        out["power"].append(steady.power)
        out["dthrust_du"].append((tp - tm) / (2 * h))
        for i, ti in enumerate(tis):
            thrust_t = np.interp(u + fluct * (ti / ti_ref), u_curve, curve)
            fft[i, j] = fourier_amplitudes(thrust_t, n_keep)
    return {
        "rotor_speed_rpm": op.rotor_speed_rpm,
        "pitch_deg": op.pitch_deg,
        "operating_point_source": source,
        "thrust_fft": fft,
        **{k: np.array(v) for k, v in out.items()},
    }


def precompute(
    rotor_cfg: Rotor,
    out: Path,
    work: Path,
    hub_height: float,
    wind=DEFAULT_WIND,
    tis=DEFAULT_TI,
    incls=DEFAULT_INCLINATION,
    duration: float = 3600.0,
    dt: float = 0.25,
    seed: int = 1,
    n_grid: int = 7,
    f_max: float = 0.5,
    progress: bool = True,
    operating_point: str | None = None,
) -> AeroTable:
    """Build (or resume) the aero table and write it to ``out``.

    ``operating_point`` (``table`` or ``solved``) overrides the rotor file's ``control.operating_point``;
    the provenance records the choice and, per wind speed, the source used.
    """
    choice = operating_point or rotor_cfg.control.operating_point
    if choice not in ("table", "solved"):
        raise ValueError(f"operating_point must be 'table' or 'solved', got {choice!r}")
    settings = dict(
        operating_point=choice,
        hub_height=hub_height,
        duration=duration,
        dt=dt,
        seed=seed,
        n_grid=n_grid,
        f_max=f_max,
        wind=list(wind),
        ti=list(tis),
        inclination=list(incls),
    )
    key = json.dumps(settings, sort_keys=True)
    rotor = CCBladeRotor(rotor_cfg, hub_height)
    lim = schedule_limits(rotor_cfg)
    work.mkdir(parents=True, exist_ok=True)
    remove_stale_temporaries(work)  # of an interrupted earlier precompute (one process owns the folder)
    remove_stale_temporaries(Path(out).parent, Path(out).name)
    shards = []
    for u in tqdm(wind, desc="aero precompute (wind speeds)", disable=not progress):
        path = work / f"shard_U{u:05.2f}.npz"
        if path.exists():
            with np.load(path) as f:
                if str(f["settings"]) == key:
                    shards.append({k: f[k] for k in f.files if k != "settings"})
                    continue
        shard = _shard(rotor, lim, float(u), tis, incls, settings)
        atomic_write(path, lambda p, s=shard: _savez(p, settings=key, **s))
        shards.append(shard)
    versions = {p: importlib.metadata.version(p) for p in ("wisdem", "pyconturb", "numpy")}
    prov = dict(
        settings,
        rotor=rotor_cfg.name,
        operating_point_source=[str(s["operating_point_source"]) for s in shards],
        method="operating point from the control look-up table or the CCBlade steady schedule; "
        "pyconturb IEC Kaimal + coherence; disk-averaged rotor-effective wind; "
        "quasi-steady thrust at the fixed operating point",
        versions=versions,
        fowt_mdao=importlib.metadata.version("fowt_mdao"),
    )
    table = AeroTable(
        wind_speed=np.array(wind, float),
        turbulence_intensity=np.array(tis, float),
        inclination_deg=np.array(incls, float),
        rotor_speed_rpm=np.array([s["rotor_speed_rpm"] for s in shards], float),
        pitch_deg=np.array([s["pitch_deg"] for s in shards], float),
        thrust=np.stack([s["thrust"] for s in shards]),
        hub_moment=np.stack([s["hub_moment"] for s in shards]),
        power=np.stack([s["power"] for s in shards]),
        dthrust_du=np.stack([s["dthrust_du"] for s in shards]),
        thrust_fft=np.stack([s["thrust_fft"] for s in shards]),
        duration=duration,
        provenance=json.dumps(prov),
    )
    write_aero_table(out, table)
    return table
