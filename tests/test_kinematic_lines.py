"""Joints are lines (issue 11, defects 1 and 2): a revolute or continuous joint's origin may sit
anywhere on its axis, and sibling chains may start on one line.

Oracle: sliding a joint's origin along its own axis and moving the child frame back describes
the same robot, so pinocchio's mass matrix of the variant equals the original's at fresh random
configurations; the variant must then have the same symmetry group, actions and fingerprints.
"""

import numpy as np
import pinocchio as pin
import pytest
import urdf_factory as factory

from morphoid import identify
from morphoid.check.gate import check_robot
from morphoid.robot.bundled import resolve_robot

EXACT = 1e-9


def _mass_matrices_agree(a: str, b: str, n: int = 20, seed: int = 7) -> float:
    """Largest |M_a(q) - M_b(q)| / |M_a(q)| over fresh random configurations (same joint order)."""
    ma, mb = pin.buildModelFromXML(a), pin.buildModelFromXML(b)
    assert list(ma.names) == list(mb.names)
    da, db = ma.createData(), mb.createData()
    rng = np.random.default_rng(seed)
    worst = 0.0
    for _ in range(n):
        q = pin.randomConfiguration(ma, -np.pi * np.ones(ma.nq), np.pi * np.ones(ma.nq))
        q = np.where(np.isfinite(q), q, rng.uniform(-1, 1, ma.nq))
        A, B = pin.crba(ma, da, q), pin.crba(mb, db, q)
        worst = max(worst, float(np.abs(A - B).max() / np.abs(A).max()))
    return worst


def _ur5_text() -> str:
    path, _ = resolve_robot("ur5")
    return path.read_text()


def _group(tmp_path, name, text, **kw):
    return identify(factory.write(tmp_path, name, text), samples=64, **kw)


def test_sliding_a_joint_along_its_axis_is_the_same_robot():
    original = factory.humanoid()
    slid = factory.slide_along_axis(original, "torso_pitch", 0.04)
    assert slid != original
    assert _mass_matrices_agree(original, slid) < 1e-12
    arm = _ur5_text()
    for joint, d in (("shoulder_lift_joint", -0.1358), ("elbow_joint", 0.05), ("wrist_1_joint", -0.02)):
        moved = factory.slide_along_axis(arm, joint, d)
        assert _mass_matrices_agree(arm, moved) < 1e-12


def test_torso_pitch_written_sideways_on_its_axis_keeps_the_mirror(tmp_path):
    # The torso-pitch origin sits 4 cm to the left on its own lateral axis: as points, the
    # mirror maps it nowhere (the sagittal mirror was never a candidate, C1); as a line it maps
    # onto itself.
    reference = _group(tmp_path, "humanoid", factory.humanoid())
    assert (reference.label, reference.point_group) == ("C2", "Cs")
    slid = _group(tmp_path, "humanoid_slid", factory.slide_along_axis(factory.humanoid(), "torso_pitch", 0.04))
    assert (slid.label, slid.point_group) == ("C2", "Cs")
    a, b = reference.element("s_xz"), slid.element("s_xz")
    assert b.status == "exact"
    assert np.array_equal(a.action.perm, b.action.perm) and np.array_equal(a.action.sign, b.action.sign)
    assert np.allclose(a.action.offset, b.action.offset)
    # the fingerprint compares joint lines: the same for both descriptions
    for key, fp in a.verification.link_residuals.items():
        assert np.allclose(fp, b.verification.link_residuals[key], atol=1e-12), key


def test_arm_with_origins_written_along_their_axes_keeps_both_mirrors(tmp_path):
    # A UR arm whose shoulder-lift origin is written on the base axis and whose elbow and wrist
    # origins are shifted along their (parallel) axes, as some xacro families do: C2v as for
    # the example-robot-data description, not C2.
    text = _ur5_text()
    for joint, d in (("shoulder_lift_joint", -0.1358), ("elbow_joint", 0.05), ("wrist_1_joint", -0.02)):
        text = factory.slide_along_axis(text, joint, d)
    g = _group(tmp_path, "ur5_lines", text)
    assert (g.label, g.order, g.point_group) == ("C2xC2", 4, "C2v")
    assert all(e.status == "exact" for e in g.elements)


def test_check_of_a_line_variant_against_the_original_spec_holds(tmp_path):
    original = factory.write(tmp_path, "humanoid", factory.humanoid())
    spec = tmp_path / "humanoid.symmetry.yaml"
    identify(original, samples=64).save(spec)
    variant = factory.write(tmp_path, "variant", factory.slide_along_axis(factory.humanoid(), "torso_pitch", 0.04))
    result = check_robot(variant, spec, samples=64)
    assert result.holds, [f.message for f in result.errors]


@pytest.mark.parametrize("split", [0.0, 0.01])
def test_sibling_shoulders_on_one_point_are_swapped_by_the_mirror(tmp_path, split):
    # Both shoulder chains start at one point of the sagittal plane with one axis: their anchors
    # coincide and only the subtrees tell left from right. Moving the two origins +-1 cm along
    # the shared axis is the same robot (same mass matrix) and must give the same answer.
    text = factory.humanoid(shoulders_at_one_point=True)
    if split:
        text = factory.slide_along_axis(text, "left_shoulder_pitch", split)
        text = factory.slide_along_axis(text, "right_shoulder_pitch", -split)
        assert _mass_matrices_agree(factory.humanoid(shoulders_at_one_point=True), text) < 1e-12
    g = _group(tmp_path, f"shoulders_{split}", text)
    assert (g.label, g.point_group) == ("C2", "Cs")
    s = g.element("s_xz")
    assert s.status == "exact"
    names = g.robot.joint_names
    left, right = names.index("left_shoulder_pitch"), names.index("right_shoulder_pitch")
    assert s.action.perm[left] == right and s.action.perm[right] == left


def test_wheels_on_one_axle_are_swapped_by_the_mirror(tmp_path):
    # Two wheels on one axle line through the base origin: one anchor for both, the wheels'
    # own bodies say which is left.
    g = _group(tmp_path, "diffdrive", factory.differential_drive())
    s = g.element("s_xz")
    assert s.status == "exact"
    names = g.robot.joint_names
    assert s.action.perm[names.index("left_wheel")] == names.index("right_wheel")
