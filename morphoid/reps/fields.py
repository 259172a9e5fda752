"""Representations of recorded data fields: the group's named ones plus the base orientation.

A field is a group representation (``Q_js``, ``R3``, ``legs*R3``, sums with ``+``; see
:mod:`morphoid.reps.representations`) or one of the orientation encodings in ORIENTATIONS, each
a sum of named representations (the reasoning is in :mod:`morphoid.augmentation`'s docstring):
``quat`` ``(x, y, z, w)`` is ``R3_pseudo+trivial``, ``quat_wxyz`` ``trivial+R3_pseudo`` and
``rotmat`` (row-major) ``R3*R3``. Augmentation and the RL export read fields through here.
Data recorded from MuJoCo writes its quaternions w first: :func:`morphoid.io.mujoco_state.mujoco_quaternions`.
"""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING

from morphoid.errors import UnknownRepresentation
from morphoid.reps.representations import Representation, valid_names

if TYPE_CHECKING:
    from morphoid.symmetry.group import SymmetryGroup

ORIENTATIONS = {"quat": "R3_pseudo+trivial", "quat_wxyz": "trivial+R3_pseudo", "rotmat": "R3*R3"}


def field_representation(group: SymmetryGroup, spec: str) -> Representation:
    """The representation a field spec names, e.g. ``R3+quat+Q_js``.

    A group representation, ``quat``, ``quat_wxyz``, ``rotmat`` or a direct sum of them
    (``R3+quat+Q_js`` is pinocchio's full floating-base configuration). Raises
    UnknownRepresentation listing the valid names.
    """
    terms = [t.strip() for t in str(spec).split("+")]
    expanded = []
    for term in terms:
        factors = [f.strip() for f in term.split("*")]
        if len(factors) > 1 and any(f in ORIENTATIONS for f in factors):
            raise UnknownRepresentation(
                f"representation {spec!r}: an orientation ({', '.join(ORIENTATIONS)}) cannot be in a "
                "product; give one field per orientation")
        expanded.append(ORIENTATIONS.get(term, term))
    try:
        rep = group.rep("+".join(expanded))
    except UnknownRepresentation as e:
        bad = next((f.strip() for t in terms for f in t.split("*") if _unknown(group, f.strip())), None)
        if bad is None:  # known names that do not combine (an affine Q_js in a product)
            raise UnknownRepresentation(f"representation {spec!r}: {e}") from e
        names = ", ".join([*valid_names(group), *ORIENTATIONS])
        raise UnknownRepresentation(
            f"unknown representation {bad!r}" + (f" in {spec!r}" if bad != spec else "")
            + f"; valid names: {names} (combine with + and *, e.g. R3+quat+Q_js, legs*R3)") from e
    coordinates = []
    for term in terms:
        if term in ORIENTATIONS:
            coordinates += _orientation_coordinates(term)
        else:
            coordinates += group.rep(term).coordinates
    return dataclasses.replace(rep, name="+".join(terms), coordinates=tuple(coordinates))


def _orientation_coordinates(term: str) -> list[str]:
    if term == "rotmat":
        return [f"R{i}{j}" for i in range(3) for j in range(3)]
    return ["qx", "qy", "qz", "qw"] if term == "quat" else ["qw", "qx", "qy", "qz"]


def _unknown(group: SymmetryGroup, name: str) -> bool:
    if not name:
        return True
    if name in ORIENTATIONS:
        return False
    try:
        group.rep(name)
    except UnknownRepresentation:
        return True
    return False
