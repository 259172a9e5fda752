"""``decompose``'s plots of long recordings: the arrays drawn (``harmonic.series``), the time window.

The recording is 12,000 Solo12 samples at 1 kHz (the issue's "10k+"): 4 s of motion, 4 s at rest
(joint velocities exactly zero), 4 s of motion, each moving stretch inside one isotypic subspace
(the first, then the second), so what every plotted array must hold is known without the code:
shares 1 and 0 while moving, gaps at rest, the windowed rows equal to the full analysis' rows.
Checked are the figures' data (lines, collections), never pixels.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from typer.testing import CliRunner

from morphoid.cli.app import app
from morphoid.errors import DataError
from morphoid.harmonic.decompose import decompose_trajectory
from morphoid.harmonic.series import MASK_FRACTION, energy_series, trajectory_series
from morphoid.harmonic.window import sample_times, time_window

N, DT = 12_000, 1e-3  # samples, [s]
MOVING = (slice(0, 4000), slice(8000, 12_000))  # the rest is samples 4000..7999
EXACT = 1e-12  # relative: what is exact up to rounding
SHARE_TOL = 1e-9  # a velocity inside one subspace puts all of the energy there


@pytest.fixture(scope="module")
def recording(solo12_group):
    """(group, robot, q, v, analysis): moving in subspace 0, at rest, moving in subspace 1."""
    group = solo12_group
    robot = group.pinocchio_robot
    basis = group.rep("TqQ_js").isotypic_decomposition()
    t = np.arange(N) * DT
    v = np.zeros((N, robot.n_js))
    for k, rows in enumerate(MOVING):
        s = basis.subspaces[k]
        phases = np.arange(s.dim)[None, :]
        coordinates = np.sin(2 * np.pi * 2.0 * t[rows, None] + phases)  # [rad/s], 2 Hz
        v[rows] = coordinates @ basis.T[s.start:s.stop]
    q = np.cumsum(v, axis=0) * DT  # [rad] about zero, so the motion is what v says
    analysis = decompose_trajectory(group, robot, q, v, dt=DT)
    return group, robot, q, v, analysis


def test_share_is_masked_at_rest_and_one_where_a_single_subspace_moves(recording):
    *_, analysis = recording
    series = energy_series(analysis, smooth=0.05)
    assert series.samples == N and len(series.time) == 1000  # 12 samples per bin
    rest = (series.time > 4.0 + 0.05) & (series.time < 8.0 - 0.05)
    assert np.isnan(series.share[rest]).all()  # gaps, not 100% of round-off
    first = series.time < 3.9
    second = series.time > 8.1
    moving = np.isfinite(series.share[:, 0])
    # the 2 Hz sinusoids cross zero in every coordinate together only where sin vanishes in all: never
    assert moving[first].all() and moving[second].all()
    assert np.abs(series.share[first, 0] - 1).max() < SHARE_TOL
    assert np.abs(series.share[second, 1] - 1).max() < SHARE_TOL
    finite = np.isfinite(series.share).all(axis=1)
    assert np.abs(series.share[finite].sum(axis=1) - 1).max() < SHARE_TOL  # stacks to 1
    energy = analysis.kinetic_energy.sum(axis=1)
    assert series.mask_threshold == pytest.approx(MASK_FRACTION * energy.mean(), rel=EXACT)
    assert series.masked == int((energy <= series.mask_threshold).sum())
    assert 4000 <= series.masked < 4000 + 200  # the rest, and a few instants of slow motion at its edges
    assert series.smooth_samples == 51  # 0.05 s at 1 kHz, both ends included


def test_smoothed_share_is_the_ratio_of_window_sums(recording):
    """Oracle: the definition, summed sample by sample at a few instants (not the cumulative sums)."""
    *_, analysis = recording
    smooth = 0.2
    time, _ = sample_times(analysis)
    ke = analysis.kinetic_energy
    energy = ke.sum(axis=1)
    kept = energy > MASK_FRACTION * energy.mean()
    series = energy_series(analysis, smooth=smooth, bins=N)  # one sample per bin: the per-sample share
    for i in (50, 3950, 3999, 8001, 8100, 11_990):
        window = (np.abs(time - time[i]) <= smooth / 2 + EXACT) & kept
        expected = ke[window].sum(axis=0) / energy[window].sum()
        assert np.abs(series.share[i] - expected).max() < 1e-9, i
    # around the switch at rest: smoothing never carries one stretch's share into the other's gap
    assert np.isnan(series.share[~kept]).all()


def test_energy_figure_draws_the_series(recording):
    pytest.importorskip("matplotlib")
    from matplotlib.collections import PolyCollection

    from morphoid.harmonic.plot import energy_figure

    *_, analysis = recording
    series = energy_series(analysis, smooth=0.05, mask=0.02)
    figure = energy_figure(analysis, smooth=0.05, mask=0.02)
    rows, share, bars = figure.axes[:-2], figure.axes[-2], figure.axes[-1]
    assert len(rows) == len(analysis.subspaces)  # joint-space input: no base row
    for k, ax in enumerate(rows):
        assert np.array_equal(ax.lines[0].get_xdata(), series.time)
        assert np.array_equal(ax.lines[0].get_ydata(), series.energy[:, k])
    layers = [c for c in share.collections if isinstance(c, PolyCollection)]
    assert len(layers) == len(analysis.subspaces)  # one stacked layer per subspace
    title = share.get_title(loc="left")
    assert "smoothed over 0.05 s (51 samples)" in title and f"{series.masked} masked" in title
    assert "below 2% of the recording's mean sum_k KE_k" in " ".join(title.split())
    assert [p.get_width() for p in bars.patches] == pytest.approx(list(series.totals), rel=EXACT)


def test_trajectory_series_and_figure_are_the_subspace_coordinates(recording):
    pytest.importorskip("matplotlib")
    from morphoid.harmonic.plot import trajectory_figure

    *_, analysis = recording
    series = trajectory_series(analysis, bins=1000)
    assert series.per_bin == 12
    for k, s in enumerate(analysis.subspaces):
        for x, iso in (("q", analysis.q_iso), ("v", analysis.v_iso)):
            blocks = iso[:, s.start:s.stop].reshape(1000, 12, s.dim)  # 12 samples per bin, in order
            assert np.allclose(getattr(series, f"{x}_mean")[k], blocks.mean(axis=1), rtol=EXACT, atol=EXACT)
            assert np.array_equal(getattr(series, f"{x}_low")[k], blocks.min(axis=1))
            assert np.array_equal(getattr(series, f"{x}_high")[k], blocks.max(axis=1))
    # subspace 2 and 3 never move: their coordinates stay at zero
    assert np.abs(series.v_high[2]).max() < EXACT and np.abs(series.v_low[3]).max() < EXACT
    figure = trajectory_figure(analysis)
    axes = figure.axes
    assert len(axes) == 2 * len(analysis.subspaces)  # q and v, one row per subspace
    for k, s in enumerate(analysis.subspaces):
        q_ax, v_ax = axes[2 * k], axes[2 * k + 1]
        assert len(q_ax.lines) == len(v_ax.lines) == s.dim  # one line per coordinate
        assert np.array_equal(v_ax.lines[0].get_ydata(), series.v_mean[k][:, 0])
        assert q_ax.get_title(loc="left").startswith(f"{s.index}: ")
        assert q_ax.get_ylabel() == "q_iso [rad]" and v_ax.get_ylabel() == "v_iso [rad/s]"


def test_time_window_keeps_the_rows_and_the_recordings_energy_scale(recording):
    *_, analysis = recording
    window = time_window(analysis, 7.5, 9.0)
    rows = slice(7500, 9001)  # t = i dt, both ends included
    assert window.samples == 1501 and window.first_sample == 7500 and window.window == (7.5, 9.0)
    for name in ("q_iso", "v_iso", "kinetic_energy", "kinetic_energy_total", "kinetic_energy_cross"):
        assert np.array_equal(getattr(window, name), getattr(analysis, name)[rows]), name
    time, label = sample_times(window)
    assert label == "time [s]" and np.allclose(time, np.arange(7500, 9001) * DT, rtol=EXACT, atol=0)
    assert window.energy_scale == analysis.energy_scale  # masking does not depend on the window
    mostly_rest = energy_series(window)
    assert mostly_rest.mask_threshold == energy_series(analysis).mask_threshold
    summary = window.summary()
    assert summary["samples"] == 1501 and summary["window"] == {
        "start": 7.5, "stop": 9.0, "first_sample": 7500, "unit": "s"}
    assert window.arrays()["first_sample"] == 7500
    assert time_window(analysis) is analysis
    assert time_window(window, 8.0).first_sample == 8000  # a window of a window counts in the recording
    with pytest.raises(DataError, match="holds no sample.*spans 0 s to 11.999 s"):
        time_window(analysis, 20.0)
    with pytest.raises(DataError, match="ends .* before it starts"):
        time_window(analysis, 2.0, 1.0)


def test_cli_window_smoothing_mask_and_trajectory_plot(recording, tmp_path):
    pytest.importorskip("matplotlib")
    group, robot, q, v, analysis = recording
    traj = tmp_path / "long.npz"
    np.savez(traj, q=q, v=v, dt=DT)
    spec = tmp_path / "solo12.yaml"
    group.save(spec)
    energy, trajectory = tmp_path / "energy.png", tmp_path / "trajectory.svg"
    result = CliRunner().invoke(app, [
        "decompose", str(traj), "-s", str(spec), "--t0", "3", "--t1", "9.5", "--smooth", "0.1", "--mask", "0.05",
        "--plot", str(energy), "--trajectory-plot", str(trajectory), "--format", "json"])
    assert result.exit_code == 0, result.output
    summary = json.loads(result.stdout)
    assert summary["samples"] == 6501 and summary["window"]["first_sample"] == 3000
    expected = time_window(analysis, 3.0, 9.5)
    assert summary["total_kinetic_energy"] == pytest.approx(float(expected.integrate(expected.kinetic_energy_total)),
                                                            rel=1e-9)
    assert energy.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert trajectory.read_text().lstrip().startswith("<?xml")
    result = CliRunner().invoke(app, ["decompose", str(traj), "-s", str(spec), "--t0", "3", "--t1", "2"])
    assert result.exit_code == 2 and "--t1 2 is before --t0 3" in result.stderr


def test_integrals_over_a_window_are_the_trapezoid_rule(recording):
    """Oracle: np.trapezoid over the stamps, uneven ones included, for the recording and a window."""
    group, robot, q, v, _ = recording
    rng = np.random.default_rng(4)
    t = np.cumsum(rng.uniform(0.5 * DT, 1.5 * DT, N))  # [s] uneven steps
    analysis = decompose_trajectory(group, robot, q, v, t=t)
    for part in (analysis, time_window(analysis, t[2000], t[9000])):
        for x in (part.kinetic_energy, part.kinetic_energy_total):
            expected = np.trapezoid(x, part.t, axis=0)
            assert np.allclose(part.integrate(x), expected, rtol=1e-12, atol=0)
    single = time_window(analysis, t[5], t[5])
    assert single.samples == 1 and not single.integrate(single.kinetic_energy).any()
