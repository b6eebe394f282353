"""FatigueDamage: rainflow damage by hand for a sine, and its analytic partials against central differences.

Assertions here without a measurement beside them are exact identities and closed forms: their
tolerance is floating-point round-off (measured at most 1.0e-15).
"""

import numpy as np
import openmdao.api as om
from openmdao.utils.assert_utils import assert_check_partials, assert_near_equal

from fowt_mdao.adapters.rainflow import rainflow_cycles
from fowt_mdao.components.fatigue_damage import SPECTRAL, FatigueDamage
from fowt_mdao.physics.fatigue import SNCurve, damage_equivalent_load, miner_damage
from tests.components.test_dynamics_component import scaled

N, DT = 400, 0.5
OFFSET_INPUTS = ("tower_mass", "rna_mass", "mean_pitch")
CURVES = {"tower_base": SNCurve("dnv_c1_air", 3.0, 10**12.449), "fairlead": SNCurve("chain", 3.0, 6.0e10)}


def problem(my: np.ndarray, tension: np.ndarray) -> om.Problem:
    n = my.size
    prob = om.Problem(reports=False)
    comp = FatigueDamage(
        n_time=n,
        n_tower=2,
        dt=DT,
        curves=CURVES,
        r_mu=0.9,
        scf=1.2,
        corrosion_allowance=0.01,
        half_cycles="half",
        del_reference_cycles=n * DT,
        g=9.80665,
    )
    prob.model.add_subsystem("f", comp, promotes=["*"])
    prob.setup()
    prob.set_val("tower_base_my_ts", my)
    prob.set_val("fairlead_tension_ts", tension)
    prob.set_val("mean_pitch", 0.05)
    prob.set_val("tower_outer_diameter", [6.5, 3.87])
    prob.set_val("tower_wall_thickness", [0.027, 0.019])
    prob.set_val("tower_mass", 2.5e5)
    prob.set_val("rna_mass", 3.5e5)
    prob.set_val("chain_diameter", 0.07)
    prob.run_model()
    return prob


def test_triangle_wave_damage_by_hand():
    """10 periods of a triangle wave from trough to trough, turning points on samples: 10 full cycles of 2A."""
    k = np.arange(401)
    wave = 1.0 - np.abs((k % 40) / 10.0 - 2.0)  # -1 at the troughs (k = 0, 40, ...), +1 at the peaks
    amp_my, amp_t, periods = 4.0e7, 2.0e5, 10
    prob = problem(5e7 + amp_my * wave, 1.2e6 + amp_t * wave)
    d, th = 6.5, 0.027
    second = np.pi / 64 * (d**4 - (d - 2 * th) ** 4)
    range_tb = 1.2 * 0.5 * d * 2 * amp_my / second / 1e6  # SCF r My / I, in MPa
    d_c = 0.07 - 0.01
    range_ch = 2 * amp_t / (2 * np.pi * d_c**2 / 4) / 1e6  # T over two corroded link legs
    assert_near_equal(prob.get_val("damage_1h_tower_base"), 0.9 * periods * range_tb**3 / CURVES["tower_base"].a, 1e-12)
    assert_near_equal(prob.get_val("damage_1h_fairlead"), 0.9 * periods * range_ch**3 / CURVES["fairlead"].a, 1e-12)
    assert_near_equal(prob.get_val("del_tower_base_my"), 2 * amp_my * (periods / (401 * DT)) ** (1 / 3), 1e-12)


def test_one_count_of_the_load_is_the_count_of_its_stress():
    """A random record with half cycles: the damages and DELs of one count per load equal separate counts.

    The component counts each load series once and takes the stress ranges at the same samples;
    here the stress series the component writes and its loads are counted apart by fatpack.
    """
    rng = np.random.default_rng(17)
    t = np.arange(N) * DT
    my = 5e7 + 3e7 * np.sin(0.3 * t) + 1e7 * rng.normal(size=N)
    tension = 1.2e6 + 1e5 * np.sin(0.2 * t + 1.0) + 3e4 * rng.normal(size=N)
    prob = problem(my, tension)
    for loc, load, del_name in (
        ("tower_base", my, "del_tower_base_my"),
        ("fairlead", tension, "del_fairlead_tension"),
    ):
        ranges, counts = rainflow_cycles(prob.get_val(f"{loc}_stress_ts"), "half")
        assert 0.5 in counts and counts.size > 100
        assert prob.get_val(f"damage_1h_{loc}").item() == 0.9 * miner_damage(ranges, counts, CURVES[loc])
        ranges, counts = rainflow_cycles(load, "half")
        want = damage_equivalent_load(ranges, counts, CURVES[loc].m, N * DT)
        assert prob.get_val(del_name).item() == want


def test_partials():
    rng = np.random.default_rng(5)
    t = np.arange(N) * DT
    my = 5e7 + 3e7 * np.sin(0.3 * t) + 1e7 * rng.normal(size=N)
    tension = 1.2e6 + 1e5 * np.sin(0.2 * t + 1.0) + 3e4 * rng.normal(size=N)
    prob = problem(my, tension)
    # per block relative to its largest entry; central differences of a fixed rainflow count
    # (steps far below any reversal's margin): measured at most 2.7e-6 (the stress against the
    # small mean pitch: the differences' round-off), held at 5e-6
    rainflow = checked_blocks(prob, 1e-7, spectral=False)
    assert_check_partials(rainflow, atol=5e-6, rtol=0.0)
    # the spectral damages through the periodogram's moments, against 10x larger steps (no
    # reversal to cross; at 1e-7 the differences' round-off is 1e-5): measured at most 9.7e-7
    # (tower-base Dirlik against the moment record), held at 2e-6
    spectral = checked_blocks(prob, 1e-6, spectral=True)
    assert len(spectral["f"]) == 15
    assert_check_partials(spectral, atol=2e-6, rtol=0.0)


def checked_blocks(prob: om.Problem, step: float, spectral: bool) -> dict:
    """Scaled check_partials blocks of the rainflow or the spectral outputs.

    A constant stress offset (the weight above, its inclination) leaves every range and every PSD
    bin as it is: those blocks are undeclared, zero, and their differences round-off alone.
    """
    data = prob.check_partials(method="fd", form="central", step=step, step_calc="rel_element", out_stream=None)
    kept = {}
    for key, block in data["f"].items():
        if key[0].startswith("damage_1h_tower_base") and key[1] in OFFSET_INPUTS:
            assert not np.any(block.get("J_fwd", 0.0))
        elif key[0].endswith(SPECTRAL) == spectral:
            kept[key] = block
    return scaled({"f": kept})
