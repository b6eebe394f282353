"""SparMass: the physics' values through the component, complex-step partials against central differences.

Assertions here without a measurement beside them are identities: their tolerance is
floating-point round-off (measured 0).
"""

from pathlib import Path

import numpy as np
import openmdao.api as om
import pytest
from openmdao.utils.assert_utils import assert_check_partials, assert_near_equal

from fowt_mdao.components.spar_mass import SparMass
from fowt_mdao.config import load_design
from fowt_mdao.physics.hydrostatics import MassItem, tower_mass_item
from fowt_mdao.physics.platform_mass import floating_spar
from fowt_mdao.physics.spar_geometry import SparProfile
from tests.components.test_dynamics_component import scaled

RHO, G = 1025.0, 9.80665
DESIGN = load_design(Path(__file__).resolve().parents[2] / "inputs" / "oc3_9radii.yaml")


def problem(gm_margin: float = 0.0) -> om.Problem:
    hull, tower, rna = DESIGN.platform.hull, DESIGN.turbine.tower, DESIGN.turbine.rna
    comp = SparMass(
        n_hull=len(hull.radii_m),
        n_tower=len(tower.stations_z_m),
        freeboard=hull.freeboard_m,
        shell_density=8500.0,
        gm_margin=gm_margin,
        rho=RHO,
        g=G,
    )
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("mass", comp, promotes=["*"])
    prob.setup()
    prob.set_val("hull_stations_z", hull.stations_z_m)
    prob.set_val("hull_radii", hull.radii_m)
    prob.set_val("shell_wall_thickness", np.linspace(0.035, 0.025, len(hull.radii_m) + 1))
    prob.set_val("still_water_mooring_force_heave", -1.685e6)
    prob.set_val("tower_stations_z", tower.stations_z_m)
    prob.set_val("tower_outer_diameter", tower.outer_diameter_m)
    prob.set_val("tower_wall_thickness", tower.wall_thickness_m)
    prob.set_val("tower_density", tower.material_density_kg_m3)
    mass = sum(p.mass_kg for p in rna.parts)
    prob.set_val("rna_mass", mass)
    prob.set_val("rna_cg_z", sum(p.mass_kg * p.z_m for p in rna.parts) / mass)
    return prob


def test_values_are_the_physics_functions():
    prob = problem()
    prob.run_model()
    get = lambda name: prob.get_val(name).copy()  # noqa: E731
    tower = tower_mass_item(get("tower_stations_z"), get("tower_outer_diameter"), get("tower_wall_thickness"), 8500.0)
    rna = MassItem(get("rna_mass")[0], get("rna_cg_z")[0])
    spar = floating_spar(
        SparProfile(get("hull_stations_z"), get("hull_radii")),
        DESIGN.platform.hull.freeboard_m,
        get("shell_wall_thickness"),
        8500.0,
        1800.0,
        [tower, rna],
        1.685e6,
        RHO,
        G,
    )
    assert_near_equal(get("platform_mass"), spar.platform.mass, 1e-15)
    assert_near_equal(get("platform_cg_z"), spar.platform.cg_z, 1e-15)
    assert_near_equal(get("platform_pitch_inertia"), spar.platform.pitch_inertia_cg, 1e-15)
    assert_near_equal(get("ballast_mass") + get("shell_mass"), spar.platform.mass, 1e-15)
    assert_near_equal(get("system_metacentric_height"), spar.metacentric_height, 1e-15)


def test_complex_step_partials_match_central_differences():
    prob = problem()
    prob.run_model()
    data = prob.check_partials(method="fd", form="central", step=1e-5, step_calc="rel_avg", out_stream=None)
    declared = {key: value for key, value in data["mass"].items() if np.any(value.get("J_fwd", 0.0))}
    # each block relative to its largest entry: central differences' truncation and round-off,
    # measured at most 3.0e-8, held at 6e-8
    assert_check_partials(scaled({"mass": declared}), atol=6e-8, rtol=0.0)
    # the pairs left undeclared are zero: their differences are round-off, measured at most
    # 1.4e-11 of the output per relative change of the input, held at 3e-11
    for (of, wrt), value in data["mass"].items():
        if (of, wrt) not in declared:
            relative = np.abs(value["J_fd"]) * np.abs(prob.get_val(f"mass.{wrt}")) / np.abs(prob.get_val(f"mass.{of}"))
            assert relative.max() <= 3e-11, (of, wrt)


def test_a_design_that_cannot_float_is_a_named_analysis_error():
    prob = problem()
    prob.set_val("ballast_density", 300.0)
    with pytest.raises(om.AnalysisError, match="BallastError: ballast above the waterline"):
        prob.run_model()
    margin = problem(gm_margin=50.0)
    with pytest.raises(om.AnalysisError, match="UnstableDesignError: the system's metacentric height"):
        margin.run_model()
