"""Finite groups built from matrices, shared by the group-algebra and isotypic tests."""

from __future__ import annotations

import numpy as np

MATRIX_ATOL = 1e-9  # two matrices closer than this entrywise are one group element


def rotation(angle: float) -> np.ndarray:
    """The 2D rotation by ``angle`` [rad]."""
    return np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])


def permutation(images) -> np.ndarray:
    """Matrix sending e_i to e_(images[i])."""
    matrix = np.zeros((len(images), len(images)))
    matrix[list(images), range(len(images))] = 1.0
    return matrix


def quaternion(a, b, c, d) -> np.ndarray:
    """Left multiplication by a + b i + c j + d k on R^4."""
    return np.array([[a, -b, -c, -d], [b, a, -d, c], [c, d, a, -b], [d, -c, b, a]], dtype=float)


def close_under_products(generators) -> np.ndarray:
    """All products of the generators (breadth first, identity first): the group they generate."""
    dim = generators[0].shape[0]
    elements, frontier = [np.eye(dim)], [np.eye(dim)]
    while frontier:
        grown = []
        for a in frontier:
            for g in generators:
                p = a @ g
                if not any(np.abs(p - e).max() < MATRIX_ATOL for e in elements):
                    elements.append(p)
                    grown.append(p)
        frontier = grown
    return np.array(elements)
