"""MorphoSymm robot configs: export a spec as one MorphoSymm pairs right, and read one back.

MorphoSymm (PyPI ``morpho-symm``) builds each representation from one signed permutation per
generator of a *fixed* group: ``group_label`` selects an escnn group whose generators carry
hard-coded isometries (:data:`CONVENTION_SOURCE`, table :func:`convention`), and the i-th
``permutation_X`` / ``reflection_X`` entry is paired with the i-th generator, whatever element
of the robot it was meant for. The matrix convention ``rho(g)[i, perm[i]] = reflection[i]`` is
the spec's own ``(g.x)_i = sign_i x[perm_i]``. So the export picks a label whose isometries
are all symmetries of the robot and writes, for each of the label's generators in its order, the
robot's element with that very R (:func:`plan_export`); a group no label expresses is exported
as the largest subgroup one does, or refused.

Joint positions are measured from a zero configuration ``q_zero`` (base position, base
quaternion xyzw, then the joints; MorphoSymm's ``center_state`` takes ``q_zero - q``), on which
the action must be linear. morphoid's affine action ``(g.q)_i = s_i q[p_i] + o_i`` becomes
linear about a common fixed point ``q*`` (``q*_i = s_i q*[p_i] + o_i`` modulo 2 pi for every g),
so ``q_zero`` holds ``q*``: for Solo's up/down reflection ``q -> pi - q`` of the hip flexion,
``q* = pi/2``. A continuous joint may instead keep a half turn about ``q*`` (``t -> t + pi``
flips both ``cos`` and ``sin``, still a signed permutation). Offsets that no ``q*`` absorbs (a
revolute joint turned by a quarter turn, say) raise ExportError. ``q*`` and the offsets
``(I - rho) q*`` that go with it to the digit are in :mod:`morphoid.reps.fixed_point`.

Where MorphoSymm looks: ``load_symmetric_system(robot_name=NAME)`` reads
``<morpho_symm package>/cfg/robot/NAME.yaml`` and resolves ``defaults: [base_robot]`` from that
folder; a config elsewhere loads with ``load_symmetric_system(robot_cfg=OmegaConf.load(PATH))``
(the exported file carries every key that function reads). ``name`` is the robot_descriptions
module ``<name>_description`` MorphoSymm loads the URDF from (:data:`MORPHOSYMM_NAMES`).
"""

from __future__ import annotations

import ast
import importlib.util
import math
import os
import re
import stat
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml

from morphoid._numerics import wrap_offsets
from morphoid.algebra.point_group import describe
from morphoid.errors import ConfigError, ExportError
from morphoid.io.atomic import atomic_write
from morphoid.io.spec import dump_yaml
from morphoid.reps.fixed_point import joint_fixed_point, keeps_half_turn
from morphoid.reps.representations import main_branch, restrict
from morphoid.symmetry.candidates import MAX_IDENTICAL_BRANCHES
from morphoid.symmetry.group import SymmetryGroup

R_ATOL = 1e-6  # two isometries are the same when their matrices agree to this
MAX_CYCLIC_ORDER = MAX_IDENTICAL_BRANCHES  # C<n>: n copies of a branch on the base, as identify takes

CONVENTION_SOURCE = (
    "morpho-symm 0.1.10, morpho_symm/utils/robot_utils.py: get_escnn_group (label -> escnn "
    "group) and generate_euclidean_space_representations (rep_R3 on G.generators); generator "
    "order from escnn 1.0.11 (CyclicGroup: [element(1)]; DihedralGroup: [rotation (0, 1), "
    "reflection (1, 0)]; DirectProductGroup: G1's generators, then G2's)"
)

_S_XZ = np.diag([1.0, -1.0, 1.0])
_S_YZ = np.diag([-1.0, 1.0, 1.0])
_S_XY = np.diag([1.0, 1.0, -1.0])
_R180_Z = np.diag([-1.0, -1.0, 1.0])


@dataclass(frozen=True)
class Convention:
    """A MorphoSymm group label: the isometry R of each of its generators, in its order."""

    label: str
    generators: tuple[np.ndarray, ...]
    source: str  # how MorphoSymm builds it (see CONVENTION_SOURCE)

    @property
    def names(self) -> list[str]:
        """Names (morphoid's) of the generator isometries, e.g. ['s_xz', 's_yz']."""
        return [describe(R)[0] for R in self.generators]

    @property
    def rotations(self) -> list[np.ndarray]:
        """Every R of the group the generators generate, identity first."""
        return _closure(self.generators)

    @property
    def order(self) -> int:
        """|G|."""
        return len(self.rotations)


# The convention table, as data. Every label MorphoSymm's get_escnn_group accepts and whose rep_R3
# is a faithful representation of the group is here; the others are UNEXPRESSIBLE.
CONVENTIONS: dict[str, Convention] = {
    "C2": Convention("C2", (_S_XZ,), "CyclicGroup(2); rep_R3 = irrep(0) + irrep(1) + trivial "
                     "= diag(1, -1, 1): the sagittal reflection, never a rotation"),
    "K4": Convention("K4", (_S_XZ, _S_YZ), "Klein4 = C2 x C2; rep_R3 = 'rectangle' + trivial "
                     "with x and y swapped: generators diag(1, -1, 1), diag(-1, 1, 1)"),
    "D4": Convention("D4", (_R180_Z, _S_XZ), "DihedralGroup(2) (dihedralOnR3(n=2)); rep_R3 = "
                     "irrep(0, 1) + irrep(1, 1) + trivial: rotation diag(-1, -1, 1), reflection "
                     "diag(1, -1, 1)"),
    "DH2": Convention("DH2", (_S_XZ, _S_YZ, _S_XY), "FullCylindricalDiscrete(2) = C2 x D2; "
                      "rep_R3 hard-coded on the generators as [hy, hx, hz] = diag(1, -1, 1), "
                      "diag(-1, 1, 1), diag(1, 1, -1)"),
}
UNEXPRESSIBLE = (
    "C1 (MorphoSymm asserts a cyclic order >= 2); D<2n> for n != 2 (rep_R3 uses irrep(0, 1), "
    "which escnn's DihedralGroup has only for rotation order 2); DH<n> for n != 2 (three "
    "reflections hard-coded as generators of a group that needs a rotation)"
)
_TIE_ORDER = ("DH2", "K4", "D4", "C2")  # among labels of equal order: MorphoSymm's own configs use K4

# morphoid's bundled name -> the robot_descriptions module <name>_description MorphoSymm loads
# (robot_descriptions 2.0.0; MorphoSymm's cfg/robot/*.yaml use solo, anymal_b, bolt, a1, ...).
MORPHOSYMM_NAMES = {
    "solo12": "solo", "anymal": "anymal_b", "anymal_c": "anymal_c", "bolt": "bolt", "a1": "a1",
    "b1": "b1", "go1": "go1", "go2": "go2", "hyq": "hyq", "ur3": "ur3", "ur5": "ur5",
    "ur10": "ur10", "baxter": "baxter", "g1": "g1", "z1": "z1", "panda": "panda",
    "tiago": "tiago", "kinova": "gen2", "finger_edu": "finger_edu", "talos_full": "talos",
    "double_pendulum": "double_pendulum", "icub": "icub", "romeo": "romeo", "pr2": "pr2",
    "xarm7": "xarm7", "simple_humanoid": "simple_humanoid", "so100": "so_arm100",
    "so101": "so_arm101",
}
MORPHOSYMM_KEYS = ("group_label", "permutation_Q_js", "reflection_Q_js")  # how a config is recognised


def convention(label: str) -> Convention | None:
    """MorphoSymm's generator isometries for ``label`` (C<n> is the rotation by 2 pi / n about z)."""
    if label in CONVENTIONS:
        return CONVENTIONS[label]
    match = re.fullmatch(r"C(\d{1,6})", str(label))
    if match and 3 <= int(match.group(1)) <= MAX_CYCLIC_ORDER:
        n = int(match.group(1))
        return Convention(label, (_rot_z(2 * np.pi / n),), f"CyclicGroup({n}); rep_R3 = irrep(1) + "
                          f"trivial: generator element(1), the rotation by 360/{n} deg about z")
    return None


def morphosymm_label(label: str) -> str | None:
    """MorphoSymm's label for a morphoid structure label, if the abstract groups match.

    Abstract only: whether the robot's isometries are MorphoSymm's is :func:`plan_export`'s job.
    """
    if label == "C2xC2":
        return "K4"
    if label == "C2xC2xC2":
        return "DH2"
    if re.fullmatch(r"C\d+", label) and label != "C1":
        return label
    if label == "D2":
        return "D4"
    return None


def morphosymm_name(robot_name: str) -> str | None:
    """MorphoSymm's (robot_descriptions') name for a bundled robot, None if it has none known."""
    return MORPHOSYMM_NAMES.get(robot_name)


def morphosymm_config_dir() -> Path | None:
    """``<morpho_symm>/cfg/robot`` when MorphoSymm is installed (found without importing it)."""
    spec = importlib.util.find_spec("morpho_symm")
    if spec is None or not spec.submodule_search_locations:
        return None
    return Path(next(iter(spec.submodule_search_locations))) / "cfg" / "robot"


# ----------------------------------------------------------------------------- export
@dataclass(frozen=True)
class ExportPlan:
    """What is exported: the label, the subgroup it expresses, the element per generator."""

    label: str
    group: SymmetryGroup  # the exported (sub)group
    generators: tuple[str, ...]  # the robot's element paired with each of the label's generators
    left_out: tuple[str, ...]  # elements of the input group not exported
    obstacles: tuple[str, ...] = ()  # why larger expressible subgroups were not taken


def _expressible(group: SymmetryGroup) -> list[tuple[Convention, list[int], list[int]]]:
    """(convention, element indices of its closure, element index per generator) that fit."""
    labels = list(_TIE_ORDER)
    for e in group.elements:
        n = _z_rotation_order(e.R)
        if n is not None and n >= 3:
            labels.append(f"C{n}")
    out = []
    for label in dict.fromkeys(labels):
        conv = convention(label)
        members = [_element_with(group, R) for R in conv.rotations]
        if any(m is None for m in members):
            continue
        out.append((conv, sorted(set(members)), [_element_with(group, R) for R in conv.generators]))
    rank = {label: i for i, label in enumerate(_TIE_ORDER)}
    out.sort(key=lambda x: (-x[0].order, rank.get(x[0].label, len(rank))))
    return out


def _quoted(names) -> str:
    return ", ".join(repr(n) for n in names)


def plan_export(group: SymmetryGroup, subgroup: list[str] | None = None) -> ExportPlan:
    """The label and subgroup to export; ExportError (exit 2) when MorphoSymm cannot express it.

    Without ``subgroup``: the largest subgroup a MorphoSymm label expresses whose offsets a
    ``q_zero`` absorbs (``left_out`` says what is dropped). With it: exactly that subgroup, or
    ExportError naming the largest one that would do.
    """
    robot = group.robot.name
    if not group.robot.joints:
        raise ExportError(f"{robot} has no joints: a MorphoSymm config is a joint-space "
                          "representation (permutation_Q_js per generator), so there is nothing "
                          "to export")
    balls = [n for n, kind, _, _ in group.robot.joints if kind == "ball"]
    if balls:
        raise ExportError(f"{robot} has ball joints ({', '.join(balls)}): a MorphoSymm config maps "
                          "each joint coordinate by a sign, while a ball joint's quaternion and "
                          "angular velocity turn by a 3x3 rotation, so it cannot be written")
    target = restrict(group, subgroup) if subgroup is not None else group
    obstacles = []
    for conv, members, gens in _expressible(target):
        if conv.order == 1:
            continue
        names = [target.names[i] for i in members]
        candidate = restrict(target, names)
        try:
            joint_fixed_point(candidate)
        except ExportError as e:
            obstacles.append(f"{conv.label} {{{', '.join(names)}}}: {e}")
            continue
        if subgroup is not None and len(members) < target.order:
            raise ExportError(
                f"subgroup=[{_quoted(target.names)}] of {robot} ({_title(target)}) is not a group "
                f"MorphoSymm can express ({_labels_text()}); the largest it can is {conv.label}: "
                f"subgroup=[{_quoted(names)}]")
        left_out = tuple(n for n in group.names if n not in names)
        return ExportPlan(conv.label, candidate, tuple(target.names[i] for i in gens), left_out,
                          tuple(obstacles))
    why = obstacles[0] if obstacles else (
        f"MorphoSymm's labels fix the isometries ({_labels_text()}) and none is a subgroup of "
        f"{{{', '.join(target.names)}}}{_near_misses(target)}")
    raise ExportError(f"{robot}: MorphoSymm cannot express any symmetry of {_title(target)}: {why}")


def _near_misses(group: SymmetryGroup) -> str:
    """'; s_xz is 1.6e-03 from MorphoSymm's s_xz (a tilted plane or axis)' for near-equal R."""
    fixed = {describe(R)[0]: R for c in CONVENTIONS.values() for R in c.generators}
    out = []
    for e in group.elements[1:]:
        R = fixed.get(e.name)
        if R is not None and not np.allclose(R, e.R, atol=R_ATOL):
            out.append(f"{e.name} is {np.abs(R - e.R).max():.1e} from MorphoSymm's {e.name} "
                       f"(a tilted plane or axis)")
    return "; " + "; ".join(out) if out else ""


def morphosymm_config(group: SymmetryGroup, *, subgroup: list[str] | None = None,
                      name: str | None = None) -> MorphoSymmConfig:
    """The MorphoSymm config of ``group``, one permutation and reflection list per generator.

    The generators are the label's fixed ones, in the label's order (see :func:`plan_export`).
    """
    plan = plan_export(group, subgroup)
    sub = plan.group
    joints = sub.robot.joints
    starts = np.cumsum([0] + [int(j[2]) for j in joints])
    q_star = joint_fixed_point(sub)
    generators = [sub.element(n) for n in plan.generators]
    perm_q, refl_q, perm_v, refl_v = [], [], [], []
    for e in generators:
        perm, refl = [0] * int(starts[-1]), [0] * int(starts[-1])
        for i, (_, kind, _, _) in enumerate(joints):
            p, s = int(e.action.perm[i]), int(e.action.sign[i])
            r, c = int(starts[i]), int(starts[p])
            if kind == "continuous":  # (cos, sin) -> (cos, s sin), times -1 for a half turn
                half = -1 if keeps_half_turn(q_star, e.action, i) else 1
                perm[r:r + 2], refl[r:r + 2] = [c, c + 1], [half, half * s]
            else:
                perm[r], refl[r] = c, s
        perm_q.append(perm)
        refl_q.append(refl)
        perm_v.append([int(p) for p in e.action.perm])
        refl_v.append([int(s) for s in e.action.sign])

    conv = convention(plan.label)
    notes = [f"group_label {plan.label}: generator {k + 1} is MorphoSymm's {r} = the robot's "
             f"element {n}" for k, (r, n) in enumerate(zip(conv.names, plan.generators, strict=True))]
    if plan.left_out:
        why = f" ({plan.obstacles[0]})" if plan.obstacles else ""
        notes.insert(0, f"MorphoSymm cannot express {_title(group)}{why}; exported its subgroup "
                        f"{plan.label} {{{', '.join(sub.names)}}}, left out "
                        f"{', '.join(plan.left_out)}")
    ms_name = name or morphosymm_name(group.robot.name)
    if ms_name is None:
        ms_name = group.robot.name
        notes.append(f"no robot_descriptions module is known for {group.robot.name}: MorphoSymm "
                     f"loads the URDF of {ms_name}_description; pass name='...' to set another")
    q_zero = [0.0] * 6 + [1.0]  # base position, identity quaternion (xyzw)
    for i, (_, kind, _, _) in enumerate(joints):
        t = float(q_star[i])
        q_zero += [float(np.cos(t)), float(np.sin(t))] if kind == "continuous" else [t]
    document = {
        "defaults": ["base_robot", "_self_"],
        "name": ms_name,
        "group_label": plan.label,
        "morphoid_generators": list(plan.generators),
        "morphoid_robot": group.robot.name,
        "fix_base": sub.robot.base == "fixed",
        "rep_fields": "real",
        "hip_height": 1.0,
        "endeff_names": None,
        "init_q": None,
        "q_zero": [_clean(x) for x in q_zero],
        "permutation_Q_js": perm_q, "reflection_Q_js": refl_q,
        "permutation_TqQ_js": perm_v, "reflection_TqQ_js": refl_v,
    }
    legs = main_branch(sub)
    if legs is not None and len(legs.instances) > 1:
        # MorphoSymm's rows take their entry from perm[b]: the instance that goes to b.
        document["permutation_kin_chain"] = [
            [int(a) for a in np.argsort(sub.branch_permutations[e.name][legs.label])]
            for e in generators
        ]
        document["reflection_kin_chain"] = [[1] * len(legs.instances) for _ in generators]
    return MorphoSymmConfig(document, tuple(notes), plan)


@dataclass(frozen=True)
class MorphoSymmConfig:
    """The config document, notes for the user (subgroup, generator pairing), and the plan."""

    document: dict
    notes: tuple[str, ...]
    plan: ExportPlan | None = None


def loading_instructions(path: str | Path, name: str) -> list[str]:
    """Where MorphoSymm looks for configs and how to load this one (printed and in the header)."""
    folder = morphosymm_config_dir()
    where = str(folder) if folder is not None else "<site-packages>/morpho_symm/cfg/robot"
    return [
        f"MorphoSymm reads configs by name from {where}/<name>.yaml (defaults: base_robot "
        f"resolved from that folder): copy this file there as {name}.yaml and load it with "
        f"load_symmetric_system(robot_name={name!r})",
        f"or load it where it is: load_symmetric_system(robot_cfg=OmegaConf.load({str(path)!r}))",
    ]


def write_morphosymm(group: SymmetryGroup, path: str | Path, *, subgroup: list[str] | None = None,
                     name: str | None = None) -> MorphoSymmConfig:
    """Write the MorphoSymm config YAML atomically; return it with its notes."""
    config = morphosymm_config(group, subgroup=subgroup, name=name)
    plan = config.plan
    ms_name = config.document["name"]
    header = [
        f"MorphoSymm robot config exported by morphoid from the spec of {group.robot.name}.",
        f"group_label {plan.label} = {{{', '.join(plan.group.names)}}}; generator k is "
        f"MorphoSymm's fixed isometry k ({', '.join(convention(plan.label).names)}), here the "
        f"robot's {', '.join(plan.generators)}.",
        "rho(g)[i, perm[i]] = reflection[i]; q_zero = base (7) + joints, the point about which "
        "the joint-space action is linear.",
        *loading_instructions(path, ms_name),
    ]
    if plan.left_out:
        header.insert(1, f"Left out (MorphoSymm cannot express them with {plan.label}): "
                         f"{', '.join(plan.left_out)}.")
    body = _annotated(dump_yaml(config.document, allow_unicode=False))
    text = "".join(f"# {_comment_text(line)}\n" for line in header) + body
    if yaml.safe_load(text) != config.document:  # a guard: the comments hold no data, the emitter all of it
        raise ExportError(f"{path}: the MorphoSymm config does not read back as written; nothing written, "
                          "please report this")
    atomic_write(Path(path), text)
    return config


# MorphoSymm's own defaults (base_robot.yaml, "Visualization aux variables"; morpho_symm/robots/
# PinSimWrapper.py and PinBulletWrapper.py): written as they are, with what each means, since
# morphoid computes none of them.
PLACEHOLDER_COMMENTS = {
    "hip_height": "hip_height: MorphoSymm's default, not this robot's: its visualization scripts place "
                  "the robot and the camera by it; set the resting hip height [m] to draw it well",
    "endeff_names": "endeff_names: null lets MorphoSymm's PyBullet wrapper guess the end effectors (the "
                    "joints outside the joint space not named base, hip, imu, camera, ...); list them to choose",
    "init_q": "init_q: null starts MorphoSymm's simulation at its default: base at the origin, identity "
              "quaternion, every joint at 0 (not q_zero)",
}


def _comment_text(text: str) -> str:
    """``text`` as one line of printable ASCII: anything else (newline, NUL, non-ASCII) escaped.

    A YAML comment ends at a line break (PyYAML also breaks at U+0085, U+2028, U+2029), so a
    name that carried one into the header would start a key of its own.
    """
    return "".join(c if " " <= c <= "~" else ascii(c)[1:-1] for c in text)


def _annotated(text: str) -> str:
    """The emitted config with a fixed comment above each placeholder key (top-level lines only)."""
    out = []
    for line in text.splitlines(keepends=True):
        key = line.split(":", 1)[0]
        if key in PLACEHOLDER_COMMENTS and line.startswith(f"{key}: "):
            out.append(f"# {PLACEHOLDER_COMMENTS[key]}\n")
        out.append(line)
    return "".join(out)


# ----------------------------------------------------------------------------- reading configs
@dataclass(frozen=True)
class ConfigEntry:
    """Generator k of a MorphoSymm config: MorphoSymm's isometry and the joint map written for it."""

    index: int
    name: str  # morphoid's name of R, e.g. s_xz
    R: np.ndarray
    perm: np.ndarray  # velocity coordinates (TqQ_js), one per joint
    sign: np.ndarray
    half_turn: np.ndarray  # bool per joint: Q_js's (cos, sin) block negated (continuous joints)


@dataclass(frozen=True)
class ReadConfig:
    """A MorphoSymm robot config, read and checked against the robot's joints."""

    path: str
    label: str
    convention: Convention
    name: str
    fix_base: bool
    q_zero_js: np.ndarray  # joint angles [rad] / positions [m], one per joint (continuous: the angle)
    entries: tuple[ConfigEntry, ...]
    notes: tuple[str, ...]


def is_morphosymm_config(document) -> bool:
    """A MorphoSymm robot config (its keys), not a morphoid spec."""
    return (isinstance(document, dict) and "schema_version" not in document
            and any(k in document for k in (*MORPHOSYMM_KEYS, "permutation_TqQ_js")))


def is_morphosymm_file(path: str | Path) -> bool:
    """``path`` holds a MorphoSymm robot config by its own keys (or ``defaults``), not a morphoid spec.

    Only the file itself is read: its parents are read, and their problems reported, by
    :func:`read_config_document`. An unreadable file is not one (the spec reader names its problem).
    """
    try:
        document = _read_yaml_mapping(Path(path))
    except ConfigError:
        return False
    return is_morphosymm_config(document) or ("defaults" in document and "schema_version" not in document)


MAX_DEFAULTS_DEPTH = 8  # parents of parents in a defaults chain (MorphoSymm's own: 1, base_robot)
MAX_DEFAULTS_FILES = 32  # config files one defaults graph may read
MAX_CONFIG_BYTES = 2**20  # a config of 300 joints and 8 generators is under 100 kB
_DEFAULT_NAME = re.compile(r"[A-Za-z0-9_+\-][A-Za-z0-9_.+\-]*(/[A-Za-z0-9_+\-][A-Za-z0-9_.+\-]*)*")


def read_config_document(path: str | Path) -> dict:
    """The YAML mapping of a config, its ``defaults`` merged in as MorphoSymm does.

    MorphoSymm's ``load_config_hierarchy`` loads each parent named in ``defaults`` from the
    config's own folder and lets the child override it; a parent that is not there (an exported
    config outside MorphoSymm's folder names ``base_robot``) is skipped here. A parent is a name
    inside that folder (no ``..``, no absolute path, no symlink out of it), each file is read once
    (a cycle or a diamond reads nothing twice), at most ``MAX_DEFAULTS_DEPTH`` deep and
    ``MAX_DEFAULTS_FILES`` in all. ConfigError names the file for anything unreadable and never
    echoes a parent's content.
    """
    path = Path(path)
    folder = path.parent.resolve()
    seen: set[Path] = set()

    def read(file: Path, depth: int) -> dict:
        seen.add(file.resolve())
        document = _read_yaml_mapping(file)
        parents = document.get("defaults") or []
        if not isinstance(parents, list) or len(parents) > MAX_DEFAULTS_FILES:
            raise ConfigError(f"{file}: defaults: expected a list of at most {MAX_DEFAULTS_FILES} config names")
        merged: dict = {}
        for k, parent in enumerate(parents):
            if not isinstance(parent, str) or parent == "_self_":
                continue
            if not _DEFAULT_NAME.fullmatch(parent) or len(parent) > 200:
                raise ConfigError(f"{file}: defaults[{k}]: not a config name in {path.parent}/ (letters, digits, "
                                  "'_+-.' and '/' between names; no '..', no absolute path)")
            parent_path = file.parent / f"{parent}.yaml"
            resolved = parent_path.resolve()
            if folder not in resolved.parents:
                raise ConfigError(f"{file}: defaults[{k}]: {parent}.yaml resolves outside the config's folder "
                                  f"{path.parent}/; MorphoSymm reads parents from that folder only")
            if resolved in seen or not resolved.is_file():
                continue  # read once; a missing parent is MorphoSymm's base_robot, not here
            if depth >= MAX_DEFAULTS_DEPTH or len(seen) >= MAX_DEFAULTS_FILES:
                raise ConfigError(f"{path}: defaults: the chain reaches more than {MAX_DEFAULTS_DEPTH} levels or "
                                  f"{MAX_DEFAULTS_FILES} files (at {file}, defaults[{k}]); flatten it")
            merged.update(read(parent_path, depth + 1))
        merged.update(document)
        return merged

    return read(path, 0)


def _read_yaml_mapping(path: Path) -> dict:

    try:
        if not stat.S_ISREG(path.stat().st_mode):  # a FIFO would block the read forever
            raise ConfigError(f"{path}: not a regular file (a folder, FIFO or device); name a config YAML file")
        with open(path, "rb", opener=lambda p, flags: os.open(p, flags | os.O_NONBLOCK)) as handle:
            data = handle.read(MAX_CONFIG_BYTES + 1)
        if len(data) > MAX_CONFIG_BYTES:
            raise ConfigError(f"{path}: over {MAX_CONFIG_BYTES} bytes, more than a robot config holds")
        document = yaml.safe_load(data.decode("utf-8"))
    except FileNotFoundError as e:
        raise ConfigError(f"{path}: no such file") from e
    except OSError as e:
        raise ConfigError(f"{path}: cannot read it: {e.strerror}") from e
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        raise ConfigError(f"{path}:{f' line {mark.line + 1}' if mark else ''}: not valid YAML") from e
    except (ValueError, RecursionError, MemoryError) as e:  # not UTF-8; an int of 4300+ digits; deep nesting
        raise ConfigError(f"{path}: not a YAML text file ({type(e).__name__})") from e
    if not isinstance(document, dict):
        raise ConfigError(f"{path}: not a MorphoSymm robot config (expected a mapping with "
                          f"{', '.join(MORPHOSYMM_KEYS)})")
    return document


def read_config(document: dict, path: str | Path, joints) -> ReadConfig:
    """Pair a config's entries with MorphoSymm's generators for its label, on ``joints``.

    ``joints`` are the robot's ``(name, type, nq, nv)`` in pinocchio order (MorphoSymm's joint
    order). Raises ConfigError (one line: file, key, fix) for anything MorphoSymm would reject or
    misread.
    """
    path = str(path)
    missing = [k for k in MORPHOSYMM_KEYS if k not in document]
    if missing:
        raise ConfigError(f"{path}: not a MorphoSymm robot config: no {', '.join(missing)}")
    label = document["group_label"]
    label = str(label)[:40] if isinstance(label, str) else repr(label)[:40]
    cyclic = re.fullmatch(r"C(\d+)", label) if len(str(document["group_label"])) <= 40 else None
    if cyclic and int(cyclic.group(1)) > MAX_CYCLIC_ORDER:
        raise ConfigError(f"{path}: group_label {label}: a rotation by 360/n deg moves n identical branches, "
                          f"and morphoid takes at most {MAX_CYCLIC_ORDER} (C<n> up to C{MAX_CYCLIC_ORDER})")
    if len(str(document["group_label"])) > 40:
        raise ConfigError(f"{path}: group_label {label}...: not a label MorphoSymm knows; use one of "
                          f"{_labels_text()}")
    conv = convention(label)
    if conv is None:
        raise ConfigError(f"{path}: group_label {label}: not a group MorphoSymm builds with faithful "
                          f"isometries; use one of {_labels_text()} (unexpressible: {UNEXPRESSIBLE})")
    n = len(joints)
    starts = np.cumsum([0] + [int(j[2]) for j in joints])
    nq = int(starts[-1])
    if n == 0:
        raise ConfigError(f"{path}: the robot has no joints; a MorphoSymm config needs a joint space")
    k = len(conv.generators)
    perm_q = _entry_lists(document, "permutation_Q_js", path, k, nq)
    refl_q = _entry_lists(document, "reflection_Q_js", path, k, nq)
    notes = []
    count = len(document["permutation_Q_js"] or [])
    if count > k:
        notes.append(f"{count - k} entries beyond {label}'s {k} generator(s) are ignored by MorphoSymm")
    if _given(document, "permutation_TqQ_js"):
        perm_v = _entry_lists(document, "permutation_TqQ_js", path, k, n)
        refl_v = _entry_lists(document, "reflection_TqQ_js", path, k, n)
    elif nq == n:  # base_robot: permutation_TqQ_js: ${.permutation_Q_js}
        perm_v, refl_v = perm_q, refl_q
    else:
        raise ConfigError(f"{path}: permutation_TqQ_js: needed, since the robot has continuous "
                          f"joints (dim Q_js {nq} != dim TqQ_js {n})")
    entries = []
    for g in range(k):
        perm = np.array(perm_v[g], dtype=int)
        sign = np.array(refl_v[g], dtype=float)
        _check_signed_permutation(path, "TqQ_js", g, perm, sign)
        half = np.zeros(n, dtype=bool)
        for i, (jname, kind, _, _) in enumerate(joints):
            r, c = int(starts[i]), int(starts[int(perm[i])])
            rows_p, rows_s = list(perm_q[g][r:r + int(joints[i][2])]), list(refl_q[g][r:r + int(joints[i][2])])
            if kind == "continuous":
                ok = rows_p == [c, c + 1] and abs(rows_s[0]) == 1 and rows_s[1] == rows_s[0] * sign[i]
                half[i] = ok and rows_s[0] < 0
            else:
                ok = rows_p == [c] and rows_s == [sign[i]]
            if not ok:
                raise ConfigError(
                    f"{path}: permutation_Q_js[{g}] / reflection_Q_js[{g}] at joint {jname}: "
                    f"{rows_p} / {rows_s} is not the position map of TqQ_js's {int(perm[i])} / "
                    f"{sign[i]:+.0f}; write {_q_rows(joints, starts, i, perm, sign, half[i])}")
        entries.append(ConfigEntry(g, conv.names[g], conv.generators[g], perm, sign, half))
    q_zero = _q_zero(document.get("q_zero"), path, joints, starts)
    return ReadConfig(path, label, conv, str(document.get("name", "")), bool(document.get("fix_base", False)),
                      q_zero, tuple(entries), tuple(notes))


def entry_action(config: ReadConfig, entry: ConfigEntry, joints):
    """The spec-convention JointAction MorphoSymm applies for ``entry``.

    MorphoSymm centres ``c = q_zero - q``, maps ``c -> rho c`` and uncentres, so
    ``q_i -> s_i q[p_i] + q0_i - s_i q0[p_i]`` (plus a half turn where Q_js negates a
    continuous joint's (cos, sin)).
    """
    from morphoid.symmetry.joint_action import JointAction

    q0 = config.q_zero_js
    offset = q0 - entry.sign * q0[entry.perm] + np.where(entry.half_turn, np.pi, 0.0)
    offset = wrap_offsets(offset, [kind != "prismatic" for _, kind, _, _ in joints], snap=1e-12)
    return JointAction(perm=entry.perm.copy(), sign=entry.sign.copy(), offset=offset)


def _given(document: dict, key: str) -> bool:
    value = document.get(key)
    return value is not None and not (isinstance(value, str) and value.startswith("${"))


def _entry_lists(document: dict, key: str, path: str, k: int, dim: int) -> list[list]:
    value = document.get(key)
    if not isinstance(value, list) or len(value) < k:
        have = len(value) if isinstance(value, list) else 0
        raise ConfigError(f"{path}: {key}: {k} list(s) needed, one per generator of "
                          f"{document['group_label']}, found {have}")
    reflection = key.startswith("reflection")
    rows = []
    for g, row in enumerate(value[:k]):
        if not isinstance(row, list) or len(row) != dim:
            size = len(row) if isinstance(row, list) else "no list"
            raise ConfigError(f"{path}: {key}[{g}]: expected {dim} numbers (the robot's joint "
                              f"space), found {size}")
        entries = []
        for i, x in enumerate(row):
            number = _whole_number(x)
            valid = number in (1, -1) if reflection else number is not None and 0 <= number < dim
            if not valid:
                want = ("1 or -1 (a sign)" if reflection else
                        f"a whole number from 0 to {dim - 1} (an index; a fraction would be truncated)")
                raise ConfigError(f"{path}: {key}[{g}][{i}]: {_shown_entry(x)} is not {want}")
            entries.append(number)
        rows.append(entries)
    return rows


def _whole_number(x) -> int | None:
    """``x`` as an int when it is one (``3`` or ``3.0``), else None (NaN, 1.9, 1e300 beyond any index, True)."""
    if isinstance(x, bool):
        return None
    if isinstance(x, int):
        return x if abs(x) < 2**31 else None
    if isinstance(x, float) and math.isfinite(x) and x.is_integer() and abs(x) < 2**31:
        return int(x)
    return None


def _shown_entry(x) -> str:
    if isinstance(x, int) and not isinstance(x, bool) and abs(x) >= 10**12:
        return "an integer this large"
    return repr(x)[:40]


def _check_signed_permutation(path, rep, g, perm, sign):
    n = len(perm)
    if sorted(perm.tolist()) != list(range(n)):
        raise ConfigError(f"{path}: permutation_{rep}[{g}]: not a permutation of 0..{n - 1}")
    if not np.all(np.abs(sign) == 1):
        raise ConfigError(f"{path}: reflection_{rep}[{g}]: entries must be 1 or -1")


def _q_rows(joints, starts, i, perm, sign, half) -> str:
    c = int(starts[int(perm[i])])
    if joints[i][1] == "continuous":
        h = -1 if half else 1
        return f"[{c}, {c + 1}] / [{h}, {int(h * sign[i])}]"
    return f"[{c}] / [{int(sign[i])}]"


MAX_Q_ZERO = 1e6  # [m, rad]: |q_zero| entries; beyond, cos and sin of an angle keep no digit of it
_SAFE_NAMES = {"pi": math.pi, "np.pi": math.pi, "math.pi": math.pi}


def _number(value, path: str, index: int) -> float:
    """A q_zero entry: a number or an arithmetic expression of pi (MorphoSymm eval()s them)."""
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        out = float(value) if not isinstance(value, int) or abs(value) < 2**63 else math.inf
        if not (math.isfinite(out) and abs(out) <= MAX_Q_ZERO):
            raise ConfigError(f"{path}: q_zero[{index}] = {_shown_entry(value)}: not a finite number within "
                              f"+-{MAX_Q_ZERO:g} (base position [m], quaternion, joints [rad, m])")
        return out

    def ev(node):
        if isinstance(node, ast.Expression):
            return ev(node.body)
        if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
            return float(node.value)
        if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.USub, ast.UAdd)):
            return -ev(node.operand) if isinstance(node.op, ast.USub) else ev(node.operand)
        if isinstance(node, ast.BinOp) and isinstance(node.op, (ast.Add, ast.Sub, ast.Mult, ast.Div)):
            a, b = ev(node.left), ev(node.right)
            return {ast.Add: a + b, ast.Sub: a - b, ast.Mult: a * b,
                    ast.Div: a / b if b else math.nan}[type(node.op)]
        text = ast.unparse(node)
        if text in _SAFE_NAMES:
            return _SAFE_NAMES[text]
        raise ValueError(text)

    try:
        out = ev(ast.parse(str(value), mode="eval"))
    except (SyntaxError, ValueError, RecursionError):
        out = math.nan
    if not (math.isfinite(out) and abs(out) <= MAX_Q_ZERO):
        raise ConfigError(f"{path}: q_zero[{index}] = {str(value)[:40]!r}: not a number or an expression of "
                          f"np.pi such as -np.pi/2 (finite, within +-{MAX_Q_ZERO:g})")
    return out


def _q_zero(value, path: str, joints, starts) -> np.ndarray:
    n, nq = len(joints), int(starts[-1])
    if value is None:
        return np.zeros(n)  # pinocchio's neutral configuration
    if not isinstance(value, list) or len(value) != 7 + nq:
        size = len(value) if isinstance(value, list) else "no list"
        raise ConfigError(f"{path}: q_zero: expected 7 + {nq} entries (base position, base "
                          f"quaternion, then the joints), found {size}")
    numbers = np.array([_number(v, path, i) for i, v in enumerate(value)])[7:]
    out = np.zeros(n)
    for i, (_, kind, _, _) in enumerate(joints):
        r = int(starts[i])
        out[i] = math.atan2(numbers[r + 1], numbers[r]) if kind == "continuous" else numbers[r]
    return out


# ----------------------------------------------------------------------------- small helpers
def _rot_z(theta: float) -> np.ndarray:
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _closure(generators) -> list[np.ndarray]:
    out = [np.eye(3)]
    frontier = [np.eye(3)]
    while frontier:
        a = frontier.pop()
        for g in generators:
            b = a @ g
            if not any(np.allclose(b, c, atol=R_ATOL) for c in out):
                out.append(b)
                frontier.append(b)
    return out


def _z_rotation_order(R: np.ndarray) -> int | None:
    """The order n when R is the rotation by +2 pi / n about z, else None."""
    if not np.allclose(R[2], [0, 0, 1], atol=R_ATOL) or np.linalg.det(R) < 0:
        return None
    theta = math.atan2(R[1, 0], R[0, 0])
    if theta <= R_ATOL:
        return None
    n = round(2 * math.pi / theta)
    return n if n >= 2 and np.allclose(R, _rot_z(2 * math.pi / n), atol=R_ATOL) else None


def _element_with(group: SymmetryGroup, R: np.ndarray) -> int | None:
    return next((i for i, e in enumerate(group.elements) if np.allclose(e.R, R, atol=R_ATOL)), None)


def _title(group: SymmetryGroup) -> str:
    return f"{group.label} {{{', '.join(group.names)}}}"


def _labels_text() -> str:
    parts = [f"{c.label} = [{', '.join(c.names)}]" for c in CONVENTIONS.values()]
    return "; ".join(parts + [f"C<n> (3 <= n <= {MAX_CYCLIC_ORDER}) = [r<360/n>_z]"])


def _clean(x: float) -> float:
    return 0.0 if abs(x) < 1e-15 else float(x)

