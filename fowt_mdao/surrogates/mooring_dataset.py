"""Mooring-surrogate dataset: the DOE of Table 12, line feasibility and each sample's design variant.

A random subset of the full factorial DOE over Table 12 is drawn without replacement. Samples
whose line cannot hang (too short or too long) are dropped before any simulation. The samples are
simulated by :mod:`fowt_mdao.workflows.mooring_samples` (C1 fairlead motion, MoorDyn loads).
"""

import numpy as np

from fowt_mdao.config.mooring_dataset_schema import Levels, MooringDatasetConfig
from fowt_mdao.physics.mooring import check_line_reach
from fowt_mdao.physics.mooring_design import shape_parameter
from fowt_mdao.physics.physics_errors import MooringGeometryError
from fowt_mdao.surrogates.mooring_surrogate import scalar_domain

VARIABLES = (
    "chain_diameter_m",
    "fairlead_radius_m",
    "fairlead_z_m",
    "anchor_radius_m",
    "anchor_z_m",
    "line_length_m",
    "platform_cg_z_m",
    "wind_speed_m_s",
    "turbulence_intensity",
    "hs_m",
    "tp_s",
)


def training_domain(cfg: MooringDatasetConfig) -> dict[str, list[float]]:
    """The line-scalar box (d, l, z, R) spanned by the DOE of a dataset configuration."""
    names = ("chain_diameter_m", "line_length_m", "fairlead_z_m", "anchor_z_m", "fairlead_radius_m", "anchor_radius_m")
    return scalar_domain({n: (getattr(cfg, n).min, getattr(cfg, n).max) for n in names})


def levels(lv: Levels) -> np.ndarray:
    """The DOE levels of one variable."""
    return np.linspace(lv.min, lv.max, lv.count)


def sample_doe(cfg: MooringDatasetConfig) -> np.ndarray:
    """(n_samples, 11) variable values drawn without replacement from the full factorial."""
    grids = [levels(getattr(cfg, v)) for v in VARIABLES]
    sizes = [g.size for g in grids]
    total = int(np.prod(sizes))
    flat = np.random.default_rng(cfg.seed).choice(total, size=min(cfg.n_samples, total), replace=False)
    idx = np.array(np.unravel_index(flat, sizes)).T
    return np.column_stack([g[idx[:, k]] for k, g in enumerate(grids)])


def design_variant(base, values: dict):
    """The base design with the sample's mooring geometry, water depth and platform CG."""
    m = base.mooring.model_copy(
        update={
            "chain": base.mooring.chain.model_copy(update={"nominal_diameter_m": values["chain_diameter_m"]}),
            "fairlead_radius_m": values["fairlead_radius_m"],
            "fairlead_z_m": values["fairlead_z_m"],
            "anchor_radius_m": values["anchor_radius_m"],
            "anchor_z_m": values["anchor_z_m"],
            "unstretched_length_m": values["line_length_m"],
        }
    )
    env = base.environment.model_copy(update={"water_depth_m": -values["anchor_z_m"]})
    plat = base.platform.model_copy(update={"cg_z_m": values["platform_cg_z_m"]})
    return base.model_copy(update={"mooring": m, "environment": env, "platform": plat})


def feasible(values: dict, alpha_range: tuple[float, float] = (0.0, 1.0)) -> bool:
    """A catenary needs straight distance < line length < horizontal + vertical span.

    ``alpha_range`` narrows the line shapes further (alpha_moor of
    :mod:`fowt_mdao.physics.mooring_design`), e.g. for a dataset that adds nearly taut lines.
    """
    h = values["anchor_radius_m"] - values["fairlead_radius_m"]
    v = values["fairlead_z_m"] - values["anchor_z_m"]
    try:
        check_line_reach(values["line_length_m"], h, v)
    except MooringGeometryError:
        return False
    return alpha_range[0] <= shape_parameter(values["line_length_m"], h, v) <= alpha_range[1]
