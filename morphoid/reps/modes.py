"""Plain-words descriptions of the normal configuration modes (isotypic subspaces).

Paper, section "Dynamics' harmonic analysis", figure of Solo's K4 decomposition: each isotypic
subspace ``X_k`` is a space of symmetry-constrained motions, e.g. "all legs synchronized" or
"diagonal legs synchronized". The words are derived, not looked up, from how the subspace's
basis weights the kinematic-branch instances. For instances a, b of one branch type and a
symmetry g carrying a onto b, the *phase*

    c(a, b) = tr(S_b rho(g) P_k) / tr(S_b P_k),      P_k = T_k^T T_k,

with ``S_b`` selecting b's coordinates, compares the motion of b with the image under g of the
motion of a: +1 in phase (synchronized: b moves as the mirror/rotated copy of a), -1 in
anti-phase, ``cos(theta)`` for a wave with phase lag theta. For a 1-dimensional irrep
``c = chi_k(g)``. Among the elements carrying a onto b, those keeping the vertical axis
(``R_g e_z = e_z``, the robot stays upright) are preferred, so that Solo's up/down reflection
does not turn a synchronized pair into an anti-phase one. Pairs are named from that element's
action on the horizontal plane (base frame: x forward, y left, z up): y mirrored -> "left and
right", x mirrored -> "front and back", both -> "diagonal".
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import TYPE_CHECKING

import numpy as np

from morphoid.algebra.isotypic import IsotypicBasis

if TYPE_CHECKING:
    from morphoid.reps.representations import Representation
    from morphoid.symmetry.group import BranchType, SymmetryGroup

WEIGHT_TOL = 1e-9  # tr(S_b P_k) below this: the subspace does not move instance b
PHASE_TOL = 1e-6  # |c - 1| below this: in phase; |c + 1|: anti-phase
AXIS_TOL = 1e-6  # entrywise tolerance when reading R_g's action on the axes
MAX_LISTED = 6  # joints named in a joint-level description before "..."


@dataclass(frozen=True)
class ModeDescription:
    """One isotypic subspace in words: ``summary`` for tables, ``detail`` for the curious."""

    index: int
    irrep: str
    summary: str
    detail: str


def describe_modes(
    group: SymmetryGroup, rep: Representation, basis: IsotypicBasis | None = None
) -> tuple[ModeDescription, ...]:
    """A description of every subspace of ``basis`` (the isotypic basis of ``rep`` by default)."""
    basis = rep.isotypic_decomposition() if basis is None else basis
    modes = [_describe(group, rep, basis, k) for k in range(len(basis.subspaces))]
    summaries = [m.summary for m in modes]
    for k, m in enumerate(modes):  # e.g. D3's A and A1: tell equal sentences apart
        if summaries.count(m.summary) > 1:
            irrep = next(i for i in group.irreps if i.name == m.irrep)
            modes[k] = replace(m, summary=f"{m.summary} ({_distinction(group, irrep)})")
    return tuple(modes)


def _describe(group, rep, basis: IsotypicBasis, k: int) -> ModeDescription:
    subspace = basis.subspaces[k]
    irrep = next(i for i in group.irreps if i.name == subspace.irrep)
    pattern = _symmetry_pattern(group, irrep)
    if group.order == 1:
        return ModeDescription(k, irrep.name, "every coordinate (the group is trivial)", pattern)
    projector = basis.projector(k)
    weights = np.diag(projector)
    owners = np.array(rep.owners)
    summaries, details = [], []
    for branch in group.branches:
        moving = [a for a, name in enumerate(branch.instance_names)
                  if weights[owners == name].sum() > WEIGHT_TOL]
        if not moving:
            continue
        if len(branch.instances) == 1:
            summary = _joint_words(rep, basis, k, owners == branch.instance_names[0])
            details.append(f"branch {branch.label} (rooted at {branch.instance_names[0]}): {summary}")
        else:
            summary, detail = _branch_words(group, rep, projector, branch, moving, irrep.kind)
            details.append(detail)
        summaries.append(summary)
    if not summaries:
        unowned = [c for c, o, w in zip(rep.coordinates, rep.owners, weights)
                   if not o and w > WEIGHT_TOL]
        summaries.append(_trivial_words(irrep) or pattern)
        details.append(f"moves {_listing(unowned)}")
    return ModeDescription(k, irrep.name, "; ".join(summaries), "; ".join([*details, pattern]))


# ----------------------------------------------------------------------------- branches
def _branch_words(group, rep, projector, branch: BranchType, moving: list[int], kind: str):
    """(summary, detail) for the instances ``moving`` of one branch type.

    A complex-type irrep (C3, C4) turns one way only: its equal phase lags are a travelling
    wave; a real 2-dim irrep (D3, D4) holds standing waves too, so only the lag is given.
    """
    from morphoid.reps.representations import main_branch

    noun = "legs" if branch is main_branch(group) else f"{branch.label} branches"
    names = branch.instance_names
    phase, transport = {}, {}
    for a in moving:
        for b in moving:
            if a != b:
                g = _transport(group, branch, a, b)
                transport[a, b] = g
                phase[a, b] = (
                    np.nan if g is None else _phase(rep, projector, names[a], names[b], g)
                )
    classes = _in_phase_classes(moving, phase)
    groups = ", ".join("{" + ", ".join(names[a] for a in c) + "}" for c in classes)
    relations = _between_classes(classes, phase, names)
    if max(len(c) for c in classes) > 1:
        detail = f"in phase: {groups}" + (f"; {relations}" if relations else "")
    else:
        detail = relations or "no two in phase"
    if len(classes) == 1:
        if len(moving) == 2:
            word = _pair_word(group, transport[moving[0], moving[1]])
            return f"{word or 'both'} {noun} synchronized", detail
        return f"all {noun} synchronized", detail
    sizes = {len(c) for c in classes}
    if sizes == {2}:
        words = {_pair_word(group, transport[c[0], c[1]]) for c in classes}
        if len(words) == 1 and None not in words:
            return f"{words.pop()} {noun} synchronized", detail
        return f"{noun} synchronized in pairs {groups}", detail
    if sizes == {1}:
        related = sorted({tuple(sorted(p)) for p, c in phase.items() if np.isfinite(c)})
        if not related:  # no symmetry carries one instance onto another (hyq's up/down mirror)
            return f"{noun} move independently", "no symmetry maps one onto another"
        matched = sorted(x for pair in related for x in pair) == sorted(moving)
        if related and matched and all(abs(phase[p] + 1) < PHASE_TOL for p in related):
            words = {_pair_word(group, transport[p]) for p in related}
            word = words.pop() if len(words) == 1 and None not in words else None
            if word is None and len(moving) == 2:
                word = "both"
            pairs = ", ".join("{" + ", ".join(names[a] for a in p) + "}" for p in related)
            return (f"{word} {noun} in anti-phase" if word
                    else f"{noun} in anti-phase in pairs {pairs}"), detail
        g = _cycling_element(group, branch, moving)
        if g is not None:
            goes_to = group.branch_permutations[group.names[g]][branch.label]
            steps = [_phase(rep, projector, names[a], names[goes_to[a]], g) for a in moving]
            if np.ptp(steps) < PHASE_TOL:
                lag = np.degrees(np.arccos(np.clip(steps[0], -1.0, 1.0)))
                wave = " (travelling wave)" if kind == "complex" else ""
                return f"{noun} {lag:.0f} deg out of phase{wave}", detail
        return f"no two {noun} synchronized", detail
    return f"{noun} synchronized in groups {groups}", detail


def _transport(group, branch: BranchType, a: int, b: int) -> int | None:
    """Index of the element carrying instance a onto b, upright ones first, then lowest index."""
    carrying = [g for g, e in enumerate(group.elements)
                if group.branch_permutations[e.name][branch.label][a] == b]
    upright = [g for g in carrying if _keeps_vertical(group.elements[g].R)]
    return (upright or carrying or [None])[0]


def _cycling_element(group, branch: BranchType, moving: list[int]) -> int | None:
    """An element visiting all of ``moving`` in one cycle (upright first), e.g. r120_z."""
    cycling = []
    for g, e in enumerate(group.elements):
        goes_to, a, visited = group.branch_permutations[e.name][branch.label], moving[0], []
        while a not in visited:
            visited.append(a)
            a = goes_to[a]
        if sorted(visited) == sorted(moving) and len(moving) > 1:
            cycling.append(g)
    upright = [g for g in cycling if _keeps_vertical(group.elements[g].R)]
    return (upright or cycling or [None])[0]


def _keeps_vertical(R: np.ndarray) -> bool:
    return bool(np.abs(np.asarray(R)[:, 2] - [0.0, 0.0, 1.0]).max() < AXIS_TOL)


def _phase(rep, projector, a_name: str, b_name: str, g: int) -> float:
    """``c(a, b) = tr(S_b rho(g) P_k) / tr(S_b P_k)`` (see the module docstring)."""
    b_coords = np.flatnonzero(np.array(rep.owners) == b_name)
    moved = rep.matrices[g] @ projector
    weight = projector[b_coords, b_coords].sum()
    return float(moved[b_coords, b_coords].sum() / weight)


def _in_phase_classes(moving: list[int], phase: dict) -> list[list[int]]:
    """Connected components of the relation c(a, b) = +1, each sorted, by first member."""
    classes: list[list[int]] = []
    for a in moving:
        joined = [c for c in classes if any(abs(phase[a, b] - 1) < PHASE_TOL for b in c)]
        merged = sorted({a, *(x for c in joined for x in c)})
        classes = [c for c in classes if c not in joined] + [merged]
    return sorted(classes)


def _between_classes(classes, phase, names) -> str:
    if len(classes) < 2:
        return ""
    parts = []
    for i, first in enumerate(classes):
        for second in classes[i + 1:]:
            c = phase[first[0], second[0]]
            if not np.isfinite(c):
                continue
            relation = ("anti-phase" if abs(c + 1) < PHASE_TOL
                        else f"{np.degrees(np.arccos(np.clip(c, -1, 1))):.0f} deg apart")
            parts.append(f"{names[first[0]]} and {names[second[0]]} {relation}")
    return ", ".join(parts)


def _pair_word(group, g: int | None) -> str | None:
    """"left and right", "front and back" or "diagonal" from R_g on the horizontal plane."""
    if g is None:
        return None
    R = np.asarray(group.elements[g].R)
    if np.abs(np.abs(R[2, 2]) - 1).max() > AXIS_TOL:
        return None
    words = {(1, -1): "left and right", (-1, 1): "front and back", (-1, -1): "diagonal"}
    for (sx, sy), word in words.items():
        if np.abs(R[:2, :2] - np.diag([sx, sy])).max() < AXIS_TOL:
            return word
    return None


# ----------------------------------------------------------------------------- joints
def _joint_words(rep, basis: IsotypicBasis, k: int, mask: np.ndarray) -> str:
    """Which coordinates of one instance move; for a 1-dim subspace, with their signs."""
    rows = basis.rows(k)[:, mask]
    names = np.array(rep.coordinates)[mask]
    moving = np.flatnonzero((rows**2).sum(axis=0) > WEIGHT_TOL)
    if rows.shape[0] == 1 and len(moving) > 1:
        positive = [names[i] for i in moving if rows[0, i] > 0]
        negative = [names[i] for i in moving if rows[0, i] < 0]
        if positive and negative:
            return f"{_listing(positive)} against {_listing(negative)}"
        return f"{_listing(list(names[moving]))} in phase"
    dims = f" ({rows.shape[0]} dims)" if rows.shape[0] > 1 else ""
    return f"{_listing(list(names[moving]))} move{'s' if len(moving) == 1 else ''}{dims}"


def _listing(names: list[str]) -> str:
    if len(names) <= MAX_LISTED:
        return ", ".join(names)
    return ", ".join(names[:MAX_LISTED]) + f", ... ({len(names)} in all)"


# ----------------------------------------------------------------------------- characters
def _trivial_words(irrep) -> str | None:
    return "invariant (unchanged by every symmetry)" if np.all(irrep.character == irrep.dim) else None


def _distinction(group, irrep) -> str:
    """Short character pattern: "invariant", "sign flipped by ...", or the irrep's name."""
    if np.all(irrep.character == irrep.dim):
        return "invariant"
    if irrep.dim == 1:
        return "sign flipped by " + ", ".join(
            n for n, c in zip(group.names[1:], irrep.character[1:]) if c < 0)
    return f"irrep {irrep.name}"


def _symmetry_pattern(group, irrep) -> str:
    """Which elements act trivially on the irrep and, for 1-dim irreps, which flip the sign."""
    names = group.names[1:]
    if irrep.dim == 1:
        keep = [n for n, c in zip(names, irrep.character[1:]) if c > 0]
        flip = [n for n, c in zip(names, irrep.character[1:]) if c < 0]
        parts = ([f"unchanged by {', '.join(keep)}"] if keep else []) + (
            [f"sign flipped by {', '.join(flip)}"] if flip else [])
        return "; ".join(parts) or "invariant"
    kernel = [n for n, c in zip(names, irrep.character[1:]) if abs(c - irrep.dim) < 1e-9]
    trivial_on = f"; unchanged by {', '.join(kernel)}" if kernel else ""
    return f"{irrep.dim}-dim irrep of {irrep.kind} type{trivial_on}"
