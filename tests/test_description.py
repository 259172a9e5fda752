"""Reading, expanding and validating descriptions, on small URDF and xacro files written here."""

from __future__ import annotations

import hashlib
import shutil
import textwrap

import pytest
import xacro
import xacro.substitution_args

from morphoid.errors import DescriptionError, RobotNotFound, UnsupportedDescription
from morphoid.robot.description import find_package, read_description
from morphoid.robot.validation import (
    ERROR,
    SIGNIFICANT_MASS_SHARE,
    UNSUPPORTED,
    WARNING,
    Problem,
    raise_if_invalid,
    validate_urdf,
)

INERTIAL = (
    '<inertial><mass value="1"/>'
    '<inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1"/></inertial>'
)
LIMIT = '<limit lower="-1" upper="1" effort="10" velocity="5"/>'


def link(name: str, inertial: str = INERTIAL) -> str:
    return f'<link name="{name}">{inertial}</link>'


def inertial(mass, ixx, iyy, izz, ixy=0, ixz=0, iyz=0) -> str:
    return (f'<inertial><mass value="{mass}"/><inertia ixx="{ixx}" ixy="{ixy}" ixz="{ixz}" '
            f'iyy="{iyy}" iyz="{iyz}" izz="{izz}"/></inertial>')


def joint(name: str, parent: str, child: str, kind: str = "revolute", body: str = LIMIT) -> str:
    return (f'<joint name="{name}" type="{kind}"><parent link="{parent}"/>'
            f'<child link="{child}"/>{body}</joint>')


def robot(*elements: str) -> str:
    return '<robot name="r">\n' + "\n".join(elements) + "\n</robot>\n"


LEG = robot(link("base"), link("thigh"), link("shin"),
            joint("hip", "base", "thigh"), joint("knee", "thigh", "shin"))


def problems_of(xml: str) -> list[Problem]:
    return validate_urdf(xml, "robot.urdf")


def pairs(problems: list[Problem]) -> list[tuple[str, str]]:
    return [(p.element, p.message) for p in problems]


def test_valid_leg_has_no_problems():
    assert problems_of(LEG) == []
    assert raise_if_invalid(LEG, "robot.urdf") == []


def test_problem_reads_as_one_line_and_knows_its_severity():
    problem = Problem('link "a"', "mass is -1 kg")
    assert problem.severity == ERROR
    assert str(problem) == 'link "a": mass is -1 kg'
    with pytest.raises(ValueError, match="severity 'fatal'"):
        Problem("robot", "x", "fatal")


def with_body(body: str, share: float) -> str:
    """A robot whose link "arm" has ``body`` (1 kg) and ``share`` of the total mass."""
    base = inertial((1 - share) / share, 0.1, 0.1, 0.1)
    return robot(link("base", base), link("arm", body), joint("j", "base", "arm"))


NOT_PSD = inertial(1, 1, 1, 1, ixy=2)  # principal moments -1, 1, 3
NOT_TRIANGLE = inertial(1, 1, 1, 5)  # principal moments 1, 1, 5


# (case, URDF, element, fragment of its message)
BAD = [
    ("not xml", '<robot name="r">\n<link name="a">\n</robot>', "robot",
     "not well-formed XML at line 3"),
    ("root not robot", "<sdf><model/></sdf>", "robot", "root element is <sdf>, not <robot>"),
    ("no robot name", "<robot>" + link("a") + "</robot>", "robot", 'write <robot name="my_robot">'),
    ("no links", robot(), "robot", "has no <link>"),
    ("duplicate link", robot(link("a"), link("a")), 'link "a"', "is defined 2 times"),
    ("duplicate joint", robot(link("a"), link("b"), joint("j", "a", "b"),
                              joint("j", "a", "b")), 'joint "j"', "is defined 2 times"),
    ("unnamed link", robot(link("a"), "<link/>"), "link #2", "has no name attribute"),
    ("missing parent link", robot(link("b"), joint("j", "nowhere", "b")), 'joint "j"',
     'parent link "nowhere" does not exist (links: b; fix the parent link name)'),
    ("misspelt child link", robot(link("base"), link("thigh"), joint("j", "base", "thihg")),
     'joint "j"', 'child link "thihg" does not exist (did you mean "thigh"; fix the child link '
                  "name)"),
    ("joint without child", robot(link("a"), '<joint name="j" type="fixed"><parent link="a"/>'
                                             "</joint>"), 'joint "j"', 'has no <child link='),
    ("self joint", robot(link("a"), joint("j", "a", "a")), 'joint "j"', 'connects link "a" to '
                                                                        "itself"),
    ("two parents", robot(link("a"), link("b"), link("c"), joint("j1", "a", "c"),
                          joint("j2", "b", "c")), 'link "c"',
     'is the child of joints "j1" and "j2"; a URDF must be a tree'),
    ("loop", robot(link("base"), link("a"), link("b"), joint("j1", "a", "b"),
                   joint("j2", "b", "a")), "robot", "kinematic loop"),
    ("two roots", robot(link("a"), link("b")), "robot", "has 2 root links (a, b)"),
    ("unknown type", robot(link("a"), link("b"), joint("j", "a", "b", kind="hinge")), 'joint "j"',
     'type "hinge" is not a URDF joint type; use one of revolute, continuous'),
    ("spherical", robot(link("a"), link("b"), joint("j", "a", "b", kind="spherical")),
     'joint "j"', "URDF has no ball joint; chain three revolute joints"),
    ("no type", robot(link("a"), link("b"), '<joint name="j"><parent link="a"/>'
                                            '<child link="b"/></joint>'), 'joint "j"',
     "has no type attribute"),
    ("zero axis", robot(link("a"), link("b"), joint("j", "a", "b", body='<axis xyz="0 0 0"/>'
                                                                      + LIMIT)), 'joint "j"',
     "axis is zero"),
    ("revolute without limit", robot(link("a"), link("b"), joint("j", "a", "b", body="")),
     'joint "j"', "is revolute but has no <limit>"),
    ("prismatic without limit", robot(link("a"), link("b"),
                                      joint("j", "a", "b", kind="prismatic", body="")),
     'joint "j"', "is prismatic but has no <limit>"),
    ("limit without effort", robot(link("a"), link("b"), joint(
        "j", "a", "b", body='<limit lower="0" upper="1" velocity="1"/>')), 'joint "j"',
     "<limit> has no effort"),
    ("inverted limits", robot(link("a"), link("b"), joint(
        "j", "a", "b", body='<limit lower="1" upper="-1" effort="1" velocity="1"/>')),
     'joint "j"', "limit lower 1 is above upper -1; swap them"),
    ("mimic without joint", robot(link("a"), link("b"), joint(
        "j", "a", "b", body=LIMIT + "<mimic/>")), 'joint "j"', "<mimic> has no joint attribute"),
    ("non-numeric origin", robot(link("a"), link("b"), joint(
        "j", "a", "b", body='<origin xyz="a b c"/>' + LIMIT)), 'joint "j"',
     'origin xyz="a b c" is not 3 numbers separated by spaces; write e.g. xyz="0 0 0"'),
    ("two-number origin", robot(link("a"), link("b"), joint(
        "j", "a", "b", body='<origin xyz="0 0"/>' + LIMIT)), 'joint "j"', 'xyz="0 0" is not 3'),
    ("nan origin", robot(link("a"), link("b"), joint(
        "j", "a", "b", body='<origin rpy="0 nan 0"/>' + LIMIT)), 'joint "j"',
     'origin rpy="0 nan 0" is not finite'),
    ("infinite mass", robot(link("a", inertial("inf", 1, 1, 1))), 'link "a"',
     'inertial/mass value="inf" is not finite'),
    ("non-numeric inertia", robot(link("a", inertial(1, "1,0", 1, 1))), 'link "a"',
     'inertial/inertia ixx="1,0" is not a number'),
    ("bad visual", robot('<link name="a"><visual><geometry><box size="1 1"/></geometry>'
                         "</visual></link>"), 'link "a"', 'visual/geometry/box size="1 1"'),
    ("inertial without mass", robot('<link name="a"><inertial><inertia ixx="1" ixy="0" ixz="0" '
                                    'iyy="1" iyz="0" izz="1"/></inertial></link>'), 'link "a"',
     '<inertial> has no <mass value="..."/>'),
    ("inertial without inertia", robot('<link name="a"><inertial><mass value="1"/></inertial>'
                                       "</link>"), 'link "a"',
     "<inertial> has no <inertia ixx ixy ixz iyy iyz izz>"),
    ("negative mass", robot(link("a", inertial(-2, 1, 1, 1))), 'link "a"', "mass is -2 kg"),
    ("not positive semi-definite", robot(link("a", NOT_PSD)), 'link "a"',
     "inertia is not positive semi-definite (principal moments -1, 1, 3 kg m^2); fix the "
     "inertia tensor"),
    ("triangle inequality", robot(link("a", NOT_TRIANGLE)), 'link "a"',
     "principal moments 1, 1, 5 kg m^2 violate the triangle inequality I1 + I2 >= I3 (2 < 5)"),
    ("not positive semi-definite on half the mass", with_body(NOT_PSD, 0.5), 'link "arm"',
     "inertia is not positive semi-definite"),
    ("triangle inequality on half the mass", with_body(NOT_TRIANGLE, 0.5), 'link "arm"',
     "violate the triangle inequality"),
    ("triangle inequality at the threshold", with_body(NOT_TRIANGLE, SIGNIFICANT_MASS_SHARE),
     'link "arm"', "violate the triangle inequality"),
    ("massless moving link", robot(link("base"), link("thigh"), link("shin", ""),
                                   joint("hip", "base", "thigh"), joint("knee", "thigh", "shin")),
     'joint "knee"', 'moves no mass (link "shin" and everything below it are massless), so the '
                     'mass matrix is singular; give link "shin" an <inertial> with a mass'),
    ("massless moving subtree", robot(link("base"), link("thigh", inertial(0, 0, 0, 0)),
                                      link("shin", ""), link("foot", ""),
                                      joint("hip", "base", "thigh"),
                                      joint("knee", "thigh", "shin", kind="continuous", body=""),
                                      joint("sole", "shin", "foot", kind="fixed", body="")),
     'joint "hip"', 'moves no mass (link "thigh" and everything below it are massless, so joint '
                    '"knee" below it moves none either), so the mass matrix is singular'),
]


@pytest.mark.parametrize(("xml", "element", "fragment"), [c[1:] for c in BAD],
                         ids=[c[0] for c in BAD])
def test_each_error_names_its_element_and_the_fix(xml, element, fragment):
    problems = problems_of(xml)
    messages = [p.message for p in problems if p.element == element and p.severity == ERROR]
    assert any(fragment in message for message in messages), problems
    assert all(p.severity == ERROR for p in problems)
    with pytest.raises(DescriptionError) as raised:
        raise_if_invalid(xml, "robot.urdf")
    assert type(raised.value) is DescriptionError
    assert raised.value.problems == pairs(problems)


# (case, URDF, element, fragment of its message): kept as written, with a warning
WARNED = [
    ("not positive semi-definite on 1% of the mass", with_body(NOT_PSD, 0.01), 'link "arm"',
     "inertia is not positive semi-definite (principal moments -1, 1, 3 kg m^2); the body is "
     "negligible (1 kg is 1% of the robot's 100 kg; errors start at 5%), so morphoid keeps it "
     "as written; fix the inertia tensor"),
    ("triangle inequality on 1% of the mass", with_body(NOT_TRIANGLE, 0.01), 'link "arm"',
     "violate the triangle inequality I1 + I2 >= I3 (2 < 5), which every rigid body satisfies; "
     "the body is negligible (1 kg is 1% of"),
    ("triangle inequality below the threshold", with_body(NOT_TRIANGLE, 0.049), 'link "arm"',
     "the body is negligible (1 kg is 4.9% of"),
    ("dummy body", robot(link("base", inertial(10, 1, 1, 1)),
                         link("arm", inertial(1e-6, 1e-6, 1e-6, 1e-6, 1e-6, 1e-6, 1e-6)),
                         joint("j", "base", "arm")),
     'link "arm"', "the body is negligible (1e-06 kg is under 0.01% of the robot's 10 kg"),
    ("massless with inertia", robot(link("a", inertial(0, 1, 1, 1))), 'link "a"',
     "mass is 0 but its inertia is not zero; morphoid keeps the inertia as written, as "
     "pinocchio does"),
    ("mimic", robot(link("a"), link("b"), link("c"), joint("j1", "a", "b"),
                    joint("j2", "b", "c", body=LIMIT + '<mimic joint="j1" multiplier="-1"/>')),
     'joint "j2"', 'mimics joint "j1"; morphoid treats mimic joints as independent joints '
                   "(pinocchio's default), so the symmetries found hold for the unconstrained "
                   "model"),
    ("mimic of nothing", robot(link("a"), link("b"), joint(
        "j", "a", "b", body=LIMIT + '<mimic joint="leader"/>')), 'joint "j"',
     '<mimic> names joint "leader" which does not exist (joints: j); pinocchio '
     "ignores the mimic, and so does morphoid"),
    ("massless mimic mechanism", robot(
        link("palm"), link("finger", ""), link("tip", ""),
        joint("close", "palm", "finger"),
        joint("curl", "finger", "tip", body=LIMIT + '<mimic joint="close"/>')),
     'joint "close"', 'moves no mass (link "finger" and everything below it are massless, so '
                      'joint "curl" below it moves none either); as mimic joints or their '
                      "leaders they form a kinematic-only mechanism"),
]


@pytest.mark.parametrize(("xml", "element", "fragment"), [c[1:] for c in WARNED],
                         ids=[c[0] for c in WARNED])
def test_each_warning_names_its_element_and_loads(xml, element, fragment):
    problems = problems_of(xml)
    messages = [p.message for p in problems if p.element == element]
    assert any(fragment in message for message in messages), problems
    assert all(p.severity == WARNING for p in problems), problems
    assert raise_if_invalid(xml, "robot.urdf") == [str(p) for p in problems]


def test_a_moving_joint_above_a_massive_link_moves_mass():
    xml = robot(link("base"), link("shin", ""), link("foot"), joint("knee", "base", "shin"),
                joint("sole", "shin", "foot", kind="fixed", body=""))
    assert problems_of(xml) == []


def test_a_massless_subtree_is_an_error_unless_all_its_joints_are_mimic_joints():
    xml = robot(link("palm"), link("finger", ""), link("tip", ""), link("thumb"),
                joint("close", "palm", "finger"), joint("curl", "finger", "tip"),
                joint("oppose", "palm", "thumb", body=LIMIT + '<mimic joint="curl"/>'))
    (problem,) = [p for p in problems_of(xml) if "moves no mass" in p.message]
    assert problem.element == 'joint "close"'  # "curl" is a mimic leader, "close" is not
    assert problem.severity == ERROR


def test_message_names_file_element_and_fix():
    xml = robot(link("base"), link("thigh"), joint("hip", "base", "thigh"),
                joint("knee", "thigh", "shin"))
    with pytest.raises(DescriptionError) as raised:
        raise_if_invalid(xml, "robot.urdf")
    assert str(raised.value) == ('robot.urdf: joint "knee": child link "shin" does not exist '
                                 "(links: base, thigh; fix the child link name)")


def test_every_problem_of_a_file_is_reported_at_once():
    xml = robot(
        link("base"),
        link("thigh", inertial(-1, 1, 1, 1)),
        link("shin", inertial(1, 1, 1, 5)),
        link("toe", inertial(0.01, 1, 1, 5)),
        joint("hip", "base", "thigh", body='<axis xyz="0 0 0"/>' + LIMIT),
        joint("knee", "thigh", "shin", body=""),
        joint("ankle", "shin", "foot"),
        joint("toe", "shin", "toe", body=LIMIT + '<mimic joint="knee"/>'),
    )
    problems = problems_of(xml)
    assert {p.element for p in problems} == {
        'link "thigh"', 'link "shin"', 'link "toe"', 'joint "hip"', 'joint "knee"',
        'joint "ankle"', 'joint "toe"'}
    warnings = {p.element for p in problems if p.severity == WARNING}
    assert warnings == {'link "toe"', 'joint "toe"'}
    errors = [p for p in problems if p.severity == ERROR]
    with pytest.raises(DescriptionError) as raised:
        raise_if_invalid(xml, "robot.urdf")
    summary = str(raised.value)
    assert "\n" not in summary
    assert summary.startswith("robot.urdf: ")
    assert summary.endswith(f"(and {len(errors) - 1} more problems)")
    assert raised.value.problems == pairs(errors)


def test_kinematic_loop_names_its_links_and_joints():
    xml = robot(link("a"), link("b"), link("c"), joint("j1", "a", "b"), joint("j2", "b", "c"),
                joint("j3", "c", "a"))
    (problem,) = problems_of(xml)
    assert problem.element == "robot"
    assert "kinematic loop" in problem.message
    assert all(name in problem.message for name in ("j1", "j2", "j3"))


@pytest.mark.parametrize("body", [
    "",  # no <inertial>: a massless frame
    inertial(0, 0, 0, 0),  # massless frame written out
    inertial(1, 0, 0, 0),  # point mass
    inertial(1, 1, 1, 0),  # thin rod along z
    inertial(1.3, 1.1e-18, 0, 0, ixy=5e-20),  # a point mass written as CAD rounding noise
    inertial(1, 1, 1, 2 * (1 + 1e-7)),  # flat plate, triangle equality up to printing
], ids=["no inertial", "massless", "point mass", "rod", "noise", "plate"])
def test_physically_possible_bodies_are_valid(body):
    assert problems_of(robot(link("a", body))) == []


def test_continuous_joint_and_default_axis_need_no_limit():
    xml = robot(link("a"), link("b"), joint("j", "a", "b", kind="continuous", body=""))
    assert problems_of(xml) == []


def test_planar_and_floating_below_root_are_unsupported():
    xml = robot(link("a"), link("b"), link("c"), link("d"),
                joint("j1", "a", "b", kind="planar", body=""),
                joint("j2", "b", "c", kind="floating", body=""),
                joint("j3", "a", "d", body=LIMIT + '<mimic joint="j1"/>'))
    problems = problems_of(xml)
    unsupported = [p for p in problems if p.severity == UNSUPPORTED]
    assert [p.element for p in unsupported] == ['joint "j1"', 'joint "j2"']
    assert unsupported[0].message.startswith("unsupported joint type planar")
    assert unsupported[1].message.startswith("unsupported joint type floating below the root")
    assert all(p.severity != ERROR for p in problems)
    with pytest.raises(UnsupportedDescription) as raised:
        raise_if_invalid(xml, "robot.urdf")
    assert raised.value.problems == pairs(unsupported)


def test_floating_joint_at_the_root_is_fine():
    xml = robot(link("world", ""), link("base"), joint("j", "world", "base", kind="floating",
                                                       body=""))
    assert problems_of(xml) == []


def test_unsupported_mixed_with_errors_is_an_error_listing_both():
    xml = robot(link("a"), link("b"), joint("j", "a", "b", kind="planar", body=""),
                link("c", inertial(-1, 1, 1, 1)), joint("k", "a", "c", kind="fixed", body=""))
    with pytest.raises(DescriptionError) as raised:
        raise_if_invalid(xml, "robot.urdf")
    assert type(raised.value) is DescriptionError
    assert [element for element, _ in raised.value.problems] == ['link "c"', 'joint "j"']


# --- reading files ---------------------------------------------------------------------------


def write(path, text: str):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(textwrap.dedent(text).lstrip())
    return path


def test_read_urdf(tmp_path):
    xml = robot(
        link("base"),
        '<link name="shin">' + INERTIAL + '<visual><geometry><mesh '
        'filename="package://mesh_pkg/shin.stl"/>'
        '</geometry></visual><visual><geometry><mesh filename="package://here/a.stl"/>'
        "</geometry></visual></link>",
        joint("knee", "base", "shin"),
    )
    path = write(tmp_path / "robot.urdf", xml)
    (tmp_path / "pkgs" / "here").mkdir(parents=True)
    description = read_description(path, package_dirs=[tmp_path / "pkgs"])
    assert description.path == path
    assert description.name == "r"
    assert description.xml == xml
    assert description.sha256 == hashlib.sha256(xml.encode()).hexdigest()
    assert description.source_lines == {("link", "base"): 2, ("link", "shin"): 3,
                                        ("joint", "knee"): 4}
    assert description.mesh_packages == ("mesh_pkg",)
    assert validate_urdf(description.xml, str(path)) == []


def test_read_missing_file(tmp_path):
    with pytest.raises(RobotNotFound, match="no such file"):
        read_description(tmp_path / "nothing.urdf")


def test_read_malformed_urdf_reports_the_line(tmp_path):
    path = write(tmp_path / "robot.urdf", '<robot name="r">\n<link name="a">\n</robot>\n')
    with pytest.raises(DescriptionError, match=r"robot\.urdf: robot: not well-formed XML at line "
                                               r"3"):
        read_description(path)


MACRO_XACRO = """
<?xml version="1.0"?>
<robot name="bot" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:arg name="mass" default="2.0"/>
  <xacro:property name="limit">
    <limit lower="-1" upper="1" effort="10" velocity="5"/>
  </xacro:property>
  <xacro:macro name="leg" params="side">
    <link name="${side}_thigh">
      <inertial><mass value="1"/>
        <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
    </link>
    <joint name="${side}_hip" type="revolute">
      <parent link="base"/><child link="${side}_thigh"/>
      <xacro:insert_block name="limit"/>
    </joint>
  </xacro:macro>
  <link name="base">
    <inertial><mass value="$(arg mass)"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial>
  </link>
  <xacro:leg side="left"/>
  <xacro:leg side="right"/>
  <link name="head"/>
  <joint name="neck" type="fixed"><parent link="base"/><child link="head"/></joint>
</robot>
"""


def test_xacro_macro_and_arg(tmp_path, capsys):
    path = write(tmp_path / "bot.urdf.xacro", MACRO_XACRO)
    description = read_description(path)
    assert description.name == "bot"
    assert '<mass value="2.0"/>' in description.xml
    assert 'name="right_hip"' in description.xml
    assert "xacro" not in description.xml.split("<robot", 1)[0]  # no banner naming the path
    assert description.source_lines == {("link", "base"): 17, ("link", "head"): 23,
                                        ("joint", "neck"): 24}
    assert validate_urdf(description.xml, str(path)) == []
    heavier = read_description(path, xacro_args={"mass": "5"})
    assert '<mass value="5"/>' in heavier.xml
    assert heavier.sha256 != description.sha256
    assert capsys.readouterr() == ("", "")


def test_xacro_text_does_not_depend_on_its_location(tmp_path):
    first = write(tmp_path / "a" / "bot.xacro", MACRO_XACRO)
    second = tmp_path / "b" / "elsewhere" / "bot.xacro"
    second.parent.mkdir(parents=True)
    shutil.copy(first, second)
    assert read_description(first).sha256 == read_description(second).sha256


LEG_MACRO = """
<robot xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:macro name="leg" params="side">
    <link name="${side}_thigh"/>
    <joint name="${side}_hip" type="continuous">
      <parent link="base"/><child link="${side}_thigh"/>
    </joint>
  </xacro:macro>
</robot>
"""

FIND_XACRO = """
<robot name="bot" xmlns:xacro="http://www.ros.org/wiki/xacro">
  <xacro:include filename="$(find mypkg)/urdf/leg.xacro"/>
  <link name="base"/>
  <xacro:leg side="left"/>
</robot>
"""


@pytest.fixture
def mypkg(tmp_path, monkeypatch):
    """A package ``mypkg`` in ``tmp_path/ws/src``; the folder name differs on purpose."""
    monkeypatch.delenv("ROS_PACKAGE_PATH", raising=False)
    monkeypatch.delenv("AMENT_PREFIX_PATH", raising=False)
    package = tmp_path / "ws" / "src" / "my_pkg_folder"
    write(package / "package.xml", "<package format='3'><name>mypkg</name></package>")
    write(package / "urdf" / "leg.xacro", LEG_MACRO)
    return package


def test_find_through_package_dirs(tmp_path, mypkg):
    path = write(tmp_path / "elsewhere" / "bot.xacro", FIND_XACRO)
    for package_dir in (mypkg, mypkg.parent):  # the package itself, or a folder of packages
        description = read_description(path, package_dirs=[package_dir])
        assert 'link name="left_thigh"' in description.xml


def test_find_through_ros_package_path(tmp_path, mypkg, monkeypatch):
    path = write(tmp_path / "elsewhere" / "bot.xacro", FIND_XACRO)
    monkeypatch.setenv("ROS_PACKAGE_PATH", f"{tmp_path / 'nothing'}:{mypkg.parent}")
    assert 'link name="left_thigh"' in read_description(path).xml


def test_find_through_the_folders_above_the_file(tmp_path, mypkg):
    inside = write(mypkg / "urdf" / "bot.urdf.xacro", FIND_XACRO)
    assert 'link name="left_thigh"' in read_description(inside).xml
    named = tmp_path / "mypkg"  # a folder above named like the package, without package.xml
    write(named / "urdf" / "leg.xacro", LEG_MACRO)
    nested = write(named / "urdf" / "robots" / "bot.xacro", FIND_XACRO)
    assert 'link name="left_thigh"' in read_description(nested).xml
    sibling = write(mypkg.parent / "mypkg" / "urdf" / "leg.xacro", LEG_MACRO).parents[1]
    assert find_package("mypkg", near=mypkg.parent / "bots" / "x.xacro") == sibling


def test_package_uri_include(tmp_path, mypkg):
    path = write(tmp_path / "bot.xacro", FIND_XACRO.replace("$(find mypkg)", "package://mypkg"))
    assert 'link name="left_thigh"' in read_description(path, package_dirs=[mypkg]).xml


def test_unknown_package_is_a_clear_error(tmp_path, mypkg):
    path = write(tmp_path / "bot.xacro", FIND_XACRO.replace("mypkg", "nopkg"))
    with pytest.raises(DescriptionError) as raised:
        read_description(path, package_dirs=[mypkg.parent])
    message = str(raised.value)
    assert message.startswith(f"{path}: xacro: $(find nopkg): package \"nopkg\" not found")
    assert "pass package_dirs=[DIR]" in message  # the CLI words it --package-dir DIR
    assert "\n" not in message
    # the patched lookup is restored, even after an error
    assert xacro.substitution_args._eval_dict["find"] is xacro.substitution_args._eval_find
    assert xacro.substitution_args._eval_find.__module__ == "xacro.substitution_args"


@pytest.mark.parametrize(("source", "fragments"), [
    ('<robot name="b" xmlns:xacro="http://www.ros.org/wiki/xacro">\n<link name="a">\n</robot>',
     ["xacro: not well-formed XML: mismatched tag: line 3", "fix the XML syntax"]),
    ('<robot name="b" xmlns:xacro="http://www.ros.org/wiki/xacro">\n<xacro:arm/>\n</robot>',
     ["xacro: unknown macro name: xacro:arm", "include the file that defines it"]),
    ('<robot name="b" xmlns:xacro="http://www.ros.org/wiki/xacro">\n<link name="${lenght}"/>\n'
     "</robot>", ["xacro: name 'lenght' is not defined", '<xacro:property name="..."']),
    ('<robot name="b" xmlns:xacro="http://www.ros.org/wiki/xacro">\n<link name="$(arg side)"/>\n'
     "</robot>", ["xacro: Undefined substitution argument side", "xacro_args={'side': 'value'}"]),
    ('<robot name="b" xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
     '<xacro:include filename="missing.xacro"/>\n</robot>',
     ["xacro: cannot read", "missing.xacro: No such file or directory"]),
], ids=["syntax", "macro", "property", "arg", "include"])
def test_xacro_errors(tmp_path, capsys, source, fragments):
    path = write(tmp_path / "bot.xacro", source)
    with pytest.raises(DescriptionError) as raised:
        read_description(path)
    message = str(raised.value)
    assert message.startswith(f"{path}: xacro: ")
    assert "\n" not in message
    for fragment in fragments:
        assert fragment in message
    assert capsys.readouterr() == ("", "")  # xacro's own printing is suppressed


def test_xacro_error_in_an_included_file_names_it(tmp_path):
    write(tmp_path / "parts.xacro", '<robot xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
                                    '<link name="${undefined}"/>\n</robot>')
    path = write(tmp_path / "bot.xacro", '<robot name="b" xmlns:xacro="http://www.ros.org/wiki/'
                                         'xacro">\n<xacro:include filename="parts.xacro"/>\n'
                                         "</robot>")
    with pytest.raises(DescriptionError, match=r"\(in .*parts\.xacro\)$"):
        read_description(path)
