"""Exceptions raised by morphoid.

Every error a user can cause derives from :class:`MorphoidError`; the CLI turns each into one line
on stderr and exit code 2. Messages name the file, the element and the fix. Every exception class
of the package is defined here, grouped by the stage that raises it: input (robot, description,
arrays), algebra, symmetry spec and representations, applications, output.
"""

from __future__ import annotations

import re

MAX_MESSAGE = 1500  # characters of one error line; the middle of a longer message is cut
MAX_WORD = 160  # characters of one echoed name or value (a 5 MB link name is cut to this)

_LONG_WORD = re.compile(rf"\S{{{MAX_WORD + 1},}}")


def shorten(text: str, limit: int = MAX_MESSAGE) -> str:
    """``text`` on one line, long words and the middle of a long message cut with an ellipsis.

    Errors echo names and values from the user's files; a hostile file must not turn one error
    line into megabytes of stderr. The start (the file and element) and the end (the fix) stay.
    """
    text = " ".join(str(text).split())
    half = MAX_WORD // 2
    text = _LONG_WORD.sub(lambda m: f"{m[0][:half]}...({len(m[0])} chars)...{m[0][-half // 2:]}",
                          text)
    if len(text) > limit:
        keep = (limit - 30) // 2
        text = f"{text[:keep]} ...({len(text) - 2 * keep} chars cut)... {text[-keep:]}"
    return text


class MorphoidError(Exception):
    """Base class of every error morphoid raises on bad input; ``str()`` is one short line."""

    exit_code = 2

    def __str__(self) -> str:
        """The message on one line, echoed names cut to a sensible length (:func:`shorten`)."""
        return shorten(super().__str__())


class RobotNotFound(MorphoidError):
    """A robot argument is neither a readable file nor a bundled robot name."""


class DescriptionError(MorphoidError):
    """A URDF or xacro description is malformed or physically invalid.

    ``problems`` holds every problem found in one pass (validation collects them all before
    raising), as ``(element, message)`` pairs; ``str(error)`` is a one-line summary.
    """

    def __init__(self, path: str, problems: list[tuple[str, str]]):
        self.path = path
        self.problems = list(problems)
        first_element, first_message = self.problems[0]
        more = len(self.problems) - 1
        suffix = f" (and {more} more problem{'s' if more > 1 else ''})" if more else ""
        super().__init__(f"{path}: {first_element}: {first_message}{suffix}")


class UnsupportedDescription(DescriptionError):
    """The description uses a feature morphoid cannot handle (spherical, planar or mimic joints)."""


class SpecError(MorphoidError):
    """A symmetry spec file is missing, malformed or fails its JSON Schema."""


class ArtifactError(SpecError):
    """A spec's NPZ is missing, altered, or not the one its YAML references."""


class UsageError(MorphoidError):
    """Command-line options that contradict each other or name unknown things."""


class MissingSpec(UsageError):
    """A description with no spec where pairing by name puts it; ``refusal`` is why identify cannot record one.

    ``robot`` and ``spec`` are the description and the spec path it pairs with; ``refusal`` is the
    error loading the description raised (None: it loads, and the message says how to record its spec).
    """

    def __init__(self, message: str, robot: str, spec, refusal: MorphoidError | None = None):
        self.robot, self.spec, self.refusal = robot, spec, refusal
        super().__init__(message)


class OutputError(MorphoidError):
    """An output path that morphoid refuses to write (a folder, a device, a FIFO, /proc, ...)."""


class LimitError(MorphoidError):
    """An input beyond a documented size or time limit (joints, xacro time and output, samples)."""


class DataError(MorphoidError):
    """An array file that cannot be used as given."""


class GroupTableError(MorphoidError, ValueError):
    """A Cayley table, or a set of matrices, that is not a finite group.

    ``problems`` lists every violated axiom found in one pass; fix the table (or the matrices it
    was built from) so that products close, element 0 is the identity and inverses exist.
    """

    def __init__(self, problems: list[str]):
        self.problems = list(problems)
        super().__init__("not a group: " + _first_of(self.problems))


class RepresentationError(MorphoidError, ValueError):
    """Matrices that are not an orthogonal representation of the group (or of the irreps given).

    ``problems`` lists every failed check; build ``rep[i]`` as the matrix of element ``g_i`` in
    the group's Cayley-table order, with ``rep[cayley[i, j]] = rep[i] @ rep[j]``.
    """

    def __init__(self, problems: list[str]):
        self.problems = list(problems)
        super().__init__("not a representation: " + _first_of(self.problems))


class UnknownRepresentation(MorphoidError, ValueError):
    """A representation name that is not one of the group's named representations.

    The message lists the valid names; combine them with ``+`` (direct sum) or ``*`` (tensor).
    """


class SubgroupError(MorphoidError, ValueError):
    """Elements that do not form a subgroup (not closed under composition); the message says what to add."""


class RobotMismatch(MorphoidError):
    """The robot is not the one the symmetry spec was made from (joints or URDF hash differ)."""


class FieldError(MorphoidError, ValueError):
    """Dataset fields that cannot be augmented as given; ``problems`` lists every one."""

    def __init__(self, problems: list[str]):
        self.problems = list(problems)
        super().__init__("; ".join(self.problems))


class ConfigurationError(MorphoidError):
    """A robot configuration to draw that is not ``random``, ``neutral`` or a file with one."""


class MissingPlotDependency(MorphoidError):
    """matplotlib is not installed; the message says what needed it and gives the ``pip install`` line."""

    def __init__(self, drawing: str):
        super().__init__(f'{drawing} is drawn with matplotlib, which is not installed: '
                         'pip install "morphoid[plot]"')


class MissingDependency(MorphoidError):
    """An optional extra is not installed; the message names what needed it and the ``pip install`` line."""

    def __init__(self, what: str, extra: str, package: str):
        super().__init__(f'{what} needs {package}, which is not installed: pip install "morphoid[{extra}]"')


class LayoutError(MorphoidError, ValueError):
    """A layout file that cannot be used; ``problems`` lists every problem found."""

    def __init__(self, path: str, problems: list[str]):
        self.path = path
        self.problems = list(problems)
        super().__init__(f"{path}: " + "; ".join(self.problems))


class ExportError(MorphoidError):
    """A group that the target format cannot express (a MorphoSymm config, an RL layout's maps).

    The message says which element or joint and why.
    """


class ConfigError(MorphoidError):
    """A MorphoSymm config that cannot be read or paired with the robot (the message says why)."""


def _first_of(problems: list[str]) -> str:
    """The first problem, and how many more there are."""
    more = len(problems) - 1
    return problems[0] + (f" (and {more} more)" if more else "")


class UnknownElement(MorphoidError):
    """A selection names elements the group does not have; ``str()`` lists the valid names.

    ``unknown`` holds the names not found, ``valid`` the group's element names (the selection may
    also say ``all`` or ``gravity``, see :func:`morphoid.symmetry.element_selection.select_elements`).
    """

    def __init__(self, robot: str, unknown: list[str], valid: list[str], selection: bool = True):
        self.unknown, self.valid = list(unknown), list(valid)
        extra = " (or all, or gravity)" if selection else ""  # words of a selection, not of one name
        super().__init__(f"no element {', '.join(self.unknown)} in {robot}'s group; elements: "
                         f"{', '.join(self.valid)}{extra}")


class GeometricWarning(UserWarning):
    """Elements verified by the robot's shapes, not its dynamics, used where the dynamics matter.

    identify's geometry path marks them ``geometric`` (:func:`morphoid.geometry.geometric_group`);
    augment and decompose use them with this warning (the CLI prints it as ``warning: ...``),
    with the same text everywhere (:func:`morphoid.symmetry.element_selection.geometric_warning`).
    """


class GravityWarning(UserWarning):
    """A selection includes elements that turn gravity (R g != g): warned, not refused.

    ``augment`` and the exports default to the elements that keep gravity; a caller who asks for
    others gets this warning (the CLI prints it as ``warning: ...``), with the same text everywhere
    (:func:`morphoid.symmetry.element_selection.gravity_warning`).
    """
