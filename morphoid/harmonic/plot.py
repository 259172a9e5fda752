"""``decompose --plot``: the kinetic energy of each isotypic subspace over time, and totals.

The paper's layout: one row per part (each subspace, and the floating base when the base
velocity is known) with its absolute kinetic energy [J] over a common time axis, so instants of
near-zero energy stay near zero rather than filling a stacked share; right, the energy of every
part over the window as bars, the cross terms (of either sign) included. Matplotlib with the
Agg canvas (no display); the file is written atomically.
"""

from __future__ import annotations

import io
import textwrap
from pathlib import Path

import numpy as np

from morphoid.errors import MissingPlotDependency, UsageError
from morphoid.harmonic.decompose import HarmonicAnalysis
from morphoid.io.atomic import atomic_write

FORMATS = ("png", "svg")
MAX_BINS = 1000  # time bins of the area plot (long trajectories are averaged per bin)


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


def energy_figure(analysis: HarmonicAnalysis):
    """The matplotlib Figure (Agg canvas), the paper's layout: one row per part, a common time axis.

    Each row draws the part's absolute kinetic energy [J] over time (means per time bin), titled
    by its description; the right column holds the energy of every part over the window [J s]
    (or summed over samples without time stamps), the cross terms included.
    """
    require_matplotlib()
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    labels = [f"{s.index}: {d}" for s, d in zip(analysis.subspaces, analysis.descriptions)]
    parts = [analysis.kinetic_energy[:, k] for k in range(len(labels))]
    if analysis.kinetic_energy_base is not None:
        labels.append("floating base (joints at rest)")
        parts.append(analysis.kinetic_energy_base)
    time, binned = _bins(analysis, np.stack(parts, axis=1))
    totals = [*analysis.integrate(np.stack(parts, axis=1)), float(analysis.integrate(analysis.kinetic_energy_cross))]
    timed = analysis.t is not None or analysis.dt is not None
    rows = len(labels)
    fig = Figure(figsize=(12.0, 1.2 + 1.15 * rows), dpi=100)  # 1.15 in per row
    FigureCanvasAgg(fig)
    grid = fig.add_gridspec(rows, 2, width_ratios=[2.6, 1.0], hspace=0.55, wspace=0.35)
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
        ax.tick_params(labelsize=7)
        ax.set_ylim(0.0, top)  # one scale: a part of round-off energy reads as flat, not as a signal
        if k < rows - 1:
            ax.tick_params(labelbottom=False)
    first.set_xlim(time[0], time[-1] if time[-1] > time[0] else time[0] + 1)
    ax.set_xlabel("time [s]" if timed else "sample")
    bars = fig.add_subplot(grid[:, 1])
    names = [label.split(":")[0] if ":" in label else label for label in labels] + ["cross terms"]
    names = [f"subspace {n}" if n.isdigit() else n for n in names]
    positions = np.arange(len(names))
    bars.barh(positions, totals, color=[*colours, "0.6"])
    bars.set_yticks(positions, [textwrap.fill(n, 18, break_on_hyphens=False) for n in names], fontsize=8)
    bars.invert_yaxis()
    bars.axvline(0.0, color="0.3", lw=0.8)
    bars.set_xlabel("energy over the window [J·s]" if timed else "kinetic energy summed over samples [J]")
    fig.suptitle(f"{analysis.robot}: kinetic energy per isotypic subspace, {analysis.group}, "
                 f"{analysis.samples} samples", fontsize=11)
    height = 1.2 + 1.15 * rows  # [in]
    fig.subplots_adjust(left=0.07, right=0.98, bottom=0.5 / height + 0.04, top=1 - 0.55 / height)
    return fig


def write_energy_plot(analysis: HarmonicAnalysis, path: str | Path) -> Path:
    """Draw :func:`energy_figure` to a PNG or SVG (by the suffix), atomically; return the path."""
    path = check_plot_path(path)
    kind = path.suffix.lower().lstrip(".")
    buffer = io.BytesIO()
    info = {"Software": None} if kind == "png" else {"Date": None, "Creator": None}
    energy_figure(analysis).savefig(buffer, format=kind, metadata=info)
    atomic_write(path, buffer.getvalue())
    return path


def _bins(analysis: HarmonicAnalysis, parts: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(time per bin, mean of each part per bin), at most MAX_BINS bins."""
    n = len(parts)
    if analysis.t is not None:
        time = analysis.t
    else:
        time = np.arange(n) * (analysis.dt if analysis.dt is not None else 1.0)
    bins = min(n, MAX_BINS)
    edges = np.linspace(0, n, bins + 1).astype(int)
    counts = np.diff(edges)[:, None]
    means = np.add.reduceat(parts, edges[:-1], axis=0) / counts
    centres = np.add.reduceat(time, edges[:-1]) / counts[:, 0]
    return centres, means
