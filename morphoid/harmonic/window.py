"""A time window of a harmonic analysis: the samples with ``t0 <= time <= t1``.

The time of sample i is the recording's own stamp ``t[i]`` [s], else ``i dt`` [s] counted from
the recording's first sample, else the sample index itself. A window keeps every per-sample
array of those samples and the recording's energy scale (the mean of sum_k KE_k over the
whole recording, :attr:`HarmonicAnalysis.energy_scale`), so what is masked as negligible in a
plot does not depend on the window chosen.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from morphoid.errors import DataError
from morphoid.harmonic.decompose import HarmonicAnalysis

PER_SAMPLE = ("q_iso", "v_iso", "tau_iso", "momentum_iso", "kinetic_energy", "kinetic_energy_base",
              "kinetic_energy_cross", "kinetic_energy_total", "power", "power_base", "kinetic_energy_joints", "t")


def sample_times(analysis: HarmonicAnalysis) -> tuple[np.ndarray, str]:
    """(time of every sample, its axis label): ``t`` [s], ``(first_sample + i) dt`` [s], or the index."""
    if analysis.t is not None:
        return np.asarray(analysis.t, dtype=float), "time [s]"
    index = analysis.first_sample + np.arange(analysis.samples, dtype=float)
    if analysis.dt is not None:
        return index * analysis.dt, "time [s]"
    return index, "sample"


def time_window(analysis: HarmonicAnalysis, t0: float | None = None, t1: float | None = None) -> HarmonicAnalysis:
    """The analysis restricted to the samples whose :func:`sample_times` lie in ``[t0, t1]``.

    ``None`` leaves that side open; with neither the analysis is returned as it is. Raises
    DataError when the window holds no sample, with the recording's span.
    """
    if t0 is None and t1 is None:
        return analysis
    time, label = sample_times(analysis)
    unit = " s" if label.startswith("time") else ""
    if t0 is not None and t1 is not None and t1 < t0:
        raise DataError(f"the window ends (t1 = {t1:g}{unit}) before it starts (t0 = {t0:g}{unit})")
    inside = np.ones(len(time), dtype=bool)
    if t0 is not None:
        inside &= time >= t0
    if t1 is not None:
        inside &= time <= t1
    chosen = np.flatnonzero(inside)
    if len(chosen) == 0:
        span = f"{time[0]:g}{unit} to {time[-1]:g}{unit}" if len(time) else "no sample"
        start, end = ("the start" if t0 is None else f"{t0:g}{unit}"), ("the end" if t1 is None else f"{t1:g}{unit}")
        raise DataError(f"the window from {start} to {end} holds no sample of "
                        f"{analysis.robot}'s recording, which spans {span}")
    # the samples inside are contiguous (times increase), so a slice keeps views, not copies
    rows = slice(int(chosen[0]), int(chosen[-1]) + 1)
    sliced = {name: getattr(analysis, name)[rows] for name in PER_SAMPLE if getattr(analysis, name) is not None}
    return dataclasses.replace(
        analysis, **sliced, first_sample=analysis.first_sample + rows.start,
        energy_scale=analysis.energy_scale, window=(float(time[rows.start]), float(time[rows.stop - 1])),
        notes=(*analysis.notes, f"window: samples {analysis.first_sample + rows.start} to "
                                f"{analysis.first_sample + rows.stop - 1} of the recording "
                                f"({time[rows.start]:g}{unit} to {time[rows.stop - 1]:g}{unit})"),
    )

