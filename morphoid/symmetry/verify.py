"""Verification of a candidate symmetry against the robot's own dynamics, and its diagnosis.

For an element g = (R, joint action), :func:`verify` gathers what decides and what explains:

- the acceptance residuals, the whole-body dynamics at random configurations, each relative to
  its own scale (:mod:`morphoid.symmetry.acceptance`, the ACCEPTANCE registry): these are
  compared with ``--tol``;
- the per-body comparison at q0 and g.q0 (:mod:`morphoid.symmetry.comparison`), which names the
  links, is the spec's ``parameters`` residual and each pair's fingerprint
  (``Verification.link_residuals``) that ``morphoid check`` compares;
- which parameter produces the deciding residual, measured (:mod:`morphoid.symmetry.diagnosis`);
- whether the joint limits map onto themselves.

The names of the two modules above are re-exported here: this is the stage's entry point.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from morphoid.robot.kinematics import Pose
from morphoid.robot.model import Robot
from morphoid.symmetry.acceptance import (
    ACCEPTANCE,
    ACCEPTANCE_TESTS,
    GRAVITY,
    TESTS,
    Dynamics,
    Samples,
    acceptance_test,
    draw_samples,
    dynamics,
    dynamics_residuals,
    moving_mass,
    preserves_gravity,
)
from morphoid.symmetry.comparison import (
    FINGERPRINT_COMPONENTS,
    INERTIA_FLOOR,
    LENGTH_FLOOR,
    MASS_FLOOR,
    QUANTITY_COMPONENTS,
    Cause,
    Discrepancy,
    PairComparison,
    compare_pairs,
    component_indices,
    distinct_percentages,
    fmt_vec,
    quantity_relative,
)
from morphoid.symmetry.diagnosis import rank_causes
from morphoid.symmetry.joint_action import JointAction

__all__ = [
    "ACCEPTANCE",
    "ACCEPTANCE_TESTS",
    "FINGERPRINT_COMPONENTS",
    "GRAVITY",
    "INERTIA_FLOOR",
    "LENGTH_FLOOR",
    "LIMIT_MARGIN_ABS",
    "LIMIT_MARGIN_REL",
    "MASS_FLOOR",
    "QUANTITY_COMPONENTS",
    "TESTS",
    "Cause",
    "Discrepancy",
    "Dynamics",
    "PairComparison",
    "Samples",
    "Verification",
    "acceptance_test",
    "compare_pairs",
    "component_indices",
    "distinct_percentages",
    "draw_samples",
    "dynamics",
    "dynamics_residuals",
    "fmt_vec",
    "limit_margin",
    "limit_violations",
    "moving_mass",
    "preserves_gravity",
    "quantity_relative",
    "verify",
]

LIMIT_MARGIN_ABS = 1e-3  # [rad | m] an image of the limit box may leave it by max(this, ...)
LIMIT_MARGIN_REL = 1e-2  # ... this fraction of the joint's range


@dataclass(frozen=True)
class Verification:
    """Worst relative residual of each test, and what breaks the element."""

    residuals: dict[str, float]
    preserves_gravity: bool
    feasible_limits: bool
    limit_mismatch: float
    discrepancies: tuple[Discrepancy, ...]  # pairs over tolerance, worst first
    # The fingerprint of every body pair (``PairComparison.fingerprint``, FINGERPRINT_COMPONENTS),
    # keyed by the source body's first link: what `morphoid check` compares component by
    # component, so a 0.1% edit of any link shows even under a larger recorded difference.
    link_residuals: dict[str, tuple[float, ...]] = field(default_factory=dict)
    # (joint, how far [rad | m] the image of the limit box leaves it), beyond ``limit_margin``
    limit_violations: tuple[tuple[str, float], ...] = ()

    @property
    def worst(self) -> float:
        """The largest acceptance residual: what --tol is compared with."""
        return max(self.residuals[k] for k in ACCEPTANCE_TESTS)


def limit_margin(joint) -> float:
    """How far [rad | m] an image of the limit box may leave it: max(1e-3, 1% of the range)."""
    return max(LIMIT_MARGIN_ABS, LIMIT_MARGIN_REL * (joint.upper - joint.lower))


def limit_violations(robot: Robot, action: JointAction) -> tuple[float, tuple[tuple[str, float], ...]]:
    """(worst relative mismatch, joints whose image range leaves their box by more than the margin).

    The image of joint j's range [lo_j, hi_j] under (g.q)_i = s q_j + o must lie in [lo_i, hi_i];
    each violation is (joint i, how far [rad | m] the image leaves it). The mismatch is the
    largest endpoint difference relative to the range (0 when the ranges map onto each other).
    """
    worst, out = 0.0, []
    for i, joint in enumerate(robot.joints):
        src = robot.joints[int(action.perm[i])]
        if not (np.isfinite(src.lower) and np.isfinite(joint.lower)):
            continue
        lo, hi = sorted((action.sign[i] * src.lower + action.offset[i],
                         action.sign[i] * src.upper + action.offset[i]))
        if joint.type != "prismatic":  # an interval of angles is the same shifted by 2 pi
            if joint.upper - joint.lower >= 2 * np.pi - 1e-9 and src.upper - src.lower >= 2 * np.pi - 1e-9:
                continue  # a full turn maps onto itself whatever the offset
            turns = np.round((joint.lower - lo) / (2 * np.pi)) * 2 * np.pi
            lo, hi = lo + turns, hi + turns
        span = max(joint.upper - joint.lower, 1e-9)
        worst = max(worst, abs(lo - joint.lower) / span, abs(hi - joint.upper) / span)
        leaves = max(joint.lower - lo, hi - joint.upper, 0.0)
        if leaves > limit_margin(joint):
            out.append((joint.name, float(leaves)))
    return float(worst), tuple(sorted(out, key=lambda x: -x[1]))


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
    over = [d for d in sorted(worst_pairs, key=lambda d: -d.relative)
            if d.relative > tol and (d.source_link, d.image_link, d.quantity) not in named]
    mismatch, violations = limit_violations(robot, action)
    return Verification(
        residuals=res,
        preserves_gravity=preserves_gravity(R),
        feasible_limits=not violations,
        limit_mismatch=mismatch,
        discrepancies=tuple(ranked) + tuple(over),
        link_residuals={pair.key: pair.fingerprint for pair in pairs},
        limit_violations=violations,
    )
