"""Throughput of ``morphoid decompose`` (the command, whole process) against the Python API, 1e6 samples.

Target (issue 25, item 10): the command decomposes at least ``TARGET`` samples/s, the rate the
Python API was measured at, on 1,000,000 Solo12 samples. In one run, for joint-space q, v and for
the full state with tau:

- API: ``decompose_trajectory`` on the arrays in memory (the file already read);
- CLI: ``python -m morphoid decompose FILE -s SPEC`` as a subprocess, wall time from start to exit:
  interpreter start-up, imports, reading the NPZ, the decomposition and the table. Once piped
  (no progress bar) and once on a pseudo-terminal (stdout and stderr a tty: the progress bar
  counting samples is drawn).

Prints samples/s and the ratios CLI / API and CLI / TARGET; asserts nothing. Run:
``python benchmarks/bench_decompose_cli.py [samples]`` from the repository root.
"""

from __future__ import annotations

import os
import pty
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from bench_decompose import trajectory  # noqa: E402

from morphoid.harmonic.decompose import decompose_trajectory  # noqa: E402
from morphoid.robot.load import load_robot  # noqa: E402
from morphoid.symmetry.group import SymmetryGroup  # noqa: E402

SAMPLES = 1_000_000
TARGET = 128_000  # [samples/s] the Python API's rate the issue quotes
SPEC = ROOT / "robot_specs" / "solo12.symmetry.yaml"


def run_piped(command: list[str]) -> float:
    """Wall time [s] of ``command`` with stdout and stderr piped."""
    start = time.perf_counter()
    done = subprocess.run(command, cwd=ROOT, capture_output=True, text=True)
    elapsed = time.perf_counter() - start
    if done.returncode != 0:
        raise SystemExit(f"{' '.join(command)} failed ({done.returncode}): {done.stderr}")
    return elapsed


def run_on_terminal(command: list[str]) -> tuple[float, bytes]:
    """(wall time [s], what the terminal received) with stdout and stderr on a pseudo-terminal."""
    controller, terminal = pty.openpty()
    received = bytearray()

    def drain():
        while True:
            try:
                chunk = os.read(controller, 65536)
            except OSError:
                return
            if not chunk:
                return
            received.extend(chunk)

    reader = threading.Thread(target=drain, daemon=True)
    reader.start()
    environment = {**os.environ, "COLUMNS": "140"}
    start = time.perf_counter()
    process = subprocess.Popen(command, cwd=ROOT, stdin=subprocess.DEVNULL, stdout=terminal, stderr=terminal,
                               env=environment)
    code = process.wait()
    elapsed = time.perf_counter() - start
    os.close(terminal)
    reader.join(timeout=5)
    os.close(controller)
    if code != 0:
        raise SystemExit(f"{' '.join(command)} failed ({code}): {received.decode(errors='replace')[-2000:]}")
    return elapsed, bytes(received)


def main() -> None:
    n = int(sys.argv[1]) if len(sys.argv) > 1 else SAMPLES
    group = SymmetryGroup.load(SPEC)
    robot = load_robot("solo12")
    data = trajectory(robot, n, np.random.default_rng(0))
    cases: dict[str, dict[str, Any]] = {
        "joint-space q, v": {"q": data["q"][:, 7:], "v": data["v"][:, 6:], "t": data["t"]},
        "full q, v, tau": data,
    }
    print(f"solo12, {group.title}: {n:,} samples; target {TARGET:,} samples/s")
    with tempfile.TemporaryDirectory() as folder:
        for label, arrays in cases.items():
            path = Path(folder) / "traj.npz"
            np.savez(path, **arrays)
            start = time.perf_counter()
            decompose_trajectory(group, robot, **arrays)
            api = n / (time.perf_counter() - start)
            command = [sys.executable, "-m", "morphoid", "decompose", str(path), "-s", str(SPEC)]
            piped = n / run_piped(command)
            elapsed, screen = run_on_terminal(command)
            terminal = n / elapsed
            counted = f"/{n:,} samples".encode() in screen
            print(f"\n{label} ({path.stat().st_size / 2**20:.0f} MiB file):")
            print(f"  API decompose_trajectory (arrays in memory): {api:10,.0f} samples/s")
            print(f"  CLI piped (start-up, read, decompose, table): {piped:10,.0f} samples/s; "
                  f"CLI / API {piped / api:.2f}, CLI / target {piped / TARGET:.2f}")
            print(f"  CLI on a terminal, progress bar drawn:        {terminal:10,.0f} samples/s; "
                  f"CLI / API {terminal / api:.2f}, CLI / target {terminal / TARGET:.2f}; "
                  f"the bar counted samples: {'yes' if counted else 'no'}")


if __name__ == "__main__":
    main()
