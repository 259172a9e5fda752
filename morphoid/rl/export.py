"""Observation and action maps of an RL environment under the robot's symmetries.

For each element g and each observation group (a layout, :mod:`morphoid.rl.layout`), the map
``(g.x)_i = sign_i x[index_i] + offset_i`` (plus a dense block ``x[src] @ M^T`` wherever rho(g)
is not a signed permutation, e.g. a 120 degree rotation), built term by term from the spec:

- ``Q_js``, ``TqQ_js``: the joint action ``(g.q)_i = s_i q[p_i] + o_i`` in the simulator's joint
  order, matched by joint name (one angle per joint, continuous joints included). A ``Q_js`` term
  relative to a default pose, ``x = q - q0``, maps by ``x -> A x + (A q0 + b - q0)``; that offset
  must vanish (modulo 2 pi for angles), since actions relative to the same pose
  (Isaac Lab's ``use_default_offset``) map linearly: a pose that is not symmetric is refused,
  naming the joints.
- ``planar_command`` ``(vx, vy, wz)``: ``(vx, vy)`` turns with the horizontal block of R_g and
  ``wz`` is a pseudo-vector component, ``det(R_g) R_zz``; R_g must keep the vertical axis.
- ``grid``: a height scan on a centred regular grid, ``h'(p) = h(R_g^T p)`` cell by cell; R_g
  must keep ``+e_z`` and map the grid onto itself (a 90 degree turn needs a square grid).
- ``clock``: a gait's clock phi as ``(sin 2 pi phi, cos 2 pi phi)``, with each leg's phase offset
  phi_k in the gait (the layout's ``phases``). g carries leg k onto leg pi(k), which must then
  step as leg k did: the image's clock is phi + phi_k - phi_pi(k), one shift for every leg (a
  trot's left-right mirror: half a period; its diagonal turn: none), and the values turn by that
  shift. An element under which the legs' offsets are not one shift does not keep the gait: it
  is refused, naming the legs. Per-leg phases that permute with the legs are ``legs``.
- anything :func:`morphoid.reps.fields.field_representation` knows (``R3``, ``R3_pseudo``, ``legs``,
  ``legs*R3``, ``quat``, irreps, sums with ``+``), with ``legs`` in ``leg_order``; ``invariant``
  of any ``size``.

By default only the elements that keep gravity (``R_g e_z = e_z``: the spec's
``preserves_gravity``, else computed from R_g) are used: a policy never sees gravity reversed.
"""

from __future__ import annotations

import dataclasses
import hashlib
import math
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from morphoid._numerics import wrap_angle
from morphoid.errors import ExportError, UnknownRepresentation
from morphoid.reps.fields import field_representation
from morphoid.reps.representations import MAX_DIM, MAX_TERMS, main_branch, restrict
from morphoid.rl.layout import Layout, LayoutTerm
from morphoid.symmetry.element_selection import ALL, GRAVITY_KEEPING, element_names, selected_names
from morphoid.symmetry.group import SymmetryGroup

POSE_TOL = 1e-9  # [rad, m]: g.q0 - q0 below this is a symmetric default pose
AXIS_TOL = 1e-9  # entries of R_g this close to 0 or +-1 are exactly that
CLOCK_TOL = 1e-9  # [periods] legs' phase shifts this close are one shift
JOINT_REPS = ("Q_js", "TqQ_js")
PLANAR_COMMAND = ("vx", "vy", "wz")


@dataclass(frozen=True)
class DenseBlock:
    """``out[:, dst] = x[:, src] @ matrix.T``; ``dst`` and ``src`` are ``(frames, d)`` indices."""

    dst: np.ndarray
    src: np.ndarray
    matrix: np.ndarray


@dataclass(frozen=True)
class SignedPermutations:
    """Frame maps that are signed permutations, ``(g.x)_i = sign[g, i] x[perm[g, i]]``, kept as such.

    Grids and invariants take this form, so a 64x64 height scan costs ``|G| x 4096`` entries,
    not the ``|G| x 4096^2`` of its matrices.
    """

    perm: np.ndarray  # (|G|, d)
    sign: np.ndarray  # (|G|, d)

    @property
    def shape(self) -> tuple[int, int, int]:
        """As the matrices would be: ``(|G|, d, d)``."""
        return (*self.perm.shape, self.perm.shape[1])


@dataclass(frozen=True)
class TermSlice:
    """Where a term sits in its group's vector and how each of its frames is read."""

    term: LayoutTerm
    start: int
    stop: int
    frame_dim: int
    coordinates: tuple[str, ...]  # of one frame


@dataclass(frozen=True, eq=False)
class GroupMap:
    """The maps of one observation group (or of the actions), one row per element.

    ``index``, ``sign``, ``offset`` are ``(|elements|, dim)``; ``dense[k]`` are the blocks of
    element k that are not signed permutations. Row 0 is the identity.
    """

    name: str
    terms: tuple[TermSlice, ...]
    index: np.ndarray
    sign: np.ndarray
    offset: np.ndarray
    dense: tuple[tuple[DenseBlock, ...], ...]

    @property
    def dim(self) -> int:
        """Values per sample."""
        return int(self.index.shape[1])

    def apply(self, x: np.ndarray) -> np.ndarray:
        """``[g.x for g in elements]`` stacked, ``(|elements| N, dim)`` (the reference implementation)."""
        x = np.asarray(x, dtype=float)
        blocks = []
        for k in range(len(self.index)):
            y = x[:, self.index[k]] * self.sign[k]
            for block in self.dense[k]:
                y[:, block.dst] = x[:, block.src] @ block.matrix.T
            blocks.append(y + self.offset[k])
        return np.concatenate(blocks)


@dataclass(frozen=True, eq=False)
class RLMaps:
    """Everything an RL export writes: the elements, every group's maps, where they came from."""

    group: SymmetryGroup  # restricted to the chosen elements, identity first
    layout: Layout
    spec_path: str
    spec_sha256: str
    observations: dict[str, GroupMap]
    actions: GroupMap | None
    block_order: tuple[int, ...] = ()  # indices into group.elements; () is the group's order

    @property
    def ordered_elements(self) -> list:
        """The elements in the order of the stacked blocks (the identity first)."""
        order = self.block_order or range(self.group.order)
        return [self.group.elements[k] for k in order]

    @property
    def elements(self) -> list[str]:
        """Element names, in the order of the stacked blocks."""
        return [e.name for e in self.ordered_elements]


# Isaac Lab's hand-written functions stack original, left-right, front-back, diagonal.
ISAACLAB_BLOCKS = ("e", "s_xz", "s_yz", "r180_z")
BLOCK_ORDERS = ("spec", "isaaclab")


def in_block_order(maps: RLMaps, order: str) -> RLMaps:
    """``maps`` with its blocks stacked in ``order``: the spec's, or Isaac Lab's (ISAACLAB_BLOCKS first).

    Isaac Lab's ANYmal-style functions index the stacked batch by position (original, left-right,
    front-back, diagonal); the elements they do not name follow in the spec's order.
    """
    if order not in BLOCK_ORDERS:
        raise ExportError(f"block order {order!r}: expected one of {', '.join(BLOCK_ORDERS)}")
    names = maps.group.names
    if order == "spec":
        rows = list(range(len(names)))
    else:
        rows = [names.index(n) for n in ISAACLAB_BLOCKS if n in names]
        rows += [k for k in range(len(names)) if k not in rows]

    def permuted(m: GroupMap | None) -> GroupMap | None:
        if m is None:
            return None
        return dataclasses.replace(m, index=m.index[rows], sign=m.sign[rows], offset=m.offset[rows],
                                   dense=tuple(m.dense[k] for k in rows))

    return dataclasses.replace(maps, observations={k: permuted(m) for k, m in maps.observations.items()},
                               actions=permuted(maps.actions), block_order=tuple(rows))


# ----------------------------------------------------------------------------- elements
def choose_elements(group: SymmetryGroup, elements: str | Iterable[str] | None) -> SymmetryGroup:
    """The subgroup to export: ``gravity`` (default), ``all`` (the group as it is) or element names (closed)."""
    if element_names(elements) == [ALL]:
        return group
    return restrict(group, selected_names(group, elements, default=GRAVITY_KEEPING))


# ----------------------------------------------------------------------------- building
def build_maps(group: SymmetryGroup, layout: Layout, spec_path: str | Path = "<spec>",
               elements: str | Iterable[str] | None = None) -> RLMaps:
    """Every group's maps under the chosen elements; ExportError/LayoutError on what cannot map."""
    spec_path = Path(spec_path)
    balls = [n for n, kind, _, _ in group.robot.joints if kind == "ball"]
    if balls:
        raise ExportError(f"{group.robot.name} has ball joints ({', '.join(balls)}): the RL maps take one "
                          "coordinate per joint, mapped by a sign, and a ball joint's quaternion and angular "
                          "velocity turn by a 3x3 rotation")
    sha = hashlib.sha256(spec_path.read_bytes()).hexdigest() if spec_path.is_file() else ""
    sub = choose_elements(group, elements)
    _check_joint_order(group, layout)
    builder = _Builder(sub, layout)
    builder.check_default_pose()  # actions relative to it (Isaac Lab's use_default_offset) map linearly
    observations = {name: builder.group_map(name, terms) for name, terms in layout.groups.items()}
    actions = builder.group_map("actions", layout.actions) if layout.actions else None
    builder.raise_problems()
    return RLMaps(sub, layout, str(spec_path), sha, observations, actions)


def _check_joint_order(group: SymmetryGroup, layout: Layout) -> None:
    spec = group.robot.joint_names
    missing = [n for n in spec if n not in layout.joint_order]
    extra = [n for n in layout.joint_order if n not in spec]
    if missing:
        raise ExportError(f"{layout.path}: joint_order lacks {', '.join(missing)} of {group.robot.name}; "
                          f"list every joint of the spec ({len(spec)}) in the simulator's order")
    if extra:
        raise ExportError(f"{layout.path}: joint_order names {', '.join(extra)}, not joints of "
                          f"{group.robot.name} (its joints: {', '.join(spec)})")


class _Builder:
    """Turns terms into per-element frame maps ``(M_g, b_g)``; collects every problem."""

    def __init__(self, group: SymmetryGroup, layout: Layout):
        self.group, self.layout = group, layout
        self.problems: list[str] = []
        self.spec_index = {n: i for i, n in enumerate(group.robot.joint_names)}
        self.kinds = {j[0]: j[1] for j in group.robot.joints}
        self.rotations = np.array([e.R for e in group.elements], dtype=float)

    def raise_problems(self) -> None:
        if self.problems:
            raise ExportError(f"{self.layout.path}: " + "; ".join(dict.fromkeys(self.problems)))

    def group_map(self, name: str, terms) -> GroupMap:
        order = self.group.order
        slices, index, sign, offset = [], [], [], []
        dense: list[list[DenseBlock]] = [[] for _ in range(order)]
        start = 0
        for term in terms:
            frame = self.frame_maps(term)
            if frame is None:
                continue
            matrices, offsets, coordinates = frame
            d = matrices.shape[1]
            if term.size is not None and term.size != d:
                self.problems.append(f"{term.where}: size {term.size} but {term.rep} has dimension {d}")
            if start + term.history * d > MAX_DIM:
                self.problems.append(f"{term.where}: the group reaches {start + term.history * d} values "
                                     f"here (history x frame), over the limit of {MAX_DIM}")
                break
            rows = start + np.arange(term.history * d).reshape(term.history, d)
            idx = np.zeros((order, term.history * d), dtype=int)
            sgn, off = np.zeros((order, term.history * d)), np.zeros((order, term.history * d))
            for g in range(order):
                if isinstance(matrices, SignedPermutations):
                    perm, s = matrices.perm[g], matrices.sign[g]
                else:
                    perm, s = _signed_permutation(matrices[g])
                if perm is None:
                    idx[g], sgn[g] = rows.ravel(), 1.0
                    dense[g].append(DenseBlock(rows, rows, matrices[g]))
                else:
                    idx[g], sgn[g] = rows[:, perm].ravel(), np.tile(s, term.history)
                off[g] = np.tile(offsets[g], term.history)
            index.append(idx)
            sign.append(sgn)
            offset.append(off)
            slices.append(TermSlice(term, start, start + term.history * d, d, coordinates))
            start += term.history * d
        return GroupMap(name, tuple(slices), _columns(index, int, order), _columns(sign, float, order),
                        _columns(offset, float, order) + 0.0, tuple(tuple(b) for b in dense))

    # ------------------------------------------------------------------ one frame of a term
    def frame_maps(self, term: LayoutTerm):
        """``(matrices (G, d, d), offsets (G, d), coordinates)`` of one frame, or None (problem noted)."""
        if term.rep == "grid":
            return self.grid(term)
        if term.rep == "clock":
            return self.clock(term)
        if term.rep == "invariant":
            d, order = term.size or 1, self.group.order
            identity = SignedPermutations(np.tile(np.arange(d), (order, 1)), np.ones((order, d)))
            return identity, np.zeros((order, d)), tuple(f"{term.name}[{k}]" for k in range(d))
        parts = []
        summands = term.rep.split("+")
        if len(summands) > MAX_TERMS:
            self.problems.append(f"{term.where}: {len(summands)} summands, over the limit of {MAX_TERMS}")
            return None
        for summand in summands:
            factors = summand.split("*")
            if summand in JOINT_REPS:
                part = self.joints(term, summand)
            elif summand == "planar_command":
                part = self.planar_command(term)
            elif any(f in (*JOINT_REPS, "planar_command", "grid") for f in factors):
                self.problems.append(f"{term.where}: {summand} is a product with a joint, command or grid "
                                     "representation; give it a term of its own")
                part = None
            else:
                part = self.generic(term, summand)
            if part is None:
                return None
            parts.append(part)
        order = self.group.order
        d = sum(p[0].shape[1] for p in parts)
        if d > MAX_DIM:
            self.problems.append(f"{term.where}: {term.rep} has {d} values per frame, over the limit of {MAX_DIM}")
            return None
        matrices, offsets, k = np.zeros((order, d, d)), np.zeros((order, d)), 0
        for m, b, _ in parts:
            n = m.shape[1]
            matrices[:, k:k + n, k:k + n], offsets[:, k:k + n] = m, b
            k += n
        return matrices, offsets, sum((p[2] for p in parts), ())

    def joints(self, term: LayoutTerm, rep: str):
        names = list(term.joints if term.joints is not None else self.layout.joint_order)
        col = {n: c for c, n in enumerate(names)}
        default = self.layout.default_joint_pos if (rep == "Q_js" and term.relative) else None
        order, d = self.group.order, len(names)
        matrices, offsets = np.zeros((order, d, d)), np.zeros((order, d))
        for g, element in enumerate(self.group.elements):
            a = element.action
            for r, name in enumerate(names):
                i = self.spec_index[name]
                source = self.group.robot.joint_names[int(a.perm[i])]
                if source not in col:
                    self.problems.append(f"{term.where}: element {element.name} maps {source} onto {name}, "
                                         f"but {source} is not among the term's joints; add it")
                    return None
                matrices[g, r, col[source]] = a.sign[i]
                # x = q - q0 maps by A x + (A q0 + b - q0): zero for the symmetric pose check_default_pose asks
                offsets[g, r] = a.offset[i] if (rep == "Q_js" and default is None) else 0.0
        return matrices, offsets, tuple(names)

    def check_default_pose(self) -> None:
        """``g.q0 = q0`` (modulo 2 pi for angles) for every element, else a problem naming the joints."""
        default = self.layout.default_joint_pos
        if default is None:
            return
        names = self.group.robot.joint_names
        for element in self.group.elements:
            a, asymmetric = element.action, []
            for i, name in enumerate(names):
                source = names[int(a.perm[i])]
                image = float(a.sign[i]) * default[source] + float(a.offset[i])
                gap = image - default[name]
                if self.kinds[name] != "prismatic":
                    gap = wrap_angle(gap)
                if abs(gap) > POSE_TOL:
                    asymmetric.append(f"{name} is {default[name]:g} but {source} maps to {image:g}")
            if asymmetric:
                self.problems.append(
                    f"default_joint_pos is not symmetric under {element.name}: {', '.join(asymmetric)}; "
                    f"make it symmetric (g.q0 = q0) or leave {element.name} out with elements=...")

    def planar_command(self, term: LayoutTerm):
        order = self.group.order
        matrices = np.zeros((order, 3, 3))
        for g, (element, R) in enumerate(zip(self.group.elements, self.rotations)):
            if not _keeps_vertical(R):
                self.problems.append(f"{term.where}: element {element.name} ({element.words}) tilts the "
                                     "vertical axis, so (vx, vy, wz) has no image; leave it out with elements=...")
                return None
            matrices[g, :2, :2] = R[:2, :2]
            matrices[g, 2, 2] = np.sign(np.linalg.det(R)) * R[2, 2]
        return _snap(matrices), np.zeros((order, 3)), tuple(f"{term.name}.{c}" for c in PLANAR_COMMAND)

    def grid(self, term: LayoutTerm):
        if not term.shape:
            return None
        shape = np.array(term.shape)
        axis = [term.axes.index(c) for c in ("x", "y")]  # array axis of x and of y
        cells = np.stack(np.meshgrid(*(np.arange(s) for s in shape), indexing="ij"), axis=-1).reshape(-1, 2)
        centred = cells - (shape - 1) / 2.0
        xy = centred[:, axis]
        order, d = self.group.order, len(cells)
        perms = np.zeros((order, d), dtype=int)
        for g, (element, R) in enumerate(zip(self.group.elements, self.rotations)):
            if not (_keeps_vertical(R) and R[2, 2] > 0):
                self.problems.append(f"{term.where}: element {element.name} ({element.words}) turns the "
                                     "ground over, so a height scan has no image; leave it out with elements=...")
                return None
            source_xy = xy @ _snap(R[:2, :2])  # R^T p, row by row
            source = np.empty_like(source_xy)
            source[:, axis] = source_xy
            source += (shape - 1) / 2.0
            rounded = np.round(source)
            if not (np.allclose(source, rounded, atol=1e-9) and (rounded >= 0).all()
                    and (rounded < shape).all()):
                self.problems.append(f"{term.where}: element {element.name} ({element.words}) does not map "
                                     f"the {shape[0]}x{shape[1]} grid onto itself; leave it out with elements=...")
                return None
            perms[g] = np.ravel_multi_index(rounded.astype(int).T, tuple(shape))
        coordinates = tuple(f"{term.name}[{i},{j}]" for i, j in cells)
        return SignedPermutations(perms, np.ones((order, d))), np.zeros((order, d)), coordinates

    def generic(self, term: LayoutTerm, summand: str):
        try:
            rep = field_representation(self.group, summand)
        except UnknownRepresentation as e:
            self.problems.append(f"{term.where}: {e}; or planar_command, grid, Q_js, TqQ_js")
            return None
        matrices, offsets, coordinates = rep.matrices, rep.offsets, rep.coordinates
        legs = main_branch(self.group)
        head = summand.split("*")[0]
        if self.layout.leg_order is not None and legs is not None and head in ("legs", legs.label):
            order = self._leg_permutation(term, legs)
            if order is None:
                return None
            per = rep.dim // len(order)
            rows = (np.asarray(order)[:, None] * per + np.arange(per)).ravel()
            matrices = matrices[:, rows][:, :, rows]
            offsets = offsets[:, rows]
            coordinates = tuple(coordinates[r] for r in rows)
        return matrices, offsets, tuple(f"{term.name}.{c}" for c in coordinates)

    def clock(self, term: LayoutTerm):
        """A gait clock's (sin, cos) turned by the phase shift each element makes (module docstring)."""
        legs = main_branch(self.group)
        if legs is None or not term.phases:
            self.problems.append(f"{term.where}: a clock needs legs (a branch repeated on the base) and "
                                 "phases for them")
            return None
        owner = {self.group.robot.joint_names[j]: k for k, root in enumerate(legs.instances)
                 for j in range(root, root + legs.dof)}
        offset: dict[int, float] = {}
        for joint, phase in term.phases:
            k = owner.get(joint)
            if k is None or k in offset:
                self.problems.append(f"{term.where}: phases must name one joint of each leg once; legs (by "
                                     f"root joint): {', '.join(legs.instance_names)}")
                return None
            offset[k] = phase
        if len(offset) != len(legs.instances):
            self.problems.append(f"{term.where}: phases must name one joint of each leg once; legs (by root "
                                 f"joint): {', '.join(legs.instance_names)}")
            return None
        order = self.group.order
        matrices = np.zeros((order, 2, 2))
        for g, element in enumerate(self.group.elements):
            carried = self.group.branch_permutations.get(element.name, {}).get(legs.label)
            if carried is None:
                self.problems.append(f"{term.where}: the spec has no leg permutation for {element.name}")
                return None
            shifts = [(offset[k] - offset[carried[k]]) % 1.0 for k in range(len(carried))]
            shift = shifts[0]
            if not all(math.isfinite(t) for t in shifts) or any(
                    min(abs(t - shift), 1.0 - abs(t - shift)) > CLOCK_TOL for t in shifts):
                pairs = ", ".join(f"{legs.instance_names[k]} ({offset[k]:g}) onto {legs.instance_names[carried[k]]} "
                                  f"({offset[carried[k]]:g})" for k in range(len(carried)))
                self.problems.append(f"{term.where}: {element.name} does not keep the gait of phases: it carries "
                                     f"{pairs}, not one shift of the clock; leave {element.name} out "
                                     "(--elements) or correct the phases")
                return None
            a = 2 * np.pi * shift
            c, s = _snap(np.array([np.cos(a), np.sin(a)]))
            turn = np.array([[c, s], [-s, c]])  # (sin, cos)(phi) -> (sin, cos)(phi + shift)
            matrices[g] = turn if term.encoding == "sin_cos" else turn.T
        names = ("sin", "cos") if term.encoding == "sin_cos" else ("cos", "sin")
        return matrices, np.zeros((order, 2)), tuple(f"{term.name}.{n}" for n in names)

    def _leg_permutation(self, term: LayoutTerm, legs) -> list[int] | None:
        """Instance index of each entry of leg_order (any joint of a leg names the leg)."""
        owner = {}
        for k, root in enumerate(legs.instances):
            for j in range(root, root + legs.dof):
                owner[self.group.robot.joint_names[j]] = k
        found = [owner.get(n) for n in self.layout.leg_order]
        if None in found or sorted(found) != list(range(len(legs.instances))):
            self.problems.append(
                f"{term.where}: leg_order must name one joint of each leg once; legs (by root joint): "
                f"{', '.join(legs.instance_names)}")
            return None
        return found


def _columns(parts: list[np.ndarray], dtype, order: int) -> np.ndarray:
    return np.concatenate(parts, axis=1).astype(dtype) if parts else np.zeros((order, 0), dtype=dtype)


def _keeps_vertical(R: np.ndarray) -> bool:
    return bool(np.allclose(np.abs(R[2, 2]), 1.0, atol=AXIS_TOL))


def _snap(values: np.ndarray) -> np.ndarray:
    nearest = np.round(values)
    return np.where(np.abs(values - nearest) < AXIS_TOL, nearest, values) + 0.0


def _signed_permutation(matrix: np.ndarray):
    """``(perm, sign)`` with ``matrix[i, perm[i]] = sign[i]`` if it is one, else ``(None, None)``."""
    nonzero = matrix != 0
    if len(matrix) and (nonzero.sum(axis=1) == 1).all() and np.isin(matrix[nonzero], (-1.0, 1.0)).all():
        perm = np.argmax(nonzero, axis=1)
        return perm, matrix[np.arange(len(matrix)), perm]
    if not len(matrix):
        return np.zeros(0, dtype=int), np.zeros(0)
    return None, None
