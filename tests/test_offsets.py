"""Offsets from kinematics only, chosen so that joint actions compose (issue 11, defects 3, 4).

Oracles: pinocchio's forward kinematics (the image child frame at g.q0 is the mirrored source
frame up to axis flips), the group axioms on the closed set, and the composed joint actions
equal to the action of the composed element, checked with pinocchio's mass matrix at fresh
random configurations.
"""

import numpy as np
import pinocchio as pin
import pytest
import urdf_factory as factory

from morphoid import identify
from morphoid.robot.sampling import random_configurations
from morphoid.symmetry.action import act_q, velocity_rep
from morphoid.symmetry.elements import compose, same_element

EXACT = 1e-9


def _group(tmp_path, name, text, **kw):
    return identify(factory.write(tmp_path, name, text), samples=64, **kw)


def test_a_foot_with_a_copied_inertial_is_not_rolled_to_absorb_it(tmp_path):
    # The right foot's CoM is 1 mm off its mirror image. Nothing kinematic lies below the ankle
    # roll, so the offset maps the foot frame's zero onto its image: exactly 0, never the
    # 0.03 rad that would fit the CoM; the foot is named instead.
    g = _group(tmp_path, "ankles", factory.biped_with_ankles(right_foot_com_error=0.001))
    s = g.element("s_xz")
    assert s.status == "approximate"
    names = g.robot.joint_names
    for joint in ("left_ankle_roll", "right_ankle_roll"):
        assert s.action.offset[names.index(joint)] == 0.0
    assert any("right_foot" in (d.source_link, d.image_link) and d.quantity == "CoM"
               for d in s.verification.discrepancies)
    exact = _group(tmp_path, "ankles_exact", factory.biped_with_ankles()).element("s_xz")
    assert exact.status == "exact" and np.array_equal(exact.action.offset, s.action.offset)


def test_image_frames_are_the_mirrored_frames(tmp_path):
    # Oracle for the free offsets: at g.q0 every image joint frame (pinocchio FK) is R times the
    # source joint frame with some frame axes flipped.
    path = factory.write(tmp_path, "ankles", factory.biped_with_ankles(right_foot_com_error=0.001))
    g = identify(path, samples=32)
    s = g.element("s_xz")
    robot = g.pinocchio_robot
    model, data = robot.model, robot.model.createData()
    pin.forwardKinematics(model, data, robot.neutral())
    src = [data.oMi[j.pin_id].rotation.copy() for j in robot.joints]
    pin.forwardKinematics(model, data, act_q(robot, s.R, s.action, robot.neutral()))
    for i, joint in enumerate(robot.joints):
        flips = np.diag(np.sign(np.diag(src[s.action.perm[i]].T @ s.R.T @ data.oMi[joint.pin_id].rotation)))
        assert np.allclose(s.R @ src[s.action.perm[i]] @ flips, data.oMi[joint.pin_id].rotation, atol=1e-9)


@pytest.mark.slow
@pytest.mark.parametrize("text, label, order, point_group", [
    (factory.multirotor(4), "D4", 8, "C4v"),
    (factory.multirotor(6), "D6", 12, "C6v"),
    (factory.star_with_feet(3), "D3", 6, "C3v"),
], ids=["quadrotor", "hexarotor", "tripod_with_feet"])
def test_exact_elements_with_free_rotors_close(tmp_path, text, label, order, point_group):
    # Every rotor (foot) is symmetric under a half turn about its axis, so each element's rotor
    # offsets are fixed only up to pi; chosen element by element, r90_z gives pi/2 and r180_z 0
    # instead of pi, and closure rejected exact elements (C2v instead of C4v).
    g = _group(tmp_path, label, text)
    assert (g.label, g.order, g.point_group) == (label, order, point_group)
    assert all(e.status == "exact" for e in g.elements)
    assert not [r for r in g.rejected if r.stage == "closure"]


def test_composed_quadrotor_actions_are_the_composed_element(tmp_path):
    # rho(g) rho(h) = rho(gh) for the joint actions, and the composed action is a symmetry of
    # the dynamics: M(gh.q) = rho(gh) M(q) rho(gh)^T at fresh configurations (pinocchio CRBA).
    g = _group(tmp_path, "quad", factory.multirotor(4))
    robot = g.pinocchio_robot
    model, data = robot.model, robot.model.createData()
    qs = random_configurations(robot, 12, np.random.default_rng(2024))
    elements = list(g.elements)
    for a in elements:
        for b in elements:
            R, action = compose(robot, a.as_pair, b.as_pair)
            c = g.elements[g.cayley[elements.index(a), elements.index(b)]]
            assert same_element((R, action), c.as_pair)
            rho = velocity_rep(robot, R, action)
            assert np.allclose(rho, velocity_rep(robot, a.R, a.action) @ velocity_rep(robot, b.R, b.action))
            for q in qs[:3]:
                M = pin.crba(model, data, q)
                M = np.triu(M) + np.triu(M, 1).T
                Mg = pin.crba(model, data, act_q(robot, R, action, q))
                Mg = np.triu(Mg) + np.triu(Mg, 1).T
                assert np.abs(Mg - rho @ M @ rho.T).max() < 1e-10 * np.abs(M).max()
