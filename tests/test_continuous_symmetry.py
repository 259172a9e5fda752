"""Issue 11 item 7: the SO(2) of a fixed-base arm whose whole mechanism turns about its first joint.

Oracle: pinocchio at fresh configurations. Turning the first joint by any theta rotates every
frame by Rot(axis, theta) about the base origin and leaves the mass matrix unchanged.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
import urdf_factory
from typer.testing import CliRunner
from urdf_factory import _joint, _link, box_inertia

from morphoid import identify
from morphoid.cli.app import app
from morphoid.symmetry.group import SymmetryGroup

runner = CliRunner()
RNG_SEED = 11
ATOL = 1e-12  # [m], [kg m^2]: exact by construction


def arm(*, pan_xyz=(0.0, 0.0, 0.1), pan="continuous", second_root: bool = False) -> str:
    """A base, a pan joint about z, then a shoulder and an elbow (asymmetric links: no mirror needed)."""
    text = '<robot name="arm">\n' + _link("base", 2.0, (0.0, 0.0, 0.05), box_inertia(2.0, 0.2, 0.2, 0.1))
    text += _joint("pan", pan, "base", "turret", pan_xyz, axis=(0, 0, 1), limit=(-2.9, 2.9))
    text += _link("turret", 1.0, (0.01, 0.02, 0.05), box_inertia(1.0, 0.1, 0.12, 0.1))
    text += _joint("shoulder", "revolute", "turret", "upper", (0.0, 0.05, 0.1), axis=(0, 1, 0))
    text += _link("upper", 0.8, (0.1, 0.0, 0.2), box_inertia(0.8, 0.05, 0.06, 0.4))
    text += _joint("elbow", "revolute", "upper", "fore", (0.0, 0.0, 0.4), axis=(0, 1, 0))
    text += _link("fore", 0.5, (0.03, 0.01, 0.15), box_inertia(0.5, 0.04, 0.05, 0.3))
    if second_root:
        text += _joint("tool", "revolute", "base", "side", (0.2, 0.0, 0.0), axis=(1, 0, 0))
        text += _link("side", 0.3, (0.0, 0.0, 0.02), box_inertia(0.3, 0.05, 0.05, 0.05))
    return text + "</robot>\n"


def _group(tmp_path, text) -> SymmetryGroup:
    return identify(urdf_factory.write(tmp_path, "arm", text), fixed_base=True, samples=16)


def test_the_pan_rotation_is_a_continuous_symmetry_by_pinocchio(tmp_path):
    path = urdf_factory.write(tmp_path, "arm", arm())
    model = pin.buildModelFromUrdf(str(path))
    data = model.createData()
    rng = np.random.default_rng(RNG_SEED)
    pan = model.joints[model.getJointId("pan")]
    for _ in range(8):
        q = pin.randomConfiguration(model, -np.ones(model.nq), np.ones(model.nq))
        theta = rng.uniform(-np.pi, np.pi)
        turned = q.copy()
        c, s = q[pan.idx_q], q[pan.idx_q + 1]  # continuous: (cos, sin)
        turned[pan.idx_q:pan.idx_q + 2] = [c * np.cos(theta) - s * np.sin(theta), s * np.cos(theta) + c * np.sin(theta)]
        M = pin.crba(model, data, q).copy()
        pin.forwardKinematics(model, data, q)
        frames = [data.oMi[k].copy() for k in range(model.njoints)]
        M_turned = pin.crba(model, data, turned).copy()
        pin.forwardKinematics(model, data, turned)
        Rz = pin.utils.rotate("z", theta)
        np.testing.assert_allclose(np.triu(M_turned), np.triu(M), atol=ATOL)
        for k in range(1, model.njoints):
            np.testing.assert_allclose(data.oMi[k].translation, Rz @ frames[k].translation, atol=ATOL)

    group = _group(tmp_path, arm())
    c = group.continuous
    assert c is not None and c.group == "SO(2)" and c.joint == "pan"
    np.testing.assert_allclose(c.axis, [0.0, 0.0, 1.0])
    assert c.keeps_gravity and c.keeps_limits


def test_the_discrete_half_turn_is_a_member(tmp_path):
    """The r180_z found as an element is the pan turned by pi: a member of the SO(2)."""
    group = _group(tmp_path, arm())
    assert "r180_z" in group.names, group.names
    assert "r180_z" in group.continuous.members
    r180 = group.element("r180_z")
    k = group.robot.joint_names.index("pan")
    assert abs(abs(r180.action.offset[k]) - np.pi) < 1e-9


def test_a_limited_pan_keeps_the_symmetry_but_says_it_leaves_the_range(tmp_path):
    group = _group(tmp_path, arm(pan="revolute"))
    assert group.continuous is not None and not group.continuous.keeps_limits
    assert "leaves pan's range" in group.continuous.summary()


@pytest.mark.parametrize("text", [arm(pan_xyz=(0.05, 0.0, 0.1)), arm(second_root=True)],
                         ids=["axis-off-the-base-origin", "a-second-joint-on-the-base"])
def test_no_continuous_symmetry_where_the_mechanism_does_not_turn_as_one(tmp_path, text):
    assert _group(tmp_path, text).continuous is None


def test_a_floating_base_has_none(tmp_path):
    assert identify(urdf_factory.write(tmp_path, "arm", arm()), fixed_base=False, samples=16).continuous is None


def test_the_spec_and_the_summary_say_so(tmp_path):
    path = urdf_factory.write(tmp_path, "arm", arm())
    spec = tmp_path / "arm.symmetry.yaml"
    result = runner.invoke(app, ["identify", str(path), "--fixed-base", "-o", str(spec)])
    assert result.exit_code == 0, result.output
    assert "continuous symmetry SO(2)" in result.output and "r180_z" in result.output
    again = SymmetryGroup.load(spec)
    assert again.continuous == _group(tmp_path, arm()).continuous
    assert "continuous_symmetry:" in spec.read_text()
