"""The arrays that ``decompose``'s plots draw, prepared apart from matplotlib (and tested so).

A recording of 10^4..10^6 samples is drawn on at most ``bins`` time bins of equal sample count.

- Energy rows: each part's absolute kinetic energy [J], its mean per bin.
- Share row: the share of subspace k in the subspaces' energy ``E(i) = sum_k KE_k(i)`` (which
  stacks to 1; the base and the cross terms are in the rows and bars, not here), smoothed over a
  centred window of ``smooth`` seconds (samples without time stamps) as a ratio of sums,

      share_k(i) = sum_{j in W(i), j kept} KE_k(j) / sum_{j in W(i), j kept} E(j),

  so an instant's weight is its energy; instants with ``E(i) < mask * energy_scale`` are
  masked (NaN, drawn as gaps) and left out of every sum: at rest the per-sample share is the
  ratio of round-off and would otherwise fill the row. ``energy_scale`` is the recording's
  mean of ``E`` (:attr:`HarmonicAnalysis.energy_scale`), kept by a time window.
- Trajectory rows: the isotypic coordinates ``q_iso^(k) = T_k (q_js - q*)`` and
  ``v_iso^(k) = T_k v_js`` of each subspace, their mean per bin and the bin's min and max (an
  envelope where a bin holds several samples).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from morphoid.harmonic.decompose import HarmonicAnalysis
from morphoid.harmonic.window import sample_times

MAX_BINS = 1000  # time bins drawn; longer recordings are reduced per bin
MASK_FRACTION = 1e-2  # instants whose subspace energy is below 1% of the recording's mean are masked
SMOOTH_FRACTION = 1 / 200  # default smoothing window: 1/200 of the plotted span


@dataclass(frozen=True, eq=False)
class EnergySeries:
    """What the energy figure draws (B bins, P parts = K subspaces and the base if known).

    ``energy`` (B, P) [J] bin means; ``totals`` (P + 1,) each part's energy over the window and the
    cross terms' [J s] (``dt`` or ``t``), else summed over samples [J]; ``share`` (B, K), NaN
    where every sample of the bin is masked. ``smooth`` [s or samples] (0: per sample) spans
    ``smooth_samples`` samples (median over the recording); ``mask_threshold`` [J], ``mask`` times
    the recording's energy scale; ``masked`` counts the masked instants.
    """

    time: np.ndarray
    time_label: str
    labels: tuple[str, ...]
    energy: np.ndarray
    totals: np.ndarray
    share: np.ndarray
    smooth: float
    smooth_samples: int
    mask_threshold: float
    masked: int
    samples: int
    mask: float = MASK_FRACTION  # mask_threshold / the recording's energy scale


@dataclass(frozen=True, eq=False)
class TrajectorySeries:
    """What the trajectory figure draws: per subspace k, (B, dim_k) arrays of its coordinates.

    ``q_mean[k]``, ``q_low[k]``, ``q_high[k]`` the bin means, minima and maxima of ``q_iso^(k)``
    [rad, m]; the same for ``v`` [rad/s, m/s]. ``per_bin`` samples per bin (1: no envelope).
    """

    time: np.ndarray
    time_label: str
    labels: tuple[str, ...]
    q_mean: tuple[np.ndarray, ...]
    q_low: tuple[np.ndarray, ...]
    q_high: tuple[np.ndarray, ...]
    v_mean: tuple[np.ndarray, ...]
    v_low: tuple[np.ndarray, ...]
    v_high: tuple[np.ndarray, ...]
    per_bin: int


def energy_series(analysis: HarmonicAnalysis, smooth: float | None = None, mask: float = MASK_FRACTION,
                  bins: int = MAX_BINS) -> EnergySeries:
    """The energy rows, bars and smoothed, masked share of ``analysis`` (see the module).

    ``smooth`` [s, or samples without time stamps]: None for ``SMOOTH_FRACTION`` of the span, 0
    for the per-sample share. ``mask``: the fraction of the recording's energy scale below
    which an instant is masked (0 masks only instants of no energy at all).
    """
    labels = [f"{s.index}: {d}" for s, d in zip(analysis.subspaces, analysis.descriptions)]
    parts = [analysis.kinetic_energy[:, k] for k in range(len(labels))]
    if analysis.kinetic_energy_base is not None:
        labels.append("floating base (joints at rest)")
        parts.append(analysis.kinetic_energy_base)
    stacked = np.stack(parts, axis=1)
    totals = np.array([*analysis.integrate(stacked), float(analysis.integrate(analysis.kinetic_energy_cross))])
    time, label = sample_times(analysis)
    ke = analysis.kinetic_energy
    energy = ke.sum(axis=1)
    scale = analysis.energy_scale if analysis.energy_scale is not None else float(np.mean(energy))
    threshold = max(float(mask), 0.0) * scale
    kept = energy > threshold if threshold > 0 else energy > 0
    if smooth is None:
        smooth = SMOOTH_FRACTION * float(time[-1] - time[0]) if len(time) > 1 else 0.0
    smooth = max(float(smooth), 0.0)
    share, width = _smoothed_share(time, ke, energy, kept, smooth)
    centres, binned = _reduce(time, stacked, bins, np.add)
    _, share_binned = _reduce(time, share, bins, np.add, nan_mean=True)
    return EnergySeries(time=centres, time_label=label, labels=tuple(labels), energy=binned, totals=totals,
                        share=share_binned, smooth=smooth, smooth_samples=width, mask_threshold=threshold,
                        masked=int(len(kept) - kept.sum()), samples=analysis.samples, mask=max(float(mask), 0.0))


def trajectory_series(analysis: HarmonicAnalysis, bins: int = MAX_BINS) -> TrajectorySeries:
    """Each subspace's isotypic coordinates of q and v over time, reduced to at most ``bins`` bins."""
    time, label = sample_times(analysis)
    out: dict[str, list[np.ndarray]] = {f"{x}_{kind}": [] for x in "qv" for kind in ("mean", "low", "high")}
    for s in analysis.subspaces:
        for x, iso in (("q", analysis.q_iso), ("v", analysis.v_iso)):
            block = iso[:, s.start:s.stop]
            for kind, ufunc in (("mean", np.add), ("low", np.minimum), ("high", np.maximum)):
                out[f"{x}_{kind}"].append(_reduce(time, block, bins, ufunc)[1])
    centres = _reduce(time, time[:, None], bins, np.add)[0]
    labels = tuple(f"{s.index}: {d}" for s, d in zip(analysis.subspaces, analysis.descriptions))
    per_bin = int(np.ceil(analysis.samples / max(1, min(bins, analysis.samples))))
    return TrajectorySeries(time=centres, time_label=label, labels=labels, per_bin=per_bin,
                            **{key: tuple(value) for key, value in out.items()})


def _smoothed_share(time, ke, energy, kept, smooth) -> tuple[np.ndarray, int]:
    """(share (N, K), samples per window): the ratio of window sums over the kept instants."""
    with np.errstate(invalid="ignore", divide="ignore"):
        if smooth == 0:
            share = ke / energy[:, None]
            width = 1
        else:
            lo = np.searchsorted(time, time - smooth / 2, side="left")
            hi = np.searchsorted(time, time + smooth / 2, side="right")
            width = int(np.median(hi - lo))
            weights = np.where(kept, 1.0, 0.0)
            # cumulative sums with a leading zero: the sum over [lo, hi) is C[hi] - C[lo]
            parts = np.zeros((len(ke) + 1, ke.shape[1]))
            np.cumsum(ke * weights[:, None], axis=0, out=parts[1:])
            whole = np.zeros(len(ke) + 1)
            np.cumsum(energy * weights, out=whole[1:])
            share = (parts[hi] - parts[lo]) / (whole[hi] - whole[lo])[:, None]
    share[~kept] = np.nan
    return share, width


def _reduce(time: np.ndarray, x: np.ndarray, bins: int, ufunc, nan_mean: bool = False):
    """(bin centres, ``ufunc`` over each bin of x (N, ...)): the mean for np.add, else min/max."""
    n = len(x)
    count = max(1, min(int(bins), n))
    edges = np.linspace(0, n, count + 1).astype(int)
    counts = np.diff(edges)
    centres = np.add.reduceat(time, edges[:-1]) / counts
    if ufunc is not np.add:
        return centres, ufunc.reduceat(x, edges[:-1], axis=0)
    if not nan_mean:
        return centres, np.add.reduceat(x, edges[:-1], axis=0) / counts[:, None]
    finite = np.isfinite(x)
    sums = np.add.reduceat(np.where(finite, x, 0.0), edges[:-1], axis=0)
    present = np.add.reduceat(finite.astype(float), edges[:-1], axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        return centres, np.where(present > 0, sums / present, np.nan)
