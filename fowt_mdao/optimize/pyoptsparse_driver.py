"""pyOptSparse's IPOPT driver with the one-sided FD fallback of :mod:`fowt_mdao.optimize.fd`.

OpenMDAO's ``pyOptSparseDriver`` turns a gradient that raises ``AnalysisError`` into NaN, on which
IPOPT stops (status -13); near the mooring surrogate's domain edge the forward FD step does fail.
Imported only when pyoptsparse is.
"""

import openmdao.api as om

from fowt_mdao.optimize.fd import as_array, design_vector, one_sided_totals


class FallbackPyOptSparseDriver(om.pyOptSparseDriver):
    """``om.pyOptSparseDriver`` whose failed totals are retried variable by variable, backward where needed."""

    failed_gradients = 0
    _grad_point: dict | None = None

    def _gradfunc(self, dv_dict, func_dict):
        self._grad_point = dv_dict  # the point pyOptSparse asks about (driver scaling)
        return super()._gradfunc(dv_dict, func_dict)

    def _compute_totals(self, of=None, wrt=None, return_format="flat_dict", driver_scaling=True):
        try:
            return super()._compute_totals(of=of, wrt=wrt, return_format=return_format, driver_scaling=driver_scaling)
        except om.AnalysisError:
            if not driver_scaling or return_format not in ("dict", "array"):
                raise
            self.failed_gradients += 1
            of = list(of) if of is not None else list(self._objs) + list(self._cons)
            wrt = list(wrt) if wrt is not None else list(self._designvars)
            if self._grad_point is None:
                raise
            jac = one_sided_totals(self, of, wrt, design_vector(self, self._grad_point))
            if jac is None:
                raise
            return as_array(jac, of, wrt) if return_format == "array" else jac
