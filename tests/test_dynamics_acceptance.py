"""Acceptance by whole-body dynamics, each quantity at its own scale, against pinocchio.

The oracle recomputes, at fresh configurations and through the spec's documented action (the
helpers of tests/oracles.py, not morphoid's action code), the centroidal momentum matrix
A_G (``ccrba``), the generalized gravity with gravity transformed, and the Jacobi-scaled
joint-space mass matrix. Synthetic robots where one quantity alone breaks a symmetry are
classified by the test that measures that quantity.
"""

import numpy as np
import pinocchio as pin
import pytest
import urdf_factory as factory
from markers import slow_after
from oracles import act_q, random_q, velocity_rep

from morphoid import identify
from morphoid.io.spec import to_document

ACCEPTANCE = ("mass_matrix_js", "momentum_linear", "momentum_angular", "composite_inertia", "gravity_torque", "com")
EXACT = 1e-9
GRAVITY = np.array([0.0, 0.0, -9.81])


def _oracle(model, floating, element, q, L, mass):
    """The acceptance residuals of one element at one configuration, from pinocchio alone."""
    R = np.array(element["R"])
    gq = act_q(model, floating, element, q)
    rho = velocity_rep(model, floating, element)
    n0 = 6 if floating else 0
    P = rho[n0:, n0:]
    data_a, data_b = model.createData(), model.createData()
    out = {}
    Ma = pin.crba(model, data_a, q)
    Mb = pin.crba(model, data_b, gq)
    Ma = (np.triu(Ma) + np.triu(Ma, 1).T)[n0:, n0:]
    Mb = (np.triu(Mb) + np.triu(Mb, 1).T)[n0:, n0:]
    mapped = P @ Ma @ P.T
    d = np.diag(1 / np.sqrt(np.diag(mapped)))
    out["mass_matrix_js"] = np.linalg.norm(d @ (Mb - mapped) @ d) / np.linalg.norm(d @ mapped @ d)
    if floating:
        Aa = pin.ccrba(model, data_a, q, np.zeros(model.nv))[:, n0:].copy()
        Ia = data_a.Ig.inertia.copy()
        Ab = pin.ccrba(model, data_b, gq, np.zeros(model.nv))[:, n0:].copy()
        Ib = data_b.Ig.inertia.copy()
        # h_G(g.q, g.v) = (R l, det(R) R k): A(g.q) P = S A(q), so A(g.q) = S A(q) P^T
        lin = R @ Aa[:3] @ P.T
        ang = np.linalg.det(R) * R @ Aa[3:] @ P.T
        out["momentum_linear"] = np.linalg.norm(Ab[:3] - lin) / np.linalg.norm(lin)
        out["momentum_angular"] = np.linalg.norm(Ab[3:] - ang) / np.linalg.norm(ang)
        out["composite_inertia"] = np.linalg.norm(Ib - R @ Ia @ R.T) / np.linalg.norm(Ia)
    saved = model.gravity.copy()
    ta = pin.computeGeneralizedGravity(model, data_a, q).copy()
    model.gravity = pin.Motion(R @ GRAVITY, np.zeros(3))
    tb = pin.computeGeneralizedGravity(model, data_b, gq).copy()
    model.gravity = saved
    out["gravity_torque"] = np.linalg.norm(tb - rho @ ta) / (mass * 9.81 * L)
    out["com"] = np.linalg.norm(pin.centerOfMass(model, data_b, gq) - R @ pin.centerOfMass(model, data_a, q)) / L
    return out


@pytest.mark.parametrize("name, fixed", slow_after([("solo12", False), ("ur5", True), ("anymal", False),
                                                    ("bolt", False), ("hyq", True)], fast=2))
def test_acceptance_residuals_hold_at_fresh_configurations(name, fixed):
    group = identify(name, fixed_base=fixed or None, seed=3)
    robot = group.pinocchio_robot
    model, floating = robot.model, robot.floating_base
    mass = sum(model.inertias[j].mass for j in range(1, model.njoints))
    rng = np.random.default_rng(2024)
    doc = to_document(group)
    for element, e in zip(doc["group"]["elements"], group.elements, strict=True):
        worst = {t: 0.0 for t in ACCEPTANCE}
        for _ in range(12):
            res = _oracle(model, floating, element, random_q(model, floating, rng), group.robot.length_scale, mass)
            for t, x in res.items():
                worst[t] = max(worst[t], x)
        for t in ACCEPTANCE:
            recorded = e.verification.residuals[t]
            # fresh samples: within the recorded worst over 128 (a margin for sampling), and accepted
            assert worst[t] <= max(1.5 * recorded, EXACT), (name, e.name, t, worst[t], recorded)
            assert worst[t] <= group.tol, (name, e.name, t)


def _mirror(tmp_path, name, text, **kw):
    g = identify(factory.write(tmp_path, name, text), samples=48, tol=1.0, **kw)
    s = g.element("s_xz") if "s_xz" in g.names else next(r for r in g.rejected if r.name == "s_xz")
    residuals = s.verification.residuals if hasattr(s, "verification") else s.residuals
    return g, s, residuals


def _deciding(residuals):
    return max(ACCEPTANCE, key=lambda t: residuals[t])


def test_heavy_distal_link_breaks_the_joint_space_mass_matrix(tmp_path):
    _, s, res = _mirror(tmp_path, "heavy", factory.biped(heavy_foot=1.3))
    assert _deciding(res) == "mass_matrix_js" and res["mass_matrix_js"] > 0.1
    top = s.verification.discrepancies[0]
    assert top.quantity == "mass" and "foot" in top.image_link and top.test == "mass_matrix_js"


def test_base_com_offset_breaks_only_what_the_base_com_enters(tmp_path):
    # the pelvis CoM 1 cm off the plane: no joint-space inertia changes; the CoM, the gravity
    # torques on the base, the composite inertia and the angular momentum about the CoM do
    _, s, res = _mirror(tmp_path, "pelvis", factory.biped(pelvis_com_y=0.01))
    assert res["mass_matrix_js"] < EXACT
    assert _deciding(res) in ("com", "gravity_torque", "momentum_angular", "composite_inertia")
    assert res["com"] > 1e-3
    top = s.verification.discrepancies[0]
    assert top.quantity == "CoM" and top.image_link == "pelvis" and top.contribution > 0.9


def test_unmirrored_product_of_inertia_breaks_the_angular_momentum(tmp_path):
    _, s, res = _mirror(tmp_path, "ixy", factory.biped(right_thigh_ixy=3e-5))
    assert res["com"] < EXACT and res["gravity_torque"] < EXACT and res["momentum_linear"] < EXACT
    assert _deciding(res) in ("momentum_angular", "mass_matrix_js", "composite_inertia")
    top = s.verification.discrepancies[0]
    assert top.quantity == "rotational inertia" and "thigh" in top.image_link and "ixy" in top.image_value


def test_fixed_base_own_parameters_enter_nothing(tmp_path):
    g, s, res = _mirror(tmp_path, "fixed", factory.on_world(factory.biped(pelvis_com_y=0.03)))
    assert g.robot.base == "fixed" and s.status == "exact"
    assert max(res[t] for t in ACCEPTANCE) < EXACT
    assert "pelvis" not in {d.image_link for d in s.verification.discrepancies}


def test_knee_whose_range_does_not_mirror_is_left_out(tmp_path):
    text = factory.biped(right_knee_limit=(-2.0, 1.5))
    g = identify(factory.write(tmp_path, "knee", text), samples=48)
    mirror = next(r for r in g.rejected if r.name == "s_xz")
    assert mirror.stage == "limits" and "knee by 0.5" in mirror.reason
    assert max(mirror.residuals[t] for t in ACCEPTANCE) < EXACT  # the dynamics are exact
    kept = identify(factory.write(tmp_path, "knee2", text), samples=48, ignore_limits=True)
    assert "s_xz" in kept.names and not kept.element("s_xz").verification.feasible_limits
    # the left knee's image [-2, 1.5] stays inside its own box; the right knee's [-2, 2] leaves it
    assert [j for j, _ in kept.element("s_xz").verification.limit_violations] == ["right_knee"]


def test_kinematic_only_runs_whatever_the_inertias(tmp_path):
    from morphoid.errors import DescriptionError

    # both thighs with principal moments 1, 1, 5 (x 1e-3 kg m^2): no rigid body has them
    text = factory.biped()
    for side in ("left", "right"):
        start = text.index(f'<link name="{side}_thigh">')
        i0 = text.index("<inertia ", start)
        i1 = text.index("/>", i0) + 2
        text = text[:i0] + '<inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.005"/>' + text[i1:]
    path = factory.write(tmp_path, "impossible", text)
    with pytest.raises(DescriptionError, match="left_thigh.*kinematic_only=True analyses the kinematics anyway"):
        identify(path)
    g = identify(path, kinematic_only=True, samples=16)
    assert "s_xz" in g.names and any("triangle inequality" in w for w in g.warnings)


def test_diagnosis_ranks_by_measured_contribution_not_by_relative_size(tmp_path):
    # issue 11, item 6: a pelvis CoM 1.5 mm off the plane (10% of its own small lever) and a pelvis
    # product of inertia (7% of its inertia). By relative size the CoM comes first; in the
    # dynamics the product of inertia produces most of the deciding residual. The oracle: each
    # defect alone, measured on the same test.
    def mirror(name, **kw):
        g = identify(factory.write(tmp_path, name, factory.biped(**kw)), samples=48, tol=1.0)
        return g.element("s_xz").verification

    both = mirror("both", pelvis_com_y=0.0015, pelvis_ixy=1e-3)
    test = _deciding(both.residuals)
    first, second = both.discrepancies[:2]
    assert {first.quantity, second.quantity} == {"CoM", "rotational inertia"}
    assert first.image_link == second.image_link == "pelvis" and first.test == second.test == test
    alone = {"CoM": mirror("com", pelvis_com_y=0.0015).residuals[test],
             "rotational inertia": mirror("ixy", pelvis_ixy=1e-3).residuals[test]}
    assert alone[first.quantity] > alone[second.quantity]
    assert first.contribution > second.contribution
    assert first.quantity == "rotational inertia" and first.relative < second.relative
    assert "ixy" in first.image_value and "of its largest entry" in str(first)
