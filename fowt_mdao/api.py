"""Curated public imports (like ``openmdao.api``)."""

from fowt_mdao.components.bem import CapytaineBEM
from fowt_mdao.components.dynamics import FrequencyDomainDynamics
from fowt_mdao.components.equilibrium import StaticEquilibrium
from fowt_mdao.components.hydro_surrogate import BEMSurrogate
from fowt_mdao.components.mooring_loads_surrogate import MooringTensionSurrogate
from fowt_mdao.components.mooring_statics import MooringStatics
from fowt_mdao.components.mooring_tension import MooringTensionQuasiStatic
from fowt_mdao.components.natural_frequencies import NaturalFrequencies
from fowt_mdao.components.spar_hydrostatics import SparHydrostatics
from fowt_mdao.components.time_synthesis import TimeSeries
from fowt_mdao.config import InputError, load_cases, load_design
from fowt_mdao.groups.c1 import C1Group, C2Group, DesignGroup, HydroGroup
from fowt_mdao.groups.case import CaseGroup
from fowt_mdao.groups.statics import StaticsGroup
from fowt_mdao.model import BandWarning, build_hydro_problem, build_problem
from fowt_mdao.physics.physics_errors import (
    BEMError,
    EquilibriumError,
    LinearisationError,
    MooringError,
    PhysicsError,
    UnstableDesignError,
)
from fowt_mdao.surrogates.bem_surrogate import BemPredictor
from fowt_mdao.surrogates.domain_errors import SurrogateDomainError
from fowt_mdao.surrogates.mooring_surrogate import MooringPredictor
from fowt_mdao.workflows import case_series, case_statistics, run_model_named
from fowt_mdao.workflows.case_runner import CaseRunner
from fowt_mdao.workflows.raft import export_raft, import_raft

__all__ = [
    "BEMError",
    "BemPredictor",
    "BandWarning",
    "BEMSurrogate",
    "C1Group",
    "C2Group",
    "CaseGroup",
    "CaseRunner",
    "CapytaineBEM",
    "DesignGroup",
    "EquilibriumError",
    "FrequencyDomainDynamics",
    "HydroGroup",
    "InputError",
    "LinearisationError",
    "MooringError",
    "MooringPredictor",
    "MooringStatics",
    "MooringTensionQuasiStatic",
    "MooringTensionSurrogate",
    "NaturalFrequencies",
    "PhysicsError",
    "SparHydrostatics",
    "StaticEquilibrium",
    "StaticsGroup",
    "SurrogateDomainError",
    "TimeSeries",
    "UnstableDesignError",
    "build_hydro_problem",
    "build_problem",
    "case_series",
    "case_statistics",
    "export_raft",
    "import_raft",
    "load_cases",
    "load_design",
    "run_model_named",
]
