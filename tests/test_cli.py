"""The command line: exit codes, key lines, files written (and not written on errors)."""

import json
import subprocess
import sys

import pytest
import yaml
from typer.testing import CliRunner

from morphoid.cli.app import app

runner = CliRunner()

GOOD_LINK = ('<link name="{n}"><inertial><mass value="1"/>'
             '<inertia ixx="0.01" iyy="0.01" izz="0.01" ixy="0" ixz="0" iyz="0"/></inertial></link>')


def _urdf(body: str) -> str:
    return f'<robot name="r">{body}</robot>'


def _joint(name, parent, child, kind="revolute"):
    return (f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
            '<axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>')


def test_identify_solo12_writes_a_valid_spec(tmp_path):
    out = tmp_path / "solo.yaml"
    result = runner.invoke(app, ["identify", "solo12", "-o", str(out)])
    assert result.exit_code == 0, result.output
    assert "C2xC2xC2 (order 8)" in result.output and "D2h" in result.output
    assert "reflection through the xz-plane" in result.output
    assert "Rejected" not in result.output or "r180" not in result.output
    doc = yaml.safe_load(out.read_text())
    assert doc["schema_version"] == 1 and doc["group"]["order"] == 8
    assert doc["robot"]["source"] == "example-robot-data:solo_description/robots/solo12.urdf"


def test_identify_default_output_name(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = runner.invoke(app, ["identify", "double_pendulum"])
    assert result.exit_code == 0, result.output
    assert (tmp_path / "double_pendulum.symmetry.yaml").is_file()


def test_identify_json_is_the_spec(tmp_path):
    out = tmp_path / "bolt.yaml"
    result = runner.invoke(app, ["identify", "bolt", "--format", "json", "-o", str(out)])
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)
    assert doc == yaml.safe_load(out.read_text())
    assert doc["group"]["label"] == "C2"


def test_verbose_shows_every_stage(tmp_path):
    result = runner.invoke(app, ["identify", "solo12", "-v", "-o", str(tmp_path / "s.yaml")])
    assert result.exit_code == 0, result.output
    for stage in ("1. Bodies", "2. Candidate isometries", "3. Kinematic branches", "joint map of s_xz"):
        assert stage in result.output


def test_robots_lists_bundled_names():
    result = runner.invoke(app, ["robots"])
    assert result.exit_code == 0
    for name in ("solo12", "anymal", "talos", "ur5", "hyq", "bolt"):
        assert name in result.output


BAD_INPUTS = {
    "not_xml.urdf": ("<robot name='r'><link name='a'></robot", "not well-formed XML"),
    "no_links.urdf": (_urdf(""), "has no <link>"),
    "dangling.urdf": (_urdf(GOOD_LINK.format(n="a") + _joint("j", "a", "ghost")), 'child link "ghost" does not exist'),
    "loop.urdf": (_urdf(GOOD_LINK.format(n="a") + GOOD_LINK.format(n="b") + GOOD_LINK.format(n="c")
                        + _joint("j1", "a", "b") + _joint("j2", "b", "c") + _joint("j3", "c", "b")), "loop"),
    "negative_mass.urdf": (_urdf(GOOD_LINK.format(n="a") + GOOD_LINK.format(n="b").replace('value="1"', 'value="-1"')
                                 + _joint("j", "a", "b")), "mass is -1"),
    "not_pd.urdf": (_urdf(GOOD_LINK.format(n="a") + GOOD_LINK.format(n="b").replace('ixy="0"', 'ixy="0.05"')
                          + _joint("j", "a", "b")), "not positive semi-definite"),
    "triangle.urdf": (_urdf(GOOD_LINK.format(n="a") + GOOD_LINK.format(n="b").replace('izz="0.01"', 'izz="0.05"')
                            + _joint("j", "a", "b")), "triangle inequality"),
    "massless.urdf": (_urdf(GOOD_LINK.format(n="a") + '<link name="b"/>' + _joint("j", "a", "b")), "moves no mass"),
    "bad.xacro": ('<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro"><xacro:nosuchmacro/></robot>', "xacro"),
    "unknown_pkg.xacro": ('<robot name="r" xmlns:xacro="http://www.ros.org/wiki/xacro">'
                          '<xacro:include filename="$(find no_such_package)/x.xacro"/></robot>', "no_such_package"),
}


@pytest.mark.parametrize("name", sorted(BAD_INPUTS))
def test_bad_input_is_one_line_exit_2_and_no_file(tmp_path, name):
    text, expected = BAD_INPUTS[name]
    src = tmp_path / name
    src.write_text(text)
    out = tmp_path / "out.symmetry.yaml"
    result = runner.invoke(app, ["identify", str(src), "-o", str(out)])
    assert result.exit_code == 2, result.output
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert len(lines) == 1, result.stderr
    assert lines[0].startswith("morphoid: error:") and name in lines[0] and expected in lines[0], lines[0]
    assert "Traceback" not in result.output
    assert not out.exists() and not list(tmp_path.glob(".out.symmetry.yaml*"))


def test_missing_file_and_unknown_robot(tmp_path):
    result = runner.invoke(app, ["identify", str(tmp_path / "nope.urdf")])
    assert result.exit_code == 2 and "no such file" in result.stderr
    result = runner.invoke(app, ["identify", "solo13"])
    assert result.exit_code == 2 and "solo12" in result.stderr and "morphoid robots" in result.stderr


def test_bad_xacro_arg_and_tol(tmp_path):
    result = runner.invoke(app, ["identify", "solo12", "--xacro-arg", "oops", "-o", str(tmp_path / "x.yaml")])
    assert result.exit_code == 2 and "NAME:=VALUE" in result.stderr
    result = runner.invoke(app, ["identify", "solo12", "--tol", "-1", "-o", str(tmp_path / "x.yaml")])
    assert result.exit_code == 2 and "--tol" in result.stderr
    assert not (tmp_path / "x.yaml").exists()


@pytest.mark.slow
def test_installed_entry_point_runs(tmp_path):
    exe = [sys.executable, "-m", "morphoid.cli.app"]
    done = subprocess.run([*exe, "identify", "solo12", "-o", str(tmp_path / "s.yaml")], capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert "order 8" in done.stdout
    bad = subprocess.run([*exe, "identify", str(tmp_path / "missing.urdf")], capture_output=True, text=True, timeout=60)
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1 and "Traceback" not in bad.stderr


def test_identify_format_json_prints_the_spec_and_writes_nothing(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = runner.invoke(app, ["identify", "bolt", "--format", "json"])
    assert result.exit_code == 0, result.output
    doc = json.loads(result.stdout)
    assert doc["group"]["label"] == "C2" and doc["schema_version"] == 1
    assert list(tmp_path.iterdir()) == []  # "instead of the summary": no spec file unless -o is given
    assert "no file is written unless -o" in " ".join(runner.invoke(app, ["identify", "-h"]).stdout.split())
