"""MuJoCo qpos/qvel/qfrc conventions against pinocchio's kinematics (independent oracles)."""

import json

import mjcf_factory
import numpy as np
import pinocchio as pin
import pytest
import urdf_factory
from typer.testing import CliRunner

from morphoid.cli.app import app
from morphoid.errors import UsageError
from morphoid.io.mujoco_state import from_mujoco, to_mujoco
from morphoid.robot.load import load_robot

runner = CliRunner()


@pytest.fixture
def robot(tmp_path):
    path = tmp_path / "biped.xml"
    path.write_text(mjcf_factory.urdf_to_mjcf(urdf_factory.biped()))
    return load_robot(path)


def pinocchio_states(robot, n, seed=3):
    model = robot.model
    rng = np.random.default_rng(seed)
    qs = np.array([pin.randomConfiguration(model, -np.ones(model.nq), np.ones(model.nq))
                   for _ in range(n)])
    qs[:, :3] = rng.normal(size=(n, 3))
    return qs, rng.normal(size=(n, model.nv)), rng.normal(size=(n, model.nv))


def mujoco_velocity(robot, q, v):
    """MuJoCo's free-joint qvel from pinocchio's frame velocities of the base body."""
    model, data = robot.model, robot.model.createData()
    pin.forwardKinematics(model, data, q, v)
    pin.updateFramePlacements(model, data)
    base = model.getFrameId(robot.base_links[0], pin.FrameType.BODY)
    world = pin.getFrameVelocity(model, data, base, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED)
    local = pin.getFrameVelocity(model, data, base, pin.ReferenceFrame.LOCAL)
    return np.concatenate([world.linear, local.angular, v[6:]])


def test_from_mujoco_inverts_mujocos_conventions(robot):
    qs, vs, taus = pinocchio_states(robot, 6)
    qpos = qs.copy()
    qpos[:, 3:7] = qs[:, [6, 3, 4, 5]]  # w x y z
    qvel = np.array([mujoco_velocity(robot, q, v) for q, v in zip(qs, vs)])
    # qfrc: the force whose power on qvel equals tau's on v (dual of the velocity map)
    rot = np.array([pin.Quaternion(q[6], *q[3:6]).matrix() for q in qs])
    qfrc = taus.copy()
    qfrc[:, :3] = np.einsum("nij,nj->ni", rot, taus[:, :3])
    q, v, tau = from_mujoco(robot, qpos, qvel, qfrc)
    assert np.allclose(q, qs, atol=1e-12) and np.allclose(v, vs, atol=1e-12)
    assert np.allclose(tau, taus, atol=1e-12)
    assert np.allclose(np.sum(tau * v, axis=1), np.sum(qfrc * qvel, axis=1), atol=1e-12)
    back = to_mujoco(robot, q, v, tau)
    for got, want in zip(back, (qpos, qvel, qfrc)):
        assert np.allclose(got, want, atol=1e-12)


def test_world_linear_velocity_is_the_derivative_of_qpos(robot):
    """qvel[0:3] = d qpos[0:3] / dt (MuJoCo's convention), checked by integrating pinocchio."""
    qs, vs, _ = pinocchio_states(robot, 1)
    dt = 1e-7
    q_next = pin.integrate(robot.model, qs[0], vs[0] * dt)
    qpos = np.concatenate([qs[0][:3], qs[0][[6, 3, 4, 5]], qs[0][7:]])
    qvel = to_mujoco(robot, qs, vs)[1][0]
    assert np.allclose((q_next[:3] - qs[0][:3]) / dt, qvel[:3], atol=1e-6)
    assert np.allclose(from_mujoco(robot, qpos[None], qvel[None])[1][0], vs[0], atol=1e-12)


def test_joint_space_velocity_needs_no_quaternion(robot):
    qs, vs, _ = pinocchio_states(robot, 2)
    q, v, _ = from_mujoco(robot, qs[:, 7:], vs[:, 6:])
    assert np.array_equal(q, qs[:, 7:]) and np.array_equal(v, vs[:, 6:])
    with pytest.raises(UsageError, match="full qpos"):
        from_mujoco(robot, qs[:, 7:], vs)


def test_urdf_robot_is_refused(tmp_path):
    path = urdf_factory.write(tmp_path, "biped", urdf_factory.biped())
    with pytest.raises(UsageError, match="needs the robot's MJCF file"):
        from_mujoco(load_robot(path), np.zeros((1, 13)))


def test_decompose_qpos_order_mujoco_gives_the_pinocchio_energies(robot, tmp_path):
    qs, vs, taus = pinocchio_states(robot, 40)
    qpos, qvel, qfrc = to_mujoco(robot, qs, vs, taus)
    np.savez(tmp_path / "pin.npz", q=qs, v=vs, tau=taus, dt=0.01)
    np.savez(tmp_path / "mj.npz", q=qpos, v=qvel, tau=qfrc, dt=0.01)
    source = robot.source
    runs = [runner.invoke(app, ["decompose", str(tmp_path / name), "--robot", source, "--format", "json",
                                *extra])
            for name, extra in (("pin.npz", []), ("mj.npz", ["--qpos-order", "mujoco"]))]
    assert all(r.exit_code == 0 for r in runs), [r.output for r in runs]
    a, b = (json.loads(r.stdout) for r in runs)
    assert b["total_kinetic_energy"] == pytest.approx(a["total_kinetic_energy"], rel=1e-10)
    for sa, sb in zip(a["subspaces"], b["subspaces"]):
        assert sb["kinetic_energy"] == pytest.approx(sa["kinetic_energy"], rel=1e-9, abs=1e-12)
        assert sb["power"] == pytest.approx(sa["power"], rel=1e-9, abs=1e-12)
    wrong = runner.invoke(app, ["decompose", str(tmp_path / "mj.npz"), "--robot", source,
                                "--qpos-order", "mujocoo"])
    assert wrong.exit_code == 2 and "--qpos-order mujocoo" in wrong.output


def test_augment_mujoco_states_with_quat_wxyz(robot):
    """MuJoCo qpos and qvel augment as R3+quat_wxyz+Q_js and R3+R3_pseudo+TqQ_js.

    The world-frame linear velocity turns by R like the base-frame one does (the base pose is
    conjugated), so qvel needs no other map; checked against the pinocchio-order action and the
    kinetic energy of each image (an exact symmetry keeps it).
    """
    from morphoid import identify
    from morphoid.augmentation import augment
    from morphoid.symmetry.action import act_q, velocity_rep

    group = identify(robot)
    qs, vs, _ = pinocchio_states(robot, 8)
    qpos, qvel, _ = to_mujoco(robot, qs, vs)
    out = augment({"qpos": qpos, "qvel": qvel}, group,
                  {"qpos": "R3+quat_wxyz+Q_js", "qvel": "R3+R3_pseudo+TqQ_js"})
    model, data = robot.model, robot.model.createData()
    for k, element in enumerate(group.elements):
        rows = out["element"] == k
        q, v, _ = from_mujoco(robot, out["qpos"][rows], out["qvel"][rows])
        expected = act_q(robot, element.R, element.action, qs)
        flip = np.sign(np.sum(q[:, 3:7] * expected[:, 3:7], axis=1))  # q and -q: one rotation
        expected[:, 3:7] *= flip[:, None]
        assert np.allclose(q, expected, atol=1e-12)
        assert np.allclose(v, vs @ velocity_rep(robot, element.R, element.action).T, atol=1e-12)
        for n in range(len(qs)):
            energy = 0.5 * v[n] @ pin.crba(model, data, q[n]) @ v[n]
            M = pin.crba(model, data, qs[n])
            assert energy == pytest.approx(0.5 * vs[n] @ np.triu(M) @ vs[n]
                                           + 0.5 * vs[n] @ np.triu(M, 1).T @ vs[n], rel=1e-9)
