"""Wall time of `morphoid identify` as a whole process, against the issue's budgets.

    python benchmarks/bench_identify.py

Prints, from one run each: the process time for solo12 (budget 1.5 s) and talos_full (budget 3 s),
their ratio to the budget, and what dominates (imports, loading, candidates + joint actions,
verification, closure, writing) measured in-process.
"""

from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from pathlib import Path

BUDGETS = {"solo12": 1.5, "talos_full": 3.0}


def process_time(robot: str) -> float:
    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        subprocess.run([sys.executable, "-m", "morphoid.cli.app", "identify", robot, "-o", str(Path(tmp) / "s.yaml")],
                       check=True, capture_output=True)
        return time.perf_counter() - start


def stages(robot: str) -> dict[str, float]:
    out = {}
    start = time.perf_counter()
    code = ("import time; t=time.perf_counter(); "
            "import morphoid.cli.app, morphoid.symmetry.identify, morphoid.io.spec; print(time.perf_counter()-t)")
    out["imports (fresh process)"] = float(subprocess.run([sys.executable, "-c", code], capture_output=True,
                                                          text=True, check=True).stdout)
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
    for robot, budget in BUDGETS.items():
        wall = process_time(robot)
        print(f"{robot}: whole process {wall:.2f} s, budget {budget:.1f} s, ratio {wall / budget:.2f}")
        for stage, seconds in stages(robot).items():
            print(f"    {stage:45s} {seconds:6.3f} s")


if __name__ == "__main__":
    main()
