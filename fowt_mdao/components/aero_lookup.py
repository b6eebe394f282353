"""AeroLookup: rotor loads from the precomputed aero table at the current mean pitch."""

import numpy as np

from fowt_mdao import om
from fowt_mdao.components._memo import LastPoint
from fowt_mdao.physics.aero import AeroTable, AeroTableRangeError, lookup, rotor_force_on_platform
from fowt_mdao.physics.time_series import FftGrid


class AeroLookup(om.ExplicitComponent):
    """Mean rotor loads, dT/dU and fluctuating-thrust amplitudes for (U, TI, tilt + mean pitch).

    A compute at the last compute's inputs (the statics' Broyden solver asks several times per
    point) writes its outputs again without a lookup.
    """

    def initialize(self):
        self.options.declare("table", types=AeroTable, recordable=False, desc="precomputed aero table (12 MB)")
        self.options.declare("grid", types=FftGrid, desc="FFT band of the response record")
        self.options.declare("hub_height", types=float, desc="hub height above the waterline [m]")
        self.options.declare("overhang", types=float, desc="hub distance upwind of the tower axis [m]")
        self.options.declare("shaft_tilt_deg", types=float, desc="shaft tilt [deg]")

    def setup(self):
        grid: FftGrid = self.options["grid"]
        n = grid.k_hi - grid.k_lo
        self.add_input("wind_speed", 0.0, units="m/s", desc="mean hub-height wind speed")
        self.add_input("turbulence_intensity", 0.14, desc="longitudinal turbulence intensity (std/mean)")
        self.add_input("mean_pitch", 0.0, units="rad", desc="mean platform pitch (inclines the rotor)")
        self.add_output("aero_thrust", 0.0, units="N", desc="mean rotor thrust along the shaft")
        self.add_output("aero_hub_moment", 0.0, units="N*m", desc="mean rotor pitching moment about the hub")
        self.add_output("aero_power", 0.0, units="W", desc="mean aerodynamic power")
        self.add_output("rotor_speed", 0.0, units="rpm", desc="rotor speed of the steady schedule")
        self.add_output("blade_pitch", 0.0, units="deg", desc="blade pitch of the steady schedule")
        self.add_output("dthrust_du", 0.0, units="N*s/m", desc="dT/dU at fixed rotor speed and pitch")
        self.add_output("aero_force_surge", 0.0, units="N", desc="mean rotor force on the platform, surge")
        self.add_output("aero_force_heave", 0.0, units="N", desc="mean rotor force on the platform, heave")
        self.add_output("aero_moment_pitch", 0.0, units="N*m", desc="mean rotor moment about the origin, pitch")
        for part in ("re", "im"):
            self.add_output(
                f"thrust_amp_{part}",
                np.zeros(n),
                units="N",
                desc=f"fluctuating thrust complex amplitudes on the response band, {part} part",
            )
        # a multilinear table lookup: finite differences in the mean pitch, declared here (steps well
        # inside a cell); the statics' Broyden solver starts from these forward differences. Wind
        # speed and turbulence intensity are the case's conditions, not design inputs: a step there
        # would leave the table at its edges (25 m/s), so they have no partials
        self.declare_partials("*", "mean_pitch", method="fd", step=1e-4)
        self._last = LastPoint(["wind_speed", "turbulence_intensity", "mean_pitch"])

    def compute(self, inputs, outputs):
        key = self._last.key(inputs)
        if self._last.recall(key, outputs):
            return
        o = self.options
        grid: FftGrid = o["grid"]
        incl = np.deg2rad(o["shaft_tilt_deg"]) + inputs["mean_pitch"].item()
        try:
            pt = lookup(
                o["table"],
                inputs["wind_speed"].item(),
                inputs["turbulence_intensity"].item(),
                np.rad2deg(inputs["mean_pitch"].item()),
            )
        except AeroTableRangeError as exc:
            raise om.AnalysisError(str(exc)) from exc
        fx, fz, my = rotor_force_on_platform(pt.thrust, pt.hub_moment, incl, o["hub_height"], o["overhang"])
        outputs["aero_thrust"], outputs["aero_hub_moment"], outputs["aero_power"] = pt.thrust, pt.hub_moment, pt.power
        outputs["rotor_speed"], outputs["blade_pitch"] = pt.rotor_speed_rpm, pt.pitch_deg
        outputs["dthrust_du"] = pt.dthrust_du
        outputs["aero_force_surge"], outputs["aero_force_heave"], outputs["aero_moment_pitch"] = fx, fz, my
        amp = np.zeros(grid.k_hi - grid.k_lo, dtype=complex)
        k = np.arange(grid.k_lo, grid.k_hi)
        inside = k <= pt.thrust_fft.size
        amp[inside] = pt.thrust_fft[k[inside] - 1]
        outputs["thrust_amp_re"], outputs["thrust_amp_im"] = amp.real, amp.imag
        self._last.store(key, outputs)
