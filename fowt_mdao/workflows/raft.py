"""``fowt-mdao import-raft`` and ``export-raft``: RAFT 2.0 design files in and out."""

import shutil
import tempfile
from collections.abc import Callable
from pathlib import Path

import numpy as np

from fowt_mdao.config import InputError, load_cases, load_design, load_rotor
from fowt_mdao.config.raft_import import raft_documents
from fowt_mdao.config.rotor_schema import Rotor
from fowt_mdao.config.yaml_reader import read_yaml
from fowt_mdao.io.files import write_yaml
from fowt_mdao.io.raft_export import raft_design

#: BEM frequencies of an imported design [rad/s]: the shipped designs' 40-value grid
BEM_OMEGA = [round(0.05 * k, 2) for k in range(1, 31)] + [round(1.5 + 0.1 * k, 1) for k in range(1, 11)]


def rated_power(rotor: dict, hub_height: float) -> tuple[float, float]:
    """Rated power [W] and wind speed [m/s] of a rotor document from its own operating table (CCBlade).

    Above rated the table pitches to hold the power, so the rated power is the median CCBlade
    power of the pitched points; the rated wind speed is where the unpitched points' power
    reaches it (linear between table points).
    """
    from fowt_mdao.adapters.ccblade_rotor import CCBladeRotor

    model = CCBladeRotor(Rotor.model_validate(rotor), hub_height)
    ops = rotor["operating_points"]
    v, pitch, rpm = (np.asarray(ops[k], float) for k in ("wind_speed_m_s", "pitch_deg", "rotor_speed_rpm"))
    power = np.asarray(model.loads(v, rpm, pitch).power, float)
    pitched = pitch > 1e-6
    if not pitched.any():
        return float(power.max()), float(v[int(np.argmax(power))])
    rated = float(np.median(power[pitched]))
    below = ~pitched & (v < v[pitched][0])
    rising = np.maximum.accumulate(power[below])
    return rated, float(np.interp(rated, rising, v[below])) if rising[-1] >= rated else float(v[pitched][0])


def import_raft(
    raft_path: str, out: str, aero_table: str | None = None, echo: Callable[[str], None] = print
) -> dict[str, Path]:
    """Write ``design.yaml``, ``rotor.yaml`` and ``cases.yaml`` for a RAFT design into ``out``.

    All three are validated with our loaders before any is written to ``out``; nothing is left
    half-written. ``aero_table``: a shipped table name or ``.npz`` path for the rotor (default
    ``aero_table.npz`` beside the design, which ``fowt-mdao aero-precompute`` builds; wave-only
    cases run without it).
    """
    path = Path(raft_path)
    design, rotor, cases, skipped = raft_documents(path, read_yaml(path))
    hub = design["turbine"]["hub_height_m"]
    power, rated_speed = rated_power(rotor, hub)
    rotor["control"] |= {"rated_electrical_power_W": power, "rated_m_s": rated_speed}
    design["turbine"] |= {"rotor_file": "rotor.yaml", "aero_table": aero_table or "aero_table.npz"}
    design["hydro"] = {"fallback": "capytaine", "omega_rad_s": BEM_OMEGA}
    source = f"Imported from the RAFT design {path.name} by `fowt-mdao import-raft`."
    docs = {
        "design.yaml": (design, f"{source} Units are in the key names (SI); z up, waterline 0."),
        "rotor.yaml": (
            rotor,
            f"{source} Precone, tilt and overhang in CCBlade's signs (RAFT's negated). The control limits come "
            "from RAFT's wt_ops table; the rated power is the median CCBlade power of its pitched points, the "
            "generator efficiency 1: replace them with the turbine's own values.",
        ),
        "cases.yaml": (
            {"name": f"RAFT cases of {path.name}", "cases": cases},
            source + "".join(f"\nLeft out: {why}" for why in skipped),
        ),
    }
    if not cases:
        docs.pop("cases.yaml")
    out_dir = Path(out)
    out_dir.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(dir=out_dir) as tmp:
        for name, (doc, header) in docs.items():
            write_yaml(Path(tmp) / name, doc, header)
        try:
            load_rotor(Path(tmp) / "rotor.yaml")
            load_design(Path(tmp) / "design.yaml")
            if "cases.yaml" in docs:
                load_cases(Path(tmp) / "cases.yaml")
        except InputError as exc:
            raise InputError(path, f"(imported as {Path(exc.file).name}) {exc.key}", exc.value, exc.allowed) from None
        written = {name: out_dir / name for name in docs}
        for name, target in written.items():
            shutil.move(Path(tmp) / name, target)
    for why in skipped:
        echo(f"  left out: {why}")
    echo(f"  mass {design['platform']['mass_kg']:.6g} kg, CG {design['platform']['cg_z_m']:.3f} m (shell + ballast)")
    if not aero_table:
        echo(
            f"  wind cases need the rotor's aero table: fowt-mdao aero-precompute --rotor {out_dir / 'rotor.yaml'} "
            f"--hub-height {hub:g} --out {out_dir / 'aero_table.npz'}"
        )
    return written


def export_raft(design_path: str, out: str, cases_path: str | None = None, echo: Callable[[str], None] = print) -> dict:
    """Write a design (and optionally its cases) as a RAFT 2.0 input file; returns the mass check.

    RAFT derives the platform's mass from the spar member: the report gives ours beside the one
    RAFT will compute (mass and CG equal by construction, the pitch inertia follows the geometry).
    """
    design = load_design(design_path)
    rotor = load_rotor(design.turbine.rotor_file)
    cases = load_cases(cases_path).model_dump(mode="json")["cases"] if cases_path else None
    doc, props = raft_design(design.model_dump(mode="json"), rotor.model_dump(mode="json"), cases)
    plat = design.platform
    header = (
        f"RAFT 2.0 input written by `fowt-mdao export-raft` from {Path(design_path).name}. The spar's shell "
        f"(0.027 m, 8500 kg/m^3) and keel ballast give RAFT mass {props['mass']:.6g} kg and CG "
        f"{props['cg_z']:.3f} m (ours {plat.mass_kg:.6g} kg, {plat.cg_z_m:.3f} m); RAFT's pitch inertia "
        f"follows the geometry: {props['pitch_inertia_cg']:.4g} kg m^2 about the CG (ours "
        f"{plat.pitch_inertia_cg_kg_m2:.4g}). settings.min_freq 0.001 Hz: RAFT's default 0.005 Hz misses the "
        "spar's resonances."
    )
    write_yaml(Path(out), doc, header)
    report = {
        "mass_kg": {"ours": plat.mass_kg, "raft": props["mass"]},
        "cg_z_m": {"ours": plat.cg_z_m, "raft": props["cg_z"]},
        "pitch_inertia_cg_kg_m2": {"ours": plat.pitch_inertia_cg_kg_m2, "raft": props["pitch_inertia_cg"]},
    }
    echo(
        f"  RAFT pitch inertia {props['pitch_inertia_cg']:.4g} kg m^2 (ours {plat.pitch_inertia_cg_kg_m2:.4g}); "
        f"mass and CG as ours"
    )
    return report
