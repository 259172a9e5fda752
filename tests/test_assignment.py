"""The joint-map search's arithmetic without numpy's dispatch, held to numpy's to the bit (issue 26).

Identification's hot loops run on Python floats or batched arrays where numpy's per-call overhead
cost more than the arithmetic: the small optimal assignment, pairwise line mismatches, 3-vector
cross products, joint anchors. Specs must not change by a bit, so each is compared with the numpy
computation it replaced (the oracle) on random, tied, infinite and NaN inputs; the assignment's
optimality is scipy's.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import morphoid.algebra.assignment as assignment
from morphoid.robot.kinematics import joint_anchors, pose
from morphoid.robot.load import load_robot
from morphoid.robot.sampling import random_configurations
from morphoid.symmetry.joint_action import _cross, _line_mismatch, _line_mismatches


def numpy_assignment(cost):
    """The numpy loop, at every size (the Python-float path switched off)."""
    small, assignment.SMALL = assignment.SMALL, -1
    try:
        with np.errstate(invalid="ignore"):  # inf - inf in the potentials, as the loop always did
            return assignment.linear_sum_assignment(cost)
    finally:
        assignment.SMALL = small


_ENTRIES = st.one_of(st.floats(-10, 10), st.sampled_from([0.0, 1.0, 2.0, np.inf]))


@settings(max_examples=400, deadline=None)
@given(cost=hnp.arrays(float, st.tuples(st.integers(1, 5), st.integers(1, 6)), elements=_ENTRIES))
def test_the_small_assignment_is_the_numpy_loops_to_the_bit(cost):
    """Ties (repeated integers) and infinite costs included: the same rows and columns."""
    rows, cols = assignment.linear_sum_assignment(cost)
    expected_rows, expected_cols = numpy_assignment(cost)
    assert rows.tolist() == expected_rows.tolist() and cols.tolist() == expected_cols.tolist()


def test_the_small_assignment_picks_numpys_first_nan_too():
    rng = np.random.default_rng(0)
    for _ in range(500):
        cost = rng.integers(0, 2, size=(rng.integers(1, 5), rng.integers(1, 6))).astype(float)
        cost[rng.random(cost.shape) < 0.2] = np.nan
        expected = numpy_assignment(cost)
        got = assignment.linear_sum_assignment(cost)
        assert [a.tolist() for a in got] == [a.tolist() for a in expected]


def test_the_small_assignment_is_optimal():
    scipy_optimize = pytest.importorskip("scipy.optimize")
    rng = np.random.default_rng(1)
    for _ in range(300):
        cost = rng.normal(size=(rng.integers(1, 6), rng.integers(1, 7)))
        rows, cols = assignment.linear_sum_assignment(cost)
        r, c = scipy_optimize.linear_sum_assignment(cost)
        assert np.isclose(cost[rows, cols].sum(), cost[r, c].sum(), rtol=0, atol=1e-12)


def test_pairwise_line_mismatches_are_the_pairwise_calls():
    rng = np.random.default_rng(2)
    for _ in range(500):
        us = rng.normal(size=(rng.integers(1, 7), 3))
        ws = rng.normal(size=(rng.integers(1, 7), 3))
        us /= np.linalg.norm(us, axis=1)[:, None]
        ws /= np.linalg.norm(ws, axis=1)[:, None]
        n = min(len(us), len(ws))
        ws[:n] = -us[:n] + 1e-9 * rng.normal(size=(n, 3))  # nearly antiparallel: the up-to-sign branch
        expected = np.array([[_line_mismatch(u, w) for w in ws] for u in us])
        assert np.array_equal(_line_mismatches(list(us), list(ws)), expected)


def test_the_cross_product_is_numpys():
    rng = np.random.default_rng(3)
    a, b = rng.normal(size=(2000, 3)), 1e-3 * rng.normal(size=(2000, 3))
    assert all(np.array_equal(_cross(x, y), np.cross(x, y)) for x, y in zip(a, b))


@pytest.mark.parametrize("name", ["talos_full", "solo12", "hyq"])
def test_joint_anchors_are_the_numpy_recursions(name):
    robot = load_robot(name)
    for q in random_configurations(robot, 10, np.random.default_rng(4)):
        p = pose(robot, q)
        expected = np.empty_like(p.origins)
        expected[0] = p.origins[0]
        for k, joint in enumerate(robot.joints):
            o, a = p.origins[k + 1], p.axes[k + 1]
            expected[k + 1] = o + a * (a @ (expected[joint.parent + 1] - o))
        assert np.array_equal(joint_anchors(robot, p), expected)
