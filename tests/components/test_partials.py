"""Declared partials of the static-equilibrium cycle."""

import openmdao.api as om
from openmdao.utils.assert_utils import assert_check_partials

from fowt_mdao.components.equilibrium import StaticEquilibrium
from fowt_mdao.components.mooring_statics import MooringStatics
from fowt_mdao.options import mooring_options
from tests.components.test_dynamics_component import scaled


def test_static_equilibrium_partials():
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("eq", StaticEquilibrium(), promotes=["*"])
    prob.setup(force_alloc_complex=True)
    for name, val in dict(
        mean_heave=-0.3,
        mean_pitch=0.01,
        c33=3.3e5,
        c55_total=1.2e9,
        net_buoyancy=1.6e6,
        mooring_force_heave=-1.7e6,
        mooring_moment_pitch=-3e6,
    ).items():
        prob.set_val(name, val)
    prob.run_model()
    assert_check_partials(prob.check_partials(method="cs", out_stream=None), atol=1e-6, rtol=1e-10)


def test_mooring_statics_partials(design):
    """Forces against offsets are -K (analytic); stiffness, tensions and geometry by central differences."""
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("m", MooringStatics(**mooring_options(design)), promotes=["*"])
    prob.setup()
    for name, val in dict(
        chain_diameter=0.07,
        fairlead_radius=5.2,
        fairlead_z=-70.0,
        anchor_radius=845.2,
        line_length=902.2,
        mean_surge=5.0,
        mean_heave=-0.3,
        mean_pitch=0.02,
    ).items():
        prob.set_val(name, val)
    prob.run_model()
    # MoorPy solves each catenary to ~1e-4 m, so the finite-difference step must be well above that.
    data = prob.check_partials(method="fd", form="central", step=1e-2, out_stream=None)
    assert len(data["m"]) == 14 * 8  # every output against every input
    # per block relative to its largest entry (entries of 1e-2..1e9 in mixed units): the analytic
    # -K and the component's own central differences against check_partials' 1 cm (and 0.01 rad)
    # differences, measured at most 4.0e-4 (the wider pitch step's truncation), held at 8e-4
    assert_check_partials(scaled(data), atol=8e-4, rtol=0.0)
