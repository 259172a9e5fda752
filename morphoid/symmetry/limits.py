"""The joint-limit box and its image under a joint action.

Joint i's image range under (g.q)_i = s q_j + o is s [lo_j, hi_j] + o. For a revolute joint an
angle is defined modulo 2 pi, so the image is compared with [lo_i, hi_i] at the turn that fits it
best; a continuous joint (or a range of a full turn) takes any offset. How far the image leaves
the box, [rad] or [m], is what the joint-map choice ranks first (``range_leave``) and what
verification reports; ``fit_offset`` stores an offset as the representative that keeps the range
(an offset -0.349 on a joint limited to [0, 5.9] is stored as 5.934).
"""

from __future__ import annotations

import numpy as np

from morphoid._numerics import rank_key
from morphoid.robot.model import BALL, CONTINUOUS, PRISMATIC

TWO_PI = 2 * np.pi
FULL_TURN = TWO_PI - 1e-9  # [rad] a range this wide holds every angle
# The limit residual of an element is the largest fraction of a joint's range by which the image of
# the limit box leaves it (docs/tolerance.md, "Joint limits", has the evidence): below LIMIT_EXACT
# it is the description's rounding (the bundled robots' rounding ends at 8.8e-6, icub_reduced's
# ankle roll; the next is tiago_pro's arm at 1.2e-3), up to LIMIT_TOL approximate (a 1.6% sliver
# between two hip ranges of a Menagerie quadruped, Valkyrie's torso yaw 5.9%, icub's neck roll
# 7.7%), above it broken: LIMIT_TOL sits in the gap between icub's 7.7% and ANYmal C's hip
# abductions under a half turn (19%); offset-pi maps leave by 50% and more.
LIMIT_EXACT = 1e-4
LIMIT_TOL = 1e-1
SPAN_FLOOR = 1e-3  # [rad | m] a range narrower than this is measured as this wide (a range of one value)


def _bounded(joint) -> bool:
    return (joint.type not in (CONTINUOUS, BALL) and np.isfinite(joint.lower)
            and np.isfinite(joint.upper))


def _periodic(joint) -> bool:
    return joint.type != PRISMATIC


def _image(source, sign: float, offset: float) -> tuple[float, float]:
    lo, hi = sorted((sign * source.lower + offset, sign * source.upper + offset))
    return float(lo), float(hi)


def _turns(image, lo: float) -> float:
    """The multiple of 2 pi bringing an interval that starts at ``lo`` nearest ``image``'s range."""
    return float(np.round((image.lower - lo) / TWO_PI) * TWO_PI) if _periodic(image) else 0.0


def range_leave(source, image, sign: float, offset: float) -> float:
    """How far [rad | m] the image of ``source``'s range leaves ``image``'s (0 when it stays in).

    ``source`` and ``image`` are joints (``type``, ``lower``, ``upper``); an unbounded joint on
    either side, or an image range of a full turn, leaves nothing.
    """
    if not (_bounded(source) and _bounded(image)):
        return 0.0
    if _periodic(image) and image.upper - image.lower >= FULL_TURN:
        return 0.0  # every angle is in a full turn
    lo, hi = _image(source, sign, offset)
    shift = _turns(image, lo)
    return float(max(image.lower - (lo + shift), (hi + shift) - image.upper, 0.0))


def endpoint_mismatch(source, image, sign: float, offset: float) -> float:
    """The largest endpoint difference of the image range and ``image``'s, relative to its range."""
    if not (_bounded(source) and _bounded(image)):
        return 0.0
    if _periodic(image) and image.upper - image.lower >= FULL_TURN and source.upper - source.lower >= FULL_TURN:
        return 0.0
    lo, hi = _image(source, sign, offset)
    shift = _turns(image, lo)
    span = max(image.upper - image.lower, 1e-9)
    return float(max(abs(lo + shift - image.lower), abs(hi + shift - image.upper)) / span)


def fit_offset(source, image, sign: float, offset: float) -> float:
    """``offset`` moved by whole turns so that the image range lands in ``image``'s range.

    Only a bounded revolute image joint moves: a prismatic offset is a length, a continuous
    joint's any angle is as good (it stays as given).
    """
    if not (_periodic(image) and _bounded(source) and _bounded(image)):
        return float(offset)
    lo, _ = _image(source, sign, offset)
    return float(offset + _turns(image, lo))


def limit_residual(robot, action) -> tuple[float, tuple[tuple[str, float, float], ...]]:
    """(the limit residual, every joint whose image range leaves its box by more than LIMIT_EXACT).

    Each joint is (name, how far [rad | m], that as a fraction of its range), worst first; the
    residual is the largest fraction (0 when every image range stays in its box).
    """
    worst, out = 0.0, []
    for i, joint in enumerate(robot.joints):
        source = robot.joints[int(action.perm[i])]
        leave = range_leave(source, joint, float(action.sign[i]), float(action.offset[i]))
        if leave <= 0.0:
            continue
        relative = leave / max(joint.upper - joint.lower, SPAN_FLOOR)
        worst = max(worst, relative)
        if relative > LIMIT_EXACT:
            out.append((joint.name, float(leave), float(relative)))
    return float(worst), tuple(sorted(out, key=lambda x: (-rank_key(x[2]), x[0])))


def limit_status(residual: float) -> str:
    """The grade of a limit residual, exact | approximate | broken (LIMIT_EXACT, LIMIT_TOL)."""
    if residual <= LIMIT_EXACT:
        return "exact"
    return "approximate" if residual <= LIMIT_TOL else "broken"
