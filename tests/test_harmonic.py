"""Dynamics' Harmonic Analysis (``morphoid.harmonic.decompose``) checked against pinocchio and the group action.

Oracles: pinocchio's ``crba`` and ``computeKineticEnergy`` at each sample (never the code's own
output), trajectories built from the group action ``rho(g)`` itself, and Solo12 gaits built from
foot velocities through pinocchio's leg Jacobians.

What is true, and asserted: with ``v_k = P_k v`` the parts ``1/2 v_k^T M(q) v_k`` plus the cross
terms ``v_k^T M(q) v_l`` (k != l) add up to ``1/2 v^T M v`` at every q. A velocity inside one
subspace has ``v_l = 0`` for every other l, so all of its energy is in that subspace whatever
M(q) is; the cross terms of a *mixed* velocity vanish only where ``M(q)`` commutes with every
``rho(g)``, which holds (``M(g.q) = rho(g) M(q) rho(g)^T``) where q is fixed by the group, and then
by Schur's lemma ``M`` is block diagonal in the isotypic basis.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pinocchio as pin
import pytest
from markers import slow_after
from urdf_factory import _joint, _link, box_inertia, slider_pair, star

import morphoid
from morphoid.errors import DataError, RobotMismatch
from morphoid.harmonic.decompose import decompose_trajectory, saved_basis
from morphoid.harmonic.inertia import JointSpaceInertia, coupled_blocks
from morphoid.io.spec import matching_robot
from morphoid.io.trajectory import trajectory_from_arrays
from morphoid.reps.fixed_point import joint_fixed_point

SHARE_MIN = 0.9999  # the acceptance: at least 99.99% of the kinetic energy in the subspace
SUM_RTOL = 1e-9  # parts + cross terms vs the total, relative
ORACLE_RTOL = 1e-9  # against pin.computeKineticEnergy, relative
EXACT = 1e-12  # relative, for what is exact up to rounding
ROBOTS = ("solo12", "bolt", "anymal", "star3")


@pytest.fixture(scope="module")
def groups(tmp_path_factory, solo12_group, identified):
    path = tmp_path_factory.mktemp("urdf") / "star3.urdf"
    path.write_text(star(3, chiral=0.02))
    out = {"solo12": solo12_group, "star3": morphoid.identify(path)}
    for name in ("bolt", "anymal"):
        out[name] = identified(name)
    return out


def _kinetic_energy(robot, q, v) -> np.ndarray:
    data = robot.model.createData()
    return np.array([pin.computeKineticEnergy(robot.model, data, qs, vs) for qs, vs in zip(q, v)])


def _random_full(robot, n, rng, spread=2.0):
    q = np.tile(robot.neutral(), (n, 1))
    q[:, robot.q_js_offset():] = rng.uniform(-spread, spread, (n, robot.nq_js))
    if robot.floating_base:
        q[:, :3] = rng.normal(size=(n, 3))
        quaternion = rng.normal(size=(n, 4))
        q[:, 3:7] = quaternion / np.linalg.norm(quaternion, axis=1, keepdims=True)
    return q, rng.normal(size=(n, robot.model.nv))


def _basis(group):
    rep = group.rep("TqQ_js")
    return rep, rep.isotypic_decomposition()


def _about_reference(group, displacement):
    """Joint positions q* + displacement: the group acts on the displacement by TqQ_js."""
    return joint_fixed_point(group) + displacement


# ----------------------------------------------------------------------------- the mass matrix
@pytest.mark.parametrize("name", slow_after(["solo12", "anymal"]))
def test_joint_space_block_of_the_mass_matrix_ignores_the_base_pose(groups, name):
    """M_js (joints x joints) is the same at any base pose, so a joint-space q suffices for it.

    With pinocchio's free-flyer velocity (the base twist in the base frame) the base rows do not
    depend on the base pose either; M depends on the joint positions alone.
    """
    robot = groups[name].pinocchio_robot
    rng = np.random.default_rng(0)
    data = robot.model.createData()
    q = _random_full(robot, 2, rng)[0]
    q[1, 7:] = q[0, 7:]
    M = [pin.crba(robot.model, data, qs).copy() for qs in q]
    scale = np.abs(M[0]).max()
    assert np.abs(M[0][6:, 6:] - M[1][6:, 6:]).max() < EXACT * scale
    assert np.abs(M[0] - M[1]).max() < EXACT * scale
    q[1, 7:] += 0.1
    assert np.abs(pin.crba(robot.model, data, q[1])[6:, 6:] - M[0][6:, 6:]).max() > 1e-6 * scale


@pytest.mark.parametrize("name", [*ROBOTS, "ur5"])
def test_batched_mass_matrix_equals_crba(groups, name):
    """Both evaluations (trigonometric form and batched RNEA) give crba's M_js a."""
    robot = groups[name].pinocchio_robot if name in groups else morphoid.load_robot(name)
    rng = np.random.default_rng(1)
    q, _ = _random_full(robot, 40, rng, spread=np.pi)
    vectors = rng.normal(size=(3, robot.n_js, 40))
    data = robot.model.createData()
    v0 = robot.v_js_offset()
    expected = np.empty_like(vectors)
    for s, qs in enumerate(q):
        M = pin.crba(robot.model, data, qs)
        M = (np.triu(M) + np.triu(M, 1).T)[v0:, v0:]
        expected[:, :, s] = (M @ vectors[:, :, s].T).T
    inertia = JointSpaceInertia(robot)
    assert inertia.exact_form == (name != "ur5")  # ur5's one chain of 6 joints: 5^5 functions, RNEA
    assert inertia.base_form == robot.floating_base
    scale = np.abs(expected).max()
    assert np.abs(inertia.apply(q, vectors) - expected).max() < EXACT * scale
    rnea = JointSpaceInertia(robot)
    rnea.exact_form = False
    assert np.abs(rnea.apply(q, vectors) - expected).max() < EXACT * scale


@pytest.mark.parametrize("name", ROBOTS)
def test_full_mass_matrix_form_equals_crba(groups, name):
    """The base rows too: M_BB and M_Bj in the trigonometric form (no RNEA) are crba's, at any base pose.

    Also what the decomposition takes from them, v_B^T M_BB v_B and M_jB v_B, by both paths.
    """
    robot = groups[name].pinocchio_robot
    rng = np.random.default_rng(3)
    n = 40
    q, v = _random_full(robot, n, rng, spread=np.pi)
    data = robot.model.createData()
    expected = np.array([np.triu(M) + np.triu(M, 1).T for M in (pin.crba(robot.model, data, qs).copy() for qs in q)])
    inertia = JointSpaceInertia(robot)
    assert inertia.exact_form and inertia.base_form
    scale = np.abs(expected).max()
    assert np.abs(inertia.mass_matrix(q) - expected).max() < EXACT * scale
    v_base = v[:, :6]
    energy2 = np.einsum("na,nab,nb->n", v_base, expected[:, :6, :6], v_base)
    coupling = np.einsum("nja,na->jn", expected[:, 6:, :6], v_base)
    none = np.zeros((0, robot.n_js, n))
    for base_form in (True, False):
        inertia.base_form = base_form
        _, energy2_form, coupling_form = inertia.apply_with_base(q, none, v_base)
        assert np.abs(energy2_form - energy2).max() < EXACT * np.abs(energy2).max()
        assert np.abs(coupling_form - coupling).max() < EXACT * np.abs(coupling).max()


def _chain() -> str:
    """Base, then hip (revolute z) -> slide (prismatic x) -> wheel (continuous y): every joint kind below a root."""
    s = '<robot name="chain">\n' + _link("base", 2.0, (0, 0, 0), box_inertia(2.0, 0.3, 0.2, 0.1))
    s += _joint("hip", "revolute", "base", "a", (0.1, 0, 0), axis=(0, 0, 1))
    s += _link("a", 0.5, (0.05, 0.01, 0), box_inertia(0.5, 0.1, 0.04, 0.04))
    s += _joint("slide", "prismatic", "a", "b", (0.1, 0, 0), axis=(1, 0, 0), limit=(0.0, 0.3))
    s += _link("b", 0.3, (0.02, 0, 0.01), box_inertia(0.3, 0.1, 0.03, 0.03))
    s += _joint("wheel", "continuous", "b", "c", (0.1, 0, 0), axis=(0, 1, 0))
    return s + _link("c", 0.2, (0.01, 0.0, 0.02), box_inertia(0.2, 0.1, 0.02, 0.1)) + "</robot>\n"


@pytest.mark.parametrize("text", [slider_pair(), _chain()], ids=["slider_pair", "chain"])
def test_trigonometric_form_with_prismatic_and_continuous_joints(tmp_path, text):
    path = tmp_path / "robot.urdf"
    path.write_text(text)
    robot = morphoid.load_robot(path)
    inertia = JointSpaceInertia(robot)
    assert inertia.exact_form
    rng = np.random.default_rng(12)
    q = np.array([pin.randomConfiguration(robot.model, -np.ones(robot.model.nq), np.ones(robot.model.nq))
                  for _ in range(30)])
    vectors = rng.normal(size=(2, robot.n_js, 30))
    data = robot.model.createData()
    for s, qs in enumerate(q):
        M = pin.crba(robot.model, data, qs)
        M = (np.triu(M) + np.triu(M, 1).T)[6:, 6:]
        assert np.abs(inertia.apply(q[s:s + 1], vectors[:, :, s:s + 1])[:, :, 0] - vectors[:, :, s] @ M).max() \
            < EXACT * np.abs(M).max() * np.abs(vectors).max()


def test_continuous_joints_are_given_as_cos_sin(tmp_path):
    path = tmp_path / "sliders.urdf"
    path.write_text(slider_pair())
    group = morphoid.identify(path)
    robot = group.pinocchio_robot
    rng = np.random.default_rng(13)
    q, v = _random_full(robot, 50, rng, spread=0.1)
    for j in robot.joints:
        if j.type == "continuous":
            angle = rng.uniform(-np.pi, np.pi, 50)
            q[:, j.idx_q], q[:, j.idx_q + 1] = np.cos(angle), np.sin(angle)
    assert robot.nq_js == 6 and robot.n_js == 4
    analysis = decompose_trajectory(group, robot, q[:, 7:], v[:, 6:])
    full = np.concatenate([np.zeros((50, 6)), v[:, 6:]], axis=1)
    q_base_identity = np.concatenate([np.tile(robot.neutral()[:7], (50, 1)), q[:, 7:]], axis=1)
    total = _kinetic_energy(robot, q_base_identity, full)
    assert np.abs(analysis.kinetic_energy_total - total).max() < ORACLE_RTOL * total.max()
    assert analysis.q_iso.shape == (50, 4)  # one angle per continuous joint
    assert np.abs(analysis.q_iso).max() <= np.pi * np.sqrt(4) + EXACT


def test_legs_are_independent_blocks(groups):
    robot = groups["solo12"].pinocchio_robot
    assert coupled_blocks(robot) == [(0, 1, 2), (3, 4, 5), (6, 7, 8), (9, 10, 11)]


# ----------------------------------------------------------------------------- energies add up
@pytest.mark.parametrize("name", ROBOTS)
@pytest.mark.parametrize("base_velocity", [True, False])
def test_parts_add_up_to_pinocchios_kinetic_energy(groups, name, base_velocity):
    """Every part against computeKineticEnergy, and parts + cross terms = 1/2 v^T M v."""
    group = groups[name]
    robot = group.pinocchio_robot
    rng = np.random.default_rng(2)
    q, v = _random_full(robot, 300, rng)
    v0 = robot.v_js_offset()
    given = v if base_velocity else v[:, v0:]
    analysis = decompose_trajectory(group, robot, q, given, chunk=64)
    full = v if base_velocity else np.concatenate([np.zeros((len(v), v0)), v[:, v0:]], axis=1)
    total = _kinetic_energy(robot, q, full)
    assert np.abs(analysis.kinetic_energy_total - total).max() < ORACLE_RTOL * total.max()
    _, basis = _basis(group)
    for k in range(len(basis.subspaces)):
        v_k = np.zeros_like(v)
        v_k[:, v0:] = v[:, v0:] @ basis.projector(k)
        expected = _kinetic_energy(robot, q, v_k)
        assert np.abs(analysis.kinetic_energy[:, k] - expected).max() < ORACLE_RTOL * expected.max()
    parts = analysis.kinetic_energy.sum(axis=1) + analysis.kinetic_energy_cross
    if base_velocity:
        v_base = np.concatenate([v[:, :v0], np.zeros((len(v), robot.n_js))], axis=1)
        expected = _kinetic_energy(robot, q, v_base)
        assert np.abs(analysis.kinetic_energy_base - expected).max() < ORACLE_RTOL * expected.max()
        parts += analysis.kinetic_energy_base
    else:
        assert analysis.kinetic_energy_base is None
    assert np.abs(parts - analysis.kinetic_energy_total).max() < SUM_RTOL * total.max()
    summary = analysis.summary()
    shares = [s["kinetic_energy_share"] for s in summary["subspaces"]] + [summary["cross_terms"]["kinetic_energy_share"]]
    shares += [summary["floating_base"]["kinetic_energy_share"]] if base_velocity else []
    assert abs(sum(shares) - 1.0) < SUM_RTOL


def test_momentum_and_power_per_subspace(groups):
    """p = M v projected with T (eq. decom_momentum_into_iso_comp); work splits exactly (eq. decom_work)."""
    group = groups["solo12"]
    robot = group.pinocchio_robot
    rng = np.random.default_rng(3)
    q, v = _random_full(robot, 50, rng)
    tau = rng.normal(size=(50, robot.model.nv))
    analysis = decompose_trajectory(group, robot, q, v, tau, dt=0.01)
    _, basis = _basis(group)
    data = robot.model.createData()
    for s in range(50):
        M = pin.crba(robot.model, data, q[s])
        p = (np.triu(M) + np.triu(M, 1).T) @ v[s]
        assert np.abs(analysis.momentum_iso[s] - basis.T @ p[6:]).max() < EXACT * np.abs(p).max()
    joint_work = np.einsum("nd,nd->n", tau[:, 6:], v[:, 6:])
    assert np.abs(analysis.power.sum(axis=1) - joint_work).max() < EXACT * np.abs(joint_work).max()
    assert np.allclose(analysis.power_base, np.einsum("nd,nd->n", tau[:, :6], v[:, :6]), rtol=0, atol=1e-12)
    for k in range(len(basis.subspaces)):
        P = basis.projector(k)
        expected = np.einsum("nd,nd->n", tau[:, 6:] @ P, v[:, 6:] @ P)
        assert np.allclose(analysis.power[:, k], expected, rtol=0, atol=1e-12)
        assert np.allclose(analysis.projection("v", k), v[:, 6:] @ P, rtol=0, atol=1e-12)


def test_q_is_projected_about_the_symmetric_reference(groups):
    """q = q* + T_k^T z: subspace k's coordinates are z, the others 0, also after a 2 pi turn."""
    group = groups["solo12"]
    robot = group.pinocchio_robot
    _, basis = _basis(group)
    rng = np.random.default_rng(4)
    s = basis.subspaces[2]
    z = rng.uniform(-0.5, 0.5, (20, s.dim))
    q = _about_reference(group, z @ basis.rows(2))
    q[:, 4] += 2 * np.pi
    analysis = decompose_trajectory(group, robot, q, np.zeros_like(q))
    assert np.abs(analysis.q_iso[:, s.start:s.stop] - z).max() < EXACT
    assert np.abs(np.delete(analysis.q_iso, np.s_[s.start:s.stop], axis=1)).max() < EXACT
    assert analysis.summary()["subspaces"][0]["kinetic_energy_share"] is None  # no motion, no share


# ----------------------------------------------------------------------------- synthetic gaits
def _oscillation(n_samples, dim, rng, periods=3.0):
    """(t, displacement, velocity) of random sinusoids: the velocity is the displacement's derivative."""
    t = np.linspace(0.0, periods, n_samples)
    amplitude, phase = rng.uniform(0.05, 0.3, dim), rng.uniform(0, 2 * np.pi, dim)
    omega = 2 * np.pi * rng.uniform(0.5, 2.0, dim)
    return t, amplitude * np.sin(omega * t[:, None] + phase), amplitude * omega * np.cos(omega * t[:, None] + phase)


@pytest.mark.parametrize("name", ROBOTS)
def test_invariant_pronk_is_in_the_trivial_subspace(groups, name):
    """v = (1/|G|) sum_g rho(g) w and q = q* + (1/|G|) sum_g rho(g) d: fixed by every element.

    Solo12's up/down reflection negates every joint velocity, so its TqQ_js has no trivial
    subspace and the only invariant velocity is 0; its pronk is invariant under the upright
    elements (those keeping e_z) and lands in "all legs synchronized".
    """
    group = groups[name]
    rep, basis = _basis(group)
    upright = [g for g, e in enumerate(group.elements) if np.allclose(np.asarray(e.R)[:, 2], [0, 0, 1])]
    everything = list(range(group.order))
    average = rep.matrices[everything].mean(axis=0)
    if name == "solo12":
        assert np.abs(average).max() < EXACT
        average = rep.matrices[upright].mean(axis=0)
    t, displacement, velocity = _oscillation(400, robot_js(group), np.random.default_rng(5))
    q = _about_reference(group, displacement @ average.T)
    summary = decompose_trajectory(group, group.pinocchio_robot, q, velocity @ average.T, t=t).summary()
    if name == "solo12":
        pronk = next(s for s in summary["subspaces"] if s["symmetry_pattern"] == "all legs synchronized")
    else:
        pronk = next(s for s in summary["subspaces"] if s["irrep"] == group.irreps[0].name)  # trivial first
        fixed = np.array([rep.act(g, displacement @ average.T) for g in everything])
        assert np.abs(fixed - displacement @ average.T).max() < EXACT  # every element fixes q - q*
    assert pronk["kinetic_energy_share"] >= SHARE_MIN


def robot_js(group) -> int:
    return len(group.robot.joints)


@pytest.mark.parametrize("name", ROBOTS)
def test_motion_inside_one_subspace_stays_there(groups, name):
    """v = P_k w with q = q* + P_k d (d' = w): every other v_l is 0, so KE_k is all of the energy.

    This holds at any M(q), since the cross terms v_k^T M v_l vanish with v_l; q moves in the same
    subspace, so the trajectory is a consistent motion of the robot.
    """
    group = groups[name]
    _, basis = _basis(group)
    rng = np.random.default_rng(6)
    for k in range(len(basis.subspaces)):
        P = basis.projector(k)
        t, displacement, velocity = _oscillation(300, robot_js(group), rng)
        analysis = decompose_trajectory(group, group.pinocchio_robot, _about_reference(group, displacement @ P),
                                        velocity @ P, t=t)
        summary = analysis.summary()
        assert summary["subspaces"][k]["kinetic_energy_share"] >= SHARE_MIN
        assert abs(summary["cross_terms"]["kinetic_energy_share"]) < 1 - SHARE_MIN


@pytest.mark.parametrize("name", ROBOTS)
def test_cross_terms_vanish_where_the_group_fixes_q(groups, name):
    """A velocity mixing every subspace: no cross terms at q = q* (fixed by G), some elsewhere.

    star3 is exactly symmetric by construction; the bundled robots only approximately (their
    elements pass within the spec's tol), so their cross terms at q* are bounded by it.
    """
    group = groups[name]
    robot = group.pinocchio_robot
    rng = np.random.default_rng(7)
    v = rng.normal(size=(100, robot.n_js))
    at_reference = decompose_trajectory(group, robot, np.tile(_about_reference(group, 0.0), (100, 1)), v)
    exact = all(e.status == "exact" for e in group.elements)
    bound = EXACT * 1e3 if exact else group.tol
    ratio = np.abs(at_reference.kinetic_energy_cross).max() / at_reference.kinetic_energy_total.min()
    assert ratio < bound
    q = _about_reference(group, rng.uniform(-1, 1, (100, robot.n_js)))
    elsewhere = decompose_trajectory(group, robot, q, v)
    assert np.abs(elsewhere.kinetic_energy_cross).max() > 1e-6 * elsewhere.kinetic_energy_total.max()


# Solo12 gaits. The stance (hips at 0, front HFE/KFE at 0.8/-1.6, hind at -0.8/1.6) is fixed by the
# upright elements s_xz (left <-> right), s_yz (front <-> hind) and r180_z (diagonal), so each leg's
# foot Jacobian J_b = R_g J_FL S_g there. Delays are fractions of the period, legs FL, FR, HL, HR.
GAITS = {
    "pronk": ((0.0, 0.0, 0.0, 0.0), "all legs synchronized"),
    "trot": ((0.0, 0.5, 0.5, 0.0), "diagonal legs synchronized"),
    "pace": ((0.0, 0.5, 0.0, 0.5), "front and back legs synchronized"),
    "bound": ((0.0, 0.0, 0.5, 0.5), "left and right legs synchronized"),
}
LEGS = ("FL", "FR", "HL", "HR")
MIRROR = {"FL": np.eye(3), "FR": np.diag([1.0, -1.0, 1.0]), "HL": np.diag([-1.0, 1.0, 1.0]),
          "HR": np.diag([-1.0, -1.0, 1.0])}  # R_g carrying FL onto the leg
CARRIER = {"FR": "s_xz", "HL": "s_yz", "HR": "r180_z"}


@pytest.fixture(scope="module")
def solo_stance(groups):
    robot = groups["solo12"].pinocchio_robot
    model, data = robot.model, robot.model.createData()
    names = [j.name for j in robot.joints]
    q = robot.neutral()
    for leg in LEGS:
        hfe, kfe = (0.8, -1.6) if leg[0] == "F" else (-0.8, 1.6)
        for joint, x in zip(("HAA", "HFE", "KFE"), (0.0, hfe, kfe)):
            q[robot.joints[names.index(f"{leg}_{joint}")].idx_q] = x
    pin.computeJointJacobians(model, data, q)
    pin.updateFramePlacements(model, data)
    feet, jacobians = {}, {}
    for leg in LEGS:
        frame = model.getFrameId(f"{leg}_FOOT")
        columns = [names.index(f"{leg}_{j}") for j in ("HAA", "HFE", "KFE")]
        feet[leg] = data.oMf[frame].translation.copy()
        full = pin.getFrameJacobian(model, data, frame, pin.LOCAL_WORLD_ALIGNED)
        jacobians[leg] = (full[:3, [6 + c for c in columns]], columns)
    for leg in LEGS:  # the stance is symmetric: the feet are mirror images (forward kinematics)
        assert np.abs(MIRROR[leg] @ feet["FL"] - feet[leg]).max() < EXACT
    return q, jacobians


def _gait(stance, delays, foot_velocity, mirrored):
    """Joint velocities: leg b's foot does FL's foot velocity, delayed, mirrored by R_g or copied."""
    q, jacobians = stance
    t = np.linspace(0.0, 2.0, 401)
    v = np.zeros((len(t), 12))
    for leg, delay in zip(LEGS, delays):
        velocity = foot_velocity(t + delay) @ (MIRROR[leg].T if mirrored else np.eye(3))
        J, columns = jacobians[leg]
        v[:, columns] = np.linalg.solve(J, velocity.T).T
    return t, np.tile(q[7:], (len(t), 1)), v


def _foot(amplitude):
    w = 2 * np.pi  # one period per second: a delay of 0.5 is half a period, i.e. a sign change
    return lambda t: np.stack([amplitude[0] * w * np.cos(w * t), amplitude[1] * w * np.cos(w * t + 0.4),
                               amplitude[2] * w * np.sin(w * t)], axis=1)


def _predicted(group, characters: dict[str, float]) -> str:
    """The subspace whose irrep has the given characters on the upright elements, by description."""
    rep, basis = _basis(group)
    from morphoid.reps.modes import describe_modes

    descriptions = [m.summary for m in describe_modes(group, rep, basis)]
    irreps = {i.name: i for i in group.irreps}
    matches = [descriptions[k] for k, s in enumerate(basis.subspaces)
               if all(abs(irreps[s.irrep].character[group.names.index(g)] - c) < EXACT for g, c in characters.items())]
    assert len(matches) == 1
    return matches[0]


@pytest.mark.parametrize("gait", GAITS)
def test_solo12_gaits_land_in_the_subspace_their_symmetry_predicts(groups, solo_stance, gait):
    """Leg b does the mirror image (under the element g carrying FL onto b) of FL's foot motion, delayed.

    Such a gait has the spatio-temporal symmetry v(t + delay_b) = rho(g) v(t), so its velocity
    lies where chi(g) = cos(2 pi delay_b): trot (diagonal pairs together, left and right half a
    period apart) in "diagonal legs synchronized", pace (the legs of a side together) in "front
    and back legs synchronized", bound (front pair, then hind pair) in "left and right legs
    synchronized", pronk in "all legs synchronized".
    """
    group = groups["solo12"]
    delays, words = GAITS[gait]
    t, q, v = _gait(solo_stance, delays, _foot((0.05, 0.02, 0.03)), mirrored=True)
    summary = decompose_trajectory(group, group.pinocchio_robot, q, v, t=t).summary()
    best = max(summary["subspaces"], key=lambda s: s["kinetic_energy_share"])
    predicted = _predicted(group, {CARRIER[leg]: np.cos(2 * np.pi * d) for leg, d in zip(LEGS[1:], delays[1:])})
    assert best["symmetry_pattern"] == words == predicted
    assert best["kinetic_energy_share"] >= SHARE_MIN


@pytest.mark.parametrize("gait", GAITS)
def test_solo12_gaits_copied_in_the_world_split_swing_and_lift(groups, solo_stance, gait):
    """Leg b does the *same* foot motion as FL (not its mirror image), as real gaits do.

    A mirror flips the foot's x (swing) under front <-> hind and keeps z (lift), so the swing and
    the lift of one gait land in two subspaces, chi(g) = cos(2 pi delay_b) e_x.R_g e_x and
    e_z.R_g e_z: a world-frame trot swings in "front and back legs synchronized" and lifts in
    "diagonal legs synchronized" (the paper's Mini Cheetah trots in two subspaces as well).
    """
    group = groups["solo12"]
    delays, _ = GAITS[gait]
    parts = {}
    for axis, amplitude in (("swing", (0.05, 0.0, 0.0)), ("lift", (0.0, 0.0, 0.03))):
        e = np.eye(3)[0 if axis == "swing" else 2]
        characters = {CARRIER[leg]: np.cos(2 * np.pi * d) * e @ MIRROR[leg] @ e
                      for leg, d in zip(LEGS[1:], delays[1:])}
        parts[axis] = _predicted(group, characters)
        t, q, v = _gait(solo_stance, delays, _foot(amplitude), mirrored=False)
        summary = decompose_trajectory(group, group.pinocchio_robot, q, v, t=t).summary()
        assert max(summary["subspaces"], key=lambda s: s["kinetic_energy_share"])["symmetry_pattern"] == parts[axis]
        assert max(s["kinetic_energy_share"] for s in summary["subspaces"]) >= SHARE_MIN
    t, q, v = _gait(solo_stance, delays, _foot((0.05, 0.0, 0.03)), mirrored=False)
    shares = {s["symmetry_pattern"]: s["kinetic_energy_share"] for s in
              decompose_trajectory(group, group.pinocchio_robot, q, v, t=t).summary()["subspaces"]}
    assert parts["swing"] != parts["lift"]
    assert shares[parts["swing"]] + shares[parts["lift"]] >= SHARE_MIN
    assert min(shares[parts["swing"]], shares[parts["lift"]]) > 0.01
    if gait == "trot":
        assert parts == {"swing": "front and back legs synchronized", "lift": "diagonal legs synchronized"}


# ----------------------------------------------------------------------------- input and plumbing
def test_chunks_threads_and_progress_do_not_change_the_result(groups):
    group = groups["bolt"]
    robot = group.pinocchio_robot
    q, v = _random_full(robot, 101, np.random.default_rng(8))
    calls = []
    one = decompose_trajectory(group, robot, q, v, chunk=10, threads=3,
                               progress=lambda done, total: calls.append((done, total)))
    others = [decompose_trajectory(group, robot, q, v), decompose_trajectory(group, robot, q, v, chunk=10, threads=1)]
    assert calls == [(min(k * 10, 101), 101) for k in range(1, 12)]  # in order, though chunks run on 3 threads
    for other in others:
        for key, x in one.arrays().items():
            if x.dtype.kind == "f":
                assert np.allclose(x, other.arrays()[key], rtol=1e-13, atol=1e-15), key


def test_time_integration(groups):
    group = groups["bolt"]
    robot = group.pinocchio_robot
    q, v = _random_full(robot, 30, np.random.default_rng(9))
    t = np.cumsum(np.random.default_rng(10).uniform(0.01, 0.02, 30))
    with_t = decompose_trajectory(group, robot, q, v, t=t)
    assert np.isclose(with_t.summary()["total_kinetic_energy"], np.trapezoid(with_t.kinetic_energy_total, t))
    with_dt = decompose_trajectory(group, robot, q, v, dt=0.5)
    assert np.isclose(with_dt.summary()["total_kinetic_energy"], 0.5 * with_dt.kinetic_energy_total.sum())
    plain = decompose_trajectory(group, robot, q, v)
    assert plain.integration == "sum" and np.isclose(plain.summary()["total_kinetic_energy"],
                                                     plain.kinetic_energy_total.sum())


def test_velocity_derived_from_q_when_only_time_is_given(groups):
    group = groups["solo12"]
    robot = group.pinocchio_robot
    t = np.linspace(0, 1, 2001)
    q = joint_fixed_point(group) + 0.3 * np.sin(2 * np.pi * t)[:, None]
    trajectory = trajectory_from_arrays(robot, q, t=t)
    assert np.abs(trajectory.v[1:-1] - 0.6 * np.pi * np.cos(2 * np.pi * t[1:-1])[:, None]).max() < 1e-4
    assert "derived from q" in trajectory.notes[0]


@pytest.mark.parametrize("arrays, message", [
    (dict(q=np.zeros((5, 11))), "'q' has 11 columns; solo12 takes (T, 19): base position xyz, quaternion xyzw"),
    (dict(q=np.zeros((5, 12)), v=np.zeros((5, 7))), ", or (T, 12): the joints alone"),
    (dict(q=np.zeros((5, 12)), v=np.zeros((4, 12))), "'v' has 4 samples but 'q' has 5"),
    (dict(q=np.zeros((5, 12))), "no velocities 'v' and no time stamps"),
    (dict(q=np.zeros((5, 19)), v=np.zeros((5, 18))), "not of unit norm in 5 row(s)"),
    (dict(q=np.zeros((3, 12)), v=np.zeros((3, 12)), t=np.array([0.0, 0.2, 0.1])), "not strictly increasing"),
    (dict(q=np.zeros((3, 12)), v=np.zeros((3, 12)), dt=-1.0), "must be one positive time step"),
])
def test_bad_trajectories_say_what_was_expected(groups, arrays, message):
    with pytest.raises(DataError) as error:
        trajectory_from_arrays(groups["solo12"].pinocchio_robot, **arrays)
    assert message in str(error.value)


def test_nan_rows_refused_or_dropped(groups):
    robot = groups["solo12"].pinocchio_robot
    q, v = np.zeros((10, 12)), np.zeros((10, 12))
    q[3, 0], v[7, 2] = np.nan, np.inf
    with pytest.raises(DataError, match=r"'q' has 1 row\(s\) with NaN or inf \(first: 3\)"):
        trajectory_from_arrays(robot, q, v)
    trajectory = trajectory_from_arrays(robot, q, v, drop_nan=True)
    assert trajectory.samples == 8 and trajectory.dropped.tolist() == [3, 7]
    assert "dropped 2 row(s)" in trajectory.notes[0]


def test_spec_of_another_robot_is_refused(groups):
    with pytest.raises(RobotMismatch, match="the spec of bolt has 6"):
        matching_robot(groups["bolt"], groups["solo12"].pinocchio_robot)
    edited = dataclasses.replace(groups["solo12"].pinocchio_robot, sha256="0" * 64)
    with pytest.raises(RobotMismatch, match="URDF sha256 000000000000... differs"):
        decompose_trajectory(groups["solo12"], edited, np.zeros((2, 12)), np.zeros((2, 12)))
    bolted = morphoid.load_robot("solo12", fixed_base=True)  # same joints and URDF, base welded
    with pytest.raises(RobotMismatch, match="a fixed-base robot, the spec of solo12 records a floating base"):
        matching_robot(groups["solo12"], bolted)
    assert matching_robot(groups["solo12"]) is groups["solo12"].pinocchio_robot
    assert matching_robot(groups["solo12"], "solo12").sha256 == groups["solo12"].robot.sha256


def test_saved_basis_is_the_groups_basis():
    from pathlib import Path

    from morphoid.io.artifacts import load_artifacts

    spec = Path(__file__).resolve().parents[1] / "robot_specs" / "solo12.symmetry.yaml"
    basis, descriptions = saved_basis(load_artifacts(spec))
    group = morphoid.SymmetryGroup.load(spec)
    _, fresh = _basis(group)
    assert np.abs(basis.T - fresh.T).max() < EXACT
    assert [(s.irrep, s.start, s.stop, s.multiplicity) for s in basis.subspaces] == \
        [(s.irrep, s.start, s.stop, s.multiplicity) for s in fresh.subspaces]
    assert descriptions[0] == "diagonal legs synchronized"


def test_energy_plot_is_labelled_with_the_modes(groups, tmp_path):
    pytest.importorskip("matplotlib")
    from morphoid.harmonic.plot import energy_figure, write_energy_plot

    group = groups["solo12"]
    robot = group.pinocchio_robot
    q, v = _random_full(robot, 3000, np.random.default_rng(11))
    analysis = decompose_trajectory(group, robot, q, v, dt=0.01)
    figure = energy_figure(analysis)
    rows, bars = figure.axes[:-2], figure.axes[-1]  # the energy rows, the share row, the bars
    assert len(rows) == len(analysis.subspaces) + 1  # one row per subspace, and the base
    titles = [ax.get_title(loc="left") for ax in rows]
    for k, description in enumerate(analysis.descriptions):
        assert titles[k].startswith(f"{k}: ") and description[:40] in titles[k]
    assert "floating base" in titles[-1]
    assert all(ax.get_shared_x_axes().joined(rows[0], ax) for ax in rows)  # a common time axis
    for k, ax in enumerate(rows[:-1]):  # absolute energy [J]: the binned means of KE_k, not shares
        y = ax.lines[0].get_ydata()
        assert abs(np.mean(y) - np.mean(analysis.kinetic_energy[:, k])) <= 1e-9 * np.mean(analysis.kinetic_energy[:, k])
    assert len(bars.patches) == len(analysis.subspaces) + 2  # subspaces, base, cross terms
    assert "J·s" in bars.get_xlabel()
    path = write_energy_plot(analysis, tmp_path / "energy.png")
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
