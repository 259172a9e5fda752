"""morphoid: find, verify and use the morphological symmetries of a robot from its URDF.

>>> import morphoid
>>> group = morphoid.identify("solo12")
>>> group.label, group.order
('C2xC2xC2', 8)
>>> basis = morphoid.isotypic_decomposition(group.rep("TqQ_js"))
>>> [s.dim for s in basis.subspaces]
[3, 3, 3, 3]
"""

from morphoid._version import VERSION
from morphoid.errors import (
    DescriptionError,
    MorphoidError,
    RobotNotFound,
    SpecError,
    UnsupportedDescription,
    UsageError,
)
from morphoid.robot.load import load_robot
from morphoid.symmetry.group import SymmetryGroup, provide
from morphoid.symmetry.identify import DEFAULT_TOL, find_symmetries, identify


def _save(group: SymmetryGroup, path):
    from morphoid.io.spec import save_spec

    return save_spec(group, path)


def _load(path) -> SymmetryGroup:
    from morphoid.io.spec import load_spec

    return load_spec(path)


def _rep(group: SymmetryGroup, name: str):
    from morphoid.reps.representations import representation

    return representation(group, name)


# SymmetryGroup.save/load/rep: the value types sit below io and reps, so the facade wires them
# (lazily: identification needs neither).
provide(save=_save, load=_load, rep=_rep)

# Loaded on first use (PEP 562): the library's identification needs none of them.
_LAZY = {
    "Representation": "reps.representations",
    "representation": "reps.representations",
    "IsotypicBasis": "algebra.isotypic",
    "augment": "augmentation",
    "orbit": "augmentation",
    "check_robot": "check.gate",
    "decompose_trajectory": "harmonic.decompose",
    "describe_modes": "reps.modes",
}

__all__ = [
    "DEFAULT_TOL",
    "DescriptionError",
    "IsotypicBasis",
    "MorphoidError",
    "Representation",
    "RobotNotFound",
    "SpecError",
    "SymmetryGroup",
    "UnsupportedDescription",
    "augment",
    "check_robot",
    "decompose_trajectory",
    "describe_modes",
    "find_symmetries",
    "identify",
    "isotypic_decomposition",
    "load_robot",
    "orbit",
    "representation",
]

__version__ = VERSION


def isotypic_decomposition(rep, group=None):
    """Isotypic basis of a representation.

    ``rep`` is a :class:`~morphoid.reps.representations.Representation` (``group`` may be omitted),
    a representation's name with its SymmetryGroup (``"TqQ_js"``), or plain matrices (|G|, d, d)
    of ``group``, a SymmetryGroup or a FiniteGroup.
    """
    from morphoid.algebra.isotypic import isotypic_decomposition as decompose

    if hasattr(rep, "isotypic_decomposition"):  # a Representation: it knows its group
        return rep.isotypic_decomposition()
    if group is None:
        raise UsageError("isotypic_decomposition: pass a Representation, or a name or matrices with their group")
    if isinstance(rep, str):
        if not hasattr(group, "rep"):
            raise UsageError(f"isotypic_decomposition: a name ({rep!r}) needs a SymmetryGroup, "
                             f"not a {type(group).__name__}")
        return group.rep(rep).isotypic_decomposition()
    finite = getattr(group, "finite_group", group)
    return decompose(finite, rep)


def __getattr__(name: str):
    if name in _LAZY:
        import importlib

        value = getattr(importlib.import_module(f".{_LAZY[name]}", __name__), name)
        globals()[name] = value  # looked up once
        return value
    raise AttributeError(f"module 'morphoid' has no attribute {name!r}")
