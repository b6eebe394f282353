"""CapytaineBEM: potential-flow coefficients of the spar on the BEM frequency grid (cached)."""

import importlib.metadata

import numpy as np

from fowt_mdao import om
from fowt_mdao.adapters.bem_cache import cache_key, cached
from fowt_mdao.adapters.capytaine_bem import mesh_spec, panel_size_for, solve_bem
from fowt_mdao.components._dof import DOFS
from fowt_mdao.physics.hydro_coefficients import RADIATION_PAIRS, HydroCoefficients
from fowt_mdao.physics.spar_geometry import SparProfile

#: mesh options of the uniform mesh, left out of its cache keys (which predate them)
UNIFORM_MESH = {"waterline_refinement": 0, "lid": False, "min_panels_per_wavelength": 4}
_A_UNITS = {(0, 0): "kg", (0, 2): "kg*m", (1, 1): "kg", (2, 2): "kg*m**2"}
_B_UNITS = {(0, 0): "N*s/m", (0, 2): "N*s/rad", (1, 1): "N*s/m", (2, 2): "N*m*s/rad"}
_X_UNITS = ("N/m", "N/m", "N*m/m")


def bem_variables(n: int) -> list[tuple[str, int, str, str]]:
    """The contract of every hydrodynamic-coefficient provider: (name, size, units, description)."""
    spec = [("bem_omega", n, "rad/s", "BEM frequencies")]
    for (i, j), u in _A_UNITS.items():
        tag, pair = f"{2 * i + 1}{2 * j + 1}", f"{DOFS[i]}-{DOFS[j]}"
        spec += [
            (f"A{tag}", n, u, f"added mass {pair}"),
            (f"A{tag}_inf", 1, u, f"infinite-frequency added mass {pair}"),
            (f"B{tag}", n, _B_UNITS[(i, j)], f"radiation damping {pair}"),
        ]
    for i, u in enumerate(_X_UNITS):
        for part in ("re", "im"):
            spec.append(
                (
                    f"X{2 * i + 1}_{part}",
                    n,
                    u,
                    f"wave excitation {DOFS[i]} per unit amplitude, {part} part (exp(+i w t), heading 0)",
                )
            )
    return spec


def add_bem_outputs(comp: om.ExplicitComponent, n: int) -> None:
    """Declare the BEM contract as outputs."""
    for name, size, units, desc in bem_variables(n):
        comp.add_output(name, np.zeros(size), units=units, desc=desc)


def add_bem_inputs(comp: om.ExplicitComponent, n: int, with_grid: bool = True) -> None:
    """Declare the BEM contract as inputs (without ``bem_omega`` for a component that has the grid as an option)."""
    for name, size, units, desc in bem_variables(n):
        if with_grid or name != "bem_omega":
            comp.add_input(name, np.zeros(size), units=units, desc=desc)


def write_bem_outputs(outputs, coeffs: HydroCoefficients) -> None:
    """Copy :class:`HydroCoefficients` into the contract outputs."""
    outputs["bem_omega"] = coeffs.omega
    for i, j in RADIATION_PAIRS:
        tag = f"{2 * i + 1}{2 * j + 1}"
        outputs[f"A{tag}"] = coeffs.added_mass[:, i, j]
        outputs[f"A{tag}_inf"] = coeffs.added_mass_inf[i, j]
        outputs[f"B{tag}"] = coeffs.damping[:, i, j]
    for i in range(3):
        outputs[f"X{2 * i + 1}_re"] = coeffs.excitation[:, i].real
        outputs[f"X{2 * i + 1}_im"] = coeffs.excitation[:, i].imag


def read_bem_inputs(inputs, omega: np.ndarray | None = None) -> HydroCoefficients:
    """Inverse of the contract: rebuild :class:`HydroCoefficients` from the BEM variables (grid: ``omega`` if given)."""
    omega = inputs["bem_omega"] if omega is None else omega
    n = omega.size
    a, b = np.zeros((n, 3, 3)), np.zeros((n, 3, 3))
    a_inf = np.zeros((3, 3))
    for i, j in RADIATION_PAIRS:
        tag = f"{2 * i + 1}{2 * j + 1}"
        a_inf[i, j] = a_inf[j, i] = inputs[f"A{tag}_inf"].item()
        a[:, i, j] = a[:, j, i] = inputs[f"A{tag}"]
        b[:, i, j] = b[:, j, i] = inputs[f"B{tag}"]
    x = np.stack([inputs[f"X{2 * i + 1}_re"] + 1j * inputs[f"X{2 * i + 1}_im"] for i in range(3)], axis=-1)
    return HydroCoefficients(omega=np.array(omega, float), added_mass=a, damping=b, excitation=x, added_mass_inf=a_inf)


class CapytaineBEM(om.ExplicitComponent):
    """Radiation and diffraction with Capytaine on an axisymmetric mesh; cached on disk."""

    def initialize(self):
        self.options.declare("n_hull", types=int, desc="number of hull stations")
        self.options.declare("omega", types=np.ndarray, desc="BEM frequencies [rad/s]")
        self.options.declare("water_depth", types=float, desc="water depth [m]")
        self.options.declare("rho", types=float, desc="water density [kg/m^3]")
        self.options.declare("g", types=float, desc="gravity [m/s^2]")
        self.options.declare("max_panel_size", types=float, default=2.5, desc="largest panel edge [m]")
        self.options.declare("n_azimuth", types=int, default=64, desc="minimum number of azimuthal sectors")
        self.options.declare(
            "waterline_refinement", types=int, default=0, desc="halvings of the top panel towards the waterline"
        )
        self.options.declare("lid", types=bool, default=False, desc="interior lid against irregular frequencies")
        self.options.declare(
            "min_panels_per_wavelength", types=int, default=4, desc="finer meshes for the frequencies that need them"
        )
        self.options.declare("cache_dir", default=None, allow_none=True, desc="BEM cache folder")

        self.options.declare("label", types=str, default="design", desc="label passed to on_done")
        self.options.declare("on_done", default=None, allow_none=True, desc="callback(label) after compute (progress)")

    def setup(self):
        nh = self.options["n_hull"]
        self.add_input(
            "hull_stations_z", np.linspace(-1, 0, nh), units="m", desc="hull station heights, keel to waterline"
        )
        self.add_input("hull_radii", np.ones(nh), units="m", desc="hull outer radius at the stations")
        add_bem_outputs(self, self.options["omega"].size)
        self.n_panels = 0
        self.declare_bem_partials()

    def declare_bem_partials(self) -> None:
        """Forward differences of Capytaine, declared here: one solve (cached) per station and radius.

        Only a hull-design optimisation asks for them; a 1 mm step changes the mesh's panel count
        only where a hull segment's length is a whole number of panels.
        """
        outputs = [name for name, *_ in bem_variables(self.options["omega"].size) if name != "bem_omega"]
        self.declare_partials(outputs, ["hull_stations_z", "hull_radii"], method="fd", step=1e-3, step_calc="abs")

    def compute(self, inputs, outputs):
        opt = self.options
        profile = SparProfile(z=inputs["hull_stations_z"].copy(), r=inputs["hull_radii"].copy())
        omega = opt["omega"]
        panel = panel_size_for(float(omega.max()), opt["water_depth"], opt["g"], opt["max_panel_size"])
        mesh = {k: opt[k] for k in UNIFORM_MESH}
        self.n_panels = mesh_spec(profile, panel, opt["n_azimuth"], opt["waterline_refinement"], opt["lid"]).n_panels
        key = cache_key(
            solver="capytaine",
            capytaine=importlib.metadata.version("capytaine"),
            z=profile.z,
            r=profile.r,
            omega=omega,
            depth=opt["water_depth"],
            rho=opt["rho"],
            g=opt["g"],
            panel=panel,
            n_azimuth=opt["n_azimuth"],
            **{k: v for k, v in mesh.items() if v != UNIFORM_MESH[k]},  # the uniform mesh keeps its earlier keys
        )
        coeffs, _ = cached(
            key,
            lambda: solve_bem(
                profile, omega, opt["water_depth"], opt["rho"], opt["g"], panel, opt["n_azimuth"], *mesh.values()
            ),
            opt["cache_dir"],
        )
        write_bem_outputs(outputs, coeffs)
        if self.options["on_done"] is not None:
            self.options["on_done"](self.options["label"])
