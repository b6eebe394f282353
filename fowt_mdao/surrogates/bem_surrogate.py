"""The BEM surrogate predictor: load a trained model file and predict A(omega), B(omega), X(omega).

Prediction is plain numpy (no PyTorch). Inputs outside the training domain raise
:class:`SurrogateDomainError`; a caller may then fall back to Capytaine.

The network predicts A and X; the radiation damping B follows from the predicted X by the Haskind
relation (:mod:`fowt_mdao.physics.haskind`), so it is non-negative and positive semi-definite by
construction. On Capytaine's own solutions the relation reproduces Capytaine's B within 1.3 %
NRMSE (the mesh's own consistency, ``tests/physics/test_haskind.py``); on four unseen spars it
brings the worst B33 NRMSE from 9.2 % (the network's own damping outputs, which went down to
-33 % of the peak) to 3.6 %. The network's damping columns are trained but not used.
"""

from dataclasses import dataclass
from functools import cached_property, lru_cache
from pathlib import Path

import numpy as np

from fowt_mdao.physics.haskind import haskind_damping, haskind_damping_tangent, haskind_factor
from fowt_mdao.physics.hydro_coefficients import RADIATION_PAIRS, HydroCoefficients
from fowt_mdao.physics.hydrostatics import hydrostatics
from fowt_mdao.physics.spar_geometry import COMPLEX_STEP, complex_step_profiles, make_profile
from fowt_mdao.surrogates.domain_errors import SurrogateDomainError
from fowt_mdao.surrogates.excitation_baseline import baseline_columns, baseline_jacobian
from fowt_mdao.surrogates.frequency_scaling import FrequencyScaling
from fowt_mdao.surrogates.mlp import Ensemble, Mlp, Scaler, load_network, save_network

__all__ = ["BemPredictor", "SurrogateDomainError"]


@lru_cache(maxsize=8)
def _haskind_factor_of(omega_bytes: bytes, depth: float, rho: float, g: float) -> np.ndarray:
    """:func:`haskind_factor` of a frequency vector (a dispersion root per frequency), kept per grid."""
    factor = haskind_factor(np.frombuffer(omega_bytes, float), depth, rho, g)
    factor.setflags(write=False)
    return factor


@dataclass(frozen=True)
class BemPredictor:
    """The BEM surrogate's predictor: a trained network, its scalers and metadata (domain, mass rule, dataset, metrics).

    Loaded from a model file and queried with :meth:`predict`; the OpenMDAO component around it is
    :class:`fowt_mdao.components.hydro_surrogate.BEMSurrogate`.
    """

    model: Mlp | Ensemble
    x_scaler: Scaler
    y_scaler: Scaler
    metadata: dict

    @classmethod
    def load(cls, path: str | Path) -> "BemPredictor":
        """Read a model file written by :meth:`save`."""
        return cls(*load_network(path))

    def save(self, path: str | Path) -> None:
        """Write weights, scalers and metadata to one .npz file."""
        save_network(path, self.model, self.x_scaler, self.y_scaler, self.metadata)

    def check_domain(self, draft: float, radii: np.ndarray, omega: np.ndarray) -> None:
        """Raise :class:`SurrogateDomainError` outside the training domain (no extrapolation)."""
        d = self.metadata["domain"]
        problems = []
        if radii.size != d["n_radii"]:
            problems.append(f"{radii.size} radii (the surrogate needs {d['n_radii']} equally spaced along the draft)")
        if not d["draft_m"][0] <= draft <= d["draft_m"][1]:
            problems.append(f"draft {draft:g} m outside [{d['draft_m'][0]:g}, {d['draft_m'][1]:g}]")
        if radii.size and not (d["radius_m"][0] <= radii.min() and radii.max() <= d["radius_m"][1]):
            problems.append(
                f"radii {radii.min():g}-{radii.max():g} m outside [{d['radius_m'][0]:g}, {d['radius_m'][1]:g}]"
            )
        if not (d["omega_rad_s"][0] - 1e-9 <= omega.min() and omega.max() <= d["omega_rad_s"][1] + 1e-9):
            problems.append(
                f"frequencies {omega.min():g}-{omega.max():g} rad/s outside "
                f"[{d['omega_rad_s'][0]:g}, {d['omega_rad_s'][1]:g}]"
            )
        if problems:
            raise SurrogateDomainError("BEM surrogate: " + "; ".join(problems))

    def features(self, draft: float, radii: np.ndarray, omega: np.ndarray) -> np.ndarray:
        """The 13 inputs per frequency: draft, radii, dependent mass and CB (dataset's rule), omega."""
        rule, env = self.metadata["mass_rule"], self.metadata["environment"]
        hs = hydrostatics(make_profile(radii, draft), env["rho"], env["g"])
        mass = env["rho"] * hs.volume - rule["turbine_mass_kg"] - rule["mooring_vertical_load_N"] / env["g"]
        n = omega.size
        return np.column_stack(
            [np.full(n, draft), np.tile(radii, (n, 1)), np.full(n, mass), np.full(n, hs.cb_z), omega]
        )

    def _haskind_factor(self, omega: np.ndarray) -> np.ndarray:
        env = self.metadata["environment"]
        key = np.ascontiguousarray(omega, float).tobytes()
        return _haskind_factor_of(key, env["water_depth_m"], env["rho"], env["g"])

    @cached_property
    def target_scaling(self) -> FrequencyScaling | None:
        """The targets' scaling per frequency (:mod:`~fowt_mdao.surrogates.frequency_scaling`), if trained with it."""
        d = self.metadata.get("target_scaling")
        return None if d is None else FrequencyScaling.from_dict(d)

    @property
    def has_baseline(self) -> bool:
        """Whether the network learnt the excitation less its Froude-Krylov part (:mod:`.excitation_baseline`)."""
        return self.metadata.get("excitation_baseline", "none") != "none"

    def network_outputs(self, features: np.ndarray) -> np.ndarray:
        """The network's 14 columns (dataset order) for feature rows, unscaled, plus any excitation baseline.

        Its damping columns are included.
        """
        y = self.y_scaler.inverse(self.model(self.x_scaler.transform(features)))
        if self.target_scaling is not None:
            y = self.target_scaling.inverse(y, features[:, -1])
        if self.has_baseline:
            y += baseline_columns(features, self.metadata["domain"]["n_radii"], self.metadata["environment"])
        return y

    def outputs(self, features: np.ndarray) -> np.ndarray:
        """The 14 target columns (dataset order) for feature rows: the network's A and X, Haskind's B."""
        y = self.network_outputs(features)
        b = haskind_damping(self._haskind_factor(features[:, -1]), y[:, 8::2] + 1j * y[:, 9::2])
        for k, (i, j) in enumerate(RADIATION_PAIRS):
            y[:, 4 + k] = b[:, i, j]
        return y

    def output_jacobian(self, draft: float, radii: np.ndarray, omega: np.ndarray) -> np.ndarray:
        """d(outputs) / d(draft, radii), (n_omega + 1, 14, 1 + n_radii), rows and columns as :meth:`predict`'s.

        Columns: A per pair, B per pair (Haskind's, from X), X re and im per DOF. Analytic through the
        network (:meth:`Mlp.jacobian`) and the Haskind relation; the dependent mass and centre of
        buoyancy of the features by complex step through the hydrostatics.
        """
        radii, omega = np.asarray(radii, float), np.asarray(omega, float)
        top = np.array([self.metadata["domain"]["omega_rad_s"][1]])
        omegas = np.concatenate([omega, top])
        x = self.features(draft, radii, omegas)
        net = self.model.jacobian(self.x_scaler.transform(x))  # scaled outputs / scaled inputs
        net = self.y_scaler.std[None, :, None] * net / self.x_scaler.std[None, None, :]
        if self.target_scaling is not None:
            net = self.target_scaling.at(omegas)[1][:, :, None] * net
        env, n_r = self.metadata["environment"], radii.size
        dx = np.zeros((x.shape[1], 1 + n_r))  # features / (draft, radii), the same on every row
        dx[0, 0] = 1.0
        dx[1 : 1 + n_r, 1:] = np.eye(n_r)
        for col, profile in enumerate(complex_step_profiles(draft, radii)):
            hs = hydrostatics(profile, env["rho"], env["g"])
            dx[1 + n_r, col] = env["rho"] * hs.volume.imag / COMPLEX_STEP
            dx[2 + n_r, col] = hs.cb_z.imag / COMPLEX_STEP
        jac = net @ dx
        if self.has_baseline:
            jac += baseline_jacobian(draft, radii, omegas, env)
        y = self.outputs(x)
        exc = y[:, 8::2] + 1j * y[:, 9::2]
        d_exc = jac[:, 8::2] + 1j * jac[:, 9::2]
        db = haskind_damping_tangent(self._haskind_factor(omegas), exc, d_exc)
        for k, (i, j) in enumerate(RADIATION_PAIRS):
            jac[:, 4 + k] = db[:, i, j]
        return jac

    def predict(self, draft: float, radii: np.ndarray, omega: np.ndarray) -> HydroCoefficients:
        """A, B, X on ``omega`` (same conventions as Capytaine's adapter); A_inf is A at the domain's top frequency."""
        radii, omega = np.asarray(radii, float), np.asarray(omega, float)
        self.check_domain(draft, radii, omega)
        top = np.array([self.metadata["domain"]["omega_rad_s"][1]])
        y = self.outputs(self.features(draft, radii, np.concatenate([omega, top])))
        a, b = np.zeros((omega.size + 1, 3, 3)), np.zeros((omega.size + 1, 3, 3))
        for k, (i, j) in enumerate(RADIATION_PAIRS):
            a[:, i, j] = a[:, j, i] = y[:, k]
            b[:, i, j] = b[:, j, i] = y[:, 4 + k]
        exc = y[:, 8::2] + 1j * y[:, 9::2]
        return HydroCoefficients(
            omega=omega, added_mass=a[:-1], damping=b[:-1], excitation=exc[:-1], added_mass_inf=a[-1]
        )
