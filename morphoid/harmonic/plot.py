"""``decompose --plot`` and ``--trajectory-plot``: each isotypic subspace's energy and motion over time.

The energy figure, the paper's layout: one row per part (each subspace, and the floating base
when the base velocity is known) with its absolute kinetic energy [J] over a common time axis,
so instants of near-zero energy stay near zero; below them the subspaces' shares, smoothed and
with negligible instants masked; right, the energy of every part over the window as bars, the
cross terms (of either sign) included. The trajectory figure: each subspace's isotypic
coordinates of q and v over time. The arrays drawn come from :mod:`morphoid.harmonic.series`.
Matplotlib with the Agg canvas (no display); files are written atomically.
"""

from __future__ import annotations

import io
import textwrap
from pathlib import Path

import numpy as np

from morphoid.errors import MissingPlotDependency, UsageError
from morphoid.harmonic.decompose import HarmonicAnalysis
from morphoid.harmonic.series import MASK_FRACTION, energy_series, trajectory_series
from morphoid.io.atomic import atomic_write

FORMATS = ("png", "svg")


def require_matplotlib() -> None:
    """Raise MissingPlotDependency now rather than after a long decomposition."""
    try:
        import matplotlib  # noqa: F401
    except ImportError as e:
        raise MissingPlotDependency("the energy plot") from e


def check_plot_path(path: str | Path) -> Path:
    """``path`` if it ends in .png or .svg, else a UsageError."""
    path = Path(path)
    if path.suffix.lower().lstrip(".") not in FORMATS:
        raise UsageError(f"{path}: use a .png or .svg file name")
    return path


def energy_figure(analysis: HarmonicAnalysis, smooth: float | None = None, mask: float = MASK_FRACTION):
    """The matplotlib Figure (Agg canvas), the paper's layout: one row per part, a common time axis.

    Each row draws the part's absolute kinetic energy [J] over time (means per time bin), titled
    by its description; the last row the subspaces' shares of their energy, stacked, smoothed
    over ``smooth`` and masked below ``mask`` of the recording's energy scale
    (:func:`~morphoid.harmonic.series.energy_series`, whose arrays are the ones drawn); the right
    column holds the energy of every part over the window [J s] (or summed over samples without
    time stamps), the cross terms included.
    """
    require_matplotlib()
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    series = energy_series(analysis, smooth, mask)
    time, binned, labels = series.time, series.energy, series.labels
    timed = analysis.t is not None or analysis.dt is not None
    rows = len(labels)
    height = 1.2 + 1.15 * (rows + 1)  # [in], 1.15 in per row and the share row
    fig = Figure(figsize=(12.0, height), dpi=100)
    FigureCanvasAgg(fig)
    grid = fig.add_gridspec(rows + 1, 2, width_ratios=[2.6, 1.0], hspace=0.55, wspace=0.35)
    colours = [f"C{k % 10}" for k in range(rows)]
    top = 1.05 * float(binned.max()) if binned.size and binned.max() > 0 else 1.0
    first = None
    for k, label in enumerate(labels):
        ax = fig.add_subplot(grid[k, 0], sharex=first)
        first = first or ax
        ax.fill_between(time, binned[:, k], color=colours[k], alpha=0.35, lw=0)
        ax.plot(time, binned[:, k], color=colours[k], lw=1.0)
        ax.set_title(textwrap.shorten(label, 110), fontsize=8, loc="left")
        ax.set_ylabel("[J]", fontsize=8)
        ax.tick_params(labelsize=7, labelbottom=False)
        ax.set_ylim(0.0, top)  # one scale: a part of round-off energy reads as flat, not as a signal
    share = fig.add_subplot(grid[rows, 0], sharex=first)
    K = series.share.shape[1]
    share.stackplot(time, series.share.T, colors=colours[:K], alpha=0.8, lw=0)
    share.set_ylim(0.0, 1.0)
    share.set_ylabel("share", fontsize=8)
    share.tick_params(labelsize=7)
    share.set_title(textwrap.fill(_share_title(series, timed), 140), fontsize=8, loc="left")
    first.set_xlim(time[0], time[-1] if time[-1] > time[0] else time[0] + 1)
    share.set_xlabel(series.time_label)
    bars = fig.add_subplot(grid[:, 1])
    names = [label.split(":")[0] if ":" in label else label for label in labels] + ["cross terms"]
    names = [f"subspace {n}" if n.isdigit() else n for n in names]
    positions = np.arange(len(names))
    bars.barh(positions, series.totals, color=[*colours, "0.6"])
    bars.set_yticks(positions, [textwrap.fill(n, 18, break_on_hyphens=False) for n in names], fontsize=8)
    bars.invert_yaxis()
    bars.axvline(0.0, color="0.3", lw=0.8)
    bars.set_xlabel("energy over the window [J·s]" if timed else "kinetic energy summed over samples [J]")
    fig.suptitle(f"{analysis.robot}: kinetic energy per isotypic subspace, {analysis.group}, "
                 f"{_span(analysis, series)}", fontsize=11)
    fig.subplots_adjust(left=0.07, right=0.98, bottom=0.5 / height + 0.04, top=1 - 0.55 / height)
    return fig


def trajectory_figure(analysis: HarmonicAnalysis):
    """The Figure of each subspace's trajectory: q_iso^(k) left, v_iso^(k) right, one row per subspace.

    One line per coordinate of the subspace (its bin means), inside the band of the bin's minima
    and maxima when a bin holds several samples
    (:func:`~morphoid.harmonic.series.trajectory_series`); a common time axis.
    """
    require_matplotlib()
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    series = trajectory_series(analysis)
    rows = len(series.labels)
    height = 1.2 + 1.15 * rows  # [in]
    fig = Figure(figsize=(12.0, height), dpi=100)
    FigureCanvasAgg(fig)
    grid = fig.add_gridspec(rows, 2, hspace=0.55, wspace=0.18)
    prismatic = bool(analysis.prismatic)
    units = {"q": "[rad, m]" if prismatic else "[rad]", "v": "[rad/s, m/s]" if prismatic else "[rad/s]"}
    first = None
    for k, label in enumerate(series.labels):
        for column, x in enumerate("qv"):
            ax = fig.add_subplot(grid[k, column], sharex=first)
            first = first or ax
            mean, low, high = (getattr(series, f"{x}_{kind}")[k] for kind in ("mean", "low", "high"))
            for c in range(mean.shape[1]):
                colour = f"C{c % 10}"
                if series.per_bin > 1:
                    ax.fill_between(series.time, low[:, c], high[:, c], color=colour, alpha=0.25, lw=0)
                ax.plot(series.time, mean[:, c], color=colour, lw=0.9 if series.per_bin == 1 else 0.5)
            if column == 0:  # the row's title, over both columns
                ax.set_title(textwrap.shorten(label, 170), fontsize=8, loc="left")
            ax.set_ylabel(f"{'q_iso' if x == 'q' else 'v_iso'} {units[x]}", fontsize=8)
            ax.tick_params(labelsize=7, labelbottom=k == rows - 1)
            if k == rows - 1:
                ax.set_xlabel(series.time_label)
    first.set_xlim(series.time[0], series.time[-1] if series.time[-1] > series.time[0] else series.time[0] + 1)
    band = f"; bands: min to max of the {series.per_bin} samples per bin" if series.per_bin > 1 else ""
    fig.suptitle(f"{analysis.robot}: trajectory in each isotypic subspace under {analysis.group}, "
                 f"{_span(analysis, series)}\nleft q_iso = T_k (q_js - q*), right v_iso = T_k v_js, "
                 f"one line per coordinate of the subspace{band}", fontsize=10)
    fig.subplots_adjust(left=0.06, right=0.98, bottom=0.5 / height + 0.04, top=1 - 0.75 / height)
    return fig


def write_energy_plot(analysis: HarmonicAnalysis, path: str | Path, smooth: float | None = None,
                      mask: float = MASK_FRACTION) -> Path:
    """Draw :func:`energy_figure` to a PNG or SVG (by the suffix), atomically; return the path."""
    return _write(energy_figure(analysis, smooth, mask), path)


def write_trajectory_plot(analysis: HarmonicAnalysis, path: str | Path) -> Path:
    """Draw :func:`trajectory_figure` to a PNG or SVG (by the suffix), atomically; return the path."""
    return _write(trajectory_figure(analysis), path)


def _write(figure, path: str | Path) -> Path:
    path = check_plot_path(path)
    kind = path.suffix.lower().lstrip(".")
    buffer = io.BytesIO()
    info = {"Software": None} if kind == "png" else {"Date": None, "Creator": None}
    figure.savefig(buffer, format=kind, metadata=info)
    atomic_write(path, buffer.getvalue())
    return path


def _share_title(series, timed: bool) -> str:
    unit = " s" if timed else " samples"
    smoothing = (f"smoothed over {series.smooth:.3g}{unit} ({series.smooth_samples} samples)" if series.smooth > 0
                 else "per sample, not smoothed")
    masked = 100.0 * series.masked / series.samples if series.samples else 0.0
    return (f"share of each subspace in their kinetic energy sum_k KE_k, {smoothing}; gaps: instants below "
            f"{100 * series.mask:.3g}% of the recording's mean sum_k KE_k ({series.mask_threshold:.3g} J), "
            f"{series.masked} masked ({masked:.1f}%)")


def _span(analysis: HarmonicAnalysis, series) -> str:
    if analysis.window is None:
        return f"{analysis.samples} samples"
    unit = " s" if series.time_label.startswith("time") else ""
    return f"{analysis.samples} samples from {analysis.window[0]:g}{unit} to {analysis.window[1]:g}{unit}"
