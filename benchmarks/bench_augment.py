"""Stream the augmentation of 10^6 samples x 60 dimensions by Solo12's group (order 8) into an NPZ.

Budget: 100 MB/s of output written, with peak memory bounded by the chunk (not by |G| N d).
The dataset is a proprioceptive one: q_js, v_js, tau, feet_pos (12 each), base velocities (3 + 3),
contact (4) and two invariant scalars. Peak memory is what tracemalloc sees numpy allocate during
the run, the input aside. Run: ``python benchmarks/bench_augment.py [--samples N] [--dtype
float32] [--dir DIR]``. Prints, does not assert.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from morphoid.augmentation import _blocks, plan_augmentation, write_augmented  # noqa: E402
from morphoid.symmetry.group import SymmetryGroup  # noqa: E402

BUDGET_MB_S = 100.0
FIELDS = {"scalars": "invariant"}
DIMS = {"q_js": 12, "v_js": 12, "tau": 12, "feet_pos": 12, "base_lin_vel": 3, "base_ang_vel": 3, "contact": 4,
        "scalars": 2}


def dataset(n: int, dtype) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(0)
    return {name: rng.standard_normal((n, d)).astype(dtype, copy=False) for name, d in DIMS.items()}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--samples", type=int, default=10**6)
    parser.add_argument("--dtype", default="float64", choices=["float64", "float32"])
    parser.add_argument("--chunk", type=int, default=None, help="samples per block [default: auto]")
    parser.add_argument("--dir", type=Path, default=None, help="where to write the (deleted) output")
    args = parser.parse_args()

    group = SymmetryGroup.load(ROOT / "robot_specs" / "solo12.symmetry.yaml")
    arrays = dataset(args.samples, np.dtype(args.dtype))
    input_bytes = sum(a.nbytes for a in arrays.values())
    plan = plan_augmentation(arrays, group, FIELDS)
    output_bytes = plan.output_bytes
    print(f"{args.samples} samples x {sum(DIMS.values())} dims ({args.dtype}) x {group.order} elements: "
          f"input {input_bytes / 1e6:.0f} MB, output {output_bytes / 1e6:.0f} MB")

    start = time.perf_counter()
    for action in plan.fields:
        for _ in _blocks(plan, action, arrays[action.name], args.chunk):
            pass
    transform_s = time.perf_counter() - start
    print(f"transform only:   {transform_s:6.2f} s  {output_bytes / 1e6 / transform_s:8.0f} MB/s")

    with tempfile.TemporaryDirectory(dir=args.dir) as folder:
        path = Path(folder) / "augmented.npz"
        tracemalloc.start()
        start = time.perf_counter()
        write_augmented(path, arrays, group, FIELDS, chunk=args.chunk)
        write_s = time.perf_counter() - start
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        size = path.stat().st_size
    rate = output_bytes / 1e6 / write_s
    print(f"streamed to NPZ:  {write_s:6.2f} s  {rate:8.0f} MB/s  ({rate / BUDGET_MB_S:.1f}x the "
          f"{BUDGET_MB_S:.0f} MB/s budget; file {size / 1e6:.0f} MB)")
    print(f"peak memory:      {peak / 1e6:6.1f} MB = {peak / output_bytes:.4f} x output, "
          f"{peak / input_bytes:.3f} x input")


if __name__ == "__main__":
    main()
