"""Wall time of checking every bundled robot against its robot_specs/ entry in one call.

    python benchmarks/bench_check.py

One process, ``morphoid check <all 64 names> --specs robot_specs --format json`` (budget 30 s),
prints its time and the ratio to the budget, then the slowest robots measured in-process.
"""

from __future__ import annotations

import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
BUDGET = 30.0  # [s]


def main() -> None:
    from morphoid.robot.bundled import bundled_robots

    names = sorted(bundled_robots())
    with tempfile.TemporaryDirectory() as tmp:
        report = Path(tmp) / "check.json"
        start = time.perf_counter()
        done = subprocess.run(
            [sys.executable, "-m", "morphoid.cli.app", "check", *names, "--specs", str(ROOT / "robot_specs"),
             "--format", "json", "-o", str(report)],
            cwd=ROOT, capture_output=True, text=True)
        wall = time.perf_counter() - start
        document = json.loads(report.read_text()) if report.exists() else {}
    if done.returncode != 0:
        print(f"morphoid check exited {done.returncode}: {document.get('summary', '')}\n{done.stderr}")
    print(f"check {len(names)} bundled robots against robot_specs/ in one call: {wall:.2f} s, "
          f"budget {BUDGET:.0f} s, ratio {wall / BUDGET:.2f} ({document.get('summary', '?')})")

    from morphoid.check.gate import check_robot

    times = []
    for name in names:
        t = time.perf_counter()
        check_robot(name, ROOT / "robot_specs" / f"{name}.symmetry.yaml")
        times.append((time.perf_counter() - t, name))
    print(f"    in-process total {sum(t for t, _ in times):.2f} s; slowest: "
          + ", ".join(f"{name} {t:.2f} s" for t, name in sorted(times, reverse=True)[:5]))


if __name__ == "__main__":
    main()
