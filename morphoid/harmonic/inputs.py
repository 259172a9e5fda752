"""What a decomposition runs on: the group, the robot and the spec's saved basis, from a spec or a robot.

``decompose`` and a Python caller build the same inputs with :func:`decomposition_inputs`, then
:func:`~morphoid.harmonic.decompose.harmonic_analysis`. Kinetic energy is ``1/2 v^T M(q) v``:
it sees neither joint limits nor gravity, so the elements a spec left out for them are put back
(identifying again with ``ignore_limits=True``), and a description whose inertias make ``M(q)``
meaningless is refused naming the links to correct.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from morphoid.algebra.isotypic import IsotypicBasis
from morphoid.errors import DescriptionError, UsageError
from morphoid.robot.model import Robot


@dataclass(frozen=True, eq=False)
class DecompositionInputs:
    """The group to decompose under, its robot, the saved ``TqQ_js`` basis (or None) and what was assumed.

    ``basis`` and ``descriptions`` are the spec's NPZ ones when the group is the spec's own; None
    when the group was identified or restricted here (computed afresh by ``harmonic_analysis``).
    """

    group: object
    robot: Robot
    basis: IsotypicBasis | None
    descriptions: tuple[str, ...] | None
    notes: tuple[str, ...]


def decomposition_inputs(spec: str | Path | None = None, robot: str | Path | None = None, *,
                         elements: list[str] | str | None = None, xacro_args: dict | None = None,
                         package_dirs: list | tuple = (), fixed_base: bool | None = None) -> DecompositionInputs:
    """The inputs of a decomposition from a spec (and its NPZ), or from ``robot`` identified first.

    ``robot`` beside a spec must match it (:func:`~morphoid.io.spec.matching_robot`; default: the
    spec's source); ``elements`` (names, ``all`` or ``gravity``) choose a subgroup instead of the
    whole group; ``xacro_args``, ``package_dirs`` and ``fixed_base`` are
    :func:`~morphoid.robot.load.load_robot`'s. Raises UsageError without a spec or a robot,
    DescriptionError for impossible inertias (naming the links), RobotMismatch.
    """
    from morphoid.harmonic.decompose import saved_basis
    from morphoid.io.artifacts import ARTIFACT_KEY, load_artifacts
    from morphoid.io.spec import matching_robot
    from morphoid.robot.load import load_robot
    from morphoid.symmetry.group import SymmetryGroup
    from morphoid.symmetry.identify import find_symmetries

    if spec is None and robot is None:
        raise UsageError("a decomposition needs the symmetry spec or the robot (to identify its symmetries first)")
    basis, descriptions, note = None, None, None
    if spec is None:
        assert robot is not None  # refused above
        loaded = energy_robot(lambda: load_robot(robot, xacro_args=xacro_args, package_dirs=list(package_dirs),
                                                 fixed_base=fixed_base))
        group, _ = find_symmetries(loaded, ignore_limits=True)
        limited = [e.name for e in group.elements if e.verification is not None and e.verification.limit_violations]
        note = _limits_note(limited)
    else:
        spec = Path(spec)
        group = SymmetryGroup.load(spec)
        if fixed_base is True and group.robot.base != "fixed":
            raise UsageError(f"the spec of {group.robot.name} records a floating base; drop fixed_base=True, or "
                             "identify it with fixed_base=True")
        loaded = energy_robot(lambda: matching_robot(group, robot, xacro_args=xacro_args,
                                                     package_dirs=list(package_dirs)))
        left_out = [r.name for r in group.rejected if r.stage in ("limits", "gravity")]
        wider = None
        if left_out and not group.kinematic_only:
            wider, _ = find_symmetries(loaded, tol=group.tol, samples=group.samples, ignore_limits=True)
            back = [e.name for e in wider.elements if e.name in left_out]
            note = _limits_note(back, spec) if back else None
            wider = wider if back else None
        if wider is not None:
            group = wider
        elif ARTIFACT_KEY in group.artifacts:
            basis, descriptions = saved_basis(load_artifacts(spec))
    if elements:  # a subgroup's isotypic basis is not the saved one: computed afresh
        from morphoid.reps.representations import restrict

        group, basis, descriptions = restrict(group, elements), None, None
    return DecompositionInputs(group, loaded, basis, descriptions, (note,) if note else ())


def energy_robot(load):
    """``load()``, refusing physically impossible inertias with the advice that fits a decomposition.

    Kinetic energy is computed from M(q), which such inertias make meaningless, so the
    kinematic-only way past them (identify's) does not apply: the links are named and their
    inertias are what to correct.
    """
    from morphoid.robot.validation import IMPOSSIBLE_INERTIA, KINEMATIC_ONLY_HINT

    try:
        return load()
    except DescriptionError as e:
        bad = [(element, message) for element, message in e.problems if any(t in message for t in IMPOSSIBLE_INERTIA)]
        if not bad or len(bad) != len(e.problems):
            raise
        first = bad[0][1].removesuffix(KINEMATIC_ONLY_HINT)
        raise DescriptionError(e.path, [(", ".join(element for element, _ in bad), (
            f"{first}{' (and the others likewise)' if len(bad) > 1 else ''}; decompose computes the kinetic energy "
            "from the mass matrix these inertias make meaningless: correct each named link's <inertia> in the "
            "description (principal moments with I1 + I2 >= I3, positive semi-definite); a kinematic-only "
            "analysis cannot decompose"))]) from e


def _limits_note(names: list[str], spec: Path | None = None) -> str | None:
    if not names:
        return None
    where = f"left out of {spec.name} for joint limits or gravity" if spec is not None else \
        "which map the joint limits outside their ranges"
    return (f"the decomposition uses {', '.join(names)}, {where}: kinetic energy sees neither; "
            "choose others with elements=...")
