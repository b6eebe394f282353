"""FrequencyDomainDynamics: Eq. (3) on the FFT band with Borgman-linearised drag; RAOs and PSDs."""

import numpy as np
import openmdao.api as om

from fowt_mdao.components._dof import add_mass_stiffness_inputs, mass_and_stiffness
from fowt_mdao.components.bem import add_bem_inputs, read_bem_inputs
from fowt_mdao.physics.errors import PhysicsError
from fowt_mdao.physics.frequency_domain import DragStrips, Excitation, solve_linearised, spectral_std
from fowt_mdao.physics.hydrostatics import check_stable
from fowt_mdao.physics.spar_geometry import SparProfile, drag_strips
from fowt_mdao.physics.time_series import FftGrid
from fowt_mdao.physics.waves import jonswap

_RAO_UNITS = {"surge": "m/m", "heave": "m/m", "pitch": "rad/m"}
_PSD_UNITS = {"surge": "m**2*s/rad", "heave": "m**2*s/rad", "pitch": "rad*s"}


class FrequencyDomainDynamics(om.ExplicitComponent):
    """Wave response of the moored spar: RAOs, motion PSDs and the converged viscous damping."""

    def initialize(self):
        self.options.declare("grid", types=FftGrid, desc="FFT band of the time-series record")
        self.options.declare("n_bem", types=int, desc="number of BEM frequencies")
        self.options.declare("n_hull", types=int, desc="number of hull stations")
        self.options.declare("rho", types=float, desc="water density [kg/m^3]")
        self.options.declare("drag_coefficient", types=float, desc="transverse drag coefficient of the hull")
        self.options.declare("hub_height", types=float, desc="hub height for the nacelle acceleration [m]")
        self.options.declare("gamma", default=None, allow_none=True, desc="JONSWAP gamma (None: DNV-RP-C205)")
        self.options.declare("viscous_rtol", types=float, default=1e-4, desc="Borgman iteration tolerance")

    def setup(self):
        n = self.options["grid"].k_hi - self.options["grid"].k_lo
        nh = self.options["n_hull"]
        add_bem_inputs(self, self.options["n_bem"])
        self.add_input("hull_stations_z", np.linspace(-1, 0, nh), units="m", desc="hull station heights")
        self.add_input("hull_radii", np.ones(nh), units="m", desc="hull outer radius at the stations")
        add_mass_stiffness_inputs(self)
        self.add_input("additional_damping_surge", 0.0, units="N*s/m", desc="additional linear damping, surge")
        self.add_input("additional_damping_heave", 0.0, units="N*s/m", desc="additional linear damping, heave")
        self.add_input("additional_damping_pitch", 0.0, units="N*m*s/rad", desc="additional linear damping, pitch")
        self.add_input("hs", 1.0, units="m", desc="significant wave height")
        self.add_input("tp", 10.0, units="s", desc="peak period")

        self.add_output("omega", np.zeros(n), units="rad/s", desc="response frequencies (FFT band)")
        self.add_output("wave_psd", np.zeros(n), units="m**2*s/rad", desc="JONSWAP wave elevation PSD")
        for dof in ("surge", "heave", "pitch"):
            for part in ("re", "im"):
                self.add_output(
                    f"rao_{dof}_{part}",
                    np.zeros(n),
                    units=_RAO_UNITS[dof],
                    desc=f"{dof} RAO per unit wave amplitude, {part} part",
                )
            self.add_output(f"psd_{dof}", np.zeros(n), units=_PSD_UNITS[dof], desc=f"{dof} response PSD")
            self.add_output(f"std_{dof}", 0.0, units=_RAO_UNITS[dof].split("/")[0], desc=f"{dof} std (spectral)")
        self.add_output("psd_nacelle_acc", np.zeros(n), units="m**2/s**3", desc="nacelle fore-aft acceleration PSD")
        self.add_output("std_nacelle_acc", 0.0, units="m/s**2", desc="nacelle fore-aft acceleration std (spectral)")
        self.add_output("b_visc_11", 0.0, units="N*s/m", desc="linearised viscous damping, surge-surge")
        self.add_output("b_visc_15", 0.0, units="N*s/rad", desc="linearised viscous damping, surge-pitch")
        self.add_output("b_visc_55", 0.0, units="N*m*s/rad", desc="linearised viscous damping, pitch-pitch")
        self.add_output("viscous_iterations", 0.0, desc="Borgman iterations to convergence (count)")

    def compute(self, inputs, outputs):
        o = self.options
        grid: FftGrid = o["grid"]
        omega = grid.omega
        hydro = read_bem_inputs(inputs).interpolate(omega, c33_froude_krylov=inputs["c33"].item())
        m, c = mass_and_stiffness(inputs)
        b_add = np.diag([inputs[f"additional_damping_{d}"][0] for d in ("surge", "heave", "pitch")])
        try:
            check_stable(c)
            z, length, dia = drag_strips(SparProfile(z=inputs["hull_stations_z"].copy(), r=inputs["hull_radii"].copy()))
            strips = DragStrips(z=z, length=length, diameter=dia, cd=o["drag_coefficient"], rho=o["rho"])
            wave = jonswap(omega, inputs["hs"].item(), inputs["tp"].item(), o["gamma"])
            sol = solve_linearised(
                omega,
                m,
                hydro.added_mass,
                hydro.damping + b_add[None],
                c,
                [Excitation(force=hydro.excitation, psd=wave)],
                strips,
                rtol=o["viscous_rtol"],
            )
        except PhysicsError as exc:
            raise om.AnalysisError(f"{type(exc).__name__}: {exc}") from exc
        rao = sol.raos[0]
        acc = -(omega**2) * (rao[:, 0] + o["hub_height"] * rao[:, 2])
        outputs["omega"] = omega
        outputs["wave_psd"] = wave
        for k, dof in enumerate(("surge", "heave", "pitch")):
            outputs[f"rao_{dof}_re"], outputs[f"rao_{dof}_im"] = rao[:, k].real, rao[:, k].imag
            outputs[f"psd_{dof}"] = sol.psd[:, k]
            outputs[f"std_{dof}"] = spectral_std(omega, sol.psd[:, k])
        outputs["psd_nacelle_acc"] = np.abs(acc) ** 2 * wave
        outputs["std_nacelle_acc"] = spectral_std(omega, outputs["psd_nacelle_acc"])
        outputs["b_visc_11"], outputs["b_visc_15"] = sol.viscous_damping[0, 0], sol.viscous_damping[0, 2]
        outputs["b_visc_55"] = sol.viscous_damping[2, 2]
        outputs["viscous_iterations"] = sol.iterations
