"""Closed kinematic loops under a symmetry: g must map the set of loop constraints onto itself.

morphoid analyses the kinematic tree; an MJCF ``<equality connect>`` (cassie's achilles and
plantar rods) closes a loop the tree leaves out (``Robot.loops``). The tree's dynamics can be
symmetric under g while the constrained robot is not: g maps a constraint c = (body1, body2,
anchor) onto the pair (phi(body1), phi(body2)) of image bodies with its anchor point p moved to
R p, and unless some constraint of the file is that image, the robot at g.q obeys a constraint the
robot at q does not have. So an element is a symmetry of the closed-chain robot only when it maps
the constraint set onto itself, and one that does not is left out of the group (rejected at the
stage ``loops``, the constraint named), not merely flagged: its equivariance would be a property
of a robot that does not exist.

An image constraint matches when it joins the image bodies (the pinocchio bodies, MJCF bodies
merged with their parents) and its anchor, at g.q0, lies within ``LOOP_TOL`` L of R p(q0). A match
with body1 and body2 swapped compares the bodies only (its anchor is written in the other body's
frame). A ``weld`` compares its bodies only. Constraints that join two points of one body are
ignored.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from morphoid.robot.model import LoopConstraint, Robot
from morphoid.symmetry.action import act_q
from morphoid.symmetry.group import JointAction

LOOP_TOL = 1e-2  # fraction of L between a mapped anchor and the image constraint's anchor

_WORLD = -2  # body index of the world (the base is -1, joints 0..n-1)


def _body_index(robot: Robot, name: str) -> int:
    """Index of the tree body carrying MJCF body ``name``: -1 the base, k joint k, -2 the world."""
    if not name:
        return _WORLD
    model = robot.model
    frame = model.frames[model.getFrameId(name, pin.FrameType.BODY)]
    by_pin = {j.pin_id: k for k, j in enumerate(robot.joints)}
    return by_pin.get(frame.parentJoint, -1)


def _anchor_world(robot: Robot, data: pin.Data, c: LoopConstraint) -> np.ndarray:
    """The constraint's anchor in the world at the configuration ``data`` was computed at."""
    fid = robot.model.getFrameId(c.body1, pin.FrameType.BODY)
    return data.oMf[fid].act(np.asarray(c.anchor, dtype=float))


def unmapped_loops(robot: Robot, R: np.ndarray, action: JointAction, L: float) -> list[str]:
    """Why g = (R, action) does not map the loop constraints onto themselves (empty: it does).

    One line per constraint whose image is none of the file's constraints, naming both.
    """
    loops = [c for c in robot.loops
             if c.body2 == "" or _body_index(robot, c.body1) != _body_index(robot, c.body2)]
    if not loops:
        return []
    model = robot.model
    data0, data1 = model.createData(), model.createData()
    q0 = robot.neutral()
    pin.framesForwardKinematics(model, data0, q0)
    pin.framesForwardKinematics(model, data1, act_q(robot, R, action, q0))
    phi = {-1: -1, _WORLD: _WORLD, **{k: int(i) for k, i in enumerate(action.joint_map)}}
    bodies = [(_body_index(robot, c.body1), _body_index(robot, c.body2)) for c in loops]
    problems = []
    for c, (b1, b2) in zip(loops, bodies):
        mapped = R @ _anchor_world(robot, data0, c)
        image = (phi[b1], phi[b2])
        if not any(_is_image(robot, data1, c.kind, image, mapped, d, pair, L)
                   for d, pair in zip(loops, bodies)):
            where = np.round(mapped, 4).tolist()
            problems.append(f'{c.label} maps onto bodies "{_name(robot, image[0])}" and '
                            f'"{_name(robot, image[1])}" (anchor at {where} m), which no constraint joins')
    return problems


def _is_image(robot: Robot, data1: pin.Data, kind: str, image: tuple[int, int], mapped: np.ndarray,
              d: LoopConstraint, pair: tuple[int, int], L: float) -> bool:
    """Whether constraint d (on bodies ``pair``) is the image: its bodies, and at g.q0 its anchor."""
    if d.kind != kind or image not in (pair, pair[::-1]):
        return False
    if pair != image or kind != "connect":
        return True  # swapped bodies, or a weld: the bodies only (module docstring)
    return bool(np.linalg.norm(_anchor_world(robot, data1, d) - mapped) <= LOOP_TOL * L)


def _name(robot: Robot, index: int) -> str:
    if index == _WORLD:
        return "world"
    links = robot.base_links if index == -1 else robot.joints[index].links
    return links[0] if links else (robot.joints[index].name if index >= 0 else "base")
