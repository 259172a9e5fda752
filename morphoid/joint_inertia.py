"""The joint-space mass matrix ``M_js(q)`` applied to vectors, for a batch of configurations.

Two evaluations, the same numbers (pinocchio's ``crba``, rotor armature included):

- *Batched RNEA.* With gravity off and ``v = 0``, ``rnea(q, 0, a) = M(q) a``; pinocchio's
  ``rneaInParallel`` runs it over a batch on every core.
- *Exact trigonometric form* (Featherstone's CRBA, ``M_ij = S_i^T X_{j<-i}^T I^c_j S_j``). The
  transform ``X_{j<-i}`` is multilinear in ``(cos q_l, sin q_l)`` of the joints l on the path, and
  the composite inertia ``I^c_j = sum_b X_b^T I_b X_b`` is quadratic in those below j, so each
  entry is a polynomial of degree at most 2 in ``(cos q_l, sin q_l)`` for every revolute joint
  (in ``d_l`` for a prismatic one). ``M_ij = 0`` unless i is an ancestor of j or the reverse, so
  ``M_js`` is block diagonal over the subtrees hanging from the base (Solo's four legs), and a
  block does not depend on its root joint: turning or sliding a whole subtree about an axis fixed
  in the base leaves its kinetic energy unchanged. A block is ``phi(q) @ C``, ``phi`` the products
  of ``{1, cos q_l, sin q_l, cos 2q_l, sin 2q_l}`` (``{1, d_l, d_l^2}``) over its other joints;
  ``C`` is fitted to ``crba`` at random configurations and checked at others to FIT_TOL. A block
  with more than MAX_BASIS functions, or one that fails the check, sends the robot to the RNEA path.

For Solo each leg block needs 25 functions, and evaluating them is several times cheaper than one
RNEA per sample; the RNEA path costs one RNEA per vector.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from .robot import PRISMATIC, Robot

MAX_BASIS = 625  # functions per block (four non-root revolute joints); larger blocks use RNEA
FIT_TOL = 1e-10  # max |phi C - crba| / max |M_block| at the check configurations
FIT_OVERSAMPLING = 3  # fit configurations per basis function (plus FIT_EXTRA)
FIT_EXTRA = 16
CHECK_SAMPLES = 32


@dataclass(frozen=True)
class InertiaBlock:
    """One diagonal block of ``M_js``: its joints, and ``C`` when the trigonometric form holds."""

    joints: tuple[int, ...]  # joint-space indices (pinocchio order)
    variables: tuple[int, ...]  # the joints phi depends on (all but the block's root)
    coefficients: np.ndarray | None  # (basis, d * d), M_block = (phi @ C).reshape(d, d)


class JointSpaceInertia:
    """``M_js(q) a`` for batches of full configurations ``q`` (n, nq) and vectors a (K, n, n_js).

    ``threads`` defaults to the cores this process may use. ``exact_form`` says which path runs
    (see the module docstring); both agree with ``pin.crba`` to rounding.
    """

    def __init__(self, robot: Robot, threads: int | None = None, seed: int = 0):
        self.robot = robot
        self.threads = max(1, threads or _cores())
        self.model = pin.Model(robot.model)
        self.model.gravity = pin.Motion.Zero()  # rnea(q, 0, a) = M(q) a
        self._pool = None
        self.blocks = _fit_blocks(robot, np.random.default_rng(seed))
        self.exact_form = all(b.coefficients is not None for b in self.blocks)

    def apply(self, q: np.ndarray, vectors: np.ndarray) -> np.ndarray:
        """``M_js(q_s) a_ks`` for (n, nq) configurations and (K, n_js, n) vectors: (K, n_js, n).

        Samples run along the last axis, so that every operation reads contiguous memory.
        """
        vectors = np.asarray(vectors, dtype=float)
        out = np.zeros_like(vectors)
        if not self.exact_form:
            v0 = self.robot.v_js_offset()
            for k, a in enumerate(vectors):
                full = np.zeros((a.shape[1], self.model.nv))
                full[:, v0:] = a.T
                out[k] = self.rnea(q, full)[:, v0:].T
            return out
        joints = self.robot.joints
        for block in self.blocks:
            d, J = len(block.joints), list(block.joints)
            phi = _basis(q, [joints[i].idx_q for i in block.variables], [joints[i].type for i in block.variables])
            entries = block.coefficients.T @ phi  # (d * d, n)
            x = vectors[:, J, :]
            for a, i in enumerate(J):
                row = out[:, i, :]
                for b in range(d):
                    row += entries[a * d + b] * x[:, b, :]
        return out

    def rnea(self, q: np.ndarray, a: np.ndarray) -> np.ndarray:
        """``M(q_s) a_s`` of the whole model (n, nv), from pinocchio's batched RNEA."""
        n = len(q)
        if n == 0:
            return np.zeros((0, self.model.nv))
        zero = np.zeros((self.model.nv, n), order="F")
        if hasattr(pin, "rneaInParallel"):
            if self._pool is None:
                self._pool = pin.ModelPool(self.model, self.threads)
            out = pin.rneaInParallel(self.threads, self._pool, np.asfortranarray(q.T), zero,
                                     np.asfortranarray(a.T))
            return np.asarray(out).reshape(self.model.nv, n).T  # a batch of one comes back 1-d
        data = self.model.createData()  # pinocchio < 3: one call per sample
        return np.array([pin.rnea(self.model, data, qs, zero[:, 0], as_) for qs, as_ in zip(q, a)])


def coupled_blocks(robot: Robot) -> list[tuple[int, ...]]:
    """Joint-space indices of each subtree hanging from the base, in pinocchio order."""
    roots = [i for i, j in enumerate(robot.joints) if j.parent == -1]
    blocks = []
    for r in roots:
        members, frontier = [r], [r]
        while frontier:
            children = [c for p in frontier for c in robot.children(p)]
            members += children
            frontier = children
        blocks.append(tuple(sorted(members)))
    return blocks


def _fit_blocks(robot: Robot, rng: np.random.Generator) -> tuple[InertiaBlock, ...]:
    blocks = []
    plan = []
    for joints in coupled_blocks(robot):
        variables = tuple(i for i in joints if robot.joints[i].parent != -1)
        size = int(np.prod([3 if robot.joints[i].type == PRISMATIC else 5 for i in variables]))
        plan.append((joints, variables, size))
    largest = max((size for _, _, size in plan if size <= MAX_BASIS), default=0)
    if any(size > MAX_BASIS for _, _, size in plan) or not plan:
        return tuple(InertiaBlock(j, v, None) for j, v, _ in plan)
    n_fit = FIT_OVERSAMPLING * largest + FIT_EXTRA
    q = _random_configurations(robot, n_fit + CHECK_SAMPLES, rng)
    M = _crba_js(robot, q)
    offsets = [j.idx_q for j in robot.joints]
    kinds = [j.type for j in robot.joints]
    for joints, variables, _ in plan:
        phi = _basis(q, [offsets[i] for i in variables], [kinds[i] for i in variables]).T
        target = M[:, joints][:, :, joints].reshape(len(q), -1)
        coefficients, *_ = np.linalg.lstsq(phi[:n_fit], target[:n_fit], rcond=None)
        scale = max(np.abs(target).max(), np.finfo(float).tiny)
        residual = np.abs(phi[n_fit:] @ coefficients - target[n_fit:]).max() / scale
        blocks.append(InertiaBlock(joints, variables, coefficients if residual <= FIT_TOL else None))
    return tuple(blocks)


def _basis(q: np.ndarray, offsets: list[int], kinds: list[str]) -> np.ndarray:
    """Products over the joints of ``{1, c, s, c^2 - s^2, 2 c s}`` (``{1, d, d^2}``): (basis, n)."""
    n = len(q)
    out = None
    for offset, kind in zip(offsets, kinds):
        x = np.ascontiguousarray(q[:, offset])
        factors = np.empty((3 if kind == PRISMATIC else 5, n))
        factors[0] = 1.0
        if kind == PRISMATIC:
            factors[1] = x
            np.multiply(x, x, out=factors[2])
        else:
            if kind == "continuous":
                norm = np.hypot(x, q[:, offset + 1])
                c, s = x / norm, q[:, offset + 1] / norm
            else:
                c, s = np.cos(x), np.sin(x)
            factors[1], factors[2] = c, s
            factors[3] = (c - s) * (c + s)
            factors[4] = 2.0 * c * s
        out = factors if out is None else (out[:, None, :] * factors[None, :, :]).reshape(-1, n)
    return np.ones((1, n)) if out is None else out


def _random_configurations(robot: Robot, n: int, rng: np.random.Generator) -> np.ndarray:
    q = np.tile(robot.neutral(), (n, 1))
    for joint in robot.joints:
        if joint.type == PRISMATIC:
            q[:, joint.idx_q] = rng.uniform(-1.0, 1.0, n)
        elif joint.type == "continuous":
            angle = rng.uniform(-np.pi, np.pi, n)
            q[:, joint.idx_q], q[:, joint.idx_q + 1] = np.cos(angle), np.sin(angle)
        else:
            q[:, joint.idx_q] = rng.uniform(-np.pi, np.pi, n)
    return q


def _crba_js(robot: Robot, q: np.ndarray) -> np.ndarray:
    model, data = robot.model, robot.model.createData()
    v0 = robot.v_js_offset()
    out = np.empty((len(q), robot.n_js, robot.n_js))
    for s, qs in enumerate(q):
        M = pin.crba(model, data, qs)
        out[s] = (np.triu(M) + np.triu(M, 1).T)[v0:, v0:]  # crba fills the upper triangle
    return out


def _cores() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # macOS, Windows
        return os.cpu_count() or 1
