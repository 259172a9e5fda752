"""Known answers on real robots of example-robot-data, with the physics behind each."""

import numpy as np
import pytest

from morphoid import identify

pytestmark = pytest.mark.slow  # per-robot identification of example-robot-data robots


def test_solo12_has_order_8(solo12_group):
    # Solo's base is a box with four identical legs at its corners: the sagittal (xz) and
    # transversal (yz) mirrors, and the up/down (xy) mirror, since legs hang straight at q0.
    g = solo12_group
    assert (g.label, g.order, g.point_group) == ("C2xC2xC2", 8, "D2h")
    assert {"s_xz", "s_yz", "s_xy"} <= set(g.names)
    names = g.robot.joint_names
    up_down = g.element("s_xy")
    # Raising a hanging leg by a reflection is undone by turning the hip flexion by pi (this URDF
    # hangs the legs straight down at q0, so the offset is pi). Its limits are +-10 rad, more than
    # a full turn, so they map onto themselves as sets of angles.
    hfe = [names.index(n) for n in names if n.endswith("HFE")]
    assert np.allclose(np.abs(up_down.action.offset[hfe]), np.pi)
    assert np.allclose(np.delete(up_down.action.offset, hfe), 0)
    assert not up_down.verification.preserves_gravity and up_down.verification.feasible_limits
    sagittal = g.element("s_xz")
    assert sagittal.verification.preserves_gravity and sagittal.verification.feasible_limits
    fl, fr = names.index("FL_HAA"), names.index("FR_HAA")
    assert sagittal.action.perm[fl] == fr and sagittal.action.sign[fl] == -1  # HAA axis x flips under y-mirror


def test_solo12_hind_shoulders_are_diagnosed(solo12_group):
    # solo12.urdf carries "TODO: Update inertias" on the hind shoulders: their product of inertia
    # ixy was copied from the front legs, not mirrored. The front/back mirror is therefore only
    # approximate, and the diagnosis names the links and the entry.
    transversal = solo12_group.element("s_yz")
    assert transversal.status == "approximate"
    worst = transversal.verification.discrepancies[0]
    assert {worst.source_link, worst.image_link} in ({"HL_SHOULDER", "FL_SHOULDER"}, {"HR_SHOULDER", "FR_SHOULDER"})
    assert worst.quantity == "rotational inertia" and "ixy" in worst.image_value


def test_bolt_is_c2(identified):
    # Bolt is a biped: left/right mirror only; front/back fails on its shoulders' CoMs.
    g = identified("bolt")
    assert (g.label, g.order, g.point_group, g.names) == ("C2", 2, "Cs", ["e", "s_xz"])


def test_anymal_has_k4(identified):
    # ANYmal's legs sit at the corners of its base in an X configuration: sagittal and
    # transversal mirrors and their product, the 180 deg turn about z (Klein four group).
    g = identified("anymal")
    assert g.label == "C2xC2" and g.order == 4 and {"s_xz", "s_yz", "r180_z"} <= set(g.names)
    # the IMU link sits off the sagittal plane, so the mirror is approximate, and named
    assert any("imu" in d.source_link for d in g.element("s_xz").verification.discrepancies)


def test_hyq_is_kinematically_k4_but_its_trunk_breaks_the_mirrors(identified):
    # HyQ's legs are placed symmetrically, but its trunk CoM sits 5.6 cm forward and 2.2 cm to
    # the left of the base origin in this URDF: the front/back mirror breaks (19% of the angular
    # momentum), the sagittal one is approximate (5.6%), both named on the trunk's CoM.
    kinematic = identified("hyq", kinematic_only=True)
    assert {"s_xz", "s_yz", "r180_z"} <= set(kinematic.names) and kinematic.order == 4
    g = identified("hyq")
    assert g.names == ["e", "s_xz"] and g.element("s_xz").status == "approximate"
    front_back = next(r for r in g.rejected if r.name == "s_yz")
    assert front_back.stage == "dynamics"
    top = front_back.discrepancies[0]
    assert top.quantity == "CoM" and top.image_link == "trunk" and top.contribution > 0.5
    # the mirrors through horizontal planes turn the hips' abduction outside its range
    assert next(r for r in g.rejected if r.name == "s_xy").stage == "limits"


def test_hyq_fixed_base_has_the_legs_k4(identified):
    # Fixed to the world, the trunk's own mass, CoM and inertia enter no dynamics: the legs' K4.
    g = identified("hyq", fixed_base=True)
    assert (g.label, g.order) == ("C2xC2", 4) and {"s_xz", "s_yz", "r180_z"} <= set(g.names)
    assert all(e.verification.preserves_gravity for e in g.elements)
    assert "trunk" not in {d.image_link for e in g.elements for d in e.verification.discrepancies}


def test_a1_leaves_out_the_elements_that_turn_its_thighs_outside_their_limits(identified):
    g = identified("a1")
    assert "r180_y" not in g.names and "i" not in g.names and "s_xz" in g.names
    turned = next(r for r in g.rejected if r.name == "r180_y")
    assert turned.stage == "limits" and "thigh_joint by 3.14" in turned.reason
    assert "r180_y" in identified("a1", ignore_limits=True).names


def test_solo12_says_which_elements_keep_gravity(solo12_group, identified):
    assert solo12_group.gravity_keeping == ["e", "s_xz", "s_yz", "r180_z"]
    kept = identified("solo12", keep_gravity=True)
    assert kept.names == ["e", "s_xz", "s_yz", "r180_z"] and kept.label == "C2xC2"
    assert {r.name: r.stage for r in kept.rejected}["s_xy"] == "gravity"


def test_talos_left_right_and_its_unmirrored_forearm(identified):
    # Talos is a humanoid with the sagittal mirror. Its URDF gives arm_left_4_link and
    # arm_right_4_link the same CoM (y = -0.021 on both sides): the mirror is approximate and
    # the forearms are named.
    # (the mirror's gripper and head offsets come from fitting inertias, issue 11, and take their
    # limits outside their ranges; --ignore-limits keeps it until the offsets are kinematic)
    g = identified("talos", ignore_limits=True)
    assert (g.label, g.order, g.point_group) == ("C2", 2, "Cs")
    s = g.element("s_xz")
    assert s.status == "approximate"
    links = {d.source_link for d in s.verification.discrepancies} | {d.image_link for d in s.verification.discrepancies}
    assert {"arm_left_4_link", "arm_right_4_link"} <= links


def test_ur5_mirrors_through_joint_offsets(identified):
    # A UR arm at q0 is stretched along x. Reflecting it through the xz-plane is realised by
    # negating every joint (axes are pseudo-vectors) and turning shoulder-lift and wrist-1 by pi;
    # turning the shoulder pan by pi realises the 180 deg rotation about the base axis (a member
    # of the continuous rotational symmetry of the first joint). All exact.
    g = identified("ur5")
    assert (g.label, g.order, g.point_group) == ("C2xC2", 4, "C2v")
    assert all(e.status == "exact" for e in g.elements)
    turn = g.element("r180_z")
    assert np.allclose(turn.action.offset, [np.pi, 0, 0, 0, 0, 0]) and np.all(turn.action.sign == 1)
    mirror = g.element("s_yz")
    assert np.all(mirror.action.sign == -1)


def test_double_pendulum_mirror(identified):
    # A planar double pendulum hanging in its plane: the mirror through the vertical plane
    # normal to the plane of motion maps (q1, q2) to (-q1, -q2); gravity is kept.
    g = identified("double_pendulum")
    assert (g.label, g.order) == ("C2", 2)
    e = g.elements[1]
    assert np.all(e.action.sign == -1) and np.allclose(e.action.offset, 0)
    assert e.verification.preserves_gravity


def test_icub_right_leg_inertias_are_missing(identified):
    # iCub's right-leg links carry point masses (zero inertia) where the left leg has real
    # inertias: kinematics and masses are mirror images (CoM residual ~4e-5), the mass matrix
    # is not, and the rejected mirror names the leg links.
    g = identified("icub")
    sagittal = next(r for r in g.rejected if r.name == "s_xz")
    assert sagittal.residuals["com"] < 1e-3 and sagittal.residuals["mass_matrix_js"] > 0.02
    assert any("leg" in d.image_link and d.quantity == "rotational inertia" for d in sagittal.discrepancies)


@pytest.mark.parametrize("name", ["solo12", "bolt", "talos", "ur5"])
def test_fresh_seed_gives_the_same_group(name):
    a, b = identify(name, seed=0), identify(name, seed=99, samples=200)
    assert a.names == b.names and a.label == b.label
    assert np.array_equal(a.cayley, b.cayley)
