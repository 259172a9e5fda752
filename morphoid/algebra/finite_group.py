"""Finite groups by their Cayley table: structure, conjugacy classes and real irreps.

Paper, section "Background": a symmetry group ``G = {e, g_1, g_1^-1, ...}`` is closed under
composition and inversion and is characterised by its order ``|G|`` and its composition rules
("Group structure and subgroups": e.g. the Mini Cheetah's ``G = C2 x C2 x C2`` of order 8).
"Harmonic analysis and the isotypic decomposition": the irreducible representations (irreps)
of ``G`` are the building blocks of every representation.

Conventions: ``cayley[i, j]`` is the index of ``g_i g_j`` and element 0 is the identity ``e``.
Over the reals the endomorphism algebra of an irrep is R, C or H (``kind`` "real", "complex",
"quaternionic"): its character norm ``<chi, chi> = (1/|G|) sum_g chi(g)^2`` is 1, 2 or 4 and its
real Frobenius-Schur sum ``(1/|G|) sum_g chi(g^2)`` is 1, 0 or -2 (``chi + conj(chi)`` for a
complex pair, ``2 chi`` for a quaternionic one). ``D_n`` denotes the dihedral group of order 2n.
"""

from __future__ import annotations

import itertools
import math
from collections import Counter
from dataclasses import dataclass
from functools import cached_property

import numpy as np

from morphoid.errors import GroupTableError

MATRIX_ATOL = 1e-9  # entrywise distance below which two matrices are the same group element
EIGENVALUE_GAP = 1e-4  # relative gap separating commutant eigenspaces; closer ones are re-split
INTEGRALITY_TOL = 1e-6  # distance of a character inner product from the integer it must be
INDEPENDENCE_TOL = 1e-3  # Gram-Schmidt residual norm above which an orbit vector is kept
IRREP_SEED = 20240521  # seed of the random commutant elements, so real_irreps is deterministic
KINDS = {(1, 1): "real", (2, 0): "complex", (4, -2): "quaternionic"}  # (<chi,chi>, FS sum)
CHARACTER_NORMS = {kind: norm for (norm, _), kind in KINDS.items()}


def group_axiom_problems(cayley: np.ndarray) -> list[str]:
    """Every violated group axiom of a Cayley table (closure, identity, inverse, associativity)."""
    table = np.asarray(cayley)
    if table.ndim != 2 or table.shape[0] != table.shape[1] or table.shape[0] == 0:
        return [f"the Cayley table must be a non-empty (n, n) array, got shape {table.shape}"]
    if not np.issubdtype(table.dtype, np.integer):
        return [f"the Cayley table must hold integer element indices, got dtype {table.dtype}"]
    n, every = table.shape[0], np.arange(table.shape[0])
    outside = np.argwhere((table < 0) | (table >= n))
    if outside.size:
        i, j = outside[0]
        example = f"g{i} g{j} = {table[i, j]}"
        return [f"closure: {len(outside)} products are not in 0..{n - 1}, e.g. {example}"]
    problems = []
    if not ((table[0] == every).all() and (table[:, 0] == every).all()):
        problems.append("identity: row 0 and column 0 must be 0, 1, ..., n-1 (element 0 is e)")
    right_inverse = np.argmax(table == 0, axis=1)
    no_inverse = np.flatnonzero(~((table == 0).any(axis=1) & (table[right_inverse, every] == 0)))
    if no_inverse.size:
        problems.append(f"inverse: elements {no_inverse.tolist()} have no two-sided inverse")
    for i in range(n):  # (g_i g_j) g_k == g_i (g_j g_k), one i at a time to keep memory O(n^2)
        bad = np.argwhere(table[table[i]] != table[i][table])
        if bad.size:
            j, k = bad[0]
            problems.append(f"associativity: (g{i} g{j}) g{k} != g{i} (g{j} g{k})")
            break
    return problems


@dataclass(frozen=True, eq=False)
class FiniteGroup:
    """A finite group ``G`` by its Cayley table ``cayley[i, j] = g_i g_j``, element 0 being ``e``.

    Construction checks the group axioms and raises :class:`GroupTableError` listing all
    violations, so every instance is a group. Equality compares tables and names.
    """

    cayley: np.ndarray
    names: tuple[str, ...]

    def __post_init__(self):
        problems = group_axiom_problems(self.cayley)
        names = tuple(str(name) for name in self.names)
        n = np.shape(self.cayley)[0] if np.ndim(self.cayley) else 0
        if len(names) != n:
            problems.append(f"names: {len(names)} names for {n} elements")
        elif len(set(names)) != len(names):
            problems.append("names: element names must be unique")
        if problems:
            raise GroupTableError(problems)
        table = np.array(self.cayley, dtype=np.int64)
        table.setflags(write=False)
        object.__setattr__(self, "cayley", table)
        object.__setattr__(self, "names", names)

    def __eq__(self, other):
        if not isinstance(other, FiniteGroup):
            return NotImplemented
        return self.names == other.names and np.array_equal(self.cayley, other.cayley)

    def __hash__(self):
        return hash((self.cayley.tobytes(), self.names))

    @classmethod
    def from_matrices(cls, matrices, names=None, atol: float = MATRIX_ATOL) -> FiniteGroup:
        """Cayley table of a faithful set of matrices ``M_i`` (``M_0 = I``) closed under products.

        ``cayley[i, j] = k`` where ``max|M_i M_j - M_k| <= atol``; raises GroupTableError if
        two matrices coincide or a product is not in the set.
        """
        mats = np.asarray(matrices, dtype=float)
        if mats.ndim != 3 or mats.shape[1] != mats.shape[2] or len(mats) == 0:
            raise GroupTableError([f"matrices must have shape (n, d, d), got {mats.shape}"])
        n, d, _ = mats.shape
        if np.abs(mats[0] - np.eye(d)).max() > atol:
            raise GroupTableError(["identity: matrices[0] must be the identity matrix"])
        flat = mats.reshape(n, d * d)
        direction = np.random.default_rng(0).standard_normal(d * d)
        keys = flat @ direction
        by_key = np.argsort(keys)
        window = atol * np.abs(direction).sum()  # |key(A) - key(B)| <= window if A == B

        def find(row: np.ndarray) -> list[int]:
            key = row @ direction
            lo, hi = np.searchsorted(keys[by_key], [key - window, key + window])
            near = by_key[lo:hi]
            return [int(k) for k in near if np.abs(flat[k] - row).max() <= atol]

        problems = []
        duplicates = [(i, k) for i in range(n) for k in find(flat[i]) if k > i]
        if duplicates:
            problems.append(f"faithfulness: matrices {duplicates[:5]} coincide within atol={atol}")
        table = np.zeros((n, n), dtype=np.int64)
        for i in range(n):
            products = (mats[i] @ mats).reshape(n, d * d)
            for j in range(n):
                found = find(products[j])
                if not found:
                    problems.append(f"closure: M{i} M{j} is not one of the matrices")
                table[i, j] = found[0] if found else 0
        if problems:
            raise GroupTableError(problems)
        names = ("e", *(f"g{i}" for i in range(1, n))) if names is None else names
        return cls(table, tuple(names))

    @property
    def order(self) -> int:
        """``|G|``, the number of elements."""
        return self.cayley.shape[0]

    @property
    def identity(self) -> int:
        """Index of ``e`` (always 0)."""
        return 0

    @cached_property
    def inverses(self) -> np.ndarray:
        """``inverses[i]`` is the index of ``g_i^-1``."""
        return _read_only(np.argmax(self.cayley == 0, axis=1))

    def inverse(self, i: int) -> int:
        """Index of ``g_i^-1``."""
        return int(self.inverses[i])

    @cached_property
    def element_orders(self) -> np.ndarray:
        """``element_orders[i]``: the least ``k >= 1`` with ``g_i^k = e``."""
        every = np.arange(self.order)
        orders, power = np.zeros(self.order, dtype=np.int64), every  # power[i] = g_i^k
        for k in range(1, self.order + 1):
            orders[(power == 0) & (orders == 0)] = k
            if orders.all():
                break
            power = self.cayley[power, every]
        return _read_only(orders)

    @cached_property
    def conjugacy_classes(self) -> tuple[tuple[int, ...], ...]:
        """Classes ``{h g h^-1}``, each sorted, ordered by smallest element (``(e,)`` first)."""
        conjugates = self.cayley[self.cayley[:, :], self.inverses[:, None]]  # [h, g] = h g h^-1
        classes, seen = [], np.zeros(self.order, dtype=bool)
        for g in range(self.order):
            if not seen[g]:
                members = np.unique(conjugates[:, g])
                seen[members] = True
                classes.append(tuple(int(x) for x in members))
        return tuple(classes)

    @cached_property
    def class_index(self) -> np.ndarray:
        """``class_index[i]``: position of g_i's class in :attr:`conjugacy_classes`."""
        index = np.zeros(self.order, dtype=np.int64)
        for c, members in enumerate(self.conjugacy_classes):
            index[list(members)] = c
        return _read_only(index)

    @property
    def is_abelian(self) -> bool:
        """Whether ``g h = h g`` for all elements."""
        return bool((self.cayley == self.cayley.T).all())

    def subgroup_generated(self, elements) -> tuple[int, ...]:
        """Sorted elements of the subgroup ``<elements>`` (contains e)."""
        # sets of ints, not numpy.union1d: its first call imports numpy.ma, which nothing else
        # of an identification needs
        members, gens = {0}, [int(g) for g in elements]
        while gens:
            grown = members | {int(x) for x in self.cayley[np.ix_(sorted(members), gens)].ravel()}
            if len(grown) == len(members):
                break
            members = grown
        return tuple(sorted(members))

    @cached_property
    def generators(self) -> tuple[int, ...]:
        """A small generating set, chosen greedily and deterministically (the spec's generators).

        Each step adds the lowest-index element that enlarges the generated subgroup the most, so
        a cyclic group gets one generator and a dihedral group D_n a rotation of order n and a
        reflection (adding elements in index order instead would give D4 three).
        """
        gens, size = [], 1
        while size < self.order:
            sizes = [len(self.subgroup_generated([*gens, g])) for g in range(self.order)]
            best = int(np.argmax(sizes))
            gens, size = [*gens, best], sizes[best]
        return tuple(gens)

    def check_axioms(self) -> None:
        """Raise GroupTableError if the table violates a group axiom (construction already did)."""
        problems = group_axiom_problems(self.cayley)
        if problems:
            raise GroupTableError(problems)


def _read_only(array: np.ndarray) -> np.ndarray:
    array.setflags(write=False)
    return array


def subgroup(group: FiniteGroup, elements) -> FiniteGroup:
    """Make the subgroup on ``elements`` (closed, containing e) a group of its own, e first."""
    members = np.array(sorted(set(int(x) for x in elements)))
    position = np.full(group.order, -1)
    position[members] = np.arange(members.size)
    return FiniteGroup(
        position[group.cayley[np.ix_(members, members)]], tuple(group.names[i] for i in members)
    )


# ----------------------------------------------------------------------------- structure
def invariant_factors(group: FiniteGroup) -> tuple[int, ...]:
    """Invariant factors ``n_1 | n_2 | ...`` of an abelian group ``G = C_n1 x C_n2 x ...``.

    For each prime p, ``#{x : x^(p^k) = e} = p^(sum_i min(a_i, k))`` fixes the exponents ``a_i``
    of the p-primary cyclic factors; the invariant factors multiply them across primes.
    """
    if not group.is_abelian:
        raise ValueError("invariant factors exist only for abelian groups")
    return _combine_primary(_primary_exponents(group.order, group.element_orders))


def _combine_primary(primary: dict[int, list[int]]) -> tuple[int, ...]:
    """Invariant factors, ascending, from the exponents of the cyclic p-primary factors."""
    length = max((len(a) for a in primary.values()), default=0)
    padded = {p: sorted(a, reverse=True) + [0] * (length - len(a)) for p, a in primary.items()}
    factors = [math.prod(p ** a[j] for p, a in padded.items()) for j in range(length)]
    return tuple(sorted(factors)) or (1,)


def _primary_exponents(order: int, element_orders: np.ndarray) -> dict[int, list[int]]:
    exponents = {}
    for p in _prime_factors(order):
        top = _multiplicity(order, p)
        logs = [round(math.log(int((p**k % element_orders == 0).sum()), p)) for k in range(top + 1)]
        at_least = [logs[k] - logs[k - 1] for k in range(1, top + 1)]  # factors of order >= p^k
        exponents[p] = [sum(1 for c in at_least if c > j) for j in range(at_least[0])]
    return exponents


def _prime_factors(n: int) -> list[int]:
    return [p for p in range(2, n + 1) if n % p == 0 and all(p % q for q in range(2, p))]


def _multiplicity(n: int, p: int) -> int:
    return 0 if n % p else 1 + _multiplicity(n // p, p)


def _named_nonabelian(group: FiniteGroup) -> str | None:
    """Name a non-abelian group by a cyclic subgroup of index 2 or by element-order statistics.

    D_m: some element of order |G|/2 and only involutions outside its subgroup; Dic_m (Q_2^k):
    only elements of order 4 outside it. A4, S4, A5: each element-order statistic below occurs
    for exactly one group of that order (e.g. 8 elements of order 3 force 4 Sylow 3-subgroups).
    """
    n, orders = group.order, group.element_orders
    for g in np.flatnonzero(orders == n // 2) if n % 2 == 0 else ():
        outside = np.setdiff1d(np.arange(n), group.subgroup_generated([g]))
        if (orders[outside] == 2).all():
            return f"D{n // 2}"
        if (orders[outside] == 4).all():
            return f"Q{n}" if n & (n - 1) == 0 else f"Dic{n // 4}"
    statistics = {
        (12, ((1, 1), (2, 3), (3, 8))): "A4",
        (24, ((1, 1), (2, 9), (3, 8), (4, 6))): "S4",
        (60, ((1, 1), (2, 15), (3, 20), (5, 24))): "A5",
    }
    return statistics.get((n, tuple(sorted(Counter(orders.tolist()).items()))))


def _normal_subgroups(group: FiniteGroup) -> list[tuple[int, ...]]:
    closures = {group.subgroup_generated(c) for c in group.conjugacy_classes}
    normal, frontier = set(closures), list(closures)
    while frontier:  # every normal subgroup is a product of normal closures of classes
        joined = {
            tuple(int(x) for x in np.unique(group.cayley[np.ix_(a, b)]))
            for a in frontier
            for b in closures
        }
        frontier = list(joined - normal)
        normal |= joined
    return sorted(normal, key=lambda s: (len(s), s))


def _indecomposable_factors(group: FiniteGroup) -> list[FiniteGroup]:
    """Factors of ``G = H_1 x ... x H_r`` with no H_i a direct product (unique by Krull-Schmidt)."""
    normal = _normal_subgroups(group)
    for a in normal:
        for b in normal:
            if (
                1 < len(a) < group.order
                and len(a) * len(b) == group.order
                and set(a) & set(b) == {0}
            ):
                return _indecomposable_factors(subgroup(group, a)) + _indecomposable_factors(
                    subgroup(group, b)
                )
    return [group]


def structure_label(group: FiniteGroup) -> str:
    """Isomorphism type: "C6", "C2xC4", "D4" (order 8), "Q8", "A4", "D4xC2", ... or "G(order n)".

    Abelian groups by invariant factors; non-abelian ones by name if recognised, else by their
    direct factors (non-abelian named factors, then the abelian part's invariant factors).
    """
    if group.is_abelian:
        return "x".join(f"C{f}" for f in invariant_factors(group))
    named = _named_nonabelian(group)
    if named:
        return named
    factors = _indecomposable_factors(group)
    names = [(f.order, _named_nonabelian(f)) for f in factors if not f.is_abelian]
    if len(factors) == 1 or any(name is None for _, name in names):
        return f"G(order {group.order})"
    primary: dict[int, list[int]] = {}
    for f in factors:
        if f.is_abelian:  # an indecomposable abelian group is cyclic of prime-power order
            p = _prime_factors(f.order)[0]
            primary.setdefault(p, []).append(_multiplicity(f.order, p))
    abelian = [f"C{q}" for q in _combine_primary(primary)] if primary else []
    return "x".join([name for _, name in sorted(names)] + abelian)


def describe_structure(group: FiniteGroup) -> str:
    """Structure with the order beside it, e.g. "D4 (order 8)"."""
    label = structure_label(group)
    return label if label.startswith("G(") else f"{label} (order {group.order})"


# ----------------------------------------------------------------------------- real irreps
@dataclass(frozen=True, eq=False)
class Irrep:
    """A real irreducible representation ``rho_k: G -> O(dim)`` with its character and kind.

    ``matrices[g]`` is orthogonal and ``matrices[g h] = matrices[g] @ matrices[h]``;
    ``character[g] = tr matrices[g]``; ``kind`` is the type of its endomorphism algebra.
    """

    name: str
    dim: int
    kind: str
    matrices: np.ndarray
    character: np.ndarray

    @property
    def character_norm(self) -> int:
        """``<chi, chi> = dim_R End_G(V) = 1, 2, 4`` for real, complex, quaternionic kind."""
        return CHARACTER_NORMS[self.kind]


_IRREP_CACHE: dict[bytes, tuple[Irrep, ...]] = {}


def real_irreps(group: FiniteGroup) -> tuple[Irrep, ...]:
    """All real irreps of ``G``: trivial first, then by (dim, -character) (deterministic).

    Splits the regular representation ``L_g e_h = e_(gh)`` into eigenspaces of random symmetric
    elements ``A = sum_k c_k R_k`` (``c_k = c_(k^-1)``) of its commutant, the right
    multiplications ``R_k e_h = e_(hk)``; eigenspaces that are not irreducible (an accidental
    near-degeneracy) are split again. The regular representation contains irrep k
    ``dim_k / <chi_k, chi_k>`` times, so ``sum_k dim_k^2 / <chi_k, chi_k> = |G|``.
    """
    key = group.cayley.tobytes()
    if key not in _IRREP_CACHE:
        _IRREP_CACHE[key] = _compute_real_irreps(group)
    return _IRREP_CACHE[key]


def character_table(group: FiniteGroup) -> tuple[tuple[tuple[int, ...], ...], np.ndarray]:
    """``(classes, table)`` with ``table[k, c]`` the real character of irrep k on class c."""
    representatives = [members[0] for members in group.conjugacy_classes]
    table = np.array([irrep.character[representatives] for irrep in real_irreps(group)])
    return group.conjugacy_classes, _read_only(table)


def _compute_real_irreps(group: FiniteGroup) -> tuple[Irrep, ...]:
    n, table, every = group.order, group.cayley, np.arange(group.order)
    acting = table[group.inverses]  # (L_g x)[i] = x[g^-1 i] = x[acting[g, i]]
    rng = np.random.default_rng(IRREP_SEED)
    found, pending = [], [np.eye(n)]
    for _ in range(64 * n):
        if not pending:
            break
        basis = pending.pop(0)
        coefficients = rng.standard_normal(n)
        coefficients = coefficients + coefficients[group.inverses]
        commutant = np.zeros((n, n))
        commutant[table, every[:, None]] = coefficients[None, :]  # A[h k, h] = c_k
        values, vectors = np.linalg.eigh(basis.T @ commutant @ basis)
        cuts = np.flatnonzero(np.diff(values) > EIGENVALUE_GAP * max(1.0, np.abs(values).max()))
        for block in np.split(vectors, cuts + 1, axis=1):
            space = basis @ block
            projector = space @ space.T
            character = projector[acting, every].sum(axis=1)  # tr(L_g P) = sum_i P[g^-1 i, i]
            norm, indicator = character @ character / n, character[table[every, every]].sum() / n
            kind = KINDS.get((round(norm), round(indicator)))
            integral = max(abs(norm - round(norm)), abs(indicator - round(indicator)))
            if kind is None or integral > INTEGRALITY_TOL:
                pending.append(space)
            else:
                found.append((character, kind, space))
    if pending:
        raise RuntimeError(f"could not split the regular representation of a group of order {n}")
    classes: list[tuple[np.ndarray, list]] = []  # equivalent irreps share their character
    for character, kind, space in found:
        same = [members for c, members in classes if np.abs(c - character).max() < 1e-6]
        if same:
            same[0].append((kind, space))
        else:
            classes.append((character, [(kind, space)]))
    classes.sort(key=lambda item: (round(item[0][0]), tuple(-np.round(item[0], 6))))
    irreps = []
    for _, copies in classes:
        kind, space = copies[0]
        dim = space.shape[1]
        if len(copies) != dim // CHARACTER_NORMS[kind]:
            raise RuntimeError(f"irrep of dim {dim} found {len(copies)} times in the regular rep")
        matrices = np.einsum("ia,gib->gab", space, space[acting])
        matrices = _canonical_form(matrices, CHARACTER_NORMS[kind])
        irreps.append((dim, kind, matrices))
    if sum(d * d // CHARACTER_NORMS[k] for d, k, _ in irreps) != n:
        raise RuntimeError(f"real irreps of a group of order {n} do not fill its regular rep")
    names = _irrep_names([d for d, _, _ in irreps])
    return tuple(
        Irrep(name, d, kind, _read_only(_snap(m)), _read_only(_snap(np.trace(m, 0, 1, 2))))
        for name, (d, kind, m) in zip(names, irreps, strict=True)
    )


def _snap(values: np.ndarray) -> np.ndarray:
    """Round entries within 1e-14 of an integer to it (and -0.0 to 0.0): tables read cleanly."""
    nearest = np.round(values)
    return np.where(np.abs(values - nearest) < 1e-14, nearest, values) + 0.0


def _canonical_form(matrices: np.ndarray, norm: int) -> np.ndarray:
    """Conjugate an orthogonal irrep into a basis fixed by the group, not by the random seed.

    The first basis vector ``v`` is a unit vector of the first eigenspace ``rho(g) v = +-v``
    (g in index order), or else common fixed space of a pair ``g, h``, whose real dimension
    is ``norm = <chi, chi>``; the rest is Gram-Schmidt of the orbit ``rho(g) v``. Such a space
    is one line over the commutant D = R, C or H, whose unit elements move any unit ``v`` in
    it to any other and commute with every ``rho(g)``, so the matrices do not depend on ``v``.
    Irreps with no such space (none among the groups tested) keep the seeded basis.
    """
    dim = matrices.shape[1]
    if dim == 1:
        return np.sign(matrices)
    start = _line_over_commutant(matrices, norm)
    basis = start[:, None]
    for rho in matrices[1:]:
        if basis.shape[1] == dim:
            break
        w = rho @ start
        for _ in range(2):
            w = w - basis @ (basis.T @ w)
        if np.linalg.norm(w) > INDEPENDENCE_TOL:
            basis = np.column_stack([basis, w / np.linalg.norm(w)])
    return np.einsum("ai,gab,bj->gij", basis, matrices, basis)


def _line_over_commutant(matrices: np.ndarray, norm: int) -> np.ndarray:
    dim = matrices.shape[1]
    for rho in matrices:
        values, vectors = np.linalg.eigh(0.5 * (rho + rho.T))  # eigenvalues cos(angle)
        for lam in (1.0, -1.0):
            hits = np.flatnonzero(np.abs(values - lam) < 1e-6)
            if hits.size == norm:
                return vectors[:, hits[0]]
    for a, b in itertools.combinations(matrices[1:], 2):
        _, singular, vt = np.linalg.svd(np.vstack([a - np.eye(dim), b - np.eye(dim)]))
        if np.sum(singular < 1e-6) == norm:
            return vt[-1]
    return np.eye(dim)[0]


def _irrep_names(dims: list[int]) -> list[str]:
    """Name irreps by real dimension: "A" (trivial), "A1", ..., then E, T, G, H, R<dim>.

    Dims 2, 3, 4, 5 take E, T, G, H, indexed from 1 when several (E1, E2); larger dims
    "R<dim>", e.g. "R6" or "R6_2".
    """
    names = []
    for dim in dims:
        letter = {1: "A", 2: "E", 3: "T", 4: "G", 5: "H"}.get(dim, f"R{dim}")
        same, seen = dims.count(dim), sum(1 for d in dims[: len(names)] if d == dim)
        if dim == 1:
            names.append("A" if seen == 0 else f"A{seen}")
        elif same == 1:
            names.append(letter)
        else:
            names.append(f"{letter}{'_' if dim > 5 else ''}{seen + 1}")
    return names
