"""Steady blade-element momentum rotor with CCBlade (``wisdem.ccblade``): thrust, power, hub moment."""

from dataclasses import dataclass
from functools import cache

import numpy as np

from fowt_mdao.adapters import require
from fowt_mdao.config.rotor_schema import Rotor


@dataclass(frozen=True)
class RotorLoads:
    """Integrated steady rotor loads (shaft axes): thrust [N], power [W], torque [N m], hub My [N m]."""

    thrust: float
    power: float
    torque: float
    hub_moment: float


class CCBladeRotor:
    """A CCBlade model of a rotor file with Prandtl tip/hub loss and wake rotation.

    Each section takes the polar of the airfoil zone it lies in (zones start at the listed
    fraction of the blade length from hub to tip), as AeroDyn assigns one airfoil per node.
    ``inclination_deg`` adds to the shaft tilt: the mean platform pitch inclines the rotor.
    """

    def __init__(self, rotor: Rotor, hub_height: float):
        self.rotor, self.hub_height = rotor, hub_height
        ccblade = require("wisdem.ccblade.ccblade", "core")
        geo = np.array(rotor.blade.stations_r_chord_twist, float)
        self._r, self._chord, self._twist = geo[:, 0], geo[:, 1], geo[:, 2]
        polars = {name: np.array(af.polar, float) for name, af in rotor.airfoils.items()}
        airfoils = {
            name: ccblade.CCAirfoil(p[:, 0], [1e6], p[:, 1:2], p[:, 2:3], p[:, 3:4]) for name, p in polars.items()
        }
        frac = (self._r - rotor.hub_radius_m) / (rotor.tip_radius_m - rotor.hub_radius_m)
        starts = np.array([z[0] for z in rotor.blade.airfoil_zones])
        names = [z[1] for z in rotor.blade.airfoil_zones]
        self._af = [airfoils[names[int(np.searchsorted(starts, f, side="right")) - 1]] for f in frac]
        self._ccblade = ccblade.CCBlade

    @cache  # noqa: B019 - a handful of inclinations per design; the model lives as long as the rotor
    def _model(self, inclination_deg: float, shear_exponent: float):
        r = self.rotor
        return self._ccblade(
            self._r,
            self._chord,
            self._twist,
            self._af,
            r.hub_radius_m,
            r.tip_radius_m,
            r.n_blades,
            r.air_density_kg_m3,
            r.air_viscosity_kg_m_s,
            r.precone_deg,
            r.shaft_tilt_deg + inclination_deg,
            0.0,
            shear_exponent,
            self.hub_height,
            4,
            tiploss=True,
            hubloss=True,
            wakerotation=True,
            usecd=True,
        )

    def loads(
        self, wind_speed, rotor_speed_rpm, pitch_deg, inclination_deg: float = 0.0, shear_exponent: float | None = None
    ) -> RotorLoads:
        """Steady loads for scalar or array inputs (arrays broadcast elementwise)."""
        shear = self.rotor.shear_exponent if shear_exponent is None else shear_exponent
        u, w, p = np.broadcast_arrays(
            *(np.atleast_1d(np.asarray(v, float)) for v in (wind_speed, rotor_speed_rpm, pitch_deg))
        )
        out, _ = self._model(float(inclination_deg), float(shear)).evaluate(u, w, p)
        squeeze = np.ndim(wind_speed) == 0 and np.ndim(rotor_speed_rpm) == 0 and np.ndim(pitch_deg) == 0
        pick = (lambda a: float(a[0])) if squeeze else np.asarray
        return RotorLoads(
            thrust=pick(out["T"]), power=pick(out["P"]), torque=pick(out["Q"]), hub_moment=pick(out["My"])
        )

    def power_coefficient(
        self, tsr: float, pitch_deg: float, wind_speed: float = 8.0, shear_exponent: float | None = None
    ) -> float:
        """C_P at a tip-speed ratio and pitch."""
        rpm = tsr * wind_speed / self.rotor.tip_radius_m * 60.0 / (2.0 * np.pi)
        loads = self.loads(wind_speed, rpm, pitch_deg, shear_exponent=shear_exponent)
        area = np.pi * self.rotor.tip_radius_m**2
        return loads.power / (0.5 * self.rotor.air_density_kg_m3 * area * wind_speed**3)
