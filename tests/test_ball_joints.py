"""Ball (spherical) joints from MJCF: their action, checked against pinocchio, and their spec.

The oracles are pinocchio's forward kinematics, mass matrix and Lie-group difference at random
configurations (random unit quaternions for the base and every ball joint), never morphoid's own
verification: a body frame of g.q is R applied to the mapped body frame of q (up to a constant
frame change), M(g.q) = rho M(q) rho^T, and rho maps velocities as g maps configurations.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
import yaml
from mjcf_factory import ball_legged

from morphoid.cli.app import app
from morphoid.errors import SpecError
from morphoid.io.morphosymm import ExportError, plan_export
from morphoid.io.spec import from_document, load_spec, to_document
from morphoid.robot.load import load_robot
from morphoid.symmetry.action import act_q, velocity_rep
from morphoid.symmetry.identify import identify

FK_TOL = 1e-9  # [m] and [-] positions and rotation entries of pinocchio's forward kinematics
DYN_TOL = 1e-9  # relative, mass matrices
FD_STEP, FD_TOL = 1e-6, 1e-5  # finite differences of the configuration action
N_SAMPLES = 8

ROBOTS = {"biped": (2, True, "C2"), "biped_aligned": (2, False, "C2"),
          "quadruped": (4, True, "C2xC2"), "quadruped_aligned": (4, False, "C2xC2")}


@pytest.fixture(scope="module", params=sorted(ROBOTS))
def ball_robot(request, tmp_path_factory):
    legs, tilted, label = ROBOTS[request.param]
    path = tmp_path_factory.mktemp("ball") / f"{request.param}.xml"
    path.write_text(ball_legged(legs, tilted=tilted))
    robot = load_robot(path)
    return robot, identify(robot), label, path


def _random_q(robot, rng):
    """A configuration from pinocchio's own sampler (knees within limits, unit quaternions)."""
    model = robot.model
    q = pin.randomConfiguration(model, np.clip(model.lowerPositionLimit, -2, 2),
                                np.clip(model.upperPositionLimit, -2, 2))
    q[:3] = rng.normal(size=3)
    for joint in (j for j in robot.joints if j.type == "ball"):
        quat = rng.normal(size=4)
        q[joint.idx_q:joint.idx_q + 4] = quat / np.linalg.norm(quat)
    quat = rng.normal(size=4)
    q[3:7] = quat / np.linalg.norm(quat)
    return q


def test_ball_robots_are_identified_with_their_group(ball_robot):
    robot, group, label, _ = ball_robot
    assert [j.type for j in robot.joints].count("ball") in (2, 4)
    assert group.label == label
    assert all(e.status == "exact" for e in group.elements)
    mirror = group.element("s_xz")
    names = [j.name for j in robot.joints]
    hips = {names[p]: names[i] for i, p in enumerate(mirror.action.perm) if names[i].endswith("hip")}
    swap = {"l": "r", "r": "l"}
    assert hips == {n: n[:-5] + swap[n[-5]] + "_hip" for n in hips}  # fl_hip <-> fr_hip, l_hip <-> r_hip
    assert sorted(mirror.action.balls) == [i for i, j in enumerate(robot.joints) if j.type == "ball"]
    for B in mirror.action.balls.values():
        assert np.allclose(B @ B.T, np.eye(3)) and np.isclose(np.linalg.det(B), 1.0)


def test_forward_kinematics_of_g_q_is_R_applied_to_q(ball_robot):
    robot, group, _, _ = ball_robot
    model = robot.model
    data, image = model.createData(), model.createData()
    rng = np.random.default_rng(1)
    ids = [1] + [j.pin_id for j in robot.joints]
    for e in group.elements:
        phi = [0] + [int(i) + 1 for i in e.action.joint_map]
        frame_change = None
        for _ in range(N_SAMPLES):
            q = _random_q(robot, rng)
            pin.forwardKinematics(model, data, q)
            pin.forwardKinematics(model, image, act_q(robot, e.R, e.action, q))
            change = []
            for k, m in enumerate(phi):
                src, img = data.oMi[ids[k]], image.oMi[ids[m]]
                assert np.allclose(img.translation, e.R @ src.translation, atol=FK_TOL)
                change.append(img.rotation.T @ e.R @ src.rotation)
            if frame_change is None:
                frame_change = change
            assert np.allclose(change, frame_change, atol=FK_TOL), e.name  # constant: rigid


def test_mass_matrix_is_equivariant(ball_robot):
    robot, group, _, _ = ball_robot
    model = robot.model
    data = model.createData()
    rng = np.random.default_rng(2)
    for e in group.elements:
        rho = velocity_rep(robot, e.R, e.action)
        assert rho.shape == (model.nv, model.nv)
        for _ in range(N_SAMPLES):
            q = _random_q(robot, rng)
            M = pin.crba(model, data, q).copy()
            M = np.triu(M) + np.triu(M, 1).T
            Mg = pin.crba(model, data, act_q(robot, e.R, e.action, q)).copy()
            Mg = np.triu(Mg) + np.triu(Mg, 1).T
            assert np.linalg.norm(Mg - rho @ M @ rho.T) <= DYN_TOL * np.linalg.norm(M)


def test_velocity_action_is_the_derivative_of_the_configuration_action(ball_robot):
    robot, group, _, _ = ball_robot
    model = robot.model
    rng = np.random.default_rng(3)
    for e in group.elements:
        rho = velocity_rep(robot, e.R, e.action)
        q, v = _random_q(robot, rng), rng.normal(size=model.nv)
        moved = pin.integrate(model, q, FD_STEP * v)
        gq, gmoved = act_q(robot, e.R, e.action, q), act_q(robot, e.R, e.action, moved)
        derivative = pin.difference(model, gq, gmoved) / FD_STEP
        assert np.allclose(derivative, rho @ v, atol=FD_TOL), e.name


@pytest.mark.parametrize("name", ["Q_js", "TqQ_js"])
def test_representations_are_homomorphisms(ball_robot, name):
    _, group, _, _ = ball_robot
    rep = group.rep(name)
    n_balls = sum(kind == "ball" for _, kind, _, _ in group.robot.joints)
    per_ball = 4 if name == "Q_js" else 3
    assert rep.dim == sum(int(j[2] if name == "Q_js" else j[3]) for j in group.robot.joints)
    assert sum(c.endswith((".qw", ".wz")) for c in rep.coordinates) == n_balls
    assert per_ball * n_balls <= rep.dim
    for a in range(group.order):
        assert np.allclose(rep.matrices[a] @ rep.matrices[a].T, np.eye(rep.dim))
        for b in range(group.order):
            c = int(group.cayley[a][b])
            assert np.allclose(rep.matrices[a] @ rep.matrices[b], rep.matrices[c])


def test_spec_round_trip_keeps_the_ball_rotations(ball_robot, tmp_path):
    _, group, _, path = ball_robot
    out = tmp_path / "ball.symmetry.yaml"
    from morphoid.io.spec import save_spec

    save_spec(group, out)
    loaded = load_spec(out)
    for a, b in zip(group.elements, loaded.elements):
        assert a.action.balls.keys() == b.action.balls.keys()
        assert all(np.allclose(a.action.balls[i], b.action.balls[i]) for i in a.action.balls)
    assert [j for j in loaded.robot.joints if j[1] == "ball"] == [
        j for j in group.robot.joints if j[1] == "ball"]
    assert np.allclose(loaded.rep("TqQ_js").matrices, group.rep("TqQ_js").matrices)


def test_spec_with_a_reflected_ball_block_is_refused(ball_robot):
    _, group, _, _ = ball_robot
    doc = to_document(group)
    record = doc["group"]["elements"][1]["joint_space"]["ball"]
    joint = sorted(record)[0]
    record[joint] = (-np.array(record[joint])).tolist()
    with pytest.raises(SpecError, match=f"ball/{joint} is a reflection") as raised:
        from_document(yaml.safe_load(yaml.safe_dump(doc)), "x.yaml")
    assert "\n" not in str(raised.value)


def test_spec_without_the_ball_record_is_refused(ball_robot):
    _, group, _, _ = ball_robot
    doc = to_document(group)
    del doc["group"]["elements"][0]["joint_space"]["ball"]
    with pytest.raises(SpecError, match="ball joint onto a ball joint"):
        from_document(doc, "x.yaml")


def test_morphosymm_export_refuses_ball_joints(ball_robot):
    _, group, _, _ = ball_robot
    with pytest.raises(ExportError, match="has ball joints") as raised:
        plan_export(group)
    assert "\n" not in str(raised.value)


def test_cli_identify_then_check_holds(ball_robot, tmp_path):
    from typer.testing import CliRunner

    _, _, label, path = ball_robot
    runner = CliRunner()
    spec = tmp_path / "spec.yaml"
    result = runner.invoke(app, ["identify", str(path), "-o", str(spec)])
    assert result.exit_code == 0, result.output
    assert label in result.output
    result = runner.invoke(app, ["check", str(path), "--spec", str(spec)])
    assert result.exit_code == 0, result.output
    result = runner.invoke(app, ["export", str(spec), "--to", "morphosymm", "-o", str(tmp_path / "m.yaml")])
    # the library error (ExportError), one line with exit code 2 in-process as from the console script
    assert result.exit_code == 2 and "has ball joints" in result.stderr


def test_mujoco_ball_quaternions_are_reordered(tmp_path):
    from morphoid.io.mujoco_state import from_mujoco, to_mujoco

    path = tmp_path / "biped.xml"
    path.write_text(ball_legged(2, tilted=False))
    robot = load_robot(path)
    hip = robot.joints[0]
    assert hip.type == "ball"
    qpos = np.zeros(robot.model.nq)
    qpos[3] = 1.0  # base quaternion w x y z: identity
    half = np.pi / 4  # MuJoCo's quaternion of a quarter turn about z: (cos 45, 0, 0, sin 45)
    qpos[hip.idx_q:hip.idx_q + 4] = (np.cos(half), 0.0, 0.0, np.sin(half))
    qpos[robot.joints[2].idx_q:robot.joints[2].idx_q + 4] = (1.0, 0.0, 0.0, 0.0)
    (q,), _, _ = from_mujoco(robot, qpos[None].copy())
    data = robot.model.createData()
    pin.forwardKinematics(robot.model, data, q)
    turn = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]])
    assert np.allclose(data.liMi[hip.pin_id].rotation, turn, atol=1e-12)
    (joint_space,), _, _ = from_mujoco(robot, qpos[None, 7:].copy())
    assert np.allclose(joint_space, q[7:])
    assert np.allclose(to_mujoco(robot, q[None].copy())[0][0], qpos)


def test_harmonic_analysis_refuses_ball_joints_in_one_line(ball_robot):
    from morphoid.errors import UnsupportedDescription
    from morphoid.harmonic.decompose import decompose_trajectory

    robot, group, _, _ = ball_robot
    with pytest.raises(UnsupportedDescription, match="is a ball joint; the harmonic analysis") as raised:
        decompose_trajectory(group, robot, q=np.tile(robot.neutral(), (4, 1)))
    assert "\n" not in str(raised.value)


def test_rl_export_refuses_ball_joints_in_one_line(ball_robot):
    from morphoid.rl.export import ExportError as RLExportError
    from morphoid.rl.export import build_maps

    _, group, _, _ = ball_robot
    with pytest.raises(RLExportError, match="has ball joints") as raised:
        build_maps(group, layout=None)
    assert "\n" not in str(raised.value)


def _w_first(q: np.ndarray, robot) -> np.ndarray:
    """MuJoCo's qpos of pinocchio's q, written out: every quaternion x y z w -> w x y z."""
    out = q.copy()
    starts = [3] + [j.idx_q for j in robot.joints if j.type == "ball"]
    for k in starts:
        out[..., k:k + 4] = q[..., [k + 3, k, k + 1, k + 2]]
    return out


def test_augment_mujoco_qpos_of_a_ball_robot(ball_robot, tmp_path):
    from typer.testing import CliRunner

    from morphoid.augmentation import augment

    robot, group, _, path = ball_robot
    rng = np.random.default_rng(4)
    qs = np.array([_random_q(robot, rng) for _ in range(5)])
    vs = rng.normal(size=(5, robot.model.nv))
    fields = {"qpos": "R3+quat+Q_js", "qvel": "R3+R3_pseudo+TqQ_js"}
    out = augment({"qpos": _w_first(qs, robot), "qvel": vs}, group, fields, "all", qpos_order="mujoco")
    pinocchio_order = augment({"qpos": qs, "qvel": vs}, group, fields, "all")
    for k, e in enumerate(group.elements):
        rows = slice(5 * k, 5 * k + 5)
        expected = act_q(robot, e.R, e.action, qs)
        # act_q rebuilds the base quaternion from its matrix: equal up to the quaternion's sign
        expected[:, 3:7] *= np.sign(np.sum(expected[:, 3:7] * pinocchio_order["qpos"][rows, 3:7], axis=1))[:, None]
        assert np.allclose(out["qpos"][rows], _w_first(expected, robot), atol=1e-12)
        assert np.allclose(pinocchio_order["qpos"][rows], expected, atol=1e-12)
        assert np.allclose(out["qvel"][rows], vs @ velocity_rep(robot, e.R, e.action).T, atol=1e-12)
    data = tmp_path / "mj.npz"
    np.savez(data, qpos=_w_first(qs, robot))
    spec = tmp_path / "spec.yaml"
    from morphoid.io.spec import save_spec

    save_spec(group, spec)
    runner = CliRunner()
    result = runner.invoke(app, ["augment", str(data), "-s", str(spec), "--field", "qpos=R3+quat+Q_js",
                                 "--qpos-order", "mujoco", "-e", "all", "-o", str(tmp_path / "out.npz")])
    assert result.exit_code == 0, result.output
    with np.load(tmp_path / "out.npz", allow_pickle=False) as written:
        assert np.allclose(written["qpos"], out["qpos"])
    result = runner.invoke(app, ["augment", str(data), "-s", str(spec), "--qpos-order", "mjc"])
    assert result.exit_code == 2
    assert "--qpos-order mjc: expected one of pinocchio, mujoco" in result.stderr


def test_show_draws_the_modes_of_a_ball_robot(ball_robot):
    from morphoid.show.scene import mode_picture

    robot, group, _, _ = ball_robot
    picture = mode_picture(group, robot)
    assert len(picture.panels) == len(group.rep("TqQ_js").isotypic_decomposition().subspaces)
    for panel in picture.panels:  # each mode moves the robot away from q0, with unit quaternions
        q = panel.q
        assert not np.allclose(q, robot.neutral())
        for joint in (j for j in robot.joints if j.type == "ball"):
            assert np.isclose(np.linalg.norm(q[joint.idx_q:joint.idx_q + 4]), 1.0)


def _cassie():
    from test_mjcf import shared_mjcf_dir

    folder = shared_mjcf_dir()
    path = folder / "agility_cassie" / "cassie.xml" if folder is not None else None
    if path is None or not path.is_file():
        pytest.skip("../shared/robots/mjcf/agility_cassie is absent")
    return path


CASSIE_FK_TOL = 1e-4  # [m] the file's mirrored numbers agree to its 5 written digits


def test_cassie_mirror_maps_its_ball_joints_and_frames():
    robot = load_robot(_cassie())
    group = identify(robot)
    mirror = group.element("s_xz")
    names = [j.name for j in robot.joints]
    balls = {names[mirror.action.perm[i]]: names[i] for i in mirror.action.balls}
    assert balls == {"left-achilles-rod": "right-achilles-rod", "right-achilles-rod": "left-achilles-rod"}
    model = robot.model
    data, image = model.createData(), model.createData()
    rng = np.random.default_rng(5)
    phi = [0] + [int(i) + 1 for i in mirror.action.joint_map]
    ids = [1] + [j.pin_id for j in robot.joints]
    for _ in range(N_SAMPLES):
        q = _random_q(robot, rng)
        pin.forwardKinematics(model, data, q)
        pin.forwardKinematics(model, image, act_q(robot, mirror.R, mirror.action, q))
        for k, m in enumerate(phi):
            assert np.allclose(image.oMi[ids[m]].translation, mirror.R @ data.oMi[ids[k]].translation,
                               atol=CASSIE_FK_TOL), names[k - 1] if k else "base"
