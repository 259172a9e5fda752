"""Verification of a candidate symmetry against the robot's own dynamics, and its diagnosis.

For an element g = (R, joint action), :func:`verify` gathers what decides and what explains:

- the acceptance residuals, the whole-body dynamics at random configurations, each relative to
  its own scale (:mod:`morphoid.symmetry.acceptance`, the ACCEPTANCE registry): these are
  compared with ``--tol``;
- the per-body comparison at q0 and g.q0 (:mod:`morphoid.symmetry.comparison`), which names the
  links, is the spec's ``parameters`` residual and each pair's fingerprint
  (``Verification.link_residuals``) that ``morphoid check`` compares;
- which parameter produces the deciding residual, measured (:mod:`morphoid.symmetry.diagnosis`);
- how far the image of the joint-limit box leaves it (``limits``), graded like the dynamics.

Their names are imported from those modules; this one is the stage's entry point (:func:`verify`).
"""

from __future__ import annotations

import numpy as np

from morphoid._numerics import rank_key
from morphoid.robot.kinematics import Pose
from morphoid.robot.model import Robot
from morphoid.symmetry.acceptance import Samples, dynamics_residuals
from morphoid.symmetry.comparison import compare_pairs
from morphoid.symmetry.diagnosis import rank_causes
from morphoid.symmetry.group import JointAction, Verification, preserves_gravity
from morphoid.symmetry.limits import LIMIT_EXACT, LIMIT_TOL, limit_residual

__all__ = ["LIMIT_EXACT", "LIMIT_TOL", "limit_violations", "verify"]



def limit_violations(robot: Robot, action: JointAction) -> tuple[float, tuple[tuple[str, float], ...]]:
    """(the limit residual, (joint, how far [rad | m] its image range leaves its box) beyond LIMIT_EXACT)."""
    residual, joints = limit_residual(robot, action)
    return residual, tuple((name, leave) for name, leave, _ in joints)


def verify(
    robot: Robot, R: np.ndarray, action: JointAction, p0: Pose, L: float, tol: float,
    samples: Samples,
) -> Verification:
    """Check g = (R, action) at the sampled configurations against pinocchio.

    The acceptance residuals are the whole-body dynamics (``dynamics_residuals``); the per-body
    comparison (``compare_pairs``) is the diagnosis and the check fingerprint. The diagnosis ranks
    the parameters by how much of the deciding residual each one produces
    (:func:`morphoid.symmetry.diagnosis.rank_causes`).
    """
    res = dynamics_residuals(robot, R, action, L, samples)
    pairs = compare_pairs(robot, R, action, L, float(p0.masses.sum()), p0)
    worst_pairs = [pair.worst.discrepancy for pair in pairs if pair.causes]
    res["parameters"] = max((d.relative for d in worst_pairs), default=0.0)
    ranked = rank_causes(robot, R, action, L, samples, res, pairs, p0)
    named = {(d.source_link, d.image_link, d.quantity) for d in ranked}
    over = [d for d in sorted(worst_pairs, key=lambda d: (-rank_key(d.relative), d.source_link, d.image_link))
            if d.relative > tol and (d.source_link, d.image_link, d.quantity) not in named]
    mismatch, violations = limit_violations(robot, action)
    return Verification(
        residuals=res,
        preserves_gravity=preserves_gravity(R),
        feasible_limits=mismatch <= LIMIT_TOL,
        limit_mismatch=mismatch,
        discrepancies=tuple(ranked) + tuple(over),
        link_residuals={pair.key: pair.fingerprint for pair in pairs},
        limit_violations=violations,
    )
