"""The acceptance tests are one registry (morphoid.symmetry.acceptance.ACCEPTANCE).

What a new test must agree with, checked here: the spec's JSON Schema (its residual keys and
their description) and the verification, which runs every registered test.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from morphoid.robot.load import load_robot
from morphoid.symmetry import acceptance
from morphoid.symmetry.acceptance import ACCEPTANCE, ACCEPTANCE_TESTS, TESTS, draw_samples, dynamics_residuals
from morphoid.symmetry.joint_action import JointAction

SCHEMA = Path(__file__).resolve().parents[1] / "morphoid" / "io" / "schema" / "symmetry_spec.schema.json"
EXACT = 1e-12  # the identity element maps every quantity onto itself up to rounding


def test_the_schema_requires_exactly_the_registered_residuals():
    residuals = json.loads(SCHEMA.read_text())["$defs"]["residuals"]
    assert residuals["required"] == list(TESTS)
    assert TESTS == (*ACCEPTANCE, "parameters") == (*ACCEPTANCE_TESTS, "parameters")
    for name in ACCEPTANCE:
        assert name in residuals["description"], name


def test_verification_runs_every_registered_test(monkeypatch):
    """A test added to the registry is measured with the others (here a fake one, on solo12)."""
    robot = load_robot("solo12")
    samples = draw_samples(robot, 4, seed=0)
    n = robot.n_js
    identity = JointAction(perm=np.arange(n), sign=np.ones(n), offset=np.zeros(n))
    seen = []
    monkeypatch.setitem(ACCEPTANCE, "base_mass", lambda x: seen.append(x.samples.qs.shape) or 0.5)
    res = dynamics_residuals(robot, np.eye(3), identity, 1.0, samples)
    assert list(res) == [*ACCEPTANCE_TESTS, "base_mass", "parameters"]
    assert res["base_mass"] == 0.5 and seen == [samples.qs.shape]
    assert all(res[t] < EXACT for t in ACCEPTANCE_TESTS)  # the identity is a symmetry of anything


def test_a_name_is_registered_once():
    for name in ("com", "parameters"):
        with pytest.raises(ValueError, match="registered twice"):
            acceptance.acceptance_test(name)(lambda x: 0.0)
    assert "parameters" not in ACCEPTANCE
