"""History plot of a mooring optimisation (like the paper's Fig. 38)."""

from pathlib import Path

import numpy as np

from fowt_mdao.io.plots import save_figure, subplots


def plot_optimization_history(
    path: Path, history: dict[str, np.ndarray], limits: dict[str, float], profiles: dict[str, np.ndarray], title: str
) -> Path:
    """Objective, constraints and design variables per model evaluation; line profiles before and after.

    ``history`` holds arrays over evaluations: cost_usd, max_offset_m, tension_std_kN, alpha_moor,
    chain_diameter_m, anchor_radius_m, fairlead_depth_ratio, failed (bool). ``profiles`` maps a
    label to an (n, 2) array of distance from the anchor and height [m].
    """
    fig, axes = subplots(2, 4, figsize=(15, 6.5))
    k = np.arange(history["cost_usd"].size)
    ok = ~history["failed"]
    panels = [
        ("cost_usd", "line cost [$]", None),
        ("max_offset_m", "mean + std offset [m]", limits["max_offset_m"]),
        ("tension_std_kN", "tension std [kN]", limits["tension_std_kN"]),
        ("alpha_moor", "alpha_moor [-]", None),
        ("chain_diameter_m", "chain diameter [m]", None),
        ("anchor_radius_m", "anchor radius [m]", None),
        ("fairlead_depth_ratio", "fairlead depth / draft [-]", None),
    ]
    for ax, (key, label, limit) in zip(axes.flat, panels, strict=False):
        ax.plot(k[ok], history[key][ok], "o-", ms=3, lw=1)
        if (~ok).any():
            ax.plot(k[~ok], np.full((~ok).sum(), np.nanmedian(history[key][ok])), "rx", label="failed evaluation")
            ax.legend(fontsize=7)
        if limit is not None:
            ax.axhline(limit, color="k", ls="--", lw=1, label="limit (initial design)")
        ax.set_xlabel("model evaluation")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    ax = axes.flat[-1]
    for label, prof in profiles.items():
        ax.plot(prof[:, 0], prof[:, 1], label=label)
    ax.set_xlabel("distance from anchor [m]")
    ax.set_ylabel("z [m]")
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.suptitle(title)
    fig.tight_layout()
    return save_figure(fig, path)
