"""Groups: the only modules with add_subsystem / connect / promotes."""

from fowt_mdao.groups.c1 import C1Group

__all__ = ["C1Group"]
