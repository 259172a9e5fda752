"""Property tests (hypothesis) against independent oracles.

- the Hungarian assignment against brute force over every assignment of small cost matrices;
- the group law of bundled specs through the documented action (tests/oracles.py), at random
  configurations: g.(h.q) = (gh).q and g^-1.(g.q) = q, angles modulo 2 pi;
- the spec's YAML round trip on random groups (random joint and element names, numbers, ...);
- augment's g^-1.(g.x) = x on random fields of random shapes.

Each test keeps ``max_examples`` modest and ``deadline=None`` (the first example of a robot loads
it with pinocchio).
"""

from __future__ import annotations

import functools
import itertools
import tempfile
from pathlib import Path

import numpy as np
import urdf_factory as factory
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp
from oracles import act_q, random_q, same_configuration

from morphoid.algebra.assignment import linear_sum_assignment
from morphoid.augmentation import augment, field_representation
from morphoid.io.spec import to_document
from morphoid.reps.representations import UnknownRepresentation
from morphoid.robot.load import load_robot
from morphoid.robot.model import JointInfo
from morphoid.symmetry.acceptance import TESTS
from morphoid.symmetry.comparison import FINGERPRINT_COMPONENTS
from morphoid.symmetry.elements import SymmetryElement
from morphoid.symmetry.group import Discrepancy, RobotInfo, SymmetryGroup, Verification
from morphoid.symmetry.identify import identify
from morphoid.symmetry.joint_action import JointAction

SPECS = Path(__file__).resolve().parents[1] / "robot_specs"
COST_ATOL = 1e-9
# Bundled specs that together cover: order 8 with pi offsets (solo12, quadruped), continuous joints
# with offsets (kinova), prismatic joints with offsets (baxter), a fixed-base arm's C2xC2 (ur5);
# synthetic stars add rotations of order 3 and 4 (D3, D4).
GROUP_LAW_ROBOTS = ("solo12", "quadruped", "kinova", "baxter", "ur5", "anymal", "star3", "star4")


# ----------------------------------------------------------------------------- assignment
def _brute_force_minimum(cost: np.ndarray) -> float:
    """The least total cost over every way of giving each row of the shorter side its own column."""
    if cost.shape[0] > cost.shape[1]:
        cost = cost.T
    n, m = cost.shape
    return min((sum(cost[i, c] for i, c in enumerate(cols)) for cols in itertools.permutations(range(m), n)),
               default=0.0)


costs = st.one_of(
    hnp.arrays(float, hnp.array_shapes(min_dims=2, max_dims=2, min_side=0, max_side=5),
               elements=st.floats(-1e3, 1e3, allow_nan=False, allow_infinity=False)),
    # small integers: many ties, where a wrong tie-break would show
    hnp.arrays(float, hnp.array_shapes(min_dims=2, max_dims=2, min_side=1, max_side=5),
               elements=st.integers(0, 3).map(float)),
)


@settings(max_examples=200, deadline=None)
@given(cost=costs)
def test_assignment_is_optimal_against_brute_force(cost):
    rows, cols = linear_sum_assignment(cost)
    k = min(cost.shape)
    assert len(rows) == len(cols) == k
    assert list(rows) == sorted(set(rows)) and len(set(cols)) == k  # scipy's contract: rows ascending
    assert all(0 <= r < cost.shape[0] for r in rows) and all(0 <= c < cost.shape[1] for c in cols)
    total = float(cost[rows, cols].sum()) if k else 0.0
    assert abs(total - _brute_force_minimum(cost)) <= COST_ATOL * max(1.0, np.abs(cost).sum())


# ----------------------------------------------------------------------------- group law
@functools.cache
def _group(name: str):
    """(group, pinocchio model, floating) of a bundled spec, or of a synthetic robot identified here.

    ``star3`` and ``star4`` (tests/urdf_factory.py) have rotations of order 3 and 4, where an action
    applied the wrong way round (perm for its inverse) shows; every bundled group is C2^k.
    """
    if name.startswith("star"):
        with tempfile.TemporaryDirectory() as folder:
            group = identify(factory.write(Path(folder), name, factory.star(int(name[4:]))))
        robot = group.pinocchio_robot
    else:
        group = SymmetryGroup.load(SPECS / f"{name}.symmetry.yaml")
        robot = load_robot(name, fixed_base=group.robot.base == "fixed" or None)
    assert [j.name for j in robot.joints] == group.robot.joint_names
    return group, robot.model, robot.floating_base


@settings(max_examples=60, deadline=None)
@given(name=st.sampled_from(GROUP_LAW_ROBOTS), a=st.integers(0, 63), b=st.integers(0, 63),
       seed=st.integers(0, 2**32 - 1))
def test_elements_compose_as_the_cayley_table_says_at_random_configurations(name, a, b, seed):
    group, model, floating = _group(name)
    a, b = a % group.order, b % group.order
    ga, gb, gab = group.elements[a], group.elements[b], group.elements[int(group.cayley[a, b])]
    q = random_q(model, floating, np.random.default_rng(seed))
    assert same_configuration(model, floating, act_q(model, floating, ga, act_q(model, floating, gb, q)),
                              act_q(model, floating, gab, q)), (name, ga.name, gb.name)
    assert np.allclose(ga.R @ gb.R, gab.R, atol=1e-9)


@settings(max_examples=60, deadline=None)
@given(name=st.sampled_from(GROUP_LAW_ROBOTS), a=st.integers(0, 63), seed=st.integers(0, 2**32 - 1))
def test_each_element_undoes_its_inverse_modulo_a_full_turn(name, a, seed):
    group, model, floating = _group(name)
    g = group.elements[a % group.order]
    (inverse,) = [group.elements[b] for b in range(group.order) if group.cayley[a % group.order, b] == 0]
    q = random_q(model, floating, np.random.default_rng(seed))
    back = act_q(model, floating, inverse, act_q(model, floating, g, q))
    assert same_configuration(model, floating, back, q), (name, g.name, inverse.name)
    assert group.elements[0].name == "e" and np.allclose(g.R @ inverse.R, np.eye(3), atol=1e-9)


# ----------------------------------------------------------------------------- YAML round trip
# Names as a URDF or MJCF can hold them (XML characters, no control characters), including the
# ones YAML would read as something else if written bare: "yes", "null", "1e3", "- x", "a: b", ...
names = st.one_of(
    st.sampled_from(["yes", "no", "null", "~", "1e3", "0x10", "- x", "a: b", "#c", "'q'", '"d"', "*x", "&y",
                     "!t", "%p", "@a", "`b`", "{m}", "[l]", "é", "関節", " lead", "trail "]),
    st.text(st.characters(blacklist_categories=("Cc", "Cs"), blacklist_characters="\ufeff\ufffe\uffff"),
            min_size=1, max_size=10),
)
numbers = st.floats(0.0, 1e6, allow_nan=False, allow_infinity=False)
positive = st.floats(1e-6, 1e6)
JOINT_TYPES = {"revolute": (1, 1), "prismatic": (1, 1), "continuous": (2, 1)}
MIRRORS = (np.diag([1.0, -1.0, 1.0]), np.diag([-1.0, 1.0, 1.0]), np.diag([1.0, 1.0, -1.0]))


def _compose(g, h):
    """(g h).q = g.(h.q) on the joint maps, from (g.q)_i = sign_i q[perm_i] + offset_i."""
    (Rg, pg, sg, og), (Rh, ph, sh, oh) = g, h
    offset = sg * oh[pg] + og
    return Rg @ Rh, ph[pg], sg * sh[pg], np.where(np.isclose(np.abs(offset), 2 * np.pi), 0.0, offset)


@st.composite
def random_groups(draw) -> SymmetryGroup:
    """C2^k (k <= 3) acting on random joints: generator i mirrors axis i, the first one swaps
    pairs of joints of one type; signs are drawn so that the generators commute, and revolute
    joints that no generator moves may get a half-turn offset. Every other field is random."""
    n = draw(st.integers(0, 6))
    joint_names = draw(st.lists(names, min_size=n, max_size=n, unique=True))
    types = draw(st.lists(st.sampled_from(sorted(JOINT_TYPES)), min_size=n, max_size=n))
    k = draw(st.integers(0, 3))
    perm = np.arange(n)
    by_type = {t: [i for i in range(n) if types[i] == t] for t in JOINT_TYPES}
    for same in by_type.values():
        for i, j in zip(same[0::2], same[1::2], strict=False):
            if draw(st.booleans()):
                perm[i], perm[j] = j, i
    generators = []
    for g in range(k):
        sign = np.array([draw(st.sampled_from([-1.0, 1.0])) for _ in range(n)])
        sign = np.where(perm < np.arange(n), sign[perm], sign)  # equal on a swapped pair: commutes
        offset = np.array([np.pi if types[i] == "revolute" and perm[i] == i and draw(st.booleans()) else 0.0
                           for i in range(n)])
        generators.append((MIRRORS[g], perm if g == 0 else np.arange(n), sign, offset))
    maps = [(np.eye(3), np.arange(n), np.ones(n), np.zeros(n))]
    for gen in generators:  # element index = bitmask of generators, so the table is a XOR b
        maps += [_compose(gen, m) for m in maps]
    order = len(maps)

    def verification() -> Verification:
        links = draw(st.lists(names, max_size=2, unique=True))
        return Verification(
            residuals={t: draw(numbers) for t in TESTS}, preserves_gravity=draw(st.booleans()),
            feasible_limits=draw(st.booleans()), limit_mismatch=draw(numbers),
            discrepancies=tuple(Discrepancy(draw(names), draw(names), "CoM", draw(names), draw(names),
                                            draw(numbers)) for _ in range(draw(st.integers(0, 2)))),
            link_residuals={link: tuple(draw(numbers) for _ in FINGERPRINT_COMPONENTS) for link in links},
            limit_violations=tuple((draw(st.sampled_from(joint_names)), draw(numbers))
                                   for _ in range(draw(st.integers(0, 2)) if n else 0)))

    element_names = ["e", *draw(st.lists(names.filter(lambda s: s != "e"), min_size=order - 1,
                                         max_size=order - 1, unique=True))]
    elements = tuple(
        SymmetryElement(element_names[i], draw(names), R, JointAction(perm=p, sign=s, offset=o),
                        draw(st.sampled_from(["exact", "approximate", "broken"])), verification())
        for i, (R, p, s, o) in enumerate(maps))
    info = RobotInfo(name=draw(names), source=draw(names), sha256="", base=draw(st.sampled_from(["floating", "fixed"])),
                     joints=tuple(JointInfo(joint_names[i], types[i], *JOINT_TYPES[types[i]]) for i in range(n)),
                     length_scale=draw(positive), mass=draw(positive), format=draw(st.sampled_from(["urdf", "mjcf"])))
    cayley = np.array([[a ^ b for b in range(order)] for a in range(order)])
    return SymmetryGroup(
        robot=info, elements=elements, rejected=(), cayley=cayley,
        generators=tuple(element_names[1 << g] for g in range(k)), label=draw(names), point_group=draw(names),
        tol=draw(st.floats(1e-6, 1.0)), samples=draw(st.integers(1, 1000)),
        warnings=tuple(draw(st.lists(names, max_size=2))))


def _exact_fields(group: SymmetryGroup):
    """What a round trip must keep bit for bit: names, isometries, joint maps, table, joints."""
    return (group.names, [e.R.tolist() for e in group.elements],
            [(e.action.perm.tolist(), e.action.sign.tolist(), e.action.offset.tolist()) for e in group.elements],
            group.cayley.tolist(), group.generators, group.robot.joints, group.label, group.robot.name)


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(group=random_groups())
def test_random_groups_survive_the_yaml_round_trip(group):
    """save then load (the user's path: YAML and NPZ, schema, consistency, NPZ and group-law checks)."""
    with tempfile.TemporaryDirectory() as folder:
        loaded = SymmetryGroup.load(group.save(Path(folder) / "random.symmetry.yaml"))
    assert to_document(loaded) == {**to_document(group), "artifacts": loaded.artifacts}
    assert _exact_fields(loaded) == _exact_fields(group)


# ----------------------------------------------------------------------------- augment
AUGMENT_ROBOTS = ("solo12", "kinova", "baxter", "quadruped", "star4")
FIELD_REPS = ("Q_js", "TqQ_js", "R3", "R3_pseudo", "E3", "legs", "legs*R3", "quat", "quat_wxyz", "rotmat",
              "invariant", "R3+quat+Q_js", "TqQ_js+R3_pseudo")


def _periodic(group: SymmetryGroup, rep: str, dim: int) -> np.ndarray:
    """Which coordinates of a field are angles of revolute joints, from the joint types.

    Only Q_js has angles; in FIELD_REPS it is the whole field or its last term.
    """
    angles = [kind == "revolute" for _, kind, nq, _ in group.robot.joints for _ in range(int(nq))]
    if rep.split("+")[-1] != "Q_js":
        return np.zeros(dim, dtype=bool)
    return np.array([False] * (dim - len(angles)) + angles, dtype=bool)


def _close(group: SymmetryGroup, rep: str, a: np.ndarray, b: np.ndarray) -> bool:
    """Equal fields, the angles of revolute joints modulo 2 pi (augment does not wrap them)."""
    diff = a - b
    periodic = _periodic(group, rep, a.shape[-1])
    diff[..., periodic] = np.angle(np.exp(1j * diff[..., periodic]))
    return bool(np.abs(diff).max(initial=0.0) <= 1e-9)


@settings(max_examples=60, deadline=None)
@given(name=st.sampled_from(AUGMENT_ROBOTS), rep=st.sampled_from(FIELD_REPS), a=st.integers(0, 63),
       b=st.integers(0, 63), n=st.integers(1, 5), history=st.sampled_from([None, 1, 3]),
       seed=st.integers(0, 2**32 - 1))
def test_augment_inverts_and_composes_each_element(name, rep, a, b, n, history, seed):
    """g^-1.(g.x) = x, and g.(h.x) = (gh).x (which also catches an action applied transposed)."""
    group = _group(name)[0]
    try:
        dim = 5 if rep == "invariant" else field_representation(group, rep).dim
    except UnknownRepresentation:
        assume(False)  # e.g. an arm has no legs
    a, b = a % group.order, b % group.order
    (inverse,) = [c for c in range(group.order) if group.cayley[a, c] == 0]
    x = np.random.default_rng(seed).uniform(-4.0, 4.0, size=(n, dim) if history is None else (n, history, dim))

    def act(element: int, data: np.ndarray) -> np.ndarray:
        out = augment({"x": data}, group, {"x": rep}, elements=[group.names[element]])
        return out["x"][out["element"] == element]  # augment puts the identity's copy first

    assert _close(group, rep, act(inverse, act(a, x)), x), (name, rep, group.names[a])
    assert _close(group, rep, act(a, act(b, x)), act(int(group.cayley[a, b]), x)), (name, rep, a, b)
