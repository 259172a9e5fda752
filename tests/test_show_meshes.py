"""``show`` draws the robot's shapes (issue 28, item 4): data checked, not pixels.

Oracle: the mesh files the test wrote (read back), the ``<origin>`` written in the URDF, and an
independent pinocchio forward kinematics at the panel's configuration g.q; the drawn
Poly3DCollection holds exactly those triangles.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from geometry_factory import quadruped
from typer.testing import CliRunner

from morphoid.cli.app import app
from morphoid.geometry import load_geometry
from morphoid.geometry.shapes import read_mesh
from morphoid.geometry.surface import tessellate
from morphoid.robot.load import load_robot
from morphoid.show import scene
from morphoid.show.meshes import FACE_BUDGET, decimate, drawable_geometry
from morphoid.symmetry.identify import find_symmetries

POINT_TOL = 1e-9  # [m] forward kinematics noise
runner = CliRunner()


@pytest.fixture(scope="module")
def quad(tmp_path_factory):
    folder = tmp_path_factory.mktemp("showmesh")
    path = quadruped(folder)
    robot = load_robot(path)
    group, _ = find_symmetries(robot, samples=16)
    return folder, path, robot, group


def _world(robot, q, link):
    model = robot.model
    data = model.createData()
    pin.framesForwardKinematics(model, data, q)
    return data.oMf[model.getFrameId(link, pin.FrameType.BODY)]


def test_decimation_keeps_small_meshes_and_meets_the_budget():
    v, t = tessellate("sphere", (0.1,), 96)
    same_v, same_t = decimate(v, t, len(t))
    assert same_v is not None and np.array_equal(same_t, t)
    for budget in (50, 400, 2000):
        dv, dt = decimate(v, t, budget)
        assert 0 < len(dt) <= budget
        assert dt.max() < len(dv)
        assert np.all(np.abs(np.linalg.norm(dv, axis=1) - 0.1) < 0.1)  # merged vertices stay on the ball


def test_each_panel_draws_the_links_surfaces_at_g_q(quad):
    _, path, robot, group = quad
    geometry, note = drawable_geometry(robot)
    assert note == "" and len(geometry.links) == 13
    meshes = scene.picture_meshes(robot, geometry)
    assert meshes.faces == meshes.faces_read <= FACE_BUDGET  # small enough: drawn unchanged
    q = scene.configuration(robot, "random", seed=3)
    picture = scene.symmetry_picture(group, robot, q, meshes=meshes)
    foot_v, foot_t = read_mesh(str(path.parent / "meshes" / "foot.obj"))
    box_v, box_t = tessellate("box", (0.03, 0.03, 0.2))
    colours = scene.link_colours(robot)
    for panel in picture.panels:
        by_link = {m.link: m for m in panel.meshes}
        assert set(by_link) == set(geometry.links)
        foot = _world(robot, panel.q, "FL_foot")  # the foot mesh has no <origin>
        assert np.array_equal(by_link["FL_foot"].faces, foot_t)
        assert np.allclose(by_link["FL_foot"].vertices, foot_v @ foot.rotation.T + foot.translation, atol=POINT_TOL)
        shin = _world(robot, panel.q, "HR_shin")  # the shin box sits at <origin xyz="0 0 -0.1"/>
        expected = (box_v + [0, 0, -0.1]) @ shin.rotation.T + shin.translation
        assert np.allclose(by_link["HR_shin"].vertices, expected, atol=POINT_TOL)
        assert by_link["HR_shin"].colour == colours["HR_shin"] >= 0 and by_link["base"].colour == -1


def test_the_drawn_collection_holds_those_triangles(quad):
    _, _, robot, group = quad
    geometry, _ = drawable_geometry(robot)
    picture = scene.symmetry_picture(group, robot, robot.neutral(), meshes=scene.picture_meshes(robot, geometry))
    fig = scene.draw(picture)
    for ax, panel in zip(fig.axes, picture.panels):
        (surface,) = [c for c in ax.collections if c.get_gid() == "robot/meshes"]
        triangles = np.concatenate([m.vertices[m.faces] for m in panel.meshes])
        assert len(surface.get_facecolor()) == len(triangles)
        if hasattr(surface, "_faces"):  # matplotlib keeps the 3D polygons it projects
            assert np.allclose(np.asarray(surface._faces), triangles, atol=POINT_TOL)
        assert not [line for line in ax.lines if (line.get_gid() or "").startswith("robot/limb")]  # no sticks


def _spec(tmp_path, path):
    out = tmp_path / f"{path.parent.name}.symmetry.yaml"
    result = runner.invoke(app, ["identify", str(path), "--samples", "16", "-o", str(out)])
    assert result.exit_code == 0, result.output
    return out


def test_show_draws_meshes_or_says_why_it_draws_sticks(tmp_path):
    path = quadruped(tmp_path)
    spec = _spec(tmp_path, path)
    drawn = runner.invoke(app, ["show", str(spec), "-o", str(tmp_path / "m.png")])
    assert drawn.exit_code == 0, drawn.output
    assert "drew the shapes of 13 links" in drawn.output and "note:" not in drawn.output
    forced = runner.invoke(app, ["show", str(spec), "--sticks", "-o", str(tmp_path / "s.png")])
    assert forced.exit_code == 0 and "drew the" not in forced.output

    bare = tmp_path / "bare"
    bare.mkdir()
    text = path.read_text()
    while "<collision>" in text:  # the same robot without any shape
        start = text.index("<collision>")
        text = text[:start] + text[text.index("</collision>") + len("</collision>"):]
    (bare / "meshquad.urdf").write_text(text)
    sticks = runner.invoke(app, ["show", str(_spec(tmp_path, bare / "meshquad.urdf")), "-o", str(tmp_path / "b.png")])
    assert sticks.exit_code == 0, sticks.output
    assert "note: sticks drawn: its description has no shapes" in sticks.output
    assert (tmp_path / "b.png").stat().st_size > 0


def test_without_the_geometry_extra_the_other_meshes_are_drawn_and_the_note_says_so(tmp_path, monkeypatch):
    import morphoid.geometry.shapes as shapes

    def no_coal(file):
        raise ValueError("reading this mesh format needs coal: pip install 'morphoid[geometry]'")

    monkeypatch.setattr(shapes, "_read_with_coal", no_coal)
    shapes.read_mesh.cache_clear()
    path = quadruped(tmp_path / "nocoal")
    robot = load_robot(path)
    geometry, note = drawable_geometry(robot)
    assert geometry is not None and geometry.unread == {f"{leg}_foot" for leg in ("FL", "FR", "HL", "HR")}
    assert note.startswith("4 links drawn without their shapes") and "pip install 'morphoid[geometry]'" in note
    assert load_geometry(path).unread == geometry.unread  # what identify --geometry reports too
    shapes.read_mesh.cache_clear()


def test_the_highlighted_link_and_its_partner_in_each_panel(quad):
    _, _, robot, group = quad
    geometry, _ = drawable_geometry(robot)
    q = scene.configuration(robot, "random", seed=5)
    picture = scene.symmetry_picture(group, robot, q, meshes=scene.picture_meshes(robot, geometry),
                                     highlight="FL_foot")
    partners = {p.title: p.highlight for p in picture.panels}
    assert partners == {"e": "FL_foot", "s_xz": "FR_foot", "s_yz": "HL_foot", "r180_z": "HR_foot"}
    source = next(m for m in picture.panels[0].meshes if m.link == "FL_foot").vertices.mean(axis=0)
    for panel in picture.panels:  # the partner at g.q sits where R puts the link at q
        image = next(m for m in panel.meshes if m.link == panel.highlight).vertices.mean(axis=0)
        assert np.allclose(image, panel.R @ source, atol=1e-9)
    fig = scene.draw(picture)
    (surface,) = [c for c in fig.axes[1].collections if c.get_gid() == "robot/meshes"]
    coloured = np.ptp(surface.get_facecolor()[:, :3], axis=1) > 0.1  # matplotlib may reorder the faces
    fr_foot = next(m for m in picture.panels[1].meshes if m.link == "FR_foot")
    assert coloured.sum() == len(fr_foot.faces)  # the partner in its limb's colour, every other face grey


def test_highlight_names_a_link(quad):
    from morphoid.errors import UsageError

    _, _, robot, group = quad
    with pytest.raises(UsageError, match="no link 'nope' in meshquad; links: base, FL_thigh"):
        scene.symmetry_picture(group, robot, robot.neutral(), highlight="nope")


def test_a_link_whose_visual_mesh_is_missing_is_drawn_by_its_collision_shapes(tmp_path):
    from geometry_factory import mjcf_quadruped

    path = mjcf_quadruped(tmp_path)
    text = path.read_text().replace('<geom class="visual" type="ellipsoid" size="0.3 0.15 0.06"/>',
                                    '<geom class="visual" type="mesh" mesh="torso_cad"/>')
    text = text.replace('<mesh file="foot.obj"/>', '<mesh file="foot.obj"/><mesh file="no_such_torso.stl" name="torso_cad"/>')
    path.write_text(text)
    geometry, note = drawable_geometry(load_robot(path))
    assert [s.kind for s in geometry.shapes["torso"]] == ["box"]  # its collision box
    assert [s.kind for s in geometry.shapes["FL_thigh"]] == ["cylinder"]  # the others keep their visual shapes
    assert note.startswith("1 links drawn with their collision shapes") and "no_such_torso.stl" in note
