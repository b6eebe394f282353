"""TimeSeries: inverse FFT of the frequency-domain response to 1 h records (Eqs 11-12).

Waves get seeded random phases; the turbulent thrust keeps the phases of its precomputed record.
"""

import numpy as np

from fowt_mdao import om
from fowt_mdao.physics.time_series import FftGrid, complex_amplitudes, random_phases, synthesize

_UNITS = {"surge": "m", "heave": "m", "pitch": "rad"}
_SERIES_OUTPUTS = (
    "wave_elevation",
    "surge_ts",
    "heave_ts",
    "pitch_ts",
    "surge_acc_ts",
    "pitch_acc_ts",
    "nacelle_acc_ts",
    "thrust_ts",
)


def _pair(vector, prefix: str) -> np.ndarray:
    """Re + i im of a variable pair in a derivative vector (zero where absent)."""
    re, im = (vector[f"{prefix}_{p}"] if f"{prefix}_{p}" in vector else 0.0 for p in ("re", "im"))
    return np.asarray(re + 1j * np.asarray(im), complex)


def _add_pair(vector, prefix: str, bar: np.ndarray) -> None:
    """Add a complex adjoint to a variable pair: d/d re = Re, d/d im = Im."""
    for part, value in (("re", bar.real), ("im", bar.imag)):
        if f"{prefix}_{part}" in vector:
            vector[f"{prefix}_{part}"] += value


def _add(vector, name: str, value: np.ndarray) -> None:
    if name in vector:
        vector[name] += value


def _sum(a, b):
    if a is None:
        return b
    return a if b is None else a + b


def _half_ratio(d_psd: np.ndarray, psd: np.ndarray) -> np.ndarray:
    """D sqrt(S) / sqrt(S) = dS / 2S; zero where S = 0 (no energy, no amplitude to scale)."""
    return np.divide(d_psd, 2.0 * psd, out=np.zeros_like(np.asarray(d_psd, float)), where=psd > 0.0)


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

    def compute_jacvec_product(self, inputs, d_inputs, d_outputs, mode):
        """The synthesis is linear in the RAOs and amplitudes: products by the inverse FFT (fwd) or the FFT (rev).

        Eq. (12) on the band, x(t) = sum_k Re(a_k exp(i w_k t)), has the adjoint
        (d/d Re a_k + i d/d Im a_k) = rfft(x_bar)_k; the wave amplitude sqrt(2 S dw) exp(i phi)
        changes by a dS / 2S (none where S = 0).
        """
        o = self.options
        grid: FftGrid = o["grid"]
        omega, hub = grid.omega, o["hub_height"]
        parts = self._parts(inputs)
        if mode == "fwd":
            d_wave = np.zeros(omega.size, complex)
            d_motion = np.zeros((omega.size, 3), complex)
            d_thrust = np.zeros(omega.size, complex)
            if o["waves"]:
                if "wave_psd" in d_inputs:
                    d_wave = parts["wave"] * _half_ratio(d_inputs["wave_psd"], inputs["wave_psd"])
                d_motion += parts["rao"] * d_wave[:, None] + self._d_rao(d_inputs, "rao") * parts["wave"][:, None]
            if o["wind"]:
                d_thrust = _pair(d_inputs, "thrust_amp")
                d_motion += parts["rao_thrust"] * d_thrust[:, None]
                d_motion += self._d_rao(d_inputs, "rao_thrust") * parts["thrust"][:, None]
            d_acc = -(omega**2)[:, None] * d_motion
            d_hub = 1j * omega * (d_motion[:, 0] + hub * d_motion[:, 2])
            d_force = np.zeros(omega.size, complex)
            if o["wind"]:
                dtdu = inputs["dthrust_du"].item()
                d_dtdu = d_inputs["dthrust_du"].item() if "dthrust_du" in d_inputs else 0.0
                d_force = d_thrust - dtdu * d_hub - d_dtdu * parts["hub_vel"]
            series = synthesize(grid, np.column_stack([d_wave, d_motion, d_acc[:, 0], d_acc[:, 2], d_force]))
            _add(d_outputs, "wave_elevation", series[:, 0])
            for k, dof in enumerate(_UNITS):
                mean = d_inputs[f"mean_{dof}"].item() if f"mean_{dof}" in d_inputs else 0.0
                _add(d_outputs, f"{dof}_ts", mean + series[:, k + 1])
            _add(d_outputs, "surge_acc_ts", series[:, 4])
            _add(d_outputs, "pitch_acc_ts", series[:, 5])
            _add(d_outputs, "nacelle_acc_ts", series[:, 4] + hub * series[:, 5])
            aero = d_inputs["aero_thrust"].item() if o["wind"] and "aero_thrust" in d_inputs else 0.0
            _add(d_outputs, "thrust_ts", aero + series[:, 6])
            return
        # rev: the adjoint of each step, in reverse order
        seed = {name: d_outputs[name] if name in d_outputs else None for name in _SERIES_OUTPUTS}
        zero = np.zeros(grid.n_time)
        s = [
            seed["wave_elevation"],
            seed["surge_ts"],
            seed["heave_ts"],
            seed["pitch_ts"],
            _sum(seed["surge_acc_ts"], seed["nacelle_acc_ts"]),
            _sum(seed["pitch_acc_ts"], None if seed["nacelle_acc_ts"] is None else hub * seed["nacelle_acc_ts"]),
            seed["thrust_ts"],
        ]
        bar = [np.fft.rfft(zero if x is None else x)[grid.k_lo : grid.k_hi] for x in s]
        for k, dof in enumerate(_UNITS):
            if f"mean_{dof}" in d_inputs and s[k + 1] is not None:
                d_inputs[f"mean_{dof}"] += s[k + 1].sum()
        wave_bar, motion_bar, thrust_bar = bar[0], np.column_stack(bar[1:4]), np.zeros(omega.size, complex)
        motion_bar[:, 0] += -(omega**2) * bar[4]
        motion_bar[:, 2] += -(omega**2) * bar[5]
        if o["wind"]:
            if "aero_thrust" in d_inputs and s[6] is not None:
                d_inputs["aero_thrust"] += s[6].sum()
            dtdu = inputs["dthrust_du"].item()
            thrust_bar += bar[6]
            hub_bar = -dtdu * bar[6]
            if "dthrust_du" in d_inputs:
                d_inputs["dthrust_du"] += -np.sum((parts["hub_vel"].conj() * bar[6]).real)
            motion_bar[:, 0] += -1j * omega * hub_bar
            motion_bar[:, 2] += -1j * omega * hub * hub_bar
            thrust_bar += np.sum(parts["rao_thrust"].conj() * motion_bar, axis=1)
            self._add_rao_bar(d_inputs, "rao_thrust", parts["thrust"].conj()[:, None] * motion_bar)
            _add_pair(d_inputs, "thrust_amp", thrust_bar)
        if o["waves"]:
            wave_bar = wave_bar + np.sum(parts["rao"].conj() * motion_bar, axis=1)
            self._add_rao_bar(d_inputs, "rao", parts["wave"].conj()[:, None] * motion_bar)
            if "wave_psd" in d_inputs:
                d_inputs["wave_psd"] += _half_ratio((parts["wave"].conj() * wave_bar).real, inputs["wave_psd"])

    def _parts(self, inputs) -> dict:
        """The complex band quantities of :meth:`compute` that the products need."""
        o, grid = self.options, self.options["grid"]
        omega = grid.omega
        parts = {"wave": np.zeros(omega.size, complex), "thrust": np.zeros(omega.size, complex)}
        motion = np.zeros((omega.size, 3), dtype=complex)
        if o["waves"]:
            parts["wave"] = complex_amplitudes(inputs["wave_psd"], grid.d_omega, random_phases(omega.size, o["seed"]))
            parts["rao"] = self._rao(inputs, "rao")
            motion += parts["rao"] * parts["wave"][:, None]
        if o["wind"]:
            parts["thrust"] = inputs["thrust_amp_re"] + 1j * inputs["thrust_amp_im"]
            parts["rao_thrust"] = self._rao(inputs, "rao_thrust")
            motion += parts["rao_thrust"] * parts["thrust"][:, None]
        parts["hub_vel"] = 1j * omega * (motion[:, 0] + o["hub_height"] * motion[:, 2])
        return parts

    @staticmethod
    def _d_rao(d_inputs, prefix: str) -> np.ndarray:
        cols = []
        for d in _UNITS:
            cols.append(_pair(d_inputs, f"{prefix}_{d}"))
        return np.stack(cols, axis=-1)

    @staticmethod
    def _add_rao_bar(d_inputs, prefix: str, bar: np.ndarray) -> None:
        for k, d in enumerate(_UNITS):
            _add_pair(d_inputs, f"{prefix}_{d}", bar[:, k])

    @staticmethod
    def _rao(inputs, prefix: str) -> np.ndarray:
        return np.stack([inputs[f"{prefix}_{d}_re"] + 1j * inputs[f"{prefix}_{d}_im"] for d in _UNITS], axis=-1)
