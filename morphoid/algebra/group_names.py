"""Group names people type, read as abstract groups: ``K4``, ``C2v``, ``D2`` and ``c2xc2`` are one group.

A name is, case-insensitively, one of

- an abstract label as morphoid writes them (:func:`~morphoid.algebra.finite_group.structure_label`):
  ``C<n>``, ``D<n>`` (dihedral of order 2n), ``Q<2^k>``, ``Dic<m>``, ``A4``, ``S4``, ``A5``, and
  direct products of these joined by ``x`` (``C2xC2xC2``, ``D4xC2``, ``C2xC3``), plus the usual
  aliases ``Z<n>``, ``K4``/``V4`` (Klein four), ``S3``;
- a point group in Schoenflies notation: ``C1``, ``Cs``, ``Ci``, ``C<n>``, ``C<n>v``, ``C<n>h``,
  ``S<2n>``, ``D<n>``, ``D<n>h``, ``D<n>d``, ``T``, ``Td``, ``Th``, ``O``, ``Oh``, ``I``, ``Ih``;
- a MorphoSymm ``group_label``: ``C<n>``, ``K4``, ``DH<n>`` (escnn's FullCylindricalDiscrete(n),
  ``D<n> x C2``).

Where two readings differ, morphoid's own label wins: ``D4`` is the dihedral group of order 8
(MorphoSymm's ``D4`` is K4, which morphoid's export writes as ``K4``), ``S4`` the symmetric group
of order 24 (the point group S4 is ``C4``). Each name becomes a set of orthogonal matrices whose
closure gives the Cayley table, so products are compared by isomorphism type (``C2xC3`` = ``C6``).
"""

from __future__ import annotations

import re

import numpy as np

from morphoid.algebra.finite_group import FiniteGroup, structure_label
from morphoid.errors import UsageError

MAX_NAMED_ORDER = 240  # larger than any robot's group (16 branches: 4n = 64; Ih: 120), bounds the work
_KEY_DECIMALS = 6  # matrices of one group differ by >= 2 sin(pi/240) ~ 2.6e-2 in some entry


def _rot2(n: int) -> np.ndarray:
    a = 2 * np.pi / n
    return np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])


def _rot_z(n: int) -> np.ndarray:
    out = np.eye(3)
    out[:2, :2] = _rot2(n)
    return out


_MIRROR_H = np.diag([1.0, 1.0, -1.0])  # sigma_h, the plane perpendicular to the principal axis z
_MIRROR_V = np.diag([1.0, -1.0, 1.0])  # sigma_v, a plane containing z
_C2_X = np.diag([1.0, -1.0, -1.0])  # a two-fold axis perpendicular to z
_C3_DIAGONAL = np.array([[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])  # about (1, 1, 1)
_MIRROR_D = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])  # swaps x and y
_PHI = (1 + 5 ** 0.5) / 2
_C5_ICOSAHEDRAL = 0.5 * np.array([[1.0, -_PHI, 1 / _PHI], [_PHI, 1 / _PHI, -1.0], [1 / _PHI, 1.0, _PHI]])
_TETRAHEDRAL = [np.diag([-1.0, -1.0, 1.0]), _C3_DIAGONAL]


def _dicyclic(m: int) -> list[np.ndarray]:
    """Dic_m (order 4m) in SU(2) as real 4x4: a of order 2m, x with x^2 = a^m, x a x^-1 = a^-1."""
    def real(z: np.ndarray) -> np.ndarray:
        return np.block([[z.real, -z.imag], [z.imag, z.real]])
    w = np.exp(1j * np.pi / m)
    return [real(np.diag([w, np.conj(w)])), real(np.array([[0, -1], [1, 0]], dtype=complex))]


def _point_group(name: str) -> list[np.ndarray] | None:
    """Generators in O(3) of a Schoenflies symbol that is not also an abstract label, else None."""
    n = lambda m: int(m)  # noqa: E731
    table = {
        r"cs": lambda: [_MIRROR_H],
        r"ci": lambda: [-np.eye(3)],
        r"c(\d+)v": lambda k: [_rot_z(n(k)), _MIRROR_V],
        r"c(\d+)h": lambda k: [_rot_z(n(k)), _MIRROR_H],
        r"s(\d*[02468])": lambda k: [_rot_z(n(k)) @ _MIRROR_H],
        r"d(\d+)h": lambda k: [_rot_z(n(k)), _C2_X, _MIRROR_H],
        r"d(\d+)d": lambda k: [_rot_z(n(k)), _C2_X, _rot_z(2 * n(k)) @ _MIRROR_H],
        r"t": lambda: _TETRAHEDRAL,
        r"td": lambda: [*_TETRAHEDRAL, _MIRROR_D],
        r"th": lambda: [*_TETRAHEDRAL, -np.eye(3)],
        r"o": lambda: [*_TETRAHEDRAL, _rot_z(4)],
        r"oh": lambda: [*_TETRAHEDRAL, _rot_z(4), -np.eye(3)],
        r"i": lambda: [_C3_DIAGONAL, _C5_ICOSAHEDRAL],
        r"ih": lambda: [_C3_DIAGONAL, _C5_ICOSAHEDRAL, -np.eye(3)],
    }
    if name == "s4":  # the symmetric group S4 (morphoid's label); the point group S4 is C4
        return None
    for pattern, make in table.items():
        match = re.fullmatch(pattern, name)
        if match:
            return make(*match.groups())
    return None


def _factor(token: str) -> list[np.ndarray] | None:
    """Generators of one factor of an abstract label (lower case), or None if it names none."""
    match = re.fullmatch(r"([a-z]+)(\d*)", token)
    if match is None:
        return None
    kind, digits = match.groups()
    k = int(digits) if digits else None
    if kind in ("c", "z") and k:
        return [_rot2(k)]
    if kind == "d" and k:
        return [_rot2(k), np.diag([1.0, -1.0])]
    if kind == "dh" and k:  # MorphoSymm: FullCylindricalDiscrete(n) = D_n x C2
        return [_block(_rot2(k), np.eye(1)), _block(np.diag([1.0, -1.0]), np.eye(1)), _block(np.eye(2), -np.eye(1))]
    if kind == "q" and k and k >= 8 and k & (k - 1) == 0:
        return _dicyclic(k // 4)
    if kind == "dic" and k and k >= 2:
        return _dicyclic(k)
    named = {"k4": [_rot2(2), np.diag([1.0, -1.0])], "v4": [_rot2(2), np.diag([1.0, -1.0])],
             "s3": [_rot2(3), np.diag([1.0, -1.0])], "a4": _TETRAHEDRAL,
             "s4": [*_TETRAHEDRAL, _rot_z(4)], "a5": [_C3_DIAGONAL, _C5_ICOSAHEDRAL]}
    return named.get(token)


def _block(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    out = np.zeros((a.shape[0] + b.shape[0],) * 2)
    out[:a.shape[0], :a.shape[0]], out[a.shape[0]:, a.shape[0]:] = a, b
    return out


def _closure(generators: list[np.ndarray], name: str) -> list[np.ndarray]:
    """Every product of the generators (identity first); UsageError beyond MAX_NAMED_ORDER."""
    d = generators[0].shape[0]
    elements = [np.eye(d)]
    seen = {tuple(np.round(np.eye(d), _KEY_DECIMALS).ravel() + 0.0)}
    frontier = [np.eye(d)]
    while frontier:
        grown = []
        for x in frontier:
            for g in generators:
                y = x @ g
                key = tuple(np.round(y, _KEY_DECIMALS).ravel() + 0.0)
                if key not in seen:
                    seen.add(key)
                    elements.append(y)
                    grown.append(y)
                    if len(elements) > MAX_NAMED_ORDER:
                        raise UsageError(f"{str(name)[:160]!r} names a group of order over {MAX_NAMED_ORDER}, "
                                         "more than any robot's group")
        frontier = grown
    return elements


def named_group(name: str) -> FiniteGroup:
    """The abstract group a name stands for (see the module docstring); UsageError if it names none."""
    text = re.sub(r"\s+", "", str(name)).lower().replace("×", "x")
    generators = _point_group(text)
    if generators is None and text:
        factors = [_factor(token) for token in text.split("x")]
        if all(f is not None for f in factors):
            dims = [f[0].shape[0] for f in factors]
            generators = []
            for i, factor in enumerate(factors):
                before, after = sum(dims[:i]), sum(dims[i + 1:])
                generators += [_block(_block(np.eye(before), g), np.eye(after)) if before or after else g
                               for g in factor]
    if generators is None:
        raise UsageError(f"{str(name)[:160]!r} names no group: give an abstract label (C2, C2xC2, D4, "
                         "C2xC2xC2), a point group (Cs, C2v, D2h) or a MorphoSymm label (K4, DH2)")
    return FiniteGroup.from_matrices(_closure(generators, name))


def group_structure(name: str) -> str:
    """The isomorphism type of a named group as morphoid labels it: ``K4``, ``C2v``, ``D2`` -> ``C2xC2``."""
    return structure_label(named_group(name))
