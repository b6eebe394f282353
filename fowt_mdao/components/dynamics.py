"""FrequencyDomainDynamics: Eq. (3) on the FFT band with Borgman-linearised drag; RAOs and PSDs."""

import numpy as np
import openmdao.api as om

from fowt_mdao.components._dof import add_mass_stiffness_inputs, mass_and_stiffness
from fowt_mdao.components.bem import add_bem_inputs, read_bem_inputs
from fowt_mdao.physics.aero import aero_damping_matrix, rotor_force_on_platform
from fowt_mdao.physics.errors import PhysicsError
from fowt_mdao.physics.frequency_domain import DragStrips, Excitation, solve_linearised, spectral_std
from fowt_mdao.physics.hydrostatics import check_stable
from fowt_mdao.physics.spar_geometry import SparProfile, drag_strips
from fowt_mdao.physics.time_series import FftGrid
from fowt_mdao.physics.waves import jonswap

_RAO_UNITS = {"surge": "m/m", "heave": "m/m", "pitch": "rad/m"}
_THRUST_RAO_UNITS = {"surge": "m/N", "heave": "m/N", "pitch": "rad/N"}
_PSD_UNITS = {"surge": "m**2*s/rad", "heave": "m**2*s/rad", "pitch": "rad*s"}


class FrequencyDomainDynamics(om.ExplicitComponent):
    """Response of the moored spar to waves and/or turbulent thrust (Eq. 3), Borgman drag iterated.

    Channels: waves (JONSWAP x excitation X) and wind (fluctuating thrust amplitudes at the hub,
    with dT/dU as aerodynamic damping). Outputs RAOs per channel, total PSDs and the damping.
    """

    def initialize(self):
        self.options.declare("grid", types=FftGrid, desc="FFT band of the time-series record")
        self.options.declare("n_bem", types=int, desc="number of BEM frequencies")
        self.options.declare("n_hull", types=int, desc="number of hull stations")
        self.options.declare("rho", types=float, desc="water density [kg/m^3]")
        self.options.declare("drag_coefficient", types=float, desc="transverse drag coefficient of the hull")
        self.options.declare("hub_height", types=float, desc="hub height for the nacelle acceleration [m]")
        self.options.declare("overhang", types=float, default=0.0, desc="hub upwind of the tower axis [m]")
        self.options.declare("shaft_tilt_deg", types=float, default=0.0, desc="shaft tilt [deg]")
        self.options.declare("gamma", default=None, allow_none=True, desc="JONSWAP gamma (None: DNV-RP-C205)")
        self.options.declare("viscous_rtol", types=float, default=1e-4, desc="Borgman iteration tolerance")
        self.options.declare("waves", types=bool, default=True, desc="include the wave channel")
        self.options.declare("wind", types=bool, default=False, desc="include the turbulent-thrust channel")
        self.options.declare(
            "borgman_velocity",
            default="total",
            values=("total", "wave"),
            desc="motion whose velocity std linearises the drag: all channels, or the waves' alone (Eq. 6)",
        )

    def setup(self):
        o = self.options
        n, nh = o["grid"].k_hi - o["grid"].k_lo, o["n_hull"]
        add_bem_inputs(self, o["n_bem"])
        self.add_input("hull_stations_z", np.linspace(-1, 0, nh), units="m", desc="hull station heights")
        self.add_input("hull_radii", np.ones(nh), units="m", desc="hull outer radius at the stations")
        add_mass_stiffness_inputs(self)
        self.add_input("additional_damping_surge", 0.0, units="N*s/m", desc="additional linear damping, surge")
        self.add_input("additional_damping_heave", 0.0, units="N*s/m", desc="additional linear damping, heave")
        self.add_input("additional_damping_pitch", 0.0, units="N*m*s/rad", desc="additional linear damping, pitch")
        self.add_output("omega", np.zeros(n), units="rad/s", desc="response frequencies (FFT band)")
        if o["waves"]:
            self.add_input("hs", 1.0, units="m", desc="significant wave height")
            self.add_input("tp", 10.0, units="s", desc="peak period")
            self.add_output("wave_psd", np.zeros(n), units="m**2*s/rad", desc="JONSWAP wave elevation PSD")
        if o["wind"]:
            self.add_input("mean_pitch", 0.0, units="rad", desc="mean platform pitch (rotor inclination)")
            self.add_input("dthrust_du", 0.0, units="N*s/m", desc="dT/dU: aerodynamic damping")
            for part in ("re", "im"):
                self.add_input(f"thrust_amp_{part}", np.zeros(n), units="N", desc=f"thrust amplitudes, {part} part")
        for dof in ("surge", "heave", "pitch"):
            for part in ("re", "im"):
                if o["waves"]:
                    self.add_output(
                        f"rao_{dof}_{part}",
                        np.zeros(n),
                        units=_RAO_UNITS[dof],
                        desc=f"{dof} RAO per unit wave amplitude, {part} part",
                    )
                if o["wind"]:
                    self.add_output(
                        f"rao_thrust_{dof}_{part}",
                        np.zeros(n),
                        units=_THRUST_RAO_UNITS[dof],
                        desc=f"{dof} response per unit fluctuating thrust, {part} part",
                    )
            self.add_output(f"psd_{dof}", np.zeros(n), units=_PSD_UNITS[dof], desc=f"{dof} response PSD")
            self.add_output(f"std_{dof}", 0.0, units=_RAO_UNITS[dof].split("/")[0], desc=f"{dof} std (spectral)")
        self.add_output("psd_nacelle_acc", np.zeros(n), units="m**2/s**3", desc="nacelle fore-aft acceleration PSD")
        self.add_output("std_nacelle_acc", 0.0, units="m/s**2", desc="nacelle fore-aft acceleration std (spectral)")
        self.add_output("b_visc_11", 0.0, units="N*s/m", desc="linearised viscous damping, surge-surge")
        self.add_output("b_visc_15", 0.0, units="N*s/rad", desc="linearised viscous damping, surge-pitch")
        self.add_output("b_visc_55", 0.0, units="N*m*s/rad", desc="linearised viscous damping, pitch-pitch")
        self.add_output("viscous_iterations", 0.0, desc="Borgman iterations to convergence (count)")

    def _channels(self, inputs, omega, hydro) -> tuple[list[Excitation], np.ndarray]:
        """Excitation channels (waves, wind) and the aerodynamic damping matrix."""
        o, grid = self.options, self.options["grid"]
        channels, b_aero = [], np.zeros((3, 3))
        if o["waves"]:
            wave = jonswap(omega, inputs["hs"].item(), inputs["tp"].item(), o["gamma"])
            channels.append(Excitation(force=hydro.excitation, psd=wave))
        if o["wind"]:
            incl = np.deg2rad(o["shaft_tilt_deg"]) + inputs["mean_pitch"].item()
            unit = np.array(rotor_force_on_platform(1.0, 0.0, incl, o["hub_height"], o["overhang"]))
            amp = inputs["thrust_amp_re"] + 1j * inputs["thrust_amp_im"]
            psd = np.abs(amp) ** 2 / (2.0 * grid.d_omega)  # deterministic amplitudes as a one-sided PSD
            channels.append(Excitation(force=np.tile(unit.astype(complex), (omega.size, 1)), psd=psd))
            b_aero = aero_damping_matrix(inputs["dthrust_du"].item(), incl, o["hub_height"])
        return channels, b_aero

    def compute(self, inputs, outputs):
        o = self.options
        omega = o["grid"].omega
        hydro = read_bem_inputs(inputs).interpolate(omega, c33_froude_krylov=inputs["c33"].item())
        m, c = mass_and_stiffness(inputs)
        b_add = np.diag([inputs[f"additional_damping_{d}"][0] for d in ("surge", "heave", "pitch")])
        channels, b_aero = self._channels(inputs, omega, hydro)
        try:
            check_stable(c)
            z, length, dia = drag_strips(SparProfile(z=inputs["hull_stations_z"].copy(), r=inputs["hull_radii"].copy()))
            strips = DragStrips(z=z, length=length, diameter=dia, cd=o["drag_coefficient"], rho=o["rho"])
            sol = solve_linearised(
                omega,
                m,
                hydro.added_mass,
                hydro.damping + (b_add + b_aero)[None],
                c,
                channels,
                strips,
                rtol=o["viscous_rtol"],
                drag_channels=None if o["borgman_velocity"] == "total" else ((0,) if o["waves"] else ()),
            )
        except PhysicsError as exc:
            raise om.AnalysisError(f"{type(exc).__name__}: {exc}") from exc
        outputs["omega"] = omega
        names = (["rao"] if o["waves"] else []) + (["rao_thrust"] if o["wind"] else [])
        acc_psd = np.zeros(omega.size)
        for name, rao, ch in zip(names, sol.raos, channels, strict=True):
            for k, dof in enumerate(("surge", "heave", "pitch")):
                outputs[f"{name}_{dof}_re"], outputs[f"{name}_{dof}_im"] = rao[:, k].real, rao[:, k].imag
            acc_psd += np.abs(omega**2 * (rao[:, 0] + o["hub_height"] * rao[:, 2])) ** 2 * ch.psd
        if o["waves"]:
            outputs["wave_psd"] = channels[0].psd
        for k, dof in enumerate(("surge", "heave", "pitch")):
            outputs[f"psd_{dof}"] = sol.psd[:, k]
            outputs[f"std_{dof}"] = spectral_std(omega, sol.psd[:, k])
        outputs["psd_nacelle_acc"] = acc_psd
        outputs["std_nacelle_acc"] = spectral_std(omega, acc_psd)
        outputs["b_visc_11"], outputs["b_visc_15"] = sol.viscous_damping[0, 0], sol.viscous_damping[0, 2]
        outputs["b_visc_55"] = sol.viscous_damping[2, 2]
        outputs["viscous_iterations"] = sol.iterations
