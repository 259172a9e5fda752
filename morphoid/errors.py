"""Exceptions raised by morphoid.

Every error a user can cause derives from :class:`MorphoidError`; the CLI turns each into one line
on stderr and exit code 2. Messages name the file, the element and the fix.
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


class OutputError(MorphoidError):
    """An output path that morphoid refuses to write (a folder, a device, a FIFO, /proc, ...)."""


class LimitError(MorphoidError):
    """An input beyond a documented size or time limit (joints, xacro time and output, samples)."""
