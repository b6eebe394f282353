"""Independent BEM reference for axisymmetric spars: HAMS run through pyHAMS.

Test-support module.  It builds a quadrilateral panel mesh of a body of
revolution, runs the HAMS Fortran solver in-process (``pyhams._hams``) and
converts its WAMIT-style ``Buoy.1`` / ``Buoy.3`` output back to SI units, so
that the Capytaine-based coefficients of ``fowt_mdao`` can be cross-checked.

Notes
-----
* HAMS hard-codes ``RHO = 1025`` and ``G = 9.80665`` (``WavDynMods.f90``).  The
  WAMIT-style output is divided by HAMS' own ``RHO`` (and ``G``), so the
  results are rescaled here with the ``rho`` / ``g`` passed by the caller; the
  dispersion relation inside HAMS always uses ``g = 9.80665``.
* ``pyhams.pyhams.write_control_file`` writes ``-waterDepth`` and HAMS reads a
  negative depth as infinite depth, so the depth is passed negated.
* Irregular-frequency removal is not used (it needs a lid mesh).  For the OC3
  spar the first irregular frequency is above ~2.2 rad/s.
* Finite depth is ~50x slower than ``water_depth=numpy.inf`` and, on coarse
  meshes, inaccurate: for the OC3 spar at 320 m and omega = 1 rad/s
  (kh ~ 33) A11 is 5 % above the deep-water value at ``panel_size=2`` and
  1 % above at ``panel_size=1``, while the deep-water result is mesh-converged.
  Prefer ``numpy.inf`` whenever kh > ~3.
* Excitation is in the WAMIT (``exp(+i omega t)``) convention; it is the
  complex conjugate of Capytaine's (``exp(-i omega t)``) excitation.
* HAMS runs in-process: a Fortran ``STOP`` (e.g. a bad input file) ends the
  Python process, and calls must not run concurrently in one process.
"""

from __future__ import annotations

import contextlib
import math
import os
import tempfile
import time
import warnings
from pathlib import Path

import numpy as np

_HAMS_G = 9.80665
_PAIRS = ((1, 1), (3, 3), (5, 5), (1, 5))


def _meridian(profile_z: np.ndarray, profile_r: np.ndarray, panel_size: float) -> tuple[np.ndarray, np.ndarray]:
    """Discretise the meridian: keel centre, keel edge, side up to the waterline."""
    z = np.asarray(profile_z, dtype=float)
    r = np.asarray(profile_r, dtype=float)
    if z.ndim != 1 or z.shape != r.shape or z.size < 2:
        raise ValueError("profile_z and profile_r must be 1-D arrays of equal length >= 2")
    if np.any(np.diff(z) < 0.0) or z[0] >= 0.0 or abs(z[-1]) > 1e-9:
        raise ValueError("profile_z must ascend from the keel (z < 0) to the waterline z = 0")
    if np.any(r[1:] <= 0.0) or r[0] < 0.0:
        raise ValueError("profile_r must be positive (the keel radius may be zero)")
    if r[0] > 0.0:  # close the bottom with a disk meshed from the axis outwards
        z, r = np.r_[z[0], z], np.r_[0.0, r]
    r_out, z_out = [r[0]], [z[0]]
    for i in range(z.size - 1):
        length = math.hypot(r[i + 1] - r[i], z[i + 1] - z[i])
        if length == 0.0:
            continue
        s = np.linspace(0.0, 1.0, max(1, math.ceil(length / panel_size)) + 1)[1:]
        r_out.extend(r[i] + s * (r[i + 1] - r[i]))
        z_out.extend(z[i] + s * (z[i + 1] - z[i]))
    return np.array(r_out), np.array(z_out)


def _revolve(r_m: np.ndarray, z_m: np.ndarray, n_theta: int, half: bool) -> tuple[np.ndarray, list[list[int]]]:
    """Revolve the meridian into nodes and panels (0-based vertex indices).

    Vertices run counter-clockwise seen from the fluid (right-hand normal out of the body, the
    WAMIT/HAMS convention); axis nodes give triangles.  ``half`` meshes only y >= 0 (HAMS ISY = 1).
    """
    n_cols = n_theta // 2 + 1 if half else n_theta
    theta = np.linspace(0.0, np.pi, n_cols) if half else 2.0 * np.pi * np.arange(n_theta) / n_theta
    nodes: list[tuple[float, float, float]] = []
    index = np.empty((r_m.size, n_cols), dtype=int)
    for k, (r, z) in enumerate(zip(r_m, z_m, strict=True)):
        if r == 0.0:
            index[k, :] = len(nodes)
            nodes.append((0.0, 0.0, z))
            continue
        index[k, :] = np.arange(len(nodes), len(nodes) + n_cols)
        nodes.extend((r * math.cos(t), r * math.sin(t), z) for t in theta)
    panels = []
    for k in range(r_m.size - 1):
        for j in range(n_cols - 1 if half else n_theta):
            j1 = (j + 1) % n_cols
            quad = [index[k, j], index[k, j1], index[k + 1, j1], index[k + 1, j]]
            panels.append(list(dict.fromkeys(int(v) for v in quad)))  # drop repeated axis node
    return np.array(nodes), panels


def _check_normals(nodes: np.ndarray, panels: list[list[int]], r_m: np.ndarray, z_m: np.ndarray, half: bool) -> None:
    """Check outward normals: the divergence-theorem volume must be positive and consistent."""
    volume = 0.0
    for p in panels:
        v = nodes[p]
        area = 0.5 * (np.cross(v[2] - v[0], v[3] - v[1]) if len(p) == 4 else np.cross(v[1] - v[0], v[2] - v[0]))
        volume += v[:, 2].mean() * area[2]  # V = int z n_z dS; the open waterplane (z = 0) adds nothing
    volume *= 2.0 if half else 1.0
    dz = np.diff(z_m)
    exact = np.pi * np.sum(dz * (r_m[:-1] ** 2 + r_m[:-1] * r_m[1:] + r_m[1:] ** 2) / 3.0)
    if not 0.85 * exact < volume < 1.05 * exact:
        raise RuntimeError(f"mesh normals are inconsistent: volume {volume:.4g} vs {exact:.4g} m^3")


def _write_pnl(path: Path, nodes: np.ndarray, panels: list[list[int]], half: bool) -> None:
    """Write a HAMS ``HullMesh.pnl`` file (1-based indices)."""
    # HAMS skips 3 lines, reads the counts, skips 2, reads nodes, skips 3, reads panels (HAMS_Prog.f90)
    lines = ["    --- Hull Mesh File ---", "", "    # Number of Panels, Nodes, X-Symmetry and Y-Symmetry"]
    lines += [f"    {len(panels)}  {len(nodes)}  0  {int(half)}", "", "    #Start Definition of Node Coordinates"]
    lines += [f"{i + 1:>7}{x:>18.8f}{y:>18.8f}{z:>18.8f}" for i, (x, y, z) in enumerate(nodes)]
    lines += ["    #End Definition of Node Coordinates", "", "    #Start Definition of Node Relations"]
    lines += [f"{i + 1:>7}{len(p):>5}" + "".join(f"{v + 1:>10}" for v in p) for i, p in enumerate(panels)]
    lines += ["    #End Definition of Node Relations", "", "    --- End Hull Mesh File ---", ""]
    path.write_text("\n".join(lines))


def _read_rows(path: Path) -> list[list[float]]:
    """Read a whitespace-separated numeric file whose rows may differ in length."""
    return [[float(t) for t in line.split()] for line in path.read_text().splitlines() if line.strip()]


def _match(w_file: np.ndarray, omega: np.ndarray) -> np.ndarray:
    """Row indices of ``w_file`` matching each requested frequency (HAMS writes 7 digits)."""
    if w_file.size == 0:
        raise RuntimeError("HAMS wrote no results for the requested mode")
    idx = np.array([int(np.argmin(np.abs(w_file - w))) for w in omega], dtype=int)
    if np.any(np.abs(w_file[idx] / omega - 1.0) > 1e-5):
        raise RuntimeError("HAMS output frequencies do not match the requested omega")
    return idx


def hams_coefficients(
    profile_z: np.ndarray,
    profile_r: np.ndarray,
    omega: np.ndarray,
    water_depth: float,
    rho: float = 1025.0,
    g: float = 9.80665,
    panel_size: float = 2.0,
    work_dir: Path | None = None,
    *,
    n_threads: int = 1,
    use_symmetry: bool = True,
    include_limits: bool = False,
) -> dict[str, np.ndarray]:
    """Added mass and radiation damping of an axisymmetric spar from HAMS (via pyHAMS).

    Parameters
    ----------
    profile_z, profile_r : numpy.ndarray
        Piecewise-linear radius profile r(z) [m], ``profile_z`` ascending from
        the keel (z < 0) to the still waterline (z = 0).  A bottom disk is added
        when the keel radius is positive.
    omega : numpy.ndarray
        Wave frequencies [rad/s], all > 0.
    water_depth : float
        Water depth [m]; ``numpy.inf`` for deep water.
    rho, g : float
        Water density [kg/m^3] and gravity [m/s^2] used to dimensionalise.
    panel_size : float
        Target panel edge length [m] (at least 16 panels around).
    work_dir : pathlib.Path or None
        Directory for the HAMS input/output tree; a temporary one if None.
    n_threads : int
        OpenMP threads used by HAMS.
    use_symmetry : bool
        Mesh only the ``y >= 0`` half and use the HAMS y-symmetry flag.
    include_limits : bool
        Also return the zero- and infinite-frequency added mass as keys
        ``'A11_zero'``, ``'A11_inf'``, ... (scalars).

    Returns
    -------
    dict of str to numpy.ndarray
        ``'omega'``; ``'A11'``, ``'A33'``, ``'A55'``, ``'A15'`` [kg, kg m^2, kg m]
        and ``'B11'``, ``'B33'``, ``'B55'``, ``'B15'`` [kg/s, ...] about the
        origin on the waterline (z up, pitch positive about +y); ``'X1'``,
        ``'X3'``, ``'X5'``: complex excitation [N/m, N m/m] per unit wave
        amplitude for heading 0 (waves travelling towards +x), ``re + 1j*im``
        as written by HAMS in its WAMIT-style ``.3`` file (WAMIT phase
        convention, ``Re(X exp(i omega t))``); ``'solve_time_s'`` (wall time of
        the HAMS call); ``'n_panels'`` (panels meshed, half body if symmetric).
    """
    from pyhams import _hams, pyhams  # lazy: optional compiled dependency

    omega = np.atleast_1d(np.asarray(omega, dtype=float))
    if omega.size == 0 or np.any(omega <= 0.0):
        raise ValueError("omega must be non-empty and positive")
    if abs(g - _HAMS_G) > 1e-6:
        warnings.warn("HAMS uses g = 9.80665 internally; g only rescales the excitation", stacklevel=2)
    r_m, z_m = _meridian(profile_z, profile_r, panel_size)
    if not water_depth > -z_m[0]:
        raise ValueError("water_depth must exceed the draft (use numpy.inf for deep water)")
    n_theta = max(16, 4 * math.ceil(2.0 * np.pi * r_m.max() / panel_size / 4.0))
    nodes, panels = _revolve(r_m, z_m, n_theta, use_symmetry)
    _check_normals(nodes, panels, r_m, z_m, use_symmetry)

    context = tempfile.TemporaryDirectory(prefix="hams_") if work_dir is None else contextlib.nullcontext(work_dir)
    with context as tmp:
        root = Path(tmp)
        pyhams.create_hams_dirs(str(root))
        _write_pnl(root / "Input" / "HullMesh.pnl", nodes, panels, use_symmetry)
        pyhams.write_hydrostatic_file(projectDir=str(root))
        depth = -float(water_depth) if np.isfinite(water_depth) else 1.0  # written as -depth; H < 0 is deep water
        pyhams.write_control_file(
            projectDir=str(root),
            waterDepth=depth,
            incFLim=int(include_limits),
            iFType=3,
            oFType=3,
            numFreqs=omega.size,
            freqList=list(omega),
            numHeadings=1,
            headingList=[0.0],
            refBodyCenter=[0.0, 0.0, 0.0],
            refBodyLen=1.0,
            irr=0,
            numThreads=n_threads,
        )
        cwd = os.getcwd()
        start = time.perf_counter()
        try:
            os.chdir(root)  # HAMS uses relative paths Input/ and Output/
            _hams.hams_full.exec()
        finally:
            os.chdir(cwd)
        solve_time = time.perf_counter() - start
        rows1 = _read_rows(root / "Output" / "Wamit_format" / "Buoy.1")
        rows3 = _read_rows(root / "Output" / "Wamit_format" / "Buoy.3")

    out: dict[str, np.ndarray] = {"omega": omega}
    for i, j in _PAIRS:
        sel = np.array([row for row in rows1 if len(row) == 5 and (row[1], row[2]) == (i, j)]).reshape(-1, 5)
        idx = _match(sel[:, 0], omega)
        out[f"A{i}{j}"] = sel[idx, 3] * rho
        out[f"B{i}{j}"] = sel[idx, 4] * rho * omega
        if include_limits:  # limit rows carry no damping; frequency column 0 (zero) or -1 (infinite)
            lim = {row[0]: row[3] * rho for row in rows1 if len(row) == 4 and (row[1], row[2]) == (i, j)}
            out[f"A{i}{j}_zero"], out[f"A{i}{j}_inf"] = np.array(lim[0.0]), np.array(lim[-1.0])
    for mode in (1, 3, 5):
        sel = np.array([row for row in rows3 if row[2] == mode and abs(row[1]) < 1e-9]).reshape(-1, 7)
        idx = _match(sel[:, 0], omega)
        out[f"X{mode}"] = (sel[idx, 5] + 1j * sel[idx, 6]) * rho * g
    out["solve_time_s"] = np.array(solve_time)
    out["n_panels"] = np.array(len(panels))
    return out
