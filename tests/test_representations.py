"""Named representations: homomorphisms, the spec's conventions, and their isotypic bases.

Oracles: the group axioms (rho(g h) = rho(g) rho(h), for Q_js as affine maps on random angle
vectors modulo 2 pi), pinocchio's integrate for the action on configurations, the
pinocchio-side code in morphoid.symmetry.action (velocity_rep), the definitions R3_pseudo = det(R) R and P (x) R, the character inner products
of the regular representation, and validate_decomposition's residuals (T T^T = I, block
diagonal, character projectors) on every robot and every named representation.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
from urdf_factory import star

import morphoid
from morphoid.algebra.finite_group import real_irreps
from morphoid.algebra.isotypic import validate_decomposition
from morphoid.errors import MorphoidError, SubgroupError, UnknownElement, UnknownRepresentation
from morphoid.reps.representations import (
    REPRESENTATIONS,
    Representation,
    act_base_pose,
    main_branch,
    representation,
    restrict,
)
from morphoid.robot.load import load_robot
from morphoid.symmetry.action import act_q, joint_space_affine, signed_permutation, velocity_rep
from morphoid.symmetry.joint_action import JointAction

DECOMPOSITION_TOL = 1e-10  # every validation residual of an isotypic basis (the 1e-10)
HOMOMORPHISM_TOL = 1e-10  # max |rho(g h) - rho(g) rho(h)|
EXACT = 1e-12  # identities that hold up to rounding

ROBOTS = ["solo12", "solo12_K4", "star3_C3", "bolt", "double_pendulum", "kinova"]
K4 = ["e", "s_xz", "s_yz", "r180_z"]
NAMES = ["Q_js", "TqQ_js", "R3", "R3_pseudo", "E3", "base_twist", "legs", "legs*R3",
         "legs*R3_pseudo", "b1", "regular", "trivial", "invariant",
         "TqQ_js+TqQ_js+R3+R3_pseudo", "legs+Q_js"]
ROOT = Path(__file__).resolve().parents[1]
SPECS = sorted((ROOT / "robot_specs").glob("*.symmetry.yaml"))

_GROUPS: dict[str, morphoid.SymmetryGroup] = {}


@pytest.fixture(scope="module")
def groups(tmp_path_factory, solo12_group, identified):
    """The robots the issue names, identified once per module."""
    if not _GROUPS:
        urdf = tmp_path_factory.mktemp("urdf") / "star3.urdf"
        urdf.write_text(star(3, chiral=0.02))
        _GROUPS["solo12"] = solo12_group
        _GROUPS["solo12_K4"] = restrict(solo12_group, K4)
        _GROUPS["star3_C3"] = morphoid.identify(str(urdf))
        for name in ("bolt", "double_pendulum", "kinova"):
            _GROUPS[name] = identified(name)
    return _GROUPS


def every_name(group) -> list[str]:
    """Every registered name (so a new one is tested here), the examples and the irreps."""
    return list(dict.fromkeys([*REPRESENTATIONS, *NAMES, *(irrep.name for irrep in group.irreps)]))


def random_q_js(group, rng, n=16) -> np.ndarray:
    """n random joint positions: angles in [-pi, pi], continuous joints as (cos t, sin t)."""
    columns = []
    for _, kind, _, _ in group.robot.joints:
        t = rng.uniform(-np.pi, np.pi, n)
        columns += [np.cos(t), np.sin(t)] if kind == "continuous" else [t]
    return np.column_stack(columns)


def assert_same_angles(a, b, periodic, atol):
    diff = np.asarray(a) - np.asarray(b)
    diff[..., periodic] = (diff[..., periodic] + np.pi) % (2 * np.pi) - np.pi
    assert np.abs(diff).max(initial=0.0) < atol


# ----------------------------------------------------------------------------- group axioms
@pytest.mark.parametrize("robot", ROBOTS)
def test_every_named_representation_is_an_orthogonal_homomorphism(groups, robot):
    group = groups[robot]
    table = group.cayley
    for name in every_name(group):
        rep = group.rep(name)
        m = rep.matrices
        assert m.shape == (group.order, rep.dim, rep.dim), name
        assert np.abs(m[0] - np.eye(rep.dim)).max() < EXACT, name
        products = np.einsum("gij,hjk->ghik", m, m)
        assert np.abs(m[table] - products).max() < HOMOMORPHISM_TOL, name
        gram = np.einsum("gji,gjk->gik", m, m)
        assert np.abs(gram - np.eye(rep.dim)).max() < HOMOMORPHISM_TOL, name
        assert len(rep.coordinates) == len(rep.owners) == rep.dim == len(rep.periodic)
        if "Q_js" not in name.replace("TqQ_js", ""):
            assert not rep.is_affine and not rep.offsets.any(), name


@pytest.mark.parametrize("robot", ROBOTS)
def test_q_js_is_an_affine_action_modulo_two_pi(groups, robot):
    """(g h).q = g.(h.q) on random angle vectors, revolute angles compared modulo 2 pi."""
    group = groups[robot]
    rep = group.rep("Q_js")
    qs = random_q_js(group, np.random.default_rng(3))
    for g in range(group.order):
        for h in range(group.order):
            gh = int(group.cayley[g, h])
            assert_same_angles(rep.act(gh, qs), rep.act(g, rep.act(h, qs)), rep.periodic, 1e-10)


def test_solo12_q_js_carries_the_pi_offsets_of_the_up_down_reflection(groups):
    group = groups["solo12"]
    rep = group.rep("Q_js")
    s_xy = group.names.index("s_xy")
    hfe = [i for i, j in enumerate(group.robot.joints) if j[0].endswith("HFE")]
    assert np.allclose(rep.offsets[s_xy, hfe], np.pi) and rep.periodic.all()
    assert np.allclose(rep.matrices[s_xy], -np.eye(12))  # q -> pi - q on every HFE


# ----------------------------------------------------------------------------- conventions
def _joint_action_oracle(robot, action, rng, n=5):
    """Configurations q and g.q built by pinocchio from joint angles t and sign * t[perm] + offset.

    pinocchio's integrate from q0 writes each joint's angle in its own parametrization (cos t,
    sin t for a continuous joint), so this does not share the affine map's 2x2 blocks.
    """
    model, zeros = robot.model, np.zeros(robot.v_js_offset())
    for _ in range(n):
        t = rng.uniform(-np.pi, np.pi, robot.n_js)
        image = action.sign * t[action.perm] + action.offset
        yield (pin.integrate(model, pin.neutral(model), np.r_[zeros, t]),
               pin.integrate(model, pin.neutral(model), np.r_[zeros, image]))


@pytest.mark.parametrize("robot", ["solo12", "bolt", "kinova", "double_pendulum"])
def test_joint_space_affine_is_the_joint_action_on_configurations(groups, robot, tmp_path):
    """g.q_js = A q_js + b agrees with pinocchio, from the Robot's joints and from a spec's.

    The spec is saved and loaded back, so its joints come without a pinocchio model; the Q_js
    representation and act_q (on full configurations) are checked against the same oracle.
    """
    group = groups[robot]
    pr = group.pinocchio_robot
    group.save(tmp_path / "spec.yaml")
    loaded = morphoid.SymmetryGroup.load(tmp_path / "spec.yaml")
    assert loaded.pinocchio_robot is None
    q_js, start, rng = group.rep("Q_js"), pr.q_js_offset(), np.random.default_rng(11)
    for g, e in enumerate(group.elements):
        maps = [joint_space_affine(pr.joints, e.action), (q_js.matrices[g], q_js.offsets[g]),
                joint_space_affine(loaded.robot.joints, loaded.elements[g].action)]
        for q, expected in _joint_action_oracle(pr, e.action, rng):
            for A, b in maps:
                assert np.abs(A @ q[start:] + b - expected[start:]).max() < EXACT, e.name
            assert np.abs(act_q(pr, e.R, e.action, q)[start:] - expected[start:]).max() < EXACT, e.name


@pytest.mark.parametrize("name, perm", [("kinova", None), ("double_pendulum_continuous", [1, 0])])
def test_joint_space_affine_on_any_signed_permutation_with_offsets(name, perm):
    """Not only the symmetries: offsets off 0 and pi turn a continuous joint's (cos, sin) pair."""
    robot, rng = load_robot(name), np.random.default_rng(3)
    n = robot.n_js
    action = JointAction(perm=np.array(perm if perm is not None else range(n)),
                         sign=rng.choice([-1.0, 1.0], n), offset=rng.uniform(-np.pi, np.pi, n))
    A, b = joint_space_affine(robot.joints, action)
    for q, expected in _joint_action_oracle(robot, action, rng):
        assert np.abs(A @ q + b - expected).max() < EXACT


@pytest.mark.parametrize("robot", ["solo12", "bolt", "kinova", "double_pendulum"])
def test_joint_space_velocities_match_the_pinocchio_side_transforms(groups, robot):
    """TqQ_js and base_twist against morphoid.symmetry.action's matrices on the pinocchio Robot."""
    group = groups[robot]
    robot_model = group.pinocchio_robot
    tq_js = group.rep("TqQ_js")
    for g, e in enumerate(group.elements):
        assert np.array_equal(tq_js.matrices[g], signed_permutation(e.action))
        if robot_model.floating_base:
            full = velocity_rep(robot_model, e.R, e.action)
            assert np.abs(group.rep("base_twist").matrices[g] - full[:6, :6]).max() < EXACT


def test_continuous_joints_turn_their_cos_sin_pair(groups):
    """kinova: t -> s t + o on each continuous joint, read back from (cos, sin)."""
    group = groups["kinova"]
    rng = np.random.default_rng(5)
    joints = group.robot.joints
    assert any(kind == "continuous" for _, kind, _, _ in joints)
    t = rng.uniform(-np.pi, np.pi, len(joints))
    q = np.concatenate([[np.cos(x), np.sin(x)] if j[1] == "continuous" else [x]
                        for x, j in zip(t, joints)])
    rep = group.rep("Q_js")
    starts = np.cumsum([0] + [j[2] for j in joints])
    for g, e in enumerate(group.elements):
        image = rep.act(g, q)
        expected = e.action.sign * t[e.action.perm] + e.action.offset
        for i, (_, kind, _, _) in enumerate(joints):
            got = (np.arctan2(image[starts[i] + 1], image[starts[i]]) if kind == "continuous"
                   else image[starts[i]])
            assert abs((got - expected[i] + np.pi) % (2 * np.pi) - np.pi) < 1e-12


@pytest.mark.parametrize("robot", ROBOTS)
def test_euclidean_representations_follow_R(groups, robot):
    group = groups[robot]
    R = np.array([e.R for e in group.elements])
    det = np.linalg.det(R)
    assert np.abs(group.rep("R3").matrices - R).max() < EXACT
    assert np.abs(group.rep("R3_pseudo").matrices - det[:, None, None] * R).max() < EXACT
    e3 = group.rep("E3").matrices
    assert np.abs(e3[:, :3, :3] - R).max() < EXACT and np.allclose(e3[:, 3, 3], 1.0)
    twist = group.rep("base_twist").matrices
    assert np.abs(twist[:, 3:, 3:] - det[:, None, None] * R).max() < EXACT
    assert np.abs(twist[:, :3, 3:]).max() == 0.0


def test_base_pose_is_conjugated_by_the_isometry(groups):
    group = groups["solo12"]
    rng = np.random.default_rng(11)
    a, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    X = np.eye(4)
    X[:3, :3], X[:3, 3] = a * np.sign(np.linalg.det(a)), rng.normal(size=3)
    for g, e in enumerate(group.elements):
        image = act_base_pose(e.R, X)
        assert np.allclose(image[:3, 3], e.R @ X[:3, 3], atol=EXACT)
        assert np.allclose(image[:3, :3], e.R @ X[:3, :3] @ e.R.T, atol=EXACT)
        assert np.linalg.det(image[:3, :3]) > 0  # still a proper rotation after a reflection
        for h, f in enumerate(group.elements):
            gh = group.elements[group.cayley[g, h]]
            composed = act_base_pose(e.R, act_base_pose(f.R, X))
            assert np.allclose(composed, act_base_pose(gh.R, X), atol=1e-12)


@pytest.mark.parametrize("robot", ["solo12", "star3_C3", "bolt"])
def test_legs_permute_the_branch_instances_and_tensor_with_R3(groups, robot):
    group = groups[robot]
    legs = main_branch(group)
    assert legs is not None and legs.label == "b1"
    P = group.rep("legs").matrices
    assert np.array_equal(P, group.rep(legs.label).matrices)
    for g, e in enumerate(group.elements):
        goes_to = group.branch_permutations[e.name][legs.label]
        x = np.arange(len(goes_to), dtype=float)
        assert np.array_equal((P[g] @ x)[goes_to], x)  # the value at a lands on its image
        kron = np.kron(P[g], e.R)
        assert np.abs(group.rep("legs*R3").matrices[g] - kron).max() < EXACT
        pseudo = np.kron(P[g], np.linalg.det(e.R) * e.R)
        assert np.abs(group.rep("legs*R3_pseudo").matrices[g] - pseudo).max() < EXACT
    assert group.rep("legs*R3").coordinates[:3] == tuple(f"{legs.instance_names[0]}.{c}" for c in "xyz")


@pytest.mark.parametrize("robot", ROBOTS)
def test_regular_representation_contains_each_irrep_dim_over_norm_times(groups, robot):
    group = groups[robot]
    basis = group.rep("regular").isotypic_decomposition()
    found = {s.irrep: s.multiplicity for s in basis.subspaces}
    for irrep in group.irreps:
        assert found[irrep.name] == irrep.dim // irrep.character_norm


def test_c3_tripod_has_a_complex_type_irrep(groups):
    group = groups["star3_C3"]
    assert group.label == "C3"
    kinds = {i.name: i.kind for i in group.irreps}
    assert kinds == {"A": "real", "E": "complex"}
    subspaces = group.rep("TqQ_js").isotypic_decomposition().subspaces
    assert [(s.irrep, s.multiplicity, s.dim) for s in subspaces] == [("A", 3, 3), ("E", 3, 6)]


# ----------------------------------------------------------------------------- decompositions
@pytest.mark.parametrize("robot", ROBOTS)
def test_every_decomposition_validates(groups, robot):
    group = groups[robot]
    for name in every_name(group):
        rep = group.rep(name)
        basis = rep.isotypic_decomposition()
        residuals = validate_decomposition(group.finite_group, rep.matrices, basis)
        assert max(residuals.values()) < DECOMPOSITION_TOL, (name, residuals)
        assert int(basis.dims.sum()) == rep.dim
        assert basis.subspaces[0].irrep == "A" or "A" not in [s.irrep for s in basis.subspaces]


@pytest.mark.slow
@pytest.mark.skipif(not SPECS, reason="no robot_specs/*.symmetry.yaml yet")
@pytest.mark.parametrize("path", SPECS, ids=[p.name.split(".")[0] for p in SPECS])
def test_every_committed_spec_decomposes(path):
    group = morphoid.SymmetryGroup.load(path)
    names = ["Q_js", "TqQ_js", "R3_pseudo"] + (["legs", "legs*R3"] if group.branches else [])
    for name in names:
        rep = group.rep(name)
        basis = rep.isotypic_decomposition()
        residuals = validate_decomposition(group.finite_group, rep.matrices, basis)
        assert max(residuals.values()) < DECOMPOSITION_TOL, (name, residuals)


# ----------------------------------------------------------------------------- API and errors
def test_group_api_is_thin_over_the_library(groups):
    group = groups["solo12"]
    assert group.finite_group.names == tuple(group.names)
    assert group.finite_group is group.finite_group  # cached
    assert group.irreps is real_irreps(group.finite_group)
    rep = group.rep("TqQ_js")
    assert isinstance(rep, Representation)
    assert np.array_equal(rep.matrices, representation(group, "TqQ_js").matrices)
    with pytest.raises(AttributeError):
        rep.name = "other"  # frozen


def test_sums_and_products_by_name(groups):
    group = groups["solo12"]
    total = group.rep(" TqQ_js + TqQ_js+R3 + R3_pseudo")
    assert total.name == "TqQ_js+TqQ_js+R3+R3_pseudo" and total.dim == 30
    assert np.array_equal(total.matrices[:, 24:27, 24:27], group.rep("R3").matrices)
    assert (group.rep("TqQ_js") + group.rep("R3")).dim == 15
    assert group.rep("legs*R3").dim == 12 and group.rep("regular*trivial").dim == 8


def test_unknown_names_list_the_valid_ones(groups):
    group = groups["solo12"]
    with pytest.raises(UnknownRepresentation) as error:
        group.rep("TqQ_js+torques")
    message = str(error.value)
    assert isinstance(error.value, MorphoidError) and "\n" not in message
    for name in ("'torques'", "Q_js", "TqQ_js", "R3_pseudo", "legs*R3", "b1", "A7", "regular"):
        assert name in message
    with pytest.raises(UnknownRepresentation, match="empty name"):
        group.rep("TqQ_js++R3")
    with pytest.raises(UnknownRepresentation, match="affine"):
        group.rep("Q_js*R3")


def test_a_single_arm_is_the_legs_branch_with_one_instance(groups):
    group = groups["double_pendulum"]
    assert main_branch(group).label == "b1"
    assert group.rep("legs").dim == 1 and np.all(group.rep("legs").matrices == 1.0)


def test_restrict_makes_the_subgroup_a_group_of_its_own(groups):
    k4 = groups["solo12_K4"]
    assert k4.names == K4 and k4.label == "C2xC2" and k4.point_group == "C2v"
    assert set(k4.generators) <= set(K4) and k4.artifacts == {}
    assert k4.finite_group.order == 4
    with pytest.raises(SubgroupError, match="add r180_z"):
        restrict(groups["solo12"], ["e", "s_xz", "s_yz"])
    with pytest.raises(UnknownElement, match="no element s_zz"):
        restrict(groups["solo12"], ["e", "s_zz"])


