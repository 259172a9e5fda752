"""Identification on synthetic robots whose symmetry group is known by construction."""

import numpy as np
import pytest
import urdf_factory as factory

from morphoid import identify

EXACT = 1e-9


def _group(tmp_path, name, text, **kw):
    return identify(factory.write(tmp_path, name, text), samples=64, **kw)


def test_chiral_tripod_is_c3(tmp_path):
    # Three identical legs every 120 deg on a disc (I_xx = I_yy: degenerate principal moments),
    # each leg chiral (thigh CoM off its own plane): the 120 deg rotations are symmetries, the
    # reflections are not, and the lifted base CoM rules out the up/down reflection.
    g = _group(tmp_path, "c3", factory.star(3, chiral=0.02))
    assert (g.label, g.order, g.point_group) == ("C3", 3, "C3")
    assert sorted(g.names) == ["e", "r120_z", "r240_z"]
    assert all(e.status == "exact" for e in g.elements)
    rotation = g.element("r120_z")
    assert np.allclose(rotation.R @ [1, 0, 0], [-0.5, np.sqrt(3) / 2, 0])
    # Legs are permuted cyclically, never reflected: every hip keeps its sign.
    assert sorted(rotation.action.perm[[0, 3, 6]].tolist()) == [0, 3, 6]
    assert all(s == 1 for s in rotation.action.sign)
    reflections = [r for r in g.rejected if r.name.startswith("s_") and r.name != "s_xy"]
    assert reflections and all(r.stage == "dynamics" for r in reflections)
    # the up/down mirror turns the thighs by pi, outside their [-2, 2] rad range
    assert next(r for r in g.rejected if r.name == "s_xy").stage == "limits"
    assert any("thigh" in d.source_link for r in reflections for d in r.discrepancies)


def test_mirror_symmetric_tripod_is_d3(tmp_path):
    # The same tripod with legs that are their own mirror image: three vertical mirror planes,
    # one through each leg, join the rotations: C3v, abstractly the dihedral group of order 6.
    g = _group(tmp_path, "d3", factory.star(3))
    assert (g.label, g.order, g.point_group) == ("D3", 6, "C3v")
    mirrors = [e for e in g.elements if e.name.startswith("s_")]
    assert len(mirrors) == 3
    for m in mirrors:  # a mirror through a leg flips the sign of its hip (a z rotation axis)
        assert np.isclose(np.linalg.det(m.R), -1)
        assert -1 in m.action.sign


@pytest.mark.slow
@pytest.mark.parametrize("chiral, label, order, point_group", [(0.02, "C4", 4, "C4"), (0.0, "D4", 8, "C4v")])
def test_four_fold_star(tmp_path, chiral, label, order, point_group):
    g = _group(tmp_path, f"star4_{chiral}", factory.star(4, chiral=chiral))
    assert (g.label, g.order, g.point_group) == (label, order, point_group)
    assert all(e.status == "exact" for e in g.elements)


def test_biped_has_the_sagittal_reflection(tmp_path):
    g = _group(tmp_path, "biped", factory.biped())
    assert (g.label, g.order, g.point_group) == ("C2", 2, "Cs")
    s = g.element("s_xz")
    assert s.status == "exact" and s.verification.preserves_gravity
    names = g.robot.joint_names
    left, right = names.index("left_hip"), names.index("right_hip")
    assert s.action.perm[left] == right and s.action.perm[right] == left
    # hip yaw (z axis, a pseudo-vector) flips under a reflection through xz; pitch (y) does not
    assert s.action.sign[left] == -1
    assert s.action.sign[names.index("left_knee")] == 1


def test_biped_with_a_heavier_foot_is_trivial_and_names_the_foot(tmp_path):
    # The left foot is fixed to the shin, so pinocchio merges it: the diagnosis must still name
    # the URDF link, not the merged body.
    g = _group(tmp_path, "heavy", factory.biped(heavy_foot=1.3))
    assert (g.label, g.order) == ("C1", 1)
    sagittal = next(r for r in g.rejected if r.name == "s_xz")
    assert sagittal.stage == "dynamics"
    assert {d.source_link for d in sagittal.discrepancies[:2]} | {d.image_link for d in sagittal.discrepancies[:2]} >= {"left_foot"}


def test_unmirrored_thigh_breaks_the_mirror_and_is_diagnosed(tmp_path):
    # A 1.5 cm copied thigh CoM makes the linear momentum of the hip-yaw columns 7% wrong:
    # rejected at --tol 2e-2, and the thigh's CoM is measured as the whole residual.
    g = _group(tmp_path, "unmirrored", factory.biped(unmirrored_thigh=True), tol=2e-2)
    assert "s_xz" not in g.names
    sagittal = next(r for r in g.rejected if r.name == "s_xz")
    worst = sagittal.discrepancies[0]
    assert worst.quantity == "CoM" and "thigh" in worst.source_link and worst.relative > 0.2
    assert worst.contribution > 0.4 and worst.test == max(
        ("mass_matrix_js", "momentum_linear", "momentum_angular", "composite_inertia", "gravity_torque", "com"),
        key=lambda t: sagittal.residuals[t])
    # Copies (not mirror images) of a leg are related by a rotation: a 180 deg turn about z,
    # realised with the hip-yaw offset pi, is an exact symmetry of the dynamics, but it turns the
    # hips by pi, outside their [-2, 2] rad range: left out, named, and kept by --ignore-limits.
    turn = next(r for r in g.rejected if r.name == "r180_z")
    assert turn.stage == "limits" and "left_hip by 3.14" in turn.reason
    assert max(turn.residuals[t] for t in turn.residuals if t != "parameters") < 1e-9
    kept = _group(tmp_path, "unmirrored_all", factory.biped(unmirrored_thigh=True), tol=2e-2, ignore_limits=True)
    turn = kept.element("r180_z")
    assert turn.status == "exact" and not turn.verification.feasible_limits
    assert np.allclose(np.abs(turn.action.offset[[0, 3]]), np.pi)


def test_asymmetric_robot_has_only_the_identity(tmp_path):
    g = _group(tmp_path, "asym", factory.asymmetric())
    assert (g.label, g.order, g.point_group, g.names) == ("C1", 1, "C1", ["e"])
    assert g.generators == ()


def test_kinematic_only_accepts_the_broken_mirror(tmp_path):
    g = _group(tmp_path, "heavy_k", factory.biped(heavy_foot=1.3), kinematic_only=True)
    assert "s_xz" in g.names
    assert g.element("s_xz").status == "broken"
    assert g.element("s_xz").verification.worst > 0.02


def test_prismatic_and_continuous_joints(tmp_path):
    g = _group(tmp_path, "sliders", factory.slider_pair())
    assert "s_xz" in g.names and g.element("s_xz").status == "exact"
    names = g.robot.joint_names
    mirror = g.element("s_xz")
    left, right = names.index("left_slide"), names.index("right_slide")
    assert mirror.action.perm[left] == right
    # the slider axes (+y and -y) are images of each other: a mirrored outward slide is an outward
    # slide, so the sign is +1; the wheel axes (+y on both sides, pseudo-vectors) give -1 * -1 = +1
    assert mirror.action.sign[left] == 1
    wheel = names.index("left_wheel")
    assert mirror.action.sign[wheel] == 1
    assert dict((n, t) for n, t, *_ in g.robot.joints)["left_wheel"] == "continuous"
    assert [nq for n, t, nq, nv in g.robot.joints if n == "left_wheel"] == [2]


def test_world_root_is_detected_as_fixed_base(tmp_path):
    floating = _group(tmp_path, "biped_free", factory.biped())
    fixed = _group(tmp_path, "biped_world", factory.on_world(factory.biped()))
    assert floating.robot.base == "floating" and fixed.robot.base == "fixed"
    assert fixed.names == floating.names == ["e", "s_xz"]
    forced = identify(factory.write(tmp_path, "biped_forced", factory.biped()), fixed_base=True, samples=32)
    assert forced.robot.base == "fixed"


def test_identify_takes_a_pinocchio_model(tmp_path):
    import pinocchio as pin

    model = pin.buildModelFromXML(factory.star(3, chiral=0.02), pin.JointModelFreeFlyer())
    g = identify(model, samples=32)
    assert (g.label, g.order) == ("C3", 3)


def test_continuous_joint_never_pairs_with_a_revolute_one(tmp_path):
    # (cos, sin) coordinates cannot be swapped with one angle: the mirror is a kinematic mismatch
    text = factory.slider_pair().replace('<joint name="right_wheel" type="continuous">',
                                         '<joint name="right_wheel" type="revolute">')
    text = text.replace('<axis xyz="0 1 0"/></joint>\n<link name="right_wheel_link">',
                        '<axis xyz="0 1 0"/><limit lower="-3.14" upper="3.14" effort="1" velocity="1"/></joint>\n'
                        '<link name="right_wheel_link">')
    g = _group(tmp_path, "mixed", text)
    mirror = next(r for r in g.rejected if r.name == "s_xz")
    assert mirror.stage == "kinematics" and "continuous joint left_wheel maps onto revolute joint" in mirror.reason


def test_limits_map_modulo_a_full_turn(tmp_path):
    # wheels limited to a full turn [-pi, pi] map their limits onto themselves whatever the offset;
    # a half-turn range [0, pi] shifted by 2 pi is the same range, shifted by pi it is not
    from morphoid.robot.load import load_robot
    from morphoid.symmetry.joint_action import JointAction
    from morphoid.symmetry.verify import limit_violations

    def _limits_feasible(robot, action):
        return (not limit_violations(robot, action)[1],)

    text = factory.slider_pair().replace('type="continuous"', 'type="revolute"').replace(
        '<axis xyz="0 1 0"/></joint>', '<axis xyz="0 1 0"/><limit lower="-3.141592653589793" '
        'upper="3.141592653589793" effort="1" velocity="1"/></joint>')
    robot = load_robot(factory.write(tmp_path, "wheels", text))
    n, wheel = robot.n_js, [j.name for j in robot.joints].index("left_wheel")
    offset = np.zeros(n)
    action = JointAction(perm=np.arange(n), sign=np.ones(n), offset=offset)
    offset[wheel] = np.pi
    assert _limits_feasible(robot, action)[0]
    half = load_robot(factory.write(tmp_path, "half", text.replace('lower="-3.141592653589793"', 'lower="0"')))
    offset[wheel] = 2 * np.pi
    assert _limits_feasible(half, action)[0]
    offset[wheel] = np.pi
    assert not _limits_feasible(half, action)[0]
