"""Whether a robot is the one a spec was identified on: the one rule every command applies.

Commands that load a robot beside a spec (decompose, show, check's reload) must act on the robot
the spec describes: its joints (name, type, nq, nv) in pinocchio order, its base, the format of
its description and, when both are recorded, the sha256 of the expanded description.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from morphoid.errors import RobotMismatch, RobotNotFound
from morphoid.symmetry.group import RobotInfo, SymmetryGroup

if TYPE_CHECKING:
    from morphoid.robot.model import Robot

__all__ = ["matching_robot"]


def matching_robot(group: SymmetryGroup, robot: Robot | str | Path | None = None, *,
                   xacro_args: dict[str, str] | None = None,
                   package_dirs: Sequence[str | Path] = ()) -> Robot:
    """The robot ``group`` was identified on, checked against what the spec records about it.

    ``robot`` is a loaded :class:`~morphoid.robot.model.Robot`, a description (a file or a bundled
    name, loaded with the spec's base and ``xacro_args``/``package_dirs``), or None: the group's own
    robot (identify's), else the description at the spec's source. The one rule: the joints
    (name, type, nq, nv) in pinocchio order, the base (floating or fixed), the description format
    and, when both are recorded, the sha256 of the expanded description equal the spec's. The hash
    covers every axis, limit and inertia, so an edited description is refused even when its joints
    are the same. Raises :class:`RobotMismatch` naming the first difference, or RobotNotFound.
    """
    from morphoid.robot.load import load_robot  # lazy: reading a spec needs no description reader
    from morphoid.robot.model import Robot

    if robot is None and group.pinocchio_robot is not None:
        robot = group.pinocchio_robot
    if not isinstance(robot, Robot):
        source = str(robot) if robot is not None else group.robot.source
        try:
            robot = load_robot(source, fixed_base=True if group.robot.base == "fixed" else None,
                               xacro_args=xacro_args, package_dirs=package_dirs)
        except RobotNotFound as e:
            raise RobotNotFound(f"{e}; pass the description the spec of {group.robot.name} was made "
                                "from") from e
    difference = _robot_difference(group.robot, robot)
    if difference:
        raise RobotMismatch(f"{robot.source}: {difference}; use the robot the spec was made from, or "
                            f"identify this one's symmetries (morphoid identify {robot.source})")
    return robot


def _robot_difference(spec: RobotInfo, robot: Robot) -> str | None:
    """The first way ``robot`` differs from the spec's record of it (:func:`matching_robot`), or None."""
    joints = robot.joint_infos
    expected = tuple(spec.joints)
    if joints != expected:
        k = next((i for i, (a, b) in enumerate(zip(joints, expected)) if a != b),
                 min(len(joints), len(expected)))
        if k >= len(expected):
            where = f"joint {k} ({joints[k][0]}) is not in the spec"
        elif k >= len(joints):
            where = f"the spec's joint {k} ({expected[k][0]}) is missing here"
        else:
            where = (f"joint {k} is {joints[k][0]} ({joints[k][1]}) here, {expected[k][0]} "
                     f"({expected[k][1]}) in the spec")
        return f"{len(joints)} joints, the spec of {spec.name} has {len(expected)}; {where}"
    base = "floating" if robot.floating_base else "fixed"
    if base != spec.base:
        return f"a {base}-base robot, the spec of {spec.name} records a {spec.base} base"
    if robot.source_format != spec.format:
        return (f"a {robot.source_format.upper()} description, the spec of {spec.name} was made from "
                f"a {spec.format.upper()} one")
    if spec.sha256 and robot.sha256 and spec.sha256 != robot.sha256:
        # a spec does not record the xacro arguments it was identified with: other values expand
        # to another URDF, which is the likely cause when the same .xacro is reloaded
        why = ("another robot, an edited description, or other xacro arguments than it was identified "
               "with: pass the same xacro_args" if ".xacro" in str(robot.source) else
               "another robot, or an edited description")
        return (f"{spec.format.upper()} sha256 {robot.sha256[:12]}... differs from {spec.sha256[:12]}... "
                f"recorded in the spec of {spec.name} ({why})")
    return None
