"""Check that a URDF describes a physical kinematic tree, with a severity for every finding.

:func:`validate_urdf` collects every :class:`Problem` of a URDF in one pass (urdfdom and pinocchio
accept zero joint axes, inverted limits, negative masses and impossible inertias silently), and
:func:`raise_if_invalid` raises on the errors and returns the warnings. Severities:

- ``error``: the file is wrong in a way that changes the robot or its dynamics (XML, structure,
  dangling names, loops, zero axes, limits, numbers, negative masses, an impossible inertia on a
  significant body, a joint that moves no mass).
- ``unsupported``: valid URDF that morphoid cannot model (planar joints, floating joints below the
  root link).
- ``warning``: something wrong or approximated that does not change the symmetries found, kept as
  written: impossible inertias on negligible bodies, mass 0 with an inertia, mimic joints.

Why a negligible body only warns: example-robot-data, which every user has, carries placeholder
bodies of 1e-6 kg with rank-one inertias (go1, b1, anymal, hyq), sensor links with made-up tensors
(pr2's stereo mount, anymal_c's cameras) and allegro finger links at 1-4% of the hand's mass. None
of them changes the dynamics noticeably, while a wrong inertia on a leg does; the line is drawn at
``SIGNIFICANT_MASS_SHARE`` of the robot's total mass.
"""

from __future__ import annotations

import codecs
import difflib
import functools
import math
import re
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from lxml import etree

from morphoid._numerics import denoise
from morphoid.errors import DescriptionError, UnsupportedDescription
from morphoid.robot.urdf_xml import local_name, parse_urdf, undeclared_prefixes, xml_child, xml_children

__all__ = [
    "ERROR",
    "SEVERITIES",
    "SIGNIFICANT_MASS_SHARE",
    "UNSUPPORTED",
    "WARNING",
    "Problem",
    "raise_if_invalid",
    "validate_urdf",
]

URDF_JOINT_TYPES = ("revolute", "continuous", "prismatic", "fixed", "floating", "planar")
MOVING_JOINT_TYPES = ("revolute", "continuous", "prismatic", "floating", "planar")

ERROR, UNSUPPORTED, WARNING = "error", "unsupported", "warning"
SEVERITIES = (ERROR, UNSUPPORTED, WARNING)

# Tolerances of the inertia checks. URDF files print tensors with ~6 significant digits, and CAD
# exporters write point masses as noise around 1e-20; 1e-12 kg m^2 is far below any real part
# (a 1 g ball of 1 mm radius has 4e-10 kg m^2).
INERTIA_RTOL = 1e-6
INERTIA_ATOL = 1e-12  # [kg m^2]

# An impossible inertia is an error on a link holding at least this share of the robot's total
# mass, and a warning below it (see the module docstring).
SIGNIFICANT_MASS_SHARE = 0.05


@dataclass(frozen=True)
class Problem:
    """One finding of :func:`validate_urdf`.

    ``element`` is ``robot``, ``link "NAME"``, ``joint "NAME"`` or ``link #N`` for an unnamed one;
    ``message`` says what is wrong and how to fix it; ``severity`` is one of :data:`SEVERITIES`.
    """

    element: str
    message: str
    severity: str = ERROR

    def __post_init__(self) -> None:
        """Reject unknown severities."""
        if self.severity not in SEVERITIES:
            raise ValueError(f"severity {self.severity!r} is not one of {SEVERITIES}")

    def __str__(self) -> str:
        """Write the problem on one line, ``link "X": message``."""
        return f"{self.element}: {self.message}"


IMPOSSIBLE_INERTIA = ("violate the triangle inequality", "is not positive semi-definite")
KINEMATIC_ONLY_HINT = "; kinematic_only=True analyses the kinematics anyway"


def raise_if_invalid(xml: str, path: str, *, kinematic_only: bool = False) -> list[str]:
    """Raise on the errors of ``xml``; return its warnings as one-line strings.

    Raises :class:`DescriptionError` listing every error (then every unsupported feature) if there
    is any error, else :class:`UnsupportedDescription` listing the unsupported features, if any.
    Physically impossible inertias (the triangle inequality, positive semi-definiteness) are
    errors that point to ``--kinematic-only``; with ``kinematic_only`` (which ignores inertias)
    they are warnings.
    """
    problems = validate_urdf(xml, str(path))
    if kinematic_only:
        problems = [Problem(p.element, p.message.removesuffix(KINEMATIC_ONLY_HINT), WARNING)
                    if p.severity == ERROR and any(t in p.message for t in IMPOSSIBLE_INERTIA) else p
                    for p in problems]
    errors = [p for p in problems if p.severity == ERROR]
    unsupported = [p for p in problems if p.severity == UNSUPPORTED]
    if errors:
        raise DescriptionError(str(path), _pairs(errors + unsupported))
    if unsupported:
        raise UnsupportedDescription(str(path), _pairs(unsupported))
    return [str(p) for p in problems if p.severity == WARNING]


def _pairs(problems: list[Problem]) -> list[tuple[str, str]]:
    """Turn problems into the ``(element, message)`` pairs :class:`DescriptionError` keeps."""
    return [(p.element, p.message) for p in problems]


def validate_urdf(xml: str, path: str) -> list[Problem]:
    """Every problem of a URDF, each with its severity; empty if the URDF is flawless.

    Massless frames are allowed: a link without ``<inertial>``, or with mass 0 and zero inertia. A
    body with mass > 0 needs a positive semi-definite inertia (zero for a point mass) whose
    principal moments satisfy the triangle inequality ``I1 + I2 >= I3``, up to ``INERTIA_RTOL``
    and ``INERTIA_ATOL``. Every moving joint must move some mass: the links of its child subtree
    weigh more than 0 kg, or the joint-space mass matrix is singular.
    """
    try:
        root = parse_urdf(xml, path)
    except etree.XMLSyntaxError as e:
        line, column = e.position
        return [Problem("robot", f"not well-formed XML at line {line}, column {column}: "
                                 f"{e.msg}; fix the XML syntax")]
    if local_name(root) != "robot":
        return [Problem("robot", f"root element is <{local_name(root)}>, not <robot>; "
                                 'a URDF file is one <robot name="..."> element')]
    early = _check_document(xml, root)
    if early:
        return early
    problems: list[Problem] = []
    prefixes = undeclared_prefixes(root)
    if prefixes:
        shown = ", ".join(f"{p[:40]}:" for p in prefixes[:5])
        problems.append(Problem("robot", f"uses the XML namespace prefix{'es' * (len(prefixes) > 1)} "
                                         f"{shown} without declaring {'them' if len(prefixes) > 1 else 'it'}; "
                                         "read as urdfdom reads it (prefixed elements are not URDF and are "
                                         f'ignored); declare xmlns:{prefixes[0][:40]}="..." on <robot> to '
                                         "make the file well-formed XML", WARNING))
    if not root.get("name"):
        problems.append(Problem("robot", 'has no name attribute; write <robot name="my_robot">'))

    links = _named_children(root, "link", problems)
    joints = _named_children(root, "joint", problems)
    if not links:
        problems.append(Problem("robot", 'has no <link>; a URDF needs at least one '
                                         '<link name="...">'))
    for label, el in [*links.items(), *joints.items()]:
        _check_numbers(el, label, problems)
        _check_magnitudes(el, label, problems)
    masses = {_name_of(label): _link_mass(link) for label, link in links.items()}
    total_mass = sum(m for m in masses.values() if m is not None and m > 0)
    for label, link in links.items():
        _check_inertial(link, label, total_mass, problems)
    link_names = [_name_of(label) for label in links]
    joint_names = [_name_of(label) for label in joints]
    for label, joint in joints.items():
        _check_joint(joint, label, link_names, joint_names, problems)
    if links:
        _check_tree(root, link_names, problems)
        _check_moving_mass(joints, masses, problems)
    return problems


# Joints of a description; beyond, refused before pinocchio allocates anything. Identification
# grows like n^2 in memory: a 300-joint chain takes about 3 GB and 1.5 min, a 1000-joint one 25 GB
# (measured, issue 14); the largest bundled robot (tiago_dual) has 101.
MAX_JOINTS = 300
MAX_LINKS = MAX_JOINTS + 1
MAX_LENGTH = 1e6  # [m] |origin xyz| (and |rpy| [rad]); beyond, squares and products overflow
MAX_INERTIAL = 1e9  # [kg], [kg m^2] mass and inertia entries
AXIS_NORM_RANGE = (1e-6, 1e6)  # an axis is normalised; outside this its direction is noise or inf
_ENCODING = re.compile(r"""^\s*<\?xml[^>]*?encoding\s*=\s*["']([^"']*)["']""")


def _check_document(xml: str, root) -> list[Problem]:
    """What refuses the whole file before any element is read: size, entities, encoding."""
    problems = []
    n_joints = sum(1 for _ in xml_children(root, "joint"))
    n_links = sum(1 for _ in xml_children(root, "link"))
    if n_joints > MAX_JOINTS or n_links > MAX_LINKS:
        problems.append(Problem("robot", f"has {n_joints} joints and {n_links} links, over morphoid's "
                                         f"limit of {MAX_JOINTS} joints ({MAX_LINKS} links); split the "
                                         "description or remove the links no dynamics needs"))
    if "<!ENTITY" in xml:
        problems.append(Problem("robot", "declares XML entities (<!ENTITY ...>), which morphoid never "
                                         "expands; write the values out (or generate them with xacro)"))
    match = _ENCODING.match(xml)
    if match:
        declared = match[1]
        try:
            codec = codecs.lookup(declared).name
        except LookupError:
            codec = None
        ascii_compatible = codec is not None and "ab".encode(codec, errors="replace") == b"ab"
        if codec is None or not ascii_compatible or (codec not in ("utf-8", "ascii") and not xml.isascii()):
            what = "an unknown encoding" if codec is None else "an encoding morphoid does not read"
            problems.append(Problem("robot", f'the XML declaration names {what} ("{declared[:40]}"); '
                                             'save the file as UTF-8 and write encoding="UTF-8"'))
    return problems


def _check_magnitudes(el, label: str, problems) -> None:
    """Numbers that parse but break the arithmetic: huge lengths and masses, degenerate axes."""
    for node in el.iter(etree.Element):
        tag = local_name(node)
        bounds = {"origin": {"xyz": (MAX_LENGTH, "m"), "rpy": (MAX_LENGTH, "rad")},
                  "mass": {"value": (MAX_INERTIAL, "kg")},
                  "inertia": {k: (MAX_INERTIAL, "kg m^2") for k in _INERTIA_KEYS}}.get(tag, {})
        for attr, (bound, unit) in bounds.items():
            values = _numbers(node.get(attr), 3 if attr in ("xyz", "rpy") else 1)
            if values is not None and np.abs(values).max() > bound:
                problems.append(Problem(label, f'{_where(node, el)} {attr}="{node.get(attr)}" exceeds '
                                               f"{bound:g} {unit}; fix the number (SI units)"))
        if tag == "axis" and local_name(el) == "joint":
            xyz = _numbers(node.get("xyz"), 3)
            if node.get("xyz") is None:
                problems.append(Problem(label, '<axis> has no xyz; write <axis xyz="0 0 1"/>, or omit '
                                               "<axis> for the default 1 0 0"))
            elif xyz is not None and xyz.any():
                norm = math.hypot(*(float(x) for x in xyz))
                low, high = AXIS_NORM_RANGE
                if not low <= norm <= high:
                    problems.append(Problem(label, f'axis xyz="{node.get("xyz")}" has norm {norm:.3g}, '
                                                   f"outside [{low:g}, {high:g}]; give a unit direction "
                                                   'such as xyz="0 0 1"'))
        if tag == "limit":
            for attr in ("effort", "velocity"):
                value = _numbers(node.get(attr), 1)
                if value is not None and value[0] < 0:
                    problems.append(Problem(label, f'<limit> {attr}="{node.get(attr)}" is negative; '
                                                   f"limits of {attr} are >= 0"))


def _named_children(root, tag: str, problems) -> dict[str, etree._Element]:
    """Map labels to the ``<tag>`` children of ``root``, reporting unnamed and duplicates."""
    found: dict[str, etree._Element] = {}
    count: dict[str, int] = {}
    for i, el in enumerate(xml_children(root, tag), start=1):
        name = el.get("name")
        if not name:
            problems.append(Problem(f"{tag} #{i}", f'has no name attribute; write <{tag} '
                                                   'name="...">'))
            continue
        label = f'{tag} "{name}"'
        count[label] = count.get(label, 0) + 1
        found.setdefault(label, el)
    for label, n in count.items():
        if n > 1:
            problems.append(Problem(label, f"is defined {n} times; give each {tag} a unique name"))
    return found


# Numeric attributes by element tag: attribute -> how many numbers it holds.
_NUMERIC = {
    "origin": {"xyz": 3, "rpy": 3},
    "axis": {"xyz": 3},
    "limit": {"lower": 1, "upper": 1, "effort": 1, "velocity": 1},
    "dynamics": {"damping": 1, "friction": 1},
    "mimic": {"multiplier": 1, "offset": 1},
    "safety_controller": {"soft_lower_limit": 1, "soft_upper_limit": 1, "k_position": 1,
                          "k_velocity": 1},
    "calibration": {"rising": 1, "falling": 1},
    "mass": {"value": 1},
    "inertia": {k: 1 for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")},
    "box": {"size": 3},
    "cylinder": {"radius": 1, "length": 1},
    "capsule": {"radius": 1, "length": 1},
    "sphere": {"radius": 1},
    "mesh": {"scale": 3},
    "color": {"rgba": 4},
}
_FLOAT = re.compile(r"[+-]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][+-]?[0-9]+)?|[+-]?(inf|infinity|nan)",
                    re.I)  # ASCII digits: Python's float() takes Arabic-Indic ones, urdfdom does not
_INERTIA_KEYS = ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")


def _numbers(raw: str | None, count: int) -> np.ndarray | None:
    """Parse ``count`` finite numbers from an attribute value; None if it is not that."""
    if raw is None:
        return None
    tokens = raw.split()
    if len(tokens) != count or not all(_FLOAT.fullmatch(t) for t in tokens):
        return None
    values = np.array([float(t) for t in tokens])
    return values if np.all(np.isfinite(values)) else None


def _check_numbers(top, label: str, problems) -> None:
    for el in top.iter(etree.Element):
        for attr, count in _NUMERIC.get(local_name(el), {}).items():
            raw = el.get(attr)
            if raw is None or _numbers(raw, count) is not None:
                continue
            where = f'{_where(el, top)} {attr}="{raw}"'
            tokens = raw.split()
            if len(tokens) == count and all(_FLOAT.fullmatch(t) for t in tokens):
                problems.append(Problem(label, f"{where} is not finite; replace nan/inf by a "
                                               "number"))
            else:
                what = "a number" if count == 1 else f"{count} numbers separated by spaces"
                example = " ".join(["0"] * count)
                problems.append(Problem(label, f'{where} is not {what}; write e.g. '
                                               f'{attr}="{example}"'))


def _link_mass(link) -> float | None:
    """Return the mass of a link in kg (0 without ``<inertial>``), None if unreadable or < 0."""
    inertial = xml_child(link, "inertial")
    if inertial is None:
        return 0.0
    mass_el = xml_child(inertial, "mass")
    mass = None if mass_el is None else _numbers(mass_el.get("value"), 1)
    return None if mass is None or mass[0] < 0 else float(mass[0])


def _check_inertial(link, label: str, total_mass: float, problems) -> None:
    inertial = xml_child(link, "inertial")
    if inertial is None:
        return  # a massless frame
    mass_el, inertia_el = xml_child(inertial, "mass"), xml_child(inertial, "inertia")
    if mass_el is None or mass_el.get("value") is None:
        problems.append(Problem(label, '<inertial> has no <mass value="..."/>; add the mass in '
                                       "kg, or remove <inertial> for a massless frame"))
    missing = [k for k in _INERTIA_KEYS if inertia_el is None or inertia_el.get(k) is None]
    if missing:
        problems.append(Problem(label, f"<inertial> has no <inertia {' '.join(missing)}>; "
                                       f"give all six of {', '.join(_INERTIA_KEYS)} in kg m^2"))
    if mass_el is None or inertia_el is None:
        return
    mass = _numbers(mass_el.get("value"), 1)
    entries = [_numbers(inertia_el.get(k), 1) for k in _INERTIA_KEYS]
    if mass is None or any(e is None for e in entries):
        return  # already reported
    m = float(mass[0])
    xx, xy, xz, yy, yz, zz = (float(e[0]) for e in entries)
    tensor = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
    if m < 0:
        problems.append(Problem(label, f"mass is {m:g} kg; a mass must be positive "
                                       "(or 0 with zero inertia for a massless frame)"))
        return
    if np.max(np.abs(tensor)) <= INERTIA_ATOL:
        return  # a massless frame (m == 0) or a point mass (m > 0)
    if m == 0:
        # pinocchio keeps the rotational inertia of a massless body (bolt's feet)
        problems.append(Problem(label, "mass is 0 but its inertia is not zero; morphoid keeps the "
                                       "inertia as written, as pinocchio does; give the link its "
                                       "mass, or set the inertia to zero for a massless frame",
                                WARNING))
        return
    wrong = inertia_defect(tensor)
    if wrong is None:
        return
    fix = ("fix the inertia tensor, e.g. the signs of ixy, ixz, iyz" if "semi-definite" in wrong
           else "recompute the inertia tensor")
    share = m / total_mass
    if share >= SIGNIFICANT_MASS_SHARE:
        problems.append(Problem(label, f"{wrong}; {fix}{KINEMATIC_ONLY_HINT}"))
    else:
        problems.append(Problem(label, f"{wrong}; the body is negligible ({m:g} kg is "
                                       f"{_percent(share)} of the robot's {total_mass:.3g} kg; "
                                       f"errors start at {_percent(SIGNIFICANT_MASS_SHARE)}), so "
                                       f"morphoid keeps it as written; {fix}", WARNING))


def inertia_defect(tensor: np.ndarray) -> str | None:
    """What makes a rotational inertia [kg m^2] impossible for a rigid body, or None.

    The principal moments (ascending) are printed with round-off as 0 (``denoise``): the
    eigenvalues of a dummy link's ``diag(0, 0, 3e-6)`` come out as -2e-22, 3e-23 or so, a
    different pair on every BLAS kernel, and are the zeros the file wrote.
    """
    moments = denoise(np.linalg.eigvalsh(tensor))  # principal moments, ascending
    scale = float(np.max(np.abs(moments)))
    text = ", ".join(f"{v:.6g}" for v in moments)
    if moments[0] < -(INERTIA_RTOL * scale + INERTIA_ATOL):
        return f"inertia is not positive semi-definite (principal moments {text} kg m^2)"
    if moments[0] + moments[1] < moments[2] * (1 - INERTIA_RTOL) - INERTIA_ATOL:
        about = " (an inertia about one axis only)" if np.count_nonzero(moments) == 1 else ""
        return (f"principal moments {text} kg m^2{about} violate the triangle inequality I1 + I2 >= I3 "
                f"({moments[0] + moments[1]:.6g} < {moments[2]:.6g}), which every rigid body satisfies")
    return None


def _percent(share: float) -> str:
    return f"{100 * share:.2g}%" if share >= 1e-4 else "under 0.01%"


def _check_joint(joint, label: str, links: list[str], joints: list[str], problems) -> None:
    kind = joint.get("type")
    if kind is None:
        problems.append(Problem(label, f'has no type attribute; write type="..." (one of '
                                       f"{', '.join(URDF_JOINT_TYPES)})"))
    elif kind not in URDF_JOINT_TYPES:
        hint = ("URDF has no ball joint; chain three revolute joints through massless links"
                if kind in ("spherical", "ball") else f"use one of {', '.join(URDF_JOINT_TYPES)}")
        problems.append(Problem(label, f'type "{kind}" is not a URDF joint type; {hint}'))
    for role in ("parent", "child"):
        name = _link_ref(joint, role)
        if name is None:
            problems.append(Problem(label, f'has no <{role} link="..."/>; name the {role} link'))
        elif name not in links:
            problems.append(Problem(label, f'{role} link "{name}" does not exist '
                                           f"({_suggest(name, links, 'links')}; "
                                           f"fix the {role} link name)"))
    parent, child = _link_ref(joint, "parent"), _link_ref(joint, "child")
    if parent is not None and parent == child:
        problems.append(Problem(label, f'connects link "{parent}" to itself; '
                                       "a joint needs two different links"))
    axis = xml_child(joint, "axis")
    xyz = None if axis is None else _numbers(axis.get("xyz"), 3)
    if kind in ("revolute", "continuous", "prismatic", "planar") and xyz is not None \
            and not xyz.any():
        problems.append(Problem(label, 'axis is zero (xyz="0 0 0"); give a direction such as '
                                       'xyz="0 0 1", or omit <axis> for the default 1 0 0'))
    limit = xml_child(joint, "limit")
    if kind in ("revolute", "prismatic") and limit is None:
        problems.append(Problem(label, f"is {kind} but has no <limit>; add <limit lower=... "
                                       'upper=... effort=... velocity=...> (or use '
                                       'type="continuous")'))
    if limit is not None:
        missing = [a for a in ("effort", "velocity") if limit.get(a) is None]
        if missing:
            problems.append(Problem(label, f"<limit> has no {' or '.join(missing)}; URDF "
                                           "requires both effort and velocity"))
        lower, upper = _numbers(limit.get("lower", "0"), 1), _numbers(limit.get("upper", "0"), 1)
        if kind in ("revolute", "prismatic") and lower is not None and upper is not None \
                and lower[0] > upper[0]:
            problems.append(Problem(label, f"limit lower {lower[0]:g} is above upper "
                                           f"{upper[0]:g}; swap them"))
    mimic = xml_child(joint, "mimic")
    if mimic is not None:
        leader = mimic.get("joint")
        if leader is None:  # urdfdom rejects the whole file
            problems.append(Problem(label, '<mimic> has no joint attribute; write '
                                           '<mimic joint="...">'))
        elif leader not in joints:
            problems.append(Problem(label, f'<mimic> names joint "{leader}" which does not exist '
                                           f"({_suggest(leader, joints, 'joints')}); pinocchio "
                                           "ignores the mimic, and so does morphoid; fix the "
                                           "mimic joint", WARNING))
        else:
            problems.append(Problem(label, f'mimics joint "{leader}"; morphoid treats mimic '
                                           "joints as independent joints (pinocchio's default), "
                                           "so the symmetries found hold for the unconstrained "
                                           "model", WARNING))
    if kind == "planar":
        problems.append(Problem(label, "unsupported joint type planar; replace it by two "
                                       "prismatic and one revolute joint through massless links",
                                UNSUPPORTED))


def _check_tree(root, links: list[str], problems) -> None:
    """Check the links form one tree: one root, every other link the child of one joint."""
    parent_of: dict[str, tuple[str, str]] = {}  # child link -> (joint, parent link)
    for joint in xml_children(root, "joint"):
        parent, child = _link_ref(joint, "parent"), _link_ref(joint, "child")
        if parent not in links or child not in links or parent == child:
            continue  # already reported
        if child in parent_of:
            first = parent_of[child][0]
            problems.append(Problem(f'link "{child}"', f'is the child of joints "{first}" and '
                                                       f'"{joint.get("name")}"; a URDF must be '
                                                       "a tree, remove one of them (URDF cannot "
                                                       "close loops)"))
            continue
        parent_of[child] = (joint.get("name"), parent)
    roots = [name for name in dict.fromkeys(links) if name not in parent_of]
    if len(roots) > 1:
        problems.append(Problem("robot", f"has {len(roots)} root links ({_listing(roots)}); "
                                         "connect them with joints so that exactly one link has "
                                         "no parent"))
    for joint in xml_children(root, "joint"):
        parent = _link_ref(joint, "parent")
        if joint.get("type") == "floating" and parent in parent_of:
            problems.append(Problem(f'joint "{joint.get("name")}"',
                                    f'unsupported joint type floating below the root link '
                                    f'(parent "{parent}"); only the root link may float: make it '
                                    "fixed, or split the robot", UNSUPPORTED))
    on_tree = set(roots)
    children: dict[str, list[str]] = {}
    for child, (_, parent) in parent_of.items():
        children.setdefault(parent, []).append(child)
    stack = list(roots)
    while stack:
        for child in children.get(stack.pop(), []):
            on_tree.add(child)
            stack.append(child)
    reported: set[str] = set()
    for start in links:
        if start in on_tree or start in reported:
            continue
        cycle = [start]
        while parent_of[cycle[-1]][1] not in cycle:
            cycle.append(parent_of[cycle[-1]][1])
        cycle = cycle[cycle.index(parent_of[cycle[-1]][1]):]
        if reported.isdisjoint(cycle):
            joints = [parent_of[link][0] for link in cycle]
            chain = " -> ".join(reversed([*cycle, cycle[0]]))
            problems.append(Problem("robot", f"kinematic loop {chain}; a URDF must be a tree, "
                                             f"remove one of the joints {_listing(joints)}"))
        reported.update(cycle)
        walker = start
        while walker not in reported:
            reported.add(walker)
            walker = parent_of[walker][1]


def _check_moving_mass(joints: dict[str, etree._Element], masses: dict[str, float | None],
                       problems) -> None:
    """Check that every moving joint moves some mass: its child subtree weighs more than 0 kg.

    Otherwise the joint's row and column of the mass matrix are zero (singular). Each massless
    subtree is reported once, on its topmost joint, naming the moving joints inside it. It is only
    a warning when all those joints are mimic joints or their leaders: romeo's hands are such a
    kinematic-only mechanism (massless phalanges driven by "LHand" and "RHand").
    """
    below: dict[str, list[str]] = {}  # parent link -> child links (first joint of each child)
    moving: list[tuple[str, str, str]] = []  # (joint name, parent link, child link)
    mimic_group: set[str] = set()
    seen: set[str] = set()
    for label, joint in joints.items():
        parent, child = _link_ref(joint, "parent"), _link_ref(joint, "child")
        mimic = xml_child(joint, "mimic")
        if mimic is not None and f'joint "{mimic.get("joint")}"' in joints:
            mimic_group.update((_name_of(label), mimic.get("joint")))
        if parent not in masses or child not in masses or parent == child or child in seen:
            continue  # already reported
        seen.add(child)
        below.setdefault(parent, []).append(child)
        if joint.get("type") in MOVING_JOINT_TYPES:
            moving.append((_name_of(label), parent, child))

    def subtree(top: str) -> set[str]:
        found, stack = {top}, [top]
        while stack:  # the visited set also stops at kinematic loops, reported already
            for child in below.get(stack.pop(), []):
                if child not in found:
                    found.add(child)
                    stack.append(child)
        return found

    massless: dict[str, set[str]] = {}  # joint -> its massless subtree
    for name, _, child in moving:
        tree = subtree(child)
        weights = [masses[link] for link in tree]
        if all(w is not None for w in weights) and sum(weights) <= 0:
            massless[name] = tree
    inside = set().union(*massless.values())
    for name, parent, child in moving:
        if name not in massless or parent in inside:
            continue  # moves mass, or lies inside the massless subtree of a joint above
        nested = [n for n, p, _ in moving if n in massless and n != name and p in massless[name]]
        what = f'link "{child}" and everything below it are massless'
        if nested:
            quoted = _listing([f'"{n}"' for n in nested])
            what += (f", so joints {quoted} below it move none either" if len(nested) > 1
                     else f", so joint {quoted} below it moves none either")
        if mimic_group.issuperset([name, *nested]):
            problems.append(Problem(f'joint "{name}"', f"moves no mass ({what}); as mimic joints "
                                                       "or their leaders they form a "
                                                       "kinematic-only mechanism, which morphoid "
                                                       "keeps, with zero rows in the mass matrix",
                                    WARNING))
        else:
            links = f'link "{child}"' + (" and the links below it" if nested else "")
            problems.append(Problem(f'joint "{name}"', f"moves no mass ({what}), so the mass "
                                                       f"matrix is singular; give {links} an "
                                                       "<inertial> with a mass"))


# --- xml helpers (shared with morphoid.robot.description) --------------------------------------------


@functools.lru_cache(maxsize=4)
def _link_ref(joint, role: str) -> str | None:
    el = xml_child(joint, role)
    return None if el is None else el.get("link")


def _name_of(label: str) -> str:
    return label.split(" ", 1)[1][1:-1]


def _where(el, top) -> str:
    steps = []
    while el is not top and el is not None:
        steps.append(local_name(el))
        el = el.getparent()
    return "/".join(reversed(steps))


def _listing(names: Sequence[str], limit: int = 8) -> str:
    shown = ", ".join(names[:limit])
    return shown + (f", ... ({len(names)} in all)" if len(names) > limit else "")


def _suggest(name: str, names: list[str], kind: str) -> str:
    close = difflib.get_close_matches(name, names, n=3)
    if close:
        return "did you mean " + " or ".join(f'"{c}"' for c in close)
    return f"{kind}: {_listing(names)}" if names else f"there are no {kind}"
