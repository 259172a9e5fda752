"""Time the generated ``compute_symmetric_states`` on a batch of 4096 x 235 ANYmal observations.

The module is exported from ``robot_specs/anymal.symmetry.yaml`` with the layout of issue 16
(Isaac Lab's rough-terrain velocity task: 48 proprioceptive values and an 11 x 17 height scan) and
maps the batch by the four elements keeping gravity (|G| = 4). Budget: 5 ms with numpy. Prints the
median and the best of ``--repeats`` calls per dtype with their ratios to the budget, and to the
floor of writing |G| plain copies of the batch (a loaded machine slows both); torch's on CPU if
it is installed. Asserts nothing.
Run: ``python benchmarks/bench_rl_export.py [--envs N]``.
"""

from __future__ import annotations

import argparse
import importlib.util
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from morphoid.rl.export import build_maps  # noqa: E402
from morphoid.rl.isaaclab import write_rl_export  # noqa: E402
from morphoid.rl.layout import load_layout  # noqa: E402
from morphoid.symmetry.group import SymmetryGroup  # noqa: E402

BUDGET_MS = 5.0
LAYOUT = """\
joint_order: [LF_HAA, LH_HAA, RF_HAA, RH_HAA, LF_HFE, LH_HFE, RF_HFE, RH_HFE, LF_KFE, LH_KFE, RF_KFE, RH_KFE]
default_joint_pos: {LF_HFE: 0.4, LH_HFE: -0.4, RF_HFE: 0.4, RH_HFE: -0.4,
                    LF_KFE: -0.8, LH_KFE: 0.8, RF_KFE: -0.8, RH_KFE: 0.8}
groups:
  policy:
    - {term: base_lin_vel, rep: R3}
    - {term: base_ang_vel, rep: R3_pseudo}
    - {term: projected_gravity, rep: R3}
    - {term: velocity_commands, rep: planar_command}
    - {term: joint_pos, rep: Q_js}
    - {term: joint_vel, rep: TqQ_js}
    - {term: actions, rep: TqQ_js}
    - {term: height_scan, rep: grid, shape: [11, 17], axes: [y, x]}
actions: {rep: TqQ_js}
"""


def generated_module(folder: Path):
    spec = ROOT / "robot_specs" / "anymal.symmetry.yaml"
    layout = folder / "layout.yaml"
    layout.write_text(LAYOUT)
    out = folder / "anymal_symmetry.py"
    write_rl_export(build_maps(SymmetryGroup.load(spec), load_layout(layout), spec), out, "isaaclab")
    module_spec = importlib.util.spec_from_file_location("anymal_symmetry", out)
    module = importlib.util.module_from_spec(module_spec)
    module_spec.loader.exec_module(module)
    return module


def timings_ms(call, repeats: int) -> tuple[float, float]:
    """(median, best) of ``repeats`` calls [ms]; on a shared machine the best is the stable one."""
    call()  # warm-up: tables cast to the dtype, pages touched
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        call()
        times.append(time.perf_counter() - start)
    return 1e3 * float(np.median(times)), 1e3 * float(np.min(times))


def report(label: str, median: float, best: float) -> None:
    print(f"{label}: median {median:6.2f} ms (ratio {median / BUDGET_MS:.2f}), best {best:6.2f} ms "
          f"(ratio {best / BUDGET_MS:.2f}) of the {BUDGET_MS:g} ms budget")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--envs", type=int, default=4096)
    parser.add_argument("--repeats", type=int, default=50)
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        module = generated_module(Path(folder))
    group_dim = sum(size for _, size in module.OBS_TERMS["policy"])
    print(f"{args.envs} x {group_dim} observations x |G| = {len(module.ELEMENTS)} ({', '.join(module.ELEMENTS)})")
    for dtype in (np.float32, np.float64):
        obs = np.random.default_rng(0).standard_normal((args.envs, group_dim)).astype(dtype)
        median, best = timings_ms(lambda obs=obs: module.compute_symmetric_states(None, obs=obs), args.repeats)
        report(f"numpy {np.dtype(dtype).name}", median, best)
        # The floor: writing |G| copies of the batch, what any implementation must do (memory bound).
        shape = (len(module.ELEMENTS), *obs.shape)
        floor_median, floor_best = timings_ms(
            lambda obs=obs, shape=shape: np.broadcast_to(obs, shape).copy(), args.repeats)
        print(f"  floor (|G| plain copies): median {floor_median:6.2f} ms, best {floor_best:6.2f} ms; "
              f"ratio to it {median / floor_median:.2f} (median), {best / floor_best:.2f} (best)")
    try:
        import torch
    except ImportError:
        print("torch: not installed (skipped)")
        return
    obs = torch.randn(args.envs, group_dim)
    report("torch float32 (cpu)", *timings_ms(lambda: module.compute_symmetric_states(None, obs=obs), args.repeats))


if __name__ == "__main__":
    main()
