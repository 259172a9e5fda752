"""Exceptions raised by morphoid.

Every error a user can cause derives from :class:`MorphoidError`; the CLI turns each into one line
on stderr and exit code 2. Messages name the file, the element and the fix.
"""

from __future__ import annotations


class MorphoidError(Exception):
    """Base class of every error morphoid raises on bad input."""

    exit_code = 2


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


class UsageError(MorphoidError):
    """Command-line options that contradict each other or name unknown things."""
