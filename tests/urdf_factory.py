"""Small synthetic URDFs whose symmetry is known by construction (test oracles).

Every robot is a base with legs; each leg is hip (z) -> thigh (y) -> knee (y) -> shin, with an
optional foot fixed to the shin. Inertias are those of solid boxes, so every tensor is physical.
"""

from __future__ import annotations

import numpy as np


def box_inertia(m: float, a: float, b: float, c: float) -> np.ndarray:
    """Inertia [kg m^2] of a solid box of mass m and edges a, b, c about its centre."""
    return m / 12.0 * np.diag([b * b + c * c, a * a + c * c, a * a + b * b])


def _inertial(m, com, inertia) -> str:
    i = inertia
    return (f'<inertial><origin xyz="{float(com[0])!r} {float(com[1])!r} {float(com[2])!r}" rpy="0 0 0"/>'
            f'<mass value="{float(m)!r}"/>'
            f'<inertia ixx="{float(i[0, 0])!r}" ixy="{float(i[0, 1])!r}" ixz="{float(i[0, 2])!r}" '
            f'iyy="{float(i[1, 1])!r}" iyz="{float(i[1, 2])!r}" izz="{float(i[2, 2])!r}"/></inertial>')


def _link(name, m, com, inertia) -> str:
    return f'<link name="{name}">{_inertial(m, com, inertia)}</link>\n'


def _joint(name, kind, parent, child, xyz, rpy=(0, 0, 0), axis=(0, 0, 1), limit=(-2.0, 2.0)) -> str:
    lim = "" if kind == "continuous" else f'<limit lower="{limit[0]}" upper="{limit[1]}" effort="10" velocity="10"/>'
    return (f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
            f'<origin xyz="{float(xyz[0])!r} {float(xyz[1])!r} {float(xyz[2])!r}" rpy="{float(rpy[0])!r} {float(rpy[1])!r} {float(rpy[2])!r}"/>'
            f'<axis xyz="{axis[0]} {axis[1]} {axis[2]}"/>{lim}</joint>\n')


def _leg(prefix: str, base: str, xyz, yaw: float, chiral: float = 0.0, thigh_mass: float = 0.4,
         foot_mass: float | None = None, thigh_com_y: float | None = None, thigh_ixy: float = 0.0,
         knee_limit: tuple[float, float] = (-2.0, 2.0)) -> str:
    """One leg at ``xyz`` on the base, turned by ``yaw`` about z; ``chiral`` puts the thigh CoM
    off the leg's own plane (so the leg has no mirror image among its copies)."""
    cy = chiral if thigh_com_y is None else thigh_com_y
    s = _joint(f"{prefix}_hip", "revolute", base, f"{prefix}_hip_link", xyz, (0, 0, yaw), (0, 0, 1))
    s += _link(f"{prefix}_hip_link", 0.2, (0.03, 0, 0), box_inertia(0.2, 0.06, 0.04, 0.04))
    s += _joint(f"{prefix}_thigh_joint", "revolute", f"{prefix}_hip_link", f"{prefix}_thigh", (0.06, 0, 0),
                axis=(0, 1, 0))
    thigh = box_inertia(thigh_mass, 0.04, 0.04, 0.2)
    if chiral:  # the box turned 20 deg about the leg's long axis: physical, and not mirror-symmetric
        c, sn = np.cos(0.35), np.sin(0.35)
        turn = np.array([[c, -sn, 0], [sn, c, 0], [0, 0, 1]])
        thigh = turn @ box_inertia(thigh_mass, 0.08, 0.03, 0.2) @ turn.T
    thigh = thigh + thigh_ixy * np.array([[0, 1, 0], [1, 0, 0], [0, 0, 0]])
    s += _link(f"{prefix}_thigh", thigh_mass, (0.01, cy, -0.1), thigh)
    s += _joint(f"{prefix}_knee", "revolute", f"{prefix}_thigh", f"{prefix}_shin", (0, 0, -0.2), axis=(0, 1, 0),
                limit=knee_limit)
    s += _link(f"{prefix}_shin", 0.2, (0, 0, -0.1), box_inertia(0.2, 0.03, 0.03, 0.2))
    if foot_mass is not None:
        s += _joint(f"{prefix}_ankle", "fixed", f"{prefix}_shin", f"{prefix}_foot", (0, 0, -0.2))
        s += _link(f"{prefix}_foot", foot_mass, (0.02, 0, -0.01), box_inertia(foot_mass, 0.08, 0.05, 0.02))
    return s


def star(n_legs: int, *, chiral: float = 0.0, radius: float = 0.2, base_com_z: float = 0.02) -> str:
    """A disc-shaped base (I_xx = I_yy) with n identical legs every 360/n degrees.

    ``chiral=0`` gives mirror-symmetric legs (point group C_nv, abstract D_n); ``chiral != 0`` gives
    legs without a mirror image (C_n). ``base_com_z`` lifts the base CoM so that the up/down
    reflection is not a symmetry.
    """
    s = f'<robot name="star{n_legs}">\n'
    m = 2.0
    disc = np.diag([m * (3 * radius**2 + 0.05**2) / 12, m * (3 * radius**2 + 0.05**2) / 12, m * radius**2 / 2])
    s += _link("base", m, (0, 0, base_com_z), disc)
    for k in range(n_legs):
        a = 2 * np.pi * k / n_legs
        s += _leg(f"leg{k}", "base", (radius * np.cos(a), radius * np.sin(a), 0), a, chiral=chiral)
    return s + "</robot>\n"


def biped(*, heavy_foot: float = 1.0, unmirrored_thigh: bool = False, pelvis_com_y: float = 0.0,
          right_thigh_ixy: float = 0.0, right_knee_limit: tuple[float, float] = (-2.0, 2.0),
          pelvis_ixy: float = 0.0) -> str:
    """Pelvis with a left and a right leg; the legs are mirror images (sagittal symmetry C2/Cs).

    ``heavy_foot`` multiplies the left foot's mass (the foot is fixed to the shin, so pinocchio
    merges it into the shin body). ``unmirrored_thigh`` copies the left thigh's CoM to the right
    leg without flipping its y, the classic copy-paste bug of a mirrored limb. ``pelvis_com_y``
    moves the pelvis CoM off the sagittal plane; ``right_thigh_ixy`` gives the right thigh alone a
    product of inertia (a mirrored thigh would carry -ixy on the left); ``right_knee_limit`` is the
    right knee's range (the left one is [-2, 2]); ``pelvis_ixy`` a product of inertia of the
    pelvis (odd under the sagittal mirror).
    """
    s = '<robot name="biped">\n'
    pelvis = box_inertia(3.0, 0.15, 0.3, 0.1) + pelvis_ixy * np.array([[0, 1, 0], [1, 0, 0], [0, 0, 0]])
    s += _link("pelvis", 3.0, (0, pelvis_com_y, 0.03), pelvis)
    for side, y in (("left", 0.1), ("right", -0.1)):
        cy = 0.015 if (side == "left" or unmirrored_thigh) else -0.015
        foot = 0.3 * (heavy_foot if side == "left" else 1.0)
        s += _leg(side, "pelvis", (0.0, y, -0.05), 0.0, thigh_com_y=cy, foot_mass=foot,
                  thigh_ixy=right_thigh_ixy if side == "right" else 0.0,
                  knee_limit=right_knee_limit if side == "right" else (-2.0, 2.0))
    return s + "</robot>\n"


def asymmetric() -> str:
    """A base with two legs of different lengths at irregular places: only the identity."""
    s = '<robot name="asym">\n'
    s += _link("base", 2.0, (0.03, -0.02, 0.01), box_inertia(2.0, 0.3, 0.2, 0.1))
    s += _leg("a", "base", (0.15, 0.08, 0.0), 0.3)
    s += _leg("b", "base", (-0.12, -0.1, 0.0), 2.0, thigh_mass=0.7)
    return s + "</robot>\n"


def write(tmp_path, name: str, text: str):
    """Write a URDF into tmp_path and return its path."""
    path = tmp_path / f"{name}.urdf"
    path.write_text(text)
    return path


def slider_pair() -> str:
    """A base with two mirrored telescopic arms along +y and -y (prismatic, axis pointing outward),
    each ending in a wheel on a continuous joint: the xz mirror swaps them, with sign -1 on the
    sliders (their axes are plain vectors and flip) and on the wheels (pseudo-vectors along y)."""
    s = '<robot name="sliders">\n'
    s += _link("base", 2.0, (0, 0, 0), box_inertia(2.0, 0.3, 0.2, 0.1))
    for side, sgn in (("left", 1.0), ("right", -1.0)):
        s += _joint(f"{side}_slide", "prismatic", "base", f"{side}_arm", (0.05, 0.1 * sgn, 0.0),
                    axis=(0, sgn, 0), limit=(0.0, 0.2))
        s += _link(f"{side}_arm", 0.3, (0.0, 0.05 * sgn, 0.01), box_inertia(0.3, 0.03, 0.1, 0.03))
        s += _joint(f"{side}_wheel", "continuous", f"{side}_arm", f"{side}_wheel_link", (0.0, 0.1 * sgn, 0.0),
                    axis=(0, 1, 0))
        s += _link(f"{side}_wheel_link", 0.2, (0.0, 0.0, 0.0), box_inertia(0.2, 0.1, 0.02, 0.1))
    return s + "</robot>\n"


def on_world(text: str) -> str:
    """The same robot with its root link fixed to a ``world`` link (a fixed-base robot)."""
    root = "base" if '<link name="base">' in text else "pelvis"
    head, rest = text.split("\n", 1)
    return (head + '\n<link name="world"/>\n<joint name="anchor" type="fixed"><parent link="world"/>'
            f'<child link="{root}"/><origin xyz="0 0 0.5" rpy="0 0 0"/></joint>\n' + rest)


def slide_along_axis(text: str, joint: str, distance: float) -> str:
    """The same robot with ``joint``'s origin moved by ``distance`` [m] along its own axis.

    The child's frame moves with the origin, so everything attached to the child (inertial,
    child joint origins, visuals) is moved back by the same amount in the child frame. A
    revolute, continuous or prismatic joint turns or slides along its axis, which commutes with
    a shift along that axis: the robot is the same at every configuration (the test oracle).
    """
    from lxml import etree

    root = etree.fromstring(text.encode())
    el = next(j for j in root.findall("joint") if j.get("name") == joint)
    origin = el.find("origin")
    axis = np.array([float(x) for x in el.find("axis").get("xyz").split()])
    axis = axis / np.linalg.norm(axis)
    rpy = [float(x) for x in origin.get("rpy", "0 0 0").split()]
    xyz = np.array([float(x) for x in origin.get("xyz", "0 0 0").split()])
    cr, sr, cp, sp, cy, sy = (f(a) for a in rpy for f in (np.cos, np.sin))
    rot = np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                    [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                    [-sp, cp * sr, cp * cr]])
    origin.set("xyz", " ".join(repr(float(v)) for v in xyz + distance * rot @ axis))
    child = el.find("child").get("link")

    def shift(node):
        o = node.find("origin")
        if o is None:
            o = etree.SubElement(node, "origin")
        p = np.array([float(x) for x in o.get("xyz", "0 0 0").split()]) - distance * axis
        o.set("xyz", " ".join(repr(float(v)) for v in p))

    link = next(lk for lk in root.findall("link") if lk.get("name") == child)
    for tag in ("inertial", "visual", "collision"):
        for node in link.findall(tag):
            shift(node)
    for j in root.findall("joint"):
        if j.find("parent").get("link") == child:
            shift(j)
    return etree.tostring(root).decode()


def _arm(prefix: str, parent: str, xyz, side: float, shoulder_axis=(0, 1, 0)) -> str:
    """shoulder pitch (y) -> shoulder roll (x) -> elbow (y) -> forearm, mirrored by ``side``."""
    s = _joint(f"{prefix}_shoulder_pitch", "revolute", parent, f"{prefix}_shoulder", xyz, axis=shoulder_axis)
    s += _link(f"{prefix}_shoulder", 0.3, (0, 0.05 * side, 0), box_inertia(0.3, 0.06, 0.1, 0.06))
    s += _joint(f"{prefix}_shoulder_roll", "revolute", f"{prefix}_shoulder", f"{prefix}_upper_arm",
                (0, 0.1 * side, 0), axis=(1, 0, 0))
    s += _link(f"{prefix}_upper_arm", 0.5, (0.01, 0.005 * side, -0.12), box_inertia(0.5, 0.05, 0.05, 0.25))
    s += _joint(f"{prefix}_elbow", "revolute", f"{prefix}_upper_arm", f"{prefix}_forearm", (0, 0, -0.25),
                axis=(0, 1, 0))
    s += _link(f"{prefix}_forearm", 0.3, (0.0, 0.0, -0.1), box_inertia(0.3, 0.04, 0.04, 0.2))
    return s


def humanoid(*, shoulders_at_one_point: bool = False) -> str:
    """A biped whose pelvis carries a torso on a pitch joint (axis y, in the sagittal plane), the
    torso two mirrored arms: sagittal mirror s_xz by construction.

    ``shoulders_at_one_point`` starts both shoulder chains at the same origin on the sagittal
    plane with the same axis (the shoulders' lateral offset is in the first arm link), so the two
    sibling chains are told apart only by what lies below their first joint.
    """
    s = '<robot name="humanoid">\n'
    s += _link("pelvis", 3.0, (0, 0, 0.03), box_inertia(3.0, 0.15, 0.3, 0.1))
    for side, y in (("left", 0.1), ("right", -0.1)):
        s += _leg(side, "pelvis", (0.0, y, -0.05), 0.0, thigh_com_y=0.015 * np.sign(y), foot_mass=0.3)
    s += _joint("torso_pitch", "revolute", "pelvis", "torso", (0.0, 0.0, 0.1), axis=(0, 1, 0))
    s += _link("torso", 6.0, (0.05, 0.0, 0.2), box_inertia(6.0, 0.2, 0.3, 0.4))  # chest forward
    for side, sgn in (("left", 1.0), ("right", -1.0)):
        xyz = (0.0, 0.0, 0.35) if shoulders_at_one_point else (0.0, 0.12 * sgn, 0.35)
        s += _arm(side, "torso", xyz, sgn)
    return s + "</robot>\n"


def differential_drive() -> str:
    """A box base on two wheels sharing one axle (continuous, axis y through the base origin) and
    a fixed caster: both wheel axes are the same line, the mirror s_xz swaps the wheels."""
    s = '<robot name="diffdrive">\n'
    s += _link("base", 4.0, (0.05, 0, 0.05), box_inertia(4.0, 0.4, 0.3, 0.1))
    for side, sgn in (("left", 1.0), ("right", -1.0)):
        s += _joint(f"{side}_wheel", "continuous", "base", f"{side}_wheel_link", (0.0, 0.18 * sgn, 0.0),
                    axis=(0, 1, 0))
        s += _link(f"{side}_wheel_link", 0.5, (0.0, 0.01 * sgn, 0.0), box_inertia(0.5, 0.1, 0.03, 0.1))
    return s + "</robot>\n"


def multirotor(n_rotors: int, *, radius: float = 0.25) -> str:
    """A disc body (I_xx = I_yy) with ``n_rotors`` identical two-blade propellers on continuous
    joints (axis z) every 360/n degrees, all rotor frames aligned with the body, and an IMU on a
    fixed joint: point group C_nv by construction (the body's CoM is lifted, so no up/down mirror).
    """
    s = f'<robot name="multirotor{n_rotors}">\n'
    m = 1.5
    disc = np.diag([m * (3 * 0.1**2 + 0.04**2) / 12, m * (3 * 0.1**2 + 0.04**2) / 12, m * 0.1**2 / 2])
    s += _link("body", m, (0, 0, 0.01), disc)
    s += '<joint name="imu_joint" type="fixed"><parent link="body"/><child link="imu"/>' \
         '<origin xyz="0 0 0.02" rpy="0 0 0"/></joint>\n'
    s += _link("imu", 0.01, (0, 0, 0), box_inertia(0.01, 0.01, 0.01, 0.005))
    blade = box_inertia(0.02, 0.2, 0.02, 0.004)  # a two-blade propeller along its x
    for k in range(n_rotors):
        a = 2 * np.pi * k / n_rotors
        s += _joint(f"rotor{k}", "continuous", "body", f"prop{k}",
                    (radius * np.cos(a), radius * np.sin(a), 0.04), axis=(0, 0, 1))
        s += _link(f"prop{k}", 0.02, (0, 0, 0.005), blade)
    return s + "</robot>\n"


def star_with_feet(n_legs: int) -> str:
    """``star(n)`` with a foot on a continuous joint (axis along the shin) at the end of every leg;
    the foot is a box longer along the leg's radial direction, so it has a 180 deg symmetry about
    its axis and nothing else."""
    text = star(n_legs)
    feet = ""
    for k in range(n_legs):
        feet += _joint(f"leg{k}_foot_joint", "continuous", f"leg{k}_shin", f"leg{k}_foot", (0, 0, -0.2),
                       axis=(0, 0, 1))
        feet += _link(f"leg{k}_foot", 0.05, (0, 0, -0.01), box_inertia(0.05, 0.08, 0.03, 0.02))
    return text.replace("</robot>\n", feet + "</robot>\n")


def biped_with_ankles(*, right_foot_com_error: float = 0.0) -> str:
    """``biped()`` whose feet hang on ankle-roll joints (revolute, axis x) below the shins.

    The foot is the last body of each chain: no joint below it fixes the ankle's offset. With
    ``right_foot_com_error`` [m] the right foot's CoM is moved sideways (y), the copied-not-
    mirrored inertial of real descriptions; the mirror stays approximate and names the foot.
    """
    s = '<robot name="biped_ankles">\n'
    s += _link("pelvis", 3.0, (0, 0, 0.03), box_inertia(3.0, 0.15, 0.3, 0.1))
    for side, y in (("left", 0.1), ("right", -0.1)):
        s += _leg(side, "pelvis", (0.0, y, -0.05), 0.0, thigh_com_y=0.015 * np.sign(y))
        s += _joint(f"{side}_ankle_roll", "revolute", f"{side}_shin", f"{side}_foot", (0, 0, -0.2), axis=(1, 0, 0))
        dy = right_foot_com_error if side == "right" else 0.0
        s += _link(f"{side}_foot", 0.3, (0.03, 0.01 * np.sign(y) + dy, -0.03), box_inertia(0.3, 0.15, 0.06, 0.03))
    return s + "</robot>\n"


def chain_text(n_joints: int, kind: str = "chain") -> str:
    """A serial chain (or, ``kind="fan"``, a fan on one base link) of ``n_joints`` revolute joints."""
    s = '<robot name="big">\n' + _link("l0", 1.0, (0, 0, 0), box_inertia(1, .1, .1, .1))
    for k in range(1, n_joints + 1):
        parent = f"l{k - 1}" if kind == "chain" else "l0"
        s += _joint(f"j{k}", "revolute", parent, f"l{k}", (0.01, 0.001 * k, 0), axis=(0, 1, 0))
        s += _link(f"l{k}", 0.1, (0.005, 0, 0), box_inertia(0.1, .01, .01, .01))
    return s + "</robot>\n"
