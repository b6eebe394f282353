"""The OpenMDAO classes fowt_mdao uses, imported from their own modules: ``from fowt_mdao import om``.

``openmdao.api`` imports every driver, and one of them imports matplotlib: about 0.6 s of every
command's start-up on a 2-core machine, for classes no evaluation uses. The names here are the
same objects as ``openmdao.api``'s; the recorder, the case reader and the pyOptSparse driver are
imported on first use.
"""

import importlib

from openmdao.components.balance_comp import BalanceComp
from openmdao.core.analysis_error import AnalysisError
from openmdao.core.explicitcomponent import ExplicitComponent
from openmdao.core.group import Group
from openmdao.core.parallel_group import ParallelGroup
from openmdao.core.problem import Problem
from openmdao.solvers.linear.direct import DirectSolver
from openmdao.solvers.nonlinear.broyden import BroydenSolver

__all__ = [  # and, on first use, the names of _LAZY
    "AnalysisError",
    "BalanceComp",
    "BroydenSolver",
    "DirectSolver",
    "ExplicitComponent",
    "Group",
    "ParallelGroup",
    "Problem",
]

_LAZY = {
    "CaseReader": "openmdao.recorders.case_reader",
    "SqliteRecorder": "openmdao.recorders.sqlite_recorder",
    "pyOptSparseDriver": "openmdao.drivers.pyoptsparse_driver",
}


def __getattr__(name: str):
    if name in _LAZY:
        return getattr(importlib.import_module(_LAZY[name]), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
