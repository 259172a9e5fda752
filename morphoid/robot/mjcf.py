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
- the lines of every ``<body>`` and ``<joint>``, for ``check --format github``;
- what pinocchio does not read (``<include>``, ``<replicate>``, ``<frame>``, unnamed bodies,
  several joints in one body) is expanded first by :mod:`morphoid.robot.mjcf_expand`, and
  pinocchio reads the expanded text.

Body and joint names may coincide (cassie): frames are always looked up with their type.
"""

from __future__ import annotations

import dataclasses
import hashlib
import tempfile
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pinocchio as pin
from lxml import etree

from morphoid.errors import DescriptionError, RobotNotFound, UnsupportedDescription
from morphoid.robot.mjcf_expand import (
    SOURCE_ATTRIBUTE,
    check_numbers,
    element_label,
    expand_includes,
    expand_mjcf,
    floats,
    orientation,
    parse_mjcf,
    serialize,
    where,
)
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
    source: str = ""  # the included file it is written in ("": the top file)

    @property
    def where(self) -> str:
        """``line N`` or ``line N of part.xml``."""
        return f"line {self.line}" + (f" of {self.source}" if self.source else "")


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
    source: str = ""  # the included file it is written in ("": the top file)

    @property
    def where(self) -> str:
        """``line N`` or ``line N of part.xml``."""
        return f"line {self.line}" + (f" of {self.source}" if self.source else "")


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
    unsupported_tags: tuple[tuple[str, int], ...] = ()  # <attach>
    read_problems: tuple[tuple[str, str], ...] = ()  # (element, message): errors found reading
    expanded_xml: bytes | None = field(default=None, repr=False)  # what pinocchio reads, if changed
    warnings: tuple[str, ...] = ()
    meshes: dict[str, dict[str, str]] = field(default_factory=dict, repr=False)  # <asset><mesh> by name

    @property
    def free_joint(self) -> MjcfJoint | None:
        """The free joint of the file, if any (validation allows one, on a top-level body)."""
        return next((j for b in self.bodies for j in b.joints if j.type == "free"), None)


def read_mjcf(path: str | Path) -> MjcfDescription:
    """Parse an MJCF file, expand it (:mod:`morphoid.robot.mjcf_expand`) and resolve its classes.

    Nothing is validated here but what the expansion needs: problems found while reading (unknown
    classes, compiler settings, numbers) are kept in ``read_problems`` for mjcf_validation.
    """
    path = Path(path)
    if not path.is_file():
        raise RobotNotFound(f"{path}: no such file")
    data = path.read_bytes()
    root = parse_mjcf(data, path)
    if root.tag != "mujoco":
        fix = ("rename it to .urdf" if root.tag == "robot"
               else 'an MJCF file is one <mujoco model="..."> element')
        raise DescriptionError(str(path), [("mujoco", f"root element is <{root.tag}>, not "
                                                      f"<mujoco>; {fix}")])
    _check_size(root, path)
    included = expand_includes(root, path)
    _check_size(root, path)
    xml = data.decode("utf-8-sig")
    digest = hashlib.sha256(xml.encode("utf-8"))
    for text in included:  # an included file is part of the description
        digest.update(text)
    compiler: dict[str, str] = {}
    for el in root.iter("compiler"):
        compiler.update(_own(el))
    problems = _compiler_problems(compiler)
    angle_scale = 1.0 if compiler.get("angle", "degree") == "radian" else np.pi / 180
    eulerseq = compiler.get("eulerseq", "xyz")
    reader = _Reader(root, compiler, angle_scale)
    problems += reader.problems
    problems += check_numbers(root, reader.resolve, compiler)
    expanded, named = None, []
    if not problems:
        changed, named = expand_mjcf(root, path, reader.resolve, angle_scale, eulerseq)
        _check_size(root, path)
        if changed or included:
            expanded = serialize(root)
    bodies: list[MjcfBody] = []
    for world in root.iter("worldbody"):
        for body in world:
            if body.tag == "body":
                reader.body(body, None, "main", bodies)
    equalities = tuple((el.tag, _own(el), el.sourceline)
                       for eq in root.iter("equality") if eq.getparent().tag != "default"
                       for el in eq if isinstance(el.tag, str))
    lines: dict[tuple[str, str], int] = {}
    for body in bodies:
        if not body.source:
            lines.setdefault(("link", body.name), body.line)
        for joint in body.joints:
            if not joint.source:
                lines.setdefault(("joint", joint.name), joint.line)
    meshes = {}  # MuJoCo names an unnamed mesh asset after its file's stem
    for asset in root.iter("asset"):
        for el in asset.iter("mesh"):
            attrs = reader.attrs(el, "main")
            meshes.setdefault(attrs.get("name") or Path(attrs.get("file", "")).stem, attrs)
    unsupported = tuple((el.tag, el.sourceline) for el in root.iter("frame", "replicate",
                                                                    "attach"))
    warnings: tuple[str, ...] = ()
    if named:
        listed = ", ".join(f'"{name}" ({at})' for at, name in named[:6])
        more = f" and {len(named) - 6} more" if len(named) > 6 else ""
        warnings = (f"{len(named)} bod{'ies' if len(named) > 1 else 'y'} without a name, named "
                    f"after the parent and the place among its bodies: {listed}{more}; write "
                    '<body name="..."> to choose the names',)
    return MjcfDescription(
        path=path, name=root.get("model", ""), xml=xml, sha256=digest.hexdigest(),
        angle_scale=angle_scale, compiler=compiler, bodies=tuple(bodies), equalities=equalities,
        source_lines=lines, unsupported_tags=unsupported, read_problems=tuple(problems),
        expanded_xml=expanded, warnings=warnings, meshes=meshes,
    )


def _own(el) -> dict[str, str]:
    return {k: v for k, v in el.attrib.items() if k != SOURCE_ATTRIBUTE}


_COMPILER_WORDS = {"angle": ("degree", "radian"), "autolimits": ("true", "false"),
                   "inertiafromgeom": ("true", "false", "auto")}


def _compiler_problems(compiler: dict[str, str]) -> list[tuple[str, str]]:
    """Compiler settings MuJoCo refuses, which morphoid would otherwise read as a default."""
    problems = []
    for key, words in _COMPILER_WORDS.items():
        if key in compiler and compiler[key] not in words:
            problems.append(("compiler", f'{key}="{compiler[key][:40]}" is not '
                                         f"{' or '.join(words)}; write one of them"))
    seq = compiler.get("eulerseq", "xyz")
    if len(seq) != 3 or any(c not in "xyzXYZ" for c in seq):
        problems.append(("compiler", f'eulerseq="{seq[:40]}" is not three of x, y, z, X, Y, Z; '
                                     'write e.g. eulerseq="xyz"'))
    group = compiler.get("inertiagrouprange", "0 5").split()
    if len(group) != 2 or not all(g.lstrip("-").isdigit() for g in group):
        problems.append(("compiler", f'inertiagrouprange="{compiler["inertiagrouprange"][:40]}" '
                                     'is not two whole numbers; write e.g. inertiagrouprange="0 5"'))
    return problems


class _Reader:
    """Default classes (``<default class>``, ``childclass``, ``class``) and body parsing."""

    def __init__(self, root, compiler: dict[str, str], angle_scale: float):
        self.compiler, self.angle_scale = compiler, angle_scale
        self.classes: dict[str, dict[str, dict[str, str]]] = {}
        self.class_lines: dict[str, str] = {}
        self.problems: list[tuple[str, str]] = []
        for default in root.findall("default"):
            self._defaults(default, {})
        self.classes.setdefault("main", {})
        for world in root.iter("worldbody"):
            for el in world.iter(etree.Element):
                for key in ("class", "childclass"):
                    name = el.get(key)
                    if name is not None and name not in self.classes:
                        self.problems.append((element_label(el),
                                              f'{key}="{name[:60]}" names no <default class>; '
                                              f'define <default class="{name[:60]}"> or fix the '
                                              "name"))

    def _defaults(self, default, inherited: dict[str, dict[str, str]]) -> None:
        tables = {tag: dict(attrs) for tag, attrs in inherited.items()}
        for child in default:
            if isinstance(child.tag, str) and child.tag != "default":
                tables.setdefault(child.tag, {}).update(_own(child))
        name = default.get("class", "main")
        if name in self.classes:
            self.problems.append((f'<default class="{name[:60]}"> ({where(default)})',
                                  f"repeats the class of {self.class_lines[name]} (MuJoCo "
                                  "refuses this); give each default class a unique name"))
        self.classes.setdefault(name, tables)
        self.class_lines.setdefault(name, where(default))
        for child in default.findall("default"):
            self._defaults(child, tables)

    def attrs(self, el, active: str) -> dict[str, str]:
        """The element's attributes over those of its class (or the enclosing childclass)."""
        tables = self.classes.get(el.get("class", active), self.classes["main"])
        return {**tables.get(el.tag, {}), **_own(el)}

    def resolve(self, el) -> dict[str, str]:
        """:meth:`attrs` under the childclass of the nearest enclosing body or frame."""
        active, parent = "main", el.getparent()
        while parent is not None:
            if parent.get("childclass") in self.classes:
                active = parent.get("childclass")
                break
            parent = parent.getparent()
        return self.attrs(el, active)

    def body(self, el, parent: str | None, active: str, out: list[MjcfBody]) -> None:
        active = el.get("childclass", active)
        name = el.get("name") or f"body #{len(out) + 1}"
        joints = []
        for child in el:
            if child.tag == "freejoint":
                joints.append(MjcfJoint(child.get("name") or f"{name}_free", "free",
                                        child.sourceline, (), False, (0.0, 0.0), 0.0,
                                        child.get(SOURCE_ATTRIBUTE, "")))
            elif child.tag == "joint":
                joints.append(self.joint(child, name, active, len(joints)))
        inertial = el.find("inertial")
        geoms = tuple(self.attrs(g, active) for g in el.findall("geom"))
        body = MjcfBody(name=name, line=el.sourceline, parent=parent, joints=tuple(joints),
                        mass=None, geoms=geoms, source=el.get(SOURCE_ATTRIBUTE, ""))
        if inertial is not None and self.compiler.get("inertiafromgeom") != "true":
            body = dataclasses.replace(body, **self.inertial(inertial))
        out.append(body)
        for child in el.findall("body"):
            self.body(child, name, active, out)

    def joint(self, el, body: str, active: str, index: int) -> MjcfJoint:
        a = self.attrs(el, active)
        kind = a.get("type", "hinge")
        scale = self.angle_scale if kind in ("hinge", "ball") else 1.0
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
            source=el.get(SOURCE_ATTRIBUTE, ""),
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


_floats = floats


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
        model = _pinocchio_model(description)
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


def _pinocchio_model(description: MjcfDescription) -> pin.Model:
    """The pinocchio model of the file, or of its expansion (written to a temporary file)."""
    if description.expanded_xml is None:
        return pin.buildModelFromMJCF(str(description.path))  # never a root joint (docstring)
    with tempfile.TemporaryDirectory(prefix="morphoid-mjcf-") as folder:
        expanded = Path(folder) / description.path.name
        expanded.write_bytes(description.expanded_xml)
        return pin.buildModelFromMJCF(str(expanded))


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
