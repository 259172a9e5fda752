"""LeRobot datasets (v2.1, v3.0): joints by name, augmented datasets in the same layout.

The canonical case is a bimanual pair (two identical arms side by side on a fixed base), whose
mirror swaps the arms. Oracles: pinocchio forward kinematics (the mirrored state puts each arm's
tip at the mirror image of the other arm's tip), the spec's definition of the joint action, and
statistics recomputed with numpy from the frames read back.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

pa = pytest.importorskip("pyarrow")
pq = pytest.importorskip("pyarrow.parquet")

import urdf_factory as uf  # noqa: E402

import morphoid  # noqa: E402
from morphoid.augmentation import augment_dataset  # noqa: E402
from morphoid.errors import DataError  # noqa: E402
from morphoid.io import lerobot  # noqa: E402

JOINTS = ("pan", "lift", "elbow")


def bimanual_urdf() -> str:
    """A torso on the world with two 3-joint arms at y = +-0.25 (mirror images by construction)."""
    body = uf._link("torso", 5.0, (0, 0, 0.1), uf.box_inertia(5.0, 0.2, 0.6, 0.2))
    for side, y in (("left", 0.25), ("right", -0.25)):
        links = [f"{side}_shoulder", f"{side}_upper", f"{side}_fore"]
        body += uf._link(links[0], 0.6, (0, 0, 0.03), uf.box_inertia(0.6, 0.08, 0.08, 0.08))
        body += uf._link(links[1], 0.9, (0.12, 0, 0), uf.box_inertia(0.9, 0.24, 0.06, 0.06))
        body += uf._link(links[2], 0.5, (0.1, 0, 0), uf.box_inertia(0.5, 0.2, 0.05, 0.05))
        body += uf._link(f"{side}_tip", 0.05, (0, 0, 0), uf.box_inertia(0.05, 0.02, 0.02, 0.02))
        body += uf._joint(f"{side}_pan", "revolute", "torso", links[0], (0.05, y, 0.2), axis=(0, 0, 1))
        body += uf._joint(f"{side}_lift", "revolute", links[0], links[1], (0, 0, 0.06), axis=(0, 1, 0))
        body += uf._joint(f"{side}_elbow", "revolute", links[1], links[2], (0.24, 0, 0), axis=(0, 1, 0))
        body += (f'<joint name="{side}_tip_joint" type="fixed"><parent link="{links[2]}"/><child link="{side}_tip"/>'
                 '<origin xyz="0.2 0 0" rpy="0 0 0"/></joint>\n')
    return f'<?xml version="1.0"?>\n<robot name="bimanual">\n{body}</robot>\n'


@pytest.fixture(scope="module")
def bimanual(tmp_path_factory):
    path = tmp_path_factory.mktemp("bimanual") / "bimanual.urdf"
    path.write_text(bimanual_urdf())
    group = morphoid.identify(str(path), fixed_base=True)
    assert "s_xz" in group.names, group.names
    return path, group


def _features(names_state, names_action, camera: bool):
    features = {
        "observation.state": {"dtype": "float32", "shape": [len(names_state)], "names": names_state},
        "observation.velocity": {"dtype": "float32", "shape": [6], "names": [f"{s}_{j}.vel" for s in ("left", "right") for j in JOINTS]},
        "action": {"dtype": "float32", "shape": [len(names_action)], "names": {"motors": names_action}},
        "next.reward": {"dtype": "float32", "shape": [1], "names": None},
        "timestamp": {"dtype": "float32", "shape": [1], "names": None},
        "frame_index": {"dtype": "int64", "shape": [1], "names": None},
        "episode_index": {"dtype": "int64", "shape": [1], "names": None},
        "index": {"dtype": "int64", "shape": [1], "names": None},
        "task_index": {"dtype": "int64", "shape": [1], "names": None},
    }
    if camera:
        features["observation.images.top"] = {"dtype": "video", "shape": [48, 64, 3], "names": ["height", "width", "channels"]}
    return features


STATE = [f"{s}_{j}.pos" for s in ("right", "left") for j in reversed(JOINTS)]  # not the spec's order
ACTION = [f"{s}_{j}" for s in ("left", "right") for j in JOINTS]


def make_dataset(root: Path, version: str, lengths=(10, 15), camera=False, state_names=STATE) -> Path:
    """A LeRobot dataset of random frames in the given layout, written with pyarrow."""
    rng = np.random.default_rng(7)
    features = _features(state_names, ACTION, camera)
    tables, start = [], 0
    for e, n in enumerate(lengths):
        tables.append(pa.table({
            "observation.state": pa.array(list(rng.uniform(-1, 1, (n, len(state_names))).astype(np.float32)),
                                          type=pa.list_(pa.float32(), len(state_names))),
            "observation.velocity": pa.array(list(rng.normal(size=(n, 6)).astype(np.float32)), type=pa.list_(pa.float32(), 6)),
            "action": pa.array(list(rng.uniform(-1, 1, (n, 6)).astype(np.float32)), type=pa.list_(pa.float32(), 6)),
            "next.reward": pa.array(rng.normal(size=n).astype(np.float32)),
            "timestamp": pa.array((np.arange(n) / 30).astype(np.float32)),
            "frame_index": pa.array(np.arange(n)),
            "episode_index": pa.array(np.full(n, e)),
            "index": pa.array(start + np.arange(n)),
            "task_index": pa.array(np.zeros(n, dtype=np.int64)),
        }))
        start += n
    info = {"codebase_version": version, "robot_type": "bimanual", "total_episodes": len(lengths),
            "total_frames": start, "total_tasks": 1, "chunks_size": 1000, "fps": 30,
            "splits": {"train": f"0:{len(lengths)}"}, "features": features}
    if version == "v3.0":
        info["data_path"] = "data/chunk-{chunk_index:03d}/file-{file_index:03d}.parquet"
        (root / "data" / "chunk-000").mkdir(parents=True)
        pq.write_table(pa.concat_tables(tables), root / "data" / "chunk-000" / "file-000.parquet")
        (root / "meta" / "episodes" / "chunk-000").mkdir(parents=True)
        offsets = np.cumsum([0, *lengths])
        pq.write_table(pa.Table.from_pylist([
            {"episode_index": e, "tasks": ["fold the towel"], "length": n, "data/chunk_index": 0, "data/file_index": 0,
             "dataset_from_index": int(offsets[e]), "dataset_to_index": int(offsets[e + 1]),
             "meta/episodes/chunk_index": 0, "meta/episodes/file_index": 0} for e, n in enumerate(lengths)]),
            root / "meta" / "episodes" / "chunk-000" / "file-000.parquet")
        pq.write_table(pa.table({"task_index": [0], "task": ["fold the towel"]}), root / "meta" / "tasks.parquet")
    else:
        info["data_path"] = "data/chunk-{episode_chunk:03d}/episode_{episode_index:06d}.parquet"
        info["total_chunks"], info["total_videos"] = 1, int(camera)
        (root / "data" / "chunk-000").mkdir(parents=True)
        for e, table in enumerate(tables):
            pq.write_table(table, root / "data" / "chunk-000" / f"episode_{e:06d}.parquet")
        (root / "meta").mkdir(exist_ok=True)
        (root / "meta" / "episodes.jsonl").write_text("".join(
            json.dumps({"episode_index": e, "tasks": ["fold the towel"], "length": n}) + "\n" for e, n in enumerate(lengths)))
        (root / "meta" / "tasks.jsonl").write_text(json.dumps({"task_index": 0, "task": "fold the towel"}) + "\n")
    (root / "meta" / "info.json").write_text(json.dumps(info, indent=4))
    return root


def _tips(model, data, q):
    import pinocchio as pin

    pin.framesForwardKinematics(model, data, q)
    return {side: data.oMf[model.getFrameId(f"{side}_tip")].translation.copy() for side in ("left", "right")}


def _state_in_spec_order(values: np.ndarray, names: list[str], joints: list[str]) -> np.ndarray:
    return values[:, [names.index(f"{j}.pos") for j in joints]]


@pytest.mark.parametrize("version", ["v2.1", "v3.0"])
def test_augmented_dataset_swaps_the_arms_and_keeps_the_layout(bimanual, tmp_path, version):
    import pinocchio as pin

    urdf, group = bimanual
    source = make_dataset(tmp_path / "towel", version, camera=True)
    out = tmp_path / "towel_aug"
    with pytest.raises(DataError, match="cameras='drop'"):
        augment_dataset(source, group, out)
    _, chosen = augment_dataset(source, group, out, cameras="drop")
    assert [group.names[g] for g in chosen] == ["e", "s_xz"]
    original, augmented = lerobot.read_dataset(source), lerobot.read_dataset(out)
    assert augmented.version == version
    assert augmented.info["total_episodes"] == 4 and augmented.info["total_frames"] == 50
    assert "observation.images.top" not in augmented.features
    assert [r["episode_index"] for r in augmented.episodes] == [0, 1, 2, 3]
    assert [r["length"] for r in augmented.episodes] == [10, 15, 10, 15]
    np.testing.assert_array_equal(augmented.frames.column("index").to_numpy(), np.arange(50))
    if version == "v2.1":
        assert (out / "data" / "chunk-000" / "episode_000003.parquet").is_file()
        assert len((out / "meta" / "episodes_stats.jsonl").read_text().splitlines()) == 4
    else:
        rows = augmented.episodes
        assert [(r["dataset_from_index"], r["dataset_to_index"]) for r in rows] == [(0, 10), (10, 25), (25, 35), (35, 50)]
    joints = group.robot.joint_names
    before = _state_in_spec_order(np.array(original.frames.column("observation.state").to_pylist()), STATE, joints)
    after = np.array(augmented.frames.column("observation.state").to_pylist())
    mirrored = _state_in_spec_order(after[25:], STATE, joints)
    np.testing.assert_array_equal(_state_in_spec_order(after[:25], STATE, joints), before)
    action = group.element("s_xz").action
    np.testing.assert_allclose(mirrored, (action.sign * before[:, action.perm] + action.offset).astype(np.float32),
                               atol=1e-6)
    # independent oracle: forward kinematics of the mirrored state mirrors the tips and swaps the arms
    model = pin.buildModelFromUrdf(str(urdf))
    data = model.createData()
    S = np.diag([1.0, -1.0, 1.0])
    for k in (0, 7, 24):
        q, gq = before[k].astype(float), mirrored[k].astype(float)
        tips, images = _tips(model, data, q), _tips(model, data, gq)
        np.testing.assert_allclose(images["left"], S @ tips["right"], atol=1e-5)
        np.testing.assert_allclose(images["right"], S @ tips["left"], atol=1e-5)
    # velocities: the sign of each pair, no offset; reward copied
    vel_names = augmented.features["observation.velocity"]["names"]
    v = np.array(original.frames.column("observation.velocity").to_pylist())[:, [vel_names.index(f"{j}.vel") for j in joints]]
    gv = np.array(augmented.frames.column("observation.velocity").to_pylist())[25:, [vel_names.index(f"{j}.vel") for j in joints]]
    np.testing.assert_allclose(gv, action.sign * v[:, action.perm], atol=1e-6)
    np.testing.assert_array_equal(augmented.frames.column("next.reward").to_numpy()[25:],
                                  original.frames.column("next.reward").to_numpy())
    # statistics recomputed from the frames
    stats = json.loads((out / "meta" / "stats.json").read_text())
    np.testing.assert_allclose(stats["observation.state"]["mean"], after.mean(axis=0), rtol=1e-6)
    assert stats["observation.state"]["count"] == [50]


def test_names_that_are_not_joints_are_refused_or_kept_invariant(bimanual, tmp_path):
    _, group = bimanual
    source = make_dataset(tmp_path / "g", "v2.1", state_names=[*STATE, "gripper_force"])
    with pytest.raises(DataError) as excinfo:
        augment_dataset(source, group, tmp_path / "out")
    text = str(excinfo.value)
    assert "\n" not in text and "gripper_force is not" in text and "invariant=" in text
    assert not (tmp_path / "out").exists()
    augment_dataset(source, group, tmp_path / "out", invariant=["gripper_force"])
    assert lerobot.read_dataset(tmp_path / "out").info["total_episodes"] == 4


def test_a_missing_partner_and_an_existing_output_are_refused(bimanual, tmp_path):
    _, group = bimanual
    only_left = [n for n in STATE if n.startswith("left")]
    source = make_dataset(tmp_path / "l", "v3.0", state_names=only_left)
    with pytest.raises(DataError, match="record both joints of every mirrored pair"):
        augment_dataset(source, group, tmp_path / "out")
    full = make_dataset(tmp_path / "f", "v3.0")
    (tmp_path / "taken").mkdir()
    with pytest.raises(DataError, match="exists"):
        augment_dataset(full, group, tmp_path / "taken")
    with pytest.raises(DataError, match="codebase_version"):
        info = json.loads((full / "meta" / "info.json").read_text())
        (full / "meta" / "info.json").write_text(json.dumps({**info, "codebase_version": "v9"}))
        lerobot.read_dataset(full)


def test_augment_command_writes_the_dataset_and_words_the_advice_as_flags(bimanual, tmp_path):
    from typer.testing import CliRunner

    from morphoid.cli.app import app

    urdf, group = bimanual
    spec = tmp_path / "bimanual.symmetry.yaml"
    group.save(spec)
    source = make_dataset(tmp_path / "towel", "v2.1", camera=True, state_names=[*STATE, "gripper_force"])
    runner = CliRunner()
    refused = runner.invoke(app, ["augment", str(source), "-s", str(spec), "--cameras", "drop"])
    assert refused.exit_code == 2 and "--field NAME=invariant" in refused.output, refused.output
    cams = runner.invoke(app, ["augment", str(source), "-s", str(spec), "-f", "gripper_force=invariant"])
    assert cams.exit_code == 2 and "--cameras drop" in cams.output, cams.output
    ok = runner.invoke(app, ["augment", str(source), "-s", str(spec), "-f", "gripper_force=invariant", "--cameras", "drop"])
    assert ok.exit_code == 0, ok.output
    assert lerobot.read_dataset(tmp_path / "towel_augmented").info["total_episodes"] == 4
