"""Support check of the mooring surrogate: a query far from every training sample is outside its domain.

Assertions here without a measurement beside them are exact identities and closed forms: their
tolerance is floating-point round-off (measured at most 3.3e-16).
"""

import itertools

import numpy as np
import pytest
from openmdao.utils.assert_utils import assert_near_equal

from fowt_mdao.surrogates.domain_errors import SurrogateDomainError
from fowt_mdao.surrogates.mooring_surrogate import MooringPredictor, sample_support, support_distance

BOX = {"chain_diameter_m": [0.05, 0.09], "line_length_m": [700.0, 1100.0], "height_m": [170.0, 280.0]}
BOX["span_m"] = [660.0, 930.0]


def _scalars(unit: np.ndarray) -> np.ndarray:
    lo, hi = (np.array([v[i] for v in BOX.values()]) for i in (0, 1))
    return lo + np.atleast_2d(unit) * (hi - lo)


def test_support_of_a_lattice():
    """Samples on a 5^4 lattice of the lower half box: a cell centre is supported, the far corner is not."""
    lattice = np.array(list(itertools.product(np.linspace(0.0, 0.5, 5), repeat=4)))
    support = sample_support(_scalars(lattice), BOX)
    # interior lattice points have 8 neighbours at the spacing 0.125; 99 % of points have their 5th within 0.177
    assert support["k"] == 5 and 0.125 - 1e-9 <= support["radius"] <= np.hypot(0.125, 0.125) + 1e-9
    centre = np.full(4, 0.0625)  # 16 lattice points at 0.125
    # an identity: round-off alone (measured below 1e-14)
    assert_near_equal(support_distance(_scalars(centre)[0], BOX, support), 0.125, 1e-12)
    sur = MooringPredictor(None, None, None, {"domain": BOX, "support": support})
    sur.check_domain(_scalars(centre)[0])
    with pytest.raises(SurrogateDomainError, match="support radius"):
        sur.check_domain(_scalars(np.full(4, 0.9))[0])
