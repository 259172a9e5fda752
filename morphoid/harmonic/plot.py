"""``decompose --plot``: the kinetic energy share of each isotypic subspace over time, and totals.

Left, a stacked area: per time bin, each part's share of the sum of the non-negative parts
(subspaces, and the floating base when the base velocity is known); the cross terms, of either
sign, are left out of the area and shown as a bar. Right, the time-integrated energy of every part
as bars, labelled with the mode descriptions. Matplotlib with the Agg canvas (no display); the
file is written atomically.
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
LABEL_WIDTH = 34  # characters per line of a legend entry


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
    """The matplotlib Figure (Agg canvas): stacked shares over time and integrated totals."""
    require_matplotlib()
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    labels = [f"{s.index}: {d}" for s, d in zip(analysis.subspaces, analysis.descriptions)]
    parts = [analysis.kinetic_energy[:, k] for k in range(len(labels))]
    if analysis.kinetic_energy_base is not None:
        labels.append("floating base (joints at rest)")
        parts.append(analysis.kinetic_energy_base)
    time, binned = _bins(analysis, np.stack(parts, axis=1))
    sums = binned.sum(axis=1, keepdims=True)
    shares = np.divide(binned, sums, out=np.zeros_like(binned), where=sums > 0)
    totals = [*analysis.integrate(np.stack(parts, axis=1)), float(analysis.integrate(analysis.kinetic_energy_cross))]

    fig = Figure(figsize=(12.0, 4.8), dpi=100)
    FigureCanvasAgg(fig)
    area, bars = fig.subplots(1, 2, gridspec_kw={"width_ratios": [2.2, 1.0]})
    colours = [f"C{k % 10}" for k in range(len(labels))]
    wrapped = [textwrap.fill(label, LABEL_WIDTH) for label in labels]
    area.stackplot(time, shares.T, labels=wrapped, colors=colours, alpha=0.85)
    area.set_ylim(0.0, 1.0)
    area.set_xlim(time[0], time[-1] if time[-1] > time[0] else time[0] + 1)
    area.set_xlabel("time [s]" if analysis.t is not None or analysis.dt is not None else "sample")
    area.set_ylabel("share of kinetic energy (cross terms excluded)")
    area.legend(loc="upper left", bbox_to_anchor=(0.0, -0.14), ncol=min(3, len(labels)), fontsize=8,
                frameon=False)
    unit = "J s" if analysis.t is not None or analysis.dt is not None else "J, summed"
    names = [*wrapped, "cross terms"]
    positions = np.arange(len(names))
    bars.barh(positions, totals, color=[*colours, "0.6"])
    bars.set_yticks(positions, [textwrap.fill(n, 24) for n in names], fontsize=7)
    bars.invert_yaxis()
    bars.axvline(0.0, color="0.3", lw=0.8)
    bars.set_xlabel(f"integrated kinetic energy [{unit}]")
    fig.suptitle(f"{analysis.robot}: kinetic energy per isotypic subspace, {analysis.group}, "
                 f"{analysis.samples} samples", fontsize=11)
    fig.subplots_adjust(left=0.06, right=0.98, bottom=0.3, top=0.9, wspace=0.45)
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
