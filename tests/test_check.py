"""`morphoid check`: the comparison, harmless edits, real regressions, every output format, the CLI."""

import copy
import json
import os
import re
import shlex
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import urdf_factory
import yaml
from lxml import etree
from markers import slow_after
from typer.testing import CliRunner

from morphoid.check.gate import (
    FINGERPRINT_ATOL,
    RULES,
    check_robot,
    fingerprint,
    increased,
    translate_action,
)
from morphoid.cli.app import app
from morphoid.errors import SpecError, UsageError
from morphoid.robot.bundled import bundled_robots
from morphoid.robot.load import load_robot
from morphoid.symmetry.comparison import FINGERPRINT_COMPONENTS, compare_pairs, quantity_relative
from morphoid.symmetry.group import SymmetryGroup
from morphoid.symmetry.identify import find_symmetries, identify
from morphoid.symmetry.joint_action import JointAction

ROOT = Path(__file__).resolve().parents[1]
SPECS = ROOT / "robot_specs"
runner = CliRunner()
HARMLESS_ROBOTS = ("solo12", "talos", "anymal", "ur5", "b1", "pr2")


def spec(name: str) -> SymmetryGroup:
    return SymmetryGroup.load(SPECS / f"{name}.symmetry.yaml")


def urdf_root(name: str):
    return etree.fromstring(bundled_robots()[name].path.read_bytes())


def write(root, path: Path) -> Path:
    path.write_bytes(etree.tostring(root, xml_declaration=True, encoding="utf-8"))
    return path


def unmirrored_solo12(path: Path) -> Path:
    """Solo12 whose right upper leg got the left one's <inertial> verbatim (never mirrored)."""
    root = urdf_root("solo12")
    links = {link.get("name"): link for link in root.iter("link")}
    right = links["FR_UPPER_LEG"]
    right.replace(right.find("inertial"), copy.deepcopy(links["FL_UPPER_LEG"].find("inertial")))
    return write(root, path)


def link_line(path: Path, name: str) -> int:
    lines = path.read_text().splitlines()
    return next(i + 1 for i, line in enumerate(lines) if f'<link name="{name}"' in line)


# --- harmless edits ------------------------------------------------------------------------


def reversed_elements(root):
    children = list(root)
    for child in children:
        root.remove(child)
    for child in reversed(children):
        root.append(child)


def renamed_visuals(root):
    for k, visual in enumerate(root.iter("visual")):
        visual.set("name", f"visual_{k}")
        for material in visual.iter("material"):
            material.set("name", f"paint_{k}")
            for color in material.iter("color"):
                color.set("rgba", "0.9 0.1 0.1 1")
            if material.find("color") is None:
                etree.SubElement(material, "color", rgba="0.1 0.9 0.1 1")


def changed_meshes(root):
    for mesh in root.iter("mesh"):
        mesh.set("filename", "package://elsewhere/meshes/" + Path(mesh.get("filename")).stem + "_v2.dae")


def added_comments(root):
    for element in list(root.iter("link", "joint")):
        element.addprevious(etree.Comment(f" {element.tag} {element.get('name')}: reviewed "))
        element.append(etree.Comment(" no change "))


HARMLESS = {"reversed": reversed_elements, "visuals": renamed_visuals, "meshes": changed_meshes,
            "comments": added_comments}


@pytest.mark.parametrize("edit", slow_after(sorted(HARMLESS)))
@pytest.mark.parametrize("name", slow_after(HARMLESS_ROBOTS))
def test_harmless_edits_raise_no_alarm(name, edit, tmp_path):
    root = urdf_root(name)
    HARMLESS[edit](root)
    path = write(root, tmp_path / f"{name}.urdf")
    expected = spec(name)
    result = check_robot(path, expected)
    assert result.holds, [f.message for f in result.errors]
    assert {e.status for e in result.elements} <= {"holds"}
    assert {f.rule.name for f in result.findings} <= {"spec-outdated"}
    # The evidence behind FINGERPRINT_*: every component of every pair is reproduced bit for bit.
    robot = load_robot(path, fixed_base=expected.robot.base == "fixed")
    names = [j.name for j in robot.joints]
    for element in expected.elements[1:]:
        action = translate_action(element.action, expected.robot.joint_names, names)
        pairs = compare_pairs(robot, element.R, action, expected.robot.length_scale, expected.robot.mass)
        now = {p.key: tuple(fingerprint(x) for x in p.fingerprint) for p in pairs}
        assert now == element.verification.link_residuals


@pytest.mark.slow
@pytest.mark.parametrize("name", ["solo12", "anymal", "talos", "ur5", "a1", "hyq", "bolt"])
def test_bundled_robots_hold_against_their_specs(name):
    result = check_robot(name, SPECS / f"{name}.symmetry.yaml")
    assert result.holds and not result.findings, [f.message for f in result.findings]
    assert [e.name for e in result.elements] == spec(name).names[1:]
    assert (result.label, result.order) == (spec(name).label, spec(name).order)


# --- the fingerprint, computed by hand ---------------------------------------------------------
# A biped (tests/urdf_factory.py) made approximate in two known ways: the pelvis CoM moved off the
# sagittal plane by DELTA [m], the right thigh alone given a product of inertia EPS [kg m^2].
DELTA, EPS = 0.001, 1e-5
PELVIS_COM_Z = 0.03  # [m] urdf_factory.biped's pelvis CoM height
THIGH = urdf_factory.box_inertia(0.4, 0.04, 0.04, 0.2)  # [kg m^2] urdf_factory._leg's thigh, ixy 0


def _tilted_biped(tmp_path, com_y=DELTA, ixy=EPS) -> Path:
    return urdf_factory.write(tmp_path, "biped", urdf_factory.biped(pelvis_com_y=com_y, right_thigh_ixy=ixy))


def _hand_fingerprint(com_y=DELTA, ixy=EPS) -> dict[str, dict[str, float]]:
    """s_xz's non-zero fingerprint components, from the definition in morphoid/check/gate.py.

    R = diag(1, -1, 1). At q0 every frame is aligned with the base and every joint anchor is its
    joint's origin (each axis passes through its parent's anchor's line), so components are plain
    differences over the pair's own scale:
    - pelvis -> pelvis: c = (0, com_y, 0.03) from the base origin, R c = (0, -com_y, 0.03):
      com_y = |com_y + com_y| / |c|;
    - left_thigh -> right_thigh: ixy = |ixy - 0| / ||I_left||_F (mirrored, 0 stays 0);
    - right_thigh -> left_thigh: R I_right R^T has -ixy: ixy = |0 + ixy| / ||I_right||_F,
      ||I_right||_F^2 = ||I_left||_F^2 + 2 ixy^2.
    Every other pair (hips, shins with their fixed feet) is an exact mirror image: all zero.
    """
    left = float(np.linalg.norm(THIGH))
    return {"pelvis": {"com_y": 2 * com_y / np.hypot(com_y, PELVIS_COM_Z)},
            "left_hip_link": {}, "left_thigh": {"ixy": ixy / left}, "left_shin": {},
            "right_hip_link": {}, "right_thigh": {"ixy": ixy / np.sqrt(left**2 + 2 * ixy**2)}, "right_shin": {}}


def _as_vectors(hand: dict[str, dict[str, float]]) -> dict[str, list[float]]:
    return {key: [nonzero.get(c, 0.0) for c in FINGERPRINT_COMPONENTS] for key, nonzero in hand.items()}


def test_fingerprint_matches_the_hand_computed_one(tmp_path):
    group = identify(_tilted_biped(tmp_path))
    s_xz = group.element("s_xz")
    assert group.label == "C2" and s_xz.status == "approximate"
    expected = _as_vectors(_hand_fingerprint())
    assert sorted(s_xz.verification.link_residuals) == sorted(expected)
    for key, components in expected.items():
        assert np.allclose(s_xz.verification.link_residuals[key], components, rtol=1e-9, atol=1e-12), key
    # the spec stores each component to 6 significant digits
    loaded = SymmetryGroup.load(group.save(tmp_path / "biped.symmetry.yaml")).element("s_xz")
    assert loaded.verification.link_residuals == {k: tuple(float(f"{x:.6g}") for x in v) for k, v in expected.items()}


def test_quantity_relatives_are_the_hand_computed_norms(tmp_path):
    """A CoM's relative difference is the norm of its components; an inertia's the Frobenius norm
    of the symmetric difference, which holds ixy twice."""
    robot = load_robot(_tilted_biped(tmp_path))
    s_xz = find_symmetries(robot)[0].element("s_xz")
    pairs = {p.key: p for p in compare_pairs(robot, s_xz.R, s_xz.action, 1.0, 1.0)}
    hand = _hand_fingerprint()
    (com,) = [c for c in pairs["pelvis"].causes if c.discrepancy.quantity == "CoM"]
    assert np.isclose(com.discrepancy.relative, hand["pelvis"]["com_y"], rtol=1e-9)
    (inertia,) = [c for c in pairs["left_thigh"].causes if c.discrepancy.quantity == "rotational inertia"]
    assert np.isclose(inertia.discrepancy.relative, np.sqrt(2) * hand["left_thigh"]["ixy"], rtol=1e-9)
    for quantity, cause in (("CoM", com), ("rotational inertia", inertia)):
        assert np.isclose(quantity_relative(quantity, cause.components), cause.discrepancy.relative, rtol=1e-9)


def _percentages(message: str) -> tuple[str, float, float]:
    """(component, now, recorded) [%] from a MORPHOID004 message's 'fingerprint X a%, recorded b%'."""
    match = re.search(r"; fingerprint (\w+) ([\d.e+-]+)%, recorded ([\d.e+-]+)%$", message)
    assert match, message
    name, now, recorded = match.groups()
    return name, float(now), float(recorded)


@pytest.mark.parametrize("com_y, ixy, component", [
    (1.05 * DELTA, EPS, "com_y"),   # the CoM's own percentage (of L) is 0.48%, below the 6.66% recorded
    (DELTA, 1.05 * EPS, "ixy"),
    (DELTA, 1.0002 * EPS, "ixy"),   # 0.5093% vs 0.5092%: alike at 3 digits
])
def test_asymmetry_increase_prints_the_grown_component_against_its_record(tmp_path, com_y, ixy, component):
    group = identify(_tilted_biped(tmp_path))
    spec_path = group.save(tmp_path / "biped.symmetry.yaml")
    result = check_robot(_tilted_biped(tmp_path, com_y, ixy), spec_path)
    (finding,) = result.findings
    assert finding.rule.id == "MORPHOID004"
    name, now, recorded = _percentages(finding.message)
    assert name == component and now > recorded
    before, after = _hand_fingerprint(), _hand_fingerprint(com_y, ixy)
    key = {"com_y": "pelvis", "ixy": "left_thigh"}[component]
    assert np.isclose(recorded, 100 * before[key][component], rtol=1e-3)
    assert np.isclose(now, 100 * after[key][component], rtol=1e-3)


def test_schema_documents_the_fingerprint_components():
    from morphoid.io.spec import schema

    entry = schema()["$defs"]["element"]["properties"]["link_residuals"]
    items = entry["additionalProperties"]
    assert items["minItems"] == items["maxItems"] == len(FINGERPRINT_COMPONENTS)
    assert ", ".join(FINGERPRINT_COMPONENTS) in entry["description"]
    assert ", ".join(FINGERPRINT_COMPONENTS) in schema()["description"]


# --- joint order -----------------------------------------------------------------------------


def permuted_spec(name: str, seed: int, tmp_path: Path) -> Path:
    """The spec with its joints listed in another order (as if pinocchio had ordered them so)."""
    doc = yaml.safe_load((SPECS / f"{name}.symmetry.yaml").read_text())
    n = len(doc["joints"])
    order = np.random.default_rng(seed).permutation(n)  # new index a holds old joint order[a]
    new_of_old = np.argsort(order)
    doc["joints"] = [doc["joints"][k] for k in order]
    for element in doc["group"]["elements"]:
        js = element["joint_space"]
        js["perm"] = [int(new_of_old[js["perm"][k]]) for k in order]
        js["sign"] = [js["sign"][k] for k in order]
        js["offset"] = [js["offset"][k] for k in order]
    doc.pop("artifacts", None)  # the NPZ (in the old joint order) is not copied: every read verifies it
    path = tmp_path / f"{name}.symmetry.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


@pytest.mark.parametrize("name", ["solo12", "talos"])
def test_joint_maps_compare_by_joint_name_not_index(name, tmp_path):
    result = check_robot(name, permuted_spec(name, 3, tmp_path))
    assert result.holds and not result.findings, [f.message for f in result.findings]


def test_translate_action_maps_through_names():
    recorded = ["a", "b", "c"]
    action = JointAction(perm=np.array([1, 0, 2]), sign=np.array([-1.0, -1.0, 1.0]),
                         offset=np.array([0.0, 0.0, np.pi]))
    moved = translate_action(action, recorded, ["c", "b", "a"])
    # recorded: a <- -b, b <- -a, c <- +c + pi; in the order (c, b, a):
    assert moved.perm.tolist() == [0, 2, 1]
    assert moved.sign.tolist() == [1.0, -1.0, -1.0]
    assert moved.offset.tolist() == [np.pi, 0.0, 0.0]


def test_fingerprint_threshold():
    assert not increased(0.0, 0.0) and not increased(0.0123456, fingerprint(0.01234561))
    assert increased(0.0, 5e-7)  # a 0.1% tilt of a joint axis on an exact pair: 1 - cos(1e-3)
    assert increased(0.01, 0.0101) and not increased(0.01, 0.010000 + FINGERPRINT_ATOL)


# --- real regressions ------------------------------------------------------------------------


def test_unmirrored_leg_inertia_fails_naming_link_and_inertia(tmp_path):
    path = unmirrored_solo12(tmp_path / "solo12.urdf")
    result = check_robot(path, SPECS / "solo12.symmetry.yaml")
    assert not result.holds and result.order < 8
    broken = [f for f in result.errors if f.rule.name == "symmetry-broken"]
    s_xz = next(f for f in broken if f.element == "s_xz")
    assert s_xz.target == ("link", "FR_UPPER_LEG")
    assert "FR_UPPER_LEG rotational inertia iyz" in s_xz.message
    # the CoM pair is named from either side (FL's lever about its joint anchor is the longer)
    assert any(c.discrepancy.quantity == "CoM" and "FR_UPPER_LEG" in (c.discrepancy.source_link, c.discrepancy.image_link)
               for c in s_xz.causes)
    assert {c.discrepancy.quantity for c in s_xz.causes} == {"CoM", "rotational inertia"}
    assert result.line_of(s_xz) == link_line(path, "FR_UPPER_LEG")
    # Solo12's hind shoulders were recorded with a copied product of inertia: not news.
    assert all("SHOULDER" not in c.discrepancy.image_link for f in broken for c in f.causes)


def test_small_one_sided_edit_is_an_asymmetry_regression(tmp_path):
    root = urdf_root("anymal")
    mass = next(link for link in root.iter("link") if link.get("name") == "RH_THIGH").find("inertial/mass")
    mass.set("value", repr(float(mass.get("value")) * 1.001))
    result = check_robot(write(root, tmp_path / "anymal.urdf"), SPECS / "anymal.symmetry.yaml")
    assert not result.holds and {e.status for e in result.elements} == {"holds"}
    found = [f for f in result.errors if f.rule.name == "asymmetry-increased"]
    assert found and all("RH_THIGH mass" in f.message or "vs RH_THIGH" in f.message for f in found)
    assert all(f.target == ("link", "RH_THIGH") for f in found)
    assert re.search(r"RH_THIGH mass \S+ kg vs [LR][HF]_THIGH \S+ kg mapped \(0\.1% of its mass\)", found[0].message)


def test_edit_under_a_larger_recorded_difference_is_named(tmp_path):
    """Go1's calves are recorded with CoMs 2% apart: a 1% heavier foot (merged into the calf
    body) still shows, since the spec keeps every component of the pair, not only its worst."""
    recorded = spec("go1").element("s_xz").verification.link_residuals["RR_calf"]
    mass, com_y = (recorded[FINGERPRINT_COMPONENTS.index(c)] for c in ("mass", "com_y"))
    assert mass == 0.0 and com_y > 0.015
    root = urdf_root("go1")
    foot = next(link for link in root.iter("link") if link.get("name") == "RR_foot")
    foot.find("inertial/mass").set("value", repr(float(foot.find("inertial/mass").get("value")) * 1.01))
    result = check_robot(write(root, tmp_path / "go1.urdf"), SPECS / "go1.symmetry.yaml")
    (finding,) = result.errors
    assert finding.rule.name == "asymmetry-increased" and finding.target == ("link", "RR_foot")
    assert [c.discrepancy.quantity for c in finding.causes] == ["mass"]
    assert re.search(r"RR_foot mass \S+ kg vs RL_foot \S+ kg mapped \(1% of its mass\); fingerprint mass 1%, recorded 0%$", finding.message)


def test_symmetric_edit_keeps_the_symmetry(tmp_path):
    root = urdf_root("solo12")
    for link in root.iter("link"):
        if link.get("name").endswith("UPPER_LEG"):
            mass = link.find("inertial/mass")
            mass.set("value", repr(float(mass.get("value")) * 0.8))
    result = check_robot(write(root, tmp_path / "solo12.urdf"), SPECS / "solo12.symmetry.yaml")
    assert result.holds, [f.message for f in result.errors]
    assert "spec-outdated" in {f.rule.name for f in result.findings}


def test_flipped_axis_changes_the_joint_map(tmp_path):
    # Solo12's joints turn more than a full turn, so a flipped axis keeps the limits and only
    # the joint map changes (a knee with a one-sided range would leave its box: limits).
    root = urdf_root("solo12")
    joint = next(j for j in root.iter("joint") if j.get("name") == "FL_KFE")
    axis = joint.find("axis")
    axis.set("xyz", " ".join(repr(-float(x)) for x in axis.get("xyz").split()))
    path = write(root, tmp_path / "solo12.urdf")
    result = check_robot(path, SPECS / "solo12.symmetry.yaml")
    assert not result.holds and "changed" in {e.status for e in result.elements}
    finding = next(f for f in result.errors if f.rule.name == "joint-map-changed")
    assert "FL_KFE" in finding.message
    assert result.line_of(finding) is not None


def test_renamed_joint_is_a_joints_change(tmp_path):
    root = urdf_root("bolt")
    for element in root.iter("joint", "child", "parent"):
        if element.get("name") == "FL_KFE":
            element.set("name", "FL_KNEE")
    result = check_robot(write(root, tmp_path / "bolt.urdf"), SPECS / "bolt.symmetry.yaml")
    (finding,) = [f for f in result.errors if f.rule.name == "joints-changed"]
    assert "added FL_KNEE" in finding.message and "removed FL_KFE" in finding.message


def test_expect_group_and_min_order():
    assert check_robot("solo12", expect_group="C2xC2xC2").holds
    result = check_robot("solo12", expect_group="C2xC2", min_order=16)
    assert [f.rule.name for f in result.findings] == ["group-changed", "order-below-minimum"]
    assert "expected C2xC2" in result.findings[0].message and "16" in result.findings[1].message
    with pytest.raises(UsageError, match="nothing to check against"):
        check_robot("solo12")


def test_xacro_findings_point_at_the_xacro_source(tmp_path):
    text = unmirrored_solo12(tmp_path / "solo12.urdf").read_text()
    # solo12.urdf binds the xacro prefix to a Gazebo schema; bind it to xacro's
    text = re.sub(r'xmlns:xacro="[^"]*"', 'xmlns:xacro="http://www.ros.org/wiki/xacro"', text)
    text = re.sub(r"(<robot [^>]*>)", r'\1\n  <xacro:property name="upper_leg_mass" value="0.14853845"/>',
                  text, count=1)
    text = text.replace('<mass value="0.14853845"/>', '<mass value="${upper_leg_mass}"/>')
    path = tmp_path / "solo12.urdf.xacro"
    path.write_text(text)
    result = check_robot(path, SPECS / "solo12.symmetry.yaml")
    finding = next(f for f in result.errors if f.element == "s_xz")
    assert result.line_of(finding) == link_line(path, "FR_UPPER_LEG")
    assert result.path == str(path)


# --- CLI -------------------------------------------------------------------------------------


def invoke(*args, env=None):
    return runner.invoke(app, ["check", *map(str, args)], env=env)


def test_cli_exit_codes(tmp_path):
    ok = invoke("solo12", "--spec", SPECS / "solo12.symmetry.yaml")
    assert ok.exit_code == 0 and "holds" in ok.stdout and "1 hold, 0 broken" in ok.stdout
    bad = invoke(unmirrored_solo12(tmp_path / "solo12.urdf"), "--specs", SPECS)
    assert bad.exit_code == 1 and "BROKEN" in bad.stdout and "MORPHOID001" in bad.stdout
    assert "FR_UPPER_LEG" in bad.stdout
    for args, message in [
        (("solo12",), "nothing to check against"),
        (("solo12", "--spec", SPECS / "solo12.symmetry.yaml", "--specs", SPECS), "alternatives"),
        (("solo12", "--min-order", 2, "--format", "xml"), "unknown format"),
        ((tmp_path / "none" / "*.urdf", "--min-order", 2), "no file matches"),
        (("solo12", "--spec", tmp_path / "missing.yaml"), "no such spec file"),
        (("solo12", "--specs", tmp_path / "nowhere"), "not a folder"),
    ]:
        result = invoke(*args)
        assert result.exit_code == 2 and message in result.stderr, (args, result.stderr)
        assert result.stderr.count("\n") == 1 and "Traceback" not in result.stderr


def test_cli_checks_every_robot_even_when_one_has_no_spec(tmp_path):
    lone = tmp_path / "lonely.urdf"
    shutil.copy(bundled_robots()["bolt"].path, lone)
    result = invoke("solo12", lone, "anymal", "--specs", SPECS)
    assert result.exit_code == 2
    assert "no spec" in result.stderr and "lonely.symmetry.yaml" in result.stderr
    assert "2 hold, 0 broken, 1 could not be checked" in result.stdout


def _suggested_command(stderr: str) -> list[str]:
    (line,) = stderr.splitlines()
    assert "record one with: " in line, line
    return shlex.split(line.split("record one with: ", 1)[1])


def test_no_spec_hint_is_a_command_that_works(tmp_path, monkeypatch):
    """The suggested identify carries the robot options the check was given, and runs."""
    text = urdf_factory.biped().replace('<robot name="biped">',
                                        '<robot name="biped" xmlns:xacro="http://www.ros.org/wiki/xacro">', 1)
    (tmp_path / "legs.urdf.xacro").write_text(text.replace('<mass value="3.0"/>', '<mass value="$(arg pelvis_mass)"/>', 1))
    (tmp_path / "my specs").mkdir()
    monkeypatch.chdir(tmp_path)
    check = ("legs.urdf.xacro", "--specs", "my specs", "--xacro-arg", "pelvis_mass:=3.0", "--min-order", "2")
    result = invoke(*check)
    assert result.exit_code == 2
    command = _suggested_command(result.stderr)
    assert command[:3] == ["morphoid", "identify", "legs.urdf.xacro"] and "pelvis_mass:=3.0" in command
    assert runner.invoke(app, command[1:]).exit_code == 0
    assert invoke(*check).exit_code == 0


def test_no_spec_for_a_refused_description_gives_the_refusal_not_a_command(tmp_path):
    """identify refuses a physically impossible inertia: the check says so instead of suggesting it."""
    bad = urdf_factory.write(tmp_path, "bad", urdf_factory.biped(pelvis_ixy=1.0))
    result = invoke(bad, "--specs", tmp_path)
    assert result.exit_code == 2 and result.stderr.count("\n") == 1, result.stderr
    assert "record one with" not in result.stderr and "identify cannot record one" in result.stderr
    assert "pelvis" in result.stderr
    identify_run = runner.invoke(app, ["identify", str(bad), "-o", str(tmp_path / "bad.symmetry.yaml")])
    assert identify_run.exit_code == 2


@pytest.mark.slow
def test_cli_globs_pair_by_name(tmp_path, monkeypatch):
    (tmp_path / "urdf" / "legged").mkdir(parents=True)
    shutil.copy(bundled_robots()["solo12"].path, tmp_path / "urdf" / "legged" / "solo12.urdf")
    shutil.copy(bundled_robots()["bolt"].path, tmp_path / "urdf" / "bolt.urdf")
    monkeypatch.chdir(tmp_path)
    result = invoke("urdf/**/*.urdf", "--specs", SPECS, "--format", "json")
    assert result.exit_code == 0, result.stderr
    doc = json.loads(result.stdout)
    assert [r["file"] for r in doc["results"]] == ["urdf/bolt.urdf", "urdf/legged/solo12.urdf"]
    assert [Path(r["spec"]).name for r in doc["results"]] == ["bolt.symmetry.yaml", "solo12.symmetry.yaml"]


@pytest.mark.slow
def test_json_format(tmp_path):
    path = unmirrored_solo12(tmp_path / "solo12.urdf")
    result = invoke(path, "anymal", "--specs", SPECS, "--format", "json")
    assert result.exit_code == 1
    doc = json.loads(result.stdout)
    assert doc["exit_code"] == 1 and not doc["holds"] and doc["errors"] == []
    broken, fine = doc["results"]
    assert not broken["holds"] and fine["holds"] and fine["findings"] == []
    assert broken["expected"] == {"label": "C2xC2xC2", "order": 8}
    finding = next(f for f in broken["findings"] if f["element"] == "s_xz")
    assert finding["rule_id"] == "MORPHOID001" and finding["line"] == link_line(path, "FR_UPPER_LEG")
    assert finding["target"] == {"kind": "link", "name": "FR_UPPER_LEG"}
    assert {c["quantity"] for c in finding["causes"]} == {"CoM", "rotational inertia"}


@pytest.mark.slow
def test_github_format_annotations_and_step_summary(tmp_path):
    path = unmirrored_solo12(tmp_path / "solo12.urdf")
    summary = tmp_path / "summary.md"
    env = {"GITHUB_ACTIONS": "true", "GITHUB_STEP_SUMMARY": str(summary)}
    result = invoke(path, "--specs", SPECS, "--format", "github", env=env)
    assert result.exit_code == 1
    errors = [line for line in result.stdout.splitlines() if line.startswith("::error ")]
    line = link_line(path, "FR_UPPER_LEG")
    assert any(f"line={line},title=MORPHOID001 symmetry-broken (solo)::" in e for e in errors)
    assert all(re.match(r"::error file=[^,:]+(,line=\d+)?,title=[^:]+::\S", e) for e in errors)
    report = summary.read_text()
    assert report.startswith("## morphoid check") and report.count("MORPHOID001") == len(
        [e for e in errors if "MORPHOID001" in e])
    quiet = invoke(path, "--specs", SPECS, "--format", "github", env={"GITHUB_ACTIONS": ""})
    assert quiet.exit_code == 1 and summary.read_text() == report  # no summary outside Actions


def test_github_escapes_workflow_command_data():
    from morphoid.check.report import _escape_data, _escape_property

    assert _escape_data("50%\nnext") == "50%25%0Anext"
    assert _escape_property("a,b:c") == "a%2Cb%3Ac"


@pytest.mark.slow
def test_sarif_format(tmp_path):
    path = unmirrored_solo12(tmp_path / "solo12.urdf")
    out = tmp_path / "check.sarif"
    result = invoke(path, "--specs", SPECS, "--format", "sarif", "-o", out)
    assert result.exit_code == 1 and result.stdout == ""
    doc = json.loads(out.read_text())
    assert doc["version"] == "2.1.0" and doc["$schema"].endswith("sarif-2.1.0.json")
    (run,) = doc["runs"]
    rules = run["tool"]["driver"]["rules"]
    assert [r["id"] for r in rules] == [f"MORPHOID{k:03d}" for k in range(1, len(RULES) + 1)]
    assert [r["name"] for r in rules[:5]] == ["symmetry-broken", "group-changed", "joint-map-changed",
                                              "asymmetry-increased", "joints-changed"]
    assert run["invocations"][0]["executionSuccessful"] is True
    for item in run["results"]:
        assert rules[item["ruleIndex"]]["id"] == item["ruleId"]
        assert item["level"] in ("error", "warning", "note", "none") and item["message"]["text"]
        physical = item["locations"][0]["physicalLocation"]
        assert physical["artifactLocation"]["uri"].endswith("solo12.urdf")
        assert physical.get("region", {"startLine": 1})["startLine"] >= 1
    lines = {r["locations"][0]["physicalLocation"].get("region", {}).get("startLine")
             for r in run["results"] if r["ruleId"] == "MORPHOID001"}
    assert lines == {link_line(path, "FR_UPPER_LEG")}
    fingerprints = [r["partialFingerprints"]["morphoidFinding/v1"] for r in run["results"]]
    assert len(set(fingerprints)) == len(fingerprints)


@pytest.mark.slow
def test_junit_format(tmp_path):
    path = unmirrored_solo12(tmp_path / "solo12.urdf")
    result = invoke(path, "talos_full", "--specs", SPECS, "--format", "junit")
    assert result.exit_code == 1
    root = etree.fromstring(result.stdout.encode())
    assert root.tag == "testsuites"
    suites = root.findall("testsuite")
    assert len(suites) == 2
    solo, talos = suites
    assert int(solo.get("tests")) == 8 and int(solo.get("failures")) >= 6
    assert int(talos.get("failures")) == 0 and [c.get("name") for c in talos] == ["group", "s_xz"]
    failure = solo.find("testcase[@name='s_xz']/failure")
    assert failure.get("type") == "MORPHOID001" and "FR_UPPER_LEG" in failure.get("message")
    assert int(root.get("tests")) == 10 and int(root.get("failures")) == int(solo.get("failures"))


@pytest.mark.slow
def test_text_output_is_plain_when_piped_and_honours_force_color(tmp_path):
    path = unmirrored_solo12(tmp_path / "solo12.urdf")
    plain = invoke(path, "--specs", SPECS)
    assert "\x1b[" not in plain.stdout
    first = next(line for line in plain.stdout.splitlines() if "MORPHOID001" in line)
    assert "FR_UPPER_LEG" in first and "mapped" in first  # one finding, one line
    coloured = invoke(path, "--specs", SPECS, env={"FORCE_COLOR": "1"})
    assert "\x1b[" in coloured.stdout
    no_color = invoke(path, "--specs", SPECS, env={"FORCE_COLOR": "1", "NO_COLOR": "1"})
    assert "\x1b[3" not in no_color.stdout  # styles may stay, colours go
    out = tmp_path / "report.txt"
    written = invoke(path, "--specs", SPECS, "-o", out, env={"FORCE_COLOR": "1"})
    assert written.exit_code == 1 and written.stdout == ""
    assert "\x1b[" not in out.read_text() and "MORPHOID001" in out.read_text()


def test_bad_spec_is_an_input_error(tmp_path):
    broken = tmp_path / "solo12.symmetry.yaml"
    broken.write_text("schema_version: 1\ngroup: {}\n")
    result = invoke("solo12", "--spec", broken)
    assert result.exit_code == 2 and str(broken) in result.stderr
    with pytest.raises(SpecError):
        check_robot("solo12", broken)


# --- CI integration --------------------------------------------------------------------------


def readme_check_command() -> str:
    text = (ROOT / "README.md").read_text()
    section = text.split("## CI check", 1)[1]
    workflow = re.search(r"```yaml\n(.*?)```", section, re.S).group(1)
    steps = yaml.safe_load(workflow)["jobs"]["symmetry"]["steps"]
    (command,) = [s["run"] for s in steps if "run" in s and s["run"].startswith("morphoid check")]
    return command


@pytest.mark.slow
def test_readme_workflow_command_runs(tmp_path):
    command = shlex.split(readme_check_command())
    (tmp_path / "urdf" / "quadrupeds").mkdir(parents=True)
    shutil.copy(bundled_robots()["solo12"].path, tmp_path / "urdf" / "quadrupeds" / "solo12.urdf")
    shutil.copy(bundled_robots()["bolt"].path, tmp_path / "urdf" / "bolt.urdf")
    spec_dir = tmp_path / command[command.index("--specs") + 1]
    spec_dir.mkdir()
    for name in ("solo12", "bolt"):  # a spec is its YAML and the NPZ it references, committed together
        shutil.copy(SPECS / f"{name}.symmetry.yaml", spec_dir)
        shutil.copy(SPECS / f"{name}.symmetry.npz", spec_dir)
    exe = shutil.which("morphoid", path=os.pathsep.join([str(Path(sys.executable).parent),
                                                         os.environ.get("PATH", "")]))
    assert exe, "the morphoid entry point is not installed (pip install -e .)"
    summary = tmp_path / "summary.md"
    env = {**os.environ, "GITHUB_ACTIONS": "true", "GITHUB_STEP_SUMMARY": str(summary)}
    done = subprocess.run([exe, *command[1:]], cwd=tmp_path, env=env, capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "2 descriptions checked: 2 hold, 0 broken" in done.stdout and "holds" in summary.read_text()
    unmirrored_solo12(tmp_path / "urdf" / "quadrupeds" / "solo12.urdf")
    done = subprocess.run([exe, *command[1:]], cwd=tmp_path, env=env, capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 1, done.stdout + done.stderr
    line = link_line(tmp_path / "urdf" / "quadrupeds" / "solo12.urdf", "FR_UPPER_LEG")
    assert f"::error file=urdf/quadrupeds/solo12.urdf,line={line}," in done.stdout


def test_pre_commit_hook_definition(monkeypatch):
    (hook,) = yaml.safe_load((ROOT / ".pre-commit-hooks.yaml").read_text())
    assert hook["id"] == "morphoid-check" and hook["entry"] == "morphoid check"
    assert hook["language"] == "python"
    pattern = re.compile(hook["files"])
    assert all(pattern.search(f) for f in ("robot.urdf", "urdf/leg.xacro", "a/b.urdf.xacro"))
    assert not any(pattern.search(f) for f in ("robot.urdf.bak", "README.md", "robot.yaml"))
    monkeypatch.chdir(ROOT)  # the hook's default spec folder is this repository's robot_specs/
    result = invoke(*hook.get("args", []), "solo12")
    assert result.exit_code == 0, result.stderr


@pytest.mark.slow
def test_every_format_is_a_library_call_the_cli_writes_unchanged(tmp_path):
    """A Python caller gets each REPORTERS format from render(); --format offers exactly those."""
    import dataclasses

    from morphoid.check.report import REPORTERS, exit_code, render

    path = unmirrored_solo12(tmp_path / "solo12.urdf")
    expected = SPECS / "solo12.symmetry.yaml"
    result = dataclasses.replace(check_robot(path, SymmetryGroup.load(expected)), spec=str(expected))
    assert exit_code([result], []) == 1 and exit_code([result], [("x", "unreadable")]) == 2
    assert list(REPORTERS) == ["text", "json", "github", "sarif", "junit"]
    for fmt in REPORTERS:
        out = tmp_path / f"report.{fmt}"
        cli = invoke(path, "--spec", expected, "--format", fmt, "-o", out, env={"GITHUB_ACTIONS": ""})
        assert cli.exit_code == 1, (fmt, cli.stderr)
        assert out.read_text() == render(fmt, [result]), fmt
    assert "BROKEN solo" in render("text", [result]) and "\x1b[" not in render("text", [result])
    with pytest.raises(UsageError, match="formats: text, json, github, sarif, junit"):
        render("xml", [result])


def test_an_unreadable_description_is_named_once_in_the_text_report(tmp_path):
    broken = tmp_path / "robot.urdf"
    broken.write_text("<robot name='r'><link name='a'></robot>")
    result = CliRunner().invoke(app, ["check", str(broken), "--min-order", "2"])
    line = next(x for x in result.output.splitlines() if x.startswith("ERROR "))
    assert line.count(str(broken)) == 1, line
