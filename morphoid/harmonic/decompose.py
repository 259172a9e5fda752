"""Dynamics' Harmonic Analysis of a trajectory: its projections and energy per isotypic subspace.

Paper, section "Dynamics' harmonic analysis" (eqs. joint_space_configuration_decomp_into_iso_comp,
decom_work_into_iso_comp, decom_momentum_into_iso_comp) and the experiment on the Mini Cheetah:
with the isotypic basis ``T`` of ``TqQ_js`` (rows ``T_k`` spanning subspace k, ``P_k = T_k^T T_k``),

    q_iso^(k) = T_k (q_js - q*),   v_iso^(k) = T_k v_js,   tau_iso^(k) = T_k tau_js,
    p_iso^(k) = T_k p_js,   p = M(q) v,
    KE_k = 1/2 v_k^T M_js(q) v_k  with  v_k = P_k v_js,     W_k = tau_k^T v_k,

``q*`` the symmetric reference configuration about which every element acts linearly
(:func:`morphoid.reps.fixed_point.joint_fixed_point`; Solo's hip flexions at +-pi/2), angles wrapped
into (-pi, pi]. The work splits exactly, ``tau_js^T v_js = sum_k W_k`` (T is orthogonal); the
kinetic energy splits exactly only where ``M_js(q)`` commutes with every ``rho(g)``, i.e. where q is
fixed by the group: elsewhere the remainder ``KE_cross = KE - sum_k KE_k (- KE_base)`` holds the
couplings ``v_k^T M v_l``. With the full velocity of a floating-base robot, ``KE_base = 1/2 v_B^T
M_BB v_B`` is the base twist's own energy (joints at rest) and the cross term also holds the
base-joint coupling, so the parts sum to ``1/2 v^T M v`` of the whole robot.
"""

from __future__ import annotations

import contextlib
import dataclasses
import functools
import warnings
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np

from morphoid._numerics import wrap_angle_upper
from morphoid.algebra.isotypic import IsotypicBasis, IsotypicSubspace
from morphoid.errors import ExportError, GeometricWarning, UnsupportedDescription, UsageError
from morphoid.harmonic.inertia import JointSpaceInertia
from morphoid.io.spec import matching_robot
from morphoid.io.trajectory import (
    Trajectory,
    full_configuration,
    joint_angles,
    joint_positions,
    periodic_joints,
    trajectory_from_arrays,
)
from morphoid.reps.fixed_point import joint_fixed_point
from morphoid.robot.model import PRISMATIC, Robot
from morphoid.symmetry.element_selection import geometric_elements, geometric_warning

DEFAULT_CHUNK = 8192  # samples per batch: its arrays stay in cache, and memory stays flat


@dataclass(frozen=True, eq=False)
class HarmonicAnalysis:
    """Per-sample projections and energies of a trajectory of N samples on K isotypic subspaces.

    Isotypic coordinates (N, n_js) keep subspace k in columns ``subspaces[k].start:stop``:
    ``q_iso`` [rad, m] about ``q_ref``, ``v_iso``, ``tau_iso`` [N m, N] (None without tau) and the
    joint momentum ``momentum_iso`` [kg m^2/s]. Energies [J]: ``kinetic_energy`` (N, K),
    ``kinetic_energy_base`` (N,) or None, ``kinetic_energy_cross`` and ``kinetic_energy_total``
    (N,); powers [W]: ``power`` (N, K) and ``power_base`` or None. ``energy_scale`` [J], the
    mean of ``sum_k kinetic_energy[:, k]`` over the whole recording, stays that of the recording in a
    time window (:func:`~morphoid.harmonic.window.time_window`): plots mask instants below a
    fraction of it.
    """

    robot: str
    group: str
    subspaces: tuple[IsotypicSubspace, ...]
    descriptions: tuple[str, ...]
    T: np.ndarray
    coordinates: tuple[str, ...]
    q_ref: np.ndarray
    t: np.ndarray | None
    dt: float | None
    q_iso: np.ndarray
    v_iso: np.ndarray
    tau_iso: np.ndarray | None
    momentum_iso: np.ndarray
    kinetic_energy: np.ndarray
    kinetic_energy_base: np.ndarray | None
    kinetic_energy_cross: np.ndarray
    kinetic_energy_total: np.ndarray
    power: np.ndarray | None
    power_base: np.ndarray | None
    dropped: np.ndarray
    notes: tuple[str, ...] = ()
    kinetic_energy_joints: np.ndarray | None = None  # (N,) 1/2 v_js^T M_js v_js (base at rest), with a base twist
    technical: tuple[str, ...] = ()  # the character-based descriptions (reps.modes), beside ``descriptions``
    readings: tuple = ()  # the WorldReading of each subspace (harmonic.readings), when computed
    first_sample: int = 0  # index in the recording of sample 0 (harmonic.window)
    energy_scale: float | None = None  # [J] the whole recording's mean of sum_k KE_k (see below)
    window: tuple[float, float] | None = None  # times of the first and last sample kept (harmonic.window)
    prismatic: tuple[str, ...] = ()  # the coordinates in metres (prismatic joints); the others are in radians

    @property
    def samples(self) -> int:
        """N."""
        return len(self.kinetic_energy_total)

    @property
    def integration(self) -> str:
        """How :meth:`integrate` sums over samples: ``trapezoid over t``, ``dt * sum`` or ``sum``."""
        return "trapezoid over t" if self.t is not None else ("dt * sum" if self.dt is not None else "sum")

    def integrate(self, x: np.ndarray) -> np.ndarray:
        """Time integral over the samples (axis 0): trapezoid over ``t``, ``dt * sum``, or a sum.

        The trapezoid rule as weights, ``sum_i w_i x_i`` with ``w_i = (t_{i+1} - t_{i-1}) / 2``
        (half a step at either end), computed once: np.trapezoid differences ``t`` and builds
        its products again for every call (0.2 s a call on 1e6 samples).
        """
        if self.t is not None:
            return np.tensordot(self._trapezoid_weights, x, axes=(0, 0))
        return (self.dt if self.dt is not None else 1.0) * np.sum(x, axis=0)

    @functools.cached_property
    def _trapezoid_weights(self) -> np.ndarray:
        t = np.asarray(self.t, dtype=float)
        weights = np.zeros(len(t))
        if len(t) > 1:
            steps = np.diff(t)
            weights[:-1] += 0.5 * steps
            weights[1:] += 0.5 * steps
        return weights

    def projection(self, name: str, k: int) -> np.ndarray:
        """``P_k x`` in joint coordinates (N, n_js) for ``name`` in q, v, tau, momentum."""
        iso = {"q": self.q_iso, "v": self.v_iso, "tau": self.tau_iso, "momentum": self.momentum_iso}[name]
        s = self.subspaces[k]
        return iso[:, s.start:s.stop] @ self.T[s.start:s.stop]

    def summary(self) -> dict:
        """Time-integrated energies, shares and work per subspace (the ``--json`` document)."""
        total = float(self.integrate(self.kinetic_energy_total))
        energies = self.integrate(self.kinetic_energy)
        work = None if self.power is None else self.integrate(self.power)
        mean = lambda x: float(np.mean(x))  # noqa: E731
        joints = total if self.kinetic_energy_joints is None else float(self.integrate(self.kinetic_energy_joints))
        rows = []
        for k, s in enumerate(self.subspaces):
            rows.append({
                "index": s.index, "irrep": s.irrep, "dim": s.dim, "multiplicity": s.multiplicity,
                "description": self.descriptions[k],
                "symmetry_pattern": self.technical[k] if self.technical else self.descriptions[k],
                "world_motion": dict(self.readings[k].axes) if self.readings else {},
                "kinetic_energy": float(energies[k]), "kinetic_energy_share": _share(energies[k], total),
                "joint_space_share": _share(energies[k], joints),
                "kinetic_energy_mean": mean(self.kinetic_energy[:, k]),
                "power": None if work is None else float(work[k]),
                "power_mean": None if self.power is None else mean(self.power[:, k]),
            })
        document = {
            "robot": self.robot, "group": self.group, "samples": self.samples,
            "dropped_samples": int(len(self.dropped)), "integration": self.integration,
            "total_kinetic_energy": total, "total_kinetic_energy_mean": mean(self.kinetic_energy_total),
            "subspaces": rows,
        }
        if self.window is not None:
            document["window"] = {"start": self.window[0], "stop": self.window[1], "first_sample": self.first_sample,
                                  "unit": "s" if self.t is not None or self.dt is not None else "sample"}
        cross = float(self.integrate(self.kinetic_energy_cross))
        document["cross_terms"] = {"kinetic_energy": cross, "kinetic_energy_share": _share(cross, total)}
        if self.kinetic_energy_base is not None:
            base = float(self.integrate(self.kinetic_energy_base))
            document["floating_base"] = {
                "kinetic_energy": base, "kinetic_energy_share": _share(base, total),
                "power": None if self.power_base is None else float(self.integrate(self.power_base)),
            }
        document["joint_space"] = {
            "kinetic_energy": joints, "kinetic_energy_share": _share(joints, total),
            "meaning": "1/2 v_js^T M_js v_js, the joints moving with the base at rest (the paper's joint-space "
                       "kinetic energy); joint_space_share = subspace / this, kinetic_energy_share = subspace / total",
        }
        document["notes"] = list(self.notes)
        return document

    def arrays(self) -> dict[str, np.ndarray]:
        """Every array, for ``-o OUT.npz`` (strings as unicode arrays, never pickles)."""
        out = {
            "T": self.T, "subspace_start": np.array([s.start for s in self.subspaces]),
            "subspace_stop": np.array([s.stop for s in self.subspaces]),
            "irreps": _strings(s.irrep for s in self.subspaces), "descriptions": _strings(self.descriptions),
            "symmetry_patterns": _strings(self.technical or self.descriptions),
            "coordinates": _strings(self.coordinates), "q_ref": self.q_ref,
            "q_iso": self.q_iso, "v_iso": self.v_iso, "momentum_iso": self.momentum_iso,
            "kinetic_energy": self.kinetic_energy, "kinetic_energy_cross": self.kinetic_energy_cross,
            "kinetic_energy_total": self.kinetic_energy_total, "dropped_rows": self.dropped,
            "kinetic_energy_integrated": self.integrate(self.kinetic_energy),
        }
        optional = {"tau_iso": self.tau_iso, "power": self.power, "power_base": self.power_base,
                    "kinetic_energy_joints": self.kinetic_energy_joints,
                    "kinetic_energy_base": self.kinetic_energy_base, "t": self.t}
        out.update({k: x for k, x in optional.items() if x is not None})
        if self.dt is not None:
            out["dt"] = np.array(self.dt)
        if self.first_sample:  # a time window's offset in the recording
            out["first_sample"] = np.array(self.first_sample)
        return out


def refuse_ball_joints(robot: Robot) -> None:
    """Raise UnsupportedDescription for a robot with ball joints, naming the first one.

    The analysis reads one angle per joint (``joint_angles``), and a ball joint's rotation is not
    one.
    """
    balls = [j.name for j in robot.joints if j.type == "ball"]
    if balls:
        raise UnsupportedDescription(robot.source, [(
            f'joint "{balls[0]}"', "is a ball joint; the harmonic analysis reads one angle per joint, "
            "so it does not take ball joints yet (identify, check and augment do)")])


def decompose_trajectory(
    group, robot: Robot | str | None = None, q=None, v=None, tau=None, t=None, dt=None, *, drop_nan: bool = False,
    qpos_order: str = "pinocchio", **options,
) -> HarmonicAnalysis:
    """:func:`harmonic_analysis` of arrays, checked by :func:`~morphoid.io.trajectory.trajectory_from_arrays`.

    ``q`` is (N, nq) or (N, nq_js), ``v`` and ``tau`` (N, nv) or (N, nv_js), ``t`` (N,) [s], ``dt``
    [s]; ``options`` go to :func:`harmonic_analysis`. ``robot`` (a Robot, a description,
    or None: the group's own, else the spec's source) must match the spec (:func:`matching_robot`).
    ``qpos_order="mujoco"``: arrays recorded from MuJoCo (base quaternion w x y z, free-joint
    velocity and force's linear part in the world frame), converted as ``augment`` reads them
    (:func:`~morphoid.io.mujoco_state.trajectory_from_mujoco`).
    """
    from morphoid.io.mujoco_state import QPOS_ORDERS, trajectory_from_mujoco

    if qpos_order not in QPOS_ORDERS:
        raise UsageError(f"qpos order {qpos_order!r}: expected one of {', '.join(QPOS_ORDERS)}")
    robot = matching_robot(group, robot)
    refuse_ball_joints(robot)
    trajectory = trajectory_from_arrays(robot, q, v, tau, t, dt, drop_nan=drop_nan)
    if qpos_order == "mujoco":
        trajectory = trajectory_from_mujoco(robot, trajectory)
    return harmonic_analysis(group, robot, trajectory, **options)


def harmonic_analysis(
    group, robot: Robot, trajectory: Trajectory, *,
    basis: IsotypicBasis | None = None, descriptions: tuple[str, ...] | None = None,
    chunk: int = DEFAULT_CHUNK, threads: int | None = None,
    progress: Callable[[int, int], None] | None = None,
) -> HarmonicAnalysis:
    """Project a checked trajectory onto the isotypic subspaces of ``TqQ_js`` and split its energy.

    ``basis`` and ``descriptions`` default to the group's (``describe_modes``); pass the spec's
    saved ones with :func:`saved_basis`. Those character-based descriptions become ``technical``;
    ``descriptions`` say what the branch ends do in the world (:func:`~morphoid.harmonic.readings.world_readings`,
    at :func:`~morphoid.harmonic.readings.reading_posture`). Samples are processed ``chunk`` at a time, on ``threads``
    threads (default: the usable cores) where no RNEA runs, and ``progress(done, total)`` is called
    after each chunk, in order. Raises RobotMismatch (:func:`~morphoid.io.spec.matching_robot`).
    """
    matching_robot(group, robot)
    refuse_ball_joints(robot)
    if geometric := geometric_elements(group):  # the energy split needs M(q) equivariant: never verified
        warnings.warn(geometric_warning(geometric, "splitting the energy by them"), GeometricWarning, stacklevel=2)
    if basis is None or descriptions is None:
        from morphoid.reps.modes import describe_modes

        rep = group.rep("TqQ_js")
        basis = rep.isotypic_decomposition() if basis is None else basis
        descriptions = tuple(m.summary for m in describe_modes(group, rep, basis)) \
            if descriptions is None else tuple(descriptions)
    q_ref, notes = _reference(group, trajectory)
    from morphoid.harmonic.readings import reading_posture, world_readings

    readings = world_readings(group, robot, basis, reading_posture(group, q_ref), tuple(descriptions))
    with _single_threaded_blas():
        analysis = _decompose(group, robot, trajectory, basis, tuple(r.summary for r in readings), q_ref, notes,
                              max(1, int(chunk)), JointSpaceInertia(robot, threads), progress)
    scale = float(np.mean(analysis.kinetic_energy.sum(axis=1))) if analysis.samples else 0.0
    return dataclasses.replace(analysis, technical=tuple(descriptions), readings=readings, energy_scale=scale)


def _decompose(group, robot, trajectory: Trajectory, basis, descriptions, q_ref, notes, chunk, inertia,
               progress) -> HarmonicAnalysis:
    n, d, K = trajectory.samples, robot.n_js, len(basis.subspaces)
    T = np.asarray(basis.T, dtype=float)
    rows = [slice(s.start, s.stop) for s in basis.subspaces]
    base = robot.floating_base and trajectory.v_full
    v0 = robot.v_js_offset()
    periodic = periodic_joints(robot)
    has_tau = trajectory.tau is not None
    with small_pages():
        q_iso, v_iso, p_iso = (np.empty((n, d)) for _ in range(3))
        tau_iso = np.empty((n, d)) if has_tau else None
        ke = np.empty((n, K))
        ke_total, ke_cross = np.empty(n), np.empty(n)
        ke_base = np.empty(n) if base else None
        ke_joints = np.empty(n) if base else None
        power = np.empty((n, K)) if has_tau else None
        power_base = np.empty(n) if base and has_tau and trajectory.tau_full else None
    projectors = np.concatenate([T[r].T @ T[r] for r in rows])  # (K d, d): the stacked P_k
    def decompose_chunk(start: int) -> int:
        s = slice(start, min(start + chunk, n))
        q = full_configuration(robot, trajectory.q[s], trajectory.q_full)
        delta = joint_angles(robot, joint_positions(robot, q, True)) - q_ref
        if np.any(np.abs(delta[:, periodic]) > np.pi):
            delta = np.where(periodic, wrap_angle_upper(delta), delta)  # into (-pi, pi]
        q_iso[s] = delta @ T.T
        v = trajectory.v[s]
        v_js = v[:, v0:] if trajectory.v_full else v
        v_iso[s] = v_js @ T.T
        parts = (projectors @ v_js.T).reshape(K, d, -1)  # v_k = P_k v_js, samples last
        # M_js(q) v_k, and with the base twist v_B also v_B^T M_BB v_B and M_jB v_B
        products, base_energy2, coupling = inertia.apply_with_base(q, parts, v[:, :v0] if base else None)
        ke[s] = 0.5 * (parts * products).sum(axis=1).T
        p_js = products.sum(axis=0)  # samples last
        total = 0.5 * np.einsum("dn,nd->n", p_js, v_js)
        if base:
            ke_joints[s] = total
            ke_base[s] = 0.5 * base_energy2
            total += ke_base[s] + np.einsum("dn,nd->n", coupling, v_js)
            p_js += coupling
        ke_total[s] = total
        ke_cross[s] = total - ke[s].sum(axis=1) - (ke_base[s] if base else 0.0)
        p_iso[s] = p_js.T @ T.T
        if has_tau:
            tau = trajectory.tau[s]
            tau_iso[s] = (tau[:, v0:] if trajectory.tau_full else tau) @ T.T
            work = tau_iso[s] * v_iso[s]
            power[s] = np.stack([work[:, r].sum(axis=1) for r in rows], axis=1)
            if power_base is not None:
                power_base[s] = np.einsum("nd,nd->n", tau[:, :v0], v[:, :v0])
        return s.stop

    starts = range(0, n, chunk)
    # numpy lets the GIL go in each array operation, so chunks overlap on the cores; RNEA's
    # model pool is not shared between threads, so it keeps to one
    workers = inertia.threads if inertia.exact_form and (inertia.base_form or not base) else 1
    with ThreadPoolExecutor(workers) as pool:
        for stop in (pool.map(decompose_chunk, starts) if workers > 1 else map(decompose_chunk, starts)):
            if progress is not None:
                progress(stop, n)
    if has_tau and trajectory.tau_full and robot.floating_base and not base:
        notes.append("tau has base columns but v has none: the base's power is left out")
    return HarmonicAnalysis(
        robot=robot.name, group=group.title, subspaces=tuple(basis.subspaces), descriptions=descriptions,
        T=T, coordinates=tuple(j.name for j in robot.joints), q_ref=q_ref, t=trajectory.t, dt=trajectory.dt,
        q_iso=q_iso, v_iso=v_iso, tau_iso=tau_iso, momentum_iso=p_iso, kinetic_energy=ke,
        kinetic_energy_base=ke_base, kinetic_energy_cross=ke_cross, kinetic_energy_total=ke_total,
        power=power, power_base=power_base, dropped=trajectory.dropped, notes=tuple(notes),
        kinetic_energy_joints=ke_joints, prismatic=tuple(j.name for j in robot.joints if j.type == PRISMATIC),
    )


def _reference(group, trajectory: Trajectory) -> tuple[np.ndarray, list[str]]:
    """``q*`` (one value per joint) and the trajectory's notes, plus one if no ``q*`` exists."""
    notes = list(trajectory.notes)
    try:
        return joint_fixed_point(group), notes
    except ExportError as e:
        notes.append(f"no symmetric reference configuration ({e}); q is projected about q = 0")
        return np.zeros(len(group.robot.joints)), notes


def saved_basis(arrays: dict[str, np.ndarray]) -> tuple[IsotypicBasis, tuple[str, ...]]:
    """The ``TqQ_js`` basis and descriptions stored in a spec's NPZ (morphoid.io.artifacts)."""
    T = np.asarray(arrays["T_TqQ_js"], dtype=float)
    dims = [int(x) for x in arrays["dims_TqQ_js"]]
    multiplicities = [int(x) for x in arrays["multiplicities_TqQ_js"]]
    starts = np.cumsum([0, *dims])
    subspaces = tuple(
        IsotypicSubspace(index=k, irrep=str(irrep), irrep_dim=dim // m, multiplicity=m, dim=dim, kind=str(kind),
                         start=int(starts[k]), stop=int(starts[k + 1]))
        for k, (irrep, kind, dim, m) in enumerate(zip(arrays["irreps_TqQ_js"], arrays["kinds_TqQ_js"], dims,
                                                      multiplicities))
    )
    return IsotypicBasis(T, subspaces, np.asarray(dims)), tuple(str(x) for x in arrays["descriptions_TqQ_js"])


def _single_threaded_blas():
    """BLAS on one thread while decomposing (a no-op without threadpoolctl).

    The matrices here are thin (n x 12): OpenBLAS splits them over every core and its workers
    then spin between calls, which takes the second core from pinocchio and numpy (5x slower
    on two cores).
    """
    try:
        from threadpoolctl import threadpool_limits
    except ImportError:
        return contextlib.nullcontext()
    return threadpool_limits(1, user_api="blas")


@contextlib.contextmanager
def small_pages():
    """Allocate without numpy's ``madvise(MADV_HUGEPAGE)`` (a no-op where numpy lacks the switch).

    The switch is numpy's, for the whole process, so use it around one step at a time (reading
    a recording, allocating the outputs). The outputs are written once, chunk after chunk; where
    the kernel compacts memory on a huge-page fault (transparent_hugepage/defrag = madvise) the
    first touch of every 2 MiB stalls, which cost 0.9 s of 3.4 s on 1e6 samples with full state,
    and huge pages buy a stream nothing; reading that recording's 381 MiB NPZ took 1.2-1.6 s
    with them, 0.5-0.75 s without.
    """
    core = getattr(np, "_core", None) or getattr(np, "core", None)  # numpy 2, numpy 1
    switch = getattr(getattr(core, "multiarray", None), "_set_madvise_hugepage", None)
    if switch is None:
        yield
        return
    previous = switch(False)
    try:
        yield
    finally:
        switch(previous)


def _share(part: float, total: float) -> float | None:
    return float(part / total) if total > 0 else None


def _strings(values) -> np.ndarray:
    values = [str(x) for x in values]
    return np.array(values, dtype=f"<U{max([1, *(len(x) for x in values)])}")
