"""Isotypic decomposition of an orthogonal representation of a finite group.

Paper, section "Background", "Harmonic analysis and the isotypic decomposition" (eq.
isotypic_decomposition) and section "Dynamics' harmonic analysis" (eq. decomp_joint_space_rep):
an orthogonal change of basis ``T`` splits ``X = X_1 (+)^perp ... (+)^perp X_K`` with

    T rho(g) T^T = rho_1(g) (+) ... (+) rho_K(g),   rho_k ~ irrep_k (+) ... (+) irrep_k (m_k times).

For a real irrep k of real dimension ``d_k`` and character norm ``<chi_k, chi_k> = 1, 2, 4``
(real, complex, quaternionic kind), with ``<a, b> = (1/|G|) sum_g a(g) b(g)``,

    m_k = <chi_rho, chi_k> / <chi_k, chi_k>,
    P_k = d_k / (|G| <chi_k, chi_k>) sum_g chi_k(g) rho(g)   (orthogonal projector onto X_k).

Each copy of irrep k in ``X_k`` is the image of an isometric intertwiner ``B = Phi / |Phi e_1|``,
``Phi = (1/|G|) sum_g rho(g) x e_b^T sigma_k(g)^T``: ``rho(g) Phi = Phi sigma_k(g)`` and, by
Schur, ``Phi^T Phi = c I``. Taking ``x`` = the standard basis vectors ``e_1, e_2, ...``
projected into what is left of ``X_k`` keeps the rows of ``T`` aligned with the coordinates
(joints), and ``T_k rho(g) T_k^T = sigma_k(g) (+) ... (+) sigma_k(g)``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from morphoid.algebra.finite_group import INTEGRALITY_TOL, FiniteGroup, Irrep, real_irreps
from morphoid.errors import RepresentationError

REPRESENTATION_ATOL = 1e-10  # max residual of rho(g s) = rho(g) rho(s) and rho(s) rho(s)^T = I
COPY_TOL = 1e-3  # least |Phi e_1| of an accepted intertwiner (smaller ones lose digits)
SIGN_TIE_TOL = 1e-9  # entries this close to the largest magnitude tie for the sign convention


@dataclass(frozen=True)
class IsotypicSubspace:
    """Isotypic subspace ``X_k``: ``multiplicity`` copies of one irrep; rows ``start:stop`` of T."""

    index: int
    irrep: str
    irrep_dim: int
    multiplicity: int
    dim: int
    kind: str
    start: int
    stop: int


@dataclass(frozen=True, eq=False)
class IsotypicBasis:
    """Orthogonal ``T`` (``x_iso = T @ x``) whose rows are grouped by isotypic subspace."""

    T: np.ndarray
    subspaces: tuple[IsotypicSubspace, ...]
    dims: np.ndarray

    def rows(self, k: int) -> np.ndarray:
        """``T_k``: the rows of T spanning subspace k, shape ``(dim_k, d)``."""
        return self.T[self.subspaces[k].start : self.subspaces[k].stop]

    def projector(self, k: int) -> np.ndarray:
        """Orthogonal projector ``P_k = T_k^T T_k`` onto subspace k."""
        return self.rows(k).T @ self.rows(k)

    def blocks(self, rep: np.ndarray) -> list[np.ndarray]:
        """Per subspace k, the ``(|G|, dim_k, dim_k)`` matrices ``T_k rep[g] T_k^T``."""
        return [self.rows(k) @ np.asarray(rep) @ self.rows(k).T for k in range(len(self.subspaces))]


def isotypic_decomposition(
    group: FiniteGroup, rep: np.ndarray, irreps=None, atol: float = REPRESENTATION_ATOL
) -> IsotypicBasis:
    """Isotypic basis of the orthogonal representation ``rep`` (shape ``(|G|, d, d)``).

    Subspaces follow the irreps' order (trivial first); absent irreps are omitted. Within a
    subspace each copy of the irrep fills consecutive rows and carries the irrep's own matrices.
    Sign convention: each copy is flipped so that the largest-magnitude entry of its first row
    (lowest index among ties) is positive. ``atol`` bounds the homomorphism and orthogonality
    residuals accepted in ``rep``. Raises RepresentationError.
    """
    irreps = real_irreps(group) if irreps is None else tuple(irreps)
    rep = _checked_rep(group, rep, atol)
    d = rep.shape[1]
    multiplicities = _multiplicities(rep, irreps)
    projectors = _character_projectors(rep, irreps)
    rows, subspaces = [], []
    for irrep, m, projector in zip(irreps, multiplicities, projectors, strict=True):
        if m == 0:
            continue
        copies = _irrep_copies(rep, irrep, m, projector)
        start = sum(s.dim for s in subspaces)
        dim = m * irrep.dim
        subspaces.append(
            IsotypicSubspace(
                index=len(subspaces),
                irrep=irrep.name,
                irrep_dim=irrep.dim,
                multiplicity=m,
                dim=dim,
                kind=irrep.kind,
                start=start,
                stop=start + dim,
            )
        )
        rows.extend(copy.T for copy in copies)
    T = np.vstack(rows) if rows else np.zeros((0, d))
    if T.shape[0] != d:
        raise RepresentationError(
            [
                f"the irreps given span {T.shape[0]} of the {d} dimensions "
                f"of rep: pass every real irrep of the group (real_irreps)"
            ]
        )
    T.setflags(write=False)
    dims = np.array([s.dim for s in subspaces], dtype=np.int64)
    dims.setflags(write=False)
    return IsotypicBasis(T, tuple(subspaces), dims)


def validate_decomposition(
    group: FiniteGroup, rep: np.ndarray, basis: IsotypicBasis, irreps=None
) -> dict[str, float]:
    """Residuals of an isotypic basis, each 0 up to rounding for a correct one.

    "orthogonality": ``max|T T^T - I|``; "block_diagonal": largest entry of ``T rho(g) T^T``
    outside the subspaces' diagonal blocks; "projector": ``max|T_k^T T_k - P_k|`` with the
    character projector P_k; "multiplicity": largest gap between ``m_k = <chi_rho, chi_k> /
    <chi_k, chi_k>`` and the subspace's ``dim / irrep_dim`` (0 for omitted irreps);
    "irrep_copies": ``max|B rho(g) B^T - sigma_k(g)|`` over the copies B (consecutive
    ``irrep_dim`` rows) of each subspace, which is 0 for the bases built here.
    """
    irreps = real_irreps(group) if irreps is None else tuple(irreps)
    rep, T = np.asarray(rep, dtype=float), basis.T
    by_name = {irrep.name: irrep for irrep in irreps}
    in_basis = T @ rep @ T.T
    off_block = np.ones((T.shape[0], T.shape[0]), dtype=bool)
    projector, copies = 0.0, 0.0
    projectors = dict(zip(by_name, _character_projectors(rep, irreps), strict=True))
    for k, s in enumerate(basis.subspaces):
        off_block[s.start : s.stop, s.start : s.stop] = False
        projector = max(projector, np.abs(basis.projector(k) - projectors[s.irrep]).max())
        for a in range(s.start, s.stop, s.irrep_dim):
            block = in_basis[:, a : a + s.irrep_dim, a : a + s.irrep_dim]
            copies = max(copies, np.abs(block - by_name[s.irrep].matrices).max())
    found = {s.irrep: s.dim / s.irrep_dim for s in basis.subspaces}
    expected = _multiplicities(rep, irreps, exact=False)
    return {
        "orthogonality": float(np.abs(T @ T.T - np.eye(T.shape[0])).max(initial=0.0)),
        "block_diagonal": float(np.abs(in_basis[:, off_block]).max(initial=0.0)),
        "projector": float(projector),
        "multiplicity": float(
            max(abs(m - found.get(i.name, 0.0)) for i, m in zip(irreps, expected, strict=True))
        ),
        "irrep_copies": float(copies),
    }


def _checked_rep(group: FiniteGroup, rep, atol: float) -> np.ndarray:
    """``rep`` as a float array, after checking it is an orthogonal representation.

    Checking ``rho(g s) = rho(g) rho(s)`` for all g and the generators s suffices: every h is a
    word in the generators.
    """
    rep = np.asarray(rep, dtype=float)
    n = group.order
    if rep.ndim != 3 or rep.shape[0] != n or rep.shape[1] != rep.shape[2]:
        raise RepresentationError(
            [f"rep must have shape ({n}, d, d) for a group of order {n}, got {rep.shape}"]
        )
    problems = []
    eye = np.eye(rep.shape[1])
    if np.abs(rep[0] - eye).max(initial=0.0) > atol:
        problems.append("identity: rep[0] is not the identity matrix")
    for s in group.generators:
        residual = np.abs(rep[group.cayley[:, s]] - rep @ rep[s]).max(initial=0.0)
        if residual > atol:
            problems.append(
                f"homomorphism: max|rep[g {group.names[s]}] - rep[g] rep[{group.names[s]}]| "
                f"= {residual:.2e} > atol={atol:.0e}"
            )
        orthogonal = np.abs(rep[s] @ rep[s].T - eye).max(initial=0.0)
        if orthogonal > atol:
            problems.append(
                f"orthogonality: rep[{group.names[s]}] is not orthogonal "
                f"(residual {orthogonal:.2e}); orthogonalise it with an invariant inner product"
            )
    if problems:
        raise RepresentationError(problems)
    return rep


def _multiplicities(rep: np.ndarray, irreps, exact: bool = True):
    """``m_k = <chi_rho, chi_k> / <chi_k, chi_k>`` (rounded and checked if ``exact``)."""
    character = np.trace(rep, axis1=1, axis2=2)
    values = [
        character @ irrep.character / (len(character) * irrep.character_norm) for irrep in irreps
    ]
    if not exact:
        return values
    off = [
        (irrep.name, m)
        for irrep, m in zip(irreps, values, strict=True)
        if abs(m - round(m)) > INTEGRALITY_TOL
    ]
    if off:
        raise RepresentationError(
            [
                f"multiplicity of irrep {name} is {m:.6f}, not an integer: rep is "
                f"not a representation of this group"
                for name, m in off
            ]
        )
    return [int(round(m)) for m in values]


def _character_projectors(rep: np.ndarray, irreps) -> np.ndarray:
    """``P_k = d_k / (|G| <chi_k, chi_k>) sum_g chi_k(g) rho(g)`` for every irrep, stacked."""
    n, d = rep.shape[0], rep.shape[1]
    weights = np.array(
        [irrep.character * irrep.dim / (n * irrep.character_norm) for irrep in irreps]
    )
    return (weights @ rep.reshape(n, d * d)).reshape(len(irreps), d, d)


def _irrep_copies(
    rep: np.ndarray, irrep: Irrep, multiplicity: int, projector: np.ndarray
) -> list[np.ndarray]:
    """Find ``multiplicity`` orthonormal intertwiners B, ``(d, dim)``, ``B^T rho(g) B = sigma(g)``.

    Candidates are ``x = e_i`` projected into ``X_k`` minus the copies found so far, for i in
    order (the same i again while it still yields a copy), then column b = 0, 1, ... of the
    intertwiner; the first one of norm at least COPY_TOL is taken, else the largest one.
    """
    n, d = rep.shape[0], rep.shape[1]
    copies: list[np.ndarray] = []
    found = np.zeros((d, 0))
    i = 0
    while len(copies) < multiplicity:
        best, best_norm = None, 0.0
        for j in range(i, d):
            x = projector[:, j]
            for _ in range(2):  # twice is enough (Kahan-Parlett)
                x = x - found @ (found.T @ x)
            if np.linalg.norm(x) <= max(best_norm, 1e-12):  # |Phi e_1| <= |x|: cannot do better
                continue
            if irrep.dim == 1:  # Phi = P_k x = x
                candidates = [x[:, None]]
            else:
                weighted = np.einsum("gi,gab->iab", rep @ x, irrep.matrices) / n  # Phi per b
                candidates = [weighted[:, :, b] for b in range(irrep.dim)]
            for phi in candidates:
                norm = np.linalg.norm(phi[:, 0])
                if norm > best_norm:
                    best, best_norm = phi, norm
                if norm >= COPY_TOL:
                    break
            if best_norm >= COPY_TOL:
                i = j
                break
        if best is None or best_norm < 1e-8:
            raise RepresentationError(
                [
                    f"could not find copy {len(copies) + 1} of irrep {irrep.name} "
                    f"(multiplicity {multiplicity}): rep and irreps disagree"
                ]
            )
        copy = _sign_convention(best / best_norm)
        copies.append(copy)
        found = np.column_stack([found, copy])
    return copies


def _sign_convention(copy: np.ndarray) -> np.ndarray:
    """Flip a copy so its first row's largest-magnitude entry (lowest index on ties) is > 0.

    The whole copy is flipped, which keeps ``B^T rho(g) B = sigma(g)``.
    """
    first = copy[:, 0]
    magnitude = np.abs(first)
    lead = int(np.flatnonzero(magnitude >= magnitude.max() - SIGN_TIE_TOL)[0])
    return copy if first[lead] > 0 else -copy
