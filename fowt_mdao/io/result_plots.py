"""``fowt-mdao plot``: draw the figures of a results folder from its saved files, off the critical path.

A ``run`` folder holds ``summary.json``, ``spectra_<case>.csv`` and, with ``--save-timeseries``,
``timeseries_<case>.csv``; an ``evaluate`` folder ``evaluation.json`` and, with
``--save-timeseries``, ``timeseries_<case>.csv`` with the stress columns.
"""

import json
from collections.abc import Callable
from pathlib import Path

from fowt_mdao.config import InputError
from fowt_mdao.io.plots import TimeSeriesFigure, plot_fatigue_case, plot_psd, plot_raos
from fowt_mdao.io.result_tables import read_columns

LABELS = {
    "surge_m": "surge [m]",
    "heave_m": "heave [m]",
    "pitch_deg": "pitch [deg]",
    "nacelle_acc_ms2": "nacelle acc. [m/s²]",
    "fairlead_tension_kN": "most loaded fairlead\ntension [kN]",
    "tower_base_my_MNm": "tower-base My [MN m]",
    "aero_thrust_kN": "thrust [kN]",
}
PSD_UNITS = {"wave": "m² s/rad", "surge": "m² s/rad", "heave": "m² s/rad", "pitch": "rad² s/rad"}
DOFS = ("surge", "heave", "pitch")


class Written(list):
    """The figures written, in order; ``on_figure(path)`` is called as each one is written (progress, timing)."""

    def __init__(self, on_figure: Callable[[Path], None] | None = None):
        super().__init__()
        self.on_figure = on_figure

    def append(self, path: Path) -> None:
        super().append(path)
        if self.on_figure is not None:
            self.on_figure(path)


def plot_run(folder: Path, on_figure: Callable[[Path], None] | None = None) -> list[Path]:
    """RAO, PSD and (where the time series were saved) time-series figures of a ``run`` results folder."""
    folder = Path(folder)
    summary = json.loads(_required(folder / "summary.json").read_text())
    written, raos, omega, figure = Written(on_figure), {}, None, None
    for cid in summary["cases"]:
        sp = read_columns(_required(folder / f"spectra_{cid}.csv"))
        psds = {k[4:]: v for k, v in sp.items() if k.startswith("psd_")}
        written.append(plot_psd(folder / f"psd_{cid}.png", cid, sp["omega_rad_s"], psds, PSD_UNITS))
        if (folder / f"timeseries_{cid}.csv").is_file():
            ts = read_columns(folder / f"timeseries_{cid}.csv")
            waves = {"wave [m]": ts["wave_elevation_m"]} if "psd_wave" in sp else {}
            shown = waves | {LABELS[k]: ts[k] for k in LABELS if k in ts}
            figure = figure or TimeSeriesFigure()  # one figure, redrawn for each case
            written.append(figure.draw(folder / f"timeseries_{cid}.png", cid, ts["time_s"], shown))
        if "rao_surge_re" in sp:
            omega = sp["omega_rad_s"]
            raos[cid] = {d: sp[f"rao_{d}_re"] + 1j * sp[f"rao_{d}_im"] for d in DOFS}
    if raos:
        written.append(plot_raos(folder / "rao.png", omega, raos))
    return written


def plot_evaluation(
    folder: Path, half_cycles: str | None = None, on_figure: Callable[[Path], None] | None = None
) -> list[Path]:
    """Stress and cycle-count figures of each fatigue case of an ``evaluate`` results folder."""
    from fowt_mdao.adapters.rainflow import rainflow_cycles
    from fowt_mdao.physics.fatigue import cumulative_cycle_curve

    folder = Path(folder)
    result = json.loads(_required(folder / "evaluation.json").read_text())
    rule = half_cycles or result["settings"]["half_cycles"]
    written = Written(on_figure)
    for loc in ("tower_base", "fairlead"):
        for cid in result["fatigue"][loc]["per_case"]:
            path = folder / f"timeseries_{cid}.csv"
            if not path.is_file():
                raise InputError(path, "", str(path), "missing: run evaluate with --save-timeseries (or --plots)")
            ts = read_columns(path)
            stress = ts[f"{loc}_stress_MPa"]
            ranges, counts = rainflow_cycles(stress, rule)
            written.append(
                plot_fatigue_case(
                    folder / f"fatigue_{loc}_{cid}.png",
                    f"{loc.replace('_', ' ')}, case {cid}",
                    ts["time_s"],
                    stress,
                    *cumulative_cycle_curve(ranges, counts),
                )
            )
    return written


def plot_results(folder: Path, on_figure: Callable[[Path], None] | None = None) -> list[Path]:
    """The figures of a ``run`` or ``evaluate`` results folder, whichever it is."""
    folder = Path(folder)
    if (folder / "summary.json").is_file():
        return plot_run(folder, on_figure)
    if (folder / "evaluation.json").is_file():
        return plot_evaluation(folder, on_figure=on_figure)
    raise InputError(folder, "", str(folder), "needs summary.json (fowt-mdao run) or evaluation.json (evaluate)")


def _required(path: Path) -> Path:
    if not path.is_file():
        raise InputError(path, "", str(path), "file not found")
    return path
