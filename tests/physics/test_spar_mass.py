"""Member mass properties against the closed forms of a cylinder shell and a solid ballast cylinder."""

import numpy as np
import pytest

from fowt_mdao.physics.physics_errors import BallastError
from fowt_mdao.physics.spar_mass import VerticalMember, float_with_ballast, member_mass, total


def _cylinder(fill: float = 0.0) -> VerticalMember:
    return VerticalMember(
        z=np.array([-100.0, -40.0, 10.0]),
        outer_diameter=np.full(3, 10.0),
        wall_thickness=np.full(3, 0.05),
        shell_density=7850.0,
        fill_length=np.array([fill, 0.0]),
        fill_density=np.array([2500.0, 0.0]),
    )


def test_cylinder_shell_and_ballast_match_the_closed_forms():
    r_o, r_i, length = 5.0, 4.95, 110.0
    parts = member_mass(_cylinder(fill=30.0))
    shell, ballast = parts["shell"], parts["ballast"]
    m_shell = 7850.0 * np.pi * (r_o**2 - r_i**2) * length
    assert shell.mass == pytest.approx(m_shell, rel=1e-12)
    assert shell.cg_z == pytest.approx(-45.0, abs=1e-9)
    # Gauss-Legendre on polynomial integrands: exact up to round-off (measured at most 2.7e-14)
    assert shell.pitch_inertia_cg == pytest.approx(m_shell * ((r_o**2 + r_i**2) / 4 + length**2 / 12), rel=1e-13)
    m_ballast = 2500.0 * np.pi * r_i**2 * 30.0
    assert ballast.mass == pytest.approx(m_ballast, rel=1e-12)
    assert ballast.cg_z == pytest.approx(-85.0, abs=1e-9)
    assert ballast.pitch_inertia_cg == pytest.approx(m_ballast * (r_i**2 / 4 + 30.0**2 / 12), rel=1e-13)
    both = total(parts)
    assert both.mass == pytest.approx(m_shell + m_ballast, rel=1e-12)
    assert both.cg_z == pytest.approx((m_shell * -45.0 + m_ballast * -85.0) / (m_shell + m_ballast), abs=1e-9)


def test_inconsistent_members_are_refused():
    with pytest.raises(ValueError, match="longer than the segment"):
        member_mass(_cylinder(fill=61.0))
    bad = VerticalMember(
        np.array([0.0, 1.0]), np.array([1.0, 1.0]), np.array([0.6, 0.6]), 7850.0, np.zeros(1), np.zeros(1)
    )
    with pytest.raises(ValueError, match="wall thickness"):
        member_mass(bad)


def _oc3(wall: float = 0.027) -> VerticalMember:
    """OC3's spar as RAFT describes it: 9.4 m to -12 m, taper to 6.5 m at -4 m, up to 10 m; keel plate."""
    return VerticalMember(
        z=np.array([-120.0, -12.0, -4.0, 10.0]),
        outer_diameter=np.array([9.4, 9.4, 6.5, 6.5]),
        wall_thickness=np.full(4, wall),
        shell_density=8500.0,
        fill_length=np.zeros(3),
        fill_density=np.zeros(3),
        caps=((-120.0, 0.2, 0.0),),
    )


def test_ballast_floats_the_oc3_spar_at_table1_mass_and_cg():
    """0.027 m steel at 8,500 kg/m^3 (RAFT's OC3) and 1,800 kg/m^3 ballast, floating at its 120 m draft."""
    from fowt_mdao.physics.hydrostatics import hydrostatics
    from fowt_mdao.physics.spar_geometry import make_profile

    hs = hydrostatics(
        make_profile(np.array([4.7, 4.7, 3.25, 3.25]), 120.0, np.array([-120.0, -12.0, -4.0, 0.0])), 1025.0, 9.80665
    )
    target = 1025.0 * hs.volume - 599646.0 - 1.685e6 / 9.80665  # datasets/bem_dataset.yaml's rule and reference
    member, parts = float_with_ballast(_oc3(), 1800.0, target)
    spar = total(parts)
    assert spar.mass == pytest.approx(target, rel=1e-14)  # the fill's Newton-polished root: measured 2.2e-16
    assert member.fill_length[0] == pytest.approx(52.65, abs=0.01)  # RAFT's OC3 file: 52.9 m
    assert spar.mass == pytest.approx(7.47e6, rel=3.2e-3)  # Table 1; measured -0.16 %
    assert spar.cg_z == pytest.approx(-89.92, rel=2e-3)  # Table 1; measured +0.10 %


def test_complex_steps_through_the_ballast_fill_match_the_closed_form_and_differences():
    """d fill height / d platform mass = 1 / (rho_b A_inner); the wall's effect against central differences."""
    target, h = 7.46e6, 1e-30
    member, _ = float_with_ballast(_oc3(), 1800.0, target + 1j * h)
    # one segment filled: the closed form, exact to round-off (measured 0)
    assert member.fill_length[0].imag / h == pytest.approx(1.0 / (1800.0 * np.pi * (4.7 - 0.027) ** 2), rel=1e-14)

    def filled(wall):
        m, parts = float_with_ballast(_oc3(wall), 1800.0, target)
        spar = total(parts)
        return np.array([m.fill_length[0], spar.cg_z, spar.pitch_inertia_cg])

    stepped = filled(0.027 + 1j * h).imag / h
    step = 1e-6
    central = (filled(0.027 + step) - filled(0.027 - step)).real / (2 * step)
    # central differences' truncation and round-off: measured at most 2.1e-10, held at 5e-10
    assert np.abs(stepped - central).max() <= 5e-10 * np.abs(stepped).max()
    assert np.all(np.abs(stepped - central) <= 5e-10 * np.abs(stepped))


def test_spars_that_cannot_float_at_their_draft_are_named():
    with pytest.raises(BallastError, match="negative ballast"):
        float_with_ballast(_oc3(wall=0.5), 1800.0, 7.46e6)
    with pytest.raises(BallastError, match="above the waterline"):
        float_with_ballast(_oc3(), 150.0, 7.46e6)
