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


def plot_codesign_history(
    path: Path, history: dict[str, np.ndarray], hulls: dict[str, tuple[np.ndarray, np.ndarray]], title: str
) -> Path:
    """Cost, every limit state's largest utilisation, GM and draft per model evaluation; hulls before and after.

    ``history`` holds arrays over evaluations: total_cost_usd, draft_m, metacentric_height_m and one
    per limit state (its largest utilisation). ``hulls`` maps a label to (station z, radii) [m].
    """
    fig, axes = subplots(1, 4, figsize=(16, 4.2))
    k = np.arange(history["total_cost_usd"].size)
    axes[0].plot(k, history["total_cost_usd"] / 1e6, "o-", ms=3, lw=1)
    axes[0].set_ylabel("material cost [M$]")
    for key, values in history.items():
        if key not in ("total_cost_usd", "draft_m", "metacentric_height_m"):
            axes[1].plot(k, values, "o-", ms=2, lw=1, label=key.replace("_", " "))
    axes[1].axhline(1.0, color="k", ls="--", lw=1, label="limit")
    axes[1].set_ylabel("largest utilisation [-]")
    axes[1].legend(fontsize=7)
    axes[2].plot(k, history["draft_m"], "o-", ms=3, lw=1, label="draft [m]")
    axes[2].plot(k, history["metacentric_height_m"], "s-", ms=3, lw=1, label="system GM [m]")
    axes[2].legend(fontsize=8)
    for ax in axes[:3]:
        ax.set_xlabel("model evaluation")
        ax.grid(alpha=0.3)
    for label, (z, r) in hulls.items():
        axes[3].plot(np.r_[-r[::-1], r], np.r_[z[::-1], z], label=label)
    axes[3].set_xlabel("radius [m]")
    axes[3].set_ylabel("z [m]")
    axes[3].legend(fontsize=8)
    axes[3].grid(alpha=0.3)
    fig.suptitle(title)
    fig.tight_layout()
    return save_figure(fig, path)
