"""Every identified element against pinocchio, through an implementation of the group action
written here from the spec's documented convention (not morphoid's own transform code):

    (g.q)_i = sign_i q[perm_i] + offset_i,   (g.v)_i = sign_i v[perm_i],   base X -> X_g X X_g^-1.

Configurations are fresh (a seed identification never used), and the group axioms are checked on
the spec's Cayley table and matrices.
"""

import numpy as np
import pinocchio as pin
import pytest
import urdf_factory as factory

from morphoid import identify
from morphoid.io.spec import to_document

ROBOTS = ["solo12", "solo8", "bolt", "anymal", "talos", "double_pendulum_continuous", "ur5", "kinova", "go1"]


def _model(group):
    robot = group.pinocchio_robot
    return robot.model, robot.floating_base


def _act(model, floating, element, q):
    """g.q from the spec fields alone."""
    R = np.array(element["R"])
    js = element["joint_space"]
    out = q.copy()
    start = 7 if floating else 0
    # joint coordinates, continuous joints as (cos, sin)
    joints = [model.joints[j] for j in range(2 if floating else 1, model.njoints)]
    angles = []
    for jm in joints:
        if jm.nq == 2:
            angles.append(np.arctan2(q[jm.idx_q + 1], q[jm.idx_q]))
        else:
            angles.append(q[jm.idx_q])
    for i, jm in enumerate(joints):
        value = js["sign"][i] * angles[js["perm"][i]] + js["offset"][i]
        if jm.nq == 2:
            out[jm.idx_q], out[jm.idx_q + 1] = np.cos(value), np.sin(value)
        else:
            out[jm.idx_q] = value
    if floating:
        out[:3] = R @ q[:3]
        rot = pin.Quaternion(q[6], q[3], q[4], q[5]).matrix()
        quat = pin.Quaternion(R @ rot @ R.T)
        out[3:7] = [quat.x, quat.y, quat.z, quat.w]
    assert start <= model.nq
    return out


def _rho(model, floating, element):
    R = np.array(element["R"])
    js = element["joint_space"]
    n = len(js["perm"])
    P = np.zeros((n, n))
    P[np.arange(n), js["perm"]] = js["sign"]
    if not floating:
        return P
    out = np.zeros((model.nv, model.nv))
    out[:3, :3], out[3:6, 3:6], out[6:, 6:] = R, np.linalg.det(R) * R, P
    return out


def _random_q(model, floating, rng):
    q = pin.randomConfiguration(model, np.maximum(model.lowerPositionLimit, -np.pi),
                                np.minimum(model.upperPositionLimit, np.pi)) if not floating else None
    if floating:
        lo, hi = model.lowerPositionLimit.copy(), model.upperPositionLimit.copy()
        lo[:3], hi[:3] = -1, 1
        lo, hi = np.maximum(lo, -np.pi), np.minimum(hi, np.pi)
        q = pin.randomConfiguration(model, lo, hi)
    return q


@pytest.fixture(scope="module", params=ROBOTS)
def group(request):
    return identify(request.param, seed=7)


def _tolerance(element, group):
    return 1e-9 if element["status"] == "exact" else 1.5 * group.tol


def test_mass_matrix_and_com_equivariance_at_fresh_configurations(group):
    model, floating = _model(group)
    data_a, data_b = model.createData(), model.createData()
    rng = np.random.default_rng(12345)
    pin.seed(12345)
    doc = to_document(group)
    for element in doc["group"]["elements"]:
        rho = _rho(model, floating, element)
        R = np.array(element["R"])
        tol = _tolerance(element, group)
        for _ in range(20):
            q = _random_q(model, floating, rng)
            gq = _act(model, floating, element, q)
            Ma = pin.crba(model, data_a, q)
            Mb = pin.crba(model, data_b, gq)
            Ma, Mb = np.triu(Ma) + np.triu(Ma, 1).T, np.triu(Mb) + np.triu(Mb, 1).T
            assert np.linalg.norm(Mb - rho @ Ma @ rho.T) <= tol * np.linalg.norm(Ma) + 1e-12, element["name"]
            com_a = pin.centerOfMass(model, data_a, q)
            com_b = pin.centerOfMass(model, data_b, gq)
            assert np.linalg.norm(com_b - R @ com_a) <= tol * group.robot.length_scale + 1e-12, element["name"]


def test_kinetic_energy_is_invariant(group):
    model, floating = _model(group)
    data = model.createData()
    rng = np.random.default_rng(3)
    doc = to_document(group)
    for element in doc["group"]["elements"]:
        rho = _rho(model, floating, element)
        tol = _tolerance(element, group)
        for _ in range(10):
            q = _random_q(model, floating, rng)
            v = rng.normal(size=model.nv)
            e1 = pin.computeKineticEnergy(model, data, q, v)
            e2 = pin.computeKineticEnergy(model, data, _act(model, floating, element, q), rho @ v)
            assert abs(e2 - e1) <= tol * max(abs(e1), 1e-12) * 2, element["name"]


def test_group_axioms(group):
    doc = to_document(group)
    table = np.array(doc["group"]["cayley"])
    n = len(table)
    assert table.shape == (n, n) == (group.order, group.order)
    assert list(table[0]) == list(range(n)) and list(table[:, 0]) == list(range(n))  # identity first
    for row in table:
        assert sorted(row) == list(range(n))  # Latin square: closure + cancellation
    assert all(0 in table[a] for a in range(n))  # inverses
    for a in range(n):
        for b in range(n):
            for c in range(n):
                assert table[table[a, b], c] == table[a, table[b, c]]
    model, floating = _model(group)
    elements = doc["group"]["elements"]
    for a in range(n):
        for b in range(n):
            ab = elements[table[a, b]]
            assert np.allclose(np.array(elements[a]["R"]) @ elements[b]["R"], ab["R"], atol=1e-9)
            lhs = _rho(model, floating, elements[a]) @ _rho(model, floating, elements[b])
            assert np.allclose(lhs, _rho(model, floating, ab))


def test_synthetic_tripod_against_pinocchio(tmp_path):
    g = identify(factory.write(tmp_path, "tripod", factory.star(3)), seed=11)
    test_mass_matrix_and_com_equivariance_at_fresh_configurations(g)
    test_group_axioms(g)
