"""Tabulated MoorPy fairlead loads of one mooring line for long platform-motion records (Sec. 3.3).

A quasi-static catenary on a flat seabed without current depends on the platform motion only
through the position of its fairlead relative to its anchor: the horizontal span (fairlead to
anchor) and the fairlead height. The 3-DOF motion (surge, heave, pitch) is therefore mapped
exactly, by rigid-body kinematics, onto these two line coordinates, and MoorPy is tabulated on a
2-D grid in them and interpolated with bicubic splines. This is MoorPy's own model, not a fit: on
the OC3 reference design the table agrees with direct per-step MoorPy solves within 1.1e-6 of
the tension (the catenary solver's tolerance) for wave-case records (6 x 6 or 7 x 6 nodes, about
0.02 s to build, 0.014 s to evaluate 72,000 steps) and within 6e-5 over a surge -10..35 m, heave
+-2 m, pitch -2..10 deg envelope (32 x 15 nodes, 0.25 s).

Every node is solved from MoorPy's cold start, so a node's loads depend on its coordinates
alone and not on the nodes solved before it. Tables on the lattice of one :class:`NodeMemo`
therefore share their nodes: the conditions an evaluation runs on one problem solve each node once.

Sign conventions of :class:`FairleadLoads` (force of the line on the platform at the fairlead):
``fx`` is the horizontal component along the horizontal direction from the fairlead to the
anchor (positive: the line pulls the fairlead towards its anchor), ``fz`` the vertical component
positive downward (a hanging catenary pulls the fairlead down), and ``tension`` = hypot(fx, fz).
"""

import collections
import dataclasses
import math
import time
from dataclasses import dataclass

import numpy as np
from scipy.interpolate import NdBSpline, RectBivariateSpline

from fowt_mdao.adapters.moorpy_statics import MoorPyMooring
from fowt_mdao.physics.mooring import MooringLayout, fairlead_span_height
from fowt_mdao.physics.physics_errors import MooringError

_MIN_POINTS = 5  # per axis; a bicubic spline needs 4, one more keeps the end intervals honest


class OutsideTableError(ValueError):
    """Motions outside the span/height box a :class:`MooringTable` was built for (no extrapolation)."""


@dataclass(frozen=True)
class FairleadLoads:
    """Loads of one line on the platform at its fairlead, per time step [N] (module docstring: signs)."""

    tension: np.ndarray
    fx: np.ndarray  # horizontal, positive from the fairlead towards the anchor
    fz: np.ndarray  # vertical, positive downward


@dataclass(frozen=True)
class LineBox:
    """Rectangle in (horizontal span, fairlead z) [m] covered by a table, bounds on a lattice."""

    span: tuple[float, float]
    z: tuple[float, float]

    @classmethod
    def around(cls, span: np.ndarray, z: np.ndarray, margin: float, spacing: tuple[float, float]) -> "LineBox":
        """Smallest lattice-aligned box holding ``span``/``z`` widened by ``margin`` [m] on each side.

        Bounds snap outwards to multiples of ``spacing``, so nearby records give the same box and
        the same grid nodes (results depend on the current record only, not on earlier ones).
        """
        span, z = np.asarray(span, float), np.asarray(z, float)
        if span.size == 0 or not (np.all(np.isfinite(span)) and np.all(np.isfinite(z))):
            raise ValueError("mooring table: motions must be a non-empty, finite record")

        def snap(values: np.ndarray, h: float) -> tuple[float, float]:
            lo = math.floor((values.min() - margin) / h)
            hi = math.ceil((values.max() + margin) / h)
            missing = _MIN_POINTS - 1 - (hi - lo)
            if missing > 0:
                lo, hi = lo - missing // 2, hi + missing - missing // 2
            return lo * h, hi * h

        return cls(span=snap(span, spacing[0]), z=snap(z, spacing[1]))

    def contains(self, span: np.ndarray, z: np.ndarray) -> bool:
        """Whether every (span, z) lies inside the box (1 um tolerance)."""
        tol = 1e-6
        return bool(
            np.all(span >= self.span[0] - tol)
            and np.all(span <= self.span[1] + tol)
            and np.all(z >= self.z[0] - tol)
            and np.all(z <= self.z[1] + tol)
        )


class NodeMemo:
    """Solved nodes of one layout and environment on one lattice, shared by the tables built with it.

    Nodes are kept by their lattice indices (span / spacing, z / spacing); a memo for another
    layout, environment or spacing is refused, so a caller keeps one memo per layout.
    """

    def __init__(self, layout: MooringLayout, environment: tuple[float, float, float], spacing: tuple[float, float]):
        self.key = (layout, tuple(environment), tuple(spacing))
        self.nodes: dict[tuple[int, int], np.ndarray] = {}

    def __len__(self) -> int:
        return len(self.nodes)


#: layouts whose solved nodes a process keeps (a co-design's linearisation perturbs four per point)
SHARED_MEMOS = 32
_SHARED: "collections.OrderedDict[tuple, NodeMemo]" = collections.OrderedDict()


def shared_memo(
    layout: MooringLayout, environment: tuple[float, float, float], spacing: tuple[float, float]
) -> NodeMemo:
    """The process's :class:`NodeMemo` for one layout, environment and spacing, shared by every table on it.

    The load cases of an evaluation move one line over overlapping boxes, so their tables share
    most nodes; a node is solved from MoorPy's cold start, so sharing changes no value. The
    :data:`SHARED_MEMOS` most recently used layouts are kept.
    """
    key = (layout, tuple(environment), tuple(spacing))
    memo = _SHARED.pop(key, None)
    _SHARED[key] = memo = NodeMemo(layout, environment, spacing) if memo is None else memo
    while len(_SHARED) > SHARED_MEMOS:
        _SHARED.popitem(last=False)
    return memo


def _lattice_indices(bounds: tuple[float, float], h: float) -> np.ndarray | None:
    """Integer lattice indices lo..hi of a bound pair on multiples of ``h``, or None when off the lattice."""
    lo, hi = bounds[0] / h, bounds[1] / h
    if abs(lo - round(lo)) > 1e-9 or abs(hi - round(hi)) > 1e-9:
        return None
    return np.arange(round(lo), round(hi) + 1)


class MooringTable:
    """Fairlead tension and force components of one line, tabulated from MoorPy over a :class:`LineBox`.

    Parameters
    ----------
    layout : MooringLayout
        Mooring geometry; the table describes line ``line`` (the upwind line by default).
    water_depth, rho, g : float
        Environment as for :class:`MoorPyMooring` [m, kg/m^3, m/s^2].
    box : LineBox
        Region of (horizontal span, fairlead z) to tabulate; queries outside it raise.
    spacing : tuple of float
        Grid spacing in span and z [m]; with the defaults (1 m, 0.5 m) the bicubic error stays
        below 1e-4 of the tension up to 1.5 MN on OC3 (1.7 times its pretension).
    line : int, optional
        Zero-based line index.
    memo : NodeMemo, optional
        Nodes already solved for this layout, environment and spacing; the table's own nodes are
        added to it. Used only when the box lies on the spacing's lattice.

    Raises
    ------
    MooringError
        If MoorPy fails or the line is over-strained or slack at a grid node.

    """

    def __init__(
        self,
        layout: MooringLayout,
        water_depth: float,
        rho: float,
        g: float,
        box: LineBox,
        spacing: tuple[float, float] = (1.0, 0.5),
        line: int | None = None,
        memo: NodeMemo | None = None,
    ):
        start = time.perf_counter()
        self.layout, self.box, self.line = layout, box, layout.upwind_line if line is None else line
        i_span, i_z = _lattice_indices(box.span, spacing[0]), _lattice_indices(box.z, spacing[1])
        on_lattice = i_span is not None and i_z is not None and min(i_span.size, i_z.size) >= _MIN_POINTS
        if on_lattice:
            self.span_grid, self.z_grid = i_span * spacing[0], i_z * spacing[1]
        else:
            n_span = max(_MIN_POINTS, round((box.span[1] - box.span[0]) / spacing[0]) + 1)
            n_z = max(_MIN_POINTS, round((box.z[1] - box.z[0]) / spacing[1]) + 1)
            self.span_grid, self.z_grid = np.linspace(*box.span, n_span), np.linspace(*box.z, n_z)
        if memo is not None and on_lattice:
            if memo.key != (layout, (water_depth, rho, g), tuple(spacing)):
                raise ValueError("mooring table: the node memo belongs to another layout, environment or spacing")
            nodes = memo.nodes
        else:
            nodes, i_span, i_z = {}, np.arange(self.span_grid.size), np.arange(self.z_grid.size)
        # MoorPy solves this table made (the nodes not yet in the memo)
        self.solves = _tabulate(layout, water_depth, rho, g, self.span_grid, self.z_grid, (i_span, i_z), nodes)
        values = np.moveaxis(np.array([[nodes[i, j] for j in i_z] for i in i_span]), -1, 0)  # (3, n_span, n_z)
        # FITPACK's interpolating bicubics, evaluated for the three channels at once by NdBSpline
        # (the same B-splines: 5e-16 apart, 2.6 times faster than three ``ev`` calls)
        fits = [RectBivariateSpline(self.span_grid, self.z_grid, v, kx=3, ky=3) for v in values]
        knots = fits[0].get_knots()
        shape = (knots[0].size - 4, knots[1].size - 4)
        coefficients = np.stack([f.get_coeffs().reshape(shape) for f in fits], axis=-1)
        self._spline = NdBSpline(knots, coefficients, 3)
        self.build_time_s = time.perf_counter() - start

    @classmethod
    def for_motions(
        cls,
        layout: MooringLayout,
        water_depth: float,
        rho: float,
        g: float,
        surge: np.ndarray,
        heave: np.ndarray,
        pitch: np.ndarray,
        margin: float = 0.5,
        spacing: tuple[float, float] = (1.0, 0.5),
        line: int | None = None,
    ) -> "MooringTable":
        """A table covering the given motions (a record, or samples of an envelope) plus ``margin`` [m].

        The margin applies in span and fairlead height, after the exact kinematic mapping.
        """
        box = cls.box_for_motions(layout, surge, heave, pitch, margin, spacing, line)
        return cls(layout, water_depth, rho, g, box, spacing, line)

    @staticmethod
    def box_for_motions(
        layout: MooringLayout,
        surge: np.ndarray,
        heave: np.ndarray,
        pitch: np.ndarray,
        margin: float = 0.5,
        spacing: tuple[float, float] = (1.0, 0.5),
        line: int | None = None,
    ) -> LineBox:
        """The lattice-aligned :class:`LineBox` that :meth:`for_motions` would tabulate."""
        span, z = fairlead_span_height(layout, surge, heave, pitch, line)
        return LineBox.around(span, z, margin, spacing)

    @property
    def shape(self) -> tuple[int, int]:
        """Grid size (span points, z points); each node is one MoorPy solve."""
        return self.span_grid.size, self.z_grid.size

    def covers(self, surge: np.ndarray, heave: np.ndarray, pitch: np.ndarray) -> bool:
        """Whether every motion maps inside the tabulated box."""
        return self.box.contains(*fairlead_span_height(self.layout, surge, heave, pitch, self.line))

    def at_coordinates(self, span: np.ndarray, z: np.ndarray) -> FairleadLoads:
        """Loads at horizontal spans and fairlead heights [m].

        Raises
        ------
        OutsideTableError
            If any point lies outside the table's box.

        """
        span, z = np.asarray(span, float), np.asarray(z, float)
        if not self.box.contains(span, z):
            raise OutsideTableError(
                f"mooring table covers span {self.box.span[0]:.2f}..{self.box.span[1]:.2f} m and fairlead z "
                f"{self.box.z[0]:.2f}..{self.box.z[1]:.2f} m; the motions reach span "
                f"{np.nanmin(span):.2f}..{np.nanmax(span):.2f} m, z {np.nanmin(z):.2f}..{np.nanmax(z):.2f} m "
                "(build a table for these motions, e.g. MooringTable.for_motions)"
            )
        tension, fx, fz = np.moveaxis(self._spline(np.stack([span, z], axis=-1)), -1, 0)
        return FairleadLoads(tension=tension, fx=fx, fz=fz)

    def coordinate_slopes(self, span: np.ndarray, z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """D(tension, fx, fz)/d span and d/d fairlead z (3, n) [N/m] of the interpolant, inside the box."""
        xi = np.stack([np.asarray(span, float), np.asarray(z, float)], axis=-1)
        return tuple(np.moveaxis(self._spline(xi, nu=nu), -1, 0) for nu in ((1, 0), (0, 1)))

    def __call__(self, surge: np.ndarray, heave: np.ndarray, pitch: np.ndarray) -> FairleadLoads:
        """Loads for platform motions: surge, heave [m], pitch [rad] (same shapes).

        Raises
        ------
        OutsideTableError
            If any motion maps outside the table's box.

        """
        return self.at_coordinates(*fairlead_span_height(self.layout, surge, heave, pitch, self.line))


def _tabulate(
    layout: MooringLayout,
    water_depth: float,
    rho: float,
    g: float,
    span_grid: np.ndarray,
    z_grid: np.ndarray,
    keys: tuple[np.ndarray, np.ndarray],
    nodes: dict[tuple[int, int], np.ndarray],
) -> int:
    """Solve the grid's nodes missing from ``nodes`` (keyed by ``keys``) with MoorPy; returns the count.

    Each node holds (tension, fx, fz). One line with its anchor on -x is solved per node from
    MoorPy's cold start: surge sets the span exactly (span = anchor radius - fairlead radius +
    surge) and heave the fairlead height.
    """
    missing = [
        (i, j) for i in range(span_grid.size) for j in range(z_grid.size) if (keys[0][i], keys[1][j]) not in nodes
    ]
    if not missing:
        return 0
    single = MoorPyMooring(dataclasses.replace(layout, headings_deg=(180.0,)), water_depth, rho, g)
    for i, j in missing:
        span, z = span_grid[i], z_grid[j]
        eta = np.array([span - (layout.anchor_radius - layout.fairlead_radius), z - layout.fairlead_z, 0.0])
        try:
            tension, force = single.fairlead_loads(eta, cold=True)
        except MooringError as exc:
            raise MooringError(
                f"mooring table node at horizontal span {span:.2f} m, fairlead z {z:.2f} m: {exc}"
            ) from exc
        f = force[0]  # on the platform; the anchor lies towards -x
        nodes[keys[0][i], keys[1][j]] = np.array([tension[0], -f[0], -f[2]])
    return len(missing)
