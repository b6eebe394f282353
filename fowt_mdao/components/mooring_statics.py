"""MooringStatics: MoorPy quasi-static mooring force and stiffness at the current mean offset."""

from dataclasses import replace
from functools import lru_cache

import numpy as np

from fowt_mdao import om
from fowt_mdao.adapters.moorpy_statics import MoorPyMooring
from fowt_mdao.components._differences import slope as difference
from fowt_mdao.components._dof import ALL_PAIRS, add_stiffness_vars, entry_name
from fowt_mdao.components._memo import LastPoint
from fowt_mdao.physics.mooring import ChainProperties, MooringLayout, check_line_reach, line_spans, most_loaded_line
from fowt_mdao.physics.physics_errors import MooringError

MOORING_GEOMETRY = ["chain_diameter", "fairlead_radius", "fairlead_z", "anchor_radius", "line_length"]
_OFFSETS = ["mean_surge", "mean_heave", "mean_pitch"]
_FORCES = ["mooring_force_surge", "mooring_force_heave", "mooring_moment_pitch"]
_STIFFNESS = [entry_name("k_moor", i, j) for i, j in ALL_PAIRS]
_TENSIONS = ["fairlead_tension", "loaded_fairlead_tension"]
# central-difference steps: well above MoorPy's catenary tolerance (~1e-4 m), well inside a line's range
GEOMETRY_STEPS = (1e-4, 1e-2, 1e-2, 1e-2, 1e-2)  # chain diameter, fairlead r and z, anchor r, length
_STEPS = (*GEOMETRY_STEPS, 1e-2, 1e-2, 1e-4)  # then the offsets: surge, heave, pitch
#: which partials the component declares: all of them, or only the analytic dF/d(eta) = -K that the
#: static balance's solver needs (a model that only runs, computing no total derivatives)
STATICS_PARTIALS = ("full", "balance")


@lru_cache(maxsize=64)
def _derivative_model(layout: MooringLayout, water_depth: float, rho: float, g: float) -> MoorPyMooring:
    """MoorPy systems for the differences: shared by geometry, apart from the components' own."""
    return MoorPyMooring(layout, water_depth, rho, g)


def _moved(layout: MooringLayout, name: str, step: float) -> MooringLayout:
    field = {
        "chain_diameter": "nominal_diameter",
        "fairlead_radius": "fairlead_radius",
        "fairlead_z": "fairlead_z",
        "anchor_radius": "anchor_radius",
        "line_length": "unstretched_length",
    }[name]
    return replace(layout, **{field: getattr(layout, field) + step})


def _flat(state) -> np.ndarray:
    """Forces (3), stiffness (9, row-major) and fairlead tensions (one per line) in one vector."""
    return np.concatenate([state.force, state.stiffness.ravel(), state.fairlead_tension])


def layout_from_inputs(options, inputs) -> MooringLayout:
    """Mooring layout from the shared geometry inputs and options of the mooring components."""
    return MooringLayout(
        headings_deg=options["headings_deg"],
        fairlead_radius=inputs["fairlead_radius"].item(),
        fairlead_z=inputs["fairlead_z"].item(),
        anchor_radius=inputs["anchor_radius"].item(),
        anchor_z=-options["water_depth"],
        unstretched_length=inputs["line_length"].item(),
        nominal_diameter=inputs["chain_diameter"].item(),
        chain=options["chain"],
    )


class MooringStatics(om.ExplicitComponent):
    """Mean mooring force on the platform, 3x3 linear stiffness and fairlead tensions at (surge, heave, pitch).

    The most loaded line at this position (:func:`~fowt_mdao.physics.mooring.most_loaded_line` of
    ``fairlead_tension``) is the line whose time-domain loads, fatigue and limits the case reports.
    A compute or linearisation at the inputs of the last compute reuses its MoorPy state
    (:class:`~fowt_mdao.components._memo.LastPoint`; a repeated solve returns it bit for bit).
    """

    def initialize(self):
        self.options.declare("headings_deg", types=tuple, desc="anchor headings [deg]")
        self.options.declare("chain", types=ChainProperties, desc="chain coefficients (Table 11)")
        self.options.declare("water_depth", types=float, desc="water depth = -anchor z [m]")
        self.options.declare("rho", types=float, desc="water density [kg/m^3]")
        self.options.declare("g", types=float, desc="gravity [m/s^2]")
        self.options.declare(
            "partials", default="full", values=STATICS_PARTIALS, desc="declared partials (STATICS_PARTIALS)"
        )

    def setup(self):
        n = len(self.options["headings_deg"])
        self.add_input("chain_diameter", 0.07, units="m", desc="nominal chain diameter")
        self.add_input("fairlead_radius", 5.0, units="m", desc="fairlead radius from the spar axis")
        self.add_input("fairlead_z", -70.0, units="m", desc="fairlead height (negative below the waterline)")
        self.add_input("anchor_radius", 800.0, units="m", desc="anchor radius from the spar axis")
        self.add_input("line_length", 900.0, units="m", desc="unstretched line length")
        self.add_input("mean_surge", 0.0, units="m", desc="platform surge at which the mooring is evaluated")
        self.add_input("mean_heave", 0.0, units="m", desc="platform heave at which the mooring is evaluated")
        self.add_input("mean_pitch", 0.0, units="rad", desc="platform pitch at which the mooring is evaluated")
        self.add_output("mooring_force_surge", 0.0, units="N", desc="mooring force on the platform, surge")
        self.add_output("mooring_force_heave", 0.0, units="N", desc="mooring force on the platform, heave")
        self.add_output(
            "mooring_moment_pitch", 0.0, units="N*m", desc="mooring moment on the platform about the origin, pitch"
        )
        add_stiffness_vars(self.add_output, "k_moor", "linearised mooring stiffness -dF/d(eta)")
        self.add_output("fairlead_tension", np.zeros(n), units="N", desc="tension at each fairlead")
        self.add_output("loaded_fairlead_tension", 0.0, units="N", desc="tension at the most loaded line's fairlead")
        self._model: MoorPyMooring | None = None
        self._geometry: tuple | None = None
        self._last = LastPoint(MOORING_GEOMETRY + _OFFSETS)

    def setup_partials(self):
        # dF/d(eta) = -K, analytic from MoorPy; everything else by central differences of MoorPy
        # (compute_partials), on models of their own so that the values never depend on them
        self.declare_partials(_FORCES, _OFFSETS)
        if self.options["partials"] == "balance":
            return
        self.declare_partials(_FORCES, MOORING_GEOMETRY)
        self.declare_partials(_STIFFNESS + _TENSIONS, MOORING_GEOMETRY + _OFFSETS)

    def compute_partials(self, inputs, partials):
        eta = self._eta(inputs)
        # the last compute's state, if these are its inputs; else the inputs' own system, whatever ran last
        state = self._last.state if self._last.matches(self._last.key(inputs)) else self._solve(inputs)
        k = state.stiffness
        for i, f in enumerate(_FORCES):
            for j, dof in enumerate(_OFFSETS):
                partials[f, dof] = -k[i, j]
        if self.options["partials"] == "balance":
            return
        layout, o = self.layout(inputs), self.options
        env = (o["water_depth"], o["rho"], o["g"])
        loaded = most_loaded_line(state.fairlead_tension, layout.headings_deg)

        def at(name: str, offset: float) -> np.ndarray:
            point, moved = eta.copy(), layout
            if name in _OFFSETS:
                point[_OFFSETS.index(name)] += offset
            else:
                moved = _moved(layout, name, offset)
            return _flat(_derivative_model(moved, *env).state(point))

        for name, step in zip(MOORING_GEOMETRY + _OFFSETS, _STEPS, strict=True):
            slope = difference(lambda h, n=name: at(n, h), step, lambda: _flat(state), MooringError, name)
            if name not in _OFFSETS:
                for i, f in enumerate(_FORCES):
                    partials[f, name] = slope[i]
            for i, k_name in enumerate(_STIFFNESS):
                partials[k_name, name] = slope[3 + i]
            partials["fairlead_tension", name] = slope[12:]
            partials["loaded_fairlead_tension", name] = slope[12 + loaded]

    def reset_warm_start(self) -> None:
        """Build a fresh MoorPy system at the next compute (its catenary solves warm-start)."""
        self._model = None
        self._last.clear()

    @staticmethod
    def _eta(inputs) -> np.ndarray:
        return np.array([inputs["mean_surge"].item(), inputs["mean_heave"].item(), inputs["mean_pitch"].item()])

    def layout(self, inputs) -> MooringLayout:
        """The mooring layout for the current geometry inputs."""
        return layout_from_inputs(self.options, inputs)

    def _system(self, inputs) -> MoorPyMooring:
        """The MoorPy system of the inputs' geometry: the last one, or a new one if the geometry moved."""
        layout = self.layout(inputs)
        geometry = (
            layout.fairlead_radius,
            layout.fairlead_z,
            layout.anchor_radius,
            layout.unstretched_length,
            layout.nominal_diameter,
        )
        if self._model is None or geometry != self._geometry:
            check_line_reach(layout.unstretched_length, *line_spans(layout))
            self._model = MoorPyMooring(layout, self.options["water_depth"], self.options["rho"], self.options["g"])
            self._geometry = geometry
        return self._model

    def _solve(self, inputs):
        """The MoorPy state at the inputs (a failed solve is an ``AnalysisError``)."""
        try:
            return self._system(inputs).state(self._eta(inputs))
        except MooringError as exc:
            raise om.AnalysisError(str(exc)) from exc

    def compute(self, inputs, outputs):
        key = self._last.key(inputs)
        if self._last.recall(key, outputs):
            return
        layout = self.layout(inputs)
        state = self._solve(inputs)
        outputs["mooring_force_surge"], outputs["mooring_force_heave"], outputs["mooring_moment_pitch"] = state.force
        for i, j in ALL_PAIRS:
            outputs[entry_name("k_moor", i, j)] = state.stiffness[i, j]
        outputs["fairlead_tension"] = state.fairlead_tension
        loaded = most_loaded_line(state.fairlead_tension, layout.headings_deg)
        outputs["loaded_fairlead_tension"] = state.fairlead_tension[loaded]
        self._last.store(key, outputs, state)
