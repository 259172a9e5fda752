"""Optimal assignment (the Hungarian algorithm), small and dependency-free.

Identification pairs a handful of anchors or joints at a time; importing scipy.optimize for that
would cost more than the whole identification of a quadruped (0.3 s of a 1.5 s budget).
"""

from __future__ import annotations

import numpy as np

SMALL = 8  # columns up to which the loop runs on Python floats: numpy's call overhead dominates there


def linear_sum_assignment(cost: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(rows, cols) minimising cost[rows, cols].sum(); same contract as scipy's for n <= m."""
    cost = np.asarray(cost, dtype=float)
    transposed = cost.shape[0] > cost.shape[1]
    if transposed:
        cost = cost.T
    n, m = cost.shape
    if n == 0:
        return np.zeros(0, dtype=int), np.zeros(0, dtype=int)
    if m <= SMALL:
        cols = np.array(_small(cost.tolist(), n, m), dtype=int)
        rows = np.arange(n)
        if transposed:
            order = np.argsort(cols)
            return cols[order], rows[order]
        return rows, cols
    # Shortest augmenting paths with potentials (Jonker-Volgenant form), 1-based sentinels.
    u, v = np.zeros(n + 1), np.zeros(m + 1)
    match = np.zeros(m + 1, dtype=int)  # match[j] = row assigned to column j (1-based), 0 = free
    way = np.zeros(m + 1, dtype=int)
    for i in range(1, n + 1):
        match[0] = i
        j0 = 0
        minv = np.full(m + 1, np.inf)
        used = np.zeros(m + 1, dtype=bool)
        while True:
            used[j0] = True
            i0 = match[j0]
            free = ~used[1:]
            reduced = cost[i0 - 1] - u[i0] - v[1:]
            better = free & (reduced < minv[1:])
            minv[1:][better] = reduced[better]
            way[1:][better] = j0
            candidates = np.where(free, minv[1:], np.inf)
            j1 = int(np.argmin(candidates)) + 1
            delta = candidates[j1 - 1]
            u[match[used]] += delta
            v[used] -= delta
            minv[1:][free] -= delta
            j0 = j1
            if match[j0] == 0:
                break
        while j0:
            j1 = way[j0]
            match[j0] = match[j1]
            j0 = j1
    cols = np.zeros(n, dtype=int)
    for j in range(1, m + 1):
        if match[j]:
            cols[match[j] - 1] = j - 1
    rows = np.arange(n)
    if transposed:
        order = np.argsort(cols)
        return cols[order], rows[order]
    return rows, cols


def _small(cost: list[list[float]], n: int, m: int) -> list[int]:
    """The loop of :func:`linear_sum_assignment` on Python floats, operation for operation.

    The same subtractions, comparisons and first-minimum choices (numpy's argmin: the first NaN,
    else the first smallest), so the same assignment to the bit, ties included
    (tests/test_assignment.py holds the two paths together).
    """
    inf = float("inf")
    u, v = [0.0] * (n + 1), [0.0] * (m + 1)
    match, way = [0] * (m + 1), [0] * (m + 1)
    for i in range(1, n + 1):
        match[0] = i
        j0 = 0
        minv = [inf] * (m + 1)
        used = [False] * (m + 1)
        while True:
            used[j0] = True
            i0 = match[j0]
            row, ui = cost[i0 - 1], u[i0]
            j1, delta = 1, None
            for j in range(1, m + 1):
                if used[j]:
                    c = inf
                else:
                    reduced = row[j - 1] - ui - v[j]
                    if reduced < minv[j]:
                        minv[j] = reduced
                        way[j] = j0
                    c = minv[j]
                # numpy.argmin: the first NaN, else the first smallest
                if delta is None or (delta == delta and (c != c or c < delta)):
                    j1, delta = j, c
            assert delta is not None  # m >= 1 columns: the loop above set it
            for j in range(m + 1):
                if used[j]:
                    u[match[j]] += delta
                    v[j] -= delta
                elif j:
                    minv[j] -= delta
            j0 = j1
            if match[j0] == 0:
                break
        while j0:
            j1 = way[j0]
            match[j0] = match[j1]
            j0 = j1
    cols = [0] * n
    for j in range(1, m + 1):
        if match[j]:
            cols[match[j] - 1] = j - 1
    return cols
