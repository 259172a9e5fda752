"""The random-configuration sampler: each mode's intervals, the base, and the draw order."""

import numpy as np
import pinocchio as pin
import pytest

from morphoid.robot.load import load_robot
from morphoid.robot.model import CONTINUOUS, PRISMATIC
from morphoid.robot.sampling import FULL_PERIOD, WITHIN_LIMITS, NearNeutral, random_configurations

N = 200
UNIT_TOL = 1e-12


@pytest.fixture(scope="module")
def pr2():
    """A floating base with revolute, continuous and prismatic joints."""
    return load_robot("pr2")


def _values(robot, qs, joint):
    if joint.type == CONTINUOUS:
        c, s = qs[:, joint.idx_q], qs[:, joint.idx_q + 1]
        assert np.abs(np.hypot(c, s) - 1.0).max() < UNIT_TOL
        return np.arctan2(s, c)
    return qs[:, joint.idx_q]


def test_within_limits_respects_limits_and_moves_the_base(pr2):
    qs = random_configurations(pr2, N, np.random.default_rng(1), WITHIN_LIMITS)
    for joint in pr2.joints:
        t = _values(pr2, qs, joint)
        lo = max(joint.lower, -np.pi) if joint.type != PRISMATIC else joint.lower
        hi = min(joint.upper, np.pi) if joint.type != PRISMATIC else joint.upper
        if not np.isfinite(lo + hi):
            lo, hi = -np.pi, np.pi
        assert lo <= t.min() and t.max() <= hi, joint.name
    assert np.abs(np.linalg.norm(qs[:, 3:7], axis=1) - 1.0).max() < UNIT_TOL
    assert np.linalg.norm(qs[:, :3], axis=1).min() > 0.0
    model, data = pr2.model, pr2.model.createData()
    for q in qs[:5]:  # valid configurations for pinocchio
        pin.forwardKinematics(model, data, q)
        assert np.isfinite(data.oMi[model.njoints - 1].translation).all()


def test_full_period_ignores_limits_and_keeps_the_base(pr2):
    qs = random_configurations(pr2, N, np.random.default_rng(2), FULL_PERIOD)
    np.testing.assert_array_equal(qs[:, :7], np.tile(pr2.neutral()[:7], (N, 1)))
    revolute = [j for j in pr2.joints if j.type != PRISMATIC]
    spread = max(np.ptp(_values(pr2, qs, j)) for j in revolute)
    assert spread > 5.0  # the whole circle, beyond any of pr2's revolute limits' clipping
    for joint in pr2.joints:
        bound = 1.0 if joint.type == PRISMATIC else np.pi
        assert np.abs(_values(pr2, qs, joint)).max() <= bound


def test_near_neutral_stays_small_within_limits(pr2):
    amplitude, length = 0.3, 0.5
    qs = random_configurations(pr2, N, np.random.default_rng(3), NearNeutral(amplitude, length))
    np.testing.assert_array_equal(qs[:, :7], np.tile(pr2.neutral()[:7], (N, 1)))
    for joint in pr2.joints:
        t = _values(pr2, qs, joint)
        a = amplitude * (length if joint.type == PRISMATIC else 1.0)
        if joint.lower > a or joint.upper < -a:  # limits exclude [-a, a]: held at the nearest limit
            assert np.ptp(t) == 0.0
        else:
            assert max(-a, joint.lower) <= t.min() and t.max() <= min(a, joint.upper), joint.name


def test_draw_order_is_joint_by_joint_then_the_base(pr2):
    """The stored residuals depend on this order: joint after joint, n draws each, then the base."""
    n, rng = 4, np.random.default_rng(7)
    qs = random_configurations(pr2, n, np.random.default_rng(7), WITHIN_LIMITS)
    for joint in pr2.joints:
        lo, hi = WITHIN_LIMITS.interval(joint)
        np.testing.assert_allclose(_values(pr2, qs, joint), rng.uniform(lo, hi, n), atol=1e-12)
    np.testing.assert_array_equal(qs[:, :3], rng.normal(0.0, 1.0, (n, 3)))
