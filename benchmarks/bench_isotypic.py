"""Time the isotypic decomposition of a 50-dimensional representation of D4 (order 8).

Budget: 50 ms per decomposition once the group's irreps are computed (they are cached per
Cayley table). Run: ``python benchmarks/bench_isotypic.py``. Prints, does not assert.
"""

from __future__ import annotations

import statistics
import sys
import time
from pathlib import Path

import numpy as np
from scipy.linalg import block_diag
from scipy.stats import ortho_group

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from morphoid.algebra.finite_group import FiniteGroup, real_irreps  # noqa: E402
from morphoid.algebra.isotypic import isotypic_decomposition, validate_decomposition  # noqa: E402

BUDGET_S = 0.050
REPEATS = 30


def dihedral_square() -> FiniteGroup:
    """D4 as the 8 symmetries of a square, rotations first."""
    rotations = [
        np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
        for a in np.arange(4) * np.pi / 2
    ]
    mats = rotations + [r @ np.diag([1.0, -1.0]) for r in rotations]
    return FiniteGroup.from_matrices(np.round(mats, 12))


def signed_permutation_rep(group: FiniteGroup) -> np.ndarray:
    """Six regular representations (48 dims) plus two sign representations: 50 dims."""
    regular = np.zeros((8, 8, 8))
    for g in range(8):
        regular[g, group.cayley[g], np.arange(8)] = 1.0
    sign = real_irreps(group)[1].character
    return np.array([block_diag(*[regular[g]] * 6, sign[g], sign[g]) for g in range(8)])


def timed(function, *args) -> tuple[float, object]:
    start = time.perf_counter()
    result = function(*args)
    return time.perf_counter() - start, result


def main() -> None:
    group_time, group = timed(dihedral_square)
    irreps_time, _ = timed(real_irreps, group)
    sparse = signed_permutation_rep(group)
    q = ortho_group.rvs(50, random_state=np.random.default_rng(0))
    dense = q @ sparse @ q.T
    print(
        f"group from matrices: {group_time * 1e3:7.2f} ms;  real irreps (first call): "
        f"{irreps_time * 1e3:7.2f} ms"
    )
    for label, rep in (("signed permutations", sparse), ("conjugated by random Q", dense)):
        times = []
        for _ in range(REPEATS):
            elapsed, basis = timed(isotypic_decomposition, group, rep)
            times.append(elapsed)
        worst = max(validate_decomposition(group, rep, basis).values())
        median = statistics.median(times)
        print(
            f"D4 (order 8), d=50, {label:23s}: median {median * 1e3:6.2f} ms, max "
            f"{max(times) * 1e3:6.2f} ms over {REPEATS} runs; {median / BUDGET_S:5.1%} of the "
            f"{BUDGET_S * 1e3:.0f} ms budget; worst validation residual {worst:.1e}"
        )


if __name__ == "__main__":
    main()
