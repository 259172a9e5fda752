"""MJCF input: synthetic MuJoCo twins of synthetic URDFs, validation, and the shared Menagerie files.

The oracles are the URDF twin loaded by pinocchio's URDF parser (forward kinematics, CRBA and
limits at fresh configurations) and pinocchio's own inertia aggregation, never morphoid's output.
"""

import importlib.util
import os
import re
from pathlib import Path

import mjcf_factory
import numpy as np
import pinocchio as pin
import pytest
import urdf_factory
import yaml
from typer.testing import CliRunner

from morphoid import identify
from morphoid.cli.app import app
from morphoid.errors import DescriptionError, UnsupportedDescription
from morphoid.robot.load import load_robot
from morphoid.symmetry.group import SymmetryGroup

runner = CliRunner()
ROOT = Path(__file__).resolve().parents[1]
FK_ATOL = 1e-12  # [m], [-]: the two parsers compose the same rotations
M_ATOL = 1e-12  # [kg m^2]


def shared_mjcf_dir() -> Path | None:
    """``../shared/robots/mjcf`` of the project (or of any folder above it); None when absent."""
    if os.environ.get("MORPHOID_MJCF_DIR"):
        return Path(os.environ["MORPHOID_MJCF_DIR"])
    for parent in ROOT.parents:
        if (parent / "shared" / "robots" / "mjcf").is_dir():
            return parent / "shared" / "robots" / "mjcf"
    return None


TWINS = {
    # quadruped: degrees, joint ranges from a childclass default
    "quadruped": (urdf_factory.star(4), {"degrees": True, "classes": True}, "D4", "C4v"),
    # biped whose knees are written bent (ref), as cassie's
    "biped_ref": (urdf_factory.biped(), {"degrees": True,
                                         "refs": {"left_knee": -0.7, "right_knee": -0.7,
                                                  "left_hip": 0.3, "right_hip": 0.3}},
                  "C2", "Cs"),
    # bodies without <inertial>: pinocchio computes them from primitive geoms
    "biped_geoms": (urdf_factory.biped(), {"geom_bodies": {"pelvis", "left_shin", "right_shin",
                                                           "left_thigh", "right_thigh"}},
                    "C2", "Cs"),
    "triped_chiral": (urdf_factory.star(3, chiral=0.02), {}, "C3", "C3"),
    # principal moments in a principal frame (quat), bodies turned by quaternions
    "triped_quat": (urdf_factory.star(3, chiral=0.02), {"inertia_as": "quat", "body_quat": True},
                    "C3", "C3"),
    # principal frames by euler angles in degrees
    "hexapod_euler": (urdf_factory.star(6), {"inertia_as": "euler", "degrees": True}, "D6",
                      "C6v"),
}


def write_twin(tmp_path, name):
    urdf, options, _, _ = TWINS[name]
    (tmp_path / f"{name}.urdf").write_text(urdf)
    (tmp_path / f"{name}.xml").write_text(mjcf_factory.urdf_to_mjcf(urdf, **options))
    return tmp_path / f"{name}.urdf", tmp_path / f"{name}.xml"


def joint_maps(group):
    """Each element's joint map by joint names: {element: {joint: (image joint, sign, offset)}}."""
    names = group.robot.joint_names
    return {e.name: {names[p]: (names[i], int(e.action.sign[i]), round(float(e.action.offset[i]), 9))
                     for i, p in enumerate(e.action.perm)} for e in group.elements}


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(TWINS))
def test_mjcf_twin_has_the_urdf_group_and_joint_maps(tmp_path, name):
    urdf, mjcf = write_twin(tmp_path, name)
    from_urdf, from_mjcf = identify(urdf), identify(mjcf)
    _, _, label, point_group = TWINS[name]
    assert (from_mjcf.label, from_mjcf.point_group) == (label, point_group)
    assert (from_urdf.label, from_urdf.point_group) == (label, point_group)
    assert from_mjcf.robot.base == "floating" and from_mjcf.robot.format == "mjcf"
    assert sorted(from_mjcf.robot.joint_names) == sorted(from_urdf.robot.joint_names)
    assert joint_maps(from_mjcf) == joint_maps(from_urdf)
    assert [e.status for e in from_mjcf.elements] == [e.status for e in from_urdf.elements]


@pytest.mark.parametrize("name", sorted(TWINS))
def test_mjcf_twin_matches_pinocchio_urdf_model(tmp_path, name):
    """FK of every body, the mass matrix and the limits (ref corrected) of the URDF twin."""
    urdf, mjcf = write_twin(tmp_path, name)
    robot = load_robot(mjcf)
    mm = robot.model
    um = pin.buildModelFromUrdf(str(urdf), pin.JointModelFreeFlyer())
    assert robot.floating_base and mm.nq == um.nq and mm.nv == um.nv
    q_of = {}  # MJCF q index -> URDF q index, by joint name
    for j in robot.joints:
        q_of[j.idx_q] = um.joints[um.getJointId(j.name)].idx_q
        assert j.lower == pytest.approx(um.lowerPositionLimit[q_of[j.idx_q]], abs=1e-12)
        assert j.upper == pytest.approx(um.upperPositionLimit[q_of[j.idx_q]], abs=1e-12)
    md, ud = mm.createData(), um.createData()
    rng = np.random.default_rng(7)
    for _ in range(5):
        qu = pin.randomConfiguration(um, -np.ones(um.nq), np.ones(um.nq))
        qu[:3] = rng.normal(size=3)
        qm = qu.copy()
        for im, iu in q_of.items():
            qm[im] = qu[iu]
        pin.framesForwardKinematics(mm, md, qm)
        pin.framesForwardKinematics(um, ud, qu)
        for link in urdf_factory_links(urdf):
            fm = md.oMf[mm.getFrameId(link, pin.FrameType.BODY)]
            fu = ud.oMf[um.getFrameId(link, pin.FrameType.BODY)]
            assert np.allclose(fm.homogeneous, fu.homogeneous, atol=FK_ATOL), link
        Mm, Mu = pin.crba(mm, md, qm), pin.crba(um, ud, qu)
        Mm, Mu = np.triu(Mm) + np.triu(Mm, 1).T, np.triu(Mu) + np.triu(Mu, 1).T
        perm = [6 + um.joints[um.getJointId(j.name)].idx_v - 6 for j in robot.joints]
        order = list(range(6)) + perm
        assert np.allclose(Mm, Mu[np.ix_(order, order)], atol=M_ATOL)


def urdf_factory_links(urdf_path: Path) -> list[str]:
    from lxml import etree

    root = etree.parse(str(urdf_path)).getroot()
    fixed = {j.find("child").get("link") for j in root.iter("joint") if j.get("type") == "fixed"}
    return [lk.get("name") for lk in root.iter("link") if lk.get("name") not in fixed]


@pytest.mark.parametrize("name", ["biped_geoms", "biped_ref", "triped_quat", "hexapod_euler"])
def test_body_inertias_add_up_to_pinocchios_joint_inertias(tmp_path, name):
    """Per-body inertias (parsed, or derived from geoms) against pinocchio's aggregation."""
    urdf, mjcf = write_twin(tmp_path, name)
    robot, twin = load_robot(mjcf), load_robot(urdf)
    model = robot.model
    for jid, links in [(robot.base_pin_id, robot.base_links),
                       *[(j.pin_id, j.links) for j in robot.joints]]:
        total = pin.Inertia.Zero()
        for link in links:
            li = robot.link_inertials[link]
            total += pin.Inertia(li.mass, li.com, li.inertia)
            other = twin.link_inertials[link]
            assert li.mass == pytest.approx(other.mass, rel=1e-9)
            assert np.allclose(li.inertia, other.inertia, atol=1e-12), link
        assert np.allclose(total.matrix(), model.inertias[jid].matrix(), atol=1e-12)


def test_default_classes_and_degrees_give_the_limits(tmp_path):
    _, mjcf = write_twin(tmp_path, "quadruped")
    text = mjcf.read_text()
    assert 'childclass="leg"' in text and 'range=' not in text.split("</default>")[1]
    robot = load_robot(mjcf)
    assert len(robot.joints) == 12
    assert all((j.lower, j.upper) == (pytest.approx(-2.0), pytest.approx(2.0)) for j in robot.joints)


def test_ref_limits_are_mujocos_range(tmp_path):
    """pinocchio gives range - ref; morphoid keeps MuJoCo's range (q equals qpos)."""
    _, mjcf = write_twin(tmp_path, "biped_ref")
    raw = pin.buildModelFromMJCF(str(mjcf))
    robot = load_robot(mjcf)
    knee = next(j for j in robot.joints if j.name == "left_knee")
    assert raw.lowerPositionLimit[knee.idx_q] == pytest.approx(-2.0 + 0.7)  # the pinocchio bug
    assert (knee.lower, knee.upper) == (pytest.approx(-2.0), pytest.approx(2.0))


def test_fixed_base_mjcf_and_name_clash(tmp_path):
    """No free joint: a fixed base; a body and a joint with one name (cassie) stay apart."""
    urdf = urdf_factory.biped().replace('name="left_knee"', 'name="left_shin"').replace(
        'name="right_knee"', 'name="right_shin"')
    path = tmp_path / "clash.xml"
    path.write_text(mjcf_factory.urdf_to_mjcf(urdf, free=False))
    robot = load_robot(path)
    assert not robot.floating_base and robot.model.nq == 6
    shin = next(j for j in robot.joints if j.name == "left_shin")
    assert shin.links == ("left_shin", "left_foot")
    text = path.read_text().splitlines()
    assert "<body" in text[robot.source_lines[("link", "left_shin")] - 1]
    assert "<joint" in text[robot.source_lines[("joint", "left_shin")] - 1]
    group = identify(path)
    assert group.label == "C2" and group.robot.base == "fixed"


def test_spec_records_the_format_and_round_trips(tmp_path):
    _, mjcf = write_twin(tmp_path, "biped_ref")
    out = tmp_path / "biped.symmetry.yaml"
    result = runner.invoke(app, ["identify", str(mjcf), "-o", str(out)])
    assert result.exit_code == 0, result.output
    assert "format: mjcf" in out.read_text()
    loaded = SymmetryGroup.load(out)
    assert loaded.robot.format == "mjcf" and loaded.label == "C2"
    urdf_spec = tmp_path / "u.symmetry.yaml"
    runner.invoke(app, ["identify", str(tmp_path / "biped_ref.urdf"), "-o", str(urdf_spec)])
    assert "format:" not in urdf_spec.read_text()
    assert SymmetryGroup.load(urdf_spec).robot.format == "urdf"


def test_check_github_points_at_the_mjcf_body_line(tmp_path):
    _, mjcf = write_twin(tmp_path, "biped_ref")
    spec = tmp_path / "biped.symmetry.yaml"
    assert runner.invoke(app, ["identify", str(mjcf), "-o", str(spec)]).exit_code == 0
    text = mjcf.read_text()
    thigh = text.index('<body name="right_thigh"')
    heavy = text[thigh:].replace('mass="0.4"', 'mass="0.44"', 1)
    mjcf.write_text(text[:thigh] + heavy)
    result = runner.invoke(app, ["check", str(mjcf), "--spec", str(spec), "--format", "github"],
                           env={"GITHUB_ACTIONS": ""})
    assert result.exit_code == 1, result.output
    line = text[:thigh].count("\n") + 1
    errors = [x for x in result.stdout.splitlines() if x.startswith("::error ")]
    assert any(f"file={mjcf}" in e and f"line={line}," in e and "right_thigh" in e
               for e in errors), errors


def test_closed_loops_and_couplings_are_reported(tmp_path):
    _, mjcf = write_twin(tmp_path, "biped_ref")
    text = mjcf.read_text().replace("</mujoco>", (
        '  <equality>\n    <connect body1="left_foot" body2="pelvis" anchor="0 0 0"/>\n'
        '    <connect body1="right_foot" body2="pelvis" anchor="0 0 0"/>\n'
        '    <joint joint1="left_hip" joint2="right_hip"/>\n  </equality>\n</mujoco>'))
    mjcf.write_text(text)
    group = identify(mjcf)
    assert group.label == "C2"
    loop = next(w for w in group.warnings if w.startswith("equality connect"))
    assert '"left_foot" and "pelvis"' in loop and "kinematic tree" in loop
    assert any(w.startswith("equality joint") and "independent" in w for w in group.warnings)


def _bad(body: str, extra: str = "") -> str:
    return (f'<mujoco model="bad">{extra}<worldbody><body name="base"><freejoint/>'
            '<inertial pos="0 0 0" mass="2" diaginertia="0.1 0.1 0.1"/>'
            f"\n{body}\n</body></worldbody></mujoco>")


INVALID = {
    "negative mass": (_bad('<body name="leg"><joint name="j"/><inertial pos="0 0 0" mass="-1" '
                           'diaginertia="0.1 0.1 0.1"/></body>'),
                      'body "leg" (line 2): mass is -1 kg'),
    "triangle": (_bad('<body name="leg"><joint name="j"/><inertial pos="0 0 0" mass="1" '
                      'diaginertia="0.01 0.01 0.5"/></body>'),
                 'body "leg" (line 2): principal moments'),
    "massless": (_bad('<body name="leg"><joint name="j"/><site name="s"/></body>'),
                 'joint "j" (line 2): moves no mass'),
    "mesh": (_bad('<body name="leg"><joint name="j"/><geom type="mesh" mesh="m"/></body>',
                  '<asset><mesh name="m" file="m.stl"/></asset>'),
             'body "leg" (line 2): has no <inertial> and a mesh geom'),
    "mesh class": (_bad('<body name="leg" childclass="v"><joint name="j"/><geom mesh="m"/></body>',
                        '<default><default class="v"><geom type="mesh"/></default></default>'),
                   'body "leg" (line 2): has no <inertial> and a mesh geom'),
    "unknown type": (_bad('<body name="leg"><joint name="j" type="hinj"/><geom size="0.1"/></body>'),
                     'joint "j" (line 2): type "hinj" is not an MJCF joint type'),
    "zero axis": (_bad('<body name="leg"><joint name="j" axis="0 0 0"/><geom size="0.1"/></body>'),
                  'joint "j" (line 2): axis is zero'),
    "inner free": (_bad('<body name="leg"><freejoint name="f"/><geom size="0.1"/></body>'),
                   'joint "f" (line 2): is a free joint in body "leg"'),
    "inertiafromgeom false": (_bad('<body name="leg"><joint name="j"/><geom size="0.1"/></body>',
                                   '<compiler inertiafromgeom="false"/>'),
                              'body "leg" (line 2): has no <inertial> while compiler'),
    "duplicate joint": (_bad('<body name="a"><joint name="j"/><geom size="0.1"/></body>\n'
                             '<body name="b"><joint name="j"/><geom size="0.1"/></body>'),
                        'joint "j" (line 3): has the name of the joint at line 2'),
    "xml": ("<mujoco><worldbody><body></worldbody></mujoco>", "mujoco: not well-formed XML"),
    "urdf in xml": ('<robot name="r"><link name="a"/></robot>',
                    "mujoco: root element is <robot>, not <mujoco>; rename it to .urdf"),
}


@pytest.mark.parametrize("case", sorted(INVALID))
def test_invalid_mjcf_is_one_line_naming_file_and_element(tmp_path, case):
    mjcf_factory.assert_refused_in_one_line(tmp_path, *INVALID[case])


def test_unsupported_features_are_their_own_class(tmp_path):
    path = tmp_path / "attach.xml"
    path.write_text(_bad('<body name="leg"><joint name="a"/><geom size="0.1"/>'
                         '<attach model="arm" body="hand" prefix="r_"/></body>'))
    with pytest.raises(UnsupportedDescription, match=r"<attach> \(line 2\): is not supported"):
        load_robot(path)


def test_fixed_base_option_contradicting_the_file(tmp_path):
    _, mjcf = write_twin(tmp_path, "biped_ref")
    with pytest.raises(UnsupportedDescription, match="free joint, so the base floats"):
        load_robot(mjcf, fixed_base=True)


# --- the shared Menagerie robots (test data outside the repository) ---------------------------

MENAGERIE = {  # file -> (group label, an element it must contain), or the refusal
    "unitree_go2/go2.xml": ("C2", "s_xz"),
    "anybotics_anymal_c/anymal_c.xml": ("C2xC2", "s_xz"),
    "unitree_h1/h1.xml": ("C2", "s_xz"),
    "unitree_g1/g1.xml": ("C2", "s_xz"),
    "franka_emika_panda/panda.xml": ("C1", "e"),  # r180_z maps joint1's limits outside
    "bitcraze_crazyflie_2/cf2.xml": ("C2xC2xC2", "s_xz"),
    "agility_cassie/cassie.xml": ("C2", "s_xz"),  # ball joints, closed loops mapped onto each other
}
requires_menagerie = pytest.mark.skipif(shared_mjcf_dir() is None,
                                        reason="../shared/robots/mjcf is absent")


@pytest.mark.slow
@requires_menagerie
@pytest.mark.parametrize("relative", sorted(MENAGERIE))
def test_menagerie_robot_is_identified_or_refused(relative):
    path = shared_mjcf_dir() / relative
    expected = MENAGERIE[relative]
    if isinstance(expected, str):
        with pytest.raises(DescriptionError, match=re.escape(expected)) as raised:
            load_robot(path)
        assert "\n" not in str(raised.value)
        return
    label, element = expected
    group = identify(path)
    assert label is None or group.label == label
    assert element in [e.name for e in group.elements]
    model = group.pinocchio_robot.model
    assert group.robot.base == ("floating" if model.nq > model.nv else "fixed")


@pytest.mark.slow
@requires_menagerie
@pytest.mark.parametrize(("relative", "bundled"), [("unitree_go2/go2.xml", "go2"),
                                                   ("anybotics_anymal_c/anymal_c.xml", "anymal_c")])
def test_menagerie_quadruped_and_its_urdf_twin(relative, bundled):
    """The sagittal mirror of both, the same joint map, and the same group."""
    from morphoid.robot.bundled import bundled_robots

    if bundled not in bundled_robots():
        pytest.skip("example-robot-data is not installed")
    mjcf, urdf = identify(shared_mjcf_dir() / relative), identify(bundled)
    assert "s_xz" in [e.name for e in mjcf.elements] and "s_xz" in [e.name for e in urdf.elements]
    assert sorted(mjcf.robot.joint_names) == sorted(urdf.robot.joint_names)
    mirror = {k: v for k, v in joint_maps(mjcf)["s_xz"].items()}
    assert {k: v[:2] for k, v in mirror.items()} == {
        k: v[:2] for k, v in joint_maps(urdf)["s_xz"].items()}
    assert (mjcf.label, mjcf.point_group) == (urdf.label, urdf.point_group)


def test_inertiafromgeom_true_takes_the_geoms_over_inertial(tmp_path):
    """As MuJoCo and pinocchio do: the box geom's 2 kg, not the <inertial>'s 7 kg."""
    path = tmp_path / "geoms.xml"
    path.write_text('<mujoco model="g"><compiler inertiafromgeom="true"/><worldbody>'
                    '<body name="base"><freejoint/><inertial pos="0 0 0" mass="7" '
                    'diaginertia="0.1 0.1 0.1"/><geom type="box" size="0.1 0.2 0.3" mass="2"/>'
                    "</body></worldbody></mujoco>")
    robot = load_robot(path)
    base = robot.link_inertials["base"]
    assert base.mass == pytest.approx(2.0) and robot.model.inertias[1].mass == pytest.approx(2.0)
    assert np.allclose(base.inertia, urdf_factory.box_inertia(2.0, 0.2, 0.4, 0.6), atol=1e-12)


# --- robot_specs/mjcf: generated only from the shared folder ----------------------------------

_tool_spec = importlib.util.spec_from_file_location("robot_specs_tool", ROOT / "tools" / "robot_specs.py")
tool = importlib.util.module_from_spec(_tool_spec)
_tool_spec.loader.exec_module(tool)
MJCF_SPECS = sorted((ROOT / "robot_specs" / "mjcf").glob("*.symmetry.yaml"))


@pytest.mark.slow
@requires_menagerie
@pytest.mark.parametrize("path", MJCF_SPECS, ids=lambda p: p.stem)
def test_committed_mjcf_spec_matches_a_fresh_run(path):
    name = path.name.removesuffix(".symmetry.yaml")
    assert name in tool.mjcf_files(), f"{path} has no MJCF file in the shared folder"
    problems = tool.drift(yaml.safe_load(path.read_text()), tool.fresh_mjcf_document(name))
    assert not problems, f"{name} drifted: {problems[:3]}; run python tools/robot_specs.py --mjcf-only"


@pytest.mark.slow
@pytest.mark.parametrize("path", MJCF_SPECS, ids=lambda p: p.stem)
def test_committed_mjcf_spec_loads_and_round_trips(path, tmp_path):
    group = SymmetryGroup.load(path)
    assert group.robot.format == "mjcf" and group.robot.source.startswith(tool.MJCF_SOURCE_PREFIX)
    group.save(tmp_path / path.name)
    assert yaml.safe_load((tmp_path / path.name).read_text()) == yaml.safe_load(path.read_text())


def test_without_the_shared_folder_nothing_mjcf_is_generated_or_checked(tmp_path, monkeypatch):
    monkeypatch.setenv("MORPHOID_MJCF_DIR", str(tmp_path / "absent"))
    assert tool.shared_mjcf_dir() is None and tool.mjcf_files() == {}
    assert tool.write_mjcf_only() == 1


def _check_mjcf_against_spec_of(tmp_path, recorded_from: str):
    """Record the biped twin's spec from its URDF or MJCF file, then check the MJCF file by stem."""
    urdf, mjcf = write_twin(tmp_path, "biped_ref")
    specs = tmp_path / "specs"
    specs.mkdir()
    source = {"urdf": urdf, "mjcf": mjcf}[recorded_from]
    assert runner.invoke(app, ["identify", str(source), "-o",
                               str(specs / "biped_ref.symmetry.yaml")]).exit_code == 0
    return runner.invoke(app, ["check", str(mjcf), "--specs", str(specs)])


def test_check_pairs_mjcf_files_with_specs_by_stem(tmp_path):
    result = _check_mjcf_against_spec_of(tmp_path, "mjcf")
    assert result.exit_code == 0, result.output


def test_check_refuses_a_spec_recorded_from_the_other_format(tmp_path):
    """Same stem, other format (robot_specs/go2 from the URDF beside robot_specs/mjcf/go2): exit 2, not a false alarm."""
    result = _check_mjcf_against_spec_of(tmp_path, "urdf")
    assert result.exit_code == 2, result.output
    assert "recorded from a URDF description" in result.output and "MJCF" in result.output


def test_show_and_export_take_an_mjcf_spec(tmp_path):
    pytest.importorskip("matplotlib")
    _, mjcf = write_twin(tmp_path, "biped_ref")
    spec = tmp_path / "biped.symmetry.yaml"
    assert runner.invoke(app, ["identify", str(mjcf), "-o", str(spec)]).exit_code == 0
    shown = runner.invoke(app, ["show", str(spec), "-o", str(tmp_path / "biped.png")])
    assert shown.exit_code == 0 and (tmp_path / "biped.png").stat().st_size > 0, shown.output
    exported = runner.invoke(app, ["export", str(spec), "--to", "morphosymm", "-o",
                                   str(tmp_path / "biped.morphosymm.yaml")])
    assert exported.exit_code == 0, exported.output
    config = yaml.safe_load((tmp_path / "biped.morphosymm.yaml").read_text())
    assert config["group_label"] == "C2"


def test_slide_and_hinge_limits_under_degrees_and_ref(tmp_path):
    """pinocchio 4.1 shifts both by ref and reads a slide's range as degrees; MuJoCo's range holds.

    FK at qpos = ref is the pose written in the file (MuJoCo's definition of ref).
    """
    path = tmp_path / "s.xml"
    path.write_text(
        '<mujoco model="s"><worldbody><body name="base">'
        '<inertial pos="0 0 0" mass="1" diaginertia="0.1 0.1 0.1"/>'
        '<body name="slider" pos="0.5 0 0"><joint name="sl" type="slide" axis="1 0 0" ref="0.1" '
        'range="0 0.3"/><inertial pos="0 0 0" mass="1" diaginertia="0.1 0.1 0.1"/></body>'
        '<body name="arm" pos="0 0.5 0"><joint name="h" axis="0 0 1" ref="90" range="0 120"/>'
        '<inertial pos="0 0 0" mass="1" diaginertia="0.1 0.1 0.1"/>'
        '<body name="tip" pos="0.3 0 0"><inertial pos="0 0 0" mass="1" diaginertia="0.1 0.1 0.1"/>'
        "</body></body></body></worldbody></mujoco>")
    robot = load_robot(path)
    limits = {j.name: (j.lower, j.upper) for j in robot.joints}
    assert limits["sl"] == (pytest.approx(0.0), pytest.approx(0.3))
    assert limits["h"] == (pytest.approx(0.0), pytest.approx(2 * np.pi / 3))
    model, data = robot.model, robot.model.createData()
    pin.framesForwardKinematics(model, data, np.array([0.1, np.pi / 2]))
    tip = data.oMf[model.getFrameId("tip", pin.FrameType.BODY)].translation
    slider = data.oMf[model.getFrameId("slider", pin.FrameType.BODY)].translation
    assert np.allclose(slider, [0.5, 0, 0]) and np.allclose(tip, [0.3, 0.5, 0])


@requires_menagerie
def test_every_shared_mjcf_file_has_a_committed_spec_or_its_refusal():
    table = (ROOT / "robot_specs" / "README.md").read_text()
    folder = tool.shared_mjcf_dir()
    for name, path in tool.mjcf_files().items():
        relative = path.relative_to(folder).as_posix()
        spec = ROOT / "robot_specs" / "mjcf" / f"{name}.symmetry.yaml"
        assert spec.exists() or f"| {relative} | - | - | refused |" in table, relative
