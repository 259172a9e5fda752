"""The acceptance tests: the whole-body dynamics an element g = (R, joint action) must preserve.

At random configurations q (never the ones used to derive g) pinocchio computes each quantity at
q and at g.q, and each test compares the two relative to the quantity's own scale, worst over the
samples. :data:`ACCEPTANCE` holds them, in the order specs write their residuals:

- ``mass_matrix_js``: M_js(g.q) = rho M_js(q) rho^T, Jacobi-scaled by D = diag M_js     (/ ||D^-1/2 M D^-1/2||)
- ``momentum_linear``, ``momentum_angular``: the joint columns of the centroidal momentum
  matrix A_G (``ccrba``), linear rows by R, angular rows by det(R) R            (each / its own norm)
- ``composite_inertia``: I_G(g.q) = R I_G(q) R^T                                   (/ ||I_G||)
- ``gravity_torque``: tau_g(g.q; R g) = rho tau_g(q; g), gravity transformed       (/ m g L)
- ``com``: the whole-body CoM, c(g.q) = R c(q)                                      (/ L)

A_G and I_G exist on a floating base only. On a fixed base the base's own mass, CoM and inertia
enter nothing: pinocchio keeps them on the universe, which no dynamics sees.

Adding a test that compares quantities already in :class:`Dynamics` is one function decorated
with :func:`acceptance_test`: verification, identification, the diagnosis (which ranks causes by
the deciding test), ``morphoid check`` and the spec's residuals all iterate ACCEPTANCE. What else
a new test touches: a quantity pinocchio does not compute yet needs a field of Dynamics and a line
in :func:`dynamics`; the spec's JSON Schema lists the residual keys
(``tests/test_acceptance_registry.py`` fails until it agrees); docs/tolerance.md describes each test in prose.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from morphoid.robot.model import Robot
from morphoid.robot.sampling import random_configurations
from morphoid.symmetry.action import act_q, signed_permutation, velocity_rep
from morphoid.symmetry.group import GRAVITY, JointAction, preserves_gravity  # noqa: F401 (preserves_gravity's old home)


# ----------------------------------------------------------------------------- the quantities
@dataclass(frozen=True)
class Dynamics:
    """What the tests compare, at N configurations, from one pinocchio pass per configuration.

    Joint-space quantities are over the joints only (``n`` = nv_js); on a fixed base the CoM is that
    of the moving bodies and A_G, I_G are zeros.
    """

    coms: np.ndarray  # (N, 3) [m] whole-body CoM
    mass_matrices: np.ndarray  # (N, n, n) M_js
    momentum: np.ndarray  # (N, 6, n) joint columns of A_G (linear rows, then angular), world axes
    composite: np.ndarray  # (N, 3, 3) [kg m^2] I_G, the composite rotational inertia about the CoM
    gravity_torques: np.ndarray  # (N, nv) [N m | N] tau_g(q) with the gravity it was computed with

    def first(self, n: int) -> Dynamics:
        """The first ``n`` configurations' quantities."""
        return Dynamics(self.coms[:n], self.mass_matrices[:n], self.momentum[:n], self.composite[:n],
                        self.gravity_torques[:n])


@dataclass(frozen=True)
class Samples:
    """Random configurations with the source side of every test, computed once per robot."""

    qs: np.ndarray  # (N, nq)
    source: Dynamics  # at qs, under GRAVITY
    mass: float  # [kg] of the bodies that move

    def first(self, n: int) -> Samples:
        """The first ``n`` samples (the diagnosis re-measures on a few)."""
        return Samples(self.qs[:n], self.source.first(n), self.mass)


def _full(M: np.ndarray) -> np.ndarray:
    """Symmetric matrices (..., n, n) from their upper triangles (pinocchio's CRBA fills only those).

    ``triu(M) + triu(M, 1).T`` entry for entry (+ 0.0 as there), for a stack at once.
    """
    upper = np.triu(np.ones(M.shape[-2:], dtype=bool))
    return np.where(upper, M, np.swapaxes(M, -1, -2)) + 0.0


def dynamics(robot: Robot, qs: np.ndarray, gravity: np.ndarray, data=None) -> Dynamics:
    """CoM, M_js, A_G joint columns, I_G and tau_g at every configuration of ``qs``.

    ``tau_g`` is pinocchio's generalized gravity with ``gravity`` [m/s^2] (the model's own gravity
    is restored afterwards); a fixed base has no A_G and I_G (zeros). Bodies without mass have no
    CoM (zeros): pinocchio's ``centerOfMass`` divides by the mass and would give NaN.
    """
    model = robot.model
    has_mass = moving_mass(robot) > 0
    data = data if data is not None else model.createData()
    js = slice(robot.v_js_offset(), model.nv)
    N = len(qs)
    n = model.nv - robot.v_js_offset()
    coms, mjs = np.zeros((N, 3)), np.zeros((N, n, n))
    momentum, composite, taus = np.zeros((N, 6, n)), np.zeros((N, 3, 3)), np.zeros((N, model.nv))
    zero_v = np.zeros(model.nv)
    saved = model.gravity.copy()
    model.gravity = pin.Motion(np.asarray(gravity, dtype=float), np.zeros(3))
    try:
        for k, q in enumerate(qs):
            mjs[k] = pin.crba(model, data, q)[js, js]
            taus[k] = pin.computeGeneralizedGravity(model, data, q)
            if robot.floating_base:
                Ag = pin.ccrba(model, data, q, zero_v)
                momentum[k] = Ag[:, js]
                composite[k] = data.Ig.inertia
                coms[k] = data.com[0]
            elif has_mass:
                coms[k] = pin.centerOfMass(model, data, q, False)
    finally:
        model.gravity = saved
    return Dynamics(coms, _full(mjs), momentum, composite, taus)


def draw_samples(robot: Robot, n: int, seed: int) -> Samples:
    """``n`` random configurations (``random_configurations``, within limits) and their source quantities."""
    qs = random_configurations(robot, n, np.random.default_rng(seed))
    return Samples(qs, dynamics(robot, qs, GRAVITY), moving_mass(robot))


def moving_mass(robot: Robot) -> float:
    """[kg] of the bodies that move (pinocchio keeps a fixed base's own inertia on the universe)."""
    model = robot.model
    return float(sum(model.inertias[j].mass for j in range(1, model.njoints)))


# ----------------------------------------------------------------------------- the registry
@dataclass(frozen=True)
class Images:
    """One element applied to the samples: both sides of every test.

    ``perm``, ``sign`` are the joint action's (P X P^T)_ij = s_i s_j X[perm_i, perm_j] (ball joints:
    3x3 blocks B_i instead of signs, ``action.signed_permutation``); ``image`` holds the
    quantities at g.q under the transformed gravity R g.
    """

    robot: Robot
    R: np.ndarray
    action: JointAction
    perm: np.ndarray
    sign: np.ndarray
    L: float  # [m] the robot's length scale
    samples: Samples
    image: Dynamics


Residual = Callable[[Images], float]
ACCEPTANCE: dict[str, Residual] = {}
"""Acceptance test name -> its residual (worst over the samples, relative to its own scale)."""


def acceptance_test(name: str) -> Callable[[Residual], Residual]:
    """Register the decorated residual in ACCEPTANCE under ``name`` (the spec's residual key)."""
    def register(residual: Residual) -> Residual:
        if name in ACCEPTANCE or name == "parameters":
            raise ValueError(f"acceptance test {name!r} registered twice")
        ACCEPTANCE[name] = residual
        return residual
    return register


def _relative(diff: np.ndarray, ref: np.ndarray, floor: float = 0.0) -> float:
    """The worst over samples of ||diff_n||_F / max(||ref_n||_F, floor) (0 where both vanish).

    ``floor`` keeps a quantity that vanishes by construction (the linear momentum of rotors
    spinning about their own CoM) from comparing rounding noise with rounding noise.
    """
    axes = tuple(range(1, diff.ndim))
    num = np.sqrt(np.sum(diff ** 2, axis=axes))
    den = np.maximum(np.sqrt(np.sum(ref ** 2, axis=axes)), floor)
    with np.errstate(divide="ignore", invalid="ignore"):
        rel = np.where(den > 1e-300, num / np.maximum(den, 1e-300), np.where(num > 0, np.inf, 0.0))
    return float(rel.max(initial=0.0))


@acceptance_test("mass_matrix_js")
def _mass_matrix(x: Images) -> float:
    """||D^-1/2 (M_js(g.q) - P M_js(q) P^T) D^-1/2|| / ||D^-1/2 P M_js P^T D^-1/2||, D = diag(P M_js P^T).

    The Jacobi scaling measures a light distal chain against its own inertia.
    """
    if not len(x.perm):
        return 0.0
    src = _mapped_mass_matrices(x)
    d = np.sqrt(np.maximum(np.einsum("nii->ni", src), 1e-300))
    scale = d[:, :, None] * d[:, None, :]
    return _relative((x.image.mass_matrices - src) / scale, src / scale)


def _mapped_mass_matrices(x: Images) -> np.ndarray:
    """P M_js(q) P^T at every sample."""
    if x.action.balls:
        P = signed_permutation(x.action)
        return P @ x.samples.source.mass_matrices @ P.T
    # the same, by indexing: the historic residuals to the last bit
    return x.samples.source.mass_matrices[:, x.perm][:, :, x.perm] * x.sign[:, None] * x.sign[None, :]


def _mapped_momentum(x: Images) -> np.ndarray:
    """A_G(q)'s joint columns permuted and signed: A(q) P^T at every sample."""
    if x.action.balls:
        return x.samples.source.momentum @ signed_permutation(x.action).T
    return x.samples.source.momentum[:, :, x.perm] * x.sign


def _momentum_noise(x: Images) -> float:
    """[kg m] per unit joint velocity: a momentum this small is negligible."""
    return 1e-6 * x.samples.mass * x.L


@acceptance_test("momentum_linear")
def _momentum_linear(x: Images) -> float:
    """Linear rows of A_G's joint columns: A(g.q) P = R A(q), relative to their norm."""
    if not len(x.perm) or not x.robot.floating_base:
        return 0.0
    mapped = _mapped_momentum(x)
    return _relative(x.image.momentum[:, :3] - x.R @ mapped[:, :3], mapped[:, :3], _momentum_noise(x))


@acceptance_test("momentum_angular")
def _momentum_angular(x: Images) -> float:
    """Angular rows of A_G's joint columns: A(g.q) P = det(R) R A(q) (a pseudo-vector)."""
    if not len(x.perm) or not x.robot.floating_base:
        return 0.0
    mapped = _mapped_momentum(x)
    det = np.linalg.det(x.R)
    return _relative(x.image.momentum[:, 3:] - det * x.R @ mapped[:, 3:], mapped[:, 3:],
                     _momentum_noise(x) * x.L)


@acceptance_test("composite_inertia")
def _composite_inertia(x: Images) -> float:
    """I_G(g.q) = R I_G(q) R^T, relative to ||I_G|| (floating base only)."""
    if not x.robot.floating_base:
        return 0.0
    source = x.samples.source.composite
    return _relative(x.image.composite - x.R @ source @ x.R.T, source)


@acceptance_test("gravity_torque")
def _gravity_torque(x: Images) -> float:
    """tau_g(g.q; R g) = rho(g) tau_g(q; g), relative to m g L."""
    rho = velocity_rep(x.robot, x.R, x.action)
    gravity_scale = max(x.samples.mass * float(np.linalg.norm(GRAVITY)) * x.L, 1e-300)
    return float(np.linalg.norm(x.image.gravity_torques - x.samples.source.gravity_torques @ rho.T, axis=1)
                 .max(initial=0.0) / gravity_scale)


@acceptance_test("com")
def _com(x: Images) -> float:
    """The whole-body CoM, c(g.q) = R c(q), relative to L."""
    return float(np.linalg.norm(x.image.coms - x.samples.source.coms @ x.R.T, axis=1).max(initial=0.0) / x.L)


ACCEPTANCE_TESTS = tuple(ACCEPTANCE)  # the tests that decide acceptance against --tol
TESTS = (*ACCEPTANCE_TESTS, "parameters")  # the spec's residual keys (parameters: the diagnosis)


def dynamics_residuals(robot: Robot, R: np.ndarray, action: JointAction, L: float,
                       samples: Samples) -> dict[str, float]:
    """Every acceptance residual of g = (R, action), worst over ``samples``, plus ``parameters`` = 0.

    The image side is computed once (pinocchio at g.q under R g) and shared by the tests.
    """
    images = Images(robot, R, action, np.asarray(action.perm, dtype=int),
                    np.asarray(action.sign, dtype=float), L, samples,
                    dynamics(robot, act_q(robot, R, action, samples.qs), R @ GRAVITY))
    return {**{name: residual(images) for name, residual in ACCEPTANCE.items()}, "parameters": 0.0}


