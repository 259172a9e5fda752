"""Subspaces named by what the feet do in the world (``morphoid.harmonic.readings``).

Oracles, both from pinocchio and independent of the module: (1) gaits built from the feet's
world motion (every foot does the same world-frame velocity, delayed by its phase), turned into
joint velocities through pinocchio's foot Jacobians at a stance with the legs configured alike
(all knees bent the same way) or as mirror images; (2) the feet's displacement under each
subspace's basis vectors, by finite differences of pinocchio's forward kinematics at the
reading posture. A trot must read as a trot on both stances, a biped's walk as a walk.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from morphoid.harmonic.decompose import decompose_trajectory
from morphoid.harmonic.readings import reading_posture
from morphoid.reps.fixed_point import joint_fixed_point

SHARE_MIN = 0.9999  # a gait of one phase pattern lies in one subspace (exact up to rounding)
FK_STEP = 1e-6  # [rad] central-difference step of the FK oracle
SIGN_TOL = 1e-3  # |cosine| of two feet's FK displacements above 1 - this: in phase / anti-phase
QUADRUPED_GAITS = {  # delays (fractions of a period) of FL, FR, HL, HR
    "pronk": (0.0, 0.0, 0.0, 0.0),
    "trot": (0.0, 0.5, 0.5, 0.0),
    "pace": (0.0, 0.5, 0.0, 0.5),
    "bound": (0.0, 0.0, 0.5, 0.5),
}
IN_PHASE = {  # the pairs of legs in phase in each gait (the oracle's reading of the words)
    "pronk": {("FL", "FR"), ("FL", "HL"), ("FL", "HR"), ("FR", "HL"), ("FR", "HR"), ("HL", "HR")},
    "trot": {("FL", "HR"), ("FR", "HL")},
    "pace": {("FL", "HL"), ("FR", "HR")},
    "bound": {("FL", "FR"), ("HL", "HR")},
}
LEGS = ("FL", "FR", "HL", "HR")


def _feet_jacobians(robot, q_js, legs):
    model, data = robot.model, robot.model.createData()
    q = robot.neutral()
    q[robot.q_js_offset():] = q_js
    pin.computeJointJacobians(model, data, q)
    pin.updateFramePlacements(model, data)
    names = [j.name for j in robot.joints]
    out = {}
    for leg in legs:
        frame = model.getFrameId(f"{leg}_FOOT")
        columns = [names.index(f"{leg}_{j}") for j in ("HAA", "HFE", "KFE")]
        J = pin.getFrameJacobian(model, data, frame, pin.LOCAL_WORLD_ALIGNED)[:3, robot.v_js_offset():]
        out[leg] = (J[:, columns], columns)
    return out


def _stance(robot, legs, alike: bool):
    names = [j.name for j in robot.joints]
    q = np.zeros(robot.n_js)
    for leg in legs:
        hfe, kfe = (0.8, -1.6) if leg[0] == "F" or alike else (-0.8, 1.6)
        q[names.index(f"{leg}_HFE")], q[names.index(f"{leg}_KFE")] = hfe, kfe
    return q


def _gait(robot, q_js, legs, delays, amplitude):
    """Joint velocities for feet doing the same world velocity, delayed: a real gait."""
    t = np.linspace(0.0, 2.0, 401)
    w = 2 * np.pi
    jacobians = _feet_jacobians(robot, q_js, legs)
    v = np.zeros((len(t), robot.n_js))
    for leg, delay in zip(legs, delays):
        s = t + delay
        foot = np.stack([amplitude[0] * w * np.cos(w * s), 0 * s, amplitude[2] * w * np.sin(w * s)], axis=1)
        J, columns = jacobians[leg]
        v[:, columns] = np.linalg.solve(J, foot.T).T
    return t, np.tile(q_js, (len(t), 1)), v


def _readings(analysis):
    return {s["index"]: s for s in analysis.summary()["subspaces"]}


def _dominant(analysis):
    rows = analysis.summary()["subspaces"]
    best = max(rows, key=lambda s: s["kinetic_energy_share"])
    return best, best["kinetic_energy_share"]


@pytest.mark.parametrize("alike", [True, False], ids=["legs-alike", "legs-mirrored"])
@pytest.mark.parametrize("gait", QUADRUPED_GAITS)
def test_quadruped_gaits_read_as_themselves(solo12_group, gait, alike):
    """Swing (fore-aft) names the gait on both stances; lift (vertical) on mirror-configured legs."""
    group, robot = solo12_group, solo12_group.pinocchio_robot
    q = _stance(robot, LEGS, alike)
    word = f"({gait}-like)"
    t, qs, v = _gait(robot, q, LEGS, QUADRUPED_GAITS[gait], (0.05, 0.0, 0.0))
    best, share = _dominant(decompose_trajectory(group, robot, qs, v, t=t))
    assert share >= SHARE_MIN
    assert word in best["world_motion"]["fore-aft"] and word in best["description"].split(";")[0]
    t, qs, v = _gait(robot, q, LEGS, QUADRUPED_GAITS[gait], (0.05, 0.0, 0.03))  # swing and lift
    analysis = decompose_trajectory(group, robot, qs, v, t=t)
    best, share = _dominant(analysis)
    if alike:  # knees bent alike: swing and lift of one gait share one subspace
        assert share >= SHARE_MIN and word in best["world_motion"]["fore-aft"]
    else:  # mirror images: the lift lands where the vertical reading names the gait
        t, qs, v = _gait(robot, q, LEGS, QUADRUPED_GAITS[gait], (0.0, 0.0, 0.03))
        lift, share = _dominant(decompose_trajectory(group, robot, qs, v, t=t))
        assert share >= SHARE_MIN and word in lift["world_motion"]["vertical"] and word in lift["description"]
        both = [s for s in analysis.summary()["subspaces"] if word in s["description"]]
        assert sum(s["kinetic_energy_share"] for s in both) >= SHARE_MIN


def test_biped_walk_and_hop(request):
    """Bolt: feet half a period apart read as a walk, together as a hop."""
    group = request.getfixturevalue("bolt_group")
    robot = group.pinocchio_robot
    legs = ("FL", "FR")
    q = _stance(robot, legs, alike=True)
    for delays, word in (((0.0, 0.5), "(walk-like)"), ((0.0, 0.0), "(hop-like)")):
        t, qs, v = _gait(robot, q, legs, delays, (0.05, 0.0, 0.03))
        best, share = _dominant(decompose_trajectory(group, robot, qs, v, t=t))
        assert share >= SHARE_MIN and word in best["description"], best


@pytest.fixture(scope="module")
def bolt_group():
    import morphoid

    return morphoid.identify("bolt")


def test_readings_agree_with_forward_kinematics(solo12_group):
    """Each subspace's fore-aft and vertical words match the feet's FK displacements at the posture."""
    group, robot = solo12_group, solo12_group.pinocchio_robot
    model, data = robot.model, robot.model.createData()
    rep = group.rep("TqQ_js")
    basis = rep.isotypic_decomposition()
    posture = reading_posture(group, joint_fixed_point(group))
    analysis = decompose_trajectory(group, robot, np.tile(posture, (2, 1)), np.zeros((2, robot.n_js)), dt=0.01)

    def feet(q_js):
        q = robot.neutral()
        q[7:] = q_js
        pin.framesForwardKinematics(model, data, q)
        return np.array([data.oMf[model.getFrameId(f"{leg}_FOOT")].translation for leg in LEGS])

    for k, s in _readings(analysis).items():
        rows = basis.rows(k)
        d = np.array([(feet(posture + FK_STEP * r) - feet(posture - FK_STEP * r)) / (2 * FK_STEP) for r in rows])
        for axis, c in (("fore-aft", 0), ("vertical", 2)):
            G = d[:, :, c].T @ d[:, :, c]  # (legs, legs) Gram of the feet's displacements
            cos = G / np.sqrt(np.outer(np.diag(G), np.diag(G)))
            assert np.all(np.abs(np.abs(cos) - 1) < SIGN_TOL)  # a 1-dim irrep: in phase or anti-phase
            together = {(LEGS[a], LEGS[b]) for a in range(4) for b in range(a + 1, 4) if cos[a, b] > 0}
            gait = next(g for g, pairs in IN_PHASE.items() if pairs == together)
            assert f"({gait}-like)" in s["world_motion"][axis], (axis, s)
