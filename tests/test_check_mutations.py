"""Mutation suite of ``morphoid check`` (the acceptance test of issue 5).

Over every bundled robot whose recorded group (robot_specs/) is non-trivial and pairs bodies with
each other, one link's mass, CoM or rotational inertia, or one joint's origin or axis, is perturbed
by 1% and by 0.1% relative, or one joint's axis is flipped. Targets belong to a body that a
non-identity element maps onto *another* body (a self-paired body keeps a mirror under a mass or
inertia scaling), and are drawn with a fixed seed. Each mutant is written to tmp_path, its
package:// meshes pointing at nothing (they are never loaded), and checked with the library against
the committed spec (128 samples as recorded: identification costs ~0.1 s per robot whatever the
samples, so fewer would not buy time).

A mutation is *detected* when the check fails, and the perturbed link is *named* when a cause of
an error finding has the perturbed quantity and names the link (for a joint: the joint or its child
link); a flip, which changes the joint map, is named when an error finding names the joint. The
spec keeps every component of every pair (``link_residuals``, ``comparison.FINGERPRINT_COMPONENTS``),
so an edit shows even under a larger recorded difference of the same pair: every mutation is
detected and named at both levels.
"""

from __future__ import annotations

import time
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from lxml import etree

from morphoid.check.gate import check_robot, translate_action
from morphoid.robot.bundled import bundled_robots
from morphoid.robot.load import load_robot
from morphoid.symmetry.group import SymmetryGroup

pytestmark = pytest.mark.slow  # the mutation suite: every mutation identified and checked

SPECS = Path(__file__).resolve().parents[1] / "robot_specs"
SEED = 20240605
LEVELS = (1e-2, 1e-3)
LINK_KINDS = ("mass", "CoM", "rotational inertia")
JOINT_KINDS = ("joint origin", "joint axis")
FLIP = "axis flip"
# What the suite reaches against the committed specs at 1% and at 0.1% (124 of 124 each, see the
# printed table); with one number per pair, its worst quantity, it was 84.7% detected and 78.2%
# named at 1%.
MIN_DETECTED = 1.0
MIN_NAMED = 1.0


@dataclass(frozen=True)
class Mutation:
    """One perturbation of one robot."""

    robot: str
    kind: str
    target: str  # link (mass, CoM, inertia) or joint (origin, axis, flip) name
    level: float | None  # relative size; None for a flip
    names: frozenset[str]  # what counts as naming the target

    def __str__(self) -> str:
        size = "flip" if self.level is None else f"{100 * self.level:g}%"
        return f"{self.robot}: {self.kind} of {self.target} ({size})"


def _vector(text: str | None) -> np.ndarray:
    return np.array([float(x) for x in text.split()]) if text else np.zeros(3)


def _text(v: np.ndarray) -> str:
    return " ".join(repr(float(x)) for x in v)


def _unit(rng: np.random.Generator, orthogonal_to: np.ndarray | None = None) -> np.ndarray:
    v = rng.normal(size=3)
    if orthogonal_to is not None:
        v -= (v @ orthogonal_to) * orthogonal_to
    return v / np.linalg.norm(v)


def targets(robot, spec: SymmetryGroup, root) -> dict[str, list[str]]:
    """Links and joints of bodies that some element maps onto another body, by kind."""
    names = [j.name for j in robot.joints]
    paired_joints: set[str] = set()
    for element in spec.elements[1:]:
        joint_map = translate_action(element.action, spec.robot.joint_names, names).joint_map
        paired_joints |= {names[k] for k, m in enumerate(joint_map) if k != m}
    links = {link for j in robot.joints if j.name in paired_joints for link in j.links
             if link in robot.link_inertials and robot.link_inertials[link].mass > 0}
    xml_links = {el.get("name"): el for el in root.iter("link")}
    xml_joints = {el.get("name"): el for el in root.iter("joint")}

    def offset(el, path):
        origin = el.find(path)
        return origin is not None and np.linalg.norm(_vector(origin.get("xyz"))) > 1e-9

    def has_inertia(name):
        tensor = xml_links[name].find("inertial/inertia")
        return tensor is not None and any(float(tensor.get(k, 0)) > 0 for k in ("ixx", "iyy", "izz"))

    joints = sorted(paired_joints)
    return {  # a 1% change of a zero vector or tensor changes nothing: those are left out
        "mass": sorted(links),
        "CoM": sorted(n for n in links if offset(xml_links[n], "inertial/origin")),
        "rotational inertia": sorted(n for n in links if has_inertia(n)),
        "joint origin": [n for n in joints if offset(xml_joints[n], "origin")],
        "joint axis": joints,
        FLIP: joints,
    }


def plan(rng: np.random.Generator) -> list[tuple[str, SymmetryGroup, list[Mutation]]]:
    """One target per kind and robot, each at both levels (a flip once)."""
    out = []
    for name in sorted(bundled_robots()):
        spec = SymmetryGroup.load(SPECS / f"{name}.symmetry.yaml")
        if spec.order <= 1:
            continue
        robot = load_robot(name)
        pool = targets(robot, spec, etree.fromstring(bundled_robots()[name].path.read_bytes()))
        child = {j.name: j.links[0] for j in robot.joints if j.links}
        mutations = []
        for kind, names in pool.items():
            if not names:
                continue
            target = str(rng.choice(names))
            named = frozenset({target, child[target]} if target in child else {target})
            for level in (None,) if kind == FLIP else LEVELS:
                mutations.append(Mutation(name, kind, target, level, named))
        if mutations:
            out.append((name, spec, mutations))
    return out


def mutate(root, m: Mutation, rng: np.random.Generator) -> None:
    """Apply ``m`` to the parsed URDF, in place."""
    if m.kind in LINK_KINDS:
        inertial = next(el for el in root.iter("link") if el.get("name") == m.target).find("inertial")
        if m.kind == "mass":
            mass = inertial.find("mass")
            mass.set("value", repr(float(mass.get("value")) * (1 + m.level)))
        elif m.kind == "CoM":
            origin = inertial.find("origin")
            com = _vector(origin.get("xyz"))
            origin.set("xyz", _text(com + m.level * np.linalg.norm(com) * _unit(rng)))
        else:
            tensor = inertial.find("inertia")
            for key in ("ixx", "iyy", "izz", "ixy", "ixz", "iyz"):
                if tensor.get(key) is not None:
                    tensor.set(key, repr(float(tensor.get(key)) * (1 + m.level)))
        return
    joint = next(el for el in root.iter("joint") if el.get("name") == m.target)
    if m.kind == "joint origin":
        origin = joint.find("origin")
        xyz = _vector(origin.get("xyz"))
        origin.set("xyz", _text(xyz + m.level * np.linalg.norm(xyz) * _unit(rng)))
        return
    axis = joint.find("axis")
    if axis is None:
        axis = etree.SubElement(joint, "axis", xyz="1 0 0")  # the URDF default
    a = _vector(axis.get("xyz"))
    a /= np.linalg.norm(a)
    # A relative tilt by `level` rad; a flip reverses the axis.
    b = -a if m.kind == FLIP else a + m.level * _unit(rng, orthogonal_to=a)
    axis.set("xyz", _text(b / np.linalg.norm(b)))


def names_target(m: Mutation, findings) -> bool:
    """Whether an error finding names the target: through a cause of that quantity, or for a flip at all."""
    if m.kind == FLIP:
        return any(m.names & (set(f.links) | set(f.joints)) or any(n in f.message for n in m.names)
                   for f in findings)
    return any(c.discrepancy.quantity == m.kind
               and m.names & {c.discrepancy.source_link, c.discrepancy.image_link, c.target[1]}
               for f in findings for c in f.causes)


def mutants() -> tuple[list[str], dict[str, list[tuple[Mutation, bytes]]]]:
    """Every mutant, drawn in one pass with the seeded generator: robots planned, each URDF text by robot.

    The draws (targets, then directions in order) do not depend on how the checks are split, so each
    robot's checks can run in their own test (on their own xdist worker) and see the same mutants.
    """
    global _MUTANTS
    if _MUTANTS is None:
        rng = np.random.default_rng(SEED)
        planned, by_robot = [], {}
        for name, _spec, mutations in plan(rng):
            planned.append(name)
            text = bundled_robots()[name].path.read_bytes()
            by_robot[name] = []
            for m in mutations:
                root = etree.fromstring(text)
                mutate(root, m, rng)
                by_robot[name].append((m, etree.tostring(root)))
        _MUTANTS = (planned, by_robot)
    return _MUTANTS


_MUTANTS: tuple[list[str], dict[str, list[tuple[Mutation, bytes]]]] | None = None


def test_the_suite_covers_every_paired_robot_and_every_kind():
    planned, by_robot = mutants()
    mutations = [m for robot in by_robot.values() for m, _ in robot]
    assert len(mutations) >= 200 and len(planned) >= 20
    assert {(m.kind, m.level) for m in mutations} == {(k, lv) for k in (*LINK_KINDS, *JOINT_KINDS)
                                                      for lv in LEVELS} | {(FLIP, None)}


@pytest.mark.parametrize("name", sorted(bundled_robots()))
def test_mutation_suite(name, tmp_path, capsys):
    """Every mutation of ``name`` at 1% and 0.1% is detected and names its target; every flip too."""
    mutations = mutants()[1].get(name)
    if not mutations:
        pytest.skip(f"{name}: its recorded group is trivial or pairs no bodies with others")
    spec = SymmetryGroup.load(SPECS / f"{name}.symmetry.yaml")
    start = time.perf_counter()
    tally: dict[tuple[str, float | None], list[int]] = defaultdict(lambda: [0, 0, 0])
    misses = []
    for m, text in mutations:
        path = tmp_path / f"{name}.urdf"
        path.write_bytes(text)
        result = check_robot(path, spec)
        named = names_target(m, result.errors)
        detected = not result.holds
        row = tally[(m.kind, m.level)]
        row[0] += 1
        row[1] += detected
        row[2] += detected and named
        if not (detected and named):
            misses.append((m, detected, "; ".join(f.message for f in result.errors)[:200]))
    with capsys.disabled():
        print(f"\nmorphoid check mutation suite, {name}: {len(mutations)} mutations, "
              f"{time.perf_counter() - start:.1f} s (seed {SEED})")
        for (kind, level), (n, det, nam) in sorted(tally.items(), key=lambda kv: (kv[0][0], -(kv[0][1] or 0))):
            size = "flip" if level is None else f"{100 * level:g}%"
            print(f"  {kind:20s} {size:>6s} {n:4d} detected {det}/{n}, named {nam}/{n}")
        for m, detected, message in misses:
            print(f"  miss ({'detected' if detected else 'not detected'}): {m}: {message}")
    for level in LEVELS:
        rows = [v for (k, lv), v in tally.items() if lv == level]
        n = sum(r[0] for r in rows)
        if n:
            assert sum(r[1] for r in rows) / n >= MIN_DETECTED and sum(r[2] for r in rows) / n >= MIN_NAMED, (
                level, [str(m) for m, *_ in misses])
    flips = tally.get((FLIP, None))
    assert flips is None or flips[1] == flips[2] == flips[0]  # a flipped axis always changes the joint map


@pytest.mark.parametrize("name", ["solo12", "talos"])
def test_unmutated_copies_hold(name, tmp_path):
    """The control: the verbatim file, moved to tmp_path with its meshes unreachable, holds."""
    path = tmp_path / f"{name}.urdf"
    path.write_bytes(bundled_robots()[name].path.read_bytes())
    result = check_robot(path, SPECS / f"{name}.symmetry.yaml")
    assert result.holds and {f.rule.name for f in result.findings} <= {"spec-outdated"}
