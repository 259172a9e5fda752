"""Wall time of `morphoid identify` as a whole process, as a ratio to the import floor (issue 26).

    python benchmarks/bench_identify.py            # 5 pairs per robot
    python benchmarks/bench_identify.py --pairs 9 --stages

The floor is ``python -c 'import pinocchio, numpy, yaml, rich, typer'``: what any Python CLI on
these libraries pays before doing anything. Each pair runs the floor then the command, back to
back, so that a shared, loaded machine slows both alike; the median ratio of the pairs is compared
with the target (solo12 2x, talos_full 3x). Bytecode is cached in a temporary folder (as for an
installed package; this tree may run with PYTHONDONTWRITEBYTECODE) after one warm-up run of each.
``--stages`` adds an in-process breakdown: imports, loading, candidates + joint actions,
verification samples, the whole identification, writing.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))  # this tree's morphoid, also in-process (--stages)
TARGETS = {"solo12": 2.0, "talos_full": 3.0}  # process time / import floor
FLOOR = "import pinocchio, numpy, yaml, rich, typer"


def _run(argv: list[str], env: dict) -> float:
    start = time.perf_counter()
    subprocess.run(argv, check=True, capture_output=True, env=env, cwd=ROOT)  # ROOT: this tree's morphoid
    return time.perf_counter() - start


def pairs(robot: str, n: int, env: dict) -> tuple[list[float], list[float]]:
    """``n`` (floor, identify) process times, back to back, after one warm-up of each."""
    with tempfile.TemporaryDirectory() as tmp:
        identify = [sys.executable, "-m", "morphoid", "identify", robot, "-o", str(Path(tmp) / "s.yaml")]
        floor = [sys.executable, "-c", FLOOR]
        _run(floor, env), _run(identify, env)
        out = [(_run(floor, env), _run(identify, env)) for _ in range(n)]
    return [f for f, _ in out], [c for _, c in out]


def stages(robot: str) -> dict[str, float]:
    out = {}
    start = time.perf_counter()
    code = ("import time; t=time.perf_counter(); "
            "import morphoid.cli.app, morphoid.symmetry.identify, morphoid.io.spec; print(time.perf_counter()-t)")
    out["imports (fresh process)"] = float(subprocess.run([sys.executable, "-c", code], capture_output=True,
                                                          text=True, check=True, cwd=ROOT).stdout)
    from morphoid.robot.kinematics import length_scale, pose
    from morphoid.robot.load import load_robot
    from morphoid.symmetry.acceptance import draw_samples
    from morphoid.symmetry.candidates import base_candidates
    from morphoid.symmetry.identify import find_symmetries
    from morphoid.symmetry.joint_action import derive_joint_action

    t = time.perf_counter()
    loaded = load_robot(robot)
    out["load + validate + pinocchio model"] = time.perf_counter() - t
    t = time.perf_counter()
    p0 = pose(loaded, loaded.neutral())
    L = length_scale(loaded, p0)
    candidates = base_candidates(loaded, p0, L)
    for c in candidates:
        derive_joint_action(loaded, c.R, p0, L)
    out[f"candidates + joint actions ({len(candidates)} candidates)"] = time.perf_counter() - t
    t = time.perf_counter()
    draw_samples(loaded, 128, 0)
    out["source samples (128 FK + CRBA)"] = time.perf_counter() - t
    t = time.perf_counter()
    group, _ = find_symmetries(loaded)
    out["find_symmetries total (incl. the above)"] = time.perf_counter() - t
    t = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp:
        group.save(Path(tmp) / "s.yaml")  # NPZ and YAML
    out["write spec"] = time.perf_counter() - t
    out["(elapsed for this breakdown)"] = time.perf_counter() - start
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pairs", type=int, default=5)
    parser.add_argument("--stages", action="store_true", help="add the in-process breakdown")
    args = parser.parse_args()
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    with tempfile.TemporaryDirectory() as cache:
        env = {**os.environ, "PYTHONPYCACHEPREFIX": cache}
        env.pop("PYTHONDONTWRITEBYTECODE", None)
        for robot, target in TARGETS.items():
            floor, wall = pairs(robot, args.pairs, env)
            ratios = [w / f for f, w in zip(floor, wall)]
            ratio = statistics.median(ratios)
            print(f"{robot}: identify / import floor = {ratio:.2f} (median of {args.pairs} pairs, "
                  f"min {min(ratios):.2f}, max {max(ratios):.2f}; target {target:.0f}x: "
                  f"{'met' if ratio <= target else 'NOT met'}); floor {statistics.median(floor):.3f} s, "
                  f"identify {statistics.median(wall):.3f} s")
            if args.stages:
                for stage, seconds in stages(robot).items():
                    print(f"    {stage:45s} {seconds:6.3f} s")


if __name__ == "__main__":
    main()
