"""Choosing elements of a symmetry group by name: the one reader of a user's element selection.

Every command that works on part of a group (``basis``, ``show``, ``augment``, ``export``) reads
the same selection: ``all``, ``gravity`` (the elements that map gravity onto itself, R g = g), or
element names, comma-separated in one string and/or as several strings (a repeated option). The
identity is always chosen, first; names the group does not have raise
:class:`~morphoid.errors.UnknownElement`, which lists the valid ones.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import TYPE_CHECKING

from morphoid.errors import UnknownElement, UsageError

if TYPE_CHECKING:
    from morphoid.symmetry.group import SymmetryGroup

ALL = "all"
GRAVITY_KEEPING = "gravity"  # the keyword for the elements with R g = g (the vector is group.GRAVITY)
KEYWORDS = (ALL, GRAVITY_KEEPING)


def element_names(selection: str | Iterable[str] | None, known: Iterable[str] = ()) -> list[str]:
    """The names of a selection, in order, without repeats: ``"e,s_xz"`` and ``["e", "s_xz"]`` alike.

    Each string may hold several comma-separated names (``--elements a,b --elements c``); a string
    that is one of the ``known`` names is kept whole, as some names hold commas (``s_n[0.7, 0.7, 0]``).
    No selection (``None``, ``[]``) gives ``[]``; strings that name nothing (``""``, ``","``) raise
    :class:`~morphoid.errors.UsageError`, so a mistyped ``--elements ''`` never means a default.
    """
    if selection is None:
        return []
    known = set(known)
    items = [selection] if isinstance(selection, str) else [str(item) for item in selection]
    names = []
    for item in items:
        item = item.strip()
        names += [item] if item in known else [name.strip() for name in item.split(",")]
    names = list(dict.fromkeys(name for name in names if name))
    if items and not names:
        raise UsageError(f"the element selection {', '.join(map(repr, items))} names no element; give "
                         "element names (e.g. e,s_xz), all or gravity")
    return names


def select_elements(group: SymmetryGroup, selection: str | Iterable[str] | None,
                    default: str = ALL) -> list[int]:
    """Indices into ``group.elements`` of the selection, the identity first, then in the order given.

    ``selection`` is ``all``, ``gravity`` or element names (see :func:`element_names`); ``None`` or
    an empty selection means ``default`` (``all`` or ``gravity``). The indices need not form a
    subgroup: :func:`morphoid.reps.representations.restrict` checks closure where one is needed.
    """
    names = element_names(selection, group.names) or [default]
    if names == [ALL]:
        return list(range(group.order))
    if names == [GRAVITY_KEEPING]:
        keep = set(group.gravity_keeping)  # the identity keeps gravity
        return [k for k, name in enumerate(group.names) if name in keep]
    unknown = [n for n in names if n not in group.names]
    if unknown:
        raise UnknownElement(group.robot.name, unknown, group.names)
    return list(dict.fromkeys([0, *(group.names.index(n) for n in names)]))


def selected_names(group: SymmetryGroup, selection: str | Iterable[str] | None, default: str = ALL) -> list[str]:
    """:func:`select_elements` as element names."""
    return [group.names[k] for k in select_elements(group, selection, default)]


def gravity_turning(group: SymmetryGroup, names: Iterable[str] | None = None) -> list[str]:
    """Those of ``names`` (default: every element) whose R maps gravity elsewhere, R g != g."""
    keep = set(group.gravity_keeping)
    chosen = set(group.names if names is None else names)
    return [n for n in group.names if n in chosen and n not in keep]


def gravity_warning(turning: Iterable[str]) -> str:
    """The one warning for a selection that includes elements turning gravity (augment, every export)."""
    turning = list(turning)
    verb = "turns" if len(turning) == 1 else "turn"
    return (f"{', '.join(turning)} {verb} gravity (R g != g): the image of a sample recorded or simulated "
            "under gravity is a sample under turned gravity, which the robot never meets; "
            "elements='gravity', the default, leaves them out")


GEOMETRIC_STATUS = "geometric"  # morphoid.geometry.GEOMETRIC: verified by the shapes, not by the dynamics


def geometric_elements(group, names: Iterable[str] | None = None) -> list[str]:
    """The elements (of ``names``, default all) that the geometry verified instead of the dynamics."""
    chosen = set(group.names if names is None else names)
    return [e.name for e in group.elements[1:] if e.name in chosen and e.status == GEOMETRIC_STATUS]  # not e


def geometric_warning(geometric: Iterable[str], use: str) -> str:
    """The one warning for using elements the dynamics never verified (augment, decompose): ``use`` says how."""
    geometric = list(geometric)
    verb = "was" if len(geometric) == 1 else "were"
    return (f"{', '.join(geometric)} {verb} verified by the robot's shapes, not by its dynamics (its inertias "
            f"were unusable or not used): {use} assumes the dynamics share the symmetry, which nothing checked; "
            "identify the robot again with usable inertias to verify it")


def gravity_left_out(turning: Iterable[str]) -> str:
    """The one note for the default selection, naming the elements it leaves out and why."""
    turning = list(turning)
    verb = "turns" if len(turning) == 1 else "turn"
    return (f"left out {', '.join(turning)}: {'it' if len(turning) == 1 else 'they'} {verb} gravity "
            "(R g != g), so the image of a sample recorded or simulated under gravity would be a sample "
            "under turned gravity; elements='all' includes them")
