"""Random configurations of a robot: one sampler, one mode per purpose.

The sampler draws, joint by joint in pinocchio's order, ``n`` values uniform in the interval the
mode gives that joint (an angle [rad] or a displacement [m]), then, if the mode moves the base, the
floating base's position and orientation. A continuous joint is written as (cos t, sin t). A ball
joint draws its unit quaternion (x, y, z, w) in its place in that order: uniform on SO(3)
(a normalised Gaussian quaternion), or in :class:`NearNeutral` a rotation vector uniform in
[-a, a]^3; robots without ball joints keep their stream of numbers.

The draw order is part of the contract: the verification's residuals are stored in the committed
specs, so for a given seed the stream of numbers must never change.

Modes (why three distributions):

- :data:`WITHIN_LIMITS` (verification): equivariance is checked where the robot can actually be,
  so each joint stays within its limits, and an angle beyond one turn adds nothing, so revolute
  joints are clipped to [-pi, pi]. Joints without usable limits take the full circle. The base
  gets a random position and a uniformly random orientation, so that the base part of the action
  (X_B -> X_g X_B X_g^-1) is exercised too.
- :data:`FULL_PERIOD` (the joint-space inertia fit): M(q) is a trigonometric polynomial of period
  2 pi in every angle and a quadratic in every displacement, an identity that holds at any q, limits
  or not. Sampling the whole period (and a unit interval for prismatic joints) keeps the
  least-squares basis well conditioned even for joints with narrow limits. M does not depend on
  the base pose, so the base stays at the neutral pose.
- :class:`NearNeutral` (pictures): small displacements around q0 keep a stick figure legible;
  limits are respected, and the base stays at the neutral pose so every panel shows the same base.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from morphoid.robot.model import BALL, CONTINUOUS, PRISMATIC, Joint, Robot


@dataclass(frozen=True)
class WithinLimits:
    """Each joint uniform within its limits (revolute ones clipped to [-pi, pi]); random base."""

    moves_base: ClassVar[bool] = True

    def interval(self, joint: Joint) -> tuple[float, float]:
        """Limits when finite and non-empty, else the full circle; angles at most one turn."""
        if joint.type == CONTINUOUS:
            return -np.pi, np.pi
        lo, hi = joint.lower, joint.upper
        if not (np.isfinite(lo) and np.isfinite(hi)) or hi <= lo:
            lo, hi = -np.pi, np.pi
        if joint.type != PRISMATIC:
            lo, hi = max(lo, -np.pi), min(hi, np.pi)
        return lo, hi


@dataclass(frozen=True)
class FullPeriod:
    """Angles over the full circle and displacements over [-1, 1] m, limits ignored; neutral base."""

    moves_base: ClassVar[bool] = False

    def interval(self, joint: Joint) -> tuple[float, float]:
        """[-1, 1] for a prismatic joint, [-pi, pi] for every other."""
        return (-1.0, 1.0) if joint.type == PRISMATIC else (-np.pi, np.pi)


@dataclass(frozen=True)
class NearNeutral:
    """Each joint uniform in [-a, a] intersected with its limits; neutral base.

    ``amplitude`` a is in rad; a prismatic joint's interval is scaled by ``length`` [m per rad].
    """

    amplitude: float
    length: float = 1.0
    moves_base: ClassVar[bool] = False

    def interval(self, joint: Joint) -> tuple[float, float]:
        """[-a, a] within the limits; a joint whose limits exclude it sits at the limit nearest 0."""
        a = self.amplitude * (self.length if joint.type == PRISMATIC else 1.0)
        lo, hi = max(joint.lower, -a), min(joint.upper, a)
        if lo > hi:
            lo = hi = float(np.clip(0.0, joint.lower, joint.upper))
        return lo, hi


WITHIN_LIMITS = WithinLimits()
FULL_PERIOD = FullPeriod()
SamplingMode = WithinLimits | FullPeriod | NearNeutral


def random_configurations(
    robot: Robot, n: int, rng: np.random.Generator, mode: SamplingMode = WITHIN_LIMITS
) -> np.ndarray:
    """``n`` random full configurations (n, nq), drawn as the module docstring says."""
    qs = np.tile(robot.neutral(), (n, 1))
    for joint in robot.joints:
        if joint.type == BALL:
            qs[:, joint.idx_q:joint.idx_q + 4] = _ball_quaternions(mode, n, rng)
            continue
        t = rng.uniform(*mode.interval(joint), n)
        if joint.type == CONTINUOUS:
            qs[:, joint.idx_q], qs[:, joint.idx_q + 1] = np.cos(t), np.sin(t)
        else:
            qs[:, joint.idx_q] = t
    if robot.floating_base and mode.moves_base:
        qs[:, :3] = rng.normal(0.0, 1.0, (n, 3))
        quats = rng.normal(size=(n, 4))  # a normalised Gaussian quaternion is uniform on SO(3)
        qs[:, 3:7] = quats / np.linalg.norm(quats, axis=1, keepdims=True)
    return qs


def _ball_quaternions(mode: SamplingMode, n: int, rng: np.random.Generator) -> np.ndarray:
    """(n, 4) unit quaternions x y z w of a ball joint under ``mode`` (module docstring)."""
    if isinstance(mode, NearNeutral):
        w = rng.uniform(-mode.amplitude, mode.amplitude, (n, 3))  # rotation vectors [rad]
        angle = np.linalg.norm(w, axis=1, keepdims=True)
        axis = np.divide(w, angle, out=np.zeros_like(w), where=angle > 0)
        return np.hstack([axis * np.sin(angle / 2), np.cos(angle / 2)])
    quats = rng.normal(size=(n, 4))
    return quats / np.linalg.norm(quats, axis=1, keepdims=True)
