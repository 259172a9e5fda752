"""``harmonic.inputs.decomposition_inputs``: a Python caller gets what ``decompose`` runs on.

The command only parses and prints (issue 22, item 5): the same spec or robot gives the same
group, basis and notes through the library as through the command's JSON.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from typer.testing import CliRunner
from urdf_factory import biped

import morphoid
from morphoid.cli.app import app
from morphoid.cli.wording import cli_wording
from morphoid.errors import UsageError
from morphoid.harmonic.decompose import harmonic_analysis, saved_basis
from morphoid.harmonic.inputs import decomposition_inputs
from morphoid.io.artifacts import load_artifacts
from morphoid.io.trajectory import trajectory_from_arrays

ROOT = Path(__file__).resolve().parents[1]
SOLO = ROOT / "robot_specs" / "solo12.symmetry.yaml"
EXACT = 1e-12


def _arrays(robot, n=40, seed=3):
    rng = np.random.default_rng(seed)
    return {"q": rng.uniform(-1, 1, (n, robot.n_js)), "v": rng.normal(size=(n, robot.n_js)), "dt": 0.01}


def _same_as_the_command(inputs, traj, *args):
    arrays = dict(np.load(traj))
    trajectory = trajectory_from_arrays(inputs.robot, arrays["q"], arrays["v"], dt=float(arrays["dt"]))
    library = harmonic_analysis(inputs.group, inputs.robot, trajectory, basis=inputs.basis,
                                descriptions=inputs.descriptions).summary()
    result = CliRunner().invoke(app, ["decompose", str(traj), *map(str, args), "--format", "json"])
    assert result.exit_code == 0, result.output
    command = json.loads(result.stdout)
    assert [s["description"] for s in command["subspaces"]] == [s["description"] for s in library["subspaces"]]
    assert [s["kinetic_energy"] for s in command["subspaces"]] == \
        pytest.approx([s["kinetic_energy"] for s in library["subspaces"]], rel=EXACT)
    assert all(note in command["notes"] for note in inputs.notes)  # the command adds its own, never drops these


def test_a_spec_gives_its_saved_basis(tmp_path):
    inputs = decomposition_inputs(SOLO)
    basis, descriptions = saved_basis(load_artifacts(SOLO))
    assert inputs.group.order == 8 and inputs.notes == () and inputs.robot.name == "solo12"
    assert np.array_equal(inputs.basis.T, basis.T) and inputs.descriptions == descriptions
    traj = tmp_path / "walk.npz"
    np.savez(traj, **_arrays(inputs.robot))
    _same_as_the_command(inputs, traj, "-s", SOLO)
    sub = decomposition_inputs(SOLO, elements="gravity")  # a subgroup: its basis is computed afresh
    assert sub.group.order == 4 and sub.basis is None and sub.descriptions is None
    _same_as_the_command(sub, traj, "-s", SOLO, "-e", "gravity")


def test_elements_left_out_for_limits_come_back_with_a_note(tmp_path):
    urdf = tmp_path / "biped_limited.urdf"
    urdf.write_text(biped(right_knee_limit=(-1.5, 2.0)))  # the mirror maps the left knee's range outside
    spec = morphoid.identify(urdf).save(tmp_path / "biped.symmetry.yaml")
    traj = tmp_path / "walk.npz"
    for source in ({"spec": spec}, {"robot": urdf}):
        inputs = decomposition_inputs(**source)
        assert "s_xz" in inputs.group.names and inputs.basis is None
        (note,) = inputs.notes
        assert "s_xz" in note and "elements=..." in note and "--" not in note  # the library names no flag
        assert cli_wording(note).endswith("choose others with --elements")
        np.savez(traj, **_arrays(inputs.robot))
        _same_as_the_command(inputs, traj, *(("-s", spec) if "spec" in source else ("--robot", urdf)))


def test_refusals_name_no_flags():
    with pytest.raises(UsageError, match="needs the symmetry spec or the robot"):
        decomposition_inputs()
    with pytest.raises(UsageError) as floating:
        decomposition_inputs(SOLO, fixed_base=True)
    assert "--" not in str(floating.value)
    assert "drop --fixed-base, or identify it with --fixed-base" in cli_wording(str(floating.value))


def test_decompose_trajectory_reads_mujocos_order_as_augment_does(tmp_path):
    """Oracle: the same motion written in pinocchio's conventions (to_mujoco inverts from_mujoco)."""
    import mjcf_factory

    from morphoid.harmonic.decompose import decompose_trajectory
    from morphoid.io.mujoco_state import to_mujoco

    path = tmp_path / "biped.xml"
    path.write_text(mjcf_factory.urdf_to_mjcf(biped()))  # MuJoCo's joint order is the MJCF file's
    group = morphoid.identify(path)
    robot = group.pinocchio_robot
    rng = np.random.default_rng(8)
    n = 30
    q = np.tile(robot.neutral(), (n, 1))
    q[:, :3] = rng.normal(size=(n, 3))
    q[:, 3:7] = rng.normal(size=(n, 4))
    q[:, 3:7] /= np.linalg.norm(q[:, 3:7], axis=1, keepdims=True)
    q[:, 7:] = rng.uniform(-1, 1, (n, robot.n_js))
    v, tau = rng.normal(size=(n, robot.model.nv)), rng.normal(size=(n, robot.model.nv))
    expected = decompose_trajectory(group, robot, q, v, tau, dt=0.01)
    qpos, qvel, qfrc = to_mujoco(robot, q, v, tau)
    assert not np.allclose(qpos, q)  # the quaternion is written w x y z
    got = decompose_trajectory(group, robot, qpos, qvel, qfrc, dt=0.01, qpos_order="mujoco")
    for name in ("kinetic_energy", "kinetic_energy_base", "kinetic_energy_total", "power", "power_base"):
        assert np.allclose(getattr(got, name), getattr(expected, name), rtol=1e-9, atol=1e-12), name
    with pytest.raises(UsageError, match="qpos order 'mjx'"):
        decompose_trajectory(group, robot, qpos, qvel, dt=0.01, qpos_order="mjx")
