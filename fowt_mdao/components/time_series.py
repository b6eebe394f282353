"""TimeSeries: inverse FFT of the frequency-domain response to 1 h records (Eqs 11-12).

Waves get seeded random phases; the turbulent thrust keeps the phases of its precomputed record.
"""

import numpy as np
import openmdao.api as om

from fowt_mdao.physics.time_series import FftGrid, complex_amplitudes, random_phases, synthesize

_UNITS = {"surge": "m", "heave": "m", "pitch": "rad"}


class TimeSeries(om.ExplicitComponent):
    """Motions, accelerations, nacelle acceleration and rotor thrust as time series."""

    def initialize(self):
        self.options.declare("grid", types=FftGrid, desc="FFT band of the record")
        self.options.declare("seed", types=int, desc="seed of the random wave phases")
        self.options.declare("hub_height", types=float, desc="hub height [m]")
        self.options.declare("waves", types=bool, default=True, desc="the case has waves")
        self.options.declare("wind", types=bool, default=False, desc="the case has turbulent wind")
        self.options.declare("label", types=str, default="design", desc="label passed to on_done")
        self.options.declare("on_done", default=None, allow_none=True, desc="callback(label) after compute (progress)")

    def setup(self):
        o = self.options
        grid: FftGrid = o["grid"]
        n, nt = grid.k_hi - grid.k_lo, grid.n_time
        for dof, u in _UNITS.items():
            self.add_input(f"mean_{dof}", 0.0, units=u, desc=f"mean {dof} (static equilibrium)")
            for part in ("re", "im"):
                if o["waves"]:
                    self.add_input(f"rao_{dof}_{part}", np.zeros(n), units=f"{u}/m", desc=f"{dof} wave RAO, {part}")
                if o["wind"]:
                    self.add_input(
                        f"rao_thrust_{dof}_{part}",
                        np.zeros(n),
                        units=f"{u}/N",
                        desc=f"{dof} response per unit thrust, {part}",
                    )
        if o["waves"]:
            self.add_input("wave_psd", np.zeros(n), units="m**2*s/rad", desc="wave elevation PSD on the band")
        if o["wind"]:
            for part in ("re", "im"):
                self.add_input(f"thrust_amp_{part}", np.zeros(n), units="N", desc=f"thrust amplitudes, {part}")
            self.add_input("aero_thrust", 0.0, units="N", desc="mean rotor thrust")
            self.add_input("dthrust_du", 0.0, units="N*s/m", desc="dT/dU: aerodynamic damping")
        self.add_output("time", grid.time, units="s", desc="sample times")
        self.add_output("wave_elevation", np.zeros(nt), units="m", desc="wave elevation at the origin")
        for dof, u in _UNITS.items():
            self.add_output(f"{dof}_ts", np.zeros(nt), units=u, desc=f"platform {dof} time series")
        self.add_output("surge_acc_ts", np.zeros(nt), units="m/s**2", desc="platform surge acceleration")
        self.add_output("pitch_acc_ts", np.zeros(nt), units="rad/s**2", desc="platform pitch acceleration")
        self.add_output(
            "nacelle_acc_ts", np.zeros(nt), units="m/s**2", desc="nacelle fore-aft kinematic acceleration at hub height"
        )
        self.add_output(
            "thrust_ts",
            np.zeros(nt),
            units="N",
            desc="rotor thrust: mean + turbulent fluctuation - dT/dU x hub fore-aft velocity",
        )

    def compute(self, inputs, outputs):
        o = self.options
        grid: FftGrid = o["grid"]
        omega = grid.omega
        motion = np.zeros((omega.size, 3), dtype=complex)
        wave = np.zeros(omega.size, dtype=complex)
        thrust = np.zeros(omega.size, dtype=complex)
        if o["waves"]:
            wave = complex_amplitudes(inputs["wave_psd"], grid.d_omega, random_phases(omega.size, o["seed"]))
            motion += self._rao(inputs, "rao") * wave[:, None]
        if o["wind"]:
            thrust = inputs["thrust_amp_re"] + 1j * inputs["thrust_amp_im"]
            motion += self._rao(inputs, "rao_thrust") * thrust[:, None]
        acc = -(omega**2)[:, None] * motion
        hub_vel = 1j * omega * (motion[:, 0] + o["hub_height"] * motion[:, 2])
        if o["wind"]:
            thrust = thrust - inputs["dthrust_du"].item() * hub_vel
        series = synthesize(grid, np.column_stack([wave, motion, acc[:, 0], acc[:, 2], thrust]))
        outputs["time"] = grid.time
        outputs["wave_elevation"] = series[:, 0]
        for k, dof in enumerate(_UNITS):
            outputs[f"{dof}_ts"] = inputs[f"mean_{dof}"] + series[:, k + 1]
        outputs["surge_acc_ts"], outputs["pitch_acc_ts"] = series[:, 4], series[:, 5]
        outputs["nacelle_acc_ts"] = series[:, 4] + o["hub_height"] * series[:, 5]
        outputs["thrust_ts"] = (inputs["aero_thrust"].item() if o["wind"] else 0.0) + series[:, 6]
        if o["on_done"] is not None:
            o["on_done"](o["label"])

    @staticmethod
    def _rao(inputs, prefix: str) -> np.ndarray:
        return np.stack([inputs[f"{prefix}_{d}_re"] + 1j * inputs[f"{prefix}_{d}_im"] for d in _UNITS], axis=-1)
