"""Kinematic branches, their types and instances (the paper's S = {s_1..s_n} and S_i = {s_i,j}).

A *branch* is the subtree of joints rooted at a child joint of the base. Two subtrees have the same
*type* when their trees are isomorphic joint by joint: same joint kinds (revolute and continuous
count as one kind, rotations; prismatic is another; ball joints a third) and recursively the same children. Types are
purely structural; whether instances really are copies of each other (masses, lengths, inertias)
is what verification decides, so a wrong inertia on one leg is reported, not silently re-typed.
"""

from __future__ import annotations

import weakref

from morphoid.robot.model import BALL, PRISMATIC, Robot
from morphoid.symmetry.group import BranchType


def joint_kind(joint_type: str) -> str:
    """Kind used for structural matching: 'R' (revolute or continuous), 'P' (prismatic), 'S' (ball)."""
    return {PRISMATIC: "P", BALL: "S"}.get(joint_type, "R")


def subtree_signatures(robot: Robot) -> tuple[tuple, ...]:
    """Canonical structural signature of the subtree rooted at each joint (nested tuples).

    Cached per robot (weakly: the cache never keeps a robot and its pinocchio model alive).
    """
    cached = _SIGNATURES.get(robot)
    if cached is None:
        cached = _SIGNATURES[robot] = _signatures(robot)
    return cached


_SIGNATURES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _signatures(robot: Robot) -> tuple[tuple, ...]:
    signatures: list[tuple | None] = [None] * robot.n_js
    for i in reversed(range(robot.n_js)):  # pinocchio order is topological: children come later
        kids = sorted(signatures[c] for c in robot.children(i))
        signatures[i] = (joint_kind(robot.joints[i].type), tuple(kids))
    return tuple(signatures)  # type: ignore[arg-type]


def subtree(robot: Robot, root: int) -> list[int]:
    """Joints of the subtree rooted at joint ``root``, in pinocchio order."""
    members = {root}
    for i in range(root + 1, robot.n_js):
        if robot.joints[i].parent in members:
            members.add(i)
    return sorted(members)


def branch_types(robot: Robot) -> tuple[BranchType, ...]:
    """Group the base's branches by structural type; labels b1, b2, ... by first appearance."""
    signatures = subtree_signatures(robot)
    order: list[tuple] = []
    members: dict[tuple, list[int]] = {}
    for root in robot.children(-1):
        sig = signatures[root]
        if sig not in members:
            order.append(sig)
            members[sig] = []
        members[sig].append(root)
    return tuple(
        BranchType(
            label=f"b{k + 1}",
            dof=len(subtree(robot, members[sig][0])),
            instances=tuple(members[sig]),
            instance_names=tuple(robot.joints[r].name for r in members[sig]),
        )
        for k, sig in enumerate(order)
    )


def branch_permutation(branch: BranchType, joint_map: list[int]) -> list[int]:
    """Permutation of a branch type's instances induced by a joint map (source -> image).

    ``result[a] = b`` means instance a is carried onto instance b.
    """
    position = {root: k for k, root in enumerate(branch.instances)}
    return [position[joint_map[root]] for root in branch.instances]
