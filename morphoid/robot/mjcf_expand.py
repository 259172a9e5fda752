"""Expand an MJCF tree to the plain body tree pinocchio and morphoid read, as MuJoCo compiles it.

In order (:func:`expand_mjcf`):

- ``<include file>``: the children of the included file's root replace the element. The path is
  relative to the including file (then, as MuJoCo reads it, to the top file's folder) and must stay
  inside the top file's folder tree; absolute paths, cycles, more than ``MAX_INCLUDE_DEPTH``
  levels, ``MAX_INCLUDES`` files or ``MAX_INCLUDED_BYTES`` are refused.
- ``<replicate count offset euler sep>``: copy k (k = 0 .. count-1) of the children is placed at
  T^k, T the replicate's (offset, euler), and every name in it gets ``sep`` and k written with as
  many digits as ``count`` has (MuJoCo's suffixes: ``leg-00`` .. ``leg-09`` for a count of 10).
- ``<frame>``: a pose (and a ``childclass``) composed into its children, then removed.
- unnamed bodies are named ``<parent>_body<k>``, the parent's k-th child body (``world`` for the
  top level), and several joints in one body become a chain: one massless body per joint but the
  last, all at the body's frame, named ``<body>__<joint>``; the body keeps its last joint, its
  inertia, geoms and children. MuJoCo moves a body by its joints in document order, each about
  its axis in the frame the previous ones turned, which is what the chain does.

Numbers are checked (:func:`check_numbers`) before anything is composed, so a NaN is reported on
the element that holds it. Elements read from an included file carry ``SOURCE_ATTRIBUTE`` (the
file, relative to the top one) until :func:`serialize` removes it.
"""

from __future__ import annotations

import copy
import math
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pinocchio as pin
from lxml import etree

from morphoid.errors import DescriptionError

__all__ = [
    "MAX_INCLUDED_BYTES",
    "MAX_INCLUDES",
    "MAX_INCLUDE_DEPTH",
    "SOURCE_ATTRIBUTE",
    "check_numbers",
    "element_label",
    "expand_includes",
    "expand_mjcf",
    "floats",
    "name_bodies",
    "orientation",
    "parse_mjcf",
    "serialize",
    "where",
]

MAX_INCLUDE_DEPTH = 8  # nested includes (Menagerie scenes use 1-2)
MAX_INCLUDES = 64  # <include> elements expanded in one model
MAX_INCLUDED_BYTES = 64 * 2**20  # bytes of all included files together
SOURCE_ATTRIBUTE = "morphoid-source"

# MuJoCo's mjMINVAL: a positive mass below it is not a mass MuJoCo simulates
MIN_MASS = 1e-15  # [kg]
MAX_LENGTH = 1e6  # [m], [rad]: as validation.MAX_LENGTH for URDF origins
MAX_INERTIAL = 1e9  # [kg], [kg m^2], [kg/m^3]
AXIS_NORM_RANGE = (1e-6, 1e6)  # as validation.AXIS_NORM_RANGE: outside, the direction is noise or inf

_ORIENTATIONS = ("quat", "axisangle", "euler", "xyaxes", "zaxis")
_POSE = {"pos": 3, "quat": 4, "axisangle": 4, "euler": 3, "xyaxes": 6, "zaxis": 3}
_NUMERIC: dict[str, dict[str, int | tuple[int, int]]] = {
    "body": _POSE,
    "frame": _POSE,
    "inertial": {**_POSE, "mass": 1, "diaginertia": 3, "fullinertia": 6},
    "joint": {"pos": 3, "axis": 3, "range": 2, "ref": 1},
    "geom": {**_POSE, "size": (1, 3), "fromto": 6, "mass": 1, "density": 1},
    "site": {**_POSE, "size": (1, 3), "fromto": 6},
    "replicate": {"offset": 3, "euler": 3},
    "connect": {"anchor": 3},  # in <equality>
    "weld": {"anchor": 3, "relpose": 7, "torquescale": 1},
}
_EQUALITY = ("connect", "weld")
_NONNEGATIVE = {"mass", "density", "size"}
_BOUNDS = {"pos": (MAX_LENGTH, "m"), "fromto": (MAX_LENGTH, "m"), "size": (MAX_LENGTH, "m"),
           "offset": (MAX_LENGTH, "m"), "anchor": (MAX_LENGTH, "m"),
           "euler": (MAX_LENGTH, "of the compiler's angle unit"),
           "axisangle": (MAX_LENGTH, ""), "range": (MAX_LENGTH, ""), "ref": (MAX_LENGTH, ""),
           "mass": (MAX_INERTIAL, "kg"), "density": (MAX_INERTIAL, "kg/m^3"),
           "diaginertia": (MAX_INERTIAL, "kg m^2"), "fullinertia": (MAX_INERTIAL, "kg m^2")}

Resolve = Callable[[etree._Element], dict[str, str]]


def floats(text: str | None) -> tuple[float, ...] | None:
    """The numbers of an attribute value; None if absent or not numbers."""
    if text is None:
        return None
    try:
        return tuple(float(x) for x in text.split())
    except ValueError:
        return None


def where(el) -> str:
    """``line N``, or ``line N of part.xml`` for an element read from an included file."""
    source = el.get(SOURCE_ATTRIBUTE)
    return f"line {el.sourceline}" + (f" of {source}" if source else "")


def _fail(path: Path, element: str, message: str) -> DescriptionError:
    return DescriptionError(str(path), [(element, message)])


def parse_mjcf(data: bytes, path: Path, top: Path | None = None) -> etree._Element:
    """Parse MJCF bytes safely (no entities, no network); one-line errors naming ``path``."""
    shown = path if top is None else top
    prefix = "" if top is None else f"{path.name}: "
    try:
        xml = data.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        raise _fail(shown, "mujoco", f"{prefix}is not UTF-8 text ({e.reason} at byte {e.start}); "
                                     "save the file as UTF-8") from e
    if "<!ENTITY" in xml:
        raise _fail(shown, "mujoco", f"{prefix}declares XML entities (<!ENTITY ...>), which MuJoCo "
                                     "does not read and morphoid never expands; write the values "
                                     "out")
    parser = etree.XMLParser(resolve_entities=False, no_network=True, remove_comments=True)
    try:
        return etree.fromstring(xml.encode("utf-8"), parser)
    except etree.XMLSyntaxError as e:
        line, column = e.position
        raise _fail(shown, "mujoco", f"{prefix}not well-formed XML at line {line}, column "
                                     f"{column}: {e.msg}; fix the XML syntax") from None


# --- include ----------------------------------------------------------------------------------


def expand_includes(root, path: Path) -> list[bytes]:
    """Replace every ``<include>`` by its file's content; return the included files' bytes."""
    top_dir = path.parent.resolve()
    state = {"count": 0, "bytes": 0}
    texts: list[bytes] = []

    def visit(tree, folder: Path, stack: tuple[Path, ...]) -> None:
        for inc in list(tree.iter("include")):
            label = f"<include> ({where(inc)})"
            name = inc.get("file")
            if not name:
                raise _fail(path, label, 'has no file; write <include file="part.xml"/>')
            if Path(name).is_absolute() or name.startswith("~") or ":" in name.split("/")[0]:
                raise _fail(path, label, f'file="{name}" is an absolute path; write a path '
                                         "relative to the including file, inside the model's "
                                         "folder")
            candidates = [folder / name, top_dir / name]
            target = next((c for c in candidates if c.exists()), None)
            if target is None:
                raise _fail(path, label, f'file="{name}": no such file (next to the including '
                                         "file or the top file); fix the path")
            resolved = target.resolve()
            if resolved != top_dir and top_dir not in resolved.parents:
                raise _fail(path, label, f'file="{name}" leaves the model\'s folder {top_dir}; '
                                         "keep included files inside it")
            if resolved in stack:
                cycle = " -> ".join(p.name for p in (*stack[stack.index(resolved):], resolved))
                raise _fail(path, label, f'file="{name}" includes itself ({cycle}); remove the '
                                         "include that closes the cycle")
            if len(stack) > MAX_INCLUDE_DEPTH:
                raise _fail(path, label, f"nests includes over {MAX_INCLUDE_DEPTH} levels deep; "
                                         "flatten the includes")
            state["count"] += 1
            if state["count"] > MAX_INCLUDES:
                raise _fail(path, label, f"is over the limit of {MAX_INCLUDES} included files "
                                         "in one model; include each file once")
            if not resolved.is_file():
                raise _fail(path, label, f'file="{name}" is not a regular file; include an MJCF '
                                         "file")
            state["bytes"] += resolved.stat().st_size
            if state["bytes"] > MAX_INCLUDED_BYTES:
                raise _fail(path, label, f"included files are over the {MAX_INCLUDED_BYTES >> 20} "
                                         "MB limit; remove what the dynamics does not need")
            data = resolved.read_bytes()
            texts.append(data)
            relative = resolved.relative_to(top_dir).as_posix()
            sub = parse_mjcf(data, Path(relative), top=path)
            for el in sub.iter(etree.Element):
                if el.get(SOURCE_ATTRIBUTE) is None:
                    el.set(SOURCE_ATTRIBUTE, relative)
            visit(sub, resolved.parent, (*stack, resolved))
            _replace(inc, list(sub))

    visit(root, path.parent, (path.resolve(),))
    if texts:
        _merge_sections(root)
    return texts


_SECTIONS = ("worldbody", "asset", "keyframe", "equality", "contact", "actuator", "tendon",
             "sensor")


def _merge_sections(root) -> None:
    """One of each top-level section, as MuJoCo merges them (pinocchio reads one worldbody)."""
    for tag in _SECTIONS:
        sections = [c for c in root if c.tag == tag]
        for extra in sections[1:]:
            for child in list(extra):
                sections[0].append(child)
            root.remove(extra)


def _replace(el, children) -> None:
    """Put ``children`` where ``el`` is, and remove ``el``."""
    parent = el.getparent()
    index = parent.index(el)
    for offset, child in enumerate(children):
        child.tail = None
        parent.insert(index + offset, child)
    parent.remove(el)


# --- numbers ----------------------------------------------------------------------------------


def check_numbers(root, resolve: Resolve, compiler: dict[str, str]) -> list[tuple[str, str]]:
    """Every malformed, non-finite, out-of-range or degenerate number of the body tree."""
    problems: list[tuple[str, str]] = []
    for world in root.iter("worldbody"):
        for el in world.iter(*(t for t in _NUMERIC if t not in _EQUALITY)):
            _check_element(el, resolve(el), problems)
    for equality in root.iter("equality"):
        for el in equality.iter(*_EQUALITY):
            _check_element(el, resolve(el), problems)
    # <tendon> and <default> hold <joint> elements too: only the body tree's are joints
    for el in (j for world in root.iter("worldbody") for j in world.iter("joint")):
        a, label = resolve(el), element_label(el)
        if a.get("limited", "auto") not in ("true", "false", "auto"):
            problems.append((label, f'limited="{a["limited"][:40]}" is not true, false or auto; '
                                    "write one of them"))
        elif a.get("limited") == "true" and "range" not in a and a.get("type") != "free":
            problems.append((label, 'is limited="true" but has no range (MuJoCo refuses the '
                                    'file); write range="lower upper" or drop limited'))
    return problems


def element_label(el) -> str:
    """``body "leg" (line 3)``, ``<geom> (line 4) in body "leg"``: how messages name ``el``."""
    name = el.get("name")
    if el.tag == "inertial" and el.getparent() is not None and el.getparent().tag == "body":
        return f"{element_label(el.getparent())} <inertial>"
    own = f'{el.tag} "{name}" ({where(el)})' if name else f"<{el.tag}> ({where(el)})"
    body = el.getparent()
    if not name and el.tag != "body" and body is not None and body.tag == "body":
        own += f' in body "{body.get("name", "")}"' if body.get("name") else ""
    return own


def _check_element(el, attrs: dict[str, str], problems) -> None:
    label = element_label(el)
    specs = _NUMERIC[el.tag]
    given = [k for k in _ORIENTATIONS if k in el.attrib]
    if len(given) > 1:
        problems.append((label, f"has {' and '.join(given)}, several orientations (MuJoCo refuses "
                                "this); keep one"))
    for attr, count in specs.items():
        raw = attrs.get(attr)
        if raw is None:
            continue
        values = floats(raw)
        low, high = (count, count) if isinstance(count, int) else count
        shown = raw if len(raw) <= 60 else raw[:57] + "..."
        if values is None or not low <= len(values) <= high:
            what = f"{low}" if low == high else f"{low} to {high}"
            problems.append((label, f'{attr}="{shown}" is not {what} number{"s" * (high > 1)}; '
                                    f'write e.g. {attr}="{" ".join(["0"] * low)}"'))
            continue
        if not all(math.isfinite(v) for v in values):
            problems.append((label, f'{attr}="{shown}" is not finite; replace nan/inf by a '
                                    "number"))
            continue
        if el.tag == "inertial" and attr == "mass" and values[0] < 0:
            continue  # mjcf_validation says it with the body's mass
        if attr in _NONNEGATIVE and min(values) < 0:
            problems.append((label, f'{attr}="{shown}" is negative; a {attr} is >= 0'))
            continue
        if attr in _BOUNDS and max(abs(v) for v in values) > _BOUNDS[attr][0]:
            bound, unit = _BOUNDS[attr]
            problems.append((label, f'{attr}="{shown}" exceeds {bound:g}{" " * bool(unit)}{unit}; '
                                    "fix the number (SI units)"))
            continue
        if attr == "mass" and 0 < values[0] < MIN_MASS:
            problems.append((label, f'mass="{shown}" kg is below MuJoCo\'s smallest mass, '
                                    f"{MIN_MASS:g} kg (mjMINVAL); write 0 for a massless body, or "
                                    "its mass in kg"))
        degenerate = _degenerate(attr, values, el.tag)
        if degenerate:
            problems.append((label, f'{attr}="{shown}" {degenerate}'))


def _degenerate(attr: str, values: tuple[float, ...], tag: str) -> str:
    low, high = AXIS_NORM_RANGE
    vectors = {"quat": values, "axisangle": values[:3], "zaxis": values,
               "axis": values if tag == "joint" else ()}
    if attr == "xyaxes":
        x, y = np.array(values[:3]), np.array(values[3:])
        nx = float(np.linalg.norm(x))
        if not low <= nx <= high or not low <= float(np.linalg.norm(y)) <= high:
            return (f"has an axis of norm outside [{low:g}, {high:g}]; write two unit axes such "
                    'as xyaxes="1 0 0 0 1 0"')
        if np.linalg.norm(np.cross(x / nx, y)) < low * np.linalg.norm(y):
            return 'has parallel x and y axes; write two orthogonal axes such as "1 0 0 0 1 0"'
        return ""
    vector = vectors.get(attr, ())
    if len(vector) == 0:
        return ""
    norm = math.hypot(*vector)
    if attr == "axis" and norm == 0:
        return ""  # reported by mjcf_validation as a zero axis
    if not low <= norm <= high:
        example = {"quat": 'quat="1 0 0 0" (w x y z)', "axisangle": 'axisangle="0 0 1 90"',
                   "zaxis": 'zaxis="0 0 1"', "axis": 'axis="0 0 1"'}[attr]
        return (f"has norm {norm:.3g}, outside [{low:g}, {high:g}], so its direction is "
                f"undefined; write e.g. {example}")
    return ""


# --- poses ------------------------------------------------------------------------------------


def orientation(attrs, angle_scale: float, eulerseq: str = "xyz") -> np.ndarray:
    """The rotation an MJCF element's ``quat``/``axisangle``/``euler``/``xyaxes``/``zaxis`` gives.

    ``quat`` is w x y z; ``euler`` follows ``compiler eulerseq`` (lower case: rotating axes, upper
    case: fixed axes), in the compiler's angle unit like ``axisangle``.
    """
    if (q := floats(attrs.get("quat"))) is not None and len(q) == 4:
        return pin.Quaternion(q[0], q[1], q[2], q[3]).normalized().matrix()
    if (aa := floats(attrs.get("axisangle"))) is not None and len(aa) == 4:
        axis = np.array(aa[:3]) / np.linalg.norm(aa[:3])
        return pin.exp3(axis * aa[3] * angle_scale)
    if (eu := floats(attrs.get("euler"))) is not None and len(eu) == 3:
        return euler_matrix(eu, angle_scale, eulerseq)
    if (xy := floats(attrs.get("xyaxes"))) is not None and len(xy) == 6:
        x = np.array(xy[:3]) / np.linalg.norm(xy[:3])
        y = np.array(xy[3:]) - np.dot(xy[3:], x) * x
        y /= np.linalg.norm(y)
        return np.column_stack([x, y, np.cross(x, y)])
    if (z := floats(attrs.get("zaxis"))) is not None and len(z) == 3:
        z = np.array(z) / np.linalg.norm(z)
        return pin.Quaternion.FromTwoVectors(np.array([0.0, 0.0, 1.0]), z).matrix()
    return np.eye(3)


def euler_matrix(angles, angle_scale: float, eulerseq: str) -> np.ndarray:
    """MuJoCo's euler rotation: lower-case axes rotate with the frame, upper-case are fixed."""
    rot = np.eye(3)
    for axis_name, angle in zip(eulerseq, angles):
        step = pin.exp3(np.eye(3)["xyz".index(axis_name.lower())] * angle * angle_scale)
        rot = rot @ step if axis_name.islower() else step @ rot
    return rot


def _fmt(values) -> str:
    return " ".join(repr(float(x)) for x in values)


def _quat_text(rot: np.ndarray) -> str:
    q = pin.Quaternion(rot)
    return _fmt([q.w, q.x, q.y, q.z])


def _apply_pose(el, pose: pin.SE3, attrs: dict[str, str], angle_scale: float,
                eulerseq: str) -> None:
    """Write ``el``'s pose as ``pose`` times its own, with an explicit pos and quat."""
    if el.tag == "joint":
        el.set("pos", _fmt(pose.act(np.array(floats(attrs.get("pos")) or (0.0, 0.0, 0.0)))))
        el.set("axis", _fmt(pose.rotation @ np.array(floats(attrs.get("axis")) or (0, 0, 1.0))))
        return
    if "fromto" in attrs and el.tag in ("geom", "site"):
        ends = np.array(floats(attrs["fromto"])).reshape(2, 3)
        el.set("fromto", _fmt(np.concatenate([pose.act(ends[0]), pose.act(ends[1])])))
        return
    own = pin.SE3(orientation(attrs, angle_scale, eulerseq),
                  np.array(floats(attrs.get("pos")) or (0.0, 0.0, 0.0)))
    total = pose * own
    for key in _ORIENTATIONS:
        el.attrib.pop(key, None)
    el.set("pos", _fmt(total.translation))
    el.set("quat", _quat_text(total.rotation))


# --- replicate, frame, names, joints ----------------------------------------------------------


def _expand_replicates(root, path: Path, angle_scale: float, eulerseq: str) -> bool:
    from morphoid.robot.validation import MAX_LINKS

    replicates = list(root.iter("replicate"))
    for rep in reversed(replicates):  # inner first: their suffixes come before the outer ones'
        label = f"<replicate> ({where(rep)})"
        count_text = rep.get("count", "")
        if not count_text.isdigit() or not 1 <= int(count_text) <= MAX_LINKS:
            raise _fail(path, label, f'count="{count_text[:40]}" is not a whole number from 1 to '
                                     f"{MAX_LINKS}; write the number of copies")
        count, sep = int(count_text), rep.get("sep", "")
        step = pin.SE3(euler_matrix(floats(rep.get("euler")) or (0.0, 0.0, 0.0), angle_scale,
                                    eulerseq),
                       np.array(floats(rep.get("offset")) or (0.0, 0.0, 0.0)))
        digits = len(str(count))
        pose, frames = pin.SE3.Identity(), []
        for k in range(count):
            frame = etree.Element("frame")
            frame.set("pos", _fmt(pose.translation))
            frame.set("quat", _quat_text(pose.rotation))
            for child in rep:
                if not isinstance(child.tag, str):
                    continue
                twin = copy.deepcopy(child)
                for el in twin.iter(etree.Element):
                    if el.get("name"):
                        el.set("name", f"{el.get('name')}{sep}{k:0{digits}d}")
                frame.append(twin)
            frames.append(frame)
            pose = pose * step
        _replace(rep, frames)
    return bool(replicates)


def _flatten_frames(root, resolve: Resolve, angle_scale: float, eulerseq: str) -> bool:
    changed = False
    while (frame := next(root.iter("frame"), None)) is not None:
        changed = True
        pose = pin.SE3(orientation(frame.attrib, angle_scale, eulerseq),
                       np.array(floats(frame.get("pos")) or (0.0, 0.0, 0.0)))
        childclass = frame.get("childclass")
        children = [c for c in frame if isinstance(c.tag, str)]
        for child in children:
            if childclass is not None:
                key = "childclass" if child.tag in ("body", "frame") else "class"
                if child.get(key) is None:
                    child.set(key, childclass)
            attrs = resolve(child) if child.tag not in ("body", "frame") else dict(child.attrib)
            _apply_pose(child, pose, attrs, angle_scale, eulerseq)
        _replace(frame, children)
    return changed


def name_bodies(root) -> list[tuple[str, str]]:
    """Name every unnamed body ``<parent>_body<k>``; return (where, name) of each."""
    taken = {b.get("name") for b in root.iter("body") if b.get("name")}
    named = []
    for body in root.iter("body"):
        if body.get("name"):
            continue
        parent = body.getparent()
        while parent is not None and parent.tag not in ("body", "worldbody"):
            parent = parent.getparent()
        owner = parent.get("name") if parent is not None and parent.tag == "body" else "world"
        siblings = [b for b in (parent.iter("body") if parent is not None else ())
                    if _owner(b) is parent]
        name = f"{owner}_body{siblings.index(body) + 1}"
        while name in taken:
            name += "_"
        taken.add(name)
        body.set("name", name)
        named.append((where(body), name))
    return named


def _owner(body):
    parent = body.getparent()
    while parent is not None and parent.tag not in ("body", "worldbody"):
        parent = parent.getparent()
    return parent


def _split_joints(root) -> bool:
    """Several hinge/slide/ball joints of one body as a chain of bodies (module docstring)."""
    changed = False
    taken = {b.get("name") for b in root.iter("body")}
    for body in list(root.iter("body")):
        kids = [c for c in body if isinstance(c.tag, str)]
        joints = [c for c in kids if c.tag == "joint"]
        if len(joints) < 2 or any(c.tag == "freejoint" for c in kids):
            continue
        changed = True
        name = body.get("name")
        index = {id(c): k for k, c in enumerate(c for c in kids if c.tag in ("joint", "freejoint"))}
        for joint in joints:
            if not joint.get("name"):
                joint.set("name", f"{name}Joint_{index[id(joint)]}")
        parent, position = body.getparent(), body.getparent().index(body)
        outer = None
        holder = None
        for joint in joints[:-1]:
            link = etree.Element("body")
            link_name = f"{name}__{joint.get('name')}"
            while link_name in taken:
                link_name += "_"
            taken.add(link_name)
            link.set("name", link_name)
            for key in ("childclass", SOURCE_ATTRIBUTE):
                if body.get(key) is not None:
                    link.set(key, body.get(key))
            link.sourceline = joint.sourceline
            if outer is None:
                outer = link
                for key in ("pos", *_ORIENTATIONS):
                    if key in body.attrib:
                        link.set(key, body.attrib.pop(key))
            else:
                holder.append(link)
            link.append(joint)
            holder = link
        parent.remove(body)
        holder.append(body)
        parent.insert(position, outer)
    return changed


def expand_mjcf(root, path: Path, resolve: Resolve, angle_scale: float,
                eulerseq: str) -> tuple[bool, list[tuple[str, str]]]:
    """Replicate, frames, names, joint chains (the includes are expanded before the classes).

    Returns whether the tree changed and the (where, name) of each body it named.
    """
    changed = _expand_replicates(root, path, angle_scale, eulerseq)
    changed |= _flatten_frames(root, resolve, angle_scale, eulerseq)
    named = name_bodies(root)
    changed |= _split_joints(root)
    return changed or bool(named), named


def serialize(root) -> bytes:
    """The expanded tree as MJCF text, without morphoid's source marks."""
    clean = copy.deepcopy(root)
    for el in clean.iter(etree.Element):
        el.attrib.pop(SOURCE_ATTRIBUTE, None)
    return etree.tostring(clean, xml_declaration=False, encoding="utf-8")
