"""Named group representations of a robot's symmetry group, as matrices per element.

Paper, section "Background" (group representations, direct sums) and the applications' data
augmentation: every quantity a user transforms has a representation ``rho: G -> O(d)``, one
``(d, d)`` matrix per element in the order of ``group.elements``, with
``rho(g h) = rho(g) rho(h)``. The names, and the conventions of the spec (``X_g = (R_g, 0)``):

- ``Q_js``: joint positions, the *affine* action ``g.q = A_g q + b_g`` with
  ``(g.q)_i = sign_i q[perm_i] + offset_i``; a continuous joint stored as ``(cos t, sin t)`` gets
  the block ``[[cos o, -s sin o], [sin o, s cos o]]`` and no offset. Revolute angles compare
  modulo 2 pi (``periodic``); the isotypic decomposition is that of the linear part ``A_g``.
  A ball joint's quaternion ``(x, y, z, w)`` gets the block ``diag(B, 1)`` (its rotation Q maps
  to ``B Q B^T``, :mod:`morphoid.symmetry.joint_action`).
- ``TqQ_js``: joint velocities, accelerations and torques, ``(g.v)_i = sign_i v[perm_i]``; a
  ball joint's angular velocity (3 coordinates) gets the block ``B``.
- ``R3``: vectors, ``R_g``; ``R3_pseudo``: pseudo-vectors (angular velocity and momentum),
  ``det(R_g) R_g``; ``E3``: homogeneous points ``[p; 1]``, ``diag(R_g, 1)``.
- ``base_twist``: the base twist ``(v, w)`` in the base frame, ``diag(R_g, det(R_g) R_g)``. The base
  pose itself is acted on by conjugation, see :func:`act_base_pose`.
- each branch label (``b1``, ...) and ``legs`` (the branch type with the most instances): the
  permutation of the branch instances, ``P_g e_a = e_b`` when instance a goes to b (per-leg
  contact states); ``legs*R3`` and ``legs*R3_pseudo``: per-foot positions and forces,
  ``P_g (x) R_g`` with the instances' 3-vectors stacked one after the other.
- ``regular``: ``L_g e_h = e_(g h)``; each real irrep by its name (``A``, ``A1``, ``E``, ...);
  ``trivial`` and ``invariant``: the 1-dimensional trivial representation.
- ``a+b`` is the direct sum (block diagonal) and ``a*b`` the tensor (Kronecker) product of linear
  representations, e.g. ``TqQ_js+TqQ_js+R3+R3_pseudo``.

The fixed names live in the REPRESENTATIONS registry (one decorated builder each); the names
that come from the group (``legs``, branch labels, irreps) are looked up after them.
"""

from __future__ import annotations

import dataclasses
import functools
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from morphoid.algebra.finite_group import FiniteGroup, structure_label
from morphoid.algebra.isotypic import IsotypicBasis, isotypic_decomposition
from morphoid.algebra.point_group import schoenflies
from morphoid.errors import SubgroupError, UnknownRepresentation
from morphoid.symmetry.action import joint_space_affine, signed_permutation
from morphoid.symmetry.element_selection import element_names, select_elements

if TYPE_CHECKING:
    from morphoid.symmetry.group import SymmetryGroup

SNAP_TOL = 1e-12  # matrix entries this close to -1, 0 or 1 are set to it (cos(pi) leaves 1e-16)


@dataclass(frozen=True, eq=False)
class Representation:
    """``g.x = matrices[g] @ x + offsets[g]`` for each element g (index in ``group.elements``).

    ``matrices`` is ``(|G|, d, d)``, orthogonal, with ``matrices[g h] = matrices[g] matrices[h]``;
    ``offsets`` is ``(|G|, d)`` and zero except for ``Q_js``, whose coordinates flagged in
    ``periodic`` are angles [rad] compared modulo 2 pi. ``coordinates`` names each coordinate
    (a joint, ``FL_HAA.x``, ...), ``owners`` the branch instance (its root joint's name) each
    coordinate belongs to, or "" when it belongs to none.
    """

    name: str
    matrices: np.ndarray
    offsets: np.ndarray
    periodic: np.ndarray
    coordinates: tuple[str, ...]
    owners: tuple[str, ...]
    group: FiniteGroup = field(repr=False)

    @property
    def dim(self) -> int:
        """d, the dimension of the represented space."""
        return self.matrices.shape[1]

    @property
    def is_affine(self) -> bool:
        """Whether some element has a non-zero offset (only ``Q_js`` can)."""
        return bool(np.any(self.offsets))

    def act(self, element: int, x: np.ndarray) -> np.ndarray:
        """``g.x`` for ``x`` of shape ``(d,)`` or ``(N, d)`` (angles are not wrapped)."""
        x = np.asarray(x, dtype=float)
        return x @ self.matrices[element].T + self.offsets[element]

    def isotypic_decomposition(self) -> IsotypicBasis:
        """Isotypic basis of the (linear part of the) representation, see morphoid.algebra.isotypic."""
        return isotypic_decomposition(self.group, self.matrices)

    def __add__(self, other: Representation) -> Representation:
        return direct_sum([self, other])


def act_base_pose(R: np.ndarray, X: np.ndarray) -> np.ndarray:
    """The base pose after the symmetry: ``X_g X_B X_g^-1`` with ``X_g = (R, 0)``.

    ``X`` is a ``(4, 4)`` homogeneous pose (or a ``(N, 4, 4)`` stack): the position maps to
    ``R p`` and the orientation to ``R R_B R^T``, a proper rotation even when ``det R = -1``.
    """
    X_g = np.eye(4)
    X_g[:3, :3] = R
    X_g_inverse = np.eye(4)
    X_g_inverse[:3, :3] = np.asarray(R).T
    return X_g @ np.asarray(X, dtype=float) @ X_g_inverse


def block_diag(*blocks) -> np.ndarray:
    """The block-diagonal matrix of square blocks (scalars count as 1x1).

    scipy.linalg's would cost 0.2 s of import on every ``morphoid identify``.
    """
    blocks = [np.atleast_2d(np.asarray(b, dtype=float)) for b in blocks]
    n = sum(b.shape[0] for b in blocks)
    out, k = np.zeros((n, n)), 0
    for b in blocks:
        out[k:k + b.shape[0], k:k + b.shape[1]] = b
        k += b.shape[0]
    return out


def valid_names(group: SymmetryGroup) -> list[str]:
    """Every single name ``representation`` accepts (combine them with ``+`` and ``*``)."""
    branches = [b.label for b in group.branches]
    products = [f"{b}*{v}" for b in (["legs"] if branches else []) for v in ("R3", "R3_pseudo")]
    return [*REPRESENTATIONS, *branches, *(["legs"] if branches else []), *products,
            *(irrep.name for irrep in group.irreps)]


MAX_TERMS = 256  # terms of a direct sum named on the command line
MAX_DIM = 4096  # dimension of a named representation (|G| x dim x dim matrices are built)


def representation(group: SymmetryGroup, name: str) -> Representation:
    """The named representation (see the module docstring), e.g. ``"TqQ_js+R3"``.

    Raises UnknownRepresentation listing the valid names.
    """
    terms = [term.strip() for term in str(name).split("+")]
    if len(terms) > MAX_TERMS:
        raise UnknownRepresentation(f"representation {str(name)[:60]}...: {len(terms)} terms, over the "
                                    f"limit of {MAX_TERMS}; use a product such as legs*R3")
    reps = [_product(group, term, name) for term in terms]
    dim = sum(r.dim for r in reps)
    if dim > MAX_DIM:
        raise UnknownRepresentation(f"representation {str(name)[:60]}: {dim} dimensions, over the limit "
                                    f"of {MAX_DIM} (its matrices take |G| x dim^2 numbers); use fewer terms")
    rep = reps[0] if len(reps) == 1 else direct_sum(reps)
    return dataclasses.replace(rep, name="+".join(terms))


def direct_sum(reps: list[Representation]) -> Representation:
    """``rho_1 (+) rho_2 (+) ...``: block-diagonal matrices, concatenated offsets."""
    group = reps[0].group
    if any(r.group != group for r in reps):
        raise UnknownRepresentation("direct sum of representations of different groups")
    matrices = np.array([block_diag(*(r.matrices[g] for r in reps)) for g in range(group.order)])
    return Representation(
        name="+".join(r.name for r in reps),
        matrices=matrices,
        offsets=np.concatenate([r.offsets for r in reps], axis=1),
        periodic=np.concatenate([r.periodic for r in reps]),
        coordinates=sum((r.coordinates for r in reps), ()),
        owners=sum((r.owners for r in reps), ()),
        group=group,
    )


def tensor_product(a: Representation, b: Representation) -> Representation:
    """``rho_a (x) rho_b`` (Kronecker product per element) of two linear representations."""
    for rep in (a, b):
        if rep.is_affine:
            raise UnknownRepresentation(
                f"{rep.name} is affine (joint offsets), so it has no tensor product: "
                f"use TqQ_js, or centre the joint positions first"
            )
    matrices = np.einsum("gij,gkl->gikjl", a.matrices, b.matrices)
    d = a.dim * b.dim
    return Representation(
        name=f"{a.name}*{b.name}",
        matrices=matrices.reshape(a.group.order, d, d),
        offsets=np.zeros((a.group.order, d)),
        periodic=np.zeros(d, dtype=bool),
        coordinates=tuple(f"{x}.{y}" for x in a.coordinates for y in b.coordinates),
        owners=tuple(
            p if not q else (q if not p else "") for p in a.owners for q in b.owners
        ),
        group=a.group,
    )


def restrict(group: SymmetryGroup, selection) -> SymmetryGroup:
    """The subgroup on the selected elements as a SymmetryGroup of its own (identity first).

    ``selection`` is read by :func:`~morphoid.symmetry.element_selection.select_elements` (names, ``all``
    or ``gravity``; an empty one is the trivial group). Elements keep their names and actions; the
    Cayley table, generators, structure label and point group are recomputed, and the artifacts
    dropped. Raises UnknownElement for a name the group lacks, SubgroupError if the elements are
    not closed under composition.
    """
    names = element_names(selection, group.names)
    full = group.finite_group
    members = sorted(set(select_elements(group, names))) if names else [0]
    closure = full.subgroup_generated(members)
    if len(closure) != len(members):
        missing = [group.names[i] for i in closure if i not in members]
        raise SubgroupError(
            f"elements {', '.join(group.names[i] for i in members)} are not closed under "
            f"composition: add {', '.join(missing)}"
        )
    position = np.full(group.order, -1)
    position[members] = np.arange(len(members))
    cayley = position[group.cayley[np.ix_(members, members)]]
    sub = FiniteGroup(cayley, tuple(group.names[i] for i in members))
    elements = tuple(group.elements[i] for i in members)
    return dataclasses.replace(
        group,
        elements=elements,
        cayley=cayley,
        generators=tuple(sub.names[i] for i in sub.generators),
        label=structure_label(sub),
        point_group=schoenflies([e.R for e in elements]),
        branch_permutations={e.name: group.branch_permutations.get(e.name, {}) for e in elements},
        artifacts={},
    )


def main_branch(group: SymmetryGroup):
    """The branch type called ``legs``: the one with the most instances (first on ties)."""
    if not group.branches:
        return None
    return max(group.branches, key=lambda b: (len(b.instances), -group.branches.index(b)))


# ----------------------------------------------------------------------------- registry
Builder = Callable[["SymmetryGroup", str], Representation]
REPRESENTATIONS: dict[str, Builder] = {}
"""The fixed representation names, each with its builder ``(group, name) -> Representation``.

Adding a representation is adding one function decorated with :func:`named`; the names that
depend on the group (``legs``, branch labels, irreps) come from :func:`_group_representations`.
The order here is the order of the valid names in error messages.
"""


def named(*names: str) -> Callable[[Builder], Builder]:
    """Register the decorated builder in REPRESENTATIONS under each of ``names``."""
    def register(builder: Builder) -> Builder:
        for name in names:
            if name in REPRESENTATIONS:
                raise ValueError(f"representation {name!r} registered twice")
            REPRESENTATIONS[name] = builder
        return builder
    return register


@named("Q_js")
def _joint_positions(group: SymmetryGroup, name: str) -> Representation:
    return _joint_space_positions(group)


@named("TqQ_js")
def _joint_velocities(group: SymmetryGroup, name: str) -> Representation:
    fg, joints = group.finite_group, group.robot.joints
    nv = sum(int(j[3]) for j in joints)  # a ball joint has three velocity coordinates
    matrices = np.array([signed_permutation(e.action) for e in group.elements])
    matrices = matrices.reshape(fg.order, nv, nv)
    owners = [o for j, o in zip(joints, _joint_owners(group)) for _ in range(int(j[3]))]
    return _linear(name, fg, matrices, tuple(group.robot.velocity_coordinates), owners)


@named("R3")
def _vectors(group: SymmetryGroup, name: str) -> Representation:
    return _linear(name, group.finite_group, _rotations(group), _XYZ)


@named("R3_pseudo")
def _pseudo_vectors(group: SymmetryGroup, name: str) -> Representation:
    rotations = _rotations(group)
    return _linear(name, group.finite_group, _dets(rotations)[:, None, None] * rotations, _XYZ)


@named("E3")
def _homogeneous_points(group: SymmetryGroup, name: str) -> Representation:
    matrices = np.array([block_diag(R, 1.0) for R in _rotations(group)])
    return _linear(name, group.finite_group, matrices, (*_XYZ, "w"))


@named("base_twist")
def _base_twist(group: SymmetryGroup, name: str) -> Representation:
    rotations = _rotations(group)
    matrices = np.array([block_diag(R, d * R) for R, d in zip(rotations, _dets(rotations))])
    return _linear(name, group.finite_group, matrices, ("vx", "vy", "vz", "wx", "wy", "wz"))


@named("regular")
def _regular(group: SymmetryGroup, name: str) -> Representation:
    fg = group.finite_group
    matrices = np.zeros((fg.order, fg.order, fg.order))
    for g in range(fg.order):
        matrices[g, fg.cayley[g], np.arange(fg.order)] = 1.0
    return _linear(name, fg, matrices, fg.names)


@named("trivial", "invariant")
def _trivial(group: SymmetryGroup, name: str) -> Representation:
    return _linear(name, group.finite_group, np.ones((group.order, 1, 1)), (name,))


_XYZ = ("x", "y", "z")


def _rotations(group: SymmetryGroup) -> np.ndarray:
    return np.array([e.R for e in group.elements], dtype=float)


def _dets(rotations: np.ndarray) -> np.ndarray:
    """``det(R_g)`` as exactly +-1 per element (pseudo-vectors flip under reflections)."""
    return np.sign(np.linalg.det(rotations))


# ----------------------------------------------------------------------------- builders
def _product(group: SymmetryGroup, term: str, full_name: str) -> Representation:
    factors = [factor.strip() for factor in term.split("*")]
    if not all(factors):
        raise UnknownRepresentation(
            f"representation {full_name!r}: empty name around '+' or '*'; "
            f"valid names: {', '.join(valid_names(group))}"
        )
    rep = _named(group, factors[0], full_name)
    for factor in factors[1:]:
        rep = tensor_product(rep, _named(group, factor, full_name))
    return rep


def _named(group: SymmetryGroup, key: str, full_name: str) -> Representation:
    builder = REPRESENTATIONS.get(key) or _group_representations(group).get(key)
    if builder is None:
        raise UnknownRepresentation(
            f"unknown representation {key!r} in {full_name!r}; valid names: "
            f"{', '.join(valid_names(group))} (combine with + and *, e.g. TqQ_js+R3, legs*R3)"
        )
    return builder(group, key)


def _group_representations(group: SymmetryGroup) -> dict[str, Builder]:
    """The names that depend on the group: ``legs``, each branch label, each real irrep.

    Checked after REPRESENTATIONS, in this order (``legs`` before the branch labels, the
    branches before the irreps), so a fixed name always means the same thing.
    """
    builders: dict[str, Builder] = {}
    branch = main_branch(group)
    if branch is not None:
        builders["legs"] = functools.partial(_branch_permutation, branch=branch)
    for branch in group.branches:
        builders.setdefault(branch.label, functools.partial(_branch_permutation, branch=branch))
    for irrep in group.irreps:
        builders.setdefault(irrep.name, functools.partial(_irrep, irrep=irrep))
    return builders


def _branch_permutation(group: SymmetryGroup, key: str, branch) -> Representation:
    fg = group.finite_group
    matrices = np.zeros((fg.order, len(branch.instances), len(branch.instances)))
    for g, e in enumerate(group.elements):
        goes_to = group.branch_permutations[e.name][branch.label]
        matrices[g, goes_to, np.arange(len(goes_to))] = 1.0
    names = tuple(branch.instance_names)
    return _linear(key, fg, matrices, names, names)


def _irrep(group: SymmetryGroup, key: str, irrep) -> Representation:
    return _linear(key, group.finite_group, np.array(irrep.matrices, dtype=float),
                   tuple(f"{key}[{k}]" for k in range(irrep.dim)))


def _linear(name, fg, matrices, coordinates, owners=None) -> Representation:
    d = matrices.shape[1]
    return Representation(
        name=name,
        matrices=_snap(np.asarray(matrices, dtype=float)),
        offsets=np.zeros((fg.order, d)),
        periodic=np.zeros(d, dtype=bool),
        coordinates=tuple(coordinates),
        owners=tuple(owners) if owners is not None else ("",) * d,
        group=fg,
    )


def _joint_space_positions(group: SymmetryGroup) -> Representation:
    joints = group.robot.joints
    pairs = [joint_space_affine(joints, e.action) for e in group.elements]
    pairs = [(_snap(A), b) for A, b in pairs]
    coordinates, periodic, owners = [], [], []
    for (name, kind, nq, _), owner in zip(joints, _joint_owners(group)):
        names = ([f"{name}.cos", f"{name}.sin"] if kind == "continuous" else
                 [f"{name}.q{c}" for c in "xyzw"] if kind == "ball" else [name])
        coordinates += names
        periodic += [kind == "revolute"] * int(nq)
        owners += [owner] * int(nq)
    d = len(periodic)
    return Representation(
        name="Q_js",
        matrices=np.array([A for A, _ in pairs]).reshape(group.order, d, d),
        offsets=np.array([b for _, b in pairs]).reshape(group.order, d),
        periodic=np.array(periodic, dtype=bool),
        coordinates=tuple(coordinates),
        owners=tuple(owners),
        group=group.finite_group,
    )


def _joint_owners(group: SymmetryGroup) -> tuple[str, ...]:
    """Root-joint name of the branch instance of each joint.

    Pinocchio numbers joints depth first, so an instance rooted at joint r with ``dof`` joints
    holds joints ``r .. r + dof - 1``.
    """
    owners = [""] * len(group.robot.joints)
    for branch in group.branches:
        for root, name in zip(branch.instances, branch.instance_names):
            for j in range(root, root + branch.dof):
                owners[j] = name
    return tuple(owners)


def _snap(values: np.ndarray) -> np.ndarray:
    nearest = np.round(values)
    snapped = np.where((np.abs(values - nearest) < SNAP_TOL) & (np.abs(nearest) <= 1), nearest,
                       values)
    return snapped + 0.0
