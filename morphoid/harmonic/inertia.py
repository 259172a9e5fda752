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

*Base rows of a floating base.* With pinocchio's free flyer (the base twist ``v_B`` in the base
frame B) M does not depend on the base pose: ``M_BB = I_B + sum_l X_l^T A_l X_l`` and the
coupling of subtree l is ``M_Bj = X_l^T B_l``, with ``X_l = X_{J<-B}(q_root)`` the motion transform
into the frame J just after the subtree's root joint, ``A_l`` (6 x 6) the subtree's composite
inertia and ``B_l`` (6 x d) its columns ``I^c_i S_i``, both expressed in J. Seen from J, ``A_l``
and ``B_l`` do not depend on the root either, so they are fitted with the block's own functions
``phi`` (the same ``C`` grows by 21 + 6 d columns), and ``X_l`` is affine in ``(cos, sin)`` of the
root (in ``d`` for a prismatic one), three (two) constant 6 x 6 matrices fitted to pinocchio's
placements. Expanded, each base entry is the degree-2 polynomial in every joint of the subtree,
root included (5^3 = 125 functions per Solo leg), evaluated here in factored form: ``w_l = X_l v_B``
then ``v_B^T M_BB v_B = v_B^T I_B v_B + sum_l w_l^T A_l w_l`` and ``M_jB v_B = B_l^T w_l``. The
assembled M is checked against ``crba`` at the check configurations to FIT_TOL; otherwise the
base rows go through RNEA (:meth:`JointSpaceInertia.rnea`).
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from morphoid.robot.model import CONTINUOUS, PRISMATIC, REVOLUTE, Robot
from morphoid.robot.sampling import FULL_PERIOD, random_configurations

MAX_BASIS = 625  # functions per block (four non-root revolute joints); larger blocks use RNEA
FIT_TOL = 1e-10  # max |phi C - crba| / max |M_block| at the check configurations
FIT_OVERSAMPLING = 3  # fit configurations per basis function (plus FIT_EXTRA)
FIT_EXTRA = 16
CHECK_SAMPLES = 32


_UPPER = np.triu_indices(6)  # the 21 entries of a symmetric 6 x 6 matrix
_ROW_STARTS = tuple(int(k) for k in np.searchsorted(_UPPER[0], range(6)))  # where each row of _UPPER starts


@dataclass(frozen=True)
class InertiaBlock:
    """One diagonal block of ``M_js``: its joints, and ``C`` when the trigonometric form holds.

    With a floating base, ``C`` also holds ``A`` (21 upper entries, off-diagonal ones doubled so
    that ``w^T A w = sum_e C_e w_a w_b``) and ``B`` (6 x d, row-major) after the d * d entries of
    the block, and ``transform`` the root's ``X_{J<-B} = sum_f g_f(q_root) X_f``, or they are None.
    """

    joints: tuple[int, ...]  # joint-space indices (pinocchio order)
    variables: tuple[int, ...]  # the joints phi depends on (all but the block's root)
    coefficients: np.ndarray | None  # (basis, d * d [+ 21 + 6 d]), M_block = (phi @ C[:, :d * d]).reshape(d, d)
    transform: np.ndarray | None = None  # (functions of the root * 6, 6), the stacked X_f


class JointSpaceInertia:
    """``M_js(q) a`` for batches of full configurations ``q`` (n, nq) and vectors a (K, n, n_js).

    ``threads`` defaults to the cores this process may use. ``exact_form`` says which path runs
    for ``M_js`` and ``base_form`` which one for the base rows of a floating base (see the module
    docstring); every path agrees with ``pin.crba`` to rounding.
    """

    def __init__(self, robot: Robot, threads: int | None = None, seed: int = 0):
        self.robot = robot
        self.threads = max(1, threads or _cores())
        self.model = pin.Model(robot.model)
        self.model.gravity = pin.Motion.Zero()  # rnea(q, 0, a) = M(q) a
        self._pool = None
        rng = np.random.default_rng(seed)
        self.blocks, self.base_inertia = _fit_blocks(robot, rng)
        self.exact_form = all(b.coefficients is not None for b in self.blocks)
        self.base_form = self.exact_form and self.base_inertia is not None
        if self.base_form:  # the assembled base rows against crba, away from the fit
            q = random_configurations(robot, CHECK_SAMPLES, rng, FULL_PERIOD)
            expected = _crba(robot, q)[:, :6]
            error = np.abs(self.mass_matrix(q)[:, :6] - expected).max() / np.abs(expected).max()
            self.base_form = bool(error <= FIT_TOL)

    def apply(self, q: np.ndarray, vectors: np.ndarray) -> np.ndarray:
        """``M_js(q_s) a_ks`` for (n, nq) configurations and (K, n_js, n) vectors: (K, n_js, n).

        Samples run along the last axis, so that every operation reads contiguous memory.
        """
        return self.apply_with_base(q, vectors)[0]

    def apply_with_base(self, q: np.ndarray, vectors: np.ndarray, v_base: np.ndarray | None = None):
        """``(M_js a_k, v_B^T M_BB v_B, M_jB v_B)``: (K, n_js, n), (n,), (n_js, n).

        ``vectors`` as in :meth:`apply`; ``v_base`` the base twists (n, 6), or None (then the last
        two are None).
        """
        vectors = np.asarray(vectors, dtype=float)
        n = len(q)
        if not self.exact_form:
            v0 = self.robot.v_js_offset()
            out = np.empty_like(vectors)
            for k, a in enumerate(vectors):
                full = np.zeros((a.shape[1], self.model.nv))
                full[:, v0:] = a.T
                out[k] = self.rnea(q, full)[:, v0:].T
        else:
            out = np.empty_like(vectors)  # the blocks cover every joint
        with_base = v_base is not None
        if with_base and not self.base_form:
            a = np.zeros((n, self.model.nv))
            a[:, :6] = v_base
            moved = self.rnea(q, a)  # M [v_B; 0] = [M_BB v_B; M_jB v_B]
            return out, np.einsum("nd,nd->n", v_base, moved[:, :6]), np.ascontiguousarray(moved[:, 6:].T)
        if not self.exact_form:
            return out, None, None
        joints = self.robot.joints
        if with_base:
            v_base = np.ascontiguousarray(np.asarray(v_base, dtype=float).T)  # (6, n)
            energy2 = np.einsum("an,an->n", v_base, self.base_inertia @ v_base)
            coupling = np.empty((len(joints), n))
        for block in self.blocks:
            d, J = len(block.joints), list(block.joints)
            phi = _basis(q, [joints[i].idx_q for i in block.variables], [joints[i].type for i in block.variables])
            coefficients = block.coefficients if with_base else block.coefficients[:, :d * d]
            entries = coefficients.T @ phi  # (d * d [+ 21 + 6 d], n)
            M = entries[:d * d].reshape(d, d, n)
            rows = slice(J[0], J[-1] + 1) if J == list(range(J[0], J[-1] + 1)) else J
            x = vectors[:, rows, :]
            y = np.multiply(M[None, :, 0], x[:, None, 0], out=out[:, rows, :] if isinstance(rows, slice) else None)
            for b in range(1, d):
                y += M[None, :, b] * x[:, None, b]
            if not isinstance(rows, slice):
                out[:, rows, :] = y
            if with_base:
                w = _root_transform(block, q, joints, v_base)
                upper = entries[d * d:d * d + 21]
                for a, start in enumerate(_ROW_STARTS):  # w^T A w, row by row of the upper triangle
                    energy2 += w[a] * np.einsum("en,en->n", upper[start:start + 6 - a], w[a:])
                B = entries[d * d + 21:].reshape(6, d, n)
                c = B[0] * w[0]
                for a in range(1, 6):
                    c += B[a] * w[a]
                coupling[J] = c
        return (out, energy2, coupling) if with_base else (out, None, None)

    def mass_matrix(self, q: np.ndarray) -> np.ndarray:
        """The whole ``M(q_s)`` (n, nv, nv) from the forms that hold (RNEA columns elsewhere)."""
        n, nv, v0 = len(q), self.model.nv, self.robot.v_js_offset()
        eye = np.eye(self.robot.n_js)
        out = np.empty((n, nv, nv))
        js = self.apply(q, np.broadcast_to(eye[:, :, None], (*eye.shape, n)))  # (n_js, n_js, n): columns
        out[:, v0:, v0:] = js.transpose(2, 1, 0)
        if v0:
            for a in range(6):
                twist = np.zeros((n, 6))
                twist[:, a] = 1.0
                _, _, coupling = self.apply_with_base(q, np.zeros((0, self.robot.n_js, n)), twist)
                out[:, v0:, a] = coupling.T
                out[:, a, v0:] = coupling.T
            out[:, :6, :6] = self._base_block(q)
        return out

    def _base_block(self, q: np.ndarray) -> np.ndarray:
        """``M_BB(q_s)`` (n, 6, 6), by polarizing ``v_B^T M_BB v_B``."""
        n = len(q)
        energy = {}
        none = np.zeros((0, self.robot.n_js, n))
        for a in range(6):
            for b in range(a, 6):
                twist = np.zeros((n, 6))
                twist[:, a] += 1.0
                twist[:, b] += 1.0
                energy[a, b] = self.apply_with_base(q, none, twist)[1]
        out = np.empty((n, 6, 6))
        for a in range(6):
            for b in range(a, 6):
                out[:, a, b] = out[:, b, a] = energy[a, a] / 4 if a == b else \
                    (energy[a, b] - energy[a, a] / 4 - energy[b, b] / 4) / 2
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


def _fit_blocks(robot: Robot, rng: np.random.Generator) -> tuple[tuple[InertiaBlock, ...], np.ndarray | None]:
    """The blocks of ``M_js`` (with the base rows' ``A``, ``B`` and ``X`` for a floating base), and ``I_B``.

    ``I_B`` is None when the base rows have no trigonometric form here (fixed base, a joint kind
    without one, a failed fit).
    """
    blocks = []
    plan = []
    for joints in coupled_blocks(robot):
        variables = tuple(i for i in joints if robot.joints[i].parent != -1)
        size = int(np.prod([3 if robot.joints[i].type == PRISMATIC else 5 for i in variables]))
        plan.append((joints, variables, size))
    largest = max((size for _, _, size in plan if size <= MAX_BASIS), default=0)
    if any(size > MAX_BASIS for _, _, size in plan) or not plan:
        return tuple(InertiaBlock(j, v, None) for j, v, _ in plan), None
    n_fit = FIT_OVERSAMPLING * largest + FIT_EXTRA
    q = random_configurations(robot, n_fit + CHECK_SAMPLES, rng, FULL_PERIOD)
    M = _crba(robot, q)
    v0 = robot.v_js_offset()
    base = v0 > 0 and all(robot.model.parents[robot.joints[j[0]].pin_id] == robot.base_pin_id for j, _, _ in plan) \
        and all(j.type in (REVOLUTE, CONTINUOUS, PRISMATIC) for j in robot.joints)
    offsets = [j.idx_q for j in robot.joints]
    kinds = [j.type for j in robot.joints]
    for joints, variables, _ in plan:
        d = len(joints)
        phi = _basis(q, [offsets[i] for i in variables], [kinds[i] for i in variables]).T
        target = M[:, v0:, v0:][:, joints][:, :, joints].reshape(len(q), -1)
        transform = None
        if base:
            X, A, B = _subtree_frames(robot, q, joints, M)
            g = np.stack([np.ones(len(q)), *_root_basis(q, robot.joints[joints[0]])], axis=1)
            fitted, *_ = np.linalg.lstsq(g[:n_fit], X.reshape(len(q), -1)[:n_fit], rcond=None)
            transform = fitted.reshape(-1, 6)  # rows f * 6 + a: X_f
            weights = np.where(_UPPER[0] == _UPPER[1], 1.0, 2.0)
            target = np.concatenate([target, A[:, _UPPER[0], _UPPER[1]] * weights, B.reshape(len(q), -1)], axis=1)
        coefficients, *_ = np.linalg.lstsq(phi[:n_fit], target[:n_fit], rcond=None)
        scale = max(np.abs(target[:, :d * d]).max(), np.finfo(float).tiny)
        residual = np.abs(phi[n_fit:] @ coefficients[:, :d * d] - target[n_fit:, :d * d]).max() / scale
        blocks.append(InertiaBlock(joints, variables, coefficients if residual <= FIT_TOL else None, transform))
    if not base:
        return tuple(blocks), None
    return tuple(blocks), robot.model.inertias[robot.base_pin_id].matrix()


def _subtree_frames(robot: Robot, q: np.ndarray, joints: tuple[int, ...], M: np.ndarray):
    """``X_{J<-B}`` (n, 6, 6) of the subtree's root, and its ``A`` (n, 6, 6) and ``B`` (n, 6, d) in J.

    ``A`` is the composite inertia of the pinocchio subtree of the root (the links fixed to its
    joints included); ``B = X^{-T} M_Bj`` from crba. The base sits at the identity in ``q``.
    """
    model, data = robot.model, robot.model.createData()
    root = robot.joints[joints[0]].pin_id
    columns = [robot.v_js_offset() + i for i in joints]
    X = np.empty((len(q), 6, 6))
    A = np.empty((len(q), 6, 6))
    B = np.empty((len(q), 6, len(joints)))
    for s, qs in enumerate(q):
        pin.forwardKinematics(model, data, qs)
        placement = data.oMi[root]
        inverse = placement.inverse()
        X[s] = inverse.action
        A[s] = sum((inverse * data.oMi[b]).act(model.inertias[b]).matrix() for b in model.subtrees[root])
        B[s] = placement.action.T @ M[s][:6, columns]
    return X, A, B


def _root_transform(block: InertiaBlock, q: np.ndarray, joints, v_base: np.ndarray) -> np.ndarray:
    """``w = X_{J<-B}(q_root) v_B`` (6, n) for base twists (6, n)."""
    g = _root_basis(q, joints[block.joints[0]])
    u = block.transform @ v_base  # (functions * 6, n)
    w = u[:6]
    for f in range(1, len(g) + 1):
        w += g[f - 1] * u[6 * f:6 * f + 6]
    return w


def _root_basis(q: np.ndarray, joint) -> list[np.ndarray]:
    """``[cos, sin]`` of a revolute root, ``[d]`` of a prismatic one (the constant 1 left out)."""
    x = q[:, joint.idx_q]
    if joint.type == PRISMATIC:
        return [x]
    if joint.type == CONTINUOUS:
        norm = np.hypot(x, q[:, joint.idx_q + 1])
        return [x / norm, q[:, joint.idx_q + 1] / norm]
    return [np.cos(x), np.sin(x)]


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


def _crba(robot: Robot, q: np.ndarray) -> np.ndarray:
    model, data = robot.model, robot.model.createData()
    out = np.empty((len(q), model.nv, model.nv))
    for s, qs in enumerate(q):
        M = pin.crba(model, data, qs)
        out[s] = np.triu(M) + np.triu(M, 1).T  # crba fills the upper triangle
    return out


def _cores() -> int:
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # macOS, Windows
        return os.cpu_count() or 1
