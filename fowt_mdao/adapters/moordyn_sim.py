"""Dynamic lumped-mass mooring line under prescribed platform motion, with MoorDyn v2 (Sec. 4.2.1).

The paper's mooring surrogate learns the fairlead loads of the upwind line that MoorDyn computes
inside OpenFAST (Table 14). Here one line of a :class:`MooringLayout` is simulated on its own: its
anchor is a fixed point and its fairlead a MoorDyn ``Coupled`` point that follows the platform's
in-plane motion (surge, heave, pitch) rigidly, with the same kinematics as
:func:`fowt_mdao.physics.mooring.fairlead_positions`. With the motion prescribed, the lines
do not interact, so simulating only the line asked for is exact.

Model: ``n_segments`` lumped-mass segments of studless chain (volume-equivalent diameter, mass per
length and EA from :class:`ChainProperties`; normal/axial drag and added-mass coefficients of
Table 11, with respect to the volume-equivalent diameter as MoorPy exports them to MoorDyn),
internal axial damping as a fraction of critical, seabed contact by MoorDyn's default bottom
stiffness and damping (3e6 Pa/m, 3e5 Pa s/m), no waves or current. MoorDyn's stationary solver
finds the initial equilibrium at the first sample, so the record starts at rest.

Coupling: between samples t_k and t_k+1 the fairlead moves with the constant velocity
(x_k+1 - x_k) / (t_k+1 - t_k), which MoorDyn extrapolates from x_k; the fairlead therefore passes
exactly through every sample (piecewise-linear motion). The loads are those of the line on the
platform, ``Fnet - M a`` of the fairlead node: MoorDyn's net force on the coupled point (last
segment's tension plus the weight, buoyancy, drag and seabed force of the half segment lumped
there) less the inertia of that half segment (mass and added mass), which the platform carries;
``a`` is the record's acceleration by central differences. This is the quantity MoorPy's fairlead
force describes: on the OC3 reference design the static tension agrees with MoorPy within 0.15 %,
whereas the top segment's own tension (``GetLineFairTen``) is 1.4 % lower.

Sign conventions are those of :class:`FairleadLoads`: ``fx`` horizontal along the direction from
the fairlead to the anchor, ``fz`` positive downward, ``tension`` = hypot(fx, fz).

Time step: MoorDyn integrates with RK2 at ``dt_internal`` (default :func:`default_time_step`,
0.0041 s for OC3 with 20 segments, set by seabed contact rather than by the axial CFL limit);
each sample interval is one ``moordyn.Step`` call. Cost on one CPU core for OC3 (20 segments):
1.2 ms per simulated second with 0.05 s samples (0.73 s for 600 s, 3.9 s for a 1 h record of
72,000 samples), 0.95 ms with 0.5 s samples (the internal steps alone).

The record should start at rest: a fairlead velocity jump dv at the first sample launches an
axial wave of dv sqrt(EA m) (10 kN for 5 cm/s on OC3), which is physics, not start-up noise.
"""

import contextlib
import ctypes
import math
import os
import tempfile
import time as _time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fowt_mdao.adapters import require
from fowt_mdao.adapters.mooring_table import FairleadLoads
from fowt_mdao.physics.mooring import MooringLayout, fairlead_positions
from fowt_mdao.physics.physics_errors import MooringError

CHAIN_HYDRO_KEYS = (
    "normal_drag_coefficient",
    "axial_drag_coefficient",
    "normal_added_mass_coefficient",
    "axial_added_mass_coefficient",
)
KBOT, CBOT = 3.0e6, 3.0e5  # MoorDyn's default seabed stiffness [Pa/m] and damping [Pa s/m]
THRESH_IC = 1e-5  # MoorDyn's default 1e-3 leaves a 150 N (2e-4) drift over the first minute on OC3


class MoorDynError(MooringError):
    """MoorDyn failed: bad input, no initial equilibrium, or a numerical blow-up (NaN, absurd tension)."""


@dataclass(frozen=True)
class MoorDynLoads(FairleadLoads):
    """Fairlead loads of one line from MoorDyn [N], per sample of the prescribed motion."""

    time: np.ndarray  # [s], the samples of the motion record
    line: int  # zero-based line index in the layout
    dt_internal: float  # MoorDyn's integration step dtM [s]
    wall_time_s: float  # set-up, initial equilibrium and time stepping


def segment_natural_period(layout: MooringLayout, n_segments: int) -> float:
    """Axial natural period of one segment's mass on its EA spring [s] (MoorDyn's CFL reference)."""
    d = layout.nominal_diameter
    seg = layout.unstretched_length / n_segments
    mass = layout.chain.mass_per_length(d) * seg
    return 2.0 * math.pi * math.sqrt(mass * seg / layout.chain.axial_stiffness(d))


def default_time_step(layout: MooringLayout, n_segments: int, rho: float, normal_added_mass: float) -> float:
    """Stable RK2 step dtM [s]: the smaller of the axial and the seabed-contact limits, with margin.

    Axial: 0.1 of :func:`segment_natural_period` (the fastest lumped mode has twice its frequency).
    Seabed: a resting node is a spring-damper on the seabed whose damping rate
    ``cBot d_vol / (m + Ca rho pi d_vol^2 / 4)`` (341 1/s for OC3) bounds explicit RK2 at
    2 / rate; MoorDyn indeed diverges on OC3 between 0.006 and 0.007 s. The default takes 0.7
    of that bound (0.0041 s for OC3), where tension statistics agree with 0.002 s within 1e-4.
    """
    d = layout.nominal_diameter
    d_vol = layout.chain.volumetric_diameter(d)
    mass = layout.chain.mass_per_length(d) + normal_added_mass * rho * math.pi * d_vol**2 / 4.0
    return min(0.1 * segment_natural_period(layout, n_segments), 0.7 * 2.0 * mass / (CBOT * d_vol))


def simulate_fairlead_loads(
    layout: MooringLayout,
    water_depth: float,
    rho: float,
    g: float,
    time: np.ndarray,
    surge: np.ndarray,
    heave: np.ndarray,
    pitch: np.ndarray,
    chain: dict,
    n_segments: int = 20,
    dt_internal: float | None = None,
    work_dir: Path | None = None,
    line: int | None = None,
    damping_ratio: float = 0.8,
    max_strain: float = 0.02,
) -> MoorDynLoads:
    """Fairlead loads of one mooring line for a prescribed platform motion record, with MoorDyn.

    Parameters
    ----------
    layout : MooringLayout
        Mooring geometry and chain; the anchor lies on the seabed at ``layout.anchor_z``.
    water_depth, rho, g : float
        Environment [m, kg/m^3, m/s^2].
    time : np.ndarray
        Strictly increasing sample times [s], shape (n,); the first sample is the equilibrium start.
    surge, heave : np.ndarray
        Platform translations at the origin [m], shape (n,).
    pitch : np.ndarray
        Platform pitch [rad], shape (n,), positive moving points above the origin towards +x.
    chain : dict
        Hydrodynamic coefficients of Table 11, with respect to the volume-equivalent diameter:
        ``normal_drag_coefficient``, ``axial_drag_coefficient``, ``normal_added_mass_coefficient``,
        ``axial_added_mass_coefficient`` (further keys are ignored).
    n_segments : int
        Lumped-mass segments of the line.
    dt_internal : float, optional
        MoorDyn's integration step dtM [s]; default 0.1 of :func:`segment_natural_period`,
        never longer than the shortest sample interval.
    work_dir : Path, optional
        Folder for the MoorDyn input file and console log (kept); a temporary folder by default.
    line : int, optional
        Zero-based line index; the layout's upwind line by default.
    damping_ratio : float
        Internal axial damping as a fraction of critical (MoorDyn ``BA/-zeta``; 0.8 as in OC3's model).
    max_strain : float
        Fairlead tension above ``max_strain * EA`` counts as a blow-up.

    Returns
    -------
    MoorDynLoads
        Tension, fx (towards the anchor), fz (downward) at every sample [N].

    Raises
    ------
    ValueError
        If the record is malformed (shapes, non-finite values, non-increasing time, chain keys).
    MoorDynError
        If MoorDyn rejects the input, finds no initial equilibrium or the integration blows up.

    """
    md = require("moordyn", "moordyn")
    start = _time.perf_counter()
    time = np.asarray(time, float)
    motion = [np.asarray(a, float) for a in (surge, heave, pitch)]
    _check_record(time, motion, chain, n_segments)
    line = layout.upwind_line if line is None else line
    pos = fairlead_positions(layout, *motion, line)
    step = np.diff(time)
    vel = np.diff(pos, axis=0) / step[:, None]  # constant over each interval: exact at the samples
    acc = np.gradient(np.gradient(pos, time, axis=0), time, axis=0) if time.size > 2 else np.zeros_like(pos)
    dtm = dt_internal or default_time_step(layout, n_segments, rho, chain["normal_added_mass_coefficient"])
    if step.size:
        dtm = min(dtm, float(step.min()))
    psi = layout.headings[line]
    anchor = np.array([layout.anchor_radius * math.cos(psi), layout.anchor_radius * math.sin(psi), layout.anchor_z])
    t_limit = max_strain * layout.chain.axial_stiffness(layout.nominal_diameter)

    with contextlib.ExitStack() as stack:
        folder = Path(work_dir) if work_dir is not None else Path(stack.enter_context(tempfile.TemporaryDirectory()))
        folder.mkdir(parents=True, exist_ok=True)
        infile = folder / "mooring.dat"
        infile.write_text(
            _input_file(layout, water_depth, rho, g, chain, n_segments, dtm, damping_ratio, anchor, pos[0])
        )
        log = folder / "moordyn_console.log"
        force = np.empty((time.size, 3))
        with _silenced(log):
            try:
                system = md.Create(str(infile))
            except Exception as exc:
                raise MoorDynError(f"MoorDyn could not load its input file: {exc}{_tail(log)}") from exc
            try:
                if md.Init(system, list(pos[0]), [0.0, 0.0, 0.0]) != 0:
                    raise MoorDynError(f"MoorDyn found no initial equilibrium{_tail(log)}")
                point = md.GetPoint(system, 2)
                force[0] = _platform_force(md, point, md.GetPointForce(point), acc[0])
                for k in range(step.size):
                    try:
                        f = md.Step(system, list(pos[k]), list(vel[k]), float(time[k]), float(step[k]))
                    except Exception as exc:
                        raise MoorDynError(
                            f"MoorDyn integration failed at t = {time[k + 1]:.3f} s: {exc}{_tail(log)}"
                        ) from exc
                    force[k + 1] = _platform_force(md, point, f, acc[k + 1])
                    if not np.all(np.isfinite(force[k + 1])) or np.linalg.norm(force[k + 1]) > t_limit:
                        raise MoorDynError(
                            f"MoorDyn blew up at t = {time[k + 1]:.3f} s: fairlead force "
                            f"{np.linalg.norm(force[k + 1]):.4g} N exceeds {max_strain:.0%} strain of EA "
                            f"({t_limit:.4g} N) or is not finite"
                        )
            finally:
                md.Close(system)
    # force of the line on the platform; project on the horizontal direction to the anchor
    to_anchor = anchor[:2] - pos[:, :2]
    to_anchor /= np.linalg.norm(to_anchor, axis=1, keepdims=True)
    fx = np.einsum("ij,ij->i", force[:, :2], to_anchor)
    fz = -force[:, 2]
    return MoorDynLoads(
        tension=np.linalg.norm(force, axis=1),
        fx=fx,
        fz=fz,
        time=time,
        line=line,
        dt_internal=dtm,
        wall_time_s=_time.perf_counter() - start,
    )


def _check_record(time: np.ndarray, motion: list[np.ndarray], chain: dict, n_segments: int) -> None:
    """Raise ``ValueError`` for a malformed motion record or chain dictionary."""
    if time.ndim != 1 or time.size == 0 or any(a.shape != time.shape for a in motion):
        raise ValueError("moordyn: time, surge, heave and pitch must be 1-D arrays of the same length")
    if not all(np.all(np.isfinite(a)) for a in (time, *motion)):
        raise ValueError("moordyn: the motion record must be finite")
    if time.size > 1 and np.any(np.diff(time) <= 0.0):
        raise ValueError("moordyn: time must be strictly increasing")
    missing = [k for k in CHAIN_HYDRO_KEYS if k not in chain]
    if missing:
        raise ValueError(f"moordyn: chain coefficients missing: {', '.join(missing)}")
    if n_segments < 2:
        raise ValueError(f"moordyn: n_segments must be at least 2, got {n_segments}")


def _platform_force(md, point, fnet, acc: np.ndarray) -> np.ndarray:
    """Force of the line on the platform: the coupled point's net force less its node's inertia."""
    mass = np.asarray(md.GetPointM(point), float).reshape(3, 3)
    return np.asarray(fnet, float) - mass @ acc


def _input_file(
    layout: MooringLayout,
    water_depth: float,
    rho: float,
    g: float,
    chain: dict,
    n_segments: int,
    dtm: float,
    damping_ratio: float,
    anchor: np.ndarray,
    fairlead: np.ndarray,
) -> str:
    """MoorDyn v2 input file: one chain line from a fixed anchor to a coupled fairlead point."""
    d = layout.nominal_diameter
    props = layout.chain
    ax, ay, az = anchor
    fx, fy, fz = fairlead
    return f"""--------------------- MoorDyn Input File ------------------------------------
fowt_mdao: one catenary chain line, fairlead coupled to prescribed platform motion
---------------------- LINE TYPES ----------------------------------------------
TypeName  Diam  Mass/m  EA  BA/-zeta  EI  Cd  Ca  CdAx  CaAx
(name)  (m)  (kg/m)  (N)  (N-s/-)  (N-m^2)  (-)  (-)  (-)  (-)
chain  {props.volumetric_diameter(d):.10g}  {props.mass_per_length(d):.10g}  {props.axial_stiffness(d):.10g}  \
{-damping_ratio:.6g}  0  {chain["normal_drag_coefficient"]:.6g}  {chain["normal_added_mass_coefficient"]:.6g}  \
{chain["axial_drag_coefficient"]:.6g}  {chain["axial_added_mass_coefficient"]:.6g}
---------------------- POINTS --------------------------------------------------
ID  Attachment  X  Y  Z  Mass  Volume  CdA  Ca
(#)  (-)  (m)  (m)  (m)  (kg)  (m^3)  (m^2)  (-)
1  Fixed  {ax:.10g}  {ay:.10g}  {az:.10g}  0  0  0  0
2  Coupled  {fx:.10g}  {fy:.10g}  {fz:.10g}  0  0  0  0
---------------------- LINES ---------------------------------------------------
ID  LineType  AttachA  AttachB  UnstrLen  NumSegs  LineOutputs
(#)  (name)  (#)  (#)  (m)  (-)  (-)
1  chain  1  2  {layout.unstretched_length:.10g}  {n_segments:d}  -
---------------------- OPTIONS -------------------------------------------------
0  writeLog  no log file
{dtm:.10g}  dtM  internal time step (s)
RK2  tScheme  time integrator
{g:.10g}  g  gravity (m/s^2)
{rho:.10g}  rho  water density (kg/m^3)
{water_depth:.10g}  WtrDpth  water depth (m)
{KBOT:.10g}  kBot  seabed stiffness (Pa/m)
{CBOT:.10g}  cBot  seabed damping (Pa-s/m)
{THRESH_IC:.10g}  threshIC  relative tension change for a converged initial condition
120  TmaxIC  maximum time for the initial condition solve (s)
1  disableOutput  no output files
1  disableOutTime  no time-step printing
--------------------- need this line -------------------------------------------
"""


@contextlib.contextmanager
def _silenced(log: Path) -> Iterator[None]:
    """Send C-level stdout and stderr into ``log`` (MoorDyn prints its set-up to the console)."""
    libc = ctypes.CDLL(None)
    saved = [os.dup(1), os.dup(2)]
    with open(log, "ab") as sink:
        libc.fflush(None)
        os.dup2(sink.fileno(), 1)
        os.dup2(sink.fileno(), 2)
        try:
            yield
        finally:
            libc.fflush(None)
            os.dup2(saved[0], 1)
            os.dup2(saved[1], 2)
            for fd in saved:
                os.close(fd)


def _tail(log: Path, n: int = 8) -> str:
    """Last lines of MoorDyn's console log, for error messages."""
    ctypes.CDLL(None).fflush(None)
    try:
        lines = [s for s in log.read_text(errors="replace").splitlines() if s.strip()]
    except OSError:
        return ""
    return ("\nMoorDyn said:\n  " + "\n  ".join(lines[-n:])) if lines else ""
