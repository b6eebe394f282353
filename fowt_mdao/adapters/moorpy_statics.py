"""Quasi-static catenary mooring with MoorPy: forces, stiffness and fairlead tensions at an offset."""

import contextlib
import functools
import io
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fowt_mdao.adapters import require
from fowt_mdao.physics.mooring import MooringLayout
from fowt_mdao.physics.physics_errors import MooringError

_DOFS = [0, 2, 4]  # surge, heave, pitch within MoorPy's 6-DOF body vector


@dataclass(frozen=True)
class MooringState:
    """Mooring response at one platform position (surge, heave, pitch)."""

    force: np.ndarray  # (3,) [N, N, N m] on the platform about the origin
    stiffness: np.ndarray  # (3, 3) -dF/d(eta)
    fairlead_tension: np.ndarray  # (n_lines,) [N]
    fairlead_force: np.ndarray  # (n_lines, 3) force of each line on the platform at the fairlead [N]


@functools.cache
def _property_libraries() -> tuple[dict, dict]:
    """MoorPy's default line and point property files, read once per process.

    ``moorpy.System`` reads both YAML files for every system it makes unless given them; the
    mooring tables and statics make one system per case.
    """
    import yaml

    mp = require("moorpy", "core")
    library = Path(mp.__file__).parent / "library"
    loader = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
    line, point = (
        yaml.load((library / name).read_text(), Loader=loader)
        for name in ("MoorProps_default.yaml", "PointProps_default.yaml")
    )
    return line, point


class MoorPyMooring:
    """A MoorPy system for a :class:`MooringLayout`, built once and re-positioned per call.

    ``max_strain`` bounds the line strain T/EA; chain reaches its breaking load near 1 %.
    """

    def __init__(self, layout: MooringLayout, water_depth: float, rho: float, g: float, max_strain: float = 0.02):
        mp = require("moorpy", "core")
        self.layout, self.max_strain = layout, max_strain
        chain = layout.chain
        d = layout.nominal_diameter
        with contextlib.redirect_stdout(io.StringIO()):
            line_props, point_props = _property_libraries()
            system = mp.System(depth=water_depth, rho=rho, g=g, lineProps=line_props, pointProps=point_props)
            system.addLineType(
                "chain", chain.volumetric_diameter(d), chain.mass_per_length(d), chain.axial_stiffness(d)
            )
            body = system.addBody(-1, np.zeros(6))
            for heading in layout.headings:
                c, s = np.cos(heading), np.sin(heading)
                anchor = system.addPoint(1, [layout.anchor_radius * c, layout.anchor_radius * s, layout.anchor_z])
                rel = np.array([layout.fairlead_radius * c, layout.fairlead_radius * s, layout.fairlead_z])
                fairlead = system.addPoint(1, rel)
                body.attachPoint(fairlead.number, rel)
                system.addLine(layout.unstretched_length, "chain", pointA=anchor.number, pointB=fairlead.number)
            try:
                system.initialize()  # solves every line at rest
            except Exception as exc:  # MoorPy raises CatenaryError, ValueError or worse
                raise MooringError(f"MoorPy catenary solve failed at rest: {exc}") from exc
        self._system = system
        self._body = body

    def state(self, eta: np.ndarray) -> MooringState:
        """Mooring forces, stiffness and tensions with the platform at ``eta`` = (surge, heave, pitch).

        Raises
        ------
        MooringError
            If MoorPy's catenary solve fails or returns non-finite values.

        """
        tension, fair = self.fairlead_loads(eta)
        try:
            with contextlib.redirect_stdout(io.StringIO()):
                f6 = self._body.getForces(lines_only=True)
                k6 = self._body.getStiffnessA(lines_only=True)
        except Exception as exc:  # MoorPy raises CatenaryError, ValueError or worse
            raise MooringError(f"MoorPy catenary solve failed at offset {np.round(eta, 4)}: {exc}") from exc
        out = MooringState(
            force=f6[_DOFS], stiffness=k6[np.ix_(_DOFS, _DOFS)], fairlead_tension=tension, fairlead_force=fair
        )
        if not (np.all(np.isfinite(out.force)) and np.all(np.isfinite(out.stiffness))):
            raise MooringError(f"MoorPy returned non-finite forces at offset {np.round(eta, 4)}")
        return out

    def fairlead_loads(self, eta: np.ndarray, cold: bool = False) -> tuple[np.ndarray, np.ndarray]:
        """Each line's fairlead tension (n_lines,) and force on the platform (n_lines, 3) [N] at ``eta``.

        The line solves of :meth:`state` without the body's force sum and stiffness; each catenary
        starts from the last solve's fairlead forces, or from MoorPy's default guess if ``cold``.

        Raises
        ------
        MooringError
            If a catenary solve fails, a line is taut beyond ``max_strain`` or slack.

        """
        r6 = np.zeros(6)
        r6[_DOFS] = np.asarray(eta, float)
        try:
            with contextlib.redirect_stdout(io.StringIO()):
                self._body.setPosition(r6)
                for line in self._system.lineList:
                    line.staticSolve(tol=1e-8, reset=cold)  # MoorPy's 1e-4 leaves noise that stalls Broyden
        except Exception as exc:  # MoorPy raises CatenaryError, ValueError or worse
            raise MooringError(f"MoorPy catenary solve failed at offset {np.round(eta, 4)}: {exc}") from exc
        lines = self._system.lineList
        tension = np.array([line.TB for line in lines])
        fair = np.array([line.fB for line in lines])
        if not (np.all(np.isfinite(tension)) and np.all(np.isfinite(fair))):
            raise MooringError(f"MoorPy returned non-finite line tensions at offset {np.round(eta, 4)}")
        # MoorPy itself rarely fails: it stretches an over-taut line elastically and clamps a
        # fairlead pushed into the seabed. Both are outside the catenary model's validity.
        strain = tension.max() / self.layout.chain.axial_stiffness(self.layout.nominal_diameter)
        if strain > self.max_strain:
            raise MooringError(
                f"line taut beyond {self.max_strain:.0%} strain ({strain:.1%}) at offset {np.round(eta, 4)}"
            )
        if tension.min() <= 0.0:
            raise MooringError(f"a line carries no tension at offset {np.round(eta, 4)} (fairlead on the seabed?)")
        return tension, fair

    def line_profile(self, eta: np.ndarray, line: int | None = None, n_points: int = 60) -> np.ndarray:
        """(n, 2) horizontal distance from the anchor and height [m] of a line (default: upwind) at ``eta``."""
        self.state(eta)
        k = self.layout.upwind_line if line is None else line
        with contextlib.redirect_stdout(io.StringIO()):
            self._system.lineList[k].nNodes = n_points
            xs, ys, zs, _ = self._system.lineList[k].getLineCoords(0.0)
        psi = self.layout.headings[k]
        anchor = self.layout.anchor_radius * np.array([np.cos(psi), np.sin(psi)])
        return np.column_stack([np.hypot(np.asarray(xs) - anchor[0], np.asarray(ys) - anchor[1]), zs])
