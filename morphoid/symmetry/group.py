"""The result of identification: :class:`SymmetryGroup`, the object every other command consumes."""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from morphoid.errors import UnknownElement
from morphoid.symmetry.branches import BranchType
from morphoid.symmetry.elements import Rejection, SymmetryElement

if TYPE_CHECKING:
    from morphoid.algebra.finite_group import FiniteGroup, Irrep
    from morphoid.reps.representations import Representation
    from morphoid.robot.model import JointInfo, Robot
    from morphoid.symmetry.continuous import ContinuousSymmetry
    from morphoid.symmetry.selection import Rung


@dataclass(frozen=True)
class RobotInfo:
    """What the spec records about the robot."""

    name: str
    source: str
    sha256: str  # of the expanded URDF text
    base: str  # floating | fixed
    joints: tuple[JointInfo, ...]  # (name, type, nq, nv) in pinocchio order
    length_scale: float  # L [m]
    mass: float  # [kg]
    format: str = "urdf"  # of the description: urdf (also from xacro) | mjcf

    @property
    def joint_names(self) -> list[str]:
        """Joint names in the joint-space order."""
        return [j[0] for j in self.joints]

    @property
    def velocity_coordinates(self) -> list[str]:
        """One name per joint velocity: the joint's, or ``<joint>.wx|wy|wz`` for a ball joint."""
        return [f"{name}.{w}" if kind == "ball" else name for name, kind, _, _ in self.joints
                for w in (("wx", "wy", "wz") if kind == "ball" else ("",))]


@dataclass(frozen=True)
class BodyClass:
    """Bodies with equal mass and principal moments (a class of size one is a unique body)."""

    links: tuple[str, ...]
    mass: float
    principal_moments: tuple[float, float, float]


@dataclass(frozen=True, eq=False)
class SymmetryGroup:
    """A robot's morphological symmetry group G, with every element verified.

    ``elements[0]`` is the identity; ``cayley[a, b]`` is the index of g_a g_b.
    """

    robot: RobotInfo
    elements: tuple[SymmetryElement, ...]
    rejected: tuple[Rejection, ...]
    cayley: np.ndarray
    generators: tuple[str, ...]
    label: str  # abstract structure, e.g. C2xC2 (always shown with the order)
    point_group: str  # Schoenflies symbol of {R_g}
    tol: float
    kinematic_only: bool = False
    samples: int = 128
    branches: tuple[BranchType, ...] = ()
    branch_permutations: dict[str, dict[str, list[int]]] = field(default_factory=dict)
    body_classes: tuple[BodyClass, ...] = ()
    warnings: tuple[str, ...] = ()
    artifacts: dict[str, dict[str, str]] = field(default_factory=dict)  # name -> {file, sha256}
    pinocchio_robot: Robot | None = field(default=None, repr=False)
    ladder: tuple[Rung, ...] = ()  # the reported subgroup at every tolerance where it changes
    ignore_limits: bool = False
    keep_gravity: bool = False
    continuous: ContinuousSymmetry | None = None  # SO(2) of a fixed base turning about its first joint

    @property
    def order(self) -> int:
        """|G|."""
        return len(self.elements)

    @property
    def names(self) -> list[str]:
        """Element names in the spec's order."""
        return [e.name for e in self.elements]

    def element(self, name: str) -> SymmetryElement:
        """The element called ``name``."""
        for e in self.elements:
            if e.name == name:
                return e
        raise UnknownElement(self.robot.name, [name], self.names, selection=False)

    @property
    def gravity_keeping(self) -> list[str]:
        """Elements that map gravity onto itself (what augmenting data recorded under gravity may use)."""
        return [e.name for e in self.elements if e.keeps_gravity]

    @cached_property
    def finite_group(self) -> FiniteGroup:
        """The abstract group: the Cayley table with the element names."""
        from morphoid.algebra.finite_group import FiniteGroup

        return FiniteGroup(self.cayley, tuple(self.names))

    @property
    def irreps(self) -> tuple[Irrep, ...]:
        """The real irreps of the group, trivial first (cached by Cayley table)."""
        from morphoid.algebra.finite_group import real_irreps

        return real_irreps(self.finite_group)

    def rep(self, name: str) -> Representation:
        """A named representation, e.g. ``"TqQ_js"`` (see morphoid.reps.representations)."""
        from morphoid.reps.representations import representation

        return representation(self, name)

    @property
    def title(self) -> str:
        """"C2xC2 (order 4), point group C2v"."""
        return f"{self.label} (order {self.order}), point group {self.point_group}"

    def save(self, path: str | Path) -> Path:
        """Write the spec YAML (validated against the JSON Schema), atomically."""
        from morphoid.io.spec import save_spec

        return save_spec(self, Path(path))

    @classmethod
    def load(cls, path: str | Path) -> SymmetryGroup:
        """Read and validate a spec YAML written by :meth:`save`."""
        from morphoid.io.spec import load_spec

        return load_spec(Path(path))
