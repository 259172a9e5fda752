"""Synthetic robots whose joint map is known by construction, written with arbitrary joint frames.

A robot is a base with chains; a chain is a list of :class:`Part` (a joint and its child link)
written in *world-aligned* terms at q = 0 (origins relative to the parent joint, axes, CoMs and
inertias in world axes). :func:`robot_text` writes each part with its own frame orientation W (a
rotation of the joint frame in the world, any 3x3 rotation), compensating everything the frame
carries (the joint axis, the link's inertial, the child joints' origins), so the robot in the
world is the same whatever the W's: only the description changes. That is what real descriptions
do (a right arm written with frames turned by pi about the arm, MJCF bodies with CAD quaternions).

:func:`mirrored` makes the right chain the mirror image (y -> -y) of a left chain: the true joint
map of the sagittal mirror is then, joint by joint, the left joint <-> the right one with sign
+1 and offset 0 (rotation axes are written as the mirrored pseudo-vector), whatever frames the
right chain's parts are written in. The tests check that claim with pinocchio (FK and CRBA).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
import pinocchio as pin
from urdf_factory import box_inertia

MIRROR = np.diag([1.0, -1.0, 1.0])


@dataclass(frozen=True)
class Part:
    """A joint and its child link, in world-aligned terms at q = 0."""

    name: str
    kind: str  # revolute | continuous | prismatic
    xyz: tuple  # [m] joint origin relative to the parent joint's origin, world axes
    axis: tuple  # world axes
    limit: tuple = (-2.0, 2.0)
    mass: float = 0.3
    com: tuple = (0.0, 0.0, 0.0)  # [m] relative to the joint origin, world axes
    inertia: np.ndarray | None = None  # world axes; a box of the mass by default
    frame: np.ndarray | None = None  # W: the joint frame's orientation in the world (default I)
    parent: str | None = None  # the parent part's name (default: the previous part, or the base)


def _inertia(part: Part) -> np.ndarray:
    return part.inertia if part.inertia is not None else box_inertia(part.mass, 0.05, 0.06, 0.07)


def mirrored(parts: list[Part], prefix_from: str = "left", prefix_to: str = "right",
             frames: dict[str, np.ndarray] | None = None) -> list[Part]:
    """The mirror image (y -> -y) of a chain; ``frames`` gives some mirrored parts a frame W.

    A rotation axis is a pseudo-vector: its mirror image is -M a, so q on the left and q on the
    right are mirror images with the same limits (sign +1, offset 0). Prismatic axes are vectors.
    """
    frames = frames or {}
    out = []
    for p in parts:
        name = p.name.replace(prefix_from, prefix_to)
        axis = MIRROR @ np.array(p.axis, dtype=float)
        if p.kind != "prismatic":
            axis = -axis
        out.append(replace(
            p, name=name, xyz=tuple(MIRROR @ np.array(p.xyz, dtype=float)), axis=tuple(axis),
            com=tuple(MIRROR @ np.array(p.com, dtype=float)), inertia=MIRROR @ _inertia(p) @ MIRROR,
            frame=frames.get(name), parent=p.parent.replace(prefix_from, prefix_to) if p.parent else None))
    return out


def turn(axis, angle: float) -> np.ndarray:
    """The rotation by ``angle`` about ``axis`` (a joint frame's W)."""
    return pin.AngleAxis(angle, np.array(axis, dtype=float) / np.linalg.norm(axis)).matrix()


def _r(values) -> str:
    return " ".join(repr(float(v)) for v in values)


def _inertial_xml(mass, com, inertia) -> str:
    i = inertia
    return (f'<inertial><origin xyz="{_r(com)}" rpy="0 0 0"/><mass value="{float(mass)!r}"/>'
            f'<inertia ixx="{float(i[0, 0])!r}" ixy="{float(i[0, 1])!r}" ixz="{float(i[0, 2])!r}" '
            f'iyy="{float(i[1, 1])!r}" iyz="{float(i[1, 2])!r}" izz="{float(i[2, 2])!r}"/></inertial>')


def robot_text(name: str, chains: list[list[Part]], *, base_mass: float = 8.0,
               base_com=(0.03, 0.0, 0.05), base_box=(0.2, 0.3, 0.5), rpy_digits: int | None = None) -> str:
    """The URDF of a base carrying ``chains`` (see the module docstring).

    ``rpy_digits`` rounds every rpy to that many decimals, as descriptions written by hand do
    (``rpy="-1.57"``): the robot is then symmetric only up to that rounding.
    """
    s = f'<robot name="{name}">\n<link name="base">{_inertial_xml(base_mass, base_com, box_inertia(base_mass, *base_box))}</link>\n'
    frames = {"base": np.eye(3)}
    for chain in chains:
        previous = "base"
        for p in chain:
            parent = p.parent or previous
            W_parent, W = frames[parent], (p.frame if p.frame is not None else np.eye(3))
            frames[p.name] = W
            local = W_parent.T @ W
            rpy = pin.rpy.matrixToRpy(local)
            if rpy_digits is not None:
                rpy = np.round(rpy, rpy_digits)
            xyz = W_parent.T @ np.array(p.xyz, dtype=float)
            axis = W.T @ np.array(p.axis, dtype=float)
            axis = np.where(np.abs(axis) < 1e-12, 0.0, axis)
            lim = "" if p.kind == "continuous" else \
                f'<limit lower="{float(p.limit[0])!r}" upper="{float(p.limit[1])!r}" effort="10" velocity="10"/>'
            parent_link = "base" if parent == "base" else f"{parent}_link"
            s += (f'<joint name="{p.name}" type="{p.kind}"><parent link="{parent_link}"/>'
                  f'<child link="{p.name}_link"/><origin xyz="{_r(xyz)}" rpy="{_r(rpy)}"/>'
                  f'<axis xyz="{_r(axis)}"/>{lim}</joint>\n')
            com = W.T @ np.array(p.com, dtype=float)
            s += f'<link name="{p.name}_link">{_inertial_xml(p.mass, com, W.T @ _inertia(p) @ W)}</link>\n'
            previous = p.name
    return s + "</robot>\n"


def shoulder_arm(side: str = "left", sgn: float = 1.0) -> list[Part]:
    """Valkyrie's arm: shoulder pitch (y), roll (x), yaw (y, along the arm), elbow (z), forearm.

    The shoulder links between pitch and yaw sit on the arm's line with inertias symmetric about
    it, so a half turn about the arm line moves no mass: only the limits tell the maps apart.
    """
    sym = box_inertia(0.4, 0.06, 0.1, 0.06)  # symmetric under a half turn about y
    return [
        Part(f"{side}_shoulder_pitch", "revolute", (0.0, 0.25 * sgn, 0.4), (0, 1, 0), (-2.85, 2.0),
             0.4, (0.0, 0.05 * sgn, 0.0), sym),
        Part(f"{side}_shoulder_roll", "revolute", (0.0, 0.1 * sgn, 0.0), (1, 0, 0), (-1.5, 1.26),
             0.4, (0.0, 0.04 * sgn, 0.0), sym),
        Part(f"{side}_shoulder_yaw", "revolute", (0.0, 0.1 * sgn, 0.0), (0, 1, 0), (-3.1, 2.18),
             0.8, (0.0, 0.12 * sgn, 0.0), box_inertia(0.8, 0.06, 0.25, 0.06)),
        Part(f"{side}_elbow", "revolute", (0.0, 0.25 * sgn, 0.0), (0, 0, 1), (-0.1, 2.1),
             0.6, (0.03, 0.1 * sgn, 0.01), box_inertia(0.6, 0.05, 0.2, 0.05)),
    ]


def wrist_arm(side: str = "left", sgn: float = 1.0) -> list[Part]:
    """An arm ending in a wrist roll about the forearm (axis y): the roll is the chain's end."""
    return [
        Part(f"{side}_shoulder", "revolute", (0.0, 0.2 * sgn, 0.4), (0, 1, 0), (-2.0, 2.0),
             0.6, (0.02, 0.1 * sgn, -0.01), box_inertia(0.6, 0.05, 0.2, 0.05)),
        Part(f"{side}_elbow", "revolute", (0.0, 0.25 * sgn, 0.0), (0, 0, 1), (-0.2, 2.3),
             0.5, (0.01, 0.1 * sgn, 0.0), box_inertia(0.5, 0.05, 0.2, 0.05)),
        Part(f"{side}_wrist_roll", "revolute", (0.0, 0.25 * sgn, 0.0), (0, 1, 0), (-1.2, 2.6),
             0.2, (0.0, 0.03 * sgn, 0.0), box_inertia(0.2, 0.04, 0.06, 0.04)),
    ]


def random_rotation(rng: np.random.Generator) -> np.ndarray:
    """A uniformly random rotation (a frame a CAD export might give a body)."""
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    return pin.Quaternion(q[0], q[1], q[2], q[3]).matrix()


def with_frames(chains: list[list[Part]], rng: np.random.Generator) -> list[list[Part]]:
    """The same chains with every part written in a random frame (the robot in the world unchanged)."""
    return [[replace(p, frame=random_rotation(rng)) for p in chain] for chain in chains]


def diagonal_quadruped() -> list[list[Part]]:
    """Four legs at 45, 135, 225 and 315 deg (gym's Ant): a hip (z) and an ankle about the leg's
    horizontal normal; symmetric ranges, so the point group is C4v by construction."""
    chains = []
    for k in range(4):
        a = np.pi / 4 + k * np.pi / 2
        u, n = np.array([np.cos(a), np.sin(a), 0.0]), np.array([-np.sin(a), np.cos(a), 0.0])
        leg = np.column_stack([u, n, [0.0, 0.0, 1.0]])

        def along(m, length, leg=leg):
            return leg @ box_inertia(m, length, 0.08, 0.06) @ leg.T

        chains.append([
            Part(f"hip_{k}", "revolute", tuple(0.2 * u), (0, 0, 1), (-0.5, 0.5), 0.05, tuple(0.1 * u), along(0.05, 0.28)),
            Part(f"ankle_{k}", "revolute", tuple(0.2 * u), tuple(n), (-1.2, 1.2), 0.1, tuple(0.2 * u), along(0.1, 0.4)),
        ])
    return chains
