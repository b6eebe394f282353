"""One-sided finite differences for when the model's forward FD step leaves the feasible domain.

Near a domain edge (a surrogate's training box, a catenary limit) the forward step of OpenMDAO's
``approx_totals`` can fail. Both drivers then fall back to this: variable by variable, forward,
else backward, with the model's relative step, in driver scaling; the model ends at the base point.
"""

import numpy as np
import openmdao.api as om


def design_layout(driver) -> tuple[list[str], dict[str, slice], int]:
    """Design-variable names, their slices in the driver's flat vector, and its length."""
    names, slices, start = list(driver._designvars), {}, 0
    for n in names:
        size = int(driver._designvars[n]["size"])
        slices[n] = slice(start, start + size)
        start += size
    return names, slices, start


def _run_at(driver, x: np.ndarray) -> bool:
    driver._vectors["design_var"].set_data(x, driver_scaling=True)
    driver._set_design_vars(driver_scaling=True)
    try:
        driver._run_solve_nonlinear()
    except om.AnalysisError:
        return False
    return True


def _responses(driver, of: list[str]) -> dict[str, np.ndarray]:
    values = driver.get_objective_values() | driver.get_constraint_values()
    return {k: np.atleast_1d(values[k]).astype(float).copy() for k in of}


def design_vector(driver, values: dict[str, np.ndarray]) -> np.ndarray:
    """Design variables {name: driver-scaled value} as the driver's flat vector."""
    return np.concatenate([np.atleast_1d(values[v]).astype(float) for v in driver._designvars])


def one_sided_totals(driver, of: list[str], wrt: list[str], x0: np.ndarray) -> dict[str, dict[str, np.ndarray]] | None:
    """d(of)/d(wrt) in driver scaling at ``x0`` (the driver's flat, scaled design vector).

    Returns {of: {wrt: (n_of, n_wrt)}}, or None when x0 fails or a variable has no valid step. The
    model's design variables may still hold the failed FD point, so x0 is given, not read back.
    """
    step = driver._problem().model._owns_approx_jac_meta.get("step", 1e-6)
    _, slices, _ = design_layout(driver)
    if not _run_at(driver, x0):
        return None
    unscaled = driver.get_design_var_values(driver_scaling=False)
    f0 = _responses(driver, of)
    jac = {o: {w: np.zeros((f0[o].size, slices[w].stop - slices[w].start)) for w in wrt} for o in of}
    try:
        for w in wrt:
            scaler = driver._designvars[w]["total_scaler"] or 1.0
            for k, j in enumerate(range(slices[w].start, slices[w].stop)):
                u = np.atleast_1d(unscaled[w])[k]
                h = step * (abs(u) if abs(u) > 1e-12 else 1.0) * scaler
                for sign in (1.0, -1.0):
                    x = x0.copy()
                    x[j] += sign * h
                    if _run_at(driver, x):
                        f = _responses(driver, of)
                        for o in of:
                            jac[o][w][:, k] = sign * (f[o] - f0[o]) / h
                        break
                else:
                    return None
    finally:
        _run_at(driver, x0)
    return jac


def as_array(jac: dict[str, dict[str, np.ndarray]], of: list[str], wrt: list[str]) -> np.ndarray:
    """The {of: {wrt: block}} Jacobian as one 2-D array (rows: of, columns: wrt, in order)."""
    return np.vstack([np.hstack([jac[o][w] for w in wrt]) for o in of])
