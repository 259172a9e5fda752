"""The robot as morphoid sees it: a pinocchio model plus its kinematic tree at the neutral pose.

``build_robot`` turns a validated URDF into a :class:`Robot`. The *base* is the floating-base body
(pinocchio joint 1, a free flyer) or, for a fixed base, the root link (pinocchio's universe body).
Every other pinocchio joint is an actuated joint of the joint space (the paper's Q_js); pinocchio
merges links attached by fixed joints into the body of their parent joint, so a *body* here is a
pinocchio body, and ``links`` lists the URDF links merged into it (the first is the joint's child).

All geometry is expressed in the base frame with the robot at its neutral configuration q0 (every
joint angle zero), which is also the world frame: the base pose is the identity.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from typing import NamedTuple

import numpy as np
import pinocchio as pin
from lxml import etree

from morphoid.errors import UnsupportedDescription
from morphoid.robot.urdf_xml import parse_urdf

REVOLUTE, CONTINUOUS, PRISMATIC = "revolute", "continuous", "prismatic"
BALL = "ball"  # spherical: q a unit quaternion (x, y, z, w), v the angular velocity in the child frame

_PIN_TYPES = {
    "RX": REVOLUTE, "RY": REVOLUTE, "RZ": REVOLUTE, "RevoluteUnaligned": REVOLUTE,
    "RUBX": CONTINUOUS, "RUBY": CONTINUOUS, "RUBZ": CONTINUOUS,
    "RevoluteUnboundedUnaligned": CONTINUOUS,
    "PX": PRISMATIC, "PY": PRISMATIC, "PZ": PRISMATIC, "PrismaticUnaligned": PRISMATIC,
    "Spherical": BALL,
}


@dataclass(frozen=True)
class LinkInertial:
    """One URDF link's own inertial data, in the frame of the pinocchio joint that carries it."""

    name: str
    mass: float  # [kg]
    com: np.ndarray  # (3,) [m], joint frame
    inertia: np.ndarray  # (3, 3) [kg m^2] about the link's CoM, joint frame


@dataclass(frozen=True)
class Joint:
    """An actuated joint, in pinocchio's joint-space order: 1 dof, or 3 for a ball joint."""

    name: str
    type: str  # revolute | continuous | prismatic | ball
    pin_id: int
    idx_q: int  # index in the full configuration vector
    idx_v: int  # index in the full velocity vector
    nq: int  # 1, 2 for continuous joints stored as (cos, sin), 4 for a ball's quaternion
    nv: int  # 1, or 3 for a ball joint
    parent: int  # index of the parent joint in Robot.joints, -1 for the base
    axis_local: np.ndarray  # (3,) unit axis in the joint frame; zero for a ball joint (a point)
    lower: float
    upper: float
    links: tuple[str, ...]  # URDF links moved rigidly by this joint (first: the child link)


@dataclass(frozen=True)
class LoopConstraint:
    """A constraint closing a kinematic loop (MJCF ``<equality connect|weld>``), cut from the tree.

    ``body2`` is "" for the world. ``anchor`` [m] is the connect point in ``body1``'s frame (zero
    for a weld, whose relative pose is not compared).
    """

    kind: str  # connect | weld
    body1: str
    body2: str
    anchor: tuple[float, float, float]
    line: int

    @property
    def label(self) -> str:
        """How messages name it: 'equality connect (line 12) "a"-"b"'."""
        return f'equality {self.kind} (line {self.line}) "{self.body1}"-"{self.body2 or "world"}"'


class JointInfo(NamedTuple):
    """What a spec records about a joint: enough to act on q and v without the pinocchio model.

    A :class:`Joint` has the same four attributes, so code that reads only these (the joint-space
    affine map, the spec's checks) takes either.
    """

    name: str
    type: str  # revolute | continuous | prismatic | ball
    nq: int
    nv: int


@dataclass(frozen=True, eq=False)
class Robot:
    """A loaded robot: the pinocchio model and the tree of its actuated joints."""

    name: str
    source: str
    sha256: str
    model: pin.Model = field(repr=False)
    floating_base: bool
    joints: tuple[Joint, ...]
    base_links: tuple[str, ...]
    link_inertials: dict[str, LinkInertial] = field(repr=False)
    source_lines: dict[tuple[str, str], int] = field(default_factory=dict, repr=False)
    warnings: tuple[str, ...] = ()
    source_format: str = "urdf"  # urdf (also from xacro) | mjcf
    loops: tuple[LoopConstraint, ...] = ()  # closed loops the tree leaves out (MJCF equalities)

    @property
    def base_pin_id(self) -> int:
        """Pinocchio id of the joint carrying the base body (0 = universe for a fixed base)."""
        return 1 if self.floating_base else 0

    @property
    def n_js(self) -> int:
        """Number of actuated joints (nv_js too, unless there are ball joints)."""
        return len(self.joints)

    @property
    def nv_js(self) -> int:
        """Dimension of the joint-space velocity vector (a ball joint counts three times)."""
        return sum(j.nv for j in self.joints)

    @property
    def nq_js(self) -> int:
        """Dimension of the joint-space configuration vector (continuous joints count twice)."""
        return sum(j.nq for j in self.joints)

    @property
    def joint_infos(self) -> tuple[JointInfo, ...]:
        """The joints as a spec records them (``RobotInfo.joints``), in pinocchio order."""
        return tuple(JointInfo(j.name, j.type, j.nq, j.nv) for j in self.joints)

    def children(self, parent: int) -> list[int]:
        """Indices of the joints whose parent is ``parent`` (-1 for the base)."""
        return list(self._children.get(parent, ()))

    @cached_property
    def _children(self) -> dict[int, tuple[int, ...]]:
        """Parent index -> its children's indices, in joint order (the joint-map search asks often)."""
        out: dict[int, list[int]] = {}
        for i, j in enumerate(self.joints):
            out.setdefault(j.parent, []).append(i)
        return {parent: tuple(kids) for parent, kids in out.items()}

    def neutral(self) -> np.ndarray:
        """The full neutral configuration q0 (pinocchio's neutral: identity base, zero angles)."""
        return pin.neutral(self.model)

    def q_js_offset(self) -> int:
        """Index of the first joint-space coordinate in the full configuration vector."""
        return 7 if self.floating_base else 0

    def v_js_offset(self) -> int:
        """Index of the first joint-space coordinate in the full velocity vector."""
        return 6 if self.floating_base else 0


def _floats(text: str | None, n: int, default: float = 0.0) -> np.ndarray:
    if text is None:
        return np.full(n, default)
    return np.array([float(x) for x in text.split()])


def _rpy(text: str | None) -> np.ndarray:
    r, p, y = _floats(text, 3)
    return pin.rpy.rpyToMatrix(r, p, y)


def _urdf_inertials(root: etree._Element) -> dict[str, tuple[float, pin.SE3, np.ndarray]]:
    """Mass, CoM placement (link frame) and rotational inertia of every link with <inertial>."""
    out = {}
    for link in root.iter("link"):
        inertial = link.find("inertial")
        if inertial is None:
            continue
        mass_el, origin, tensor = inertial.find("mass"), inertial.find("origin"), inertial.find("inertia")
        mass = float(mass_el.get("value")) if mass_el is not None else 0.0
        placement = pin.SE3(
            _rpy(origin.get("rpy") if origin is not None else None),
            _floats(origin.get("xyz") if origin is not None else None, 3),
        )
        inertia = np.zeros((3, 3))
        if tensor is not None:
            xx, xy, xz, yy, yz, zz = (float(tensor.get(k, 0.0)) for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz"))
            inertia = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
        out[link.get("name")] = (mass, placement, inertia)
    return out


def _placeholder_limit(limit) -> bool:
    """Whether a <limit> is the all-zero placeholder exporters write for a passive joint.

    lower = upper = effort = velocity = 0 (example-robot-data's pendulums) means "no limits
    given", not a joint held in place.
    """
    try:
        return all(float(limit.get(k, "0")) == 0.0 for k in ("lower", "upper", "effort", "velocity"))
    except ValueError:
        return False


def freeze_zero_range_joints(xml: str) -> tuple[str, list[str]]:
    """Turn revolute and prismatic joints with lower == upper into fixed joints at that position.

    A joint that cannot move (a common way to attach an IMU) is no joint of the joint space: kept,
    it becomes a one-joint branch without an image and silently breaks symmetries. Its child is
    fixed where the limits hold it, q = lower (the origin turned about, or moved along, the
    axis). Returns the new XML and one warning per frozen joint, naming it.
    """
    try:
        root = parse_urdf(xml)
    except etree.XMLSyntaxError:
        return xml, []
    warnings = []
    for joint in root.findall("joint"):
        kind, limit = joint.get("type"), joint.find("limit")
        # both bounds written out: a <limit> without them (URDF's default 0, 0) means "not given"
        if kind not in (REVOLUTE, PRISMATIC) or limit is None or None in (limit.get("lower"), limit.get("upper")):
            continue
        try:
            lower, upper = float(limit.get("lower")), float(limit.get("upper"))
        except ValueError:
            continue
        if lower != upper or _placeholder_limit(limit):
            continue
        origin = joint.find("origin")
        if origin is None:
            origin = etree.SubElement(joint, "origin")
        axis_el = joint.find("axis")
        axis = _floats(axis_el.get("xyz") if axis_el is not None else "1 0 0", 3)
        axis = axis / np.linalg.norm(axis)
        rot, xyz = _rpy(origin.get("rpy")), _floats(origin.get("xyz"), 3)
        if kind == REVOLUTE:
            rot = rot @ pin.AngleAxis(lower, axis).matrix()
        else:
            xyz = xyz + rot @ axis * lower
        origin.set("xyz", " ".join(repr(float(v)) for v in xyz))
        origin.set("rpy", " ".join(repr(float(v)) for v in pin.rpy.matrixToRpy(rot)))
        joint.set("type", "fixed")
        for tag in ("axis", "limit", "dynamics", "safety_controller", "mimic", "calibration"):
            for el in joint.findall(tag):
                joint.remove(el)
        where = f"at {lower:g} rad" if kind == REVOLUTE else f"at {lower:g} m"
        warnings.append(f'joint "{joint.get("name")}": {kind} with lower == upper cannot move; '
                        f"treated as fixed {where} (write type=\"fixed\" to silence this)")
    if not warnings:
        return xml, []
    return etree.tostring(root, encoding="unicode"), warnings


def _has_world_root(root: etree._Element) -> bool:
    """True when the URDF's root link is a massless ``world`` fixed to the robot."""
    children = {j.find("child").get("link") for j in root.iter("joint") if j.find("child") is not None}
    roots = [lk.get("name") for lk in root.iter("link") if lk.get("name") not in children]
    if len(roots) != 1 or roots[0] != "world":
        return False
    return any(
        j.find("parent") is not None and j.find("parent").get("link") == "world" and j.get("type") == "fixed"
        for j in root.iter("joint")
    )


def _root_is_floating_joint(root: etree._Element) -> bool:
    return any(j.get("type") == "floating" for j in root.iter("joint"))


def build_robot(
    xml: str,
    *,
    name: str,
    source: str,
    sha256: str,
    fixed_base: bool | None = None,
    source_lines: dict[tuple[str, str], int] | None = None,
) -> Robot:
    """Build the pinocchio model of a validated URDF and its joint tree.

    ``fixed_base=None`` means floating base unless the URDF roots the robot in a fixed ``world`` link.
    Geometry and meshes are never loaded.
    """
    root = parse_urdf(xml)
    if fixed_base is None:
        fixed_base = _has_world_root(root)
    if fixed_base or _root_is_floating_joint(root):
        model = pin.buildModelFromXML(xml)
        floating = model.njoints > 1 and model.joints[1].shortname() == "JointModelFreeFlyer"
    else:
        model = pin.buildModelFromXML(xml, pin.JointModelFreeFlyer())
        floating = True
    return robot_from_model(
        model, name=name, source=source, sha256=sha256, floating=floating,
        urdf_inertials=_urdf_inertials(root), source_lines=source_lines,
    )


def robot_from_model(
    model: pin.Model,
    *,
    name: str | None = None,
    source: str = "<pinocchio model>",
    sha256: str = "",
    floating: bool | None = None,
    urdf_inertials: dict | None = None,
    source_lines: dict[tuple[str, str], int] | None = None,
) -> Robot:
    """Wrap a pinocchio model; a free-flyer joint 1 makes it a floating-base robot."""
    if floating is None:
        floating = model.njoints > 1 and model.joints[1].shortname() == "JointModelFreeFlyer"
    base_id = 1 if floating else 0
    data = model.createData()
    pin.forwardKinematics(model, data, pin.neutral(model))
    links_of: dict[int, list[str]] = {}
    link_inertials: dict[str, LinkInertial] = {}
    urdf_inertials = urdf_inertials or {}
    for frame in model.frames:
        if frame.type != pin.FrameType.BODY:
            continue
        links_of.setdefault(frame.parentJoint, []).append(frame.name)
        if frame.name in urdf_inertials:
            mass, com_in_link, inertia = urdf_inertials[frame.name]
            com_placement = frame.placement * com_in_link
            rot = com_placement.rotation
            link_inertials[frame.name] = LinkInertial(
                frame.name, mass, com_placement.translation.copy(), rot @ inertia @ rot.T
            )

    joints: list[Joint] = []
    index_of_pin: dict[int, int] = {base_id: -1}
    for jid in range(base_id + 1, model.njoints):
        jm = model.joints[jid]
        short = jm.shortname().replace("JointModel", "")
        jtype = _PIN_TYPES.get(short)
        if jtype is None:
            raise UnsupportedDescription(
                source, [(f'joint "{model.names[jid]}"', f"joint type {short} is not supported "
                          "(morphoid handles revolute, continuous and prismatic joints, and "
                          "ball joints from MJCF)")]
            )
        parent = model.parents[jid]
        if parent not in index_of_pin:
            raise UnsupportedDescription(
                source, [(f'joint "{model.names[jid]}"', "is not below the base body")]
            )
        motion = np.asarray(data.joints[jid].S).reshape(6, -1)[:, 0]
        axis = motion[3:] if jtype != PRISMATIC else motion[:3]
        axis = np.zeros(3) if jtype == BALL else axis / np.linalg.norm(axis)
        lo = float(model.lowerPositionLimit[jm.idx_q]) if jm.nq == 1 else -np.inf
        hi = float(model.upperPositionLimit[jm.idx_q]) if jm.nq == 1 else np.inf
        joints.append(Joint(
            name=model.names[jid], type=jtype, pin_id=jid, idx_q=jm.idx_q, idx_v=jm.idx_v,
            nq=jm.nq, nv=jm.nv, parent=index_of_pin[parent], axis_local=axis,
            lower=lo, upper=hi, links=tuple(links_of.get(jid, ())),
        ))
        index_of_pin[jid] = len(joints) - 1
    return Robot(
        name=name or model.name or "robot", source=source, sha256=sha256, model=model,
        floating_base=floating,
        joints=tuple(joints), base_links=tuple(links_of.get(base_id, ())),
        link_inertials=link_inertials, source_lines=dict(source_lines or {}),
    )
