"""MJCF geoms through the geometry path (issue 28, item 5): read, compared, located.

Oracles: the sizes written into the synthetic MJCF (MuJoCo's halves), the displacement written
into one geom, and the mesh files the test wrote itself (their vertices read back unchanged).
"""

from __future__ import annotations

import numpy as np
import pytest
from geometry_factory import FOOT_RADIUS, THIGH, mjcf_quadruped

from morphoid.geometry import GEOMETRY_TOL, geometry_report, load_geometry
from morphoid.geometry.mjcf_geoms import mjcf_geometry
from morphoid.geometry.shapes import read_mesh
from morphoid.geometry.surface import tessellate, volume_moments
from morphoid.robot.load import load_robot
from morphoid.symmetry.identify import find_symmetries

EXACT = 1e-12  # [m] a written size or position read back


@pytest.fixture(scope="module")
def symmetric(tmp_path_factory):
    return mjcf_quadruped(tmp_path_factory.mktemp("mjcf"))


def _shape(geometry, body):
    (shape,) = geometry.shapes[body]
    return shape


def test_geoms_read_in_whole_sizes(symmetric):
    collision, visual = load_geometry(symmetric), load_geometry(symmetric, kind="visual")
    assert collision.missing == () and visual.missing == ()
    assert set(collision.shapes) == {"torso", *(f"{leg}_{part}" for leg in ("FL", "FR", "HL", "HR")
                                                 for part in ("thigh", "shin", "foot"))}
    box = _shape(collision, "torso")
    assert box.kind == "box" and np.allclose(box.size, (0.6, 0.3, 0.1), atol=EXACT)
    ellipsoid = _shape(visual, "torso")  # class="visual": contype and conaffinity 0
    assert ellipsoid.kind == "ellipsoid" and np.allclose(ellipsoid.size, (0.3, 0.15, 0.06), atol=EXACT)
    capsule = _shape(collision, "FL_shin")  # fromto 0 0 0 -> 0 0 -0.2, radius 0.015
    assert capsule.kind == "capsule" and np.allclose(capsule.size, (0.015, 0.2), atol=EXACT)
    assert np.allclose(capsule.translation, (0, 0, -0.1), atol=EXACT)
    assert np.allclose(capsule.rotation[:, 2], (0, 0, -1), atol=EXACT)
    cylinder = _shape(visual, "FL_thigh")
    assert cylinder.kind == "cylinder" and np.allclose(cylinder.size, THIGH, atol=EXACT)
    # the shin has no visual geom: it takes its collision capsule, as a URDF link its <collision>
    assert _shape(visual, "FL_shin").kind == "capsule"


def test_mesh_assets_resolve_under_meshdir(symmetric):
    collision = load_geometry(symmetric)
    thigh, foot = _shape(collision, "FL_thigh"), _shape(collision, "FL_foot")
    assert thigh.kind == foot.kind == "mesh"
    assert thigh.file.endswith("meshes/thigh.stl") and foot.file.endswith("meshes/foot.obj")  # foot: unnamed asset
    vertices, _ = read_mesh(foot.file)
    assert np.array_equal(foot.vertices, vertices)
    assert np.allclose(np.linalg.norm(foot.vertices, axis=1).max(), FOOT_RADIUS, atol=1e-9)
    assert np.allclose(thigh.translation, (0, 0, -0.1), atol=EXACT)


def test_ellipsoid_tessellation_is_closed_and_its_volume_converges():
    v, t = tessellate("ellipsoid", (0.3, 0.15, 0.06), 128)
    exact = 4 / 3 * np.pi * 0.3 * 0.15 * 0.06
    assert abs(volume_moments(v, t).measure - exact) < 2e-3 * exact  # an inscribed polyhedron: just under


def test_missing_asset_and_file_are_listed_once_not_fatal(tmp_path):
    path = mjcf_quadruped(tmp_path)
    text = path.read_text().replace('<mesh file="foot.obj"/>', '<mesh name="foot" file="no_such_foot.obj"/>')
    text = text.replace('mesh="thigh"', 'mesh="no_such_asset"')
    path.write_text(text)
    geometry = mjcf_geometry(path)
    assert len(geometry.missing) == 2
    assert any("no_such_foot.obj" in m for m in geometry.missing)
    assert any('mesh "no_such_asset"' in m for m in geometry.missing)
    assert {"FL_foot", "FL_thigh"} <= geometry.unread


def test_symmetric_mjcf_maps_every_geom_onto_its_partner(symmetric):
    group, _ = find_symmetries(load_robot(symmetric), samples=16)
    assert group.names == ["e", "s_xz", "s_yz", "r180_z"]
    for kind in ("collision", "visual"):
        report = geometry_report(group, load_geometry(symmetric, kind=kind))
        assert report.links_with_geometry == 13
        assert all(e.worst < 1e-9 for e in report.elements), report.lines()


@pytest.mark.parametrize("body,seen_as", [("FL_foot", "FL_foot mesh"), ("FL_shin", "FL_shin shapes"),
                                          ("FL_thigh", "FL_thigh mesh")])
def test_a_moved_geom_is_caught_and_named(tmp_path, body, seen_as):
    path = mjcf_quadruped(tmp_path, moved=body, by=0.01)
    group, _ = find_symmetries(load_robot(path), samples=16)
    report = geometry_report(group, load_geometry(path))
    for name in ("s_xz", "s_yz", "r180_z"):  # each maps the FL leg onto another leg
        entry = report.element(name)
        assert not entry.mirrored(GEOMETRY_TOL)
        text = entry.residuals[0].describe(report.length_scale)
        assert seen_as in text and "10 mm" in text, text


def _cli(*args):
    from typer.testing import CliRunner

    from morphoid.cli.app import app

    return CliRunner().invoke(app, [*map(str, args)])


def test_identify_and_check_geometry_on_mjcf(tmp_path):
    from morphoid.symmetry.group import SymmetryGroup

    path = mjcf_quadruped(tmp_path)
    done = _cli("identify", path, "--geometry", "--samples", "16", "-o", tmp_path / "q.yaml")
    assert done.exit_code == 0, done.output
    assert "Geometry" in done.output and "13 links" in done.output
    assert "not mirrored" not in done.output
    checked = _cli("check", path, "--spec", tmp_path / "q.yaml", "--geometry")
    assert checked.exit_code == 0, checked.output
    assert "MORPHOID009" not in checked.output

    broken = mjcf_quadruped(tmp_path / "moved", moved="FL_foot")
    by_shapes = _cli("identify", broken, "--kinematic-only", "--geometry", "--samples", "16",
                     "-o", tmp_path / "moved.yaml")
    assert by_shapes.exit_code == 0, by_shapes.output
    assert "FL_foot mesh" in by_shapes.output
    spec = SymmetryGroup.load(tmp_path / "moved.yaml")
    assert spec.names == ["e"]
    assert {r.name for r in spec.rejected if r.stage == "geometry"} == {"s_xz", "s_yz", "r180_z"}


def test_every_geom_is_where_mujoco_puts_it(symmetric):
    """Independent oracle: MuJoCo's own compiled model (geom poses, sizes and recentred meshes)."""
    mujoco = pytest.importorskip("mujoco")
    from scipy.spatial import cKDTree

    from morphoid.geometry.shapes import placed

    model = mujoco.MjModel.from_xml_path(str(symmetric))
    data = mujoco.MjData(model)
    mujoco.mj_kinematics(model, data)
    robot = load_robot(symmetric)
    q = robot.neutral()
    q[:3] = data.qpos[:3]  # the torso where the file puts it
    poses = placed(robot, q)
    halves = {"box": (0.5, 0.5, 0.5), "capsule": (1.0, 0.5), "cylinder": (1.0, 0.5), "sphere": (1.0,),
              "ellipsoid": (1.0, 1.0, 1.0)}
    compared = 0
    for kind in ("collision", "visual"):
        for body, shapes in load_geometry(symmetric, kind=kind).shapes.items():
            bid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, body)
            for shape in shapes:
                pose = poses[body]
                R, t = pose.rotation @ shape.rotation, pose.rotation @ shape.translation + pose.translation
                errors = []
                for i in np.flatnonzero(model.geom_bodyid == bid):
                    xmat = data.geom_xmat[i].reshape(3, 3)
                    if shape.kind == "mesh" and model.geom_type[i] == mujoco.mjtGeom.mjGEOM_MESH:
                        m = model.geom_dataid[i]
                        start = model.mesh_vertadr[m]
                        theirs = model.mesh_vert[start:start + model.mesh_vertnum[m]] @ xmat.T + data.geom_xpos[i]
                        ours = shape.vertices @ R.T + t
                        errors.append(max(cKDTree(theirs).query(ours)[0].max(), cKDTree(ours).query(theirs)[0].max()))
                    elif shape.kind != "mesh":
                        size = np.array(shape.size) * halves[shape.kind]
                        errors.append(np.abs(data.geom_xpos[i] - t).max() + 1 - abs(xmat[:, 2] @ R[:, 2])
                                      + np.abs(model.geom_size[i][:len(size)] - size).max())
                assert min(errors) < 1e-6, (kind, body, shape.kind, errors)  # MuJoCo keeps float32 meshes
                compared += 1
    assert compared == 26


def test_check_reverifies_a_geometric_mjcf_spec(tmp_path):
    from morphoid.check.gate import check_robot

    spec = tmp_path / "q.yaml"
    made = _cli("identify", mjcf_quadruped(tmp_path), "--kinematic-only", "--geometry", "--samples", "16",
                "-o", spec)
    assert made.exit_code == 0, made.output
    moved = check_robot(mjcf_quadruped(tmp_path / "moved", moved="FL_foot"), spec)
    broken = [f for f in moved.findings if f.rule.id == "MORPHOID001"]
    assert {f.element for f in broken} == {"s_xz", "s_yz", "r180_z"}
    assert all(f.target == ("link", "FL_foot") for f in broken) and moved.line_of(broken[0]) is not None
