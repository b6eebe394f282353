"""Rainflow counting (fatpack) and spectral fatigue against closed forms, FLife and each other.

Assertions here without a measurement beside them are exact identities and closed forms: their
tolerance is floating-point round-off (measured at most 3.5e-16).
"""

import numpy as np
import pytest
from openmdao.utils.assert_utils import assert_near_equal
from scipy.special import gamma

from fowt_mdao.physics.fatigue import SN_CURVES, damage_equivalent_load, miner_damage
from fowt_mdao.physics.spectral_fatigue import amplitude_sn_parameters, spectral_damage, spectral_damage_slopes

pytest.importorskip("fatpack")
from fowt_mdao.adapters.rainflow import rainflow_cycles, turning_points  # noqa: E402

C1 = SN_CURVES["dnv_c1_air"]
ASTM = np.array([-2.0, 1.0, -3.0, 5.0, -1.0, 3.0, -4.0, 4.0, -2.0])
# ASTM E1049-85 (2017), Sec. 5.4.4 and Fig. 6: range -> cycles
ASTM_TABLE = {3.0: 0.5, 4.0: 1.5, 6.0: 0.5, 8.0: 1.0, 9.0: 0.5}


def _table(ranges, counts):
    out = {}
    for r, n in zip(ranges, counts):
        out[float(r)] = out.get(float(r), 0.0) + float(n)
    return out


def _sine(n_periods, amplitude, phase, per_period=40):
    t = np.arange(n_periods * per_period + 1) / per_period
    return amplitude * np.sin(2 * np.pi * t + phase)


def test_astm_e1049_example():
    assert _table(*rainflow_cycles(ASTM, "half")) == ASTM_TABLE
    assert _table(*rainflow_cycles(ASTM, "full")) == {3.0: 1.0, 4.0: 2.0, 6.0: 1.0, 8.0: 2.0, 9.0: 1.0}
    assert _table(*rainflow_cycles(ASTM, "discard")) == {4.0: 1.0}
    # repeating the block closes the residue: D-G (9), H-I-A-B (7), A-B (3), E-F (4)
    assert _table(*rainflow_cycles(ASTM, "repeat")) == {3.0: 1.0, 4.0: 1.0, 7.0: 1.0, 9.0: 1.0}
    # quantised reversals: 9 units over 18 classes are exact for this integer sequence
    assert _table(*rainflow_cycles(ASTM, "half", n_classes=18)) == ASTM_TABLE


def test_unknown_half_cycle_option_and_degenerate_series():
    with pytest.raises(ValueError, match="half_cycles"):
        rainflow_cycles(ASTM, "quarter")
    for y in (np.zeros(10), np.array([1.0])):
        r, n = rainflow_cycles(y)
        assert r.size == 0 and n.size == 0
    r, n = rainflow_cycles(np.array([0.0, 2.0, 2.0, 1.0]))  # plateau merged: one half cycle 2, one 1
    assert _table(r, n) == {2.0: 0.5, 1.0: 0.5}
    assert_near_equal(turning_points(np.array([0.0, 1.0, 2.0, 2.0, 1.0, 3.0])), np.array([0.0, 2.0, 1.0, 3.0]), 0.0)


@pytest.mark.parametrize("half_cycles", ["half", "repeat"])
def test_constant_amplitude_sine_matches_closed_form(half_cycles):
    k, amp = 50, 40.0  # 50 periods, 80 MPa range
    closed_form = k * (2 * amp) ** C1.m / C1.a
    # starting at a trough the record has k full cycles whatever is done with the residue
    d = miner_damage(*rainflow_cycles(_sine(k, amp, -np.pi / 2), half_cycles), C1)
    assert_near_equal(d, closed_form, 1e-9)
    # starting at zero, "half" sees k - 1/2 cycles of 2A and two half cycles of A: the end effect
    # is (1 - 2^m / 2) / (k 2^m) = -3 / (8 k) for m = 3; "repeat" closes them into the k-th cycle
    d = miner_damage(*rainflow_cycles(_sine(k, amp, 0.0), half_cycles), C1)
    end_effect = (1.0 - 2.0**C1.m / 2.0) / (k * 2.0**C1.m) if half_cycles == "half" else 0.0
    # an identity: round-off alone (measured below 1e-14)
    assert_near_equal(d, closed_form * (1.0 + end_effect), 1e-12)


def test_del_of_sine_is_its_range():
    r, n = rainflow_cycles(3.0e3 * np.cos(2 * np.pi * np.arange(801) / 40.0))  # 20 cycles of 6 MN m range
    assert_near_equal(n.sum(), 20.0, 1e-15)
    assert_near_equal(damage_equivalent_load(r, n, 4.0, 20.0), 6.0e3, 1e-12)


# ---------------------------------------------------------------- spectral


def _gaussian_psd(f, f0, bandwidth, sigma):
    g = np.exp(-0.5 * ((f - f0) / bandwidth) ** 2)
    return g * sigma**2 / np.trapezoid(g, f)


def _synthesize(f, psd, seed):
    """Periodic record sum sqrt(2 G df) cos(2 pi f t + phi) on the FFT grid of ``f`` (f[0] = 0)."""
    n = 2 * (f.size - 1)
    amp = np.sqrt(2.0 * psd * f[1]) * np.exp(1j * np.random.default_rng(seed).uniform(0, 2 * np.pi, f.size))
    return np.fft.irfft(amp * n / 2.0, n)


def test_amplitude_sn_mapping_narrow_band_closed_form():
    assert amplitude_sn_parameters(C1) == (2.8119e12 / 8.0, 3.0)
    f = np.linspace(0.0, 0.5, 2001)
    psd = _gaussian_psd(f, 0.1, 0.01, 12.0)
    m0, m2 = np.trapezoid(psd, f), np.trapezoid(f**2 * psd, f)
    # Rayleigh ranges 2 * amplitude: D = nu0 T E[dsigma^m] / a, E[dsigma^m] = (2 sqrt(2 m0))^m Gamma(1 + m/2)
    for curve in SN_CURVES.values():
        expected = np.sqrt(m2 / m0) * 3600.0 * (2.0 * np.sqrt(2.0 * m0)) ** curve.m * gamma(1 + curve.m / 2) / curve.a
        assert_near_equal(spectral_damage(f, psd, curve, 3600.0)["narrow_band"], expected, 1e-10)
    assert spectral_damage(f, np.zeros_like(f), C1, 3600.0) == {
        "dirlik": 0.0,
        "tovo_benasciutti": 0.0,
        "narrow_band": 0.0,
    }


SPECTRA = {  # (centre Hz, bandwidth Hz, sigma MPa) per band: narrow, two wave bands, wind + wave
    "narrow": ((0.1, 0.005, 10.0),),
    "two bands": ((0.1, 0.03, 12.0), (0.3, 0.02, 4.0)),
    "wind and wave": ((0.01, 0.005, 20.0), (0.1, 0.02, 5.0)),
}


@pytest.mark.parametrize("spectrum", SPECTRA)
def test_spectral_damage_against_flife(spectrum):
    """The three closed forms against FLife 2.3's Dirlik, TovoBenasciutti (method 2) and Narrowband."""
    import FLife

    f = np.linspace(0.0, 0.5, 2001)
    psd = sum(_gaussian_psd(f, *band) for band in SPECTRA[spectrum])
    data = FLife.SpectralData(input={"PSD": psd, "f": f})
    for curve in SN_CURVES.values():
        c, k = amplitude_sn_parameters(curve)
        lives = {
            "dirlik": FLife.Dirlik(data).get_life(C=c, k=k),
            "tovo_benasciutti": FLife.TovoBenasciutti(data).get_life(C=c, k=k, method="method 2"),
            "narrow_band": FLife.Narrowband(data).get_life(C=c, k=k),
        }
        ours = spectral_damage(f, psd, curve, 3600.0)
        for method, life in lives.items():
            assert_near_equal(ours[method], 3600.0 / life, 5e-15)  # measured at most 1.8e-15


# Measured spectral / rainflow - 1 (seeds 0-7, periodic 1e5 s records at 0.2 s, sigma 10 MPa, f0 0.1 Hz,
# dnv_c1_air, rainflow "repeat"):
#   narrow (bandwidth 0.005 Hz, alpha2 0.995): NB -1.1..+1.5 %, Dirlik -1.3..+1.2 %, TB -1.5..+1.0 %
#   broader (bandwidth 0.03 Hz, alpha2 0.872): NB +4.0..+5.3 %, Dirlik -2.4..-1.2 %, TB -4.7..-3.6 %
# For the narrow process the spread is the sampling scatter of a finite record (about +-1.5 %); NB
# is conservative and its excess grows with the bandwidth, TB (method 2) is slightly unconservative.
# Asserted with a margin of about 1.5 % around these ranges.
@pytest.mark.parametrize("seed", [0, 1])
def test_spectral_methods_against_rainflow(seed):
    duration, dt = 1.0e5, 0.2
    f = np.arange(int(duration / dt) // 2 + 1) / duration
    cases = ((0.005, (-0.03, 0.03), 0.03, (-0.03, 0.03)), (0.03, (0.025, 0.07), 0.04, (-0.065, -0.02)))
    for bandwidth, nb_range, dirlik_tol, tb_range in cases:
        psd = _gaussian_psd(f, 0.1, bandwidth, 10.0)
        x = _synthesize(f, psd, seed)
        d_rf = miner_damage(*rainflow_cycles(x, "repeat"), C1)
        d = spectral_damage(f, psd, C1, duration)
        assert nb_range[0] < d["narrow_band"] / d_rf - 1.0 < nb_range[1]
        assert_near_equal(d["dirlik"], d_rf, dirlik_tol)
        assert tb_range[0] < d["tovo_benasciutti"] / d_rf - 1.0 < tb_range[1]
        assert d["narrow_band"] >= d["dirlik"] and d["narrow_band"] >= d["tovo_benasciutti"]


def test_spectral_damage_slopes():
    """Narrow band against its closed form; Dirlik and Tovo-Benasciutti along random PSD changes."""
    f = np.linspace(0.0, 0.5, 2001)
    psd = _gaussian_psd(f, 0.1, 0.03, 12.0) + _gaussian_psd(f, 0.3, 0.02, 4.0)
    slopes = spectral_damage_slopes(f, psd, C1, 3600.0)
    w = np.full(f.size, f[1])  # trapezoidal weights of the uniform grid
    w[[0, -1]] /= 2.0
    m0, m2 = w @ psd, w @ ((2 * np.pi * f) ** 2 * psd)
    nb = spectral_damage(f, psd, C1, 3600.0)["narrow_band"]
    # D_NB ~ m0^((m - 1)/2) m2^(1/2): complex steps of the closed form, measured 9.8e-15
    exact = nb * ((C1.m - 1.0) / 2.0 * w / m0 + 0.5 * w * (2 * np.pi * f) ** 2 / m2)
    assert_near_equal(slopes["narrow_band"], exact, 5e-14)
    rng = np.random.default_rng(3)
    for _ in range(3):
        change = rng.uniform(size=f.size) * psd
        h = 1e-5
        up, down = (spectral_damage(f, psd + s * h * change, C1, 3600.0) for s in (1.0, -1.0))
        for method in ("dirlik", "tovo_benasciutti"):
            # against central differences along the change (their own error): measured at most 8.0e-11
            assert_near_equal(slopes[method] @ change, (up[method] - down[method]) / (2 * h), 1.6e-10)
