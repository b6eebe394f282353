"""BEMSurrogate: analytic partials through the shipped network against central differences."""

import numpy as np
import openmdao.api as om

from fowt_mdao.components.hydro_surrogate import BEMSurrogate
from fowt_mdao.config import load_design
from fowt_mdao.options import bem_options, design_values
from tests.conftest import ROOT


def test_partials_on_the_nine_radius_hull():
    design = load_design(ROOT / "inputs" / "oc3_9radii.yaml")
    opts = bem_options(design, "surrogate")
    opts["omega"] = opts["omega"][::8]  # 15 of the frequencies: the same network, smaller blocks
    opts["fallback"] = "none"  # a single moved station leaves the domain: no Capytaine behind it
    prob = om.Problem(reports=False)
    prob.model.add_subsystem("bem", BEMSurrogate(**opts), promotes=["*"])
    prob.setup()
    for name in ("hull_stations_z", "hull_radii"):
        value, units = design_values(design)[name]
        prob.set_val(name, value, units=units)
    prob.run_model()
    # check_partials would also move single stations, which the network refuses (they must stay
    # equally spaced): the radii by central differences here, the stations along the draft below
    outputs = ["A11", "A15_inf", "B33", "B55", "X1_re", "X5_im"]
    jac = prob.compute_totals(of=outputs, wrt=["hull_radii"])
    r0 = np.asarray(design_values(design)["hull_radii"][0], float)
    h = 2.5e-5  # the differences' truncation falls as h^2 (4.2e-9 at 1e-4, 1.0e-9 at 5e-5) to 2.6e-10 here
    for k in range(r0.size):
        ends = []
        for sign in (1.0, -1.0):
            r = r0.copy()
            r[k] += sign * h
            prob.set_val("hull_radii", r)
            prob.run_model()
            ends.append({name: prob.get_val(name).copy() for name in outputs})
        for name in outputs:
            slope = (ends[0][name] - ends[1][name]) / (2 * h)
            block = jac[name, "hull_radii"]
            # relative to the block's largest entry: measured at most 2.7e-10, held at 5e-10
            assert np.abs(block[:, k] - slope).max() <= 5e-10 * np.abs(block).max(), (name, k)
    prob.set_val("hull_radii", r0)

    # the stations only in the network's domain, equally spaced: a change of draft moves them all
    # (at 119 m: the reference's 120 m is the domain's upper end, beyond which Capytaine takes over)
    draft, h = 119.0, 1e-3
    z0 = np.linspace(-draft, 0.0, len(design.platform.hull.radii_m))
    along = z0 / draft  # d z / d draft at equal spacing
    prob.set_val("hull_stations_z", z0)
    prob.run_model()
    jac = prob.compute_totals(of=["A33", "X5_re"], wrt=["hull_stations_z"])
    ends = []
    for sign in (1.0, -1.0):
        prob.set_val("hull_stations_z", np.linspace(-(draft + sign * h), 0.0, z0.size))
        prob.run_model()
        ends.append({k: prob.get_val(k).copy() for k in ("A33", "X5_re")})
    for name in ("A33", "X5_re"):
        slope = (ends[0][name] - ends[1][name]) / (2 * h)
        got = jac[name, "hull_stations_z"] @ along
        # measured relative error 5.9e-10 of the largest slope (A33), held at 1.2e-9
        assert np.abs(got - slope).max() <= 1.2e-9 * np.abs(slope).max(), name
