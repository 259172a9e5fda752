"""The spec's value types: :class:`SymmetryGroup`, the object every other command consumes, and its parts.

Plain frozen dataclasses and no algorithm (like mink's ``Configuration`` or jaxlie's base
classes): identification (the rest of :mod:`morphoid.symmetry`) builds them, the spec file
(:mod:`morphoid.io.spec`) writes and reads them, and everything else imports them from here or
through the module that computes them (``JointAction`` is also importable from
``morphoid.symmetry.joint_action``, ``SymmetryElement`` from ``morphoid.symmetry.elements``, ...).

- :class:`JointAction`: an element's signed permutation with offsets on the joint space
- :class:`Discrepancy`, :class:`Verification`: the residuals of an element and what breaks it
- :class:`SymmetryElement`, :class:`Rejection`: an accepted element, a refused candidate
- :class:`BranchType`, :class:`BodyClass`, :class:`RobotInfo`: what the spec records of the robot
- :class:`Rung`: the subgroup reported over a range of tolerances (the ladder)
- :class:`ContinuousSymmetry`: SO(2) of a fixed base turning about its first joint
- :class:`SymmetryGroup`: all of the above, verified
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from morphoid.errors import UnknownElement
from morphoid.symmetry.limits import limit_status

if TYPE_CHECKING:
    from morphoid.algebra.finite_group import FiniteGroup, Irrep
    from morphoid.robot.model import JointInfo, Robot

__all__ = ["GRAVITY", "UNVERIFIED", "BodyClass", "BranchType", "ContinuousSymmetry", "Discrepancy", "JointAction",
           "Rejection", "RobotInfo", "Rung", "SymmetryElement", "SymmetryGroup", "Verification",
           "preserves_gravity", "provide"]

GRAVITY = np.array([0.0, 0.0, -9.81])  # [m/s^2] in the base frame: the vector, not the selection keyword
DIAGNOSIS_RESIDUAL = "parameters"  # the one residual key that is not an acceptance test


UNVERIFIED = "unverified"  # SymmetryGroup.written_by of a spec whose content its digest does not vouch for


def preserves_gravity(R: np.ndarray) -> bool:
    """R g = g: the element maps the robot under gravity to the robot under the same gravity."""
    return bool(np.allclose(R @ GRAVITY, GRAVITY, atol=1e-9))


# SymmetryGroup.save/load (the spec file, io) and .rep (the named representations, reps) are done by
# layers above these types. The package facade, morphoid/__init__.py, which Python runs before any
# morphoid module, installs them here; so this module imports nothing above it, and the methods
# work wherever a group comes from.
_PROVIDED: dict[str, Callable[..., Any]] = {}


def provide(*, save: Callable[[SymmetryGroup, Path], object], load: Callable[[Path], SymmetryGroup],
            rep: Callable[[SymmetryGroup, str], Any]) -> None:
    """Install what :meth:`SymmetryGroup.save`, :meth:`~SymmetryGroup.load` and :meth:`~SymmetryGroup.rep` call."""
    _PROVIDED.update(save=save, load=load, rep=rep)


@dataclass(frozen=True)
class JointAction:
    """Signed permutation with offsets on the joint space (velocity coordinates, nv_js)."""

    perm: np.ndarray  # (n,) int: image joint i takes source joint perm[i]
    sign: np.ndarray  # (n,) +-1
    offset: np.ndarray  # (n,) [rad] or [m]
    # (n,) bool or None: offsets the kinematics leaves free (set by derive_joint_action), which
    # the group may change to make elements compose (``group.consistent_offsets``).
    free: np.ndarray | None = field(default=None, compare=False, repr=False)
    # Ball joints: image joint i -> the (3, 3) proper rotation B_i acting on its rotation and its
    # angular velocity (module docstring); empty when the robot has no ball joint.
    balls: dict[int, np.ndarray] = field(default_factory=dict, compare=False, repr=False)

    @property
    def joint_map(self) -> np.ndarray:
        """phi: source joint j goes to image joint joint_map[j]."""
        return np.argsort(self.perm)


@dataclass(frozen=True)
class Discrepancy:
    """One quantity of a pair of links that differs under an element."""

    source_link: str
    image_link: str
    quantity: str  # mass | CoM | rotational inertia | joint origin | joint axis
    source_value: str
    image_value: str
    relative: float  # against the pair's own scale (see compare_pairs): the fingerprint's measure
    scaled: float | None = None  # the difference against the scale that matters (``scale``)
    scale: str = ""  # "L", "its mass", "its largest entry"
    test: str = ""  # the acceptance test this parameter was measured against (diagnosis)
    contribution: float | None = None  # how much of that test's residual mirroring it removes

    def __str__(self) -> str:
        shown = self.relative if self.scaled is None else self.scaled
        amount = f"{100 * shown:.3g}%" + (f" of {self.scale}" if self.scale else "")
        if self.contribution is not None:
            amount += f"; {self.contribution:.2g} of the {self.test} residual"
        if self.source_link == self.image_link:
            return (f"{self.source_link} {self.quantity} is not invariant: {self.image_value}, "
                    f"mapped {self.source_value} ({amount})")
        return (f"{self.image_link} {self.quantity} {self.image_value} vs {self.source_link} "
                f"{self.source_value} mapped ({amount})")


@dataclass(frozen=True)
class Verification:
    """Worst relative residual of each test, and what breaks the element."""

    residuals: dict[str, float]
    preserves_gravity: bool
    feasible_limits: bool  # the limit residual is within LIMIT_TOL (``limits``)
    limit_mismatch: float  # the limit residual: the largest fraction of a range the image box leaves
    discrepancies: tuple[Discrepancy, ...]  # pairs over tolerance, worst first
    # The fingerprint of every body pair (``PairComparison.fingerprint``, FINGERPRINT_COMPONENTS),
    # keyed by the source body's first link: what `morphoid check` compares component by
    # component, so a 0.1% edit of any link shows even under a larger recorded difference.
    link_residuals: dict[str, tuple[float, ...]] = field(default_factory=dict)
    # (joint, how far [rad | m] the image of the limit box leaves it), beyond LIMIT_EXACT of its range
    limit_violations: tuple[tuple[str, float], ...] = ()

    @property
    def worst(self) -> float:
        """The largest acceptance residual: what --tol is compared with.

        Every residual is an acceptance test's but ``parameters``, the diagnosis' (the keys are
        ``morphoid.symmetry.acceptance.TESTS``).
        """
        return max(value for test, value in self.residuals.items() if test != DIAGNOSIS_RESIDUAL)

    @property
    def limits_status(self) -> str:
        """The grade of the limit residual, exact | approximate | broken (``limits.limit_status``)."""
        return limit_status(self.limit_mismatch)


@dataclass(frozen=True)
class SymmetryElement:
    """One morphological symmetry g: its isometry, joint-space action and verification."""

    name: str
    words: str
    R: np.ndarray
    action: JointAction
    status: str  # exact | approximate | broken
    verification: Verification | None = None

    @property
    def as_pair(self) -> tuple[np.ndarray, JointAction]:
        """(R, action), the form ``compose`` takes."""
        return self.R, self.action

    @property
    def keeps_gravity(self) -> bool:
        """R g = g: the verification's flag, or from R for an element that was not verified."""
        if self.verification is not None:
            return bool(self.verification.preserves_gravity)
        return preserves_gravity(np.asarray(self.R, dtype=float))


@dataclass(frozen=True)
class Rejection:
    """A candidate isometry that is not a symmetry, with why."""

    name: str
    words: str
    R: np.ndarray
    stage: str  # "kinematics" | "limits" | "gravity" | "dynamics" | "closure" | "loops"
    reason: str
    residuals: dict[str, float] = field(default_factory=dict)
    discrepancies: tuple[Discrepancy, ...] = ()


@dataclass(frozen=True)
class BranchType:
    """A unique kinematic branch s_i with its instances s_i,1..s_i,n (roots, in pinocchio order)."""

    label: str
    dof: int
    instances: tuple[int, ...]  # joint index of each instance's root joint
    instance_names: tuple[str, ...]  # URDF name of each instance's root joint


@dataclass(frozen=True)
class Rung:
    """The subgroup reported for every --tol from ``tol`` up to the next rung's."""

    tol: float  # its threshold: the worst acceptance residual of its elements
    label: str
    order: int
    point_group: str
    elements: tuple[str, ...]
    keeps_gravity: bool  # every element maps gravity onto itself
    broken_by: str = ""  # what its threshold element's residual comes from (below tol it breaks)

    def short(self) -> str:
        """'2.9e-04 C2xC2 {e, s_xz, s_yz, r180_z}' (elements listed up to order 4)."""
        where = f"{self.tol:.2g}" if self.tol > 0 else "exact"
        members = f"{{{', '.join(self.elements)}}}" if self.order <= 4 else f"(order {self.order})"
        return f"{where} {self.label} {members}" + (f" broken by {self.broken_by}" if self.broken_by else "")

    def __str__(self) -> str:
        where = f"at --tol {self.tol:.2g}" if self.tol > 0 else "exact"
        text = f"{where}: {self.label} {{{', '.join(self.elements)}}}"
        return text + (f", broken by {self.broken_by}" if self.broken_by else "")


@dataclass(frozen=True)
class ContinuousSymmetry:
    """SO(2): rotations about ``axis`` through the base origin, acting as ``joint += theta``."""

    group: str  # "SO(2)"
    joint: str
    axis: tuple[float, float, float]  # unit, base frame
    keeps_gravity: bool  # axis parallel to gravity
    keeps_limits: bool  # a continuous joint (or a revolute range of a full turn)
    members: tuple[str, ...]  # elements of the discrete group that are rotations of this family

    def summary(self) -> str:
        """One line for the identify summary."""
        a = ", ".join(f"{x:.3g}" for x in self.axis)
        words = [f"continuous symmetry {self.group}: every rotation about [{a}] through the base origin "
                 f"({self.joint} turned by the same angle)",
                 "keeps gravity" if self.keeps_gravity else "turns gravity",
                 "within the joint limits" if self.keeps_limits else f"leaves {self.joint}'s range"]
        if self.members:
            words.append("members: " + ", ".join(self.members))
        return "; ".join(words)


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
    # the morphoid that wrote the spec this group was loaded from, when the spec's document_sha256
    # still matches its content (not edited since); "" for a fresh group; UNVERIFIED for a spec
    # without a matching digest (edited, or older): saving such a group writes no digest
    written_by: str = ""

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

    def rep(self, name: str) -> Any:
        """A named :class:`~morphoid.reps.representations.Representation`, e.g. ``"TqQ_js"``.

        Built by :func:`morphoid.reps.representations.representation`.
        """
        return _PROVIDED["rep"](self, name)

    @property
    def title(self) -> str:
        """"C2xC2 (order 4), point group C2v"."""
        return f"{self.label} (order {self.order}), point group {self.point_group}"

    def save(self, path: str | Path) -> Path:
        """Write ``SPEC.npz`` and the ``SPEC.yaml`` at ``path`` referencing it, as one transaction.

        The YAML is validated against the JSON Schema first; on any failure both old files stay
        (:func:`morphoid.io.spec.save_spec`). Returns ``path``.
        """
        _PROVIDED["save"](self, Path(path))
        return Path(path)

    @classmethod
    def load(cls, path: str | Path) -> SymmetryGroup:
        """Read and validate a spec YAML written by :meth:`save`, and check the NPZ it references.

        Read by :func:`morphoid.io.spec.load_spec`.
        """
        group: SymmetryGroup = _PROVIDED["load"](Path(path))
        return group
