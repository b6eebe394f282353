"""Shared fixtures: the reference design, one BEM cache per test session, the hydro problem."""

import os

# gfortran (Capytaine, HAMS) buffers stdout until exit, which would print HAMS's banner after
# pytest's closing summary; unbuffered units let pytest capture it. Must precede those imports.
os.environ.setdefault("GFORTRAN_UNBUFFERED_PRECONNECTED", "y")

from pathlib import Path

import numpy as np
import pytest

from fowt_mdao.config import load_cases, load_design
from fowt_mdao.physics.spar_geometry import make_profile

ROOT = Path(__file__).resolve().parents[1]
DESIGN = ROOT / "inputs" / "oc3_reference.yaml"
CASES = ROOT / "cases" / "verification.yaml"


@pytest.fixture(scope="session")
def design():
    return load_design(DESIGN)


@pytest.fixture(scope="session")
def cases():
    return load_cases(CASES)


@pytest.fixture(scope="session")
def profile(design):
    hull = design.platform.hull
    return make_profile(np.array(hull.radii_m), hull.draft_m, np.array(hull.stations_z_m))


@pytest.fixture(scope="session")
def cache_dir(tmp_path_factory):
    """A fresh BEM cache per session, so the suite really runs Capytaine once."""
    return tmp_path_factory.mktemp("bem_cache")


@pytest.fixture(scope="session")
def hydro_problem(design, cache_dir):
    """Hydrostatics + full-grid Capytaine BEM + still-water mooring + natural frequencies, run once."""
    from fowt_mdao.model import build_hydro_problem

    prob = build_hydro_problem(design, cache_dir=cache_dir)
    prob.run_model()
    return prob
