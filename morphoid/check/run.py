"""Checking many descriptions at once: each paired with its spec, the gate run on each, errors collected.

``morphoid check`` and a Python caller do the same two steps: :func:`plan_checks` reads what every
description is checked against (one spec, a folder of specs paired by name, a MorphoSymm config, a
group label or a minimum order) and expands globs, refusing contradictory options before any
work; :func:`run_checks` runs :func:`~morphoid.check.gate.check_robot` (or
:func:`~morphoid.check.gate.check_morphosymm`) on each description. A description that cannot be
read or has no spec is an error of the run, beside the others' results, not the end of it.
"""

from __future__ import annotations

import dataclasses
import glob
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

from morphoid.check.gate import CheckResult, check_morphosymm, check_robot, expected_structure
from morphoid.errors import MissingSpec, MorphoidError, UsageError
from morphoid.symmetry.group import SymmetryGroup

SPEC_SUFFIX = ".symmetry.yaml"
_GLOB_CHARS = set("*?[")


@dataclass(frozen=True)
class CheckPlan:
    """What each description is checked against, read and validated (:func:`plan_checks`).

    ``pairs`` holds each description and the spec it is checked against (None: a label or order
    only); ``by_name`` says the specs were paired from a folder (each loaded when its description is
    checked); ``expected`` is the one spec's group, ``morphosymm`` the one spec's document when it is
    a MorphoSymm robot config. The rest are :func:`~morphoid.check.gate.check_robot`'s options.
    """

    pairs: tuple[tuple[str, Path | None], ...]
    by_name: bool
    expected: SymmetryGroup | None
    morphosymm: dict | None
    expect_group: str | None
    min_order: int | None
    tol: float | None
    fixed_base: bool | None
    xacro_args: dict[str, str]
    package_dirs: tuple[Path, ...]
    geometry: bool
    recheck: bool


@dataclass(frozen=True)
class CheckRun:
    """The results of the descriptions checked, and ``(description, error)`` for each that could not be."""

    results: tuple[CheckResult, ...]
    errors: tuple[tuple[str, MorphoidError], ...]


def expand_robots(arguments: Sequence[str]) -> list[str]:
    """Files, bundled names and globs (``**`` recursive, expanded here, sorted) in order, each once."""
    out: list[str] = []
    for arg in arguments:
        if _GLOB_CHARS & set(arg) and not Path(arg).exists():
            matches = sorted(p for p in glob.glob(arg, recursive=True) if Path(p).is_file())
            if not matches:
                raise UsageError(f"{arg}: no file matches this pattern")
            out += matches
        else:
            out.append(arg)
    return list(dict.fromkeys(out))


def spec_name(robot: str) -> str:
    """The name a description pairs by in a folder of specs: ``urdf/solo12.urdf.xacro`` -> ``solo12``."""
    from morphoid.robot.load import description_stem

    return description_stem(Path(robot.split(":", 1)[1] if robot.startswith("example-robot-data:") else robot).name)


def morphosymm_document(spec: str | Path | None) -> dict | None:
    """The YAML of ``spec`` when it is a MorphoSymm robot config (its keys), its defaults merged.

    Once the file is a config, a problem in it or its defaults is reported as the config's.
    """
    from morphoid.io.morphosymm import is_morphosymm_config, is_morphosymm_file, read_config_document

    if spec is None or not Path(spec).is_file() or not is_morphosymm_file(spec):
        return None
    document = read_config_document(spec)
    return document if is_morphosymm_config(document) else None


def plan_checks(robots: Sequence[str], spec: str | Path | None = None, specs: str | Path | None = None, *,
                expect_group: str | None = None, min_order: int | None = None, tol: float | None = None,
                fixed_base: bool | None = None, xacro_args: dict[str, str] | None = None,
                package_dirs: Sequence[str | Path] = (), geometry: bool = False,
                recheck: bool = False) -> CheckPlan:
    """Pair each of ``robots`` (files, bundled names, globs) with what it is checked against.

    ``spec`` is one spec (or MorphoSymm robot config) for every robot; ``specs`` a folder in which
    ``urdf/solo12.urdf`` pairs with ``solo12.symmetry.yaml`` (:func:`spec_name`); ``expect_group``
    and ``min_order`` are :func:`~morphoid.check.gate.check_robot`'s, as are the other options.
    Raises UsageError for contradictory options or a glob that matches nothing, and what loading
    the one spec raises.
    """
    _refuse_contradictions(spec, specs, expect_group, min_order)
    spec = Path(spec) if spec is not None else None
    morphosymm, expected = _one_spec(spec, expect_group, min_order, fixed_base)
    described = expand_robots(robots)
    pairs = tuple((d, Path(specs) / f"{spec_name(d)}{SPEC_SUFFIX}" if specs is not None else spec)
                  for d in described)
    return CheckPlan(pairs, specs is not None, expected, morphosymm, expect_group, min_order, tol,
                     True if fixed_base else None, dict(xacro_args or {}), tuple(Path(d) for d in package_dirs),
                     geometry, recheck)


def _refuse_contradictions(spec, specs, expect_group: str | None, min_order: int | None) -> None:
    """One spec or a folder of them, and something to check against, before any work."""
    if spec is not None and specs is not None:
        raise UsageError("spec and specs are alternatives: give one spec for every robot, "
                         "or a folder to pair them by name")
    if spec is None and specs is None and expect_group is None and min_order is None:
        raise UsageError("nothing to check against: pass expected=SPEC, expect_group=LABEL or min_order=N")
    if specs is not None and not Path(specs).is_dir():
        raise UsageError(f"specs={str(specs)!r}: not a folder")
    expected_structure(expect_group)  # a name that names no group: refused before any work


def _one_spec(spec: Path | None, expect_group: str | None, min_order: int | None,
              fixed_base: bool | None) -> tuple[dict | None, SymmetryGroup | None]:
    """The one spec's MorphoSymm document, or its group (each None when it is not that, or absent)."""
    morphosymm = morphosymm_document(spec)
    if morphosymm is not None and (expect_group is not None or min_order is not None):
        raise UsageError("a MorphoSymm config as the spec checks its own group_label; "
                         "drop expect_group and min_order")
    if morphosymm is not None and fixed_base:
        raise UsageError("fixed_base=True: a MorphoSymm config says its base itself (fix_base); drop fixed_base=True")
    expected = SymmetryGroup.load(spec) if spec is not None and morphosymm is None else None
    if expected is not None:
        _refuse_floating(expected, fixed_base)
    return morphosymm, expected


def run_checks(plan: CheckPlan, progress: Callable[[int, int], None] | None = None,
               on_error: Callable[[str, MorphoidError], None] | None = None) -> CheckRun:
    """Check every description of ``plan``; the errors of those that cannot be are collected, not raised.

    ``progress(done, total)`` is called before the first and after each description,
    ``on_error(description, error)`` as each error is met.
    """
    results, errors = [], []
    if progress is not None:
        progress(0, len(plan.pairs))
    for done, (robot, spec) in enumerate(plan.pairs, 1):
        try:
            results.append(_check_one(plan, robot, spec))
        except MorphoidError as e:
            errors.append((robot, e))
            if on_error is not None:
                on_error(robot, e)
        if progress is not None:
            progress(done, len(plan.pairs))
    return CheckRun(tuple(results), tuple(errors))


def _check_one(plan: CheckPlan, robot: str, spec: Path | None) -> CheckResult:
    """The gate on one description, its result naming the spec it was checked against."""
    package_dirs = list(plan.package_dirs)
    if plan.morphosymm is not None:
        assert spec is not None  # a MorphoSymm config is the one spec
        result = check_morphosymm(robot, spec, document=plan.morphosymm, tol=plan.tol,
                                  xacro_args=plan.xacro_args, package_dirs=package_dirs)
    else:
        expected = plan.expected
        if plan.by_name:
            assert spec is not None  # paired by name
            if not spec.is_file():
                raise _missing_spec(robot, spec, plan.xacro_args, package_dirs)
            expected = SymmetryGroup.load(spec)
            _refuse_floating(expected, plan.fixed_base)
        result = check_robot(robot, expected, expect_group=plan.expect_group, min_order=plan.min_order,
                             tol=plan.tol, geometry=plan.geometry, recheck=plan.recheck,
                             xacro_args=plan.xacro_args, package_dirs=package_dirs, fixed_base=plan.fixed_base)
    return dataclasses.replace(result, spec=str(spec)) if spec is not None else result


def _missing_spec(robot: str, spec: Path, xacro_args: dict[str, str], package_dirs: list[Path]) -> MissingSpec:
    """Why ``robot`` cannot be checked, and the call that records its spec.

    The call (with the same robot options) is suggested only if the description loads: one that
    identify refuses (an impossible inertia, an unsupported joint) gets that refusal instead.
    """
    from morphoid.robot.load import load_robot

    try:
        load_robot(robot, xacro_args=xacro_args, package_dirs=package_dirs)
    except MorphoidError as e:
        return MissingSpec(f"no spec {spec} for {robot}, and identify cannot record one: {e}", robot, spec, e)
    options = [repr(robot)]
    options += [f"xacro_args={xacro_args!r}"] if xacro_args else []
    options += [f"package_dirs={[str(d) for d in package_dirs]!r}"] if package_dirs else []
    return MissingSpec(f"no spec {spec} for {robot}; record one with: identify({', '.join(options)})"
                       f".save({str(spec)!r})", robot, spec)


def _refuse_floating(group: SymmetryGroup, fixed_base: bool | None) -> None:
    """``fixed_base=True`` beside a spec must agree with the base the spec records."""
    if fixed_base and group.robot.base != "fixed":
        raise UsageError(f"fixed_base=True: the spec of {group.robot.name} records a floating base; drop "
                         "fixed_base=True, or make a spec with identify(ROBOT, fixed_base=True)")
