"""Time ``decompose_trajectory`` on 1,000,000 Solo12 samples against a per-sample pinocchio loop.

Target (issue 4): at least 5x faster than a Python loop that calls ``pin.computeKineticEnergy``
once per isotypic subspace and sample, with peak memory under 2x the input arrays. The loop runs
on LOOP_SAMPLES samples and is extrapolated linearly (its cost per sample is constant). Two inputs:
joint-space q and v (the paper's experiment), and full q, v with tau (floating base, power too).
Peak memory is tracemalloc's peak during the call (numpy's buffers included), outputs included.
Run: ``python benchmarks/bench_decompose.py [samples]``. Prints ratios from one run.

The guard (issue 26): decompose stays where it is (0.76 us/sample joint space, 1.49 us full state,
23.6x and 11.8x the loop, peak memory < 2x the input, measured on the 2-core machine). The
speed-ups against the loop, measured in the same run (so a loaded machine slows both), must stay
above ``GUARD_SPEEDUP`` (the recorded figures less 15% for noise) and the memory under
``TARGET_MEMORY``; the last line says "guard: held" or names what regressed, and the exit status
is 1 then (for CI; no test times anything).
"""

from __future__ import annotations

import sys
import time
import tracemalloc
from pathlib import Path

import numpy as np
import pinocchio as pin

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from morphoid.harmonic.decompose import decompose_trajectory  # noqa: E402
from morphoid.harmonic.inertia import JointSpaceInertia  # noqa: E402
from morphoid.robot.load import load_robot  # noqa: E402
from morphoid.symmetry.group import SymmetryGroup  # noqa: E402

SAMPLES = 1_000_000
LOOP_SAMPLES = 20_000
TARGET_SPEEDUP = 5.0
TARGET_MEMORY = 2.0  # peak / input bytes
# speed-up over the loop, per input: the figures of issue 26 (23.6x, 11.8x) less 15% for noise
GUARD_SPEEDUP = {"joint-space q, v": 0.85 * 23.6, "full q, v, tau": 0.85 * 11.8}


def trajectory(robot, n: int, rng: np.random.Generator) -> dict[str, np.ndarray]:
    """A trot-like joint motion: sinusoids per joint, phases per leg, plus base motion."""
    t = np.arange(n) * 1e-3
    phase = rng.uniform(0, 2 * np.pi, robot.n_js)
    q = np.zeros((n, robot.model.nq))
    q[:, 2] = 0.3 + 0.02 * np.sin(4 * np.pi * t)
    q[:, 6] = 1.0
    q[:, 7:] = 0.4 * np.sin(2 * np.pi * 1.5 * t[:, None] + phase)
    v = rng.normal(scale=0.1, size=(n, robot.model.nv))
    v[:, 6:] = 0.4 * 3 * np.pi * np.cos(2 * np.pi * 1.5 * t[:, None] + phase)
    tau = rng.normal(size=(n, robot.n_js))
    return {"q": q, "v": v, "tau": tau, "t": t}


def loop(robot, basis, q, v, with_total: bool) -> tuple[float, np.ndarray]:
    """The per-sample baseline: computeKineticEnergy once per subspace (and for the total and base)."""
    model, data = robot.model, robot.model.createData()
    projectors = [basis.projector(k) for k in range(len(basis.subspaces))]
    v0 = robot.v_js_offset()
    out = np.empty((len(q), len(projectors)))
    start = time.perf_counter()
    for s in range(len(q)):
        for k, P in enumerate(projectors):
            v_k = np.zeros(model.nv)
            v_k[v0:] = P @ v[s, v0:]
            out[s, k] = pin.computeKineticEnergy(model, data, q[s], v_k)
        if with_total:
            pin.computeKineticEnergy(model, data, q[s], v[s])
            base = np.zeros(model.nv)
            base[:v0] = v[s, :v0]
            pin.computeKineticEnergy(model, data, q[s], base)
    return (time.perf_counter() - start) / len(q), out


def peak_memory(function) -> tuple[int, object]:
    tracemalloc.start()
    tracemalloc.reset_peak()
    result = function()
    peak = tracemalloc.get_traced_memory()[1]
    tracemalloc.stop()
    return peak, result


def main() -> None:
    n = int(sys.argv[1]) if len(sys.argv) > 1 else SAMPLES
    group = SymmetryGroup.load(ROOT / "robot_specs" / "solo12.symmetry.yaml")
    robot = load_robot("solo12")
    basis = group.rep("TqQ_js").isotypic_decomposition()
    K = len(basis.subspaces)
    data = trajectory(robot, n, np.random.default_rng(0))
    inertia = JointSpaceInertia(robot)
    import os

    # decompose runs on every core and the loop on one: on a loaded machine the ratio drops
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print(f"solo12, {group.title}: {K} subspaces of TqQ_js, {n:,} samples; M_js evaluated by the "
          f"{'exact trigonometric form' if inertia.exact_form else 'batched RNEA'}, the base rows by the "
          f"{'trigonometric form' if inertia.base_form else 'batched RNEA'} "
          f"({inertia.threads} thread(s) over chunks, or for the RNEA)")
    cases = {
        "joint-space q, v": ({"q": data["q"][:, 7:], "v": data["v"][:, 6:], "t": data["t"]}, False),
        "full q, v, tau": (data, True),
    }
    regressions = []
    for label, (arrays, full) in cases.items():
        start = time.perf_counter()
        analysis = decompose_trajectory(group, robot, **arrays)
        batched = (time.perf_counter() - start) / n
        m = min(LOOP_SAMPLES, n)
        q_full = data["q"][:m].copy()
        v_full = data["v"][:m].copy()
        if not full:
            v_full[:, :6] = 0.0
        per_subspace, reference = loop(robot, basis, q_full, v_full, with_total=False)
        everything, _ = loop(robot, basis, q_full, v_full, with_total=True) if full else (None, None)
        error = np.abs(analysis.kinetic_energy[:m] - reference).max() / np.abs(reference).max()
        inputs = sum(np.asarray(x).nbytes for x in arrays.values())
        peak, _ = peak_memory(lambda arrays=arrays: decompose_trajectory(group, robot, **arrays))
        print(f"\n{label} ({inputs / 2**20:.0f} MiB of input):")
        print(f"  decompose_trajectory: {batched * n:7.2f} s ({batched * 1e6:.2f} us/sample)")
        print(f"  loop, {K} computeKineticEnergy per sample: {per_subspace * n:7.2f} s extrapolated from "
              f"{m:,} samples ({per_subspace * 1e6:.2f} us/sample); speed-up {per_subspace / batched:.1f}x "
              f"(target {TARGET_SPEEDUP:.0f}x: {per_subspace / batched / TARGET_SPEEDUP:.2f} of it)")
        if everything is not None:
            print(f"  loop with the total and the base too ({K + 2} calls per sample, the same outputs): "
                  f"{everything * n:7.2f} s extrapolated; speed-up {everything / batched:.1f}x")
        print(f"  max relative difference of KE_k from the loop: {error:.1e}")
        print(f"  peak memory during the call {peak / 2**20:.0f} MiB = {peak / inputs:.2f}x the input "
              f"(target < {TARGET_MEMORY:.0f}x; the per-sample outputs are most of it)")
        speedup = per_subspace / batched  # the figures are against the K-call loop
        print(f"  guard: speed-up {speedup:.1f}x over the {K}-call loop, "
              f"{speedup / GUARD_SPEEDUP[label]:.2f} of the floor {GUARD_SPEEDUP[label]:.1f}x; memory "
              f"{peak / inputs / TARGET_MEMORY:.2f} of its ceiling")
        if speedup < GUARD_SPEEDUP[label]:
            regressions.append(f"{label}: {speedup:.1f}x < {GUARD_SPEEDUP[label]:.1f}x the loop")
        if peak / inputs >= TARGET_MEMORY:
            regressions.append(f"{label}: peak memory {peak / inputs:.2f}x the input")
    print("\nguard: " + ("held" if not regressions else "REGRESSED: " + "; ".join(regressions)))
    sys.exit(1 if regressions else 0)


if __name__ == "__main__":
    main()
