"""URDF as urdfdom reads it, xacro wherever it is written, and bundled names a folder shadows.

Oracles: the description read against its plain twin through pinocchio's own URDF parser
(forward kinematics and the CRBA mass matrix at fresh random configurations).
"""

from __future__ import annotations

import re

import numpy as np
import pinocchio as pin
import pytest
import urdf_factory
from typer.testing import CliRunner

from morphoid.cli.app import app
from morphoid.errors import DescriptionError, RobotNotFound, UsageError
from morphoid.robot.bundled import bundled_robots
from morphoid.robot.load import load_robot

runner = CliRunner()
ATOL = 1e-12  # [m], [kg m^2]: the same numbers through the same parser


def assert_same_dynamics(a: pin.Model, b: pin.Model, rng, rename=lambda n: n) -> None:
    assert [rename(n) for n in a.names] == list(b.names)
    for _ in range(4):
        q = pin.randomConfiguration(a, -np.ones(a.nq), np.ones(a.nq))
        q[3:7] /= np.linalg.norm(q[3:7])
        da, db = a.createData(), b.createData()
        pin.framesForwardKinematics(a, da, q)
        pin.framesForwardKinematics(b, db, q)
        for i, frame in enumerate(a.frames):
            j = b.getFrameId(rename(frame.name), frame.type)
            np.testing.assert_allclose(da.oMf[i].homogeneous, db.oMf[j].homogeneous, atol=ATOL)
        np.testing.assert_allclose(pin.crba(a, da, q), pin.crba(b, db, q), atol=ATOL)


def test_undeclared_prefixes_are_read_as_urdfdom_reads_them(tmp_path):
    plain = urdf_factory.star(4)
    first_link = plain.index("</link>")
    drake = (plain[:first_link] + '<collision><drake:proximity_properties><drake:mu_static value="1"/>'
             "</drake:proximity_properties><geometry><sphere radius=\"0.1\"/></geometry></collision>"
             + plain[first_link:])
    drake = drake.replace("</robot>", '<drake:joint name="loop" type="planar"><drake:parent link="x"/>'
                                      '</drake:joint><drake:collision_filter_group name="g"/></robot>')
    drake = drake.replace("<joint ", '<joint drake:damping="1" ', 1)
    path = tmp_path / "spot.urdf"
    path.write_text(drake)
    robot = load_robot(path)
    (warning,) = [w for w in robot.warnings if "namespace" in w]
    assert warning.startswith("robot: uses the XML namespace prefix drake: without declaring it")
    assert_same_dynamics(robot.model, pin.buildModelFromXML(plain, pin.JointModelFreeFlyer()),
                         np.random.default_rng(1))


def test_a_declared_prefix_never_makes_a_urdf_element(tmp_path):
    """urdfdom compares written names: <gz:joint> is no joint, whatever its namespace."""
    plain = urdf_factory.star(4)
    text = plain.replace('<robot name="', '<robot xmlns:gz="http://gazebosim.org" name="', 1)
    text = text.replace("</robot>", '<gz:joint name="extra" type="revolute"><parent link="base"/>'
                                    '<child link="nowhere"/></gz:joint></robot>')
    path = tmp_path / "gz.urdf"
    path.write_text(text)
    robot = load_robot(path)
    assert not [w for w in robot.warnings if "namespace" in w]
    assert_same_dynamics(robot.model, pin.buildModelFromXML(plain, pin.JointModelFreeFlyer()),
                         np.random.default_rng(2))


def test_an_undeclared_prefix_does_not_hide_another_xml_error(tmp_path):
    path = tmp_path / "bad.urdf"
    path.write_text(urdf_factory.star(4).replace("</robot>", "<drake:x/><link name=></robot>"))
    with pytest.raises(DescriptionError, match="not well-formed XML"):
        load_robot(path)


def _xacro_in_urdf(plain: str) -> str:
    """``plain`` with every link and joint name written as ${ns}NAME, ns an argument."""
    text = re.sub(r'(<(?:link|joint)\s+name=")', r"\1${ns}", plain)
    text = re.sub(r'(link=")', r"\1${ns}", text)
    return text.replace('<robot name="', '<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="', 1) \
        .replace(">", '>\n<xacro:arg name="prefix" default="a_"/>'
                      '<xacro:property name="ns" value="$(arg prefix)"/>', 1)


def test_xacro_saved_as_urdf_is_expanded_with_its_arguments(tmp_path):
    plain = urdf_factory.star(4)
    path = tmp_path / "base.urdf"
    path.write_text(_xacro_in_urdf(plain))
    robot = load_robot(path, xacro_args={"prefix": "r1_"})
    assert all(n in ("universe", "root_joint") or n.startswith("r1_") for n in robot.model.names)
    assert any("holds xacro" in w for w in robot.warnings)
    assert_same_dynamics(robot.model, pin.buildModelFromXML(plain, pin.JointModelFreeFlyer()),
                         np.random.default_rng(3),
                         rename=lambda n: n if n == "universe" else n.removeprefix("r1_"))
    assert load_robot(path).model.names[2].startswith("a_")  # the argument's default


def test_xacro_args_for_a_file_without_xacro_are_an_error(tmp_path):
    path = tmp_path / "plain.urdf"
    path.write_text(urdf_factory.star(4))
    with pytest.raises(UsageError, match="holds no xacro"):
        load_robot(path, xacro_args={"prefix": "r1_"})
    result = runner.invoke(app, ["identify", str(path), "--xacro-arg", "prefix:=r1_",
                                 "-o", str(tmp_path / "out.yaml")])
    assert result.exit_code == 2 and "--xacro-arg applies to xacro files" in result.output
    assert not (tmp_path / "out.yaml").exists()


def test_a_required_argument_left_empty_is_named(tmp_path):
    path = tmp_path / "arm.urdf.xacro"
    path.write_text('<robot name="arm" xmlns:xacro="http://www.ros.org/wiki/xacro">'
                    '<xacro:arg name="dof" default=""/><xacro:arg name="side" default="left"/>'
                    '<xacro:include filename="arms/gen3/$(arg dof)/urdf/macro.xacro"/></robot>')
    with pytest.raises(DescriptionError) as raised:
        load_robot(path)
    message = str(raised.value)
    assert "the xacro argument dof is empty (the default)" in message and "side" not in message
    result = runner.invoke(app, ["identify", str(path), "-o", str(tmp_path / "out.yaml")])
    assert result.exit_code == 2 and "pass --xacro-arg dof:=value" in result.output
    with pytest.raises(DescriptionError) as raised:  # given, the hint goes
        load_robot(path, xacro_args={"dof": "7dof"})
    assert "is empty" not in str(raised.value) and "7dof" in str(raised.value)


def test_a_folder_shadowing_a_bundled_name_says_both(tmp_path, monkeypatch):
    robots = bundled_robots()
    if not robots:
        pytest.skip("example-robot-data is not installed")
    name = sorted(robots)[0]
    (tmp_path / name).mkdir()
    monkeypatch.chdir(tmp_path)
    with pytest.raises(RobotNotFound) as raised:
        load_robot(name)
    assert str(raised.value) == (f"{name}: is a folder, not a robot description; pass the .urdf, "
                                 f'.xacro or .xml file inside it; the bundled robot of that name is '
                                 f'"erd:{name}"')
    robot = load_robot(f"erd:{name}")
    assert robot.name == name and robot.source == load_robot(robots[name].path).source
    with pytest.raises(RobotNotFound, match="neither a file nor a bundled robot"):
        load_robot("erd:no_such_robot")
