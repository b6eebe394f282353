"""MooringTensionQuasiStatic: most-loaded-line fairlead tension and force time series from tabulated MoorPy."""

import numpy as np

from fowt_mdao import om
from fowt_mdao.adapters.mooring_table import LineBox, MooringTable, shared_memo
from fowt_mdao.components._differences import slope as difference
from fowt_mdao.components.mooring_statics import GEOMETRY_STEPS, MOORING_GEOMETRY, layout_from_inputs
from fowt_mdao.physics.mooring import ChainProperties, MooringLayout, fairlead_span_height, most_loaded_line
from fowt_mdao.physics.physics_errors import MooringError

MOTIONS = {"surge_ts": "m", "heave_ts": "m", "pitch_ts": "rad"}
_MOTION_STEPS = (1e-4, 1e-4, 1e-6)  # inside the table's spline, far below its node spacing
LOAD_OUTPUTS = ("fairlead_tension_ts", "fairlead_fx_ts", "fairlead_fz_ts")
#: every input the loads depend on, as the differences copy them
LOAD_INPUTS = (*MOTIONS, *MOORING_GEOMETRY, "fairlead_tension")
#: geometry that moves the fairlead relative to its anchor, and the line's own properties with their steps
POSITIONS = ("fairlead_radius", "fairlead_z", "anchor_radius")
LINE_PROPERTIES = {n: step for n, step in zip(MOORING_GEOMETRY, GEOMETRY_STEPS, strict=True) if n not in POSITIONS}
_POSITION_STEP = 1e-4  # m, for the kinematics' central differences


def inputs_key(inputs) -> bytes:
    """The loads' inputs as one key: a point linearised or run before is recognised by it."""
    return b"".join(np.asarray(inputs[name], float).tobytes() for name in LOAD_INPUTS)


def motion_slopes(fn, motions: list[np.ndarray]) -> dict[str, tuple[np.ndarray, ...]]:
    """Motion name -> d fn / d motion, sample by sample, by central differences.

    ``fn(surge, heave, pitch)`` returns a tuple of arrays and is pointwise in time.
    """
    out = {}
    for k, (name, step) in enumerate(zip(MOTIONS, _MOTION_STEPS, strict=True)):
        ends = []
        for sign in (1.0, -1.0):
            moved = list(motions)
            moved[k] = motions[k] + sign * step
            ends.append(fn(*moved))
        out[name] = tuple((a - b) / (2.0 * step) for a, b in zip(*ends, strict=True))
    return out


class MooringTensionQuasiStatic(om.ExplicitComponent):
    """Quasi-static fairlead loads of the most loaded line at every time step of a motion record (Sec. 3.3).

    The line is the most loaded one at the mean offsets (the largest of the input ``fairlead_tension``,
    :func:`~fowt_mdao.physics.mooring.most_loaded_line`); its fairlead moves exactly in the line's
    own vertical plane.

    MoorPy is tabulated over the record's range of fairlead span and height and interpolated
    (:class:`~fowt_mdao.adapters.mooring_table.MooringTable`, error ~1e-6 of the tension). The table
    is rebuilt when the geometry changes or the record leaves it; its box depends only on the
    current record, so results do not depend on the order of evaluations.

    Partials: the loads at a time step depend on the motion at that step alone (diagonal); those
    and the geometry's are :meth:`table_slopes`; the mean tensions only pick the line (none).
    """

    DECLARES_PARTIALS = True  # exact totals through this component (optimize/problem.exact_totals)
    DERIVATIVE_MODE = "auto"  # OpenMDAO's mode for problems with this component (optimize/problem.derivative_mode)

    def initialize(self):
        self.options.declare("n_time", types=int, desc="number of time steps of the motion records")
        self.options.declare("headings_deg", types=tuple, desc="anchor headings [deg]")
        self.options.declare("chain", types=ChainProperties, desc="chain coefficients (Table 11)")
        self.options.declare("water_depth", types=float, desc="water depth = -anchor z [m]")
        self.options.declare("rho", types=float, desc="water density [kg/m^3]")
        self.options.declare("g", types=float, desc="gravity [m/s^2]")
        self.options.declare("margin", types=float, default=0.5, desc="table margin beyond the record [m]")
        self.options.declare(
            "spacing", types=tuple, default=(1.0, 0.5), desc="table spacing in fairlead span and height [m]"
        )

    def setup(self):
        nt = self.options["n_time"]
        self.add_input("chain_diameter", 0.07, units="m", desc="nominal chain diameter")
        self.add_input("fairlead_radius", 5.0, units="m", desc="fairlead radius from the spar axis")
        self.add_input("fairlead_z", -70.0, units="m", desc="fairlead height (negative below the waterline)")
        self.add_input("anchor_radius", 800.0, units="m", desc="anchor radius from the spar axis")
        self.add_input("line_length", 900.0, units="m", desc="unstretched line length")
        for name, units in MOTIONS.items():
            self.add_input(name, np.zeros(nt), units=units, desc=f"platform {name[:-3]} time series")
        self.add_input(
            "fairlead_tension",
            np.ones(len(self.options["headings_deg"])),
            units="N",
            desc="each line's fairlead tension at the mean offsets (the largest picks the line)",
        )
        self.add_output("fairlead_tension_ts", np.zeros(nt), units="N", desc="most loaded line's fairlead tension")
        self.add_output(
            "fairlead_fx_ts",
            np.zeros(nt),
            units="N",
            desc="most loaded line's force on the fairlead, horizontal, positive towards its anchor",
        )
        self.add_output(
            "fairlead_fz_ts",
            np.zeros(nt),
            units="N",
            desc="most loaded line's force on the fairlead, vertical, positive down",
        )
        self._table: MooringTable | None = None
        self.declare_load_partials()

    def declare_load_partials(self) -> None:
        """The quasi-static loads' partials (subclasses with other loads declare their own)."""
        diagonal = np.arange(self.options["n_time"])
        for out in LOAD_OUTPUTS:
            self.declare_partials(out, list(MOTIONS), rows=diagonal, cols=diagonal)
            self.declare_partials(out, MOORING_GEOMETRY)

    def compute_partials(self, inputs, partials):
        if self._table is None:
            return  # compute failed: nothing to differentiate
        motion, geometry = self.table_slopes(inputs)
        for key, slope in motion.items():
            partials[key] = slope
        for name, columns in geometry.items():
            for out, column in zip(LOAD_OUTPUTS, columns, strict=True):
                partials[out, name] = column

    def _table_loads(self, values: dict) -> np.ndarray:
        """(tension, fx, fz) of the quasi-static table at ``values`` (scratch outputs)."""
        res = {out: np.zeros(self.options["n_time"]) for out in LOAD_OUTPUTS}
        MooringTensionQuasiStatic.compute(self, values, res)
        return np.stack([res[out] for out in LOAD_OUTPUTS])

    def position_slopes(self, inputs) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        """Fairlead or anchor position input -> (d span, d z)/d input of the line's fairlead, per sample.

        Central differences of the rigid-body kinematics alone (no solves: smooth at any step).
        """
        values = {name: np.array(inputs[name], copy=True) for name in LOAD_INPUTS}
        motions = [values[m] for m in MOTIONS]
        line = most_loaded_line(values["fairlead_tension"], self.options["headings_deg"])
        out = {}
        for name in POSITIONS:
            ends = []
            for sign in (1.0, -1.0):
                moved = values | {name: values[name] + sign * _POSITION_STEP}
                ends.append(fairlead_span_height(self.layout(moved), *motions, line))
            out[name] = tuple((a - b) / (2.0 * _POSITION_STEP) for a, b in zip(*ends, strict=True))
        return out

    def table_slopes(self, inputs) -> tuple[dict[tuple[str, str], np.ndarray], dict[str, np.ndarray]]:
        """The table's slopes: (output, motion) -> per sample, and geometry input -> (3, n_time).

        Both come from the table's spline gradient in (span, fairlead z) at the record's samples,
        evaluated once: the motions move span and z by the rigid-body kinematics, and a catenary
        on a flat seabed feels the fairlead and anchor positions only through them too
        (:meth:`position_slopes`). The diameter and length change the catenary itself: central
        differences that rebuild the table, with steps above MoorPy's ~1e-4 m tolerance (0.1 mm of
        diameter, 1 cm of length), one side where the other leaves the domain; the component's own
        table is left as it was.
        """
        values = {name: np.array(inputs[name], copy=True) for name in LOAD_INPUTS}
        table = self._current_table(values)  # the inputs' own table, whatever ran last
        motions = [values[m] for m in MOTIONS]
        layout = self.layout(values)
        d_span, d_z = table.coordinate_slopes(*fairlead_span_height(layout, *motions, table.line))
        kinematics = motion_slopes(lambda *m: fairlead_span_height(layout, *m, table.line), motions)
        motion = {
            (out, m): d_span[k] * ds + d_z[k] * dz
            for m, (ds, dz) in kinematics.items()
            for k, out in enumerate(LOAD_OUTPUTS)
        }
        geometry = {name: d_span * ds + d_z * dz for name, (ds, dz) in self.position_slopes(values).items()}

        def at(name: str, offset: float) -> np.ndarray:
            return self._table_loads(values | {name: values[name] + offset})

        try:
            for name, step in LINE_PROPERTIES.items():
                geometry[name] = difference(
                    lambda h, n=name: at(n, h), step, lambda: self._table_loads(values), om.AnalysisError, name
                )
        finally:
            self._table = table
        return motion, {name: geometry[name] for name in MOORING_GEOMETRY}

    def layout(self, inputs) -> MooringLayout:
        """The mooring layout for the current geometry inputs."""
        return layout_from_inputs(self.options, inputs)

    def line_coordinates(self, inputs) -> tuple[int, np.ndarray, np.ndarray]:
        """The most loaded line and its fairlead's span and height [m] over the record (one kinematic pass)."""
        layout, line = self.layout(inputs), most_loaded_line(inputs["fairlead_tension"], self.options["headings_deg"])
        return line, *fairlead_span_height(layout, *(inputs[name] for name in MOTIONS), line)

    def _current_table(self, inputs, coordinates: tuple | None = None) -> MooringTable:
        """The table for the inputs' geometry, line and record: the last one, or a new one.

        ``coordinates`` are the inputs' :meth:`line_coordinates`, when the caller has them.
        """
        o = self.options
        layout = self.layout(inputs)
        line, span, z = self.line_coordinates(inputs) if coordinates is None else coordinates
        candidate = LineBox.around(span, z, o["margin"], o["spacing"])
        table = self._table
        if table is None or table.layout != layout or table.line != line or table.box != candidate:
            environment = (o["water_depth"], o["rho"], o["g"])
            memo = shared_memo(layout, environment, o["spacing"])  # with every other table on this layout
            table = MooringTable(layout, *environment, candidate, o["spacing"], line, memo)
            self._table = table
        return table

    def compute(self, inputs, outputs):
        self.compute_at(inputs, outputs)

    def compute_at(self, inputs, outputs, coordinates: tuple | None = None) -> None:
        """:meth:`compute`, given the inputs' :meth:`line_coordinates` when the caller has them."""
        if not all(np.all(np.isfinite(inputs[name])) for name in MOTIONS):
            raise om.AnalysisError(f"{self.msginfo}: non-finite platform motions")
        coordinates = self.line_coordinates(inputs) if coordinates is None else coordinates
        try:
            loads = self._current_table(inputs, coordinates).at_coordinates(*coordinates[1:])
        except MooringError as exc:
            raise om.AnalysisError(str(exc)) from exc
        outputs["fairlead_tension_ts"] = loads.tension
        outputs["fairlead_fx_ts"] = loads.fx
        outputs["fairlead_fz_ts"] = loads.fz
