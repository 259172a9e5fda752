"""Data augmentation (morphoid.augmentation) against pinocchio, the independent oracle.

Physical consistency: random states (q, v) of several robots, labelled by pinocchio with the
centroidal momentum, the feet positions in the base frame and the kinetic energy. After
augmentation, pinocchio recomputes every label from every augmented state; it must equal the
augmented label to 1e-9 relative for exact elements, and to about the element's recorded
residual for the approximate elements of real URDFs.

Frames: the symmetry acts on the base pose by conjugation about the world origin, X_B -> X_g X_B
X_g^-1, so every world point moves by R_g and the base frame turns with the robot. A label in the
base frame (R_B^T h_G) depends on the proprioceptive state only and maps by R_g (linear momentum,
feet) or det(R_g) R_g (angular momentum, a pseudo-vector); pinocchio's h_G, in world axes at the
CoM, maps the same way because the world is transformed with the robot. Both are checked.
"""

from __future__ import annotations

import tracemalloc
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import urdf_factory as factory

import morphoid.augmentation as augment_module
from morphoid import SymmetryGroup, identify
from morphoid.augmentation import (
    DEFAULT_FIELDS,
    augment,
    orbit,
    parse_fields,
    plan_augmentation,
    write_augmented,
)
from morphoid.errors import DataError, FieldError, UnknownElement
from morphoid.io.arrays import load_arrays
from morphoid.reps.fields import field_representation
from morphoid.reps.representations import main_branch
from morphoid.robot.load import load_robot
from morphoid.robot.sampling import random_configurations
from morphoid.symmetry.action import act_q

SPECS = Path(__file__).resolve().parents[1] / "robot_specs"
EXACT_REL = 1e-9  # pinocchio vs augmented label, relative to the label's largest magnitude
ROUND_TRIP = 1e-12  # g^-1.(g.x) vs x: float rounding, relative to the data's magnitude
SYNTHETIC = {"tripod": lambda: factory.star(3, chiral=0.02), "star4": lambda: factory.star(4),
             "biped": factory.biped}
EXACTLY_SYMMETRIC = ("tripod", "star4", "biped", "quadruped")
ROBOTS = [*SYNTHETIC, "quadruped", "solo12", "anymal", "bolt"]
LABELS = {"lin_mom": "R3", "ang_mom": "R3_pseudo", "lin_mom_world": "R3", "ang_mom_world": "R3_pseudo",
          "kinetic_energy": "invariant"}
STATE = {"base_pos": "R3", "base_quat": "quat"}


@pytest.fixture(scope="module", params=ROBOTS)
def robot_group(request, tmp_path_factory):
    """(name, group, pinocchio robot): synthetic robots identified here, bundled ones from their spec."""
    name = request.param
    if name in SYNTHETIC:
        path = factory.write(tmp_path_factory.mktemp(name), name, SYNTHETIC[name]())
        group = identify(path, samples=64)
        return name, group, group.pinocchio_robot
    group = SymmetryGroup.load(SPECS / f"{name}.symmetry.yaml")
    return name, group, load_robot(group.robot.source)


def feet_frames(group, robot) -> list[int]:
    """Frame of the last URDF link of each leg (the foot), in the order of the branch instances.

    Pinocchio numbers joints depth first, so a chain rooted at joint r ends at r + dof - 1, and
    the links merged into that body end with the foot.
    """
    legs = main_branch(group)
    return [robot.model.getFrameId(robot.joints[root + legs.dof - 1].links[-1]) for root in legs.instances]


def labels(robot, feet, q: np.ndarray, v: np.ndarray) -> dict[str, np.ndarray]:
    """Pinocchio's labels of one state: centroidal momentum (base and world axes), feet, energy."""
    model, data = robot.model, robot.model.createData()
    pin.forwardKinematics(model, data, q, v)
    pin.updateFramePlacements(model, data)
    h = pin.computeCentroidalMomentum(model, data, q, v)
    base = data.oMi[1]
    return {
        "lin_mom": base.rotation.T @ h.linear, "ang_mom": base.rotation.T @ h.angular,
        "lin_mom_world": h.linear.copy(), "ang_mom_world": h.angular.copy(),
        "feet_pos": np.concatenate([base.actInv(data.oMf[f]).translation for f in feet]),
        "kinetic_energy": np.array(pin.computeKineticEnergy(model, data, q, v)),
    }


def split_state(qs: np.ndarray, vs: np.ndarray) -> dict[str, np.ndarray]:
    """A floating-base state as the dataset's fields (pinocchio: base twist in the base frame)."""
    return {"base_pos": qs[..., :3], "base_quat": qs[..., 3:7], "q_js": qs[..., 7:],
            "base_lin_vel": vs[..., :3], "base_ang_vel": vs[..., 3:6], "v_js": vs[..., 6:]}


def labelled_dataset(robot, feet, n: int, seed: int) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(seed)
    qs = random_configurations(robot, n, rng)
    vs = rng.normal(size=(n, robot.model.nv))
    rows = [labels(robot, feet, q, v) for q, v in zip(qs, vs)]
    return {**split_state(qs, vs), **{k: np.array([r[k] for r in rows]) for k in rows[0]}}


def relabel(robot, feet, data: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Pinocchio's labels of every (augmented) state of a dataset."""
    qs = np.hstack([data["base_pos"], data["base_quat"], data["q_js"]])
    vs = np.hstack([data["base_lin_vel"], data["base_ang_vel"], data["v_js"]])
    rows = [labels(robot, feet, q, v) for q, v in zip(qs, vs)]
    return {k: np.array([r[k] for r in rows]) for k in rows[0]}


def relative(reference: np.ndarray, value: np.ndarray) -> float:
    return float(np.abs(reference - value).max() / max(np.abs(reference).max(), 1e-300))


def tolerance(element) -> float:
    """EXACT_REL for exact elements; else the element's largest recorded residual.

    The acceptance residual alone does not bound the labels: Solo12's r180_y is equivariant to
    1.3e-4 in its mass matrices but its hind shoulders' products of inertia (inertia residual 0.23)
    move the angular momentum by 3e-3, and Bolt's joint origins (parameters) its feet by 1e-4.
    """
    if element.status == "exact":
        return EXACT_REL
    return max(EXACT_REL, max(element.verification.residuals.values()))


def block(data: dict[str, np.ndarray], k: int, n: int) -> dict[str, np.ndarray]:
    return {name: x[k * n:(k + 1) * n] for name, x in data.items() if name not in ("element", "element_names")}


# ----------------------------------------------------------------------------- physics
def test_augmented_labels_are_what_pinocchio_computes(robot_group):
    name, group, robot = robot_group
    if name in EXACTLY_SYMMETRIC:
        assert all(e.status == "exact" for e in group.elements), [(e.name, e.status) for e in group.elements]
    feet = feet_frames(group, robot)
    n = 24
    data = labelled_dataset(robot, feet, n, seed=3)
    out = augment(data, group, {**STATE, **LABELS}, elements="all")
    assert len(out["element"]) == group.order * n
    for k, element in enumerate(group.elements):
        augmented = block(out, k, n)
        recomputed = relabel(robot, feet, augmented)
        tol = tolerance(element)
        for label in (*LABELS, "feet_pos"):
            err = relative(recomputed[label], augmented[label])
            assert err <= tol, f"{name} {element.name} ({element.status}) {label}: {err:.2e} > {tol:.2e}"
        # invariants stay unchanged: the augmented energy is the original one
        np.testing.assert_array_equal(augmented["kinetic_energy"], data["kinetic_energy"])


def test_histories_and_full_configurations_augment_like_single_frames(tmp_path):
    """N x T x d histories act frame by frame; pinocchio's full q and v as one direct sum each."""
    group = identify(factory.write(tmp_path, "tripod", factory.star(3, chiral=0.02)), samples=64)
    robot = group.pinocchio_robot
    feet = feet_frames(group, robot)
    n, frames = 6, 5
    flat = labelled_dataset(robot, feet, n * frames, seed=5)
    history = {k: x.reshape(n, frames, *x.shape[1:]) for k, x in flat.items()}
    out = augment(history, group, {**STATE, **LABELS}, elements="all")
    assert out["q_js"].shape == (group.order * n, frames, robot.nq_js)
    for k, element in enumerate(group.elements):
        augmented = {name: x.reshape(n * frames, *x.shape[2:]) for name, x in block(out, k, n).items()}
        recomputed = relabel(robot, feet, augmented)
        for label in ("lin_mom", "ang_mom", "feet_pos", "kinetic_energy"):
            assert relative(recomputed[label], augmented[label]) <= EXACT_REL, (element.name, label)
    full = {"q": np.hstack([flat["base_pos"], flat["base_quat"], flat["q_js"]]),
            "v": np.hstack([flat["base_lin_vel"], flat["base_ang_vel"], flat["v_js"]])}
    whole = augment(full, group, {"q": "R3+quat+Q_js", "v": "R3+R3_pseudo+TqQ_js"})
    parts = augment({k: flat[k] for k in split_state(full["q"], full["v"])}, group, STATE)
    np.testing.assert_array_equal(whole["q"], np.hstack([parts["base_pos"], parts["base_quat"], parts["q_js"]]))
    np.testing.assert_array_equal(whole["v"], np.hstack([parts["base_lin_vel"], parts["base_ang_vel"],
                                                         parts["v_js"]]))


def test_orientations_conjugate_like_act_q(robot_group):
    """quat, quat_wxyz and rotmat against transform.act_q (pinocchio's R R_B R^T -> quaternion)."""
    _, group, robot = robot_group
    rng = np.random.default_rng(1)
    qs = random_configurations(robot, 16, rng)
    xyzw = qs[:, 3:7]
    rotations = np.array([pin.Quaternion(*np.roll(x, 1)).matrix() for x in xyzw])
    data = {"xyzw": xyzw, "wxyz": np.roll(xyzw, 1, axis=1), "matrix": rotations,
            "flat": rotations.reshape(-1, 9)}
    out = augment(data, group, {"xyzw": "quat", "wxyz": "quat_wxyz", "matrix": "rotmat", "flat": "rotmat"}, elements="all")
    for k, element in enumerate(group.elements):
        got = block(out, k, len(qs))
        expected = np.array([pin.Quaternion(*np.roll(q[3:7], 1)).matrix()
                             for q in act_q(robot, element.R, element.action, qs)])
        from_xyzw = np.array([pin.Quaternion(x[3], *x[:3]).matrix() for x in got["xyzw"]])
        for value in (from_xyzw, got["matrix"], got["flat"].reshape(-1, 3, 3)):
            np.testing.assert_allclose(value, expected, atol=1e-12)
        np.testing.assert_allclose(np.linalg.det(got["matrix"]), 1.0, atol=1e-12)  # proper, even for det R = -1
        np.testing.assert_array_equal(got["wxyz"], np.roll(got["xyzw"], 1, axis=1))
        np.testing.assert_array_equal(got["xyzw"][:, 3], xyzw[:, 3])  # w kept: no hemisphere flip


@pytest.mark.parametrize("spec", ["quat", "quat_wxyz", "rotmat", "R3+quat+TqQ_js", "legs*R3_pseudo+rotmat"])
def test_field_representations_are_homomorphisms(robot_group, spec):
    _, group, _ = robot_group
    rep = field_representation(group, spec)
    cayley = group.cayley
    for a in range(group.order):
        for b in range(group.order):
            np.testing.assert_allclose(rep.matrices[a] @ rep.matrices[b], rep.matrices[cayley[a, b]], atol=1e-12)
        np.testing.assert_allclose(rep.matrices[a] @ rep.matrices[a].T, np.eye(rep.dim), atol=1e-12)


# ----------------------------------------------------------------------------- round trip
def every_kind_of_field(group, n: int, rng) -> tuple[dict[str, np.ndarray], dict[str, str]]:
    nq = group.rep("Q_js").dim
    nv = group.rep("TqQ_js").dim
    legs = group.rep("legs").dim
    quats = rng.normal(size=(n, 4))
    quats /= np.linalg.norm(quats, axis=1, keepdims=True)
    matrices = np.array([pin.Quaternion(*np.roll(x, 1)).matrix() for x in quats])
    arrays = {
        "q_js": rng.uniform(-np.pi, np.pi, (n, nq)), "v_js": rng.normal(size=(n, nv)),
        "tau": rng.normal(size=(n, nv)), "base_lin_vel": rng.normal(size=(n, 3)),
        "base_ang_vel": rng.normal(size=(n, 3)), "feet_pos": rng.normal(size=(n, 4, 3 * legs)),
        "contact": rng.random((n, legs)) > 0.5, "quat": quats, "quat_wxyz": np.roll(quats, 1, axis=1),
        "rotmat": matrices, "rotmat_history": matrices.reshape(n, 1, 3, 3).repeat(2, axis=1),
        "point": np.hstack([rng.normal(size=(n, 3)), np.ones((n, 1))]),
        "q": np.hstack([rng.normal(size=(n, 3)), quats, rng.uniform(-np.pi, np.pi, (n, nq))]),
        "energy": rng.random(n), "terrain": rng.integers(0, 5, (n, 2, 3)),
    }
    fields = {"quat": "quat", "quat_wxyz": "quat_wxyz", "rotmat": "rotmat", "rotmat_history": "rotmat",
              "point": "E3", "q": "R3+quat+Q_js", "energy": "invariant", "terrain": "invariant"}
    return arrays, fields


def test_round_trip_recovers_the_data(robot_group):
    """g^-1 applied to the copy for g gives the data back (angles modulo 2 pi)."""
    _, group, _ = robot_group
    n = 40
    arrays, fields = every_kind_of_field(group, n, np.random.default_rng(2))
    out = augment(arrays, group, fields, elements="all")
    np.testing.assert_array_equal(out["element"], np.repeat(np.arange(group.order), n))
    assert list(out["element_names"]) == group.names
    inverses = group.finite_group.inverses
    for k, element in enumerate(group.elements):
        copy = block(out, k, n)
        back = augment(copy, group, fields, elements=[group.names[inverses[k]]])
        position = 0 if inverses[k] == 0 else 1
        for name, original in arrays.items():
            recovered = back[name][position * n:(position + 1) * n]
            assert recovered.dtype == out[name].dtype and recovered.shape == original.shape
            diff = recovered.astype(float) - original
            spec = fields.get(name, DEFAULT_FIELDS.get(name))
            periodic = field_representation(group, spec).periodic if spec != "invariant" else [False]
            if np.any(periodic):
                diff[..., periodic] = (diff[..., periodic] + np.pi) % (2 * np.pi) - np.pi
            scale = max(1.0, np.abs(original).max())
            assert np.abs(diff).max() <= ROUND_TRIP * scale, (element.name, name, np.abs(diff).max())


def test_identity_block_is_the_original_data(solo12_group):
    arrays, fields = every_kind_of_field(solo12_group, 10, np.random.default_rng(4))
    out = augment(arrays, solo12_group, fields, elements="s_xz,r180_z")
    assert out["element"].tolist() == [0] * 10 + [3] * 10 + [6] * 10
    assert list(out["element_names"][[0, 3, 6]]) == ["e", "s_xz", "r180_z"]
    for name, x in arrays.items():
        np.testing.assert_array_equal(out[name][:10], x)
        assert out[name].shape == (30, *x.shape[1:])


def test_orbit_is_every_element_applied(solo12_group):
    rep = solo12_group.rep("legs*R3")
    x = np.random.default_rng(0).normal(size=(5, 3, rep.dim))
    result = orbit(x, rep)
    assert result.shape == (solo12_group.order, 5, 3, rep.dim)
    out = augment({"feet_pos": x}, solo12_group, elements="all")
    np.testing.assert_allclose(result.reshape(-1, 3, rep.dim), out["feet_pos"], atol=1e-15)
    assert orbit(x[0, 0], rep).shape == (solo12_group.order, rep.dim)
    with pytest.raises(FieldError, match="must be 12 long"):
        orbit(np.zeros((2, 5)), rep)


def test_dtypes(solo12_group):
    """Floats keep their precision; integers survive pure permutations and become floats otherwise."""
    rng = np.random.default_rng(0)
    arrays = {"v_js": rng.normal(size=(4, 12)).astype(np.float32), "contact": rng.integers(0, 2, (4, 4)),
              "tau": rng.integers(-5, 5, (4, 12)), "flags": rng.random((4, 4)) > 0.5}
    out = augment(arrays, solo12_group, {"flags": "legs"})
    assert out["v_js"].dtype == np.float32 and out["contact"].dtype == arrays["contact"].dtype
    assert out["flags"].dtype == bool and out["tau"].dtype == np.float64
    assert out["element"].dtype == np.int64


def test_nan_does_not_spread_under_signed_permutations(solo12_group):
    v = np.zeros((3, 12))
    v[1, 4] = np.nan
    out = augment({"v_js": v}, solo12_group, elements="all")
    rep = solo12_group.rep("TqQ_js")
    for k in range(solo12_group.order):
        rows, cols = np.nonzero(np.isnan(out["v_js"][3 * k:3 * k + 3]))
        assert rows.tolist() == [1] and cols.tolist() == np.flatnonzero(rep.matrices[k][:, 4]).tolist()


# ----------------------------------------------------------------------------- errors
def test_unmapped_fields_are_refused_with_the_syntax(solo12_group):
    with pytest.raises(FieldError) as info:
        augment({"q_js": np.zeros((2, 12)), "imu": np.zeros((2, 3)), "score": np.zeros(2)}, solo12_group)
    message = str(info.value)
    assert "imu (2, 3), score (2,)" in message and "fields={'NAME': 'REP'}" in message and "q_js" in message


def test_unknown_representation_lists_the_valid_names(solo12_group):
    with pytest.raises(FieldError) as info:
        augment({"imu": np.zeros((2, 3))}, solo12_group, ["imu=R3_axial"])
    message = str(info.value)
    assert "unknown representation 'R3_axial'" in message
    for name in ("R3_pseudo", "legs*R3", "quat", "rotmat", "TqQ_js"):
        assert name in message


@pytest.mark.parametrize(("arrays", "fields", "message"), [
    ({"q_js": np.zeros((2, 11))}, {}, "11 values per sample (shape (2, 11)) but Q_js has dimension 12"),
    ({"q_js": np.zeros((2, 19))}, {}, "map it with fields={'NAME': 'R3+quat+Q_js'}"),
    ({"v": np.zeros((2, 18))}, {"v": "TqQ_js"}, "map it with fields={'NAME': 'R3+R3_pseudo+TqQ_js'}"),
    ({"feet_pos": np.zeros((2, 7, 3))}, {}, "3 values per frame (shape (2, 7, 3)) but legs*R3 has dimension 12"),
    ({"o": np.zeros((2, 3, 4))}, {"o": "rotmat"}, "but rotmat has dimension 9"),
    ({"e": np.zeros(2)}, {"e": "R3"}, "1 value per sample (shape (2,)) but R3 has dimension 3"),
    ({"v_js": np.zeros((2, 12)), "tau": np.zeros((3, 12))}, {}, "different numbers of samples (v_js 2, tau 3)"),
    ({"element": np.zeros(2)}, {"element": "invariant"}, "reserved"),
    ({"dt": np.float64(0.01)}, {"dt": "invariant"}, "a scalar"),
    ({"who": np.array(["a", "b"])}, {"who": "invariant"}, "not numbers"),
    ({"v_js": np.zeros((2, 12))}, {"tau": "TqQ_js"}, "no array 'tau' in the data (arrays: v_js)"),
    ({"o": np.zeros((2, 12))}, {"o": "legs*quat"}, "cannot be in a product"),
    ({"o": np.zeros((2, 12))}, {"o": "Q_js*R3"}, "affine"),
    ({}, {}, "no arrays"),
])
def test_bad_fields_say_what_to_do(solo12_group, arrays, fields, message):
    with pytest.raises(FieldError) as info:
        plan_augmentation(arrays, solo12_group, fields)
    assert message in str(info.value)


def test_every_problem_is_reported_at_once(solo12_group):
    with pytest.raises(FieldError) as info:
        plan_augmentation({"q_js": np.zeros((2, 3)), "v_js": np.zeros((2, 4)), "x": np.zeros(2)}, solo12_group)
    assert len(info.value.problems) == 3


@pytest.mark.parametrize(("items", "message"), [
    (["q_js"], "expected NAME=REP"), (["=R3"], "expected NAME=REP"), (["a=R3", "a=TqQ_js"], "mapped twice")])
def test_field_syntax(items, message):
    with pytest.raises(FieldError, match=message):
        parse_fields(items)
    assert parse_fields(["a = R3", "b=legs*R3", "a=R3"]) == {"a": "R3", "b": "legs*R3"}


def test_unknown_elements(solo12_group):
    with pytest.raises(UnknownElement, match="no element s_zz in solo12's group; elements: e, s_xy"):
        augment({"v_js": np.zeros((1, 12))}, solo12_group, elements=["s_xz", "s_zz"])


# ----------------------------------------------------------------------------- streaming file
def test_streamed_file_equals_the_in_memory_result(tmp_path, solo12_group):
    arrays, fields = every_kind_of_field(solo12_group, 37, np.random.default_rng(6))
    path = tmp_path / "out.npz"
    plan = write_augmented(path, arrays, solo12_group, fields, chunk=5, elements="all")
    assert plan.n_out == 8 * 37
    loaded = load_arrays(path)  # allow_pickle=False
    expected = augment(arrays, solo12_group, fields, elements="all")
    assert sorted(loaded) == sorted(expected)
    for name, x in expected.items():
        assert loaded[name].dtype == x.dtype
        np.testing.assert_array_equal(loaded[name], x)
    assert [p.name for p in tmp_path.iterdir()] == ["out.npz"]


def test_a_failed_write_leaves_no_file(tmp_path, solo12_group, monkeypatch):
    arrays = {"v_js": np.zeros((3, 12)), "tau": np.zeros((3, 12))}
    with pytest.raises(FieldError):
        write_augmented(tmp_path / "out.npz", {"x": np.zeros(3)}, solo12_group)
    with pytest.raises(FieldError, match="name it out.npz"):
        write_augmented(tmp_path / "out.h5", arrays, solo12_group)
    calls = []
    original = augment_module._write_member

    def failing(*args):
        calls.append(args[1])
        if len(calls) == 2:
            raise OSError("disk full")
        return original(*args)

    monkeypatch.setattr(augment_module, "_write_member", failing)
    with pytest.raises(OSError, match="disk full"):
        write_augmented(tmp_path / "out.npz", arrays, solo12_group)
    assert list(tmp_path.iterdir()) == []


def test_streaming_memory_is_bounded_by_the_chunk(tmp_path, solo12_group):
    arrays = {"v_js": np.random.default_rng(0).normal(size=(20000, 12)), "feet_pos": np.zeros((20000, 12))}
    tracemalloc.start()
    try:
        plan = write_augmented(tmp_path / "big.npz", arrays, solo12_group, chunk=500, elements="all")
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert plan.output_bytes == 2 * 8 * 20000 * 12 * 8
    assert peak < 0.05 * plan.output_bytes, (peak, plan.output_bytes)


def test_a_pickled_file_is_refused(tmp_path):
    path = tmp_path / "pickled.npz"
    np.savez(path, q_js=np.array([{"a": 1}, None], dtype=object))
    with pytest.raises(DataError, match="pickled object array"):
        load_arrays(path)
