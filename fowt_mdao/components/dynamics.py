"""ViscousDamping and FrequencyDomainDynamics: Eq. (3) on the FFT band with Borgman-linearised drag.

ViscousDamping iterates the Borgman damping to its fixed point; FrequencyDomainDynamics solves the
RAOs and PSDs with it. Split so, each has partials of a size the model can hold: the damping's are
three dense rows (implicit functions, :mod:`~fowt_mdao.physics.response_tangents`), the response's
are local in frequency (a response frequency depends on the BEM frequencies around it alone).
"""

from dataclasses import dataclass

import numpy as np

from fowt_mdao import om
from fowt_mdao.components._dof import add_mass_stiffness_inputs, mass_and_stiffness
from fowt_mdao.components._dynamics_families import Family, families
from fowt_mdao.components.bem import add_bem_inputs, read_bem_inputs
from fowt_mdao.physics.aero import aero_damping_matrix, rotor_force_on_platform
from fowt_mdao.physics.frequency_domain import (
    DragStrips,
    Excitation,
    impedance,
    moment_density,
    solve_linearised,
    solve_motions,
    spectral_std,
    velocity_moments,
)
from fowt_mdao.physics.hydro_coefficients import interpolation_weights
from fowt_mdao.physics.hydrostatics import check_stable
from fowt_mdao.physics.physics_errors import PhysicsError
from fowt_mdao.physics.response_tangents import (
    VISCOUS_BASIS,
    borgman_entries,
    borgman_moment_jacobian,
    response_tangent,
    viscous_matrix,
)
from fowt_mdao.physics.spar_geometry import SparProfile, drag_strips
from fowt_mdao.physics.time_series import FftGrid
from fowt_mdao.physics.waves import jonswap

DOFS = ("surge", "heave", "pitch")
VISCOUS = ("b_visc_11", "b_visc_15", "b_visc_55")
_RAO_UNITS = {"surge": "m/m", "heave": "m/m", "pitch": "rad/m"}
_THRUST_RAO_UNITS = {"surge": "m/N", "heave": "m/N", "pitch": "rad/N"}
_PSD_UNITS = {"surge": "m**2*s/rad", "heave": "m**2*s/rad", "pitch": "rad*s"}
_VISCOUS_UNITS = ("N*s/m", "N*s/rad", "N*m*s/rad")


@dataclass(frozen=True)
class _State:
    """The linear system at the current inputs, without the Borgman damping."""

    omega: np.ndarray
    m: np.ndarray
    a: np.ndarray  # (n, 3, 3) added mass on the band
    b: np.ndarray  # (n, 3, 3) radiation + additional + aerodynamic damping
    c: np.ndarray
    channels: list[Excitation]
    amplitude: np.ndarray | None  # complex thrust amplitudes (wind)


class _Dynamics(om.ExplicitComponent):
    """Options, inputs and the linear system shared by the two components."""

    def initialize(self):
        self.options.declare("grid", types=FftGrid, desc="FFT band of the time-series record")
        self.options.declare("bem_omega", types=np.ndarray, desc="BEM frequencies [rad/s] (the BEM inputs' grid)")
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

    def _add_inputs(self) -> int:
        o = self.options
        n = o["grid"].k_hi - o["grid"].k_lo
        add_bem_inputs(self, o["bem_omega"].size, with_grid=False)
        add_mass_stiffness_inputs(self)
        self.add_input("additional_damping_surge", 0.0, units="N*s/m", desc="additional linear damping, surge")
        self.add_input("additional_damping_heave", 0.0, units="N*s/m", desc="additional linear damping, heave")
        self.add_input("additional_damping_pitch", 0.0, units="N*m*s/rad", desc="additional linear damping, pitch")
        if o["waves"]:
            self.add_input("hs", 1.0, units="m", desc="significant wave height")
            self.add_input("tp", 10.0, units="s", desc="peak period")
        if o["wind"]:
            self.add_input("mean_pitch", 0.0, units="rad", desc="mean platform pitch (rotor inclination)")
            self.add_input("dthrust_du", 0.0, units="N*s/m", desc="dT/dU: aerodynamic damping")
            for part in ("re", "im"):
                self.add_input(f"thrust_amp_{part}", np.zeros(n), units="N", desc=f"thrust amplitudes, {part} part")
        self._weights = interpolation_weights(o["grid"].omega, o["bem_omega"])
        return n

    def _state(self, inputs) -> _State:
        o, grid = self.options, self.options["grid"]
        omega = grid.omega
        hydro = read_bem_inputs(inputs, o["bem_omega"])  # the grid is an option: fixed sparsity
        hydro = hydro.interpolate(omega, c33_froude_krylov=inputs["c33"].item())
        m, c = mass_and_stiffness(inputs)
        b_add = np.diag([inputs[f"additional_damping_{d}"][0] for d in DOFS])
        channels, b_aero, amp = [], np.zeros((3, 3)), None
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
        b = hydro.damping + (b_add + b_aero)[None]
        return _State(omega, m, hydro.added_mass, b, c, channels, amp)

    def _families(self, inputs, st: _State) -> list[Family]:
        return families(self.options, inputs, st.omega, self._weights, st.amplitude)

    def _drag_channels(self) -> tuple[int, ...] | None:
        """Channels whose response linearises the drag (None: all)."""
        o = self.options
        return None if o["borgman_velocity"] == "total" else ((0,) if o["waves"] else ())


_NOMINAL = {"hs": np.ones(1), "tp": np.full(1, 10.0), "mean_pitch": np.zeros(1), "dthrust_du": np.zeros(1)}


class ViscousDamping(_Dynamics):
    """The converged Borgman damping of the hull's drag strips (Eqs 4-9), iterated with the response."""

    def setup(self):
        n = self._add_inputs()
        nh = self.options["n_hull"]
        self.add_input("hull_stations_z", np.linspace(-1, 0, nh), units="m", desc="hull station heights")
        self.add_input("hull_radii", np.ones(nh), units="m", desc="hull outer radius at the stations")
        for name, units, tag in zip(
            VISCOUS, _VISCOUS_UNITS, ("surge-surge", "surge-pitch", "pitch-pitch"), strict=True
        ):
            self.add_output(name, 0.0, units=units, desc=f"linearised viscous damping, {tag}")
        self.add_output("viscous_iterations", 0.0, desc="Borgman iterations to convergence (count)")
        nominal = families(self.options, _NOMINAL, self.options["grid"].omega, self._weights, np.zeros(n, complex))
        self.declare_partials(list(VISCOUS), [f.name for f in nominal] + ["hull_stations_z", "hull_radii"])

    def _strips(self, z: np.ndarray, r: np.ndarray) -> DragStrips:
        zs, length, dia = drag_strips(SparProfile(z=z, r=r))
        o = self.options
        return DragStrips(z=zs, length=length, diameter=dia, cd=o["drag_coefficient"], rho=o["rho"])

    def compute(self, inputs, outputs):
        st = self._state(inputs)
        try:
            check_stable(st.c)
            sol = solve_linearised(
                st.omega,
                st.m,
                st.a,
                st.b,
                st.c,
                st.channels,
                self._strips(inputs["hull_stations_z"].copy(), inputs["hull_radii"].copy()),
                rtol=self.options["viscous_rtol"],
                drag_channels=self._drag_channels(),
            )
        except PhysicsError as exc:
            raise om.AnalysisError(f"{type(exc).__name__}: {exc}") from exc
        b = sol.viscous_damping
        outputs["b_visc_11"], outputs["b_visc_15"], outputs["b_visc_55"] = b[0, 0], b[0, 2], b[2, 2]
        outputs["viscous_iterations"] = sol.iterations

    def compute_partials(self, inputs, partials):
        """db* = (I - dG/db)^-1 dG/dp at the converged damping b* = G(b*, p) (implicit functions).

        Exact for the fixed point; the iterate that ``compute`` returns is within ``viscous_rtol``.
        """
        st = self._state(inputs)
        omega = st.omega
        b_visc = viscous_matrix(*(self.get_val(name).item() for name in VISCOUS))
        z_inv = np.linalg.inv(impedance(omega, st.m, st.a, st.b + b_visc[None], st.c))
        raos = [np.einsum("nij,nj->ni", z_inv, ch.force) for ch in st.channels]
        picked = list(range(len(raos))) if self._drag_channels() is None else list(self._drag_channels())
        x_p, s_p = [raos[k] for k in picked], [st.channels[k].psd for k in picked]
        moments = velocity_moments(omega, x_p, s_p)
        z, r = inputs["hull_stations_z"].copy(), inputs["hull_radii"].copy()
        jac_v = borgman_moment_jacobian(self._strips(z, r), moments)

        def d_moments(fam: Family) -> np.ndarray:
            """Per-frequency dV (n, 3) of a family, picked channels only."""
            dx = response_tangent(z_inv, raos, fam.dz, fam.forces)
            ds = None if fam.psds is None else [fam.psds[k] for k in picked]
            return moment_density(omega, x_p, s_p, [dx[k] for k in picked], ds)

        w = omega[:, None, None]
        g_b = np.column_stack(
            [jac_v @ d_moments(Family("b", dz=1j * w * VISCOUS_BASIS[q])).sum(axis=0) for q in range(3)]
        )
        solve = np.linalg.inv(np.eye(3) - g_b)
        for fam in self._families(inputs, st):
            dens = d_moments(fam)
            dv = dens.sum(axis=0)[:, None] if fam.projection is None else fam.projection.column_sums(dens).T
            dg = solve @ (jac_v @ dv)
            for row, name in enumerate(VISCOUS):
                partials[name, fam.name] = dg[row]
        h = 1e-30  # the strips' geometry by complex step, the response held
        for key, base in (("hull_stations_z", z), ("hull_radii", r)):
            dg = np.zeros((3, base.size))
            for k in range(base.size):
                step = base.astype(complex)
                step[k] += 1j * h
                strips = self._strips(*((step, r) if key == "hull_stations_z" else (z, step)))
                dg[:, k] = borgman_entries(strips, moments).imag / h
            dg = solve @ dg
            for row, name in enumerate(VISCOUS):
                partials[name, key] = dg[row]


class FrequencyDomainDynamics(_Dynamics):
    """Response of the moored spar to waves and/or turbulent thrust (Eq. 3) with the Borgman damping.

    Channels: waves (JONSWAP x excitation X) and wind (fluctuating thrust amplitudes at the hub,
    with dT/dU as aerodynamic damping). Outputs RAOs per channel and the total PSDs.
    """

    def setup(self):
        o = self.options
        n = self._add_inputs()
        for name, units in zip(VISCOUS, _VISCOUS_UNITS, strict=True):
            self.add_input(name, 0.0, units=units, desc="converged Borgman damping entry")
        self.add_output("omega", np.zeros(n), units="rad/s", desc="response frequencies (FFT band)")
        if o["waves"]:
            self.add_output("wave_psd", np.zeros(n), units="m**2*s/rad", desc="JONSWAP wave elevation PSD")
        for dof in DOFS:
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
        nominal = families(o, _NOMINAL, o["grid"].omega, self._weights, np.zeros(n, complex))
        for fam in nominal + self._viscous_families(n):
            self._declare(fam)

    def _prefixes(self) -> list[tuple[int, str]]:
        o = self.options
        return ([(0, "rao")] if o["waves"] else []) + ([(int(o["waves"]), "rao_thrust")] if o["wind"] else [])

    def _local_outputs(self, fam: Family) -> list[str]:
        names = [
            f"{p}_{d}_{part}" for k, p in self._prefixes() if fam.moves_rao(k) for d in DOFS for part in ("re", "im")
        ]
        if fam.moves_psd(len(self._prefixes())):
            names += [f"psd_{d}" for d in DOFS] + ["psd_nacelle_acc"]
        return names

    def _declare(self, fam: Family) -> None:
        local = self._local_outputs(fam)
        if fam.projection is None:
            self.declare_partials(local, fam.name)
        elif local:
            self.declare_partials(local, fam.name, rows=fam.projection.rows, cols=fam.projection.cols)
        if fam.moves_psd(len(self._prefixes())):
            self.declare_partials([f"std_{d}" for d in DOFS] + ["std_nacelle_acc"], fam.name)
        if self.options["waves"] and fam.psds is not None and fam.psds[0] is not None:
            self.declare_partials("wave_psd", fam.name)

    def _viscous_families(self, n: int) -> list[Family]:
        w = self.options["grid"].omega[:, None, None]
        return [Family(name, dz=1j * w * VISCOUS_BASIS[q]) for q, name in enumerate(VISCOUS)]

    def _solve(self, inputs, st: _State):
        b_visc = viscous_matrix(*(inputs[name].item() for name in VISCOUS))
        zmat = impedance(st.omega, st.m, st.a, st.b + b_visc[None], st.c)
        return zmat, solve_motions(zmat, [ch.force for ch in st.channels])

    def compute(self, inputs, outputs):
        o = self.options
        st = self._state(inputs)
        omega = st.omega
        _, raos = self._solve(inputs, st)
        psd = sum(np.abs(r) ** 2 * ch.psd[:, None] for r, ch in zip(raos, st.channels, strict=True))
        outputs["omega"] = omega
        acc_psd = np.zeros(omega.size)
        for (_, name), rao, ch in zip(self._prefixes(), raos, st.channels, strict=True):
            for k, dof in enumerate(DOFS):
                outputs[f"{name}_{dof}_re"], outputs[f"{name}_{dof}_im"] = rao[:, k].real, rao[:, k].imag
            acc_psd += np.abs(omega**2 * (rao[:, 0] + o["hub_height"] * rao[:, 2])) ** 2 * ch.psd
        if o["waves"]:
            outputs["wave_psd"] = st.channels[0].psd
        for k, dof in enumerate(DOFS):
            outputs[f"psd_{dof}"] = psd[:, k]
            outputs[f"std_{dof}"] = spectral_std(omega, psd[:, k])
        outputs["psd_nacelle_acc"] = acc_psd
        outputs["std_nacelle_acc"] = spectral_std(omega, acc_psd)

    def compute_partials(self, inputs, partials):
        o = self.options
        st = self._state(inputs)
        omega, hub = st.omega, o["hub_height"]
        zmat, raos = self._solve(inputs, st)
        z_inv = np.linalg.inv(zmat)
        psds = [ch.psd for ch in st.channels]
        acc = [omega**2 * (r[:, 0] + hub * r[:, 2]) for r in raos]
        weights = _trapezoid_weights(omega)
        std = {name: self.get_val(name).item() for name in [f"std_{d}" for d in DOFS] + ["std_nacelle_acc"]}
        n_ch = len(raos)
        for fam in self._families(inputs, st) + self._viscous_families(omega.size):
            dx = response_tangent(z_inv, raos, fam.dz, fam.forces)
            ds = fam.psds or (None,) * n_ch
            local = {}
            for (k, name), d in zip(self._prefixes(), dx, strict=True):
                if fam.moves_rao(k):
                    for j, dof in enumerate(DOFS):
                        local[f"{name}_{dof}_re"], local[f"{name}_{dof}_im"] = d[:, j].real, d[:, j].imag
            if fam.moves_psd(n_ch):
                dpsd = np.zeros((omega.size, 3))
                dacc = np.zeros(omega.size)
                for x, d, s, dsk, y in zip(raos, dx, psds, ds, acc, strict=True):
                    dpsd += 2.0 * (x.conj() * d).real * s[:, None]
                    dacc += 2.0 * (y.conj() * omega**2 * (d[:, 0] + hub * d[:, 2])).real * s
                    if dsk is not None:
                        dpsd += np.abs(x) ** 2 * dsk[:, None]
                        dacc += np.abs(y) ** 2 * dsk
                for j, dof in enumerate(DOFS):
                    local[f"psd_{dof}"] = dpsd[:, j]
                local["psd_nacelle_acc"] = dacc
                for name, key in [(f"std_{d}", f"psd_{d}") for d in DOFS] + [("std_nacelle_acc", "psd_nacelle_acc")]:
                    scale = 0.0 if std[name] == 0.0 else 1.0 / (2.0 * std[name])
                    dens = (weights * local[key])[:, None]
                    total = dens.sum() if fam.projection is None else fam.projection.column_sums(dens)[:, 0]
                    partials[name, fam.name] = scale * total
            proj = fam.projection
            for name, value in local.items():
                partials[name, fam.name] = value if proj is None else value[proj.rows] * proj.vals
            if o["waves"] and fam.psds is not None and fam.psds[0] is not None:
                partials["wave_psd", fam.name] = fam.psds[0]


def _trapezoid_weights(x: np.ndarray) -> np.ndarray:
    """Weights w with sum(w f) = np.trapezoid(f, x)."""
    dx = np.diff(x)
    return np.concatenate([[dx[0]], dx[:-1] + dx[1:], [dx[-1]]]) / 2.0
