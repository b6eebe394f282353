"""Member mass properties against the closed forms of a cylinder shell and a solid ballast cylinder."""

import numpy as np
import pytest

from fowt_mdao.physics.spar_mass import VerticalMember, member_mass, total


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
    # thin slices: the midpoint rule is exact for the mass and CG, within (dz/L)^2 for the inertia
    assert shell.pitch_inertia_cg == pytest.approx(m_shell * ((r_o**2 + r_i**2) / 4 + length**2 / 12), rel=1e-6)
    m_ballast = 2500.0 * np.pi * r_i**2 * 30.0
    assert ballast.mass == pytest.approx(m_ballast, rel=1e-12)
    assert ballast.cg_z == pytest.approx(-85.0, abs=1e-9)
    assert ballast.pitch_inertia_cg == pytest.approx(m_ballast * (r_i**2 / 4 + 30.0**2 / 12), rel=1e-6)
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
