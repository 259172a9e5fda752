"""Read a MuJoCo (MJCF) description: the body tree with its defaults resolved, and its robot.

pinocchio reads MJCF (``buildModelFromMJCF``) without the mesh files; this module adds what it
gets wrong or leaves out, measured on MuJoCo Menagerie (``README.md``, *MJCF input*):

- the free joint: ``<freejoint/>`` (or ``<joint type="free">``) becomes pinocchio joint 1; no root
  joint is ever passed, and its ``+-1.01`` position limits are never used;
- hinge and slide ``ref``: pinocchio's q equals MuJoCo's qpos, but its limits come out as
  ``range - ref``; the limits are set back to ``range``;
- the inertia of each body as written (``<inertial>``, or from primitive geoms through pinocchio),
  so diagnoses name MJCF bodies; a body whose inertia would come from a mesh is refused by
  :mod:`morphoid.robot.mjcf_validation` (pinocchio silently gives it 1 kg and a unit inertia);
- the lines of every ``<body>`` and ``<joint>``, for ``check --format github``.

Body and joint names may coincide (cassie): frames are always looked up with their type.
"""

from __future__ import annotations

import dataclasses
import hashlib
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pinocchio as pin
from lxml import etree

from morphoid.errors import DescriptionError, RobotNotFound, UnsupportedDescription
from morphoid.robot.model import LinkInertial, LoopConstraint, Robot, robot_from_model

__all__ = [
    "MjcfBody",
    "MjcfDescription",
    "MjcfJoint",
    "build_mjcf_robot",
    "loop_constraints",
    "read_mjcf",
]

MJCF_JOINT_TYPES = ("hinge", "slide", "ball", "free")


@dataclass(frozen=True)
class MjcfJoint:
    """A ``<joint>`` or ``<freejoint>`` with its default class applied; angles in radians."""

    name: str  # as pinocchio names it: unnamed, "<body>_free" (<freejoint/>) or "<body>Joint_<k>"
    type: str  # hinge | slide | ball | free, or whatever the file wrote
    line: int
    axis: tuple[float, ...]
    limited: bool
    range: tuple[float, float]  # [rad] for hinges, [m] for slides
    ref: float


@dataclass(frozen=True)
class MjcfBody:
    """A ``<body>``: its joints, its ``<inertial>`` (None without) and its geoms' mass sources."""

    name: str
    line: int
    parent: str | None  # None for a body directly in <worldbody>
    joints: tuple[MjcfJoint, ...]
    mass: float | None  # <inertial mass>, None without <inertial>
    inertial_pos: np.ndarray | None = field(default=None, repr=False)
    inertial_rot: np.ndarray | None = field(default=None, repr=False)  # inertial frame in body
    inertia: np.ndarray | None = field(default=None, repr=False)  # (3, 3) in the inertial frame
    geoms: tuple[dict[str, str], ...] = field(default=(), repr=False)  # resolved attributes


@dataclass(frozen=True)
class MjcfDescription:
    """An MJCF file: its text, compiler settings, bodies in document order and elements by line."""

    path: Path
    name: str
    xml: str
    sha256: str
    angle_scale: float  # radians per unit of the file's angles (1, or pi/180 for degrees)
    compiler: dict[str, str]
    bodies: tuple[MjcfBody, ...]
    equalities: tuple[tuple[str, dict[str, str], int], ...]  # (tag, attributes, line)
    source_lines: dict[tuple[str, str], int] = field(repr=False)
    unsupported_tags: tuple[tuple[str, int], ...] = ()  # <include>, <frame>, <replicate>...

    @property
    def free_joint(self) -> MjcfJoint | None:
        """The free joint of the file, if any (validation allows one, on a top-level body)."""
        return next((j for b in self.bodies for j in b.joints if j.type == "free"), None)


def read_mjcf(path: str | Path) -> MjcfDescription:
    """Parse an MJCF file and resolve its default classes (no validation: see mjcf_validation)."""
    path = Path(path)
    if not path.is_file():
        raise RobotNotFound(f"{path}: no such file")
    try:
        xml = path.read_bytes().decode("utf-8-sig")
    except UnicodeDecodeError as e:
        raise DescriptionError(str(path), [("mujoco", f"is not UTF-8 text ({e.reason} at byte "
                                                      f"{e.start}); save the file as UTF-8")]) from e
    parser = etree.XMLParser(resolve_entities=False, no_network=True, remove_comments=True)
    try:
        root = etree.fromstring(xml.encode("utf-8"), parser)
    except etree.XMLSyntaxError as e:
        line, column = e.position
        raise DescriptionError(str(path), [("mujoco", f"not well-formed XML at line {line}, "
                                                      f"column {column}: {e.msg}; fix the XML "
                                                      "syntax")]) from None
    if root.tag != "mujoco":
        fix = ("rename it to .urdf" if root.tag == "robot"
               else 'an MJCF file is one <mujoco model="..."> element')
        raise DescriptionError(str(path), [("mujoco", f"root element is <{root.tag}>, not "
                                                      f"<mujoco>; {fix}")])
    _check_size(root, path)
    compiler: dict[str, str] = {}
    for el in root.iter("compiler"):
        compiler.update(el.attrib)
    angle_scale = 1.0 if compiler.get("angle", "degree") == "radian" else np.pi / 180
    reader = _Reader(root, compiler, angle_scale)
    bodies: list[MjcfBody] = []
    for world in root.iter("worldbody"):
        for body in world:
            if body.tag == "body":
                reader.body(body, None, "main", bodies)
    equalities = tuple((el.tag, dict(el.attrib), el.sourceline)
                       for eq in root.iter("equality") if eq.getparent().tag != "default"
                       for el in eq if isinstance(el.tag, str))
    lines: dict[tuple[str, str], int] = {}
    for body in bodies:
        lines.setdefault(("link", body.name), body.line)
        for joint in body.joints:
            lines.setdefault(("joint", joint.name), joint.line)
    unsupported = tuple((el.tag, el.sourceline) for el in root.iter("include", "frame", "replicate",
                                                                    "attach"))
    return MjcfDescription(
        path=path, name=root.get("model", ""), xml=xml,
        sha256=hashlib.sha256(xml.encode("utf-8")).hexdigest(), angle_scale=angle_scale,
        compiler=compiler, bodies=tuple(bodies), equalities=equalities, source_lines=lines,
        unsupported_tags=unsupported,
    )


class _Reader:
    """Default classes (``<default class>``, ``childclass``, ``class``) and body parsing."""

    def __init__(self, root, compiler: dict[str, str], angle_scale: float):
        self.compiler, self.angle_scale = compiler, angle_scale
        self.classes: dict[str, dict[str, dict[str, str]]] = {}
        for default in root.findall("default"):
            self._defaults(default, {})
        self.classes.setdefault("main", {})
        self.unnamed = 0

    def _defaults(self, default, inherited: dict[str, dict[str, str]]) -> None:
        tables = {tag: dict(attrs) for tag, attrs in inherited.items()}
        for child in default:
            if isinstance(child.tag, str) and child.tag != "default":
                tables.setdefault(child.tag, {}).update(child.attrib)
        self.classes[default.get("class", "main")] = tables
        for child in default.findall("default"):
            self._defaults(child, tables)

    def attrs(self, el, active: str) -> dict[str, str]:
        """The element's attributes over those of its class (or the enclosing childclass)."""
        tables = self.classes.get(el.get("class", active), self.classes["main"])
        return {**tables.get(el.tag, {}), **el.attrib}

    def body(self, el, parent: str | None, active: str, out: list[MjcfBody]) -> None:
        active = el.get("childclass", active)
        name = el.get("name")
        if not name:
            self.unnamed += 1
            name = f"body #{self.unnamed}"
        joints = []
        for child in el:
            if child.tag == "freejoint":
                joints.append(MjcfJoint(child.get("name") or f"{name}_free", "free",
                                        child.sourceline, (), False, (0.0, 0.0), 0.0))
            elif child.tag == "joint":
                joints.append(self.joint(child, name, active, len(joints)))
        inertial = el.find("inertial")
        geoms = tuple(self.attrs(g, active) for g in el.findall("geom"))
        body = MjcfBody(name=name, line=el.sourceline, parent=parent, joints=tuple(joints),
                        mass=None, geoms=geoms)
        if inertial is not None and self.compiler.get("inertiafromgeom") != "true":
            body = dataclasses.replace(body, **self.inertial(inertial))
        out.append(body)
        for child in el.findall("body"):
            self.body(child, name, active, out)

    def joint(self, el, body: str, active: str, index: int) -> MjcfJoint:
        a = self.attrs(el, active)
        kind = a.get("type", "hinge")
        scale = self.angle_scale if kind == "hinge" else 1.0
        rng = _floats(a.get("range")) or (0.0, 0.0)
        limited = a.get("limited", "auto")
        if limited == "auto":
            is_limited = self.compiler.get("autolimits", "true") == "true" and "range" in a
        else:
            is_limited = limited == "true"
        return MjcfJoint(
            name=el.get("name") or f"{body}Joint_{index}", type=kind, line=el.sourceline,
            axis=_floats(a.get("axis")) or (0.0, 0.0, 1.0), limited=is_limited,
            range=tuple(scale * x for x in rng[:2]) if len(rng) >= 2 else (0.0, 0.0),
            ref=scale * ((_floats(a.get("ref")) or (0.0,))[0]),
        )

    def inertial(self, el) -> dict:
        mass = (_floats(el.get("mass")) or (float("nan"),))[0]
        pos = np.array(_floats(el.get("pos")) or (0.0, 0.0, 0.0))[:3]
        full = _floats(el.get("fullinertia"))
        if full is not None and len(full) == 6:
            xx, yy, zz, xy, xz, yz = full
            tensor, rot = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]]), np.eye(3)
        else:
            diag = _floats(el.get("diaginertia"))
            tensor = np.diag(diag) if diag is not None and len(diag) == 3 else None
            rot = orientation(el.attrib, self.angle_scale, self.compiler.get("eulerseq", "xyz"))
        return {"mass": mass, "inertial_pos": pos, "inertial_rot": rot, "inertia": tensor}


def _check_size(root, path: Path) -> None:
    """The URDF limits (``validation.MAX_JOINTS``), before the recursive body walk and pinocchio."""
    from morphoid.robot.validation import MAX_JOINTS, MAX_LINKS

    n_joints = sum(1 for el in root.iter("joint", "freejoint") if el.getparent().tag != "default")
    n_bodies = sum(1 for _ in root.iter("body"))
    if n_joints > MAX_JOINTS or n_bodies > MAX_LINKS:
        raise DescriptionError(str(path), [("mujoco", f"has {n_joints} joints and {n_bodies} bodies, over "
                                                      f"morphoid's limit of {MAX_JOINTS} joints ({MAX_LINKS} "
                                                      "bodies); split the model")])


def orientation(attrs, angle_scale: float, eulerseq: str = "xyz") -> np.ndarray:
    """The rotation an MJCF element's ``quat``/``axisangle``/``euler``/``xyaxes``/``zaxis`` gives.

    ``quat`` is w x y z; ``euler`` follows ``compiler eulerseq`` (lower case: rotating axes, upper
    case: fixed axes), in the compiler's angle unit like ``axisangle``.
    """
    if (q := _floats(attrs.get("quat"))) is not None and len(q) == 4:
        return pin.Quaternion(q[0], q[1], q[2], q[3]).normalized().matrix()
    if (aa := _floats(attrs.get("axisangle"))) is not None and len(aa) == 4:
        axis = np.array(aa[:3]) / np.linalg.norm(aa[:3])
        return pin.exp3(axis * aa[3] * angle_scale)
    if (eu := _floats(attrs.get("euler"))) is not None and len(eu) == 3:
        rot = np.eye(3)
        for axis_name, angle in zip(eulerseq, eu):
            step = pin.exp3(np.eye(3)["xyz".index(axis_name.lower())] * angle * angle_scale)
            rot = rot @ step if axis_name.islower() else step @ rot
        return rot
    if (xy := _floats(attrs.get("xyaxes"))) is not None and len(xy) == 6:
        x = np.array(xy[:3]) / np.linalg.norm(xy[:3])
        y = np.array(xy[3:]) - np.dot(xy[3:], x) * x
        y /= np.linalg.norm(y)
        return np.column_stack([x, y, np.cross(x, y)])
    if (z := _floats(attrs.get("zaxis"))) is not None and len(z) == 3:
        z = np.array(z) / np.linalg.norm(z)
        return pin.Quaternion.FromTwoVectors(np.array([0.0, 0.0, 1.0]), z).matrix()
    return np.eye(3)


def _floats(text: str | None) -> tuple[float, ...] | None:
    if text is None:
        return None
    try:
        return tuple(float(x) for x in text.split())
    except ValueError:
        return None


# --- the robot --------------------------------------------------------------------------------


def build_mjcf_robot(description: MjcfDescription, *, name: str, source: str,
                     fixed_base: bool | None = None) -> Robot:
    """Build the pinocchio model of a validated MJCF file and its joint tree.

    The base floats exactly when the file has a free joint; ``fixed_base`` may only confirm that.
    """
    path = description.path
    free = description.free_joint
    if fixed_base is not None and fixed_base == (free is not None):
        if free is not None:
            raise UnsupportedDescription(str(path), [(
                f'joint "{free.name}" (line {free.line})',
                "is a free joint, so the base floats; drop fixed_base=True, or remove the free joint "
                "to analyse the robot with its base fixed")])
        raise UnsupportedDescription(str(path), [(
            "worldbody", "has no free joint, so MuJoCo fixes the base to the world; add "
            "<freejoint/> to the root body for a floating base")])
    try:
        model = pin.buildModelFromMJCF(str(path))  # never a root joint (module docstring)
    except (RuntimeError, ValueError) as e:
        text = str(e).rsplit("message:", 1)[-1]  # pinocchio prefixes its source file and line
        raise DescriptionError(str(path), [("mujoco", f"pinocchio cannot read it: "
                                                      f"{' '.join(text.split())}")]) from e
    floating = model.njoints > 1 and model.joints[1].shortname() == "JointModelFreeFlyer"
    _set_limits(model, description)
    robot = robot_from_model(model, name=name, source=source, sha256=description.sha256,
                             floating=floating, source_lines=description.source_lines)
    return dataclasses.replace(robot, link_inertials=_body_inertials(model, description),
                               source_format="mjcf", loops=loop_constraints(description))


def loop_constraints(description: MjcfDescription) -> tuple[LoopConstraint, ...]:
    """The ``<equality connect|weld>`` between bodies, body2 "world" or absent as "".

    Site-based constraints, and those whose body1 is the world, are not read.
    """
    out = []
    for tag, attrs, line in description.equalities:
        if tag in ("connect", "weld") and attrs.get("body1", "world") != "world":
            anchor = (_floats(attrs.get("anchor")) or (0.0, 0.0, 0.0)) if tag == "connect" else ()
            body2 = attrs.get("body2", "world")
            out.append(LoopConstraint(tag, attrs["body1"], "" if body2 == "world" else body2,
                                      tuple(float(x) for x in (*anchor, 0.0, 0.0, 0.0)[:3]), line))
    return tuple(out)


def _set_limits(model: pin.Model, description: MjcfDescription) -> None:
    """Position limits of hinges and slides from ``range`` (pinocchio subtracts ``ref``)."""
    lower, upper = model.lowerPositionLimit.copy(), model.upperPositionLimit.copy()
    for joint in _joints(description):
        if joint.type not in ("hinge", "slide") or not model.existJointName(joint.name):
            continue
        jm = model.joints[model.getJointId(joint.name)]
        if jm.nq != 1:
            continue
        lower[jm.idx_q], upper[jm.idx_q] = joint.range if joint.limited else (-np.inf, np.inf)
    model.lowerPositionLimit, model.upperPositionLimit = lower, upper


def _joints(description: MjcfDescription) -> Iterator[MjcfJoint]:
    for body in description.bodies:
        yield from body.joints


def _body_inertials(model: pin.Model, description: MjcfDescription) -> dict[str, LinkInertial]:
    """Each body's own mass, CoM and inertia in its pinocchio joint's frame.

    From ``<inertial>`` when written; a body without one takes what pinocchio computed from its
    geoms (the joint's inertia minus the other bodies on it), when it is the only such body.
    """
    by_name = {b.name: b for b in description.bodies}
    out: dict[str, LinkInertial] = {}
    derived: dict[int, list[str]] = {}
    known: dict[int, pin.Inertia] = {}
    for frame in model.frames:
        body = by_name.get(frame.name)
        if frame.type != pin.FrameType.BODY or body is None:
            continue
        jid = frame.parentJoint
        if body.mass is None or body.inertia is None:
            if body.geoms:
                derived.setdefault(jid, []).append(body.name)
            continue
        placement = frame.placement * pin.SE3(body.inertial_rot, body.inertial_pos)
        rot = placement.rotation
        inertia = rot @ body.inertia @ rot.T
        out[body.name] = LinkInertial(body.name, float(body.mass), placement.translation.copy(),
                                      inertia)
        part = pin.Inertia(float(body.mass), placement.translation.copy(), inertia)
        known[jid] = known[jid] + part if jid in known else part
    for jid, names in derived.items():
        if len(names) != 1:
            continue  # several geom-derived bodies on one joint: their split is unknown
        rest = model.inertias[jid] - known[jid] if jid in known else model.inertias[jid]
        if rest.mass > 0:
            out[names[0]] = LinkInertial(names[0], float(rest.mass), rest.lever.copy(),
                                         rest.inertia.copy())
    return out
