"""Library errors name parameters a Python caller can pass; the CLI prints the flags that set them."""

import re
from pathlib import Path

import numpy as np
import pytest

from morphoid.augmentation import augment
from morphoid.check.gate import check_robot
from morphoid.cli.wording import cli_wording
from morphoid.errors import DataError, DescriptionError, FieldError, MorphoidError, UsageError
from morphoid.io.arrays import finite_rows
from morphoid.io.trajectory import read_trajectory
from morphoid.robot.description import read_description
from morphoid.robot.load import load_robot
from morphoid.symmetry.group import SymmetryGroup

SPECS = Path(__file__).resolve().parents[1] / "robot_specs"
FLAG = re.compile(r"(?<![\w-])(--[a-z][\w-]*|-[a-zA-Z](?=\s|$))")  # -o, --drop-nan, ... (not -np.pi)


def _message(error: type[MorphoidError], call) -> str:
    with pytest.raises(error) as raised:
        call()
    return str(raised.value)


def _xacro(tmp_path, text: str):
    path = tmp_path / "bot.xacro"
    path.write_text(f'<robot name="b" xmlns:xacro="http://www.ros.org/wiki/xacro">{text}</robot>')
    return path


def test_library_messages_name_parameters_and_the_cli_names_flags(tmp_path, monkeypatch):
    monkeypatch.delenv("ROS_PACKAGE_PATH", raising=False)
    monkeypatch.delenv("AMENT_PREFIX_PATH", raising=False)
    solo = load_robot("solo12")
    group = SymmetryGroup.load(SPECS / "solo12.symmetry.yaml")
    np.savez(tmp_path / "traj.npz", pos=np.zeros((3, 19)))
    bad = np.ones((3, 2))
    bad[1, 0] = np.nan
    cases = [
        (DataError, lambda: finite_rows(bad, "q", "f.npz", drop=False), "drop_nan=True", "--drop-nan"),
        (DataError, lambda: read_trajectory(tmp_path / "traj.npz", solo), "TrajectoryKeys(q=NAME)",
         "--q NAME"),
        (DescriptionError, lambda: read_description(_xacro(tmp_path, '<link name="$(arg side)"/>')),
         "xacro_args={'side': 'value'}", "--xacro-arg side:=value"),
        (DescriptionError, lambda: read_description(_xacro(tmp_path, '<xacro:include filename="$(find nopkg)/a.xacro"/>')),
         "pass package_dirs=[DIR]", "pass --package-dir DIR"),
        (UsageError, lambda: check_robot("solo12"), "expected=SPEC, expect_group=LABEL or min_order=N",
         "--spec SPEC.yaml, --specs DIR, --expect-group LABEL or --min-order N"),
        (UsageError, lambda: check_robot("solo12", min_order=0), "min_order=N must be at least 1",
         "--min-order must be at least 1"),
        (FieldError, lambda: augment({"imu": np.zeros((2, 3))}, group), "fields={'NAME': 'REP'}",
         "--field NAME=REP (e.g. --field imu_acc=R3, --field energy=invariant)"),
        (FieldError, lambda: augment({"imu": np.zeros((2, 3))}, group, ["imu"]), "e.g. 'imu_acc=R3'",
         "e.g. --field imu_acc=R3"),
        (FieldError, lambda: augment({"q_js": np.zeros((2, 19))}, group), "fields={'NAME': 'R3+quat+Q_js'}",
         "--field NAME=R3+quat+Q_js"),
    ]
    for error, call, parameter, flag in cases:
        message = _message(error, call)
        assert parameter in message and not FLAG.findall(message), message
        assert flag in cli_wording(message), cli_wording(message)


def test_cli_wording_leaves_other_text_alone():
    text = "robot.urdf: joint j: the drop_nan column, package_dirs_x and min_order are names here"
    assert cli_wording(text) == text
    assert cli_wording("a; kinematic_only=True analyses the kinematics anyway") == \
        "a; --kinematic-only analyses the kinematics anyway"
    assert cli_wording("tol must be positive, got 0") == "--tol must be positive, got 0"
    assert cli_wording("a.xml: joint: the base floats; drop fixed_base=True, or") == \
        "a.xml: joint: the base floats; drop --fixed-base, or"


def test_a_xacro_reloaded_with_other_arguments_names_the_xacro_arguments(tmp_path):
    """A spec does not record xacro arguments: reloading its .xacro with the defaults is refused, and
    the message says which argument to pass (the library's parameter, the CLI's flag)."""
    from morphoid import identify
    from morphoid.errors import RobotMismatch
    from morphoid.io.spec import matching_robot

    leg = ('<joint name="{s}_hip" type="revolute"><parent link="base"/><child link="{s}_leg"/>'
           '<origin xyz="0 {y} 0"/><axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>'
           '<link name="{s}_leg"><inertial><mass value="$(arg m)"/><origin xyz="0 0 -0.2"/>'
           '<inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>')
    path = _xacro(tmp_path, '<xacro:arg name="m" default="1.0"/><link name="base"><inertial><mass value="5"/>'
                  '<inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>'
                  + leg.format(s="left", y=0.2) + leg.format(s="right", y=-0.2))
    group = identify(str(path), xacro_args={"m": "2.0"})
    assert matching_robot(group, str(path), xacro_args={"m": "2.0"}).sha256 == group.robot.sha256
    message = _message(RobotMismatch, lambda: matching_robot(group, str(path)))
    assert "other xacro arguments than it was identified with: pass the same xacro_args" in message
    assert "pass the same --xacro-arg NAME:=VALUE, with --robot FILE" in cli_wording(message)


def test_library_error_messages_name_no_flags():
    """No ``raise`` in the library words its message with a command-line flag (the CLI adds them).

    Left as they are, with reasons: identify's rejection reasons are stored in committed specs
    (rewording them changes the specs' bytes), and the check's findings are a CI report whose
    reader is at the command line.
    """
    import ast

    package = Path(__file__).resolve().parents[1] / "morphoid"
    exempt = {"symmetry/identify.py", "check/gate.py"}
    found = []
    for path in sorted(package.rglob("*.py")):
        where = path.relative_to(package).as_posix()
        if where.startswith("cli/") or where in exempt:
            continue
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Raise) and node.exc is not None:
                for part in ast.walk(node.exc):
                    if isinstance(part, ast.Constant) and isinstance(part.value, str) and FLAG.search(part.value):
                        found.append(f"{where}:{part.lineno}: {part.value!r}")
    assert not found, "\n".join(found)


def test_the_cli_words_export_and_picture_advice_as_flags():
    assert cli_wording("the largest it can is C2: subgroup=['e', 's_xz']") == "the largest it can is C2: --elements e,s_xz"
    assert cli_wording("q.npy: 3 values; the configuration q is random, neutral or a file") == \
        "q.npy: 3 values; --q takes random, neutral or a file"
    assert cli_wording("no subspaces to draw; draw its symmetries instead (symmetry_picture)").endswith("drop --modes")
    assert cli_wording("leave it out with elements=...") == "leave it out with --elements"
