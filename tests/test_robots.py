"""The bundled robot catalogue; every bundled robot through reading, validation, pinocchio."""

from __future__ import annotations

import importlib.metadata
from collections import Counter

import pinocchio as pin
import pytest
from lxml import etree

from morphoid.errors import RobotNotFound
from morphoid.robot.bundled import (
    BUNDLED_PREFIX,
    CATALOGUE,
    BundledRobot,
    bundled_robots,
    portable_source,
    resolve_robot,
    robots_dir,
)
from morphoid.robot.description import read_description
from morphoid.robot.load import load_robot
from morphoid.robot.validation import WARNING, raise_if_invalid, validate_urdf

ROBOTS = bundled_robots()
ERD_VERSION = tuple(int(p) for p in importlib.metadata.version("example-robot-data").split(".")[:2])

def _joints(pattern: str, *sides: str, parts: tuple[str, ...]) -> set[str]:
    return {f'joint "{pattern.format(side=side, part=part)}"' for side in sides for part in parts}


_TALOS_GRIPPER = ("inner_double", "fingertip_1", "fingertip_2", "motor_single", "inner_single",
                  "fingertip_3")
_TALOS = _joints("gripper_{side}_{part}_joint", "left", "right", parts=_TALOS_GRIPPER)
_TIAGO_ANTENNAS = {'link "base_antenna_left_link"', 'link "base_antenna_right_link"'}

# Every warning validation gives on example-robot-data 6.0, as the set of warned elements. Each is
# a flaw that urdfdom and pinocchio accept silently, on a body too light to change the dynamics, or
# a mimic joint (loaded as an independent joint). No bundled robot has an error.
KNOWN_WARNINGS: dict[str, set[str]] = {
    # mimic joints name "index_q1" instead of "Left_index_q1"; thumb bases violate I1 + I2 >= I3
    # (0.4-0.8% of the mass)
    "alex_psyonic_hands": {
        *_joints("{side}_{part}_q2", "Left", "Right", parts=("index", "middle", "ring", "pinky")),
        'link "LeftPsyonicAbilityBaseLink"', 'link "Left_thumb_base"',
        'link "RightPsyonicAbilityBaseLink"', 'link "Right_thumb_base"'},
    # finger links at 1-4% of the hand violate I1 + I2 >= I3
    "allegro_left_hand": {'link "link_3.0"', 'link "link_7.0"', 'link "link_11.0"',
                          'link "link_15.0"'},
    "allegro_right_hand": {'link "link_3.0"', 'link "link_7.0"', 'link "link_11.0"',
                           'link "link_15.0"'},
    # dummy bodies: mass 1e-6 kg, all six inertia entries 1e-6 (rank one: moments 0, 0, 3e-6)
    "anymal": {'link "base"'},
    "anymal_kinova": {'link "base"'},
    "b1": {'link "base"'},
    "b1_z1": {'link "base"'},
    "go1": {'link "base"'},
    "hyq": {'link "base_link"', 'link "lf_foot"', 'link "rf_foot"', 'link "lh_foot"',
            'link "rh_foot"'},
    # cameras 0.000677 < 0.00137 kg m^2; hatch has all six entries 0.001 (0.3% of the mass each)
    "anymal_c": {'link "depth_camera_front_camera"', 'link "depth_camera_rear_camera"',
                 'link "depth_camera_left_camera"', 'link "depth_camera_right_camera"',
                 'link "hatch"'},
    "baxter": {'joint "l_gripper_r_finger_joint"', 'joint "r_gripper_r_finger_joint"'},
    "bolt": {'link "FL_FOOT"', 'link "FR_FOOT"'},  # mass 0 with inertia ~5e-7 kg m^2
    "panda": {'joint "panda_finger_joint2"'},
    "panda_collision": {'joint "panda_finger_joint2"'},
    # sensor mounts diag(1e-3, 1e-3, 1e-2) at 0.02-0.04% of the mass, and the grippers' mimics
    "pr2": {'link "sensor_mount_link"', 'link "double_stereo_link"',
            *_joints("{side}_gripper_{part}_joint", "l", "r", parts=(
                "r_finger", "l_parallel_root", "r_parallel_root", "l_finger_tip",
                "r_finger_tip"))},
    # massless phalanges driven by "LHand"/"RHand" and 11 mimic joints of each: the four chains
    # of each hand move no mass
    "romeo": {*_joints("{side}{part}", "L", "R", parts=(
        "Finger12", "Finger13", "Finger21", "Finger22", "Finger23", "Finger31", "Finger32",
        "Finger33", "Thumb1", "Thumb2", "Thumb3")),
        *_joints("{side}{part}", "L", "R", parts=("Hand", "Finger21", "Finger31", "Thumb1"))},
    "talos": _TALOS,
    "talos_arm": _joints("gripper_{side}_{part}_joint", "left", parts=_TALOS_GRIPPER),
    "talos_box": _TALOS,
    "talos_full": _TALOS,
    "talos_full_box": _TALOS,
    # antennas: ixy = 6.1e-8 > sqrt(ixx iyy) = 2.6e-8, a negative principal moment (1e-6 kg)
    "tiago": _TIAGO_ANTENNAS,
    "tiago_dual": _TIAGO_ANTENNAS,
    "tiago_no_hand": _TIAGO_ANTENNAS,
    "tiago_pro": _joints("gripper_{side}_{part}_joint", "left", "right", parts=(
        "inner_finger_left", "fingertip_left", "inner_finger_right", "outer_finger_right",
        "fingertip_right")),
}

# Robots with <mimic> joints that name an existing joint (grippers and hands).
KNOWN_MIMIC = {"baxter": 2, "panda": 1, "panda_collision": 1, "pr2": 10, "romeo": 22,
               "talos": 12, "talos_arm": 6, "talos_box": 12, "talos_full": 12,
               "talos_full_box": 12, "tiago_pro": 10}

# What each warning on a bundled robot is about; a new kind shows up here first.
WARNING_KINDS = ("the body is negligible", "mass is 0 but its inertia is not zero",
                 "mimics joint", "<mimic> names joint", "moves no mass")

# URDF files of example-robot-data 6.0 that have no name, and why.
UNCATALOGUED = {
    "hector_description/robots/quadrotor_base.urdf.xacro",  # macros only, no <robot name>
    "hector_description/robots/quadrotor_base.xacro",  # includes files that are not shipped
    "iris_description/robots/iris.urdf",  # "iris" is iris_simple.urdf in the loader
    # no loader, and impossible inertias: 2 arm links violate I1 + I2 >= I3, and romeo_laas_small's
    # "body" has principal moments -0.0213, 0.0521, 0.0990 kg m^2
    "romeo_description/urdf/romeo_laas_small.urdf",
    "romeo_description/urdf/romeo_small.urdf",
    "talos_data/robots/talos_reduced_corrected.urdf",  # talos_reduced.urdf minus one material
    "ur_description/urdf/ur3.urdf",  # an empty <robot/>
}

requires_erd = pytest.mark.skipif(not ROBOTS, reason="example-robot-data is not installed")


@requires_erd
def test_catalogue_matches_the_installed_files():
    root = robots_dir()
    assert all(robot.path.is_file() for robot in ROBOTS.values())
    assert all(robot.package_root == root.parent.parent for robot in ROBOTS.values())
    if ERD_VERSION >= (6, 0):
        assert set(ROBOTS) == set(CATALOGUE)
        shipped = {str(p.relative_to(root)) for p in root.rglob("*")
                   if p.name.endswith((".urdf", ".xacro"))}
        named = {relative for relative, _ in CATALOGUE.values()}
        assert shipped - named == UNCATALOGUED


@requires_erd
def test_floating_bases():
    floating = {name for name, robot in ROBOTS.items() if robot.floating_base}
    assert {"go1", "anymal", "solo12", "talos", "icub", "hector", "pr2", "g1"} <= floating
    assert not {"ur5", "panda", "z1", "kinova", "double_pendulum", "talos_arm", "so100",
                "allegro_right_hand", "finger_edu"} & floating


@requires_erd
def test_package_dirs_resolve_every_mesh():
    for robot in ROBOTS.values():
        for el in etree.parse(str(robot.path)).iter("mesh"):
            uri = el.get("filename", "")
            if uri.startswith("package://"):
                relative = uri[len("package://"):].lstrip("/")
                assert any((d / relative).is_file() for d in robot.package_dirs), (robot.name, uri)


@requires_erd
def test_resolve_a_bundled_name():
    path, robot = resolve_robot("go1")
    assert isinstance(robot, BundledRobot)
    assert robot.name == "go1"
    assert path == robot.path
    assert path.name == "go1.urdf"
    assert resolve_robot("Solo12")[1].name == "solo12"


def test_resolve_a_file(tmp_path):
    for name in ("robot.urdf", "robot.xacro", "robot.urdf.xacro"):
        (tmp_path / name).write_text("<robot/>")
        assert resolve_robot(str(tmp_path / name)) == (tmp_path / name, None)


@pytest.mark.parametrize(("arg", "fragment"), [
    ("robot.sdf", "robot.sdf: not a robot description; morphoid reads .urdf, .urdf.xacro, .xacro, .xml and .mjcf files"),
    ("missing/robot.urdf", "no such file"),
    ("missing.sdf", "no such file"),
    (".", "is a folder"),
])
def test_load_rejects_what_is_not_a_description(tmp_path, monkeypatch, arg, fragment):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "robot.sdf").write_text("<sdf/>")
    with pytest.raises(RobotNotFound, match=fragment):
        load_robot(arg)


@requires_erd
def test_a_specs_source_resolves_back_to_its_bundled_robot():
    for name, bundled in bundled_robots().items():
        source = portable_source(bundled.path)
        assert source.startswith(BUNDLED_PREFIX) and resolve_robot(source) == (bundled.path, bundled), name
    with pytest.raises(RobotNotFound, match="not in the installed example-robot-data"):
        resolve_robot(BUNDLED_PREFIX + "nothing/here.urdf")


@requires_erd
def test_unknown_name_suggests_close_names():
    with pytest.raises(RobotNotFound) as raised:
        resolve_robot("go3")
    message = str(raised.value)
    assert "\n" not in message
    assert "go1" in message and "go2" in message
    assert message.endswith("`morphoid robots` lists them all")


@pytest.mark.slow
@requires_erd
@pytest.mark.parametrize("name", sorted(ROBOTS))
def test_bundled_robot_reads_validates_and_loads(name):
    robot = ROBOTS[name]
    description = read_description(robot.path)
    assert description.mesh_packages == ()
    assert description.source_lines  # every bundled file is a plain URDF

    problems = validate_urdf(description.xml, str(robot.path))
    assert [p for p in problems if p.severity != WARNING] == []
    assert {p.element for p in problems} == KNOWN_WARNINGS.get(name, set()), problems
    assert all(any(kind in p.message for kind in WARNING_KINDS) for p in problems), problems
    assert sum("mimics joint" in p.message for p in problems) == KNOWN_MIMIC.get(name, 0)
    warnings = raise_if_invalid(description.xml, str(robot.path))
    assert warnings == [str(p) for p in problems]

    # Oracle: pinocchio (mimic joints loaded as independent) has one joint per movable joint.
    model = pin.buildModelFromXML(description.xml)
    kinds = Counter(j.get("type") for j in etree.fromstring(description.xml.encode()).iter("joint")
                    if j.getparent().tag == "robot")
    assert model.njoints - 1 == sum(n for kind, n in kinds.items() if kind != "fixed")

    loaded = load_robot(name)
    assert loaded.name == name
    assert loaded.warnings == tuple(warnings)
    assert loaded.model.njoints >= model.njoints
