"""Isotypic decompositions of representations whose decomposition the test knows by construction.

Oracles: the construction (a direct sum of irreps with chosen multiplicities, hidden by a random
orthogonal change of basis; a regular representation, where irrep k fills d_k^2 / <chi_k, chi_k>
dimensions; a signed permutation representation on cosets, whose multiplicities follow from
Frobenius reciprocity), invariance of each subspace, and traces of the blocks.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from group_builders import close_under_products, quaternion, rotation
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.linalg import block_diag
from scipy.stats import ortho_group

import morphoid.algebra.finite_group as finite_group
from morphoid.algebra.finite_group import FiniteGroup, real_irreps
from morphoid.algebra.isotypic import IsotypicBasis, isotypic_decomposition, validate_decomposition
from morphoid.errors import MorphoidError, RepresentationError

DECOMPOSITION_TOL = 1e-10  # every validation residual of an isotypic basis
EXACT = 1e-12  # identities that hold up to rounding





SIGNED_PERMUTATIONS_3D = [
    np.diag(s) @ np.eye(3)[:, list(p)]
    for p in itertools.permutations(range(3))
    for s in itertools.product([1.0, -1.0], repeat=3)
]
GENERATORS = {
    **{f"C{n}": [rotation(2 * np.pi / n)] for n in range(1, 7)},
    "C2xC2": [np.diag([-1.0, 1.0]), np.diag([1.0, -1.0])],
    "C2xC2xC2": [np.diag([-1.0, 1, 1]), np.diag([1.0, -1, 1]), np.diag([1.0, 1, -1])],
    "C2xC4": [block_diag(rotation(np.pi / 2), 1.0), block_diag(np.eye(2), -1.0)],
    **{f"D{n}": [rotation(2 * np.pi / n), np.diag([1.0, -1.0])] for n in (3, 4, 6)},
    "Q8": [quaternion(0, 1, 0, 0), quaternion(0, 0, 1, 0)],
    "A4": [np.eye(3)[:, [1, 2, 0]], np.diag([-1.0, -1.0, 1.0])],
    "S4xC2": SIGNED_PERMUTATIONS_3D,
}
_GROUPS: dict[str, tuple[np.ndarray, FiniteGroup]] = {}


def group_of(label: str) -> tuple[np.ndarray, FiniteGroup]:
    """The matrices (a faithful representation) and the group they form."""
    if label not in _GROUPS:
        mats = close_under_products(GENERATORS[label])
        _GROUPS[label] = mats, FiniteGroup.from_matrices(mats)
    return _GROUPS[label]


def direct_sum(group: FiniteGroup, multiplicities) -> np.ndarray:
    irreps = real_irreps(group)
    return np.array(
        [
            block_diag(
                *[
                    irrep.matrices[g]
                    for irrep, m in zip(irreps, multiplicities, strict=True)
                    for _ in range(m)
                ]
            )
            for g in range(group.order)
        ]
    )


def regular_rep(group: FiniteGroup) -> np.ndarray:
    """L_g e_h = e_(gh), a permutation representation."""
    rep = np.zeros((group.order, group.order, group.order))
    for g, h in itertools.product(range(group.order), repeat=2):
        rep[g, group.cayley[g, h], h] = 1.0
    return rep


def coset_rep(group: FiniteGroup, subgroup: tuple[int, ...], sign: np.ndarray) -> np.ndarray:
    """``sign(g)`` times the permutation of the left cosets ``xH`` (a signed permutation rep)."""
    cosets = []
    for x in range(group.order):
        coset = frozenset(group.cayley[x, list(subgroup)].tolist())
        if coset not in cosets:
            cosets.append(coset)
    rep = np.zeros((group.order, len(cosets), len(cosets)))
    for g in range(group.order):
        for a, coset in enumerate(cosets):
            image = frozenset(group.cayley[g, sorted(coset)].tolist())
            rep[g, cosets.index(image), a] = sign[g]
    return rep


def assert_valid(group, rep, basis: IsotypicBasis):
    residuals = validate_decomposition(group, rep, basis)
    assert max(residuals.values()) < DECOMPOSITION_TOL, residuals
    for k, block in enumerate(basis.blocks(rep)):  # the block of X_k carries m_k copies of irrep k
        s = basis.subspaces[k]
        irrep = next(i for i in real_irreps(group) if i.name == s.irrep)
        traces = np.trace(block, axis1=1, axis2=2)
        assert np.abs(traces - s.multiplicity * irrep.character).max() < DECOMPOSITION_TOL
    assert [s.start for s in basis.subspaces] == list(np.cumsum([0, *basis.dims[:-1]]))
    assert basis.subspaces[-1].stop == rep.shape[1] and (basis.dims > 0).all()


def dims_by_irrep(basis: IsotypicBasis) -> dict[str, int]:
    return {s.irrep: s.dim for s in basis.subspaces}


# ----------------------------------------------------------------------------- property tests
@settings(max_examples=80, deadline=None)
@given(label=st.sampled_from(sorted(GENERATORS)), seed=st.integers(0, 2**32 - 1))
def test_hidden_direct_sums_of_irreps_are_recovered(label, seed):
    rng = np.random.default_rng(seed)
    _, group = group_of(label)
    irreps = real_irreps(group)
    multiplicities = rng.integers(0, 4, len(irreps))
    if multiplicities.sum() == 0:
        multiplicities[-1] = 1
    rep = direct_sum(group, multiplicities)
    q = ortho_group.rvs(rep.shape[1], random_state=rng) if rep.shape[1] > 1 else np.eye(1)
    hidden = q @ rep @ q.T
    basis = isotypic_decomposition(group, hidden)
    assert_valid(group, hidden, basis)
    expected = {i.name: m * i.dim for i, m in zip(irreps, multiplicities, strict=True) if m}
    assert dims_by_irrep(basis) == expected
    assert [s.irrep for s in basis.subspaces] == [
        i.name for i, m in zip(irreps, multiplicities, strict=True) if m
    ]
    assert all(
        s.multiplicity == m
        for s, m in zip(basis.subspaces, multiplicities[multiplicities > 0], strict=True)
    )


@settings(max_examples=60, deadline=None)
@given(label=st.sampled_from(sorted(GENERATORS)), seed=st.integers(0, 2**32 - 1))
def test_signed_permutation_reps_on_cosets_follow_frobenius_reciprocity(label, seed):
    rng = np.random.default_rng(seed)
    _, group = group_of(label)
    irreps = real_irreps(group)
    subgroup = group.subgroup_generated([int(rng.integers(group.order))])
    sign = [i for i in irreps if i.dim == 1][int(rng.integers(sum(i.dim == 1 for i in irreps)))]
    rep = coset_rep(group, subgroup, sign.character)
    if rng.random() < 0.5:
        q = ortho_group.rvs(rep.shape[1], random_state=rng) if rep.shape[1] > 1 else np.eye(1)
        rep = q @ rep @ q.T
    basis = isotypic_decomposition(group, rep)
    assert_valid(group, rep, basis)
    # Ind_H^G(psi|H) contains irrep k <chi_k|H, psi|H>_H / <chi_k, chi_k> times
    h = list(subgroup)
    expected = {
        i.name: round(i.character[h] @ sign.character[h] / len(h) / i.character_norm) * i.dim
        for i in irreps
    }
    assert dims_by_irrep(basis) == {name: dim for name, dim in expected.items() if dim}


@pytest.mark.parametrize("label", sorted(GENERATORS))
def test_regular_representation_contains_each_irrep_dim_over_norm_times(label):
    _, group = group_of(label)
    sign = [i for i in real_irreps(group) if i.dim == 1][-1].character
    for rep in (regular_rep(group), sign[:, None, None] * regular_rep(group)):
        basis = isotypic_decomposition(group, rep)
        assert_valid(group, rep, basis)
        assert dims_by_irrep(basis) == {
            i.name: i.dim**2 // i.character_norm for i in real_irreps(group)
        }


@pytest.mark.parametrize(
    ("label", "dims"),
    [
        ("C3", {"E": 2}),
        ("C6", {"E1": 2}),
        ("D4", {"E": 2}),
        ("Q8", {"G": 4}),
        ("S4xC2", {"T4": 3}),
        ("C2xC2xC2", {"A3": 1, "A5": 1, "A6": 1}),
    ],
)
def test_defining_matrices_decompose_as_known(label, dims):
    """C_n and D_n act irreducibly on the plane, Q8 on the quaternions, O_h on space."""
    mats, group = group_of(label)
    basis = isotypic_decomposition(group, mats)
    assert_valid(group, mats, basis)
    assert list(dims_by_irrep(basis).values()) == list(dims.values())
    kinds = {"C3": "complex", "C6": "complex", "D4": "real", "Q8": "quaternionic", "S4xC2": "real"}
    assert basis.subspaces[0].kind == kinds.get(label, "real")


# ----------------------------------------------------------------------------- robotics case
def quadruped_rep() -> tuple[FiniteGroup, np.ndarray]:
    """Klein four group on 4 legs x 3 joints: s swaps left/right (hip abduction, joint 0 of each
    leg, changes sign), t swaps front/back, st does both."""
    legs = [("front", "left"), ("front", "right"), ("hind", "left"), ("hind", "right")]
    swap = {"left": "right", "right": "left", "front": "hind", "hind": "front"}

    def action(sagittal: bool, transversal: bool) -> np.ndarray:
        matrix = np.zeros((12, 12))
        for a, (fb, lr) in enumerate(legs):
            b = legs.index((swap[fb] if transversal else fb, swap[lr] if sagittal else lr))
            for joint in range(3):
                matrix[3 * b + joint, 3 * a + joint] = -1.0 if sagittal and joint == 0 else 1.0
        return matrix

    rep = np.array(
        [action(False, False), action(True, False), action(False, True), action(True, True)]
    )
    return FiniteGroup.from_matrices(rep, names=["e", "s", "t", "st"]), rep


def test_quadruped_joint_space_splits_into_four_three_dimensional_subspaces():
    group, rep = quadruped_rep()
    basis = isotypic_decomposition(group, rep)
    assert_valid(group, rep, basis)
    assert list(basis.dims) == [3, 3, 3, 3]
    assert all(s.irrep_dim == 1 and s.multiplicity == 3 for s in basis.subspaces)
    # each row is a synergy of one joint type across the four legs, with weights +-1/2
    for row in basis.T:
        support = np.flatnonzero(np.abs(row) > EXACT)
        assert len(support) == 4 and len({j % 3 for j in support}) == 1
        assert np.abs(np.abs(row[support]) - 0.5).max() < EXACT
    # the trivial subspace holds configurations every symmetry leaves unchanged
    trivial = basis.rows(0)
    assert np.abs(trivial @ rep - trivial[None]).max() < EXACT


# ----------------------------------------------------------------------------- canonicity
def test_decomposition_is_deterministic_and_canonical(monkeypatch):
    rng = np.random.default_rng(7)
    mats, group = group_of("D4")
    rep = direct_sum(group, [2, 1, 0, 1, 3])
    q = ortho_group.rvs(rep.shape[1], random_state=rng)
    hidden = q @ rep @ q.T
    first = isotypic_decomposition(group, hidden)
    isotypic_decomposition(group, regular_rep(group))  # unrelated work in between
    assert np.array_equal(isotypic_decomposition(group, hidden).T, first.T)
    rebuilt = FiniteGroup.from_matrices(mats.copy())
    monkeypatch.setattr(finite_group, "_IRREP_CACHE", {})
    monkeypatch.setattr(finite_group, "IRREP_SEED", 99)
    assert np.abs(isotypic_decomposition(rebuilt, hidden).T - first.T).max() < EXACT
    for s in first.subspaces:  # sign convention: first row of each copy leads with a + entry
        for a in range(s.start, s.stop, s.irrep_dim):
            row = first.T[a]
            lead = np.flatnonzero(np.abs(row) >= np.abs(row).max() - 1e-9)[0]
            assert row[lead] > 0


def test_rows_stay_aligned_with_coordinates_for_signed_permutations():
    _, group = group_of("D4")
    rep = regular_rep(group)
    basis = isotypic_decomposition(group, rep)
    # projecting e_0 onto the trivial subspace gives the all-equal vector
    assert np.abs(basis.rows(0) - np.full((1, 8), 1 / np.sqrt(8))).max() < EXACT
    # the 2-dim irrep's matrices have entries 0, +-1, so each of its rows uses half the elements
    two_dim = basis.rows(len(basis.subspaces) - 1)
    assert basis.subspaces[-1].irrep_dim == 2 and two_dim.shape == (4, 8)
    assert (np.count_nonzero(np.abs(two_dim) > EXACT, axis=1) == 4).all()


def test_fifty_dimensional_signed_permutation_rep_of_order_eight():
    _, group = group_of("D4")
    sign = real_irreps(group)[2].character
    parts = [regular_rep(group)] * 5 + [coset_rep(group, group.subgroup_generated([2]), sign)] * 2
    parts += [sign[:, None, None] * np.ones((8, 1, 1))] * 2
    rep = np.array([block_diag(*[p[g] for p in parts]) for g in range(8)])
    assert rep.shape == (8, 50, 50)
    basis = isotypic_decomposition(group, rep)
    assert_valid(group, rep, basis)


# ----------------------------------------------------------------------------- errors
def test_inputs_that_are_not_representations_are_rejected():
    mats, group = group_of("D4")
    with pytest.raises(RepresentationError, match="shape"):
        isotypic_decomposition(group, mats[:4])
    with pytest.raises(RepresentationError, match="homomorphism"):
        isotypic_decomposition(group, mats[[0, 2, 1, 3, 4, 5, 6, 7]])
    skew = np.array([[1.0, 0.5], [0.0, 1.0]])
    with pytest.raises(RepresentationError, match="orthogonal") as error:
        isotypic_decomposition(group, skew @ mats @ np.linalg.inv(skew))
    assert isinstance(error.value, MorphoidError) and isinstance(error.value, ValueError)
    with pytest.raises(RepresentationError, match="irreps"):
        isotypic_decomposition(group, mats, irreps=real_irreps(group)[:4])
