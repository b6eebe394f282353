"""Central differences that fall back to one side at a domain edge."""

import numpy as np
import openmdao.api as om
import pytest

from fowt_mdao.components._differences import slope


def cubic(x: float) -> np.ndarray:
    return np.array([x**3 + 2.0 * x, np.sin(x)])


def test_central_where_both_sides_evaluate():
    got = slope(lambda h: cubic(1.0 + h), 1e-4, lambda: cubic(1.0), ValueError, "x")
    np.testing.assert_allclose(got, [5.0, np.cos(1.0)], rtol=1e-8)  # central: error h^2 f'''/6


@pytest.mark.parametrize("bad_side", [1.0, -1.0])
def test_one_sided_where_a_step_leaves_the_domain(bad_side):
    def guarded(h):
        if np.sign(h) == bad_side:
            raise ValueError("outside")
        return cubic(1.0 + h)

    got = slope(guarded, 1e-6, lambda: cubic(1.0), ValueError, "x")
    np.testing.assert_allclose(got, [5.0, np.cos(1.0)], rtol=1e-5)  # one-sided: error h f''/2


def test_both_sides_outside_is_an_analysis_error():
    def outside(h):
        raise ValueError("outside")

    with pytest.raises(om.AnalysisError, match="no derivative in line_length"):
        slope(outside, 1e-2, lambda: cubic(1.0), ValueError, "line_length")
