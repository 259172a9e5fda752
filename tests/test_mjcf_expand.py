"""MJCF as MuJoCo compiles it: several joints per body, unnamed bodies, frames, includes, replicate.

Oracles: each file against its hand-expanded twin through pinocchio (forward kinematics and the
CRBA mass matrix at fresh random configurations), and against MuJoCo itself where it is installed
(the test extra ``mujoco``): body poses and the joint-space block of the mass matrix.
"""

from __future__ import annotations

import os
from pathlib import Path

import mjcf_shapes
import numpy as np
import pinocchio as pin
import pytest
from typer.testing import CliRunner

from morphoid import identify
from morphoid.cli.app import app
from morphoid.errors import DescriptionError
from morphoid.robot import mjcf_expand
from morphoid.robot.load import load_robot

runner = CliRunner()
FK_ATOL = 1e-12  # [m], [-]: both sides compose the same rotations in double precision
M_ATOL = 1e-12  # [kg m^2]
MUJOCO_ATOL = 1e-9  # [m], [kg m^2]: MuJoCo normalises quaternions and axes its own way
N_CONFIGURATIONS = 5


def random_q(model: pin.Model, rng) -> dict[str, np.ndarray]:
    """A random configuration by joint name (a unit quaternion for the free joint)."""
    out = {}
    for jid in range(1, model.njoints):
        joint = model.joints[jid]
        if joint.nq == 7:
            quat = rng.normal(size=4)
            out[model.names[jid]] = np.concatenate([rng.normal(size=3), quat / np.linalg.norm(quat)])
        else:
            out[model.names[jid]] = rng.uniform(-1.2, 1.2, size=joint.nq)
    return out


def to_q(model: pin.Model, named: dict[str, np.ndarray]) -> np.ndarray:
    q = pin.neutral(model)
    for jid in range(1, model.njoints):
        joint = model.joints[jid]
        q[joint.idx_q:joint.idx_q + joint.nq] = named.get(model.names[jid], q[joint.idx_q:joint.idx_q + joint.nq])
    return q


def body_poses(model: pin.Model, q: np.ndarray) -> dict[str, pin.SE3]:
    data = model.createData()
    pin.framesForwardKinematics(model, data, q)
    return {f.name: data.oMf[i] for i, f in enumerate(model.frames) if f.type == pin.FrameType.BODY}


def assert_same_robot(a: pin.Model, b: pin.Model, rng) -> None:
    """Same joints, same limits, same body poses and mass matrix at random configurations."""
    names_a = [a.names[i] for i in range(1, a.njoints)]
    assert names_a == [b.names[i] for i in range(1, b.njoints)]
    np.testing.assert_allclose(a.lowerPositionLimit, b.lowerPositionLimit, atol=FK_ATOL)
    np.testing.assert_allclose(a.upperPositionLimit, b.upperPositionLimit, atol=FK_ATOL)
    for _ in range(N_CONFIGURATIONS):
        named = random_q(a, rng)
        qa, qb = to_q(a, named), to_q(b, named)
        poses_a, poses_b = body_poses(a, qa), body_poses(b, qb)
        for name in poses_a.keys() & poses_b.keys():
            np.testing.assert_allclose(poses_a[name].homogeneous, poses_b[name].homogeneous,
                                       atol=FK_ATOL, err_msg=name)
        np.testing.assert_allclose(pin.crba(a, a.createData(), qa), pin.crba(b, b.createData(), qb),
                                   atol=M_ATOL)


def assert_mujoco_agrees(path: Path, model: pin.Model, rng) -> None:
    """MuJoCo's body poses and joint-space mass matrix equal pinocchio's on the read model."""
    mujoco = pytest.importorskip("mujoco")
    m = mujoco.MjModel.from_xml_path(str(path))
    d = mujoco.MjData(m)
    mj_joints = [m.joint(i).name for i in range(m.njnt)]
    ours = [model.names[i] for i in range(1, model.njoints)]
    assert [a for a, b in zip(mj_joints, ours) if a] == [b for a, b in zip(mj_joints, ours) if a]
    assert len(mj_joints) == len(ours)
    for _ in range(N_CONFIGURATIONS):
        named = random_q(model, rng)
        q = to_q(model, named)
        qpos = q.copy()
        if model.joints[1].nq == 7:  # pinocchio x y z w, MuJoCo w x y z
            qpos[3:7] = [q[6], q[3], q[4], q[5]]
        d.qpos[:] = qpos
        mujoco.mj_forward(m, d)
        poses = body_poses(model, q)
        for i in range(1, m.nbody):
            pose = poses[m.body(i).name]
            np.testing.assert_allclose(d.xpos[i], pose.translation, atol=MUJOCO_ATOL)
            np.testing.assert_allclose(d.xmat[i].reshape(3, 3), pose.rotation, atol=MUJOCO_ATOL)
        full = np.zeros((m.nv, m.nv))
        if hasattr(d, "qM"):  # MuJoCo 3
            mujoco.mj_fullM(m, full, d.qM)
        else:  # MuJoCo 4
            mujoco.mj_fullM(m, d, full)
        crba = pin.crba(model, model.createData(), q)
        crba = np.triu(crba) + np.triu(crba, 1).T
        base = 6 if model.joints[1].nq == 7 else 0  # the free joint's velocity conventions differ
        np.testing.assert_allclose(full[base:, base:], crba[base:, base:], atol=MUJOCO_ATOL)


@pytest.fixture(scope="module")
def humanoid_files(tmp_path_factory):
    folder = tmp_path_factory.mktemp("humanoid")
    (folder / "humanoid.xml").write_text(mjcf_shapes.humanoid())
    (folder / "humanoid_split.xml").write_text(mjcf_shapes.humanoid(split=True))
    return folder / "humanoid.xml", folder / "humanoid_split.xml"


def test_several_joints_in_one_body_read_as_the_split_chain(humanoid_files):
    multi, split = humanoid_files
    robot, twin = load_robot(multi), load_robot(split)
    assert robot.n_js == 21
    assert_same_robot(robot.model, pin.buildModelFromMJCF(str(split)), np.random.default_rng(1))
    assert_same_robot(robot.model, twin.model, np.random.default_rng(2))
    # the names and lines of the file stay: each joint at its own line, the body at its own
    lines = multi.read_text().splitlines()
    for (kind, name), line in robot.source_lines.items():
        tags = ("body",) if kind == "link" else ("joint", "freejoint")
        if "__" in name:  # a body of the chain: at the line of its joint
            assert f'<joint name="{name.split("__")[1]}"' in lines[line - 1]
        else:
            assert any(f'<{tag} name="{name}"' in lines[line - 1] for tag in tags)
    assert len(robot.source_lines) == 13 + 9 + 22  # bodies, chain bodies, joints with root


def test_several_joints_in_one_body_agree_with_mujoco(humanoid_files):
    multi, _ = humanoid_files
    assert_mujoco_agrees(multi, load_robot(multi).model, np.random.default_rng(3))


@pytest.mark.slow
def test_multi_hinge_humanoid_has_its_sagittal_mirror(humanoid_files):
    group = identify(humanoid_files[0])
    assert group.label == "C2" and {e.name for e in group.elements} == {"e", "s_xz"}


def test_unnamed_bodies_are_named_from_parent_and_place_with_one_warning(tmp_path):
    legs = "".join(f'<body name="leg{k}" pos="{x} {y} 0"><joint name="hip{k}" axis="0 0 1"/>'
                   '<inertial pos="0 0 0" mass="0.5" diaginertia="0.01 0.01 0.01"/>'
                   f'<body pos="0.2 0 0"><joint name="ankle{k}" axis="0 1 0"/>'
                   '<geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.05"/></body></body>'
                   for k, (x, y) in enumerate([(0.2, 0.2), (-0.2, 0.2), (-0.2, -0.2), (0.2, -0.2)]))
    path = tmp_path / "ant.xml"
    path.write_text('<mujoco model="ant"><worldbody><body name="torso"><freejoint/>'
                    f'<geom size="0.25"/>{legs}<body pos="0 0 0.3"><geom size="0.01"/></body>'
                    "</body></worldbody></mujoco>")
    robot = load_robot(path)
    bodies = {f.name for f in robot.model.frames if f.type == pin.FrameType.BODY}
    assert {"leg0_body1", "leg3_body1", "torso_body5"} <= bodies
    (warning,) = [w for w in robot.warnings if "without a name" in w]
    assert warning.startswith("worldbody: 5 bodies without a name") and "line 1" in warning
    assert load_robot(path).model.names.tolist() == robot.model.names.tolist()


# --- frames, replicate, include ---------------------------------------------------------------


def test_frames_compose_into_their_children(tmp_path):
    path, flat = tmp_path / "star.xml", tmp_path / "flat.xml"
    path.write_text(mjcf_shapes.star(frames=True))
    flat.write_text(mjcf_shapes.star_flat_frames())
    robot = load_robot(path)
    assert_same_robot(robot.model, pin.buildModelFromMJCF(str(flat)), np.random.default_rng(4))
    assert_mujoco_agrees(path, robot.model, np.random.default_rng(5))


def test_frame_childclass_and_geoms_give_the_inertia(tmp_path):
    """A frame's childclass reaches its geoms; geom poses compose (pinocchio's geom inertia)."""
    head = ('<mujoco><compiler angle="radian"/><default><default class="heavy">'
            '<geom density="3000"/></default></default><worldbody><body name="b"><freejoint/>'
            '<geom size="0.1"/><body name="arm" pos="0.3 0 0"><joint name="j" axis="0 0 1"/>')
    framed = (head + '<frame pos="0.1 0.2 0" euler="0 0.7 0" childclass="heavy">'
              '<geom type="box" size="0.1 0.05 0.02" pos="0.05 0 0"/>'
              '<geom type="capsule" fromto="0 0 0 0 0 0.2" size="0.02"/></frame>'
              "</body></body></worldbody></mujoco>")
    rot = pin.utils.rpyToMatrix(0, 0.7, 0)
    box = pin.SE3(rot, np.array([0.1, 0.2, 0])) * pin.SE3(np.eye(3), np.array([0.05, 0, 0]))
    q = pin.Quaternion(box.rotation)
    text = lambda v: " ".join(repr(float(x)) for x in v)  # noqa: E731
    top = pin.SE3(rot, np.array([0.1, 0.2, 0])).act(np.array([0, 0, 0.2]))
    flat = (head + f'<geom class="heavy" type="box" size="0.1 0.05 0.02" '
            f'pos="{text(box.translation)}" quat="{text([q.w, q.x, q.y, q.z])}"/>'
            f'<geom class="heavy" type="capsule" fromto="0.1 0.2 0 {text(top)}" '
            'size="0.02"/></body></body></worldbody></mujoco>')
    (tmp_path / "framed.xml").write_text(framed)
    (tmp_path / "flat.xml").write_text(flat)
    robot = load_robot(tmp_path / "framed.xml")
    twin = pin.buildModelFromMJCF(str(tmp_path / "flat.xml"))
    assert_same_robot(robot.model, twin, np.random.default_rng(6))
    assert robot.model.inertias[2].mass == pytest.approx(3000 * (0.2 * 0.1 * 0.04 + np.pi * 0.02**2
                                                                 * (0.2 + 4 / 3 * 0.02)), rel=1e-12)
    assert_mujoco_agrees(tmp_path / "framed.xml", robot.model, np.random.default_rng(7))


@pytest.mark.parametrize("sep", ["_", "-", ""])
def test_replicate_expands_as_mujoco_does(tmp_path, sep):
    path, twin = tmp_path / "star.xml", tmp_path / "twin.xml"
    path.write_text(mjcf_shapes.star(6, sep=sep))
    twin.write_text(mjcf_shapes.star(6, expanded=True, sep=sep))
    robot = load_robot(path)
    assert "leg_knee" + sep + "5" in robot.model.names
    assert_same_robot(robot.model, pin.buildModelFromMJCF(str(twin)), np.random.default_rng(7))
    assert_mujoco_agrees(path, robot.model, np.random.default_rng(8))


def test_replicate_of_ten_pads_suffixes_like_mujoco(tmp_path):
    path = tmp_path / "star10.xml"
    path.write_text(mjcf_shapes.star(10, sep="-"))
    robot = load_robot(path)
    assert "leg_hip-00" in robot.model.names and "leg_hip-09" in robot.model.names
    assert_mujoco_agrees(path, robot.model, np.random.default_rng(9))


def _write_included_star(folder: Path) -> Path:
    """star(frames=True) spread over files: defaults, legs in a subfolder including a sibling."""
    text = mjcf_shapes.star_flat_frames()
    head, rest = text.split("<worldbody>")
    body, tail = rest.split('<body name="leg0"', 1)
    legs = '<body name="leg0"' + tail.rsplit("</body>", 1)[0]
    (folder / "parts" / "more").mkdir(parents=True)
    first, second = legs.split('<body name="leg3"')
    (folder / "parts" / "legs.xml").write_text(f'<mujoco>{first}<include file="more/back.xml"/>'
                                               "</mujoco>")
    (folder / "parts" / "more" / "back.xml").write_text(f'<mujoco><body name="leg3"{second}'
                                                        "</mujoco>")
    (folder / "compiler.xml").write_text('<mujoco><compiler angle="degree"/></mujoco>')
    main = (head.replace('<compiler angle="degree"/>', '<include file="compiler.xml"/>')
            + "<worldbody>" + body + '<include file="parts/legs.xml"/></body>\n  </worldbody>\n'
            "</mujoco>\n")
    (folder / "star.xml").write_text(main)
    (folder / "flat.xml").write_text(text)
    return folder / "star.xml"


def test_include_equals_the_file_written_out(tmp_path):
    path = _write_included_star(tmp_path)
    robot = load_robot(path)
    assert_same_robot(robot.model, pin.buildModelFromMJCF(str(tmp_path / "flat.xml")),
                      np.random.default_rng(10))
    assert_mujoco_agrees(path, robot.model, np.random.default_rng(11))
    # elements of included files are not pointed at in the top file
    assert ("link", "leg3") not in robot.source_lines and ("link", "hub") in robot.source_lines
    before = robot.sha256
    (tmp_path / "parts" / "more" / "back.xml").write_text(
        (tmp_path / "parts" / "more" / "back.xml").read_text().replace('mass="0.4"', 'mass="0.5"'))
    assert load_robot(path).sha256 != before  # an included file is part of the description


def _refused(path: Path, *expected: str) -> str:
    with pytest.raises(DescriptionError) as raised:
        load_robot(path)
    message = str(raised.value)
    assert message.startswith(f"{path}: ") and "\n" not in message
    for text in expected:
        assert text in message
    result = runner.invoke(app, ["identify", str(path), "-o", str(path.parent / "out.yaml")])
    assert result.exit_code == 2 and "Traceback" not in result.output
    assert not (path.parent / "out.yaml").exists()
    return message


def _main(folder: Path, include: str) -> Path:
    path = folder / "robot.xml"
    path.write_text('<mujoco>\n<worldbody><body name="b"><freejoint/><geom size="0.1"/>\n'
                    f'<include file="{include}"/>\n</body></worldbody></mujoco>')
    return path


def test_include_outside_the_folder_is_refused(tmp_path):
    (tmp_path / "secret.xml").write_text("<mujoco/>")
    (tmp_path / "model").mkdir()
    _refused(_main(tmp_path / "model", "../secret.xml"), "<include> (line 3)",
             "leaves the model's folder")


def test_include_through_a_link_outside_is_refused(tmp_path):
    (tmp_path / "secret.xml").write_text("<mujoco/>")
    (tmp_path / "model").mkdir()
    os.symlink(tmp_path / "secret.xml", tmp_path / "model" / "part.xml")
    _refused(_main(tmp_path / "model", "part.xml"), "leaves the model's folder")


def test_absolute_include_is_refused(tmp_path):
    (tmp_path / "part.xml").write_text("<mujoco/>")
    _refused(_main(tmp_path, str(tmp_path / "part.xml")), "is an absolute path")


def test_cyclic_include_is_refused(tmp_path):
    path = _main(tmp_path, "a.xml")
    (tmp_path / "a.xml").write_text('<mujoco><include file="b.xml"/></mujoco>')
    (tmp_path / "b.xml").write_text('<mujoco>\n<include file="a.xml"/></mujoco>')
    _refused(path, "<include> (line 2 of b.xml)", "includes itself (a.xml -> b.xml -> a.xml)")


def test_deep_include_is_refused(tmp_path):
    path = _main(tmp_path, "p0.xml")
    for k in range(mjcf_expand.MAX_INCLUDE_DEPTH + 2):
        (tmp_path / f"p{k}.xml").write_text(f'<mujoco><include file="p{k + 1}.xml"/></mujoco>')
    _refused(path, "nests includes over")


def test_includes_growing_exponentially_are_refused(tmp_path):
    path = _main(tmp_path, "p0.xml")
    for k in range(4):  # 12 + 12^2 + ... includes, each file twelve times
        (tmp_path / f"p{k}.xml").write_text("<mujoco>" + f'<include file="p{k + 1}.xml"/>' * 12
                                            + "</mujoco>")
    (tmp_path / "p4.xml").write_text("<mujoco/>")
    _refused(path, f"limit of {mjcf_expand.MAX_INCLUDES} included files")


def test_huge_include_is_refused(tmp_path, monkeypatch):
    monkeypatch.setattr(mjcf_expand, "MAX_INCLUDED_BYTES", 1000)
    (tmp_path / "big.xml").write_text("<mujoco>" + "<!-- padding -->" * 100 + "</mujoco>")
    _refused(_main(tmp_path, "big.xml"), "included files are over the")


def test_include_of_a_fifo_or_a_missing_file_is_refused(tmp_path):
    os.mkfifo(tmp_path / "pipe.xml")
    _refused(_main(tmp_path, "pipe.xml"), "is not a regular file")
    _refused(_main(tmp_path, "missing.xml"), 'file="missing.xml": no such file')


def test_include_of_bad_xml_names_the_included_file(tmp_path):
    (tmp_path / "part.xml").write_text("<mujoco><body></mujoco>")
    _refused(_main(tmp_path, "part.xml"), "part.xml: not well-formed XML")


def test_a_scene_including_the_robot_is_the_robot(tmp_path):
    """Menagerie's scene.xml pattern: the robot file (its own worldbody, keyframe) included."""
    robot_text = mjcf_shapes.star_flat_frames().replace(
        "</mujoco>", '<keyframe><key name="home" qpos="0 0 0.5 1 0 0 0' + " 0" * 12
        + '"/></keyframe><tendon><fixed name="t"><joint joint="leg0_hip" coef="1"/></fixed>'
        "</tendon></mujoco>")
    (tmp_path / "star.xml").write_text(robot_text)
    (tmp_path / "scene.xml").write_text('<mujoco model="scene"><include file="star.xml"/>'
                                        '<worldbody><geom name="floor" size="0 0 0.05" '
                                        'type="plane"/></worldbody></mujoco>')
    scene, robot = load_robot(tmp_path / "scene.xml"), load_robot(tmp_path / "star.xml")
    assert_same_robot(scene.model, robot.model, np.random.default_rng(12))
    assert_mujoco_agrees(tmp_path / "scene.xml", scene.model, np.random.default_rng(13))
