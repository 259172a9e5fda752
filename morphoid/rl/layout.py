"""The observation layout of an RL environment: which term sits where, under which representation.

A layout file (YAML) names the simulator's joint order, an optional default pose and the terms of
each observation group, in order, with their representation; sizes follow from the
representations (see :mod:`morphoid.rl.export` for what each one means)::

    joint_order: [LF_HAA, LH_HAA, RF_HAA, RH_HAA, LF_HFE, ...]   # the simulator's joint order
    default_joint_pos: {LF_HFE: 0.4, ".*H_HFE": -0.4}            # names or Isaac Lab regexes
    leg_order: [LF_HAA, RF_HAA, LH_HAA, RH_HAA]                  # optional: legs/legs*R3 order
    groups:
      policy:                          # a list of terms, or {history: H, terms: [...]}
        - {term: base_ang_vel, rep: R3_pseudo, history: 5}
        - {term: joint_pos, rep: Q_js}                           # q - default_joint_pos
        - {term: height_scan, rep: grid, shape: [11, 17], axes: [y, x]}
        - {term: phase, rep: invariant, size: 2}
        - {term: gait_clock, rep: clock, phases: {LF_HAA: 0, RH_HAA: 0, RF_HAA: 0.5, LH_HAA: 0.5}}
    actions: {rep: TqQ_js}             # or a list of terms like a group

A term may take ``history: H`` (H frames, oldest first, each mapped alike: Isaac Lab's
``history_length`` with ``flatten_history_dim=True``), ``joints: [...]`` (a subset of
``joint_order`` for a joint representation), ``relative: false`` (a ``Q_js`` term measured from
zero, not from the default pose), ``size: n`` (required for ``invariant``; for any other
representation a check of its dimension) and ``phases`` (required for ``clock``: each leg's phase
offset in the gait, in periods, the leg named by any of its joints as in ``leg_order``; the
term holds ``(sin 2 pi phi, cos 2 pi phi)`` of the gait's clock phi, or ``(cos, sin)`` with
``encoding: cos_sin``). Parsing collects every problem of the file in one
:class:`LayoutError`.
"""

from __future__ import annotations

import hashlib
import math
import os
import stat
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

import yaml

from morphoid.errors import LayoutError
from morphoid.reps.representations import MAX_DIM
from morphoid.rl.patterns import PatternError, compile_pattern
from morphoid.robot.validation import MAX_JOINTS

TOP_KEYS = ("joint_order", "default_joint_pos", "leg_order", "groups", "actions")
TERM_KEYS = ("term", "rep", "history", "shape", "axes", "size", "joints", "relative", "phases", "encoding")
CLOCK_ENCODINGS = ("sin_cos", "cos_sin")
GRID_AXES = ("x", "y")
MAX_LAYOUT_BYTES = 2**20  # a layout of 300 joints and 50 terms is under 20 kB
MAX_GROUPS = 64  # observation groups
MAX_GROUP_TERMS = 256  # terms of one group
# MAX_DIM (4096) bounds every group's values (history x frame) and every frame: the maps build
# |G| x d x d matrices per frame and |G| x dim tables per group.


@dataclass(frozen=True)
class LayoutTerm:
    """One observation (or action) term: a block of ``history * d`` values of one representation."""

    name: str
    rep: str
    where: str  # e.g. "groups/policy/7 (height_scan)", for messages
    history: int = 1
    shape: tuple[int, ...] = ()  # grid: cells per axis
    axes: tuple[str, ...] = ()  # grid: the horizontal axis of each array axis, e.g. ("y", "x")
    size: int | None = None
    joints: tuple[str, ...] | None = None  # None: the whole joint_order
    relative: bool = True  # Q_js: measured from default_joint_pos
    phases: tuple[tuple[str, float], ...] = ()  # clock: (a joint of the leg, its phase offset [periods])
    encoding: str = "sin_cos"  # clock: the order of its two values


@dataclass(frozen=True)
class Layout:
    """A parsed layout file; ``default_joint_pos`` is resolved to one value per joint [rad, m]."""

    path: str
    sha256: str
    joint_order: tuple[str, ...]
    default_joint_pos: dict[str, float] | None
    leg_order: tuple[str, ...] | None
    groups: dict[str, tuple[LayoutTerm, ...]]
    actions: tuple[LayoutTerm, ...] | None


def load_layout(path: str | Path) -> Layout:
    """Read and parse a layout YAML; LayoutError naming the file and every problem otherwise."""
    path = Path(path)
    try:
        mode = path.stat().st_mode
        if not stat.S_ISREG(mode):  # a FIFO or a device would block the read or never end
            raise LayoutError(str(path), ["not a regular file (a folder, FIFO or device); name a layout "
                                          "YAML file"])
        with open(path, "rb", opener=lambda p, flags: os.open(p, flags | os.O_NONBLOCK)) as handle:
            data = handle.read(MAX_LAYOUT_BYTES + 1)
    except FileNotFoundError as e:
        raise LayoutError(str(path), ["no such layout file; write one as in the README "
                                      "(section RL training)"]) from e
    except OSError as e:
        raise LayoutError(str(path), [f"cannot read the layout: {e.strerror}"]) from e
    if len(data) > MAX_LAYOUT_BYTES:
        raise LayoutError(str(path), [f"over {MAX_LAYOUT_BYTES} bytes; a layout names joints and terms "
                                      "(under 20 kB for 300 joints)"])
    try:
        doc = yaml.safe_load(data)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        line = f"line {mark.line + 1}: " if mark else ""
        raise LayoutError(str(path), [f"{line}not valid YAML"]) from e
    except ValueError as e:  # an integer of more than 4300 digits, not UTF-8 text
        raise LayoutError(str(path), [f"not a YAML text layout ({str(e)[:80]})"]) from e
    except (RecursionError, MemoryError) as e:  # nesting deeper than Python's stack
        raise LayoutError(str(path), [f"nested too deeply to read ({type(e).__name__}); a layout is a "
                                      "mapping of lists of terms"]) from e
    return parse_layout(doc, str(path), hashlib.sha256(data).hexdigest())


def parse_layout(doc, where: str = "<layout>", sha256: str = "") -> Layout:
    """A Layout from plain data (what the YAML file holds)."""
    problems: list[str] = []
    if not isinstance(doc, dict):
        raise LayoutError(where, ["expected a mapping with joint_order and groups"])
    for key in doc:
        if key not in TOP_KEYS:
            problems.append(f"unknown key {key!r} (keys: {', '.join(TOP_KEYS)})")
    joint_order = _names(doc.get("joint_order"), "joint_order", problems, required=True)
    default = _default_pose(doc.get("default_joint_pos"), joint_order, problems)
    leg_order = None
    if doc.get("leg_order") is not None:
        leg_order = _names(doc["leg_order"], "leg_order", problems, required=True)
    groups: dict[str, tuple[LayoutTerm, ...]] = {}
    raw_groups = doc.get("groups")
    if not isinstance(raw_groups, dict) or not raw_groups:
        problems.append("groups: missing; give each observation group (policy, critic, ...) a list of "
                        "terms {term: NAME, rep: REP}")
    elif len(raw_groups) > MAX_GROUPS:
        problems.append(f"groups: {len(raw_groups)} groups, over the limit of {MAX_GROUPS}")
    else:
        for name, value in raw_groups.items():
            groups[str(name)] = _terms(value, f"groups/{name}", joint_order, problems)
    actions = None
    if doc.get("actions") is not None:
        raw = doc["actions"]
        if isinstance(raw, dict) and "rep" in raw and "terms" not in raw:
            raw = [{"term": "actions", **raw}]
        actions = _terms(raw, "actions", joint_order, problems)
    if problems:
        raise LayoutError(where, problems)
    return Layout(where, sha256, joint_order, default, leg_order, groups, actions)


# ----------------------------------------------------------------------------- parts
def _names(value, key: str, problems: list[str], required: bool) -> tuple[str, ...]:
    if value is None:
        if required:
            problems.append(f"{key}: missing; list the simulator's joint names in its order "
                            "(Isaac Lab: env.scene['robot'].joint_names)")
        return ()
    if not isinstance(value, list) or not all(isinstance(n, str) and n for n in value):
        problems.append(f"{key}: expected a list of joint names")
        return ()
    if len(value) > MAX_JOINTS:
        problems.append(f"{key}: {len(value)} names, over morphoid's limit of {MAX_JOINTS} joints")
        return ()
    twice = sorted(n for n, count in Counter(value).items() if count > 1)
    if twice:
        problems.append(f"{key}: {', '.join(twice)} listed twice")
    return tuple(value)


def _default_pose(value, joint_order: tuple[str, ...], problems: list[str]) -> dict[str, float] | None:
    """One value per joint from exact names or Isaac Lab style regexes (full match)."""
    if value is None:
        return None
    if isinstance(value, dict) and len(value) > MAX_JOINTS:
        problems.append(f"default_joint_pos: {len(value)} keys, over morphoid's limit of {MAX_JOINTS} joints")
        return None
    if isinstance(value, list):
        if len(value) != len(joint_order) or not all(_is_number(v) for v in value):
            problems.append(f"default_joint_pos: a list needs one number per joint of joint_order "
                            f"({len(joint_order)}), got {len(value)}")
            return None
        return {n: float(v) for n, v in zip(joint_order, value)}
    if not isinstance(value, dict):
        problems.append("default_joint_pos: expected a mapping JOINT: VALUE (names or regexes)")
        return None
    pose: dict[str, float] = {}
    source: dict[str, str] = {}
    for key, v in value.items():
        key = str(key)
        if not _is_number(v):
            problems.append(f"default_joint_pos/{key}: {v!r} is not a number")
            continue
        if key in joint_order:
            matched = [key]
        else:
            try:
                pattern = compile_pattern(key)
            except PatternError as e:
                problems.append(f"default_joint_pos/{key}: not a joint of joint_order, and as a regex: {e}")
                continue
            matched = [n for n in joint_order if pattern.fullmatch(n)]
        if not matched:
            problems.append(f"default_joint_pos/{key}: matches no joint of joint_order (is it missing there?)")
        for name in matched:
            if name in pose and pose[name] != float(v):
                problems.append(f"default_joint_pos: {name} is set by both {source[name]!r} and {key!r}")
            pose[name], source[name] = float(v), key
    return {n: pose.get(n, 0.0) for n in joint_order}


def _terms(value, where: str, joint_order, problems: list[str]) -> tuple[LayoutTerm, ...]:
    history = 1
    if isinstance(value, dict):
        unknown = [k for k in value if k not in ("terms", "history")]
        if unknown:
            problems.append(f"{where}: unknown key {unknown[0]!r} (a group is a list of terms or "
                            "{history: H, terms: [...]})")
        history = _positive(value.get("history", 1), f"{where}/history", problems)
        value = value.get("terms")
    if not isinstance(value, list) or not value:
        problems.append(f"{where}: expected a list of terms {{term: NAME, rep: REP}}")
        return ()
    if len(value) > MAX_GROUP_TERMS:
        problems.append(f"{where}: {len(value)} terms, over the limit of {MAX_GROUP_TERMS}")
        return ()
    terms, seen = [], set()
    for k, item in enumerate(value):
        term = _term(item, f"{where}/{k}", history, joint_order, problems)
        if term is None:
            continue
        if term.name in seen:
            problems.append(f"{term.where}: term {term.name!r} appears twice in {where}")
        seen.add(term.name)
        terms.append(term)
    return tuple(terms)


def _term(item, where: str, history: int, joint_order, problems: list[str]) -> LayoutTerm | None:
    if not isinstance(item, dict) or not isinstance(item.get("term"), str) or not item.get("term"):
        problems.append(f"{where}: expected {{term: NAME, rep: REP}}")
        return None
    name = item["term"]
    where = f"{where} ({name})"
    for key in item:
        if key not in TERM_KEYS:
            problems.append(f"{where}: unknown key {key!r} (keys: {', '.join(TERM_KEYS)})")
    rep = item.get("rep")
    if not isinstance(rep, str) or not rep.strip():
        problems.append(f"{where}: rep missing (e.g. R3, R3_pseudo, Q_js, TqQ_js, planar_command, grid)")
        return None
    rep = rep.replace(" ", "")
    history = _positive(item.get("history", history), f"{where}: history", problems)
    size = None if item.get("size") is None else _positive(item["size"], f"{where}: size", problems)
    shape, axes = (), ()
    if rep == "grid":
        shape = item.get("shape")
        if not (isinstance(shape, list) and len(shape) == 2
                and all(isinstance(s, int) and not isinstance(s, bool) and s > 0 for s in shape)):
            problems.append(f"{where}: a grid needs shape: [ROWS, COLUMNS] (e.g. [11, 17])")
            shape = ()
        elif shape[0] * shape[1] > MAX_DIM:
            problems.append(f"{where}: a {shape[0]}x{shape[1]} grid has {shape[0] * shape[1]} cells, over "
                            f"the limit of {MAX_DIM} values")
            shape = ()
        axes = item.get("axes")
        if not (isinstance(axes, list) and sorted(str(a) for a in axes) == list(GRID_AXES)):
            problems.append(f"{where}: a grid needs axes: [y, x] or [x, y] (the horizontal axis of "
                            "each array axis; Isaac Lab's GridPattern ordering 'xy' is [y, x])")
            axes = ()
        shape, axes = tuple(shape), tuple(str(a) for a in axes)
    elif "shape" in item or "axes" in item:
        problems.append(f"{where}: shape and axes are for rep: grid")
    if rep == "invariant" and size is None:
        problems.append(f"{where}: an invariant term needs size: N (its number of values)")
    joints = None
    if item.get("joints") is not None:
        joints = _names(item["joints"], f"{where}: joints", problems, required=True)
        unknown = [j for j in joints if j not in joint_order]
        if unknown:
            problems.append(f"{where}: joints {', '.join(unknown)} are not in joint_order")
    relative = item.get("relative", True)
    if not isinstance(relative, bool):
        problems.append(f"{where}: relative must be true or false")
        relative = True
    phases, encoding = _clock(item, rep, where, joint_order, problems)
    return LayoutTerm(name, rep, where, history, shape, axes, size, joints, relative, phases, encoding)


def _clock(item: dict, rep: str, where: str, joint_order, problems: list[str]):
    """A clock term's ``phases`` (joint name, offset in periods) and ``encoding``."""
    if rep != "clock":
        if "phases" in item or "encoding" in item:
            problems.append(f"{where}: phases and encoding are for rep: clock")
        return (), "sin_cos"
    raw, encoding = item.get("phases"), item.get("encoding", "sin_cos")
    if encoding not in CLOCK_ENCODINGS:
        problems.append(f"{where}: encoding must be {' or '.join(CLOCK_ENCODINGS)}")
        encoding = "sin_cos"
    if not isinstance(raw, dict) or not raw or len(raw) > MAX_JOINTS:
        problems.append(f"{where}: a clock needs phases: {{JOINT: PHASE, ...}}, one joint of each leg "
                        "with the leg's phase offset in the gait, in periods (a trot: 0 and 0.5)")
        return (), encoding
    phases = []
    for joint, value in raw.items():
        if not isinstance(joint, str) or joint not in joint_order:
            problems.append(f"{where}: phases names {str(joint)[:60]!r}, which is not in joint_order")
        elif not _is_number(value) or not (isinstance(value, int) or math.isfinite(value)):
            problems.append(f"{where}: the phase of {joint} must be a finite number of periods")
        else:  # a phase is defined modulo one period; reduced exactly (an int of any size too)
            phases.append((joint, float(value % 1) if isinstance(value, int) else math.fmod(value, 1.0) % 1.0))
    return tuple(phases), encoding


def _positive(value, where: str, problems: list[str]) -> int:
    """A positive integer up to MAX_DIM (history and size count values of one group)."""
    if isinstance(value, bool) or not isinstance(value, int) or value < 1:
        shown = "a negative number" if isinstance(value, int) and value < -10**12 else repr(value)[:40]
        problems.append(f"{where}: expected a positive integer, got {shown}")
        return 1
    if value > MAX_DIM:
        problems.append(f"{where}: {value if value < 10**12 else 'a number this large'} is over the limit "
                        f"of {MAX_DIM} values")
        return 1
    return value


def _is_number(value) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)
