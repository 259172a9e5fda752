"""ROS bags of ``sensor_msgs/JointState``: read by joint name, write mirrored copies.

Read with `rosbags <https://gitlab.com/ternaris/rosbags>`_ (pure Python, no ROS install; the
optional extra ``morphoid[ros]``): a ROS 1 ``.bag``, or a ROS 2 bag (its folder, with
``metadata.yaml``, or its ``.db3`` / ``.mcap`` file). One topic of type ``sensor_msgs/JointState``
gives, per message, positions [rad or m], velocities and efforts for *named* joints; they are
mapped by name onto the spec's joint order (pinocchio's), so the order in which a driver
publishes its joints never matters. Time is the messages' header stamps (the bag's receive time
where every header stamp is zero), in seconds from the first message.

Every problem (no such topic, several candidate topics, a joint missing from or unknown to the
robot, names that change between messages, NaN values, stamps that go back in time) is one
:class:`~morphoid.errors.DataError` naming the bag, the topic and the fix.
"""

from __future__ import annotations

import os
import shutil
import tempfile
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from morphoid.errors import DataError, MissingDependency
from morphoid.io.arrays import joint_columns

JOINT_STATE = "sensor_msgs/msg/JointState"
_ROS1_ALIASES = {"sensor_msgs/JointState", JOINT_STATE}
FIELDS = ("position", "velocity", "effort")
BAG_SUFFIXES = (".bag", ".mcap", ".db3")
MIRROR_TOPIC = "{topic}/morphoid/{element}"  # where augment writes the image of ``topic`` under an element


@dataclass(frozen=True, eq=False)
class JointStates:
    """N messages of one JointState topic, columns in ``joint_names`` order.

    ``position``, ``velocity``, ``effort`` are ``(N, n)`` or None when the messages leave the field
    empty; ``t`` [s] from the first message, ``stamps`` the original nanoseconds (header stamps, or
    receive times) so that a written copy keeps them.
    """

    source: str
    topic: str
    joint_names: tuple[str, ...]
    t: np.ndarray
    stamps: np.ndarray
    position: np.ndarray | None
    velocity: np.ndarray | None
    effort: np.ndarray | None
    storage: str  # ros1 | sqlite3 | mcap

    @property
    def samples(self) -> int:
        """N."""
        return len(self.t)


def is_bag(path: str | Path) -> bool:
    """A ROS 1 ``.bag``, a ROS 2 ``.db3``/``.mcap`` file, or a ROS 2 bag folder (``metadata.yaml``)."""
    path = Path(path)
    if path.is_dir():
        return (path / "metadata.yaml").is_file()
    return path.suffix.lower() in BAG_SUFFIXES


def _rosbags():
    try:
        import rosbags.highlevel  # noqa: F401
        import rosbags.typesys  # noqa: F401
    except ImportError:
        raise MissingDependency("reading a ROS bag", "ros", "rosbags") from None
    import rosbags
    return rosbags


def _bag_paths(path: Path) -> tuple[list[Path], str]:
    """What rosbags' AnyReader opens (the bag folder for ROS 2), and the storage kind."""
    if path.is_dir():
        if not (path / "metadata.yaml").is_file():
            raise DataError(f"{path}: a folder without metadata.yaml is not a ROS 2 bag; pass the bag's folder or file")
        storage = "mcap" if any(path.glob("*.mcap")) else "sqlite3"
        return [path], storage
    if not path.is_file():
        raise DataError(f"{path}: no such file")
    suffix = path.suffix.lower()
    if suffix == ".bag":
        return [path], "ros1"
    if suffix in (".mcap", ".db3"):
        if (path.parent / "metadata.yaml").is_file():
            return [path.parent], "mcap" if suffix == ".mcap" else "sqlite3"
        raise DataError(f"{path}: a ROS 2 bag file without the metadata.yaml of its folder; pass the bag's folder "
                        "as ros2 bag record wrote it")
    raise DataError(f"{path}: not a ROS bag (.bag, a ROS 2 bag folder, .db3 or .mcap)")


def read_joint_states(path: str | Path, topic: str | None = None) -> JointStates:
    """The JointState messages of ``topic`` (the bag's only JointState topic when None)."""
    path = Path(path)
    rb = _rosbags()
    from rosbags.highlevel import AnyReader
    from rosbags.typesys import Stores, get_typestore

    paths, storage = _bag_paths(path)
    try:
        with AnyReader(paths, default_typestore=get_typestore(Stores.ROS2_HUMBLE)) as reader:
            connections = [c for c in reader.connections if c.msgtype in _ROS1_ALIASES]
            topics = sorted({c.topic for c in connections})
            if topic is None:
                if len(topics) != 1:
                    listing = ", ".join(topics) or "none"
                    what = "several JointState topics" if topics else "no sensor_msgs/JointState topic"
                    raise DataError(f"{path}: {what} ({listing}); name the one to read with topic='/TOPIC'")
                topic = topics[0]
            chosen = [c for c in connections if c.topic == topic]
            if not chosen:
                every = sorted({f"{c.topic} ({c.msgtype})" for c in reader.connections}) or ["none"]
                raise DataError(f"{path}: no JointState topic {topic!r} (topics: {', '.join(every)}); "
                                "pass one of its JointState topics as topic='/TOPIC'")
            messages = reader.messages(connections=chosen)
            rows = [(stamp, reader.deserialize(raw, c.msgtype)) for c, stamp, raw in messages]
    except DataError:
        raise
    except (rb.highlevel.AnyReaderError, OSError, ValueError, KeyError, AssertionError) as e:
        raise DataError(f"{path}: cannot read the bag ({e}); is it a complete ROS bag?") from e
    except Exception as e:  # rosbags raises its own error per storage plugin
        if type(e).__module__.startswith("rosbags"):
            raise DataError(f"{path}: cannot read the bag ({e}); is it a complete ROS bag?") from e
        raise
    return _columns(path, topic, rows, storage)


def _columns(path: Path, topic: str, rows: list, storage: str) -> JointStates:
    where = f"{path}: topic {topic}"
    if not rows:
        raise DataError(f"{where}: has no messages; record some joint states")
    names = tuple(str(n) for n in rows[0][1].name)
    if not names:
        raise DataError(f"{where}: the first message names no joints; publish JointState.name")
    if len(set(names)) != len(names):
        twice = sorted({n for n in names if names.count(n) > 1})
        raise DataError(f"{where}: joint {', '.join(twice)} named twice in one message; each joint once")
    index = {n: k for k, n in enumerate(names)}
    n, count = len(names), len(rows)
    values = {f: np.full((count, n), np.nan) for f in FIELDS}
    present = {f: True for f in FIELDS}
    stamps = np.empty(count, dtype=np.int64)
    received = np.empty(count, dtype=np.int64)
    for k, (log_time, msg) in enumerate(rows):
        here = [str(x) for x in msg.name]
        if len(here) != n or set(here) != set(names):
            missing, extra = sorted(set(names) - set(here)), sorted(set(here) - set(names))
            change = "; ".join(p for p in (f"lacks {', '.join(missing)}" if missing else "",
                                            f"adds {', '.join(extra)}" if extra else "") if p)
            raise DataError(f"{where}: message {k} {change} (the first message names {n} joints); "
                            "record every joint in every message")
        order = [index[x] for x in here]
        for f in FIELDS:
            data = np.asarray(getattr(msg, f), dtype=float)
            if data.size == 0:
                present[f] = False
            elif data.size != n:
                raise DataError(f"{where}: message {k} has {data.size} {f} values for {n} joint names; "
                                "give one per joint or none")
            else:
                values[f][k, order] = data
        stamps[k] = int(msg.header.stamp.sec) * 1_000_000_000 + int(msg.header.stamp.nanosec)
        received[k] = int(log_time)
    if not stamps.any():
        stamps = received  # drivers that leave the header empty: the recorder's clock
    back = np.flatnonzero(np.diff(stamps) < 0)
    if len(back):
        raise DataError(f"{where}: stamps go back in time at message {int(back[0]) + 1} ({len(back)} times); "
                        "sort the messages by stamp (or record with one clock)")
    out = {}
    for f in FIELDS:
        if not present[f]:
            out[f] = None
            continue
        bad = ~np.isfinite(values[f])
        if bad.any():
            k, j = np.argwhere(bad)[0]
            raise DataError(f"{where}: {f} of joint {names[j]} is {values[f][k, j]} in message {int(k)} "
                            f"({int(bad.any(axis=1).sum())} messages have NaN or inf); drop or repair them")
        out[f] = values[f]
    t = (stamps - stamps[0]) / 1e9
    return JointStates(str(path), topic, names, t, stamps, out["position"], out["velocity"], out["effort"], storage)


def joint_space_arrays(states: JointStates, joints: Sequence[tuple]) -> dict[str, np.ndarray]:
    """``q_js`` (pinocchio's joint-space coordinates), ``v_js`` and ``tau`` in the spec's joint order.

    ``joints`` are a spec's ``RobotInfo.joints`` (name, type, nq, nv); a continuous joint's angle
    becomes its (cos, sin) pair. Ball and other multi-DoF joints have no JointState column.
    """
    where = f"{states.source}: topic {states.topic}"
    multi = [name for name, kind, _, nv in joints if int(nv) != 1]
    if multi:
        raise DataError(f"{where}: joint {', '.join(multi)} has several degrees of freedom, which JointState "
                        "cannot carry; use arrays (.npz) for this robot")
    index = joint_columns(states.joint_names, [j[0] for j in joints], where)
    out = {}
    if states.position is not None:
        q = states.position[:, index]
        columns = []
        for k, (_, kind, _, _) in enumerate(joints):
            columns += [np.cos(q[:, k]), np.sin(q[:, k])] if kind == "continuous" else [q[:, k]]
        out["q_js"] = np.column_stack(columns) if columns else np.zeros((states.samples, 0))
    if states.velocity is not None:
        out["v_js"] = states.velocity[:, index]
    if states.effort is not None:
        out["tau"] = states.effort[:, index]
    if not out:
        raise DataError(f"{where}: every message leaves position, velocity and effort empty; nothing to read")
    return out


def joint_angles(q_js: np.ndarray, joints: Sequence[tuple]) -> np.ndarray:
    """Back from joint-space coordinates to one angle (or position) per joint."""
    columns, c = [], 0
    for _, kind, nq, _ in joints:
        if kind == "continuous":
            columns.append(np.arctan2(q_js[:, c + 1], q_js[:, c]))
        else:
            columns.append(q_js[:, c])
        c += int(nq)
    return np.column_stack(columns) if columns else np.zeros((len(q_js), 0))


def write_joint_states(path: str | Path, states: JointStates, copies: Mapping[str, Mapping[str, np.ndarray]],
                       joints: Sequence[tuple]) -> Path:
    """A bag (the source's storage) with ``states.topic`` once per entry of ``copies``.

    ``copies`` maps an element name to its arrays (``q_js``, ``v_js``, ``tau`` in the spec's joint
    order, as :func:`joint_space_arrays` gives them); the identity ``"e"`` is written on the
    original topic, every other element on ``MIRROR_TOPIC``, with the original stamps and the
    source's joint-name order. The bag is written beside its destination and renamed into place.
    """
    _rosbags()
    from rosbags.typesys import Stores, get_typestore

    path = Path(path)
    index = joint_columns(states.joint_names, [j[0] for j in joints], f"{states.source}: topic {states.topic}")
    inverse = np.argsort(index)  # spec order -> the source's order
    ros1 = states.storage == "ros1"
    store = get_typestore(Stores.ROS1_NOETIC if ros1 else Stores.ROS2_HUMBLE)
    JointState = store.types[JOINT_STATE]
    Header, Time = store.types["std_msgs/msg/Header"], store.types["builtin_interfaces/msg/Time"]
    tmp = Path(tempfile.mkdtemp(prefix=f".{path.name}.", dir=path.parent))
    target = tmp / path.name
    try:
        writer = _writer(target, states.storage)
        with writer:
            for element, arrays in copies.items():
                topic = states.topic if element == "e" else MIRROR_TOPIC.format(topic=states.topic, element=element)
                connection = writer.add_connection(topic, JointState.__msgtype__, typestore=store)
                fields = {"position": joint_angles(arrays["q_js"], joints) if "q_js" in arrays else None,
                          "velocity": arrays.get("v_js"), "effort": arrays.get("tau")}
                for k, stamp in enumerate(states.stamps):
                    sec, nsec = divmod(int(stamp), 1_000_000_000)
                    header = (Header(seq=k, stamp=Time(sec=sec, nanosec=nsec), frame_id="") if ros1 else
                              Header(stamp=Time(sec=sec, nanosec=nsec), frame_id=""))
                    values = {f: (np.ascontiguousarray(x[k][inverse], dtype=np.float64) if x is not None
                                  else np.zeros(0)) for f, x in fields.items()}
                    msg = JointState(header=header, name=list(states.joint_names), **values)
                    raw = (store.serialize_ros1(msg, JointState.__msgtype__) if ros1 else
                           store.serialize_cdr(msg, JointState.__msgtype__))
                    writer.write(connection, int(stamp), raw)
        _replace(target, path)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    return path


def _writer(target: Path, storage: str):
    if storage == "ros1":
        from rosbags.rosbag1 import Writer
        return Writer(target)
    from rosbags.rosbag2 import StoragePlugin, Writer
    plugin = StoragePlugin.MCAP if storage == "mcap" else StoragePlugin.SQLITE3
    return Writer(target, version=9, storage_plugin=plugin)


def _replace(source: Path, destination: Path) -> None:
    """Rename a finished bag (a file, or a ROS 2 folder) onto its destination."""
    if source.is_dir():
        if destination.exists() and not destination.is_dir():
            raise DataError(f"{destination}: is a file; a ROS 2 bag is a folder, choose another output path")
        if destination.is_dir():
            old = destination.with_name(f".{destination.name}.old-{os.getpid()}")
            os.replace(destination, old)
            os.replace(source, destination)
            shutil.rmtree(old, ignore_errors=True)
        else:
            os.replace(source, destination)
    else:
        os.replace(source, destination)


ODOMETRY = "nav_msgs/msg/Odometry"
_ODOMETRY_ALIASES = {"nav_msgs/Odometry", ODOMETRY}


@dataclass(frozen=True, eq=False)
class BaseStates:
    """The floating base at N stamps, as pinocchio's free flyer takes it.

    Position [m] and quaternion (x, y, z, w) in the odometry frame, linear [m/s] and angular
    [rad/s] velocity in the base frame (ROS's Odometry convention, REP 105: the twist is expressed
    in ``child_frame_id``).
    """

    position: np.ndarray
    quaternion: np.ndarray
    linear: np.ndarray
    angular: np.ndarray


def read_base_states(path: str | Path, topic: str, stamps: np.ndarray) -> BaseStates:
    """The ``nav_msgs/Odometry`` of ``topic`` interpolated at ``stamps`` [ns] (linear; quaternions nlerp).

    Refused in one line: a topic of another type (an IMU has no base velocity), no messages, stamps
    of the joint states outside the odometry's span, NaN values.
    """
    path = Path(path)
    _rosbags()
    from rosbags.highlevel import AnyReader
    from rosbags.typesys import Stores, get_typestore

    paths, _ = _bag_paths(path)
    where = f"{path}: topic {topic}"
    with AnyReader(paths, default_typestore=get_typestore(Stores.ROS2_HUMBLE)) as reader:
        chosen = [c for c in reader.connections if c.topic == topic]
        if not chosen:
            raise DataError(f"{path}: no topic {topic!r}; name its nav_msgs/Odometry topic as base_topic='/TOPIC'")
        if chosen[0].msgtype not in _ODOMETRY_ALIASES:
            raise DataError(f"{where} is {chosen[0].msgtype}, not nav_msgs/Odometry; the floating base needs its pose "
                            "and twist (an IMU gives no base velocity), from an odometry or state-estimator topic")
        rows = [(s, reader.deserialize(raw, c.msgtype)) for c, s, raw in reader.messages(connections=chosen)]
    if not rows:
        raise DataError(f"{where}: has no messages")
    own = np.array([int(m.header.stamp.sec) * 1_000_000_000 + int(m.header.stamp.nanosec) for _, m in rows])
    own = own if own.any() else np.array([int(s) for s, _ in rows])
    order = np.argsort(own, kind="stable")
    own = own[order]
    msgs = [rows[k][1] for k in order]
    p = np.array([[m.pose.pose.position.x, m.pose.pose.position.y, m.pose.pose.position.z] for m in msgs])
    quat = np.array([[m.pose.pose.orientation.x, m.pose.pose.orientation.y, m.pose.pose.orientation.z,
                      m.pose.pose.orientation.w] for m in msgs])
    lin = np.array([[m.twist.twist.linear.x, m.twist.twist.linear.y, m.twist.twist.linear.z] for m in msgs])
    ang = np.array([[m.twist.twist.angular.x, m.twist.twist.angular.y, m.twist.twist.angular.z] for m in msgs])
    if not all(np.isfinite(x).all() for x in (p, quat, lin, ang)):
        raise DataError(f"{where}: holds NaN or inf; drop or repair those messages")
    if stamps[0] < own[0] or stamps[-1] > own[-1]:
        raise DataError(f"{where}: spans {(own[-1] - own[0]) / 1e9:.3f} s from stamp {own[0]}, the joint states "
                        f"{(stamps[-1] - stamps[0]) / 1e9:.3f} s from {stamps[0]}; record both over the same interval")
    for k in range(1, len(quat)):  # one hemisphere, so that interpolation takes the short way
        if quat[k] @ quat[k - 1] < 0:
            quat[k] = -quat[k]
    t = (own - own[0]).astype(float)
    at = (np.asarray(stamps) - own[0]).astype(float)
    interp = lambda x: np.column_stack([np.interp(at, t, x[:, c]) for c in range(x.shape[1])])  # noqa: E731
    q = interp(quat)
    return BaseStates(interp(p), q / np.linalg.norm(q, axis=1, keepdims=True), interp(lin), interp(ang))
