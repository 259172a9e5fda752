"""The morphological symmetry group: elements, composition, closure, Cayley table and labels.

An element g is a pair (R_g, joint action). Composition (g h).q = g.(h.q) gives, for the joint
part, perm = perm_h[perm_g], sign = sign_g * sign_h[perm_g], offset = sign_g * offset_h[perm_g] +
offset_g, with offsets of revolute joints compared modulo 2 pi.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .joint_action import JointAction
from .robot import PRISMATIC, Robot
from .verify import Discrepancy, Verification

EXACT_TOL = 1e-9  # residuals below this are floating-point noise: the element is exact


def compose(robot: Robot, g: tuple[np.ndarray, JointAction], h: tuple[np.ndarray, JointAction]):
    """(R_g R_h, action of g after h)."""
    (Rg, ag), (Rh, ah) = g, h
    perm = ah.perm[ag.perm]
    sign = ag.sign * ah.sign[ag.perm]
    offset = ag.sign * ah.offset[ag.perm] + ag.offset
    return Rg @ Rh, JointAction(perm=perm, sign=sign, offset=_wrap_offsets(robot, offset))


def _wrap_offsets(robot: Robot, offset: np.ndarray) -> np.ndarray:
    out = offset.copy()
    for i, joint in enumerate(robot.joints):
        if joint.type != PRISMATIC:
            w = (out[i] + np.pi) % (2 * np.pi) - np.pi
            out[i] = np.pi if abs(w + np.pi) < 1e-9 else w
    return np.where(np.abs(out) < 1e-12, 0.0, out)


def same_element(a: tuple[np.ndarray, JointAction], b: tuple[np.ndarray, JointAction], atol=1e-6) -> bool:
    """Equal isometry and equal joint action (offsets modulo 2 pi)."""
    (Ra, aa), (Rb, ab) = a, b
    if not np.allclose(Ra, Rb, atol=atol) or not np.array_equal(aa.perm, ab.perm):
        return False
    if not np.array_equal(aa.sign, ab.sign):
        return False
    d = np.abs(aa.offset - ab.offset)
    return bool(np.all(np.minimum(d, np.abs(d - 2 * np.pi)) < atol))


@dataclass(frozen=True)
class SymmetryElement:
    """One morphological symmetry g: its isometry, joint-space action and verification."""

    name: str
    words: str
    R: np.ndarray
    action: JointAction
    status: str  # exact | approximate | broken
    verification: Verification | None = None

    @property
    def as_pair(self) -> tuple[np.ndarray, JointAction]:
        """(R, action), the form ``compose`` takes."""
        return self.R, self.action


@dataclass(frozen=True)
class Rejection:
    """A candidate isometry that is not a symmetry, with why."""

    name: str
    words: str
    R: np.ndarray
    stage: str  # "kinematics" | "dynamics" | "closure"
    reason: str
    residuals: dict[str, float] = field(default_factory=dict)
    discrepancies: tuple[Discrepancy, ...] = ()


def cayley_table(robot: Robot, elements: list[SymmetryElement]) -> np.ndarray | None:
    """cayley[a, b] = index of g_a g_b, or None if the elements are not closed."""
    n = len(elements)
    table = np.empty((n, n), dtype=int)
    for a in range(n):
        for b in range(n):
            product = compose(robot, elements[a].as_pair, elements[b].as_pair)
            match = [c for c in range(n) if same_element(product, elements[c].as_pair)]
            if not match:
                return None
            table[a, b] = match[0]
    return table


def closed_subset(robot: Robot, elements: list[SymmetryElement]) -> tuple[list[SymmetryElement], list]:
    """Largest closed subset found by dropping the worst offenders; returns (kept, dropped)."""
    kept, dropped = list(elements), []
    while cayley_table(robot, kept) is None:
        worst = max(kept[1:], key=lambda e: e.verification.worst if e.verification else 0.0)
        kept.remove(worst)
        dropped.append(worst)
    return kept, dropped


def generators(cayley: np.ndarray) -> list[int]:
    """A small generating set, chosen greedily in element order (deterministic)."""
    n = len(cayley)
    span = {0}
    gens: list[int] = []
    for candidate in range(1, n):
        if candidate in span:
            continue
        gens.append(candidate)
        span = {0}
        frontier = [0]
        while frontier:
            a = frontier.pop()
            for g in gens:
                b = int(cayley[a, g])
                if b not in span:
                    span.add(b)
                    frontier.append(b)
        if len(span) == n:
            break
    return gens
