"""The joint map chosen among kinematically equivalent ones (issue 23).

Each robot is written so that the true joint map of its symmetry is known by construction
(tests/jointmap_factory.py), and its description invites a wrong but kinematically equivalent one
(frames turned by pi, bodies symmetric about an axis). Oracles, none of them morphoid's own code:

- pinocchio's FK at g.q (the action from its documented definition, tests/oracles.py): every body's
  world CoM and rotational inertia are R applied to those of its source body at q;
- pinocchio's CRBA: M(g.q) = rho M(q) rho^T;
- the image of the joint-limit box under the chosen map, computed here: inside the box.
"""

from __future__ import annotations

from dataclasses import replace

import jointmap_factory as f
import numpy as np
import pinocchio as pin
import pytest
import urdf_factory as uf
from oracles import act_q, random_q, velocity_rep
from urdf_factory import box_inertia

from morphoid import identify
from morphoid.symmetry.acceptance import ACCEPTANCE_TESTS

EXACT = 1e-9
M = f.MIRROR


def _bodies(model, data, q):
    """World CoM and world rotational inertia of every body (pinocchio FK)."""
    pin.forwardKinematics(model, data, q)
    out = []
    for k in range(1, model.njoints):
        X = data.oMi[k]
        inertia = model.inertias[k]
        out.append((X.act(inertia.lever), X.rotation @ inertia.inertia @ X.rotation.T, inertia.mass))
    return out


def assert_exact_symmetry(group, name: str, n_samples: int = 6) -> None:
    """FK and CRBA oracles at fresh configurations for element ``name`` of ``group``."""
    robot = group.pinocchio_robot
    model, data = robot.model, robot.model.createData()
    element = group.element(name)
    floating = robot.floating_base
    rng = np.random.default_rng(7)
    offset = 1 if floating else 0
    for _ in range(n_samples):
        q = random_q(model, floating, rng)
        gq = act_q(model, floating, element, q)
        src, img = _bodies(model, data, q), _bodies(model, data, gq)
        perm = element.action.perm
        for i, (com, inertia, mass) in enumerate(img[offset:]):
            s_com, s_inertia, s_mass = src[offset + int(perm[i])]
            assert mass == pytest.approx(s_mass)
            assert np.allclose(com, element.R @ s_com, atol=1e-9)
            assert np.allclose(inertia, element.R @ s_inertia @ element.R.T, atol=1e-9)
        rho = velocity_rep(model, floating, element)
        M_q = pin.crba(model, data, q)
        M_gq = pin.crba(model, data, gq)
        M_q, M_gq = np.triu(M_q) + np.triu(M_q, 1).T, np.triu(M_gq) + np.triu(M_gq, 1).T
        assert np.allclose(M_gq, rho @ M_q @ rho.T, atol=1e-9)


def image_leaves_box(group, name: str) -> float:
    """How far [rad | m] the image of the limit box leaves it (angles compared modulo 2 pi)."""
    robot = group.pinocchio_robot
    element = group.element(name)
    worst = 0.0
    for i, joint in enumerate(robot.joints):
        src = robot.joints[int(element.action.perm[i])]
        if joint.type == "continuous":
            continue
        s, o = element.action.sign[i], element.action.offset[i]
        lo, hi = sorted((s * src.lower + o, s * src.upper + o))
        if joint.type != "prismatic":
            k = np.round((joint.lower - lo) / (2 * np.pi))
            lo, hi = lo + 2 * np.pi * k, hi + 2 * np.pi * k
        worst = max(worst, joint.lower - lo, hi - joint.upper)
    return float(worst)


def _framed(left, names, axis=(0, 1, 0)):
    """Left parts ``names`` in an arbitrary frame; their mirror images turned by pi about ``axis``.

    The right frames are the mirrored left ones turned by a half turn about the joint axis, which no
    flip of frame axes undoes: the frames alone suggest offset pi.
    """
    W = f.turn((1, 0, 0), 0.5)
    left = [replace(p, frame=W) if p.name in names else p for p in left]
    turned = {p.name.replace("left", "right"): f.turn(axis, np.pi) @ M @ W @ M for p in left if p.name in names}
    return left, f.mirrored(left, frames=turned)


def _twisted(parts, names, axis):
    """Parts ``names`` with their bodies turned by a half turn about ``axis`` through the joint."""
    T = f.turn(axis, np.pi)
    return [replace(p, com=tuple(T @ np.array(p.com)), inertia=T @ f._inertia(p) @ T.T) if p.name in names else p
            for p in parts]


def _write(tmp_path, name, chains, **kw):
    path = tmp_path / f"{name}.urdf"
    path.write_text(f.robot_text(name, chains, base_com=(0.08, 0.0, 0.05), **kw))
    return path


@pytest.fixture(scope="module")
def wrist_group(tmp_path_factory):
    left, right = _framed(f.wrist_arm("left", 1.0), {"left_wrist_roll"})
    return identify(_write(tmp_path_factory.mktemp("wrist"), "wrist", [left, right]), samples=32)


def test_a_wrist_roll_at_a_chain_end_takes_the_offset_that_keeps_its_range(wrist_group):
    # The right wrist frame is the mirrored left one turned by pi about the forearm; the hand is
    # symmetric about it, so offsets 0 and pi move every body alike and only the limits (an
    # asymmetric [-1.2, 2.6]) tell them apart. Before: offset pi, the mirror rejected, C1.
    g = wrist_group
    assert g.label == "C2" and [e.name for e in g.elements] == ["e", "s_xz"]
    assert g.element("s_xz").status == "exact"
    assert image_leaves_box(g, "s_xz") <= 1e-12
    assert_exact_symmetry(g, "s_xz")


def test_a_shoulder_pitch_roll_yaw_keeps_the_limits_over_a_half_turn_of_its_links(tmp_path):
    # Valkyrie: R_y(p + pi) R_x(r) R_y(y + pi) = R_y(p) R_x(-r) R_y(y). The right shoulder links are
    # the mirrored left ones turned by pi about the arm, so the pi form moves the masses exactly
    # and the offset-0 form only approximately; the pi form takes the pitch range [-2.85, 2.0] to
    # [0.29, 5.14]. Limits rank first: offsets 0, the mirror approximate (before: C1).
    left = f.shoulder_arm("left", 1.0)
    left = [replace(p, com=(p.com[0], p.com[1], 0.01)) if "pitch" in p.name or "roll" in p.name else p
            for p in left]
    right = _twisted(f.mirrored(left), {"right_shoulder_pitch", "right_shoulder_roll"}, (0, 1, 0))
    g = identify(_write(tmp_path, "valk", [left, right]), samples=32)
    s = g.element("s_xz")
    assert s.status == "approximate"
    assert np.array_equal(s.action.offset, np.zeros(8)) and (s.action.sign == 1).all()
    assert image_leaves_box(g, "s_xz") <= 1e-12
    loose = identify(_write(tmp_path, "valk", [left, right]), samples=32, ignore_limits=True)
    assert loose.element("s_xz").status == "approximate"  # the same choice: limits rank first


def _robot(tmp_path, name, chains, **kw):
    path = tmp_path / f"{name}.urdf"
    path.write_text(f.robot_text(name, chains, **kw))
    return identify(path, samples=32)


def test_fingers_on_one_rail_are_swapped_not_paired_with_themselves(tmp_path):
    # Two prismatic fingers on one rail (one line, opposite axes), their CoMs at one point of it:
    # the subtrees cannot tell the pairings apart. Paired with itself a finger's stroke [0, 0.04]
    # maps onto [-0.04, 0]; swapped it maps onto its sibling's. Before: C1.
    box = box_inertia(0.1, 0.02, 0.01, 0.05)
    fingers = [[f.Part("left_finger", "prismatic", (0.1, 0.0, 0.0), (0, 1, 0), (0.0, 0.04), 0.1, (0.02, 0, 0), box)],
               [f.Part("right_finger", "prismatic", (0.1, 0.0, 0.0), (0, -1, 0), (0.0, 0.04), 0.1, (0.02, 0, 0), box)]]
    g = _robot(tmp_path, "gripper", fingers, base_com=(0.02, 0.0, 0.01), base_box=(0.1, 0.2, 0.05))
    assert "s_xz" in g.names
    s = g.element("s_xz")
    assert list(s.action.perm) == [1, 0] and list(s.action.sign) == [1, 1]
    assert image_leaves_box(g, "s_xz") <= 1e-12
    assert_exact_symmetry(g, "s_xz")
    assert list(g.element("e").action.perm) == [0, 1]


def test_wheels_on_one_axle_are_swapped(tmp_path):
    # Both wheel joints at the axle's centre, their inertials there too (a common way of writing
    # them): nothing but the mirror's pairing differs. Swapped, not each paired with itself.
    box = box_inertia(0.5, 0.1, 0.03, 0.1)
    wheels = [[f.Part(f"{side}_wheel", "continuous", (0.0, 0.0, 0.0), (0, 1, 0), (0, 0), 0.5, (0, 0, 0), box)]
              for side in ("left", "right")]
    g = _robot(tmp_path, "wheels", wheels, base_com=(0.05, 0.0, 0.05), base_box=(0.4, 0.3, 0.1))
    s = g.element("s_xz")
    assert list(s.action.perm) == [1, 0]
    assert list(g.element("e").action.perm) == [0, 1]
    assert_exact_symmetry(g, "s_xz")


def test_an_offset_is_stored_in_the_joint_range(tmp_path):
    # A turntable (axis z, limited to [0, 5.9]) between two mirrored arms, its own arm's joint 10 deg
    # off the mirror plane: the mirror turns the table by -20 deg (-0.349 rad, sign -1), which maps
    # the range [0, 5.9] onto [0.034, 5.934] only a turn up; the offset is stored as that
    # representative, 5.934 (before: -0.349, sending the range to negative angles).
    a = np.deg2rad(10.0)
    radial = np.array([np.cos(a), np.sin(a), 0.0])
    parts = [f.Part("turntable", "revolute", (0.0, 0.0, 0.1), (0, 0, 1), (0.0, 5.9), 1.0, (0, 0, 0.02),
                    box_inertia(1.0, 0.3, 0.3, 0.02)),
             f.Part("arm", "revolute", tuple(0.1 * radial), (0, 0, 1), (-1.0, 1.0), 0.2,
                    tuple(0.05 * radial), box_inertia(0.2, 0.05, 0.05, 0.05), frame=f.turn((0, 0, 1), a))]
    arm = f.wrist_arm("left", 1.0)
    g = _robot(tmp_path, "turntable", [parts, arm, f.mirrored(arm)], base_com=(0.08, 0.0, 0.02))
    s = g.element("s_xz")
    k = g.robot.joint_names.index("turntable")
    assert s.action.sign[k] == -1 and np.isclose(s.action.offset[k], 2 * np.pi - 2 * a)
    assert image_leaves_box(g, "s_xz") <= 0.04
    assert_exact_symmetry(g, "s_xz")


def _box_residual(group, name: str) -> float:
    """The largest fraction of a joint's range by which the image box leaves it (computed here)."""
    robot = group.pinocchio_robot
    spans = np.array([j.upper - j.lower for j in robot.joints])
    leaves = []
    for i, joint in enumerate(robot.joints):
        src = robot.joints[int(group.element(name).action.perm[i])]
        s, o = group.element(name).action.sign[i], group.element(name).action.offset[i]
        lo, hi = sorted((s * src.lower + o, s * src.upper + o))
        leaves.append(max(joint.lower - lo, hi - joint.upper, 0.0) / spans[i])
    return float(max(leaves))


def test_a_limit_sliver_is_approximate_and_a_large_difference_broken(tmp_path):
    # The right knee's range ends at 1.936 where the left one ends at 2: 1.6% of the range, as two
    # hip ranges of a Menagerie quadruped (2.24363 and 2.29511). Before: the mirror rejected.
    sliver = identify(uf.write(tmp_path, "sliver", uf.biped(right_knee_limit=(-2.0, 1.936))), samples=32)
    s = sliver.element("s_xz")
    assert s.status == "approximate" and s.verification.limits_status == "approximate"
    assert s.verification.limit_mismatch == pytest.approx(_box_residual(sliver, "s_xz")) == pytest.approx(0.064 / 3.936)
    assert max(s.verification.residuals[t] for t in ACCEPTANCE_TESTS) < EXACT  # only the limits differ
    wide = identify(uf.write(tmp_path, "wide", uf.biped(right_knee_limit=(-2.0, 1.5))), samples=32)
    assert "s_xz" not in wide.names
    assert next(r for r in wide.rejected if r.name == "s_xz").stage == "limits"
    kept = identify(uf.write(tmp_path, "wide", uf.biped(right_knee_limit=(-2.0, 1.5))), samples=32,
                    ignore_limits=True)
    assert kept.element("s_xz").status == "exact"  # --ignore-limits: the dynamics' status
    assert kept.element("s_xz").verification.limits_status == "broken"


def test_a_robot_without_masses_says_nothing_dynamic_was_verified(tmp_path):
    # A pinocchio model without inertias (validation refuses such a file; a model is taken as is):
    # every residual is zero by construction, so the group is kinematic only and says why.
    import re

    text = re.sub(r"<inertial>.*?</inertial>", "", uf.biped())
    model = pin.buildModelFromXML(text, pin.JointModelFreeFlyer())
    g = identify(model, samples=8)
    assert g.kinematic_only and "s_xz" in g.names
    assert any("nothing dynamic was verified" in w for w in g.warnings)


def test_a_placeholder_root_mass_hints_at_a_fixed_base(tmp_path):
    from typer.testing import CliRunner

    from morphoid.cli.app import app

    path = uf.write(tmp_path, "heavy", uf.biped().replace('<mass value="3.0"/>', '<mass value="1000.0"/>', 1))
    g = identify(path, samples=8)
    assert any("fixed_base=True" in w and "1000 kg" in w for w in g.warnings)
    out = CliRunner().invoke(app, ["identify", str(path), "--samples", "8", "-o", str(tmp_path / "h.yaml")])
    assert out.exit_code == 0 and "--fixed-base" in out.output and "fixed_base=True" not in out.output
    assert not any("fixed_base" in w for w in identify(uf.write(tmp_path, "light", uf.biped()), samples=8).warnings)


def test_the_same_warning_for_several_joints_is_one_line():
    from morphoid.symmetry.identify import grouped_warnings

    same = 'cannot move; treated as fixed at 0 rad (write type="fixed" to silence this)'
    out = grouped_warnings((f'joint "a": {same}', "other", f'joint "b": {same}', 'joint "c": else'))
    assert out == (f"2 joints (a, b): {same}", "other", 'joint "c": else')


def _mjcf(tmp_path, name, chains, **kw):
    from mjcf_factory import urdf_to_mjcf

    path = tmp_path / f"{name}.xml"
    path.write_text(urdf_to_mjcf(f.robot_text(name, chains, **kw), body_quat=True))
    return identify(path, samples=16)


def _maps(group):
    return [(e.name, e.status, list(e.action.perm), list(e.action.sign), [round(float(o), 9) for o in e.action.offset])
            for e in group.elements]


@pytest.mark.parametrize("arm", [f.wrist_arm, f.shoulder_arm])
def test_mjcf_twins_with_rotated_body_frames_have_the_same_group_and_maps(tmp_path, arm):
    # The same robot written twice in MJCF: world-aligned bodies, and every body in a random frame
    # (a CAD export's quaternions), compensated in its joint axis, inertial and children. The
    # chain ends' offsets then come from the bodies' principal axes, not from frames that cannot
    # agree. Before: the wrist roll at 0.241 rad, the shoulder arm C1.
    left = arm("left", 1.0)
    chains = [left, f.mirrored(left)]
    plain = _mjcf(tmp_path, "plain", chains, base_com=(0.08, 0.0, 0.05))
    framed = _mjcf(tmp_path, "framed", f.with_frames(chains, np.random.default_rng(3)), base_com=(0.08, 0.0, 0.05))
    assert framed.label == plain.label == "C2"
    assert _maps(framed) == _maps(plain)
    assert_exact_symmetry(framed, "s_xz")


def test_a_quadruped_with_legs_at_45_degrees_is_c4v_exact_in_any_body_frames(tmp_path):
    g = _mjcf(tmp_path, "ant", f.with_frames(f.diagonal_quadruped(), np.random.default_rng(5)),
              base_mass=1.0, base_com=(0.0, 0.0, 0.1), base_box=(0.25, 0.25, 0.1))
    assert g.point_group == "C4v" and g.order == 8
    for e in g.elements:
        assert e.status == "exact"
        assert_exact_symmetry(g, e.name, n_samples=2)


# --- rounding in the description (issue 23 item 4) ---------------------------------------------


def _urdf_inertial(m, diag, xyz=(0, 0, 0)) -> str:
    ixx, iyy, izz = diag
    return (f'<inertial><origin xyz="{xyz[0]} {xyz[1]} {xyz[2]}"/><mass value="{m}"/>'
            f'<inertia ixx="{ixx}" iyy="{iyy}" izz="{izz}" ixy="0" ixz="0" iyz="0"/></inertial>')


def _wheelbot(roll: str) -> str:
    """Two wheels on one axle whose joint frames are turned by ``roll`` about x (axle = local z),
    as ROS descriptions write them; a caster off the axle breaks every symmetry but s_xz."""
    s = f'<robot name="wheelbot"><link name="base">{_urdf_inertial(4.0, (0.05, 0.07, 0.1), (0.05, 0, 0.05))}</link>'
    for side, y in (("left", 0.18), ("right", -0.18)):
        s += (f'<joint name="{side}_wheel_joint" type="continuous"><parent link="base"/>'
              f'<child link="{side}_wheel"/><origin xyz="0 {y} 0" rpy="{roll} 0 0"/><axis xyz="0 0 1"/></joint>'
              f'<link name="{side}_wheel">{_urdf_inertial(0.5, (0.002, 0.002, 0.003))}</link>')
    s += ('<joint name="caster_joint" type="fixed"><parent link="base"/><child link="caster"/>'
          f'<origin xyz="0.2 0 -0.05"/></joint><link name="caster">{_urdf_inertial(0.1, (1e-4, 1e-4, 1e-4))}</link>')
    return s + "</robot>"


def _arm(yaw: str) -> str:
    """A fixed-base arm in the xz-plane whose first joint's frame is turned by ``yaw`` about z."""
    limit = '<limit lower="-2" upper="2" effort="1" velocity="1"/>'
    return ('<robot name="arm"><link name="world"/><joint name="fix" type="fixed"><parent link="world"/>'
            f'<child link="base"/></joint><link name="base">{_urdf_inertial(3.0, (0.02, 0.02, 0.03), (0, 0, 0.05))}</link>'
            '<joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>'
            f'<origin xyz="0 0 0.1" rpy="0 0 {yaw}"/><axis xyz="0 0 1"/>{limit.replace("-2", "-3").replace("2", "3")}</joint>'
            f'<link name="l1">{_urdf_inertial(1.0, (0.01, 0.01, 0.005), (0, 0, 0.1))}</link>'
            '<joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.2"/>'
            f'<axis xyz="0 1 0"/>{limit}</joint><link name="l2">{_urdf_inertial(0.8, (0.001, 0.01, 0.01), (0.15, 0, 0))}</link>'
            '<joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/><origin xyz="0.3 0 0"/>'
            f'<axis xyz="0 1 0"/>{limit}</joint><link name="l3">{_urdf_inertial(0.5, (5e-4, 5e-3, 5e-3), (0.1, 0, 0))}</link>'
            "</robot>")


def _action(element):
    return list(element.action.perm), list(element.action.sign), [round(float(o), 9) for o in element.action.offset]


@pytest.mark.parametrize("roll", ["-1.57", "-1.5708", "-1.571"])
def test_a_wheel_rpy_written_to_a_few_digits_keeps_the_exact_mirror(tmp_path, roll):
    # rpy="-1.57" is 0.8 mrad off -pi/2: before, the tool fitted a mirror tilted by 1.6 mrad that
    # paired each wheel with itself and turned gravity. The exact twin is the oracle.
    exact_path, rounded_path = tmp_path / "exact.urdf", tmp_path / "rounded.urdf"
    exact_path.write_text(_wheelbot(repr(-np.pi / 2)))
    rounded_path.write_text(_wheelbot(roll))
    exact, rounded = identify(exact_path, samples=32), identify(rounded_path, samples=32)
    assert exact.names == rounded.names == ["e", "s_xz"]
    s = rounded.element("s_xz")
    assert np.array_equal(s.R, np.diag([1.0, -1.0, 1.0]))  # snapped to the exact isometry
    assert s.keeps_gravity and s.status == "approximate"
    assert _action(s) == _action(exact.element("s_xz"))
    assert list(s.action.perm) == [1, 0]  # the wheels swap
    assert_exact_symmetry(exact, "s_xz")  # the map is the exact twin's exact symmetry (FK, CRBA)


@pytest.mark.parametrize("yaw", ["3.14", "3.1416", "-3.1416"])
def test_an_arm_base_rpy_written_to_a_few_digits_keeps_its_mirror_and_rotation(tmp_path, yaw):
    # rpy="0 0 3.1416" on the first joint: the arm's plane mirror and its rotation about the first
    # joint must survive the rounding, as in the exact twin.
    exact_path, rounded_path = tmp_path / "exact.urdf", tmp_path / "rounded.urdf"
    exact_path.write_text(_arm(repr(np.pi)))
    rounded_path.write_text(_arm(yaw))
    exact = identify(exact_path, samples=32)
    rounded = identify(rounded_path, samples=32)
    assert exact.names == rounded.names == ["e", "s_xz"]
    assert np.array_equal(rounded.element("s_xz").R, np.diag([1.0, -1.0, 1.0]))
    assert rounded.element("s_xz").status == "approximate"
    perm, sign, _ = _action(rounded.element("s_xz"))
    assert (perm, sign) == _action(exact.element("s_xz"))[:2]
    assert exact.continuous is not None and rounded.continuous is not None
    assert np.allclose(rounded.continuous.axis, exact.continuous.axis, atol=1e-12)
    assert_exact_symmetry(exact, "s_xz")
