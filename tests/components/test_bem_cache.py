"""The BEM cache: a hit returns the stored coefficients, any change of the key misses."""

import numpy as np

from fowt_mdao.adapters.bem_cache import cache_key, cached
from fowt_mdao.physics.hydro_coefficients import HydroCoefficients


def _coeffs(scale: float) -> HydroCoefficients:
    w = np.array([0.5, 1.0])
    return HydroCoefficients(
        omega=w,
        added_mass=np.full((2, 3, 3), scale),
        damping=np.zeros((2, 3, 3)),
        excitation=np.ones((2, 3), dtype=complex) * (1 + 2j),
        added_mass_inf=np.eye(3),
    )


def test_hit_miss_and_key_sensitivity(tmp_path):
    calls = []
    key = cache_key(z=np.array([-120.0, 0.0]), r=np.array([4.7, 3.25]), omega=[0.5, 1.0], depth=320.0)
    first, hit = cached(key, lambda: calls.append(1) or _coeffs(1.0), tmp_path)
    assert not hit and calls == [1]
    again, hit = cached(key, lambda: calls.append(2) or _coeffs(2.0), tmp_path)
    assert hit and calls == [1]
    assert np.array_equal(again.added_mass, first.added_mass) and np.array_equal(again.excitation, first.excitation)
    assert key != cache_key(z=np.array([-120.0, 0.0]), r=np.array([4.7, 3.3]), omega=[0.5, 1.0], depth=320.0)
    assert key != cache_key(z=np.array([-120.0, 0.0]), r=np.array([4.7, 3.25]), omega=[0.5, 1.0], depth=np.inf)
    assert not list(tmp_path.glob("*.tmp*"))  # atomic write leaves no temporary file
