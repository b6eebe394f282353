"""TimeSeries: seeded random phases and inverse FFT to motion and nacelle-acceleration records."""

import numpy as np
import openmdao.api as om

from fowt_mdao.physics.time_series import FftGrid, complex_amplitudes, random_phases, synthesize

_UNITS = {"surge": "m", "heave": "m", "pitch": "rad"}


class TimeSeries(om.ExplicitComponent):
    """eta(t) = mean + Re sum RAO(w_k) a_k exp(i w_k t) for surge, heave, pitch, nacelle acceleration."""

    def initialize(self):
        self.options.declare("grid", types=FftGrid, desc="FFT band of the record")
        self.options.declare("seed", types=int, desc="seed of the random wave phases")
        self.options.declare("hub_height", types=float, desc="hub height [m]")

        self.options.declare("label", types=str, default="design", desc="label passed to on_done")
        self.options.declare("on_done", default=None, allow_none=True, desc="callback(label) after compute (progress)")

    def setup(self):
        grid: FftGrid = self.options["grid"]
        n, nt = grid.k_hi - grid.k_lo, grid.n_time
        self.add_input("wave_psd", np.zeros(n), units="m**2*s/rad", desc="wave elevation PSD on the band")
        for dof, u in _UNITS.items():
            for part in ("re", "im"):
                self.add_input(f"rao_{dof}_{part}", np.zeros(n), units=f"{u}/m", desc=f"{dof} RAO, {part} part")
            self.add_input(f"mean_{dof}", 0.0, units=u, desc=f"mean {dof} (static equilibrium)")
        self.add_output("time", grid.time, units="s", desc="sample times")
        self.add_output("wave_elevation", np.zeros(nt), units="m", desc="wave elevation at the origin")
        for dof, u in _UNITS.items():
            self.add_output(f"{dof}_ts", np.zeros(nt), units=u, desc=f"platform {dof} time series")
        self.add_output(
            "nacelle_acc_ts", np.zeros(nt), units="m/s**2", desc="nacelle fore-aft kinematic acceleration at hub height"
        )

    def compute(self, inputs, outputs):
        grid: FftGrid = self.options["grid"]
        omega = grid.omega
        phases = random_phases(omega.size, self.options["seed"])
        wave = complex_amplitudes(inputs["wave_psd"], grid.d_omega, phases)
        rao = np.stack([inputs[f"rao_{d}_re"] + 1j * inputs[f"rao_{d}_im"] for d in _UNITS], axis=-1)
        acc = -(omega**2) * (rao[:, 0] + self.options["hub_height"] * rao[:, 2])
        amps = np.column_stack([wave, rao * wave[:, None], acc * wave])
        series = synthesize(grid, amps)
        outputs["time"] = grid.time
        outputs["wave_elevation"] = series[:, 0]
        for k, dof in enumerate(_UNITS):
            outputs[f"{dof}_ts"] = inputs[f"mean_{dof}"] + series[:, k + 1]
        outputs["nacelle_acc_ts"] = series[:, 4]
        if self.options["on_done"] is not None:
            self.options["on_done"](self.options["label"])
