"""``schoenflies`` over every point group it can name, each built from its textbook generators.

Oracle: the crystallographic point groups (the 32) and the C_n, S_2n, C_nv, C_nh, D_n, D_nd, D_nh
families beyond them, plus T, O, I and their extensions, each generated from the generators that
define it (rotations about z and x, the horizontal and vertical mirrors, the inversion, the 3-fold
axis along (1, 1, 1)); the group's order is checked against its known order first, so a wrong
generator set cannot pass as the right symbol.
"""

from __future__ import annotations

import numpy as np
import pytest

from morphoid.algebra.point_group import schoenflies

CLOSURE_TOL = 1e-9


def rotation(axis, angle: float) -> np.ndarray:
    a = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    K = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    return np.eye(3) + np.sin(angle) * K + (1 - np.cos(angle)) * K @ K


def mirror(normal) -> np.ndarray:
    n = np.asarray(normal, dtype=float) / np.linalg.norm(normal)
    return np.eye(3) - 2 * np.outer(n, n)


def closure(generators: list[np.ndarray]) -> list[np.ndarray]:
    """Every product of the generators (a finite group of orthogonal matrices)."""
    group = [np.eye(3)]
    frontier = [np.eye(3)]
    while frontier:
        new = []
        for g in frontier:
            for h in generators:
                p = g @ h
                if not any(np.abs(p - q).max() < CLOSURE_TOL for q in group):
                    group.append(p)
                    new.append(p)
        frontier = new
        assert len(group) <= 240
    return group


Z, X = (0, 0, 1), (1, 0, 0)
SIGMA_H, SIGMA_V, INVERSION = mirror(Z), mirror((0, 1, 0)), -np.eye(3)


def cn(n):
    return rotation(Z, 2 * np.pi / n)


def s2n(n):  # the rotoreflection S_2n: a turn by pi / n, then the horizontal mirror
    return SIGMA_H @ rotation(Z, np.pi / n)


C3_111, C2_X = rotation((1, 1, 1), 2 * np.pi / 3), rotation(X, np.pi)
PHI = (1 + 5 ** 0.5) / 2
C5_ICOSAHEDRON = rotation((0, 1, PHI), 2 * np.pi / 5)  # a vertex of the icosahedron (0, +-1, +-phi)

# symbol: (generators, order)
TABLE: dict[str, tuple[list[np.ndarray], int]] = {
    "C1": ([np.eye(3)], 1), "Ci": ([INVERSION], 2), "Cs": ([SIGMA_H], 2),
    **{f"C{n}": ([cn(n)], n) for n in (2, 3, 4, 6)},
    "S4": ([s2n(2)], 4), "S6": ([s2n(3)], 6),
    **{f"C{n}h": ([cn(n), SIGMA_H], 2 * n) for n in (2, 3, 4, 6)},
    **{f"C{n}v": ([cn(n), SIGMA_V], 2 * n) for n in (2, 3, 4, 6)},
    **{f"D{n}": ([cn(n), C2_X], 2 * n) for n in (2, 3, 4, 6)},
    **{f"D{n}h": ([cn(n), C2_X, SIGMA_H], 4 * n) for n in (2, 3, 4, 6)},
    "D2d": ([s2n(2), C2_X], 8), "D3d": ([cn(3), C2_X, INVERSION], 12),
    "T": ([cn(2), C2_X, C3_111], 12), "Th": ([cn(2), C2_X, C3_111, INVERSION], 24),
    "Td": ([cn(2), C2_X, C3_111, mirror((1, -1, 0))], 24),
    "O": ([cn(4), C3_111], 24), "Oh": ([cn(4), C3_111, INVERSION], 48),
}
CRYSTALLOGRAPHIC = sorted(TABLE)
BEYOND = {  # the families at orders crystals do not have, as robots with 5, 8 or 12 legs give
    **{f"C{n}": ([cn(n)], n) for n in (5, 8, 12)},
    **{f"C{n}v": ([cn(n), SIGMA_V], 2 * n) for n in (5, 8)},
    **{f"C{n}h": ([cn(n), SIGMA_H], 2 * n) for n in (5, 8)},
    "S8": ([s2n(4)], 8), "S10": ([s2n(5)], 10),
    **{f"D{n}": ([cn(n), C2_X], 2 * n) for n in (5, 8)},
    **{f"D{n}h": ([cn(n), C2_X, SIGMA_H], 4 * n) for n in (5, 8)},
    "D4d": ([s2n(4), C2_X], 16), "D5d": ([cn(5), C2_X, INVERSION], 20),
    "I": ([C5_ICOSAHEDRON, C3_111], 60), "Ih": ([C5_ICOSAHEDRON, C3_111, INVERSION], 120),
}


def test_the_table_has_the_32_crystallographic_point_groups():
    assert len(CRYSTALLOGRAPHIC) == 32


@pytest.mark.parametrize("symbol", [*CRYSTALLOGRAPHIC, *sorted(BEYOND)])
def test_schoenflies_names_the_group_its_generators_make(symbol):
    generators, order = {**TABLE, **BEYOND}[symbol]
    group = closure(generators)
    assert len(group) == order  # the oracle's own check: these generators make that group
    assert schoenflies(group) == symbol
    turned = rotation((0.3, -0.5, 0.8), 0.7)  # the symbol does not depend on the frame
    assert schoenflies([turned @ g @ turned.T for g in group]) == symbol
