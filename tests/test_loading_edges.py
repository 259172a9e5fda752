"""Zero-range joints and package folders (issue 11, defects 5 and 8)."""

import numpy as np
import pinocchio as pin
import pytest
import urdf_factory as factory

from morphoid import identify
from morphoid.errors import DescriptionError, RobotNotFound
from morphoid.robot.load import load_robot
from morphoid.robot.model import freeze_zero_range_joints


def _imu(kind: str, value: float) -> str:
    """An IMU on the base at its centre, on a joint that cannot move (lower == upper)."""
    return (f'<joint name="imu_joint" type="{kind}"><parent link="base"/><child link="imu"/>'
            f'<origin xyz="0 0 0.03" rpy="0 0 0"/><axis xyz="1 0 0"/>'
            f'<limit lower="{value}" upper="{value}" effort="1" velocity="1"/></joint>\n'
            '<link name="imu"><inertial><origin xyz="0 0 0"/><mass value="0.01"/>'
            '<inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial></link>\n')


def test_zero_range_revolute_is_fixed_with_a_warning(tmp_path):
    # A four-legged star is D4 (C4v). Its IMU hangs on a revolute joint about x with
    # lower == upper: as a joint it is a branch of its own whose axis no quarter turn maps onto
    # itself (C2v); fixed, as it is, the IMU is part of the base and the group is D4 again.
    text = factory.star(4).replace("</robot>\n", _imu("revolute", 0.0) + "</robot>\n")
    g = identify(factory.write(tmp_path, "imu", text), samples=32)
    assert (g.label, g.order, g.point_group) == ("D4", 8, "C4v")
    assert "imu_joint" not in g.robot.joint_names
    assert any('joint "imu_joint"' in w and "fixed" in w for w in g.warnings)


@pytest.mark.parametrize("kind, value", [("revolute", 0.4), ("prismatic", 0.02)])
def test_a_frozen_joint_holds_its_child_where_the_limits_do(kind, value):
    # Oracle: pinocchio's forward kinematics of the original model, the frozen joint at its only
    # position and every other joint random, places the IMU where the frozen model does.
    text = factory.star(3).replace("</robot>\n", _imu(kind, value) + "</robot>\n")
    frozen, warnings = freeze_zero_range_joints(text)
    assert len(warnings) == 1 and "imu_joint" in warnings[0]
    a, b = pin.buildModelFromXML(text), pin.buildModelFromXML(frozen)
    da, db = a.createData(), b.createData()
    rng = np.random.default_rng(5)
    for _ in range(5):
        qb = rng.uniform(-1, 1, b.nq)
        qa = np.zeros(a.nq)
        for jid in range(1, a.njoints):
            name = a.names[jid]
            qa[a.joints[jid].idx_q] = value if name == "imu_joint" else qb[b.joints[b.getJointId(name)].idx_q]
        pin.framesForwardKinematics(a, da, qa)
        pin.framesForwardKinematics(b, db, qb)
        assert np.allclose(da.oMf[a.getFrameId("imu")].homogeneous, db.oMf[b.getFrameId("imu")].homogeneous,
                           atol=1e-12)
        assert np.allclose(_com(a, da), _com(b, db), atol=1e-12)


def _com(model, data) -> np.ndarray:
    """The whole robot's CoM, the fixed base (pinocchio's universe body) included."""
    masses = np.array([model.inertias[k].mass for k in range(model.njoints)])
    points = np.array([data.oMi[k].act(model.inertias[k].lever) for k in range(model.njoints)])
    return masses @ points / masses.sum()


def _package(root, name: str, files: dict[str, str]):
    pkg = root / name
    (pkg / "urdf").mkdir(parents=True)
    (pkg / "package.xml").write_text(f"<package><name>{name}</name></package>")
    for rel, text in files.items():
        (pkg / rel).write_text(text)
    return pkg


_LEG = ('<robot xmlns:xacro="http://www.ros.org/wiki/xacro"><link name="leg">'
        '<inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>'
        '</inertial></link></robot>')


def _top(include: str) -> str:
    return ('<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">'
            f'<xacro:include filename="{include}"/>'
            '<link name="base"><inertial><mass value="2"/>'
            '<inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>'
            '<joint name="j" type="continuous"><parent link="base"/><child link="leg"/>'
            '<axis xyz="0 0 1"/></joint></robot>')


def test_relative_package_dir_is_taken_from_the_working_directory(tmp_path, monkeypatch):
    # The xacro lives elsewhere than the workspace; --package-dir ws/src is relative to where
    # the command runs, as for every other path on the command line.
    _package(tmp_path / "ws" / "src", "legs", {"urdf/leg.xacro": _LEG})
    top = tmp_path / "robots" / "r.urdf.xacro"
    top.parent.mkdir()
    top.write_text(_top("$(find legs)/urdf/leg.xacro"))
    monkeypatch.chdir(tmp_path)
    robot = load_robot(top, package_dirs=["ws/src"])
    assert [j.name for j in robot.joints] == ["j"]


def test_a_missing_file_inside_a_found_package_gets_the_right_advice(tmp_path, monkeypatch):
    # The include already uses $(find legs): the advice is about the path inside the package,
    # not to use $(find pkg).
    pkg = _package(tmp_path / "ws" / "src", "legs", {"urdf/leg.xacro": _LEG})
    top = tmp_path / "r.urdf.xacro"
    top.write_text(_top("$(find legs)/urdf/missing.xacro"))
    monkeypatch.chdir(tmp_path)
    with pytest.raises(DescriptionError) as err:
        load_robot(top, package_dirs=["ws/src"])
    text = str(err.value)
    assert "$(find pkg)" not in text and "missing.xacro" in text
    assert "package legs" in text and str(pkg.resolve()) in text


# ----------------------------------------------------------------------------- readers by suffix
def test_a_file_goes_to_the_reader_of_its_longest_suffix(tmp_path, monkeypatch):
    """READERS alone decides: a new suffix registered there is read, an unknown one refused."""
    from morphoid.robot import load

    calls = []
    monkeypatch.setitem(load.READERS, ".star", lambda path, bundled, options: calls.append(
        (path.name, bundled, options.fixed_base)) or "robot")
    path = tmp_path / "four.star"
    path.write_text(factory.star(4))
    assert load_robot(path, fixed_base=True) == "robot"
    assert calls == [("four.star", None, True)]
    monkeypatch.delitem(load.READERS, ".star")
    with pytest.raises(RobotNotFound, match=r"four.star: not a robot description; morphoid reads "
                                             r"\.urdf, .*\.mjcf files$"):
        load_robot(path)


@pytest.mark.parametrize("name, stem", [
    ("solo12.urdf.xacro", "solo12"), ("go2.xml", "go2"), ("a.mjcf", "a"), ("x.xacro", "x"),
    ("b.xacro.urdf", "b.xacro"), ("notes.txt", "notes.txt"),
])
def test_description_stem_drops_the_reader_suffix(name, stem):
    from morphoid.robot.load import description_stem

    assert description_stem(name) == stem


def test_urdf_and_xacro_of_one_robot_load_alike(tmp_path):
    text = factory.star(3)
    urdf = factory.write(tmp_path, "star", text)
    xacro = tmp_path / "star.urdf.xacro"
    xacro.write_text(text.replace("<robot ", '<robot xmlns:xacro="http://www.ros.org/wiki/xacro" ', 1))
    a, b = load_robot(urdf), load_robot(xacro)
    assert [j.name for j in a.joints] == [j.name for j in b.joints] and a.model.nq == b.model.nq == 16
