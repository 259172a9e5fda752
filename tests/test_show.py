"""``morphoid show``: files of the right size, and the drawn geometry checked against g.

The central check: the points drawn in panel g equal R_g applied to the points drawn in panel e
(same q), in the returned panel data and in the matplotlib artists, to floating-point noise.
Joint origins are compared one to one through the joint map, (panel g joint i) = R_g (panel e
joint perm_i), with an independent pinocchio forward kinematics as the oracle for what is drawn.
"""

import struct
import subprocess
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
from markers import slow_after
from typer.testing import CliRunner

from morphoid.cli.app import app
from morphoid.errors import ConfigurationError, MissingPlotDependency, RobotMismatch, UnknownElement, UsageError
from morphoid.io.spec import matching_robot
from morphoid.show import scene as show
from morphoid.symmetry.action import act_q
from morphoid.symmetry.group import SymmetryGroup

ROOT = Path(__file__).resolve().parents[1]
SPECS = ROOT / "robot_specs"
ROBOTS = ["solo12", "bolt", "anymal", "ur5", "talos_full"]
POINT_TOL = 1e-9  # [m] floating-point noise of forward kinematics
# URDFs whose kinematics are only approximately symmetric: (joints whose origins are not the
# mirror image of their partner's, leaf joints whose drawn tip is not, largest miss [m]).
ASYMMETRIC_JOINTS = {
    "bolt": ({"FL_KFE", "FR_KFE"}, {"FL_KFE", "FR_KFE"}, 1e-4),  # knee origins 23 um off
    "talos_full": (
        {"gripper_left_joint", "gripper_right_joint"},  # gripper joint placements not mirrored
        {"leg_left_6_joint", "leg_right_6_joint",  # ankle frames differ: soles 0.7 mm apart
         "head_2_joint"},  # the head's farthest frame is its depth camera, 3.8 cm off-centre
        0.1,
    ),
}
NONE_ASYMMETRIC = (set(), set(), 0.0)
# (columns * 360 px, rows * 380 px + 90 px header, + 20 px per extra legend row) at 100 dpi
EXPECTED_PIXELS = {"solo12": (1440, 850), "bolt": (720, 470), "anymal": (1440, 470),
                   "ur5": (1440, 470), "talos_full": (720, 550)}
PNG_MAGIC = b"\x89PNG\r\n\x1a\n"

runner = CliRunner()


@pytest.fixture(scope="module")
def loaded():
    cache = {}

    def get(name):
        if name not in cache:
            group = SymmetryGroup.load(SPECS / f"{name}.symmetry.yaml")
            cache[name] = group, matching_robot(group)
        return cache[name]

    return get


def png_size(path: Path) -> tuple[int, int]:
    data = path.read_bytes()
    assert data[:8] == PNG_MAGIC and data[12:16] == b"IHDR"
    return struct.unpack(">II", data[16:24])


def artist_points(ax, prefix: str) -> np.ndarray:
    """Every non-NaN point of the Line3D artists whose gid starts with ``prefix``."""
    lines = [np.column_stack(line.get_data_3d()) for line in ax.get_lines()
             if (line.get_gid() or "").startswith(prefix)]
    points = np.vstack(lines) if lines else np.zeros((0, 3))
    return points[~np.isnan(points).any(axis=1)]


def unmatched(points: np.ndarray, targets: np.ndarray, tol: float) -> np.ndarray:
    """Points with no target within ``tol`` (set comparison, any order)."""
    if len(targets) == 0:
        return points
    distance = np.linalg.norm(points[:, None] - targets[None], axis=2).min(axis=1)
    return points[distance > tol]


def assert_same_points(a: np.ndarray, b: np.ndarray, tol: float, allowed=None):
    """a and b are the same point sets, but for points of a or b in ``allowed``."""
    for x, y in ((a, b), (b, a)):
        off = unmatched(x, y, tol)
        rest = off if allowed is None else unmatched(off, allowed, 1e-12)
        assert len(rest) == 0, f"{len(off)} points off, e.g. {off[:2]}"


def asymmetric_points(name, robot, figure: show.StickFigure) -> np.ndarray:
    """The points of ``figure`` that the URDF's asymmetries move off R_g p (see above)."""
    origins, tips, _ = ASYMMETRIC_JOINTS.get(name, NONE_ASYMMETRIC)
    at = lambda names: figure.joints[[i for i, j in enumerate(robot.joints) if j.name in names]]  # noqa: E731
    leaves = at(origins | tips)
    ends = [b for limb in figure.limbs for a, b in limb.segments  # leaf joint -> tip segments
            if len(unmatched(a[None], leaves, 1e-12)) == 0]
    return np.vstack([at(origins), np.array(ends).reshape(-1, 3)])


# ----------------------------------------------------------------------------- geometry
@pytest.mark.parametrize("name", ROBOTS)
@pytest.mark.parametrize("seed", [0, 1])
def test_panel_g_is_R_g_of_panel_e(loaded, name, seed):
    group, robot = loaded(name)
    q = show.configuration(robot, "random", seed=seed)
    picture = show.symmetry_picture(group, robot, q)
    assert [p.title for p in picture.panels] == group.names
    identity = picture.panels[0]
    names, _, bound = ASYMMETRIC_JOINTS.get(name, NONE_ASYMMETRIC)
    loose = np.array([j.name in names for j in robot.joints])
    data = robot.model.createData()
    for panel, element in zip(picture.panels, group.elements, strict=True):
        R, perm = element.R, element.action.perm
        assert panel.subtitle == element.words
        gq = act_q(robot, R, element.action, q)
        pin.forwardKinematics(robot.model, data, gq)  # the oracle for what is drawn
        oracle = np.array([data.oMi[j.pin_id].translation for j in robot.joints])
        np.testing.assert_allclose(panel.figure.joints, oracle, rtol=0, atol=POINT_TOL)
        mapped = identity.figure.joints[perm] @ R.T
        error = np.linalg.norm(panel.figure.joints - mapped, axis=1)
        assert error[~loose].max() < POINT_TOL, (element.name, error.max())
        assert error[loose].max(initial=0.0) <= bound
        np.testing.assert_allclose(panel.figure.base_origin, R @ identity.figure.base_origin,
                                   atol=POINT_TOL)
        allowed = np.vstack([asymmetric_points(name, robot, panel.figure),
                             asymmetric_points(name, robot, identity.figure) @ R.T])
        assert_same_points(panel.figure.points(), identity.figure.points() @ R.T, POINT_TOL,
                           allowed)
        for limb in panel.figure.limbs:  # each limb lands on the image of its partner limb
            source = next(s for s in identity.figure.limbs if perm[limb.joints[0]] in s.joints)
            assert_same_points(limb.points, source.points @ R.T, POINT_TOL, allowed)
        np.testing.assert_allclose(panel.environment.points(),
                                   identity.environment.points() @ R.T, atol=POINT_TOL)


@pytest.mark.parametrize("name", ROBOTS)
def test_artists_draw_the_panels(loaded, name):
    group, robot = loaded(name)
    q = show.configuration(robot, "random", seed=3)
    picture = show.symmetry_picture(group, robot, q)
    fig = show.draw(picture)
    axes = fig.axes
    assert len(axes) == group.order
    drawn_e = np.vstack([artist_points(axes[0], "robot/"), artist_points(axes[0], "env/")])
    for ax, panel, element in zip(axes, picture.panels, group.elements, strict=True):
        robot_points, env_points = artist_points(ax, "robot/"), artist_points(ax, "env/")
        assert_same_points(robot_points, panel.figure.points(), POINT_TOL)
        assert_same_points(env_points, panel.environment.points(), POINT_TOL)
        allowed = np.vstack([asymmetric_points(name, robot, panel.figure),
                             asymmetric_points(name, robot, picture.panels[0].figure) @ element.R.T])
        assert_same_points(np.vstack([robot_points, env_points]), drawn_e @ element.R.T,
                           POINT_TOL, allowed)
        assert ax.get_title().splitlines() == [element.name, element.words]


def test_wrong_action_is_caught(loaded):
    group, robot = loaded("solo12")
    q = show.configuration(robot, "random", seed=0)
    picture = show.symmetry_picture(group, robot, q)
    e, s_xz = picture.panels[0], picture.panels[group.names.index("s_xz")]
    wrong = group.element("s_yz").R  # the other mirror: the legs land elsewhere
    assert len(unmatched(s_xz.figure.points(), e.figure.points() @ wrong.T, 1e-3)) > 0


def test_markers_are_fixed_by_R(loaded):
    group, _ = loaded("solo12")
    L = group.robot.length_scale
    kinds = {}
    for element in group.elements:
        R = element.R
        marker = show.symmetry_marker(R, L)
        kinds[element.name] = marker.kind
        if marker.plane is not None:
            np.testing.assert_allclose(marker.plane @ R.T, marker.plane, atol=1e-12)
            normal = np.cross(marker.plane[1] - marker.plane[0], marker.plane[2] - marker.plane[1])
            np.testing.assert_allclose(R @ normal, -normal, atol=1e-12)
        if marker.axis is not None:
            np.testing.assert_allclose(marker.axis @ R.T, marker.axis, atol=1e-12)
    assert kinds == {"e": "identity", "s_xy": "reflection", "s_xz": "reflection",
                     "s_yz": "reflection", "r180_x": "rotation", "r180_y": "rotation",
                     "r180_z": "rotation", "i": "inversion"}
    S4 = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])
    marker = show.symmetry_marker(S4, 1.0)
    assert marker.kind == "rotoreflection"
    np.testing.assert_allclose(marker.axis @ S4.T, -marker.axis, atol=1e-12)
    np.testing.assert_allclose(marker.plane[:, 2], 0.0, atol=1e-12)


def test_ground_goes_above_for_the_up_down_mirror(loaded):
    group, robot = loaded("solo12")
    picture = show.symmetry_picture(group, robot, robot.neutral())
    e, s_xy = picture.panels[0], picture.panels[group.names.index("s_xy")]
    assert e.environment.ground[:, 2].max() < e.figure.points()[:, 2].min()
    assert s_xy.environment.ground[:, 2].min() > s_xy.figure.points()[:, 2].max()
    for panel, down in ((e, -1.0), (s_xy, 1.0)):
        tail, tip = panel.environment.gravity[0]
        np.testing.assert_allclose((tip - tail) / np.linalg.norm(tip - tail), [0, 0, down])


def test_element_subset_keeps_the_identity(loaded):
    group, robot = loaded("solo12")
    picture = show.symmetry_picture(group, robot, robot.neutral(), ["r180_z", "s_xz"])
    assert [p.title for p in picture.panels] == ["e", "s_xz", "r180_z"]
    with pytest.raises(UnknownElement, match="elements: e, s_xy"):
        show.symmetry_picture(group, robot, robot.neutral(), ["s_zz"])


# ----------------------------------------------------------------------------- modes
@pytest.mark.parametrize("name", ["solo12", "anymal", "talos_full"])
def test_mode_panels_move_along_their_subspace(loaded, name):
    group, robot = loaded(name)
    rep = group.rep("TqQ_js")
    basis = rep.isotypic_decomposition()
    picture = show.mode_picture(group, robot)
    assert len(picture.panels) == len(basis.subspaces)
    q0 = robot.neutral()
    for k, (panel, subspace) in enumerate(zip(picture.panels, basis.subspaces, strict=True)):
        assert panel.title.startswith(f"{k}: {subspace.irrep} ")
        v = pin.difference(robot.model, q0, panel.q)[robot.v_js_offset():]
        np.testing.assert_allclose(basis.projector(k) @ v, v, atol=1e-9)
        assert np.abs(v).max() == pytest.approx(show.MODE_AMPLITUDE)
        assert panel.ghost is not None and panel.marker is None


def test_no_modes_without_joints(loaded):
    group, robot = loaded("iris")  # a quadcopter: a base and no actuated joints
    picture = show.symmetry_picture(group, robot, show.configuration(robot, "random"))
    assert len(picture.panels) == group.order and picture.panels[0].figure.joints.shape == (0, 3)
    with pytest.raises(UsageError, match="iris has no joints"):
        show.mode_picture(group, robot)


def test_invariant_mode_is_symmetric(loaded):
    group, robot = loaded("anymal")  # every element fixes anymal's neutral pose (no offsets)
    picture = show.mode_picture(group, robot)
    trivial = picture.panels[0].figure
    for element in group.elements:
        assert not element.action.offset.any()
        np.testing.assert_allclose(trivial.joints[element.action.perm] @ element.R.T,
                                   trivial.joints, atol=POINT_TOL)


# ----------------------------------------------------------------------------- files
@pytest.mark.slow
@pytest.mark.parametrize("name", ROBOTS)
def test_png_and_svg_have_the_expected_size(loaded, name, tmp_path):
    group, robot = loaded(name)
    picture = show.symmetry_picture(group, robot, show.configuration(robot, "random"))
    assert picture.pixels == EXPECTED_PIXELS[name]
    png = show.render(picture, tmp_path / f"{name}.png")
    assert png_size(png) == EXPECTED_PIXELS[name]
    svg = show.render(picture, tmp_path / f"{name}.svg")
    root = ET.parse(svg).getroot()
    assert root.tag == "{http://www.w3.org/2000/svg}svg"
    width, height = (float(root.get(k).removesuffix("pt")) for k in ("width", "height"))
    assert (width, height) == pytest.approx(tuple(0.72 * p for p in EXPECTED_PIXELS[name]))
    assert sorted(p.name for p in tmp_path.iterdir()) == [f"{name}.png", f"{name}.svg"]


def test_mode_picture_renders(loaded, tmp_path):
    group, robot = loaded("bolt")
    png = show.render(show.mode_picture(group, robot), tmp_path / "modes.png")
    assert png_size(png) == (720, 470)


@pytest.mark.slow
def test_readme_picture_is_current():
    done = subprocess.run([sys.executable, str(ROOT / "tools" / "readme_picture.py"), "--check"],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stdout + done.stderr
    assert "docs/solo12_symmetries.png" in (ROOT / "README.md").read_text()


def test_missing_matplotlib_says_how_to_install(loaded, tmp_path, monkeypatch):
    group, robot = loaded("bolt")
    picture = show.symmetry_picture(group, robot, robot.neutral())
    for module in ("matplotlib", "matplotlib.figure", "matplotlib.lines",
                   "matplotlib.backends.backend_agg", "mpl_toolkits.mplot3d.art3d"):
        monkeypatch.setitem(sys.modules, module, None)
    with pytest.raises(MissingPlotDependency, match=r'pip install "morphoid\[plot\]"'):
        show.render(picture, tmp_path / "x.png")
    assert not list(tmp_path.iterdir())


# ----------------------------------------------------------------------------- configurations
def test_random_and_neutral_configurations(loaded):
    _, robot = loaded("solo12")
    a, b = show.configuration(robot, "random"), show.configuration(robot, "random")
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, show.configuration(robot, "random", seed=1))
    np.testing.assert_array_equal(a[:7], robot.neutral()[:7])  # the base stays put
    lower, upper = robot.model.lowerPositionLimit[7:], robot.model.upperPositionLimit[7:]
    assert np.all((a[7:] >= lower) & (a[7:] <= upper))
    assert np.abs(a[7:]).max() <= show.RANDOM_AMPLITUDE
    np.testing.assert_array_equal(show.configuration(robot, "neutral"), robot.neutral())


def test_configuration_files(loaded, tmp_path):
    _, robot = loaded("solo12")
    q = show.configuration(robot, "random", seed=2)
    q[:3] = [0.1, -0.2, 0.3]
    joint_part = q[7:]
    np.save(tmp_path / "q.npy", q)
    np.savez(tmp_path / "q.npz", q=joint_part, other=np.zeros(2))
    np.savetxt(tmp_path / "q.csv", joint_part[None], delimiter=",")
    np.savetxt(tmp_path / "q.txt", q)
    full_from_js = robot.neutral()
    full_from_js[7:] = joint_part
    for file, expected in (("q.npy", q), ("q.npz", full_from_js), ("q.csv", full_from_js),
                           ("q.txt", q)):
        np.testing.assert_allclose(show.configuration(robot, tmp_path / file), expected,
                                   atol=1e-15)


@pytest.mark.parametrize(("content", "message"), [
    ("1 2 3", "3 values, expected 19 (base position, quaternion x y z w, then the joints) or 12"),
    ("\n".join(["0 " * 12] * 2), "shape (2, 12); pass one configuration"),
    (" ".join(["nan"] * 12), "NaN or infinite"),
    ("0 0 0 0 0 0 0 " + "0 " * 12, "base quaternion is zero"),
])
def test_bad_configuration_files(loaded, tmp_path, content, message):
    _, robot = loaded("solo12")
    path = tmp_path / "q.txt"
    path.write_text(content)
    with pytest.raises(ConfigurationError, match=message.replace("(", r"\(").replace(")", r"\)")):
        show.configuration(robot, path)
    with pytest.raises(ConfigurationError, match="no such file"):
        show.configuration(robot, tmp_path / "missing.npy")
    (tmp_path / "q.json").write_text("[]")
    with pytest.raises(ConfigurationError, match="unknown file type .json"):
        show.configuration(robot, tmp_path / "q.json")


def test_robot_must_match_the_spec(loaded):
    group, _ = loaded("solo12")
    with pytest.raises(RobotMismatch, match="6 joints, the spec of solo12 has 12"):
        matching_robot(group, "example-robot-data:bolt_description/robots/bolt.urdf")


# ----------------------------------------------------------------------------- command line
@pytest.mark.slow
def test_show_command_writes_the_picture(tmp_path):
    out = tmp_path / "solo.png"
    result = runner.invoke(app, ["show", str(SPECS / "solo12.symmetry.yaml"), "-o", str(out)])
    assert result.exit_code == 0, result.output
    assert f"wrote {out} (8 elements, 1440x850 px)" in result.output
    assert png_size(out) == (1440, 850)
    out = tmp_path / "one.svg"
    result = runner.invoke(app, ["show", str(SPECS / "solo12.symmetry.yaml"), "--elements", "s_xz",
                                 "--q", "neutral", "-o", str(out)])
    assert result.exit_code == 0, result.output
    assert ET.parse(out).getroot().get("width") == f"{7.2 * 72:g}pt"
    out = tmp_path / "modes.png"
    result = runner.invoke(app, ["show", str(SPECS / "anymal.symmetry.yaml"), "--modes",
                                 "-o", str(out)])
    assert result.exit_code == 0, result.output
    assert "4 isotypic subspaces" in result.output and png_size(out) == (1440, 470)


def test_show_default_output_name(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    result = runner.invoke(app, ["show", str(SPECS / "bolt.symmetry.yaml")])
    assert result.exit_code == 0, result.output
    assert png_size(tmp_path / "bolt.symmetries.png") == (720, 470)


@pytest.mark.parametrize(("args", "message"), slow_after([
    (["--elements", "s_zz"], "no element s_zz in solo12's group; elements: e, s_xy, r180_x"),
    (["--q", "{tmp}/missing.npy"], "missing.npy: no such file"),
    (["--q", "{tmp}/bad.csv"], "bad.csv: 2 values, expected 19"),
    (["--modes", "--q", "neutral"], "--modes draws every isotypic subspace"),
    (["-o", "{tmp}/out.jpg"], "use a .png or .svg file name"),
], fast=2))
def test_show_bad_input_is_one_line_and_no_file(tmp_path, args, message):
    (tmp_path / "bad.csv").write_text("1,2\n")
    args = [a.format(tmp=tmp_path) for a in args]
    out = [] if "-o" in args else ["-o", str(tmp_path / "out.png")]
    result = runner.invoke(app, ["show", str(SPECS / "solo12.symmetry.yaml"), *args, *out])
    assert result.exit_code == 2, result.output
    assert message in result.stderr and result.stderr.count("\n") == 1
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.csv"]


def test_show_missing_spec(tmp_path):
    result = runner.invoke(app, ["show", str(tmp_path / "nope.yaml"), "-o", str(tmp_path / "x.png")])
    assert result.exit_code == 2 and "no such spec file" in result.stderr
    assert not list(tmp_path.iterdir())


@pytest.mark.slow
def test_installed_entry_point_draws(tmp_path):
    out = tmp_path / "bolt.svg"
    exe = [sys.executable, "-m", "morphoid.cli.app", "show", str(SPECS / "bolt.symmetry.yaml")]
    done = subprocess.run([*exe, "-o", str(out)], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert ET.parse(out).getroot().tag.endswith("svg")
    bad = subprocess.run([*exe, "--elements", "nope", "-o", str(tmp_path / "x.png")],
                         capture_output=True, text=True, timeout=120)
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1 and "Traceback" not in bad.stderr
    assert not (tmp_path / "x.png").exists()
