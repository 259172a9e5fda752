"""Which parameter produces a residual: measured by mirroring it, not guessed from its size.

A per-body difference says how far a parameter is from its mirror image relative to that body
(a 1.5 mm CoM offset on a base whose CoM is near its origin is "30%"), not how much it changes the
dynamics. So for the acceptance test that decided (the largest residual), each suspect parameter
of a pair (k, phi(k)), mass, CoM or rotational inertia of the image body, is replaced by its
mirrored counterpart (the source body's, mapped by R into the image body's joint frame; for a
body that is its own image, the mean of it and its image) and the test is re-measured on
``RANK_SAMPLES`` of the verification configurations. The contribution is the fraction of the
residual that the replacement removes; causes are ranked by it.

Suspects are pre-selected by their size in the units of the dynamics, so that a robot with many
bodies re-measures only ``MAX_SUSPECTS``: |dm| L^2, m |dc| L and ||dI||_F [kg m^2].
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pinocchio as pin

from morphoid._numerics import rank_key
from morphoid.robot.kinematics import Pose, pose
from morphoid.robot.model import Robot
from morphoid.symmetry.acceptance import ACCEPTANCE_TESTS, GRAVITY, Samples, dynamics, dynamics_residuals
from morphoid.symmetry.action import act_q
from morphoid.symmetry.comparison import PairComparison
from morphoid.symmetry.group import Discrepancy, JointAction

EXACT = 1e-9
RANK_SAMPLES = 24
MAX_SUSPECTS = 6
MIN_CONTRIBUTION = 0.05  # causes that remove less of the residual are not named
QUANTITIES = ("mass", "CoM", "rotational inertia")


def _resampled(robot: Robot, samples: Samples) -> Samples:
    """``samples``' configurations with the source quantities of ``robot`` (an edited model)."""
    return Samples(samples.qs, dynamics(robot, samples.qs, GRAVITY), samples.mass)


def _mirrored(robot: Robot, R: np.ndarray, k: int, m: int, p0: Pose, p1: Pose, quantity: str) -> pin.Inertia:
    """Body m's inertia with ``quantity`` replaced by body k's mapped by R (mean if k == m)."""
    model = robot.model
    ids = [robot.base_pin_id] + [j.pin_id for j in robot.joints]
    own, src = model.inertias[ids[m]], model.inertias[ids[k]]
    T = p1.rotations[m].T @ R @ p0.rotations[k]
    mass = src.mass
    lever = p1.rotations[m].T @ (R @ p0.coms[k] - p1.origins[m])
    inertia = T @ src.inertia @ T.T
    if k == m:
        mass, lever, inertia = (mass + own.mass) / 2, (lever + own.lever) / 2, (inertia + own.inertia) / 2
    new = {"mass": own.mass, "CoM": own.lever, "rotational inertia": own.inertia}
    new[quantity] = {"mass": mass, "CoM": lever, "rotational inertia": inertia}[quantity]
    return pin.Inertia(float(new["mass"]), np.asarray(new["CoM"]), np.asarray(new["rotational inertia"]))


def _suspects(robot: Robot, R: np.ndarray, phi: list[int], p0: Pose, p1: Pose, L: float):
    """(size [kg m^2], k, m, quantity) of every body parameter that differs from its image."""
    out, seen = [], set()
    first = 0 if robot.floating_base else 1
    for k, m in enumerate(phi):
        if k < first or frozenset((k, m)) in seen:
            continue
        seen.add(frozenset((k, m)))
        dm = abs(p1.masses[m] - p0.masses[k])
        dc = np.linalg.norm(p1.coms[m] - R @ p0.coms[k])
        dI = np.linalg.norm(p1.inertias[m] - R @ p0.inertias[k] @ R.T)
        for size, quantity in ((dm * L * L, "mass"), (p0.masses[k] * dc * L, "CoM"), (dI, "rotational inertia")):
            if size > 1e-15:
                out.append((float(size), k, m, quantity))
    largest = max((s[0] for s in out), default=0.0)
    return sorted(out, key=lambda s: (-rank_key(s[0], largest), s[1], s[2], s[3]))[:MAX_SUSPECTS]


def _cause_of(robot: Robot, pair: PairComparison, quantity: str) -> Discrepancy | None:
    """The link pair of a body pair that carries most of ``quantity``'s difference.

    Where pinocchio merged links into one body (an IMU fixed to a trunk), a light link far off
    the plane has the largest relative CoM difference, but the heavy one moves the dynamics:
    weigh each link's difference by its mass (CoM, mass) or its inertia's size.
    """
    def size(d: Discrepancy) -> float:
        link = robot.link_inertials.get(d.image_link)
        if link is None:
            return d.relative
        shown = d.relative if d.scaled is None else d.scaled
        if quantity == "rotational inertia":
            return shown * float(np.abs(link.inertia).max())
        return shown * link.mass

    found = [c.discrepancy for c in pair.causes if c.discrepancy.quantity == quantity]
    largest = max((size(d) for d in found), default=0.0)
    return max(found, key=lambda d: rank_key(size(d), largest)) if found else None


def rank_causes(robot: Robot, R: np.ndarray, action: JointAction, L: float, samples: Samples,
                residuals: dict[str, float], pairs: list[PairComparison], p0: Pose) -> list[Discrepancy]:
    """The parameters that produce the deciding residual, largest contribution first.

    Each returned discrepancy carries ``test`` (the deciding acceptance test) and ``contribution``
    (the fraction of its residual that mirroring the parameter removes, on ``RANK_SAMPLES``).
    """
    test = max(ACCEPTANCE_TESTS, key=lambda t: residuals.get(t, 0.0))
    if residuals.get(test, 0.0) < EXACT or not len(samples.qs):
        return []
    phi = [0] + [int(i) + 1 for i in action.joint_map]
    p1 = pose(robot, act_q(robot, R, action, robot.neutral()))
    suspects = _suspects(robot, R, phi, p0, p1, L)
    if not suspects:
        return []
    n = min(RANK_SAMPLES, len(samples.qs))
    subset = samples.first(n)
    before = dynamics_residuals(robot, R, action, L, subset)[test]
    if before < EXACT:
        return []
    ids = [robot.base_pin_id] + [j.pin_id for j in robot.joints]
    out = []
    for _, k, m, quantity in suspects:
        model = pin.Model(robot.model)
        model.inertias[ids[m]] = _mirrored(robot, R, k, m, p0, p1, quantity)
        fixed = replace(robot, model=model)
        after = dynamics_residuals(fixed, R, action, L, _resampled(fixed, subset))[test]
        share = (before - after) / before
        cause = _cause_of(robot, pairs[k], quantity)
        if share >= MIN_CONTRIBUTION and cause is not None:
            out.append(replace(cause, test=test, contribution=float(min(share, 1.0))))
    return sorted(out, key=lambda d: (-rank_key(d.contribution), d.source_link, d.image_link, d.quantity))
