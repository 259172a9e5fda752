"""Group axioms, structure labels and real irreps, on groups built here from matrices.

Oracles: the matrices themselves (products, powers, conjugates, commutators), the structure the
test built (the label), and theorems of representation theory (Schur's lemma as a linear system,
row and column orthogonality, Frobenius-Schur indicators, number of real irreps = number of
real classes).
"""

from __future__ import annotations

import itertools
from collections import Counter

import numpy as np
import pytest
from group_builders import MATRIX_ATOL, close_under_products, permutation, quaternion, rotation
from scipy.linalg import block_diag, null_space

import morphoid.algebra.finite_group as finite_group
from morphoid.algebra.finite_group import (
    FiniteGroup,
    character_table,
    describe_structure,
    invariant_factors,
    real_irreps,
    structure_label,
)
from morphoid.errors import GroupTableError, MorphoidError

EXACT = 1e-12  # residual of identities that hold exactly up to rounding






REFLECTION = np.diag([1.0, -1.0])
I4, J4 = quaternion(0, 1, 0, 0), quaternion(0, 0, 1, 0)
SIGNED_PERMUTATIONS_3D = [
    np.diag(s) @ permutation(p)
    for p in itertools.permutations(range(3))
    for s in itertools.product([1.0, -1.0], repeat=3)
]

# label (the oracle) -> generators, each group built as matrices in 2D, 3D or 4D
GENERATORS = {
    **{f"C{n}": [rotation(2 * np.pi / n)] for n in range(1, 13)},
    "C2xC2": [np.diag([-1.0, 1.0]), np.diag([1.0, -1.0])],
    "C2xC2xC2": [np.diag([-1.0, 1, 1]), np.diag([1.0, -1, 1]), np.diag([1.0, 1, -1])],
    "C2xC4": [block_diag(rotation(np.pi / 2), 1.0), block_diag(np.eye(2), -1.0)],
    "C4xC4": [
        block_diag(rotation(np.pi / 2), np.eye(2)),
        block_diag(np.eye(2), rotation(np.pi / 2)),
    ],
    "C2xC6": [block_diag(rotation(np.pi / 3), 1.0), block_diag(np.eye(2), -1.0)],
    "C2xC12": [
        block_diag(rotation(np.pi / 2), np.eye(2)),
        block_diag(np.eye(2), rotation(np.pi / 3)),
    ],
    "C3xC3": [
        block_diag(rotation(2 * np.pi / 3), np.eye(2)),
        block_diag(np.eye(2), rotation(2 * np.pi / 3)),
    ],
    "C2xC2xC4": [
        block_diag(rotation(np.pi / 2), 1.0, 1.0),
        block_diag(np.eye(2), -1.0, 1.0),
        block_diag(np.eye(2), 1.0, -1.0),
    ],
    **{f"D{n}": [rotation(2 * np.pi / n), REFLECTION] for n in range(3, 7)},
    "Q8": [I4, J4],
    "Q16": [quaternion(np.cos(np.pi / 4), np.sin(np.pi / 4), 0, 0), J4],
    "Dic3": [quaternion(np.cos(np.pi / 3), np.sin(np.pi / 3), 0, 0), J4],
    "D4xC2": [
        block_diag(rotation(np.pi / 2), 1.0),
        block_diag(REFLECTION, 1.0),
        block_diag(np.eye(2), -1.0),
    ],
    "D3xC2xC2": [
        block_diag(rotation(2 * np.pi / 3), np.eye(2)),
        block_diag(REFLECTION, np.eye(2)),
        block_diag(np.eye(2), -1.0, 1.0),
        block_diag(np.eye(2), 1.0, -1.0),
    ],
    "A4": [permutation((1, 2, 0)), np.diag([-1.0, -1.0, 1.0])],  # rotations of a tetrahedron
    "S4": [m for m in SIGNED_PERMUTATIONS_3D if np.linalg.det(m) > 0],  # rotations of a cube
    "S4xC2": SIGNED_PERMUTATIONS_3D,  # O_h, every symmetry of a cube
    "A4xC2": [permutation((1, 2, 0)), np.diag([-1.0, -1.0, 1.0]), -np.eye(3)],
    "A5": [permutation((1, 2, 3, 4, 0)), permutation((1, 2, 0, 3, 4))],
}
ORDERS = {
    "Q8": 8,
    "Q16": 16,
    "Dic3": 12,
    "D4xC2": 16,
    "D3xC2xC2": 24,
    "A4": 12,
    "S4": 24,
    "S4xC2": 48,
    "A4xC2": 24,
    "A5": 60,
    "C2xC2": 4,
    "C2xC2xC2": 8,
    "C2xC4": 8,
    "C4xC4": 16,
    "C2xC6": 12,
    "C2xC12": 24,
    "C3xC3": 9,
    "C2xC2xC4": 16,
    **{f"C{n}": n for n in range(1, 13)},
    **{f"D{n}": 2 * n for n in range(3, 7)},
}
# groups the labeller cannot name: Pauli group <X, Z, i> (order 16) and SL(2, 3) (order 24)
UNNAMED = {
    "pauli": [
        np.kron(np.array([[0.0, 1], [1, 0]]), np.eye(2)),
        np.kron(REFLECTION, np.eye(2)),
        np.kron(np.eye(2), rotation(np.pi / 2)),
    ],  # X, Z and i as real 4x4 matrices
    "SL(2,3)": [I4, quaternion(0.5, 0.5, 0.5, 0.5)],  # binary tetrahedral: Hurwitz units
}

_MATRICES = {}


def matrices_of(label: str) -> np.ndarray:
    if label not in _MATRICES:
        mats = close_under_products(GENERATORS.get(label) or UNNAMED[label])
        _MATRICES[label] = mats
    return _MATRICES[label]


def group_of(label: str) -> FiniteGroup:
    return FiniteGroup.from_matrices(matrices_of(label))


# (real dimension, kind) of every real irrep, from the known complex character tables
R, C, H = "real", "complex", "quaternionic"
EXPECTED_IRREPS = {
    **{
        f"C{n}": [(1, R)] * (2 if n % 2 == 0 else 1) + [(2, C)] * ((n - 1) // 2)
        for n in range(1, 13)
    },
    "C2xC2": [(1, R)] * 4,
    "C2xC2xC2": [(1, R)] * 8,
    "C2xC4": [(1, R)] * 4 + [(2, C)] * 2,
    "C4xC4": [(1, R)] * 4 + [(2, C)] * 6,
    "C2xC6": [(1, R)] * 4 + [(2, C)] * 4,
    "C2xC12": [(1, R)] * 4 + [(2, C)] * 10,
    "C3xC3": [(1, R)] + [(2, C)] * 4,
    "C2xC2xC4": [(1, R)] * 8 + [(2, C)] * 4,
    "D3xC2xC2": [(1, R)] * 8 + [(2, R)] * 4,
    "A4xC2": [(1, R)] * 2 + [(2, C)] * 2 + [(3, R)] * 2,
    **{f"D{n}": [(1, R)] * (2 if n % 2 else 4) + [(2, R)] * ((n - 1) // 2) for n in range(3, 7)},
    "Q8": [(1, R)] * 4 + [(4, H)],
    "Q16": [(1, R)] * 4 + [(2, R)] + [(4, H)] * 2,
    "Dic3": [(1, R)] * 2 + [(2, R), (2, C), (4, H)],
    "D4xC2": [(1, R)] * 8 + [(2, R)] * 2,
    "A4": [(1, R), (2, C), (3, R)],
    "S4": [(1, R)] * 2 + [(2, R)] + [(3, R)] * 2,
    "S4xC2": [(1, R)] * 4 + [(2, R)] * 2 + [(3, R)] * 4,
    "A5": [(1, R), (3, R), (3, R), (4, R), (5, R)],
    "SL(2,3)": [(1, R), (2, C), (3, R), (4, C), (4, H)],
    "pauli": [(1, R)] * 8 + [(4, C)],
}
ALL_LABELS = list(GENERATORS) + list(UNNAMED)
ORDER_24_OR_MORE = {"C2xC12", "D3xC2xC2", "S4", "S4xC2", "A4xC2", "A5", "SL(2,3)"}  # seconds each for their irreps


# ----------------------------------------------------------------------------- axioms
@pytest.mark.parametrize("label", ALL_LABELS)
def test_cayley_table_satisfies_group_axioms(label):
    mats, group = matrices_of(label), group_of(label)
    table, n, every = group.cayley, group.order, np.arange(group.order)
    assert n == len(mats) and n == ORDERS.get(label, n)
    assert table.min() >= 0 and table.max() < n  # closure
    assert (table[0] == every).all() and (table[:, 0] == every).all()  # identity
    assert all((table[i] == 0).any() for i in range(n))  # inverses
    for i, j, k in itertools.product(range(n), repeat=3) if n <= 24 else []:
        assert table[table[i, j], k] == table[i, table[j, k]]  # associativity, triple by triple
    products = np.einsum("iab,jbc->ijac", mats, mats)
    assert np.abs(products - mats[table]).max() < MATRIX_ATOL  # the table is the matrices' product
    group.check_axioms()


@pytest.mark.parametrize("label", ALL_LABELS)
def test_group_invariants_agree_with_the_matrices(label):
    mats, group = matrices_of(label), group_of(label)
    n, dim = group.order, mats.shape[1]
    assert all(
        np.abs(mats[group.inverse(i)] @ mats[i] - np.eye(dim)).max() < MATRIX_ATOL for i in range(n)
    )
    for i, k in enumerate(group.element_orders):
        powers = [np.linalg.matrix_power(mats[i], p) for p in range(1, k + 1)]
        assert np.abs(powers[-1] - np.eye(dim)).max() < MATRIX_ATOL
        assert all(np.abs(p - np.eye(dim)).max() > MATRIX_ATOL for p in powers[:-1])
    commute = all(np.abs(a @ b - b @ a).max() < MATRIX_ATOL for a in mats for b in mats)
    assert group.is_abelian == commute
    classes = group.conjugacy_classes
    assert classes[0] == (0,) and sorted(sum(classes, ())) == list(range(n))
    assert [c[0] for c in classes] == sorted(c[0] for c in classes)
    for members in classes:
        conjugates = {group.cayley[group.cayley[h, members[0]], group.inverse(h)] for h in range(n)}
        assert conjugates == set(members) and n % len(members) == 0
    generated = close_under_products([mats[g] for g in group.generators] or [np.eye(dim)])
    assert len(generated) == n



def minimum_generating_set_size(group: FiniteGroup) -> int:
    """Brute force: the fewest elements whose generated subgroup is the whole group."""
    for size in range(group.order):
        for subset in itertools.combinations(range(1, group.order), size):
            if len(group.subgroup_generated(subset)) == group.order:
                return size
    raise AssertionError("no generating set")


@pytest.mark.parametrize("label", ALL_LABELS)
def test_generators_are_a_smallest_generating_set(label):
    """The spec's generators: as few as any generating set (D4 two, not three), found greedily."""
    group = group_of(label)
    assert len(group.subgroup_generated(group.generators)) == group.order
    assert len(group.generators) == minimum_generating_set_size(group)


@pytest.mark.parametrize(
    ("label", "classes"),
    [("D3", 3), ("D4", 5), ("Q8", 5), ("A4", 4), ("S4", 5), ("A5", 5), ("S4xC2", 10), ("C6", 6)],
)
def test_number_of_conjugacy_classes(label, classes):
    assert len(group_of(label).conjugacy_classes) == classes


def test_invalid_tables_are_rejected_with_every_problem():
    loop = np.array(
        [[0, 1, 2, 3, 4], [1, 0, 3, 4, 2], [2, 4, 0, 1, 3], [3, 2, 4, 0, 1], [4, 3, 1, 2, 0]]
    )  # a Latin square that is not associative
    with pytest.raises(GroupTableError, match="associativity"):
        FiniteGroup(loop, tuple("abcde"))
    with pytest.raises(GroupTableError, match="closure"):
        FiniteGroup(np.array([[0, 1], [1, 2]]), ("e", "a"))
    with pytest.raises(GroupTableError, match="inverse"):
        FiniteGroup(np.array([[0, 1], [1, 1]]), ("e", "a"))  # an associative monoid
    with pytest.raises(GroupTableError) as error:
        FiniteGroup(np.array([[1, 0], [0, 0]]), ("e", "a"))
    assert [p.split(":")[0] for p in error.value.problems] == ["identity", "associativity"]
    with pytest.raises(GroupTableError, match="names"):
        FiniteGroup(np.array([[0, 1], [1, 0]]), ("e",))
    with pytest.raises(GroupTableError, match="integer"):
        FiniteGroup(np.array([[0.0, 1.0], [1.0, 0.0]]), ("e", "a"))
    assert isinstance(error.value, MorphoidError) and isinstance(error.value, ValueError)


def test_from_matrices_rejects_sets_that_are_not_groups():
    with pytest.raises(GroupTableError, match="closure"):
        FiniteGroup.from_matrices([np.eye(2), rotation(1.0)])
    with pytest.raises(GroupTableError, match="faithful"):
        FiniteGroup.from_matrices([np.eye(2), REFLECTION, REFLECTION + 1e-12])
    with pytest.raises(GroupTableError, match="identity"):
        FiniteGroup.from_matrices([REFLECTION, np.eye(2)])
    group = FiniteGroup.from_matrices([np.eye(2), REFLECTION], names=["e", "s"])
    assert group.names == ("e", "s") and group == FiniteGroup(
        np.array([[0, 1], [1, 0]]), ("e", "s")
    )


# ----------------------------------------------------------------------------- structure
@pytest.mark.parametrize("label", list(GENERATORS))
def test_structure_label_names_the_group_built(label):
    group = group_of(label)
    assert structure_label(group) == label
    assert describe_structure(group) == f"{label} (order {ORDERS[label]})"


@pytest.mark.parametrize("label", list(UNNAMED))
def test_structure_label_admits_groups_it_cannot_name(label):
    group = group_of(label)
    assert structure_label(group) == f"G(order {group.order})"
    assert describe_structure(group) == f"G(order {group.order})"


@pytest.mark.parametrize(
    ("cyclic_orders", "factors"),
    [((4, 6), (2, 12)), ((2, 3), (6,)), ((2, 2, 2), (2, 2, 2)), ((4, 2, 8), (2, 4, 8))],
)
def test_invariant_factors_of_products_of_cyclic_groups(cyclic_orders, factors):
    generators = [
        block_diag(
            *[rotation(2 * np.pi / m) if i == j else np.eye(2) for j in range(len(cyclic_orders))]
        )
        for i, m in enumerate(cyclic_orders)
    ]
    assert invariant_factors(group_of_generators(generators)) == factors


def group_of_generators(generators) -> FiniteGroup:
    return FiniteGroup.from_matrices(close_under_products(generators))


# ----------------------------------------------------------------------------- irreps
def commutant_dim(a: np.ndarray, b: np.ndarray) -> int:
    """dim {X : b(g) X = X a(g) for all g}, by Schur's lemma 0 unless a ~ b."""
    rows = [
        np.kron(bg, np.eye(a.shape[1])) - np.kron(np.eye(b.shape[1]), ag.T)
        for ag, bg in zip(a, b, strict=True)
    ]
    return null_space(np.vstack(rows)).shape[1]


@pytest.mark.parametrize("label", ALL_LABELS)
def test_real_irreps_have_the_expected_dimensions_and_kinds(label):
    group = group_of(label)
    irreps = real_irreps(group)
    assert Counter((i.dim, i.kind) for i in irreps) == Counter(EXPECTED_IRREPS[label])
    assert sum(i.dim**2 // i.character_norm for i in irreps) == group.order


@pytest.mark.parametrize("label", [pytest.param(x, marks=pytest.mark.slow if x in ORDER_24_OR_MORE else ())
                                   for x in ALL_LABELS])
def test_real_irreps_are_orthogonal_inequivalent_irreducible_representations(label):
    group = group_of(label)
    irreps = real_irreps(group)
    assert irreps[0].name == "A" and (irreps[0].character == 1).all()
    assert len({i.name for i in irreps}) == len(irreps)
    for irrep in irreps:
        m = irrep.matrices
        assert m.shape == (group.order, irrep.dim, irrep.dim)
        assert np.abs(m[group.cayley] - np.einsum("iab,jbc->ijac", m, m)).max() < EXACT
        assert np.abs(m @ m.transpose(0, 2, 1) - np.eye(irrep.dim)).max() < EXACT
        assert np.abs(np.trace(m, axis1=1, axis2=2) - irrep.character).max() < EXACT
        assert commutant_dim(m, m) == irrep.character_norm  # End_G = R, C or H
    if group.order <= 24:
        for a, b in itertools.combinations(irreps, 2):
            assert commutant_dim(a.matrices, b.matrices) == 0


@pytest.mark.parametrize("label", ALL_LABELS)
def test_character_relations(label):
    group = group_of(label)
    irreps, n = real_irreps(group), group.order
    chars = np.array([i.character for i in irreps])
    norms = np.array([i.character_norm for i in irreps])
    assert np.abs(chars @ chars.T / n - np.diag(norms)).max() < EXACT  # row orthogonality
    squares = group.cayley[np.arange(n), np.arange(n)]
    indicator = {R: 1, C: 0, H: -2}  # (1/|G|) sum chi(g^2) of chi, chi + conj(chi), 2 chi
    assert (
        np.abs(chars[:, squares].sum(axis=1) / n - [indicator[i.kind] for i in irreps]).max()
        < EXACT
    )
    regular = (np.array([i.dim for i in irreps]) / norms) @ chars
    assert np.abs(regular - n * (np.arange(n) == 0)).max() < EXACT  # regular representation
    # column orthogonality over R: sum_k chi_k(g) chi_k(h) / <chi_k, chi_k>
    #   = |C_G(g)| ([g ~ h] + [g ~ h^-1]) / 2
    klass, inverse = group.class_index, group.inverses
    centralizer = np.array([n // len(group.conjugacy_classes[klass[g]]) for g in range(n)])
    same = (klass[:, None] == klass[None, :]).astype(float)
    same_inverse = (klass[:, None] == klass[inverse][None, :]).astype(float)
    expected = centralizer[:, None] * (same + same_inverse) / 2
    assert np.abs((chars / norms[:, None]).T @ chars - expected).max() < 1e-10
    real_classes = {frozenset(c) | frozenset(inverse[list(c)]) for c in group.conjugacy_classes}
    assert len(irreps) == len(real_classes)


def test_character_table_of_d4_and_c3():
    classes, table = character_table(group_of("D4"))
    assert classes == group_of("D4").conjugacy_classes and table.shape == (5, 5)
    sizes = sorted(len(c) for c in classes)
    assert sizes == [1, 1, 2, 2, 2]
    rows = sorted(tuple(sorted(row)) for row in np.round(table).astype(int).tolist())
    assert rows == sorted(
        [(1, 1, 1, 1, 1), (-1, -1, 1, 1, 1), (-1, -1, 1, 1, 1), (-1, -1, 1, 1, 1), (-2, 0, 0, 0, 2)]
    )
    classes, table = character_table(group_of("C3"))
    assert np.abs(table - [[1, 1, 1], [2, -1, -1]]).max() < EXACT


@pytest.mark.parametrize("label", ALL_LABELS)
def test_irreps_are_deterministic_and_independent_of_the_seed(label, monkeypatch):
    group = group_of(label)
    first = real_irreps(group)
    assert real_irreps(group_of(label)) is first  # cached by table
    monkeypatch.setattr(finite_group, "IRREP_SEED", 12345)
    monkeypatch.setattr(finite_group, "_IRREP_CACHE", {})
    again = real_irreps(group)
    assert [i.name for i in again] == [i.name for i in first]
    for a, b in zip(first, again, strict=True):
        assert a.kind == b.kind and np.abs(a.matrices - b.matrices).max() < EXACT


def test_dihedral_irrep_matrices_are_in_a_structural_basis():
    group = group_of("D4")
    two_dim = real_irreps(group)[-1]
    assert two_dim.dim == 2 and two_dim.kind == R
    # canonical basis: entries of the 2-dim irrep of the square's symmetries are 0 and +-1
    assert np.abs(np.abs(two_dim.matrices) - np.round(np.abs(two_dim.matrices))).max() < EXACT
