"""Check that an MJCF file describes one physical kinematic tree morphoid can analyse.

The same findings, with the same severities, as :mod:`morphoid.robot.validation` gives a URDF (see
there), each naming the MJCF element and its line:

- ``error``: what reading found (:mod:`morphoid.robot.mjcf_expand`: malformed, non-finite,
  negative or degenerate numbers, unknown or repeated classes, compiler settings MuJoCo refuses,
  ``limited="true"`` without a range), numbers that are not finite, unknown joint types, zero axes, inverted ranges,
  negative masses, an impossible inertia on a significant body, a joint that moves no mass, and
  a body whose inertia MuJoCo would compute from a mesh (pinocchio reads no mesh and silently
  gives such a body 1 kg and a unit inertia);
- ``unsupported``: a free joint with other joints in one body, a free joint below the root
  body, several free bodies, ``<attach>``;
- ``warning``: closed kinematic loops (``<equality connect|weld>``: morphoid analyses the tree
  with the loops cut; :mod:`morphoid.symmetry.loops` then checks which elements map the
  ``connect`` constraints onto each other), joint couplings (``<equality joint|tendon>``,
  treated as independent joints, as mimic joints in a URDF) and the range of a limited ball
  joint (a cone about its reference, not compared between a joint and its image).

Ball joints are supported (:mod:`morphoid.symmetry.joint_action`): pinocchio reads them as
spherical joints, a unit quaternion and an angular velocity.
"""

from __future__ import annotations

import numpy as np

from morphoid.errors import DescriptionError, UnsupportedDescription
from morphoid.robot.mjcf import MJCF_JOINT_TYPES, MjcfBody, MjcfDescription
from morphoid.robot.validation import (
    ERROR,
    INERTIA_ATOL,
    SIGNIFICANT_MASS_SHARE,
    UNSUPPORTED,
    WARNING,
    Problem,
    inertia_defect,
)

__all__ = ["raise_if_invalid_mjcf", "validate_mjcf"]

_PRIMITIVES = ("sphere", "capsule", "ellipsoid", "cylinder", "box")


def raise_if_invalid_mjcf(description: MjcfDescription) -> list[str]:
    """Raise on the errors (then unsupported features) of an MJCF file; return its warnings."""
    problems = validate_mjcf(description)
    errors = [p for p in problems if p.severity == ERROR]
    unsupported = [p for p in problems if p.severity == UNSUPPORTED]
    path = str(description.path)
    if errors:
        raise DescriptionError(path, [(p.element, p.message) for p in errors + unsupported])
    if unsupported:
        raise UnsupportedDescription(path, [(p.element, p.message) for p in unsupported])
    return [str(p) for p in problems if p.severity == WARNING]


def validate_mjcf(description: MjcfDescription) -> list[Problem]:
    """Every problem of an MJCF file, each with its severity; empty if it is flawless."""
    problems = [Problem(element, message) for element, message in description.read_problems]
    if problems:  # the file was not expanded: the body tree below would be partial
        return problems
    for tag, line in description.unsupported_tags:
        problems.append(Problem(f"<{tag}> (line {line})", "is not supported by morphoid's MJCF "
                                "reader; write the bodies it produces out in the file (or "
                                "<include> their file)", UNSUPPORTED))
    problems += [Problem("worldbody", w, WARNING) for w in description.warnings]
    bodies = description.bodies
    if not bodies:
        problems.append(Problem("worldbody", "has no <body>; describe the robot's bodies in "
                                             "<worldbody>"))
        return problems
    masses = {b.name: _body_mass(b, description) for b in bodies}
    total = sum(m for m in masses.values() if m is not None and m > 0)
    for body in bodies:
        _check_body(body, description, total, problems)
    _check_unique(bodies, problems)
    _check_free_joints(bodies, problems)
    _check_moving_mass(bodies, masses, problems)
    _check_equalities(description, problems)
    return problems


def _label(body: MjcfBody) -> str:
    return f'body "{body.name}" ({body.where})'


def _check_body(body: MjcfBody, description: MjcfDescription, total: float, problems) -> None:
    label = _label(body)
    if len(body.joints) > 1:  # several hinges are read as a chain: only a free joint stays
        names = ", ".join(f'"{j.name}"' for j in body.joints)
        problems.append(Problem(label, f"has a free joint and other joints ({names}); a free "
                                       "body's other joints belong in a child body",
                                UNSUPPORTED))
    for joint in body.joints:
        jl = f'joint "{joint.name}" ({joint.where})'
        if joint.type not in MJCF_JOINT_TYPES:
            problems.append(Problem(jl, f'type "{joint.type}" is not an MJCF joint type; write '
                                        'one of hinge, slide, ball, free'))
            continue
        if joint.type == "ball":
            if joint.limited:
                problems.append(Problem(jl, "is a limited ball joint; morphoid does not compare "
                                            "its range (a cone) with its image's", WARNING))
            continue
        if joint.type == "free":
            continue
        values = [*joint.axis, *joint.range, joint.ref]
        if not all(np.isfinite(values)):
            problems.append(Problem(jl, "axis, range or ref is not finite; write finite numbers"))
            continue
        if len(joint.axis) != 3 or np.linalg.norm(joint.axis) == 0:
            problems.append(Problem(jl, 'axis is zero or malformed; write three numbers such as '
                                        'axis="0 0 1"'))
        if joint.limited and joint.range[0] > joint.range[1]:
            problems.append(Problem(jl, f"range {joint.range[0]:g} {joint.range[1]:g} is "
                                        "inverted; write the lower bound first"))
    if body.mass is not None:
        _check_inertial(body, label, total, problems)
    elif description.compiler.get("inertiafromgeom") == "false":
        problems.append(Problem(label, 'has no <inertial> while compiler inertiafromgeom="false" '
                                       "(pinocchio then refuses the file); add an <inertial>, or "
                                       'use inertiafromgeom="auto"'))
    elif _from_meshes(body, description):
        problems.append(Problem(label, "has no <inertial> and a mesh geom, so MuJoCo computes "
                                       "its inertia from the mesh (compiler inertiafromgeom), "
                                       "which morphoid does not read (pinocchio would give it "
                                       "1 kg); add an <inertial> with the body's mass and "
                                       "diaginertia to this body"))


def _check_unique(bodies, problems) -> None:
    """Body names, and joint names, must be unique (pinocchio keys its frames by name)."""
    seen: dict[tuple[str, str], str] = {}
    for body in bodies:
        items = [("body", body.name, body.where)]
        items += [("joint", j.name, j.where) for j in body.joints]
        for kind, name, line in items:
            if (kind, name) in seen:
                problems.append(Problem(f'{kind} "{name}" ({line})',
                                        f"has the name of the {kind} at "
                                        f"{seen[(kind, name)]}; give each {kind} a unique name"))
            seen.setdefault((kind, name), line)


def _check_inertial(body: MjcfBody, label: str, total: float, problems) -> None:
    m = body.mass
    if not np.isfinite(m):
        problems.append(Problem(label, '<inertial> has no finite mass; write mass="..." in kg'))
        return
    if body.inertia is None or not np.all(np.isfinite(body.inertia)):
        problems.append(Problem(label, "<inertial> has no finite diaginertia or fullinertia; "
                                       "give the principal moments in kg m^2"))
        return
    if m < 0:
        problems.append(Problem(label, f"mass is {m:g} kg; a mass must be positive"))
        return
    tensor = body.inertia
    if np.max(np.abs(tensor)) <= INERTIA_ATOL:
        return
    wrong = inertia_defect(tensor)
    if wrong is None:
        return
    fix = "recompute the inertia"
    share = m / total if total > 0 else 1.0
    if share >= SIGNIFICANT_MASS_SHARE:
        problems.append(Problem(label, f"{wrong}; {fix}"))
    else:
        problems.append(Problem(label, f"{wrong}; the body is negligible ({m:g} kg, "
                                       f"{100 * share:.2g}% of the robot), so morphoid keeps it "
                                       f"as written; {fix}", WARNING))


def _geom_type(geom: dict[str, str]) -> str:
    return geom.get("type", "mesh" if "mesh" in geom else "sphere")


def _geom_weighs(geom: dict[str, str], description: MjcfDescription) -> bool:
    """True when MuJoCo counts the geom in a body's inertia (mass or density, group range)."""
    low, high = (int(float(x)) for x in description.compiler.get("inertiagrouprange",
                                                                  "0 5").split()[:2])
    try:
        group = int(float(geom.get("group", "0")))
        weight = float(geom["mass"]) if "mass" in geom else float(geom.get("density", "1000"))
    except ValueError:
        return False
    return low <= group <= high and weight != 0


def _from_meshes(body: MjcfBody, description: MjcfDescription) -> bool:
    return any(_geom_type(g) not in _PRIMITIVES and _geom_weighs(g, description)
               for g in body.geoms)


def _body_mass(body: MjcfBody, description: MjcfDescription) -> float | None:
    """The body's own mass: the <inertial> one, else positive when a geom weighs; None if bad."""
    if body.mass is not None:
        return body.mass if np.isfinite(body.mass) and body.mass >= 0 else None
    return 1.0 if any(_geom_weighs(g, description) for g in body.geoms) else 0.0


def _check_free_joints(bodies, problems) -> None:
    free = [(b, j) for b in bodies for j in b.joints if j.type == "free"]
    for body, joint in free:
        if body.parent is not None:
            problems.append(Problem(f'joint "{joint.name}" ({joint.where})',
                                    f'is a free joint in body "{body.name}", below the root '
                                    "body; morphoid analyses one robot whose only free joint is "
                                    "on its root body", UNSUPPORTED))
    roots = [b for b in bodies if b.parent is None and b.joints]
    if free and len(roots) > 1:
        names = ", ".join(f'"{b.name}"' for b in roots)
        problems.append(Problem("worldbody", f"has {len(roots)} moving top-level bodies "
                                             f"({names}); morphoid analyses one robot: keep one "
                                             "free body in the file", UNSUPPORTED))


def _check_moving_mass(bodies, masses: dict[str, float | None], problems) -> None:
    children: dict[str, list[str]] = {}
    for b in bodies:
        if b.parent is not None:
            children.setdefault(b.parent, []).append(b.name)

    def weight(name: str) -> float | None:
        total, stack = 0.0, [name]
        while stack:
            top = stack.pop()
            if masses.get(top) is None:
                return None
            total += masses[top]
            stack += children.get(top, [])
        return total

    reported: set[str] = set()
    for b in bodies:
        if not b.joints or b.parent in reported:
            if b.parent in reported:
                reported.add(b.name)
            continue
        w = weight(b.name)
        if w is not None and w <= 0:
            reported.add(b.name)
            joint = b.joints[0]
            problems.append(Problem(f'joint "{joint.name}" ({joint.where})',
                                    f'moves no mass (body "{b.name}" and everything below it '
                                    "are massless), so the mass matrix is singular; give the "
                                    "body an <inertial> with a mass"))


def _check_equalities(description: MjcfDescription, problems) -> None:
    bodies = {b.name for b in description.bodies} | {"world"}
    for tag, attrs, line in description.equalities:
        unknown = [attrs[k] for k in ("body1", "body2") if k in attrs and attrs[k] not in bodies]
        if tag in ("connect", "weld") and unknown:
            problems.append(Problem(f"equality {tag} (line {line})",
                                    f'names body "{unknown[0]}", which the file does not have; '
                                    "name a <body> of the file"))
        elif tag in ("connect", "weld"):
            pair = " and ".join(f'"{attrs[k]}"' for k in ("body1", "body2", "site1", "site2")
                                if k in attrs)
            problems.append(Problem(f"equality {tag} (line {line})",
                                    f"closes a kinematic loop between {pair or 'two bodies'}; "
                                    "morphoid analyses the kinematic tree with the loop cut, and "
                                    "checks that each symmetry maps the loop constraints "
                                    "onto each other", WARNING))
        elif tag in ("joint", "tendon"):
            pair = " and ".join(f'"{attrs[k]}"' for k in ("joint1", "joint2", "tendon1",
                                                          "tendon2") if k in attrs)
            problems.append(Problem(f"equality {tag} (line {line})",
                                    f"couples {pair}; morphoid treats coupled joints as "
                                    "independent, as mimic joints in a URDF", WARNING))
