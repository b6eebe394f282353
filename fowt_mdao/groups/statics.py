"""StaticsGroup: Eq. (2) as a cycle of mooring (and rotor) loads with the mean offsets, Broyden-solved."""

import numpy as np

from fowt_mdao import om
from fowt_mdao.components.aero_lookup import AeroLookup
from fowt_mdao.components.equilibrium import StaticEquilibrium
from fowt_mdao.components.mooring_statics import STATICS_PARTIALS, MooringStatics

RESTART_RESIDUAL = 1.0  # scaled balance residual (the solver stops below 1e-3) beyond which a solve restarts


class StaticsGroup(om.Group):
    """MooringStatics (+ AeroLookup for wind cases) and the force balance, states = mean offsets."""

    def initialize(self):
        self.options.declare("mooring", types=dict, desc="MooringStatics options")
        self.options.declare(
            "aero", default=None, allow_none=True, recordable=False, desc="AeroLookup options (wind cases)"
        )
        self.options.declare("bounds", types=dict, default={}, desc="dof -> (lower, upper) for the Broyden line search")
        self.options.declare(
            "partials", default="full", values=STATICS_PARTIALS, desc="MooringStatics' declared partials"
        )

    def setup(self):
        balance = om.BalanceComp()
        # Residual scales: with atol 1e-3 the balance stops within 100 N in surge (~3 mm), 100 N in
        # heave and 1e4 N m in pitch (~1e-5 rad). Bounds keep Broyden's steps inside the catenary range.
        for dof, units, force, ref in (
            ("surge", "m", "N", 1e5),
            ("heave", "m", "N", 1e5),
            ("pitch", "rad", "N*m", 1e7),
        ):
            lower, upper = self.options["bounds"].get(dof, (None, None))
            balance.add_balance(
                f"mean_{dof}",
                val=0.0,
                units=units,
                lhs_name=f"residual_{dof}",
                rhs_val=0.0,
                res_ref=ref,
                eq_units=force,
                desc=f"mean {dof} at static equilibrium",
                lower=lower,
                upper=upper,
            )
        self.add_subsystem("balance", balance, promotes=["*"])
        self.add_subsystem(
            "mooring", MooringStatics(**self.options["mooring"], partials=self.options["partials"]), promotes=["*"]
        )
        if self.options["aero"] is not None:
            self.add_subsystem("aero", AeroLookup(**self.options["aero"]), promotes=["*"])
        self.add_subsystem("equilibrium", StaticEquilibrium(), promotes=["*"])
        self.nonlinear_solver = om.BroydenSolver(
            state_vars=["mean_surge", "mean_heave", "mean_pitch"],
            compute_jacobian=True,
            maxiter=30,
            atol=1e-3,
            rtol=1e-12,
            iprint=-1,
            err_on_non_converge=True,
        )
        self.linear_solver = om.DirectSolver()
        self.reset_warm_start()

    def reset_warm_start(self) -> None:
        """Start the next solve from still water and a freshly computed Jacobian, as after set-up.

        OpenMDAO's Broyden solver otherwise opens a solve with a Broyden update of the previous
        solve's inverse Jacobian (its ``_recompute_jacobian`` flag; OpenMDAO is pinned), and the
        result would depend on the solve before it within the solver's tolerance.
        """
        self._converged = [0.0, 0.0, 0.0]  # last converged (surge, heave, pitch): still water until a solve
        self._from_still_water = True
        self.nonlinear_solver._recompute_jacobian = True

    def guess_nonlinear(self, inputs, outputs, residuals):
        """Start from the last converged state; after a failed solve, from the one before it.

        The first solve after set-up or :meth:`reset_warm_start` starts from still water.

        States are warm-started from the last solve. After a failed one (an optimiser's step to a
        line stretched taut, say) they hold the failing iterate, where every later design's solve
        would fail too; the balance residuals left behind are then far above the solver's tolerance,
        and the states go back to the last converged ones (still water if there were none).
        """
        dofs = [f"mean_{dof}" for dof in ("surge", "heave", "pitch")]
        if self._from_still_water:
            self._from_still_water = False
            for name, value in zip(dofs, self._converged, strict=True):
                outputs[name] = value
            return
        left = [float(residuals[name][0]) for name in dofs]
        if all(np.isfinite(left)) and max(abs(r) for r in left) <= RESTART_RESIDUAL:
            self._converged = [float(outputs[name][0]) for name in dofs]
            return
        for name, value in zip(dofs, self._converged, strict=True):
            outputs[name] = value
