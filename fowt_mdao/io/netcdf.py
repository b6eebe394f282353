"""Standard outputs as netCDF: hydrodynamic coefficients, RAOs and response spectra as labelled arrays.

xarray Datasets with Capytaine's names where they exist (``omega``, ``radiating_dof``,
``influenced_dof``, ``wave_direction``, ``added_mass``, ``radiation_damping``,
``excitation_force``); complex values are split along a ``complex`` dimension (``re``, ``im``), as
Capytaine's ``separate_complex_values`` does for netCDF. Time dependence exp(+i omega t); SI units
are in each variable's ``units`` attribute. The 3-DOF spar model has no heave coupling, so those
entries are zero.
"""

from pathlib import Path

import numpy as np

from fowt_mdao.io.files import atomic_write
from fowt_mdao.io.result_tables import read_columns

DOFS = ("Surge", "Heave", "Pitch")
PAIRS = {"11": (0, 0), "15": (0, 2), "33": (1, 1), "55": (2, 2)}
FORCES = {"1": 0, "3": 1, "5": 2}
COEFFICIENT_UNITS = "kg, kg m, kg m^2 by DOF pair (surge/heave: m, pitch: rad)"


def _matrix(by_pair: dict, n: int | None = None) -> np.ndarray:
    """(n, 3, 3) symmetric array from the {"11", "15", "33", "55"} entries (scalars when ``n`` is None)."""
    shape = (3, 3) if n is None else (n, 3, 3)
    out = np.zeros(shape)
    for key, (i, j) in PAIRS.items():
        value = np.asarray(by_pair[key], float)
        out[..., i, j] = value
        out[..., j, i] = value
    return out


def _split(values: np.ndarray) -> np.ndarray:
    """Complex values with a trailing (re, im) axis."""
    return np.stack([values.real, values.imag], axis=-1)


def hydro_dataset(report: dict):
    """The ``fowt-mdao hydro`` report's coefficients as an xarray Dataset."""
    import xarray as xr

    bem = report["bem"]
    omega = np.asarray(bem["omega_rad_s"], float)
    x = np.zeros((omega.size, 1, 3), complex)
    for key, k in FORCES.items():
        pairs = np.asarray(bem["excitation"][key], float)
        x[:, 0, k] = pairs[:, 0] + 1j * pairs[:, 1]
    dims = ("omega", "radiating_dof", "influenced_dof")
    return xr.Dataset(
        {
            "added_mass": (dims, _matrix(bem["added_mass"], omega.size), {"units": COEFFICIENT_UNITS}),
            "radiation_damping": (
                dims,
                _matrix(bem["radiation_damping"], omega.size),
                {"units": COEFFICIENT_UNITS + " per s"},
            ),
            "excitation_force": (
                ("omega", "wave_direction", "influenced_dof", "complex"),
                _split(x),
                {"units": "N/m (surge, heave), N m/m (pitch) per unit wave amplitude"},
            ),
            "added_mass_inf": (dims[1:], _matrix(report["added_mass_inf"]), {"units": COEFFICIENT_UNITS}),
        },
        coords={
            "omega": ("omega", omega, {"units": "rad/s"}),
            "radiating_dof": list(DOFS),
            "influenced_dof": list(DOFS),
            "wave_direction": ("wave_direction", [0.0], {"units": "rad"}),
            "complex": ["re", "im"],
        },
        attrs={"design": report["design"], "solver": report["solver"], "convention": "exp(+i omega t)"},
    )


def responses_dataset(folder: Path, case_ids: list[str]):
    """RAOs and response spectra of a ``run`` results folder (its ``spectra_<case>.csv``) as a Dataset."""
    import xarray as xr

    cols = [read_columns(Path(folder) / f"spectra_{cid}.csv") for cid in case_ids]
    omega = cols[0]["omega_rad_s"]
    psd = np.full((len(cols), omega.size, 4), np.nan)
    rao = np.full((len(cols), omega.size, 3, 2), np.nan)
    for c, col in enumerate(cols):
        for k, name in enumerate(("wave", "surge", "heave", "pitch")):
            if f"psd_{name}" in col:
                psd[c, :, k] = col[f"psd_{name}"]
        for k, dof in enumerate(("surge", "heave", "pitch")):
            if f"rao_{dof}_re" in col:
                rao[c, :, k] = np.column_stack([col[f"rao_{dof}_re"], col[f"rao_{dof}_im"]])
    return xr.Dataset(
        {
            "spectral_density": (
                ("case", "omega", "channel"),
                psd,
                {"units": "m^2 s/rad (wave, surge, heave), rad^2 s/rad (pitch); NaN where a case has none"},
            ),
            "rao": (
                ("case", "omega", "influenced_dof", "complex"),
                rao,
                {"units": "m/m (surge, heave), rad/m (pitch); NaN for cases without waves"},
            ),
        },
        coords={
            "case": list(case_ids),
            "omega": ("omega", omega, {"units": "rad/s"}),
            "channel": ["wave", "Surge", "Heave", "Pitch"],
            "influenced_dof": list(DOFS),
            "complex": ["re", "im"],
        },
        attrs={"convention": "exp(+i omega t); one-sided spectra"},
    )


def write_netcdf(path: Path, dataset) -> Path:
    """Write a Dataset as netCDF, atomically."""
    return atomic_write(Path(path), lambda p: dataset.to_netcdf(p))
