"""ROS bags of JointState: read by joint name, augmented into a bag of the same kind, decomposed.

Oracles: the spec's own definition of the joint action ``(g.q)_i = sign_i q[perm_i] + offset_i``
applied by hand to the recorded columns (not morphoid's augmentation kernels), and the NPZ path of
the same samples for decompose.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import morphoid
from morphoid.errors import DataError, MissingDependency

pytest.importorskip("rosbags")
from rosbags.highlevel import AnyReader  # noqa: E402
from rosbags.typesys import Stores, get_typestore  # noqa: E402

from morphoid.augmentation import augment, augment_bag  # noqa: E402
from morphoid.io import rosbag  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
SOLO = ROOT / "robot_specs" / "solo12.symmetry.yaml"
KINDS = ("sqlite3", "mcap", "ros1")


@pytest.fixture(scope="module")
def solo():
    return morphoid.SymmetryGroup.load(SOLO)


def _states(n: int, names: list[str], seed: int = 0):
    rng = np.random.default_rng(seed)
    return rng.uniform(-1, 1, (n, len(names))), rng.normal(size=(n, len(names))), rng.normal(size=(n, len(names)))


def write_bag(path: Path, kind: str, names, q, v, tau, topic="/joint_states", stamps=None, extra_topics=(),
              per_message_names=None) -> Path:
    """A bag written with rosbags itself (ROS 1 or ROS 2 sqlite3/mcap), one JointState per row."""
    from rosbags.rosbag1 import Writer as Writer1
    from rosbags.rosbag2 import StoragePlugin, Writer

    ros1 = kind == "ros1"
    store = get_typestore(Stores.ROS1_NOETIC if ros1 else Stores.ROS2_HUMBLE)
    JS = store.types["sensor_msgs/msg/JointState"]
    Header, Time = store.types["std_msgs/msg/Header"], store.types["builtin_interfaces/msg/Time"]
    stamps = np.arange(len(q)) * 2_500_000 + 1_700_000_000_000_000_000 if stamps is None else stamps
    writer = Writer1(path) if ros1 else Writer(path, version=9, storage_plugin=(
        StoragePlugin.MCAP if kind == "mcap" else StoragePlugin.SQLITE3))
    with writer:
        for name in (topic, *extra_topics):
            c = writer.add_connection(name, JS.__msgtype__, typestore=store)
            for k in range(len(q)):
                sec, nsec = divmod(int(stamps[k]), 1_000_000_000)
                header = Header(seq=k, stamp=Time(sec=sec, nanosec=nsec), frame_id="") if ros1 else \
                    Header(stamp=Time(sec=sec, nanosec=nsec), frame_id="")
                msg_names = per_message_names(k) if per_message_names else list(names)
                order = [list(names).index(m) for m in msg_names]
                msg = JS(header=header, name=msg_names, position=np.ascontiguousarray(q[k, order]),
                         velocity=np.ascontiguousarray(v[k, order]), effort=np.ascontiguousarray(tau[k, order]))
                raw = store.serialize_ros1(msg, JS.__msgtype__) if ros1 else store.serialize_cdr(msg, JS.__msgtype__)
                writer.write(c, 1_000_000_000 + 1_000_000 * k, raw)  # receive time: in order
    return path


def bag_path(tmp_path: Path, kind: str, stem="walk") -> Path:
    return tmp_path / (f"{stem}.bag" if kind == "ros1" else stem)


def read_topics(path: Path) -> dict[str, list]:
    with AnyReader([path], default_typestore=get_typestore(Stores.ROS2_HUMBLE)) as reader:
        out: dict[str, list] = {}
        for c, stamp, raw in reader.messages():
            out.setdefault(c.topic, []).append((stamp, reader.deserialize(raw, c.msgtype)))
    return out


@pytest.mark.parametrize("kind", KINDS)
def test_joints_are_mapped_by_name_whatever_the_published_order(solo, tmp_path, kind):
    names = solo.robot.joint_names
    shuffled = list(np.random.default_rng(1).permutation(names))
    q, v, tau = _states(40, names)
    order = [names.index(n) for n in shuffled]
    path = write_bag(bag_path(tmp_path, kind), kind, shuffled, q[:, order], v[:, order], tau[:, order])
    states = rosbag.read_joint_states(path)
    arrays = rosbag.joint_space_arrays(states, solo.robot.joints)
    assert states.storage == kind and states.topic == "/joint_states"
    np.testing.assert_array_equal(arrays["q_js"], q)
    np.testing.assert_array_equal(arrays["v_js"], v)
    np.testing.assert_array_equal(arrays["tau"], tau)
    np.testing.assert_allclose(states.t, np.arange(40) * 2.5e-3, atol=1e-12)


@pytest.mark.parametrize("kind", KINDS)
def test_augmented_bag_holds_each_image_by_the_joint_action_definition(solo, tmp_path, kind):
    names = solo.robot.joint_names
    shuffled = list(reversed(names))
    q, v, tau = _states(25, names, seed=2)
    order = [names.index(n) for n in shuffled]
    source = write_bag(bag_path(tmp_path, kind), kind, shuffled, q[:, order], v[:, order], tau[:, order])
    out = bag_path(tmp_path, kind, "walk_aug")
    plan, _ = augment_bag(source, solo, out)
    kept = [solo.names[g] for g in plan.elements]
    assert kept == ["e", "s_xz", "s_yz", "r180_z"]  # the gravity-keeping elements of Solo12
    topics = read_topics(out)
    assert set(topics) == {"/joint_states"} | {f"/joint_states/morphoid/{g}" for g in kept[1:]}
    in_memory = augment({"q_js": q, "v_js": v, "tau": tau}, solo, elements="gravity")
    for k, name in enumerate(kept):
        action = solo.element(name).action
        msgs = topics["/joint_states" if name == "e" else f"/joint_states/morphoid/{name}"]
        stamps = [m.header.stamp.sec * 10**9 + m.header.stamp.nanosec for _, m in msgs]
        assert stamps == list(np.arange(25) * 2_500_000 + 1_700_000_000_000_000_000)
        assert all(list(m.name) == shuffled for _, m in msgs)  # the source's order is kept
        position = np.array([m.position for _, m in msgs])[:, np.argsort(order)]  # back to spec order
        velocity = np.array([m.velocity for _, m in msgs])[:, np.argsort(order)]
        np.testing.assert_allclose(position, action.sign * q[:, action.perm] + action.offset, atol=1e-12)
        np.testing.assert_allclose(velocity, action.sign * v[:, action.perm], atol=1e-12)
        np.testing.assert_allclose(position, in_memory["q_js"][k * 25:(k + 1) * 25], atol=1e-12)
    # and the output reads back as a bag of the same kind
    again = rosbag.read_joint_states(out, "/joint_states/morphoid/s_xz")
    assert again.storage == kind and again.samples == 25


def test_continuous_joints_round_trip_as_angles(tmp_path):
    group = morphoid.SymmetryGroup.load(ROOT / "robot_specs" / "double_pendulum_continuous.symmetry.yaml")
    names = group.robot.joint_names
    assert [j.type for j in group.robot.joints] == ["continuous"] * len(names)
    q, v, tau = _states(10, names, seed=3)
    path = write_bag(tmp_path / "dp", "sqlite3", names, 2 * q, v, tau)
    arrays = rosbag.joint_space_arrays(rosbag.read_joint_states(path), group.robot.joints)
    assert arrays["q_js"].shape == (10, 2 * len(names))
    np.testing.assert_allclose(np.arctan2(arrays["q_js"][:, 1], arrays["q_js"][:, 0]), 2 * q[:, 0], atol=1e-12)
    out = tmp_path / "dp_aug"
    augment_bag(path, group, out, elements="all")
    topics = read_topics(out)
    np.testing.assert_allclose([m.position for _, m in topics["/joint_states"]], 2 * q, atol=1e-12)


def _one_line(excinfo) -> str:
    text = str(excinfo.value)
    assert "\n" not in text
    return text


@pytest.mark.parametrize("case, expected", [
    ("missing", "FL_HAA is missing"),
    ("extra", "gripper is not"),
    ("nan", "is nan in message 3"),
    ("unsorted", "stamps go back in time"),
    ("names_change", "message 2 lacks"),
    ("two_topics", "several JointState topics"),
    ("unknown_topic", "no JointState topic '/nope'"),
])
def test_bad_bags_are_one_line_naming_the_bag(solo, tmp_path, case, expected):
    names = solo.robot.joint_names
    q, v, tau = _states(6, names)
    topic, extra, stamps, per_message = None, (), None, None
    if case == "missing":
        names, q, v, tau = names[1:], q[:, 1:], v[:, 1:], tau[:, 1:]
    elif case == "extra":
        names = [*names, "gripper"]
        q, v, tau = (np.column_stack([x, np.zeros(6)]) for x in (q, v, tau))
    elif case == "nan":
        q[3, 4] = np.nan
    elif case == "unsorted":
        stamps = np.array([5, 6, 7, 3, 8, 9]) * 1_000_000
    elif case == "names_change":
        per_message = lambda k: list(names) if k != 2 else list(names[:-1])  # noqa: E731
    elif case == "two_topics":
        extra = ("/other/joint_states",)
    elif case == "unknown_topic":
        topic = "/nope"
    path = tmp_path / "bad"
    if case == "names_change":
        path = write_bag(path, "sqlite3", names, q, v, tau, per_message_names=per_message)
    else:
        path = write_bag(path, "sqlite3", names, q, v, tau, stamps=stamps, extra_topics=extra)
    with pytest.raises(DataError) as excinfo:
        rosbag.joint_space_arrays(rosbag.read_joint_states(path, topic), solo.robot.joints)
    text = _one_line(excinfo)
    assert str(path) in text and expected in text, text


def test_not_a_bag_and_a_truncated_bag_are_refused(tmp_path):
    folder = tmp_path / "plain"
    folder.mkdir()
    with pytest.raises(DataError, match="metadata.yaml"):
        rosbag.read_joint_states(folder)
    broken = tmp_path / "broken.bag"
    broken.write_bytes(b"#ROSBAG V2.0\n" + b"\x00" * 40)
    with pytest.raises(DataError, match="cannot read the bag"):
        rosbag.read_joint_states(broken)


def test_without_rosbags_the_line_names_the_extra(monkeypatch, tmp_path):
    import builtins

    real = builtins.__import__

    def no_rosbags(name, *args, **kwargs):
        if name.startswith("rosbags"):
            raise ImportError(name)
        return real(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_rosbags)
    with pytest.raises(MissingDependency, match=r'pip install "morphoid\[ros\]"'):
        rosbag.read_joint_states(tmp_path / "x.bag")


def test_decompose_reads_a_bag_like_the_same_samples_in_an_npz(solo, tmp_path):
    from morphoid.harmonic.decompose import harmonic_analysis
    from morphoid.io.trajectory import read_trajectory
    from morphoid.robot.load import load_robot

    robot = load_robot("solo12", fixed_base=False)
    names = solo.robot.joint_names
    t = np.arange(50) * 2.5e-3
    q = 0.3 * np.sin(2 * np.pi * 2 * t[:, None] + np.arange(12))
    v = 0.3 * 2 * np.pi * 2 * np.cos(2 * np.pi * 2 * t[:, None] + np.arange(12))
    shuffled = list(np.random.default_rng(4).permutation(names))
    order = [names.index(n) for n in shuffled]
    bag = write_bag(tmp_path / "walk", "mcap", shuffled, q[:, order], v[:, order], np.zeros_like(q),
                    stamps=(t * 1e9).round().astype(np.int64) + 10**18)
    npz = tmp_path / "walk.npz"
    np.savez(npz, q=q, v=v, tau=np.zeros_like(q), t=t)
    a = harmonic_analysis(solo, robot, read_trajectory(bag, robot))
    b = harmonic_analysis(solo, robot, read_trajectory(npz, robot))
    np.testing.assert_allclose(a.kinetic_energy, b.kinetic_energy, rtol=1e-9, atol=1e-15)


# ----------------------------------------------------------------------------- the commands
def _cli():
    from typer.testing import CliRunner

    from morphoid.cli.app import app
    return CliRunner(), app


@pytest.mark.parametrize("kind", ["ros1", "mcap"])
def test_augment_command_writes_a_bag_of_the_same_kind(solo, tmp_path, kind):
    runner, app = _cli()
    names = solo.robot.joint_names
    q, v, tau = _states(8, names, seed=5)
    source = write_bag(bag_path(tmp_path, kind), kind, names, q, v, tau)
    result = runner.invoke(app, ["augment", str(source), "-s", str(SOLO)])
    assert result.exit_code == 0, result.output
    out = tmp_path / ("walk.augmented.bag" if kind == "ros1" else "walk_augmented")
    assert "joints mapped by name" in result.output and out.exists()
    topics = read_topics(out)
    assert sorted(topics) == sorted(["/joint_states", *(f"/joint_states/morphoid/{g}" for g in ("s_xz", "s_yz", "r180_z"))])
    again = runner.invoke(app, ["augment", str(source), "-s", str(SOLO)])  # the folder exists now
    assert (again.exit_code == 2) == (kind != "ros1")


def test_decompose_command_reads_a_bag_topic_and_refuses_topic_for_arrays(solo, tmp_path):
    runner, app = _cli()
    names = solo.robot.joint_names
    t = np.arange(30) * 0.01
    q = 0.2 * np.sin(6 * t[:, None] + np.arange(12))
    bag = write_bag(tmp_path / "walk", "sqlite3", names, q, 1.2 * np.cos(6 * t[:, None] + np.arange(12)), 0 * q,
                    extra_topics=("/other",), stamps=(t * 1e9).astype(np.int64) + 10**18)
    two = runner.invoke(app, ["decompose", str(bag), "-s", str(SOLO)])
    assert two.exit_code == 2 and "several JointState topics" in two.output and "--topic" in two.output, two.output
    ok = runner.invoke(app, ["decompose", str(bag), "-s", str(SOLO), "--topic", "/joint_states", "--format", "json"])
    assert ok.exit_code == 0, ok.output
    npz = tmp_path / "walk.npz"
    np.savez(npz, q=q, v=q)
    refused = runner.invoke(app, ["decompose", str(npz), "-s", str(SOLO), "--topic", "/joint_states"])
    assert refused.exit_code == 2 and "is for ROS bags" in refused.output


def _with_odometry(path: Path, names, q, v, stamps, odom_stamps, base):
    """A ROS 2 bag with JointState and nav_msgs/Odometry (base(stamp) gives p, quat, lin, ang at a stamp [ns])."""
    from rosbags.rosbag2 import StoragePlugin, Writer

    store = get_typestore(Stores.ROS2_HUMBLE)
    JS, Od = store.types["sensor_msgs/msg/JointState"], store.types["nav_msgs/msg/Odometry"]
    T = store.types
    Header, Time = T["std_msgs/msg/Header"], T["builtin_interfaces/msg/Time"]

    def header(stamp):
        sec, nsec = divmod(int(stamp), 1_000_000_000)
        return Header(stamp=Time(sec=sec, nanosec=nsec), frame_id="odom")

    with Writer(path, version=9, storage_plugin=StoragePlugin.SQLITE3) as writer:
        cj = writer.add_connection("/joint_states", JS.__msgtype__, typestore=store)
        co = writer.add_connection("/odom", Od.__msgtype__, typestore=store)
        for k, stamp in enumerate(stamps):
            msg = JS(header=header(stamp), name=list(names), position=q[k], velocity=v[k], effort=np.zeros(0))
            writer.write(cj, int(stamp), store.serialize_cdr(msg, JS.__msgtype__))
        cov = np.zeros(36)
        for stamp in odom_stamps:
            p, quat, lin, ang = base(int(stamp))
            pose = T["geometry_msgs/msg/PoseWithCovariance"](pose=T["geometry_msgs/msg/Pose"](
                position=T["geometry_msgs/msg/Point"](x=p[0], y=p[1], z=p[2]),
                orientation=T["geometry_msgs/msg/Quaternion"](x=quat[0], y=quat[1], z=quat[2], w=quat[3])),
                covariance=cov)
            twist = T["geometry_msgs/msg/TwistWithCovariance"](twist=T["geometry_msgs/msg/Twist"](
                linear=T["geometry_msgs/msg/Vector3"](x=lin[0], y=lin[1], z=lin[2]),
                angular=T["geometry_msgs/msg/Vector3"](x=ang[0], y=ang[1], z=ang[2])), covariance=cov)
            msg = Od(header=header(stamp), child_frame_id="base_link", pose=pose, twist=twist)
            writer.write(co, int(stamp), store.serialize_cdr(msg, Od.__msgtype__))
    return path


def test_an_odometry_topic_supplies_the_floating_base(solo, tmp_path):
    import pinocchio as pin

    from morphoid.harmonic.decompose import harmonic_analysis
    from morphoid.io.trajectory import read_trajectory
    from morphoid.robot.load import load_robot

    robot = load_robot("solo12")
    names = solo.robot.joint_names
    t = np.arange(30) * 0.01
    q = 0.3 * np.sin(4 * t[:, None] + np.arange(12))
    v = 1.2 * np.cos(4 * t[:, None] + np.arange(12))
    yaw = 0.2 * t  # a slow turn: the quaternion is exact at every stamp, and linear signals interpolate exactly

    def base(s):
        half = 0.1 * s
        return [0.1 * s, 0.0, 0.3], [0.0, 0.0, np.sin(half), np.cos(half)], [0.5 + s, 0.1, 0.0], [0.0, 0.0, 0.2]

    stamps = (t * 1e9).round().astype(np.int64) + 10**18
    odom = np.arange(-2, 62) * 5_000_000 + 10**18  # twice as fast, starting earlier
    bag = _with_odometry(tmp_path / "walk", names, q, v, stamps, odom, lambda stamp: base((stamp - 10**18) / 1e9))
    trajectory = read_trajectory(bag, robot, base_topic="/odom")
    assert trajectory.q_full and trajectory.v_full
    expected_q = np.column_stack([0.1 * t, 0 * t, 0.3 + 0 * t, 0 * t, 0 * t, np.sin(yaw / 2), np.cos(yaw / 2), q])
    expected_v = np.column_stack([0.5 + t, 0.1 + 0 * t, 0 * t, 0 * t, 0 * t, 0.2 + 0 * t, v])
    np.testing.assert_allclose(trajectory.q, expected_q, atol=1e-9)
    np.testing.assert_allclose(trajectory.v, expected_v, atol=1e-9)
    analysis = harmonic_analysis(solo, robot, trajectory)
    model, data = robot.model, robot.model.createData()
    for k in (0, 17, 29):  # independent oracle: 1/2 v^T M(q) v with pinocchio's CRBA
        M = pin.crba(model, data, expected_q[k])
        M = np.triu(M) + np.triu(M, 1).T
        assert analysis.kinetic_energy_total[k] == pytest.approx(0.5 * expected_v[k] @ M @ expected_v[k], rel=1e-9)
    with pytest.raises(DataError, match="not nav_msgs/Odometry"):
        read_trajectory(bag, robot, base_topic="/joint_states")
    short = _with_odometry(tmp_path / "short", names, q, v, stamps, odom[10:], lambda stamp: base((stamp - 10**18) / 1e9))
    with pytest.raises(DataError, match="record both over the same interval"):
        read_trajectory(short, robot, base_topic="/odom")
