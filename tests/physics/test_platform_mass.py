"""A spar floating at its draft: hand calculations on a cylinder, Table 1 on OC3, named failures.

Assertions here without a measurement beside them are closed forms: their tolerance is
floating-point round-off (measured at most 2.2e-16).
"""

from pathlib import Path

import numpy as np
import pytest

from fowt_mdao.config import load_design
from fowt_mdao.physics.hydrostatics import MassItem, tower_mass_item
from fowt_mdao.physics.physics_errors import BallastError, UnstableDesignError
from fowt_mdao.physics.platform_mass import floating_spar
from fowt_mdao.physics.spar_geometry import SparProfile

RHO, G = 1025.0, 9.80665
NINE_RADII = Path(__file__).resolve().parents[2] / "inputs" / "oc3_9radii.yaml"


def _cylinder(draft=100.0, radius=5.0):
    return SparProfile(np.linspace(-draft, 0.0, 5), np.full(5, radius))


def test_a_cylinder_floats_at_the_hand_calculated_ballast():
    """Shell, ballast height, platform CG and system GM of a uniform cylinder by hand."""
    draft, r, t, free, rho_s, rho_b = 100.0, 5.0, 0.04, 10.0, 7850.0, 2500.0
    turbine = [MassItem(3.0e5, 50.0, 0.0), MassItem(3.5e5, 90.0, 0.0)]
    load = 1.5e6
    spar = floating_spar(_cylinder(draft, r), free, np.full(6, t), rho_s, rho_b, turbine, load, RHO, G)
    volume = np.pi * r**2 * draft
    target = RHO * volume - 6.5e5 - load / G
    shell = rho_s * np.pi * (r**2 - (r - t) ** 2) * (draft + free)
    ballast = target - shell
    height = ballast / (rho_b * np.pi * (r - t) ** 2)
    assert spar.shell.mass == pytest.approx(shell, rel=1e-14)
    assert spar.ballast.mass == pytest.approx(ballast, rel=1e-14)
    assert spar.platform.mass == pytest.approx(target, rel=1e-14)
    assert spar.ballast_height == pytest.approx(height, rel=1e-13)
    cg = (shell * (free - draft) / 2.0 + ballast * (height / 2.0 - draft)) / target
    assert spar.platform.cg_z == pytest.approx(cg, rel=1e-13)
    system_cg = (target * cg + 3.0e5 * 50.0 + 3.5e5 * 90.0) / (target + 6.5e5)
    gm = -draft / 2.0 + (np.pi * r**4 / 4.0) / volume - system_cg
    assert spar.metacentric_height == pytest.approx(gm, rel=1e-13)


def test_the_oc3_hull_reproduces_table1_mass_and_cg():
    """inputs/oc3_9radii.yaml's hull, 0.027 m of 8,500 kg/m^3 steel (RAFT's OC3 shell) and 1,800 kg/m^3 ballast."""
    d = load_design(NINE_RADII)
    hull, tower = d.platform.hull, d.turbine.tower
    t = tower_mass_item(
        *(np.array(v) for v in (tower.stations_z_m, tower.outer_diameter_m, tower.wall_thickness_m)),
        tower.material_density_kg_m3,
    )
    rna_mass = sum(p.mass_kg for p in d.turbine.rna.parts)
    rna = MassItem(rna_mass, sum(p.mass_kg * p.z_m for p in d.turbine.rna.parts) / rna_mass)
    profile = SparProfile(np.array(hull.stations_z_m), np.array(hull.radii_m))
    spar = floating_spar(profile, hull.freeboard_m, np.full(10, 0.027), 8500.0, 1800.0, [t, rna], 1.685e6, RHO, G)
    # Table 1: 7.47e6 kg at -89.92 m; measured -0.012 % and -0.87 %, the bound is 3 %
    assert spar.platform.mass == pytest.approx(7.47e6, rel=0.03)
    assert spar.platform.cg_z == pytest.approx(-89.92, rel=0.03)
    assert spar.platform.mass == pytest.approx(7.47e6, rel=2.4e-4)  # twice the measured
    assert spar.platform.cg_z == pytest.approx(-89.92, rel=1.8e-2)  # twice the measured


@pytest.mark.parametrize(
    ("wall", "ballast", "error", "match"),
    [
        (0.5, 2500.0, BallastError, "negative ballast"),
        (0.03, 300.0, BallastError, "above the waterline"),
    ],
)
def test_designs_that_cannot_float_are_named(wall, ballast, error, match):
    with pytest.raises(error, match=match):
        floating_spar(_cylinder(), 10.0, np.full(6, wall), 7850.0, ballast, [], 1.5e6, RHO, G)


def test_a_gm_below_the_margin_is_named():
    turbine = [MassItem(3.0e5, 50.0, 0.0), MassItem(3.5e5, 90.0, 0.0)]
    spar = floating_spar(_cylinder(), 10.0, np.full(6, 0.04), 7850.0, 2500.0, turbine, 1.5e6, RHO, G)
    with pytest.raises(UnstableDesignError, match="metacentric height"):
        floating_spar(
            _cylinder(), 10.0, np.full(6, 0.04), 7850.0, 2500.0, turbine, 1.5e6, RHO, G, spar.metacentric_height + 1
        )
