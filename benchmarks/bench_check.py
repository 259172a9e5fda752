"""Wall time of checking every bundled robot against its robot_specs/ entry in one call (issue 26).

    python benchmarks/bench_check.py            # both runs below
    python benchmarks/bench_check.py --slowest  # and the slowest robots of a full check, in-process

Two processes, ``morphoid check <all bundled names> --specs robot_specs --format json``: as CI
runs it when nothing changed (every description passes on its record, not identified again)
and with ``--recheck`` (every description identified again). Prints each one's time, the full
check's ratio to its 15 s target, and the unchanged check's time per robot and its ratio to the
full one, measured in this run.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))  # this tree's morphoid, also in-process
TARGET = 15.0  # [s] the full check of every bundled robot


def timed_check(names: list[str], *extra: str) -> tuple[float, dict, int]:
    with tempfile.TemporaryDirectory() as tmp:
        report = Path(tmp) / "check.json"
        start = time.perf_counter()
        done = subprocess.run(
            [sys.executable, "-m", "morphoid", "check", *names, "--specs", str(ROOT / "robot_specs"),
             "--format", "json", "-o", str(report), *extra],
            cwd=ROOT, capture_output=True, text=True)
        wall = time.perf_counter() - start
        document = json.loads(report.read_text()) if report.exists() else {}
    if done.returncode != 0:
        print(f"morphoid check {' '.join(extra)} exited {done.returncode}: {document.get('summary', '')}\n"
              f"{done.stderr[-2000:]}")
    return wall, document, done.returncode


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--slowest", action="store_true", help="time each robot's full check in-process")
    args = parser.parse_args()
    from morphoid.robot.bundled import bundled_robots

    names = sorted(bundled_robots())
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores; {len(names)} bundled robots")
    unchanged, doc_unchanged, _ = timed_check(names)
    full, doc_full, _ = timed_check(names, "--recheck")
    passed = sum(r.get("recorded", False) for r in doc_unchanged.get("results", []))
    print(f"full check (--recheck): {full:.2f} s, target {TARGET:.0f} s, ratio {full / TARGET:.2f} "
          f"({doc_full.get('summary', '?')})")
    print(f"unchanged descriptions: {unchanged:.2f} s, {unchanged / len(names):.3f} s per robot, "
          f"{unchanged / full:.3f} of the full check; {passed} of {len(names)} passed on their record")
    if args.slowest:
        from morphoid.check.gate import check_robot

        times = []
        for name in names:
            t = time.perf_counter()
            check_robot(name, ROOT / "robot_specs" / f"{name}.symmetry.yaml", recheck=True)
            times.append((time.perf_counter() - t, name))
        print(f"    in-process total {sum(t for t, _ in times):.2f} s; slowest: "
              + ", ".join(f"{name} {t:.2f} s" for t, name in sorted(times, reverse=True)[:5]))


if __name__ == "__main__":
    main()
