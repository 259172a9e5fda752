"""Every identified element against pinocchio, through the group action of tests/oracles.py,
written from the spec's documented convention (not morphoid's own action code):

    (g.q)_i = sign_i q[perm_i] + offset_i,   (g.v)_i = sign_i v[perm_i],   base X -> X_g X X_g^-1.

Configurations are fresh (a seed identification never used), and the group axioms are checked on
the spec's Cayley table and matrices.
"""

import numpy as np
import pinocchio as pin
import pytest
import urdf_factory as factory
from markers import slow_after
from oracles import act_q, random_q, velocity_rep

from morphoid import identify
from morphoid.io.spec import to_document

# first the fast run's two: a floating base with offsets, a fixed base with continuous joints
ROBOTS = ["solo12", "kinova", "solo8", "bolt", "anymal", "talos", "double_pendulum_continuous", "ur5", "go1"]


def _model(group):
    robot = group.pinocchio_robot
    return robot.model, robot.floating_base


@pytest.fixture(scope="module", params=slow_after(ROBOTS, fast=2))
def group(request):
    return identify(request.param, seed=7)


def _tolerance(element, group):
    return 1e-9 if element["status"] == "exact" else 1.5 * group.tol


def test_mass_matrix_and_com_equivariance_at_fresh_configurations(group):
    model, floating = _model(group)
    data_a, data_b = model.createData(), model.createData()
    rng = np.random.default_rng(12345)
    doc = to_document(group)
    for element in doc["group"]["elements"]:
        rho = velocity_rep(model, floating, element)
        R = np.array(element["R"])
        tol = _tolerance(element, group)
        for _ in range(20):
            q = random_q(model, floating, rng)
            gq = act_q(model, floating, element, q)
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
        rho = velocity_rep(model, floating, element)
        tol = _tolerance(element, group)
        for _ in range(10):
            q = random_q(model, floating, rng)
            v = rng.normal(size=model.nv)
            e1 = pin.computeKineticEnergy(model, data, q, v)
            e2 = pin.computeKineticEnergy(model, data, act_q(model, floating, element, q), rho @ v)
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
            lhs = velocity_rep(model, floating, elements[a]) @ velocity_rep(model, floating, elements[b])
            assert np.allclose(lhs, velocity_rep(model, floating, ab))


def test_synthetic_tripod_against_pinocchio(tmp_path):
    g = identify(factory.write(tmp_path, "tripod", factory.star(3)), seed=11)
    test_mass_matrix_and_com_equivariance_at_fresh_configurations(g)
    test_group_axioms(g)
