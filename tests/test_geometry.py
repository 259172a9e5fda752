"""Geometry as a second witness (issue 28): shapes read, integrated and compared under each symmetry.

Oracles: closed-form volumes and moments of solids, the exact scale of a mesh written 5% larger,
the displacement written into a primitive, and the robots' own dynamics residuals.
"""

from __future__ import annotations

import numpy as np
import pytest
from geometry_factory import FOOT_RADIUS, quadruped
from markers import slow_after

from morphoid.geometry import GEOMETRY_TOL, geometry_report, load_geometry
from morphoid.geometry.shapes import read_mesh
from morphoid.geometry.surface import (
    is_closed,
    surface_moments,
    tessellate,
    volume_moments,
    write_obj,
    write_stl,
)
from morphoid.robot.load import load_robot
from morphoid.symmetry.identify import find_symmetries

# --- integrals ----------------------------------------------------------------------------------


def test_box_moments_are_the_closed_form():
    v, t = tessellate("box", (0.2, 0.4, 0.6))
    solid = volume_moments(v, t)
    assert solid.measure == pytest.approx(0.2 * 0.4 * 0.6, rel=1e-12)
    np.testing.assert_allclose(np.diag(solid.covariance), np.array([0.2, 0.4, 0.6]) ** 2 / 12, rtol=1e-12)
    surface = surface_moments(v, t)
    assert surface.measure == pytest.approx(2 * (0.08 + 0.12 + 0.24), rel=1e-12)
    assert is_closed(t)


def test_polygonal_cylinder_volume_and_inward_orientation():
    n, r, h = 24, 0.3, 0.5
    v, t = tessellate("cylinder", (r, h), n)
    exact = 0.5 * n * r * r * np.sin(2 * np.pi / n) * h  # the prism on a regular n-gon
    assert volume_moments(v, t).measure == pytest.approx(exact, rel=1e-12)
    assert volume_moments(v, t[:, ::-1]).measure == pytest.approx(exact, rel=1e-12)  # faces turned inward
    assert volume_moments(v, t).covariance[2, 2] == pytest.approx(h * h / 12, rel=1e-12)


def test_open_surface_is_not_closed():
    v, t = tessellate("box", (1, 1, 1))
    assert not is_closed(t[:-1])


@pytest.mark.parametrize("writer,suffix", [(write_stl, ".stl"), (write_obj, ".obj")])
def test_mesh_files_read_back(tmp_path, writer, suffix):
    v, t = tessellate("capsule", (0.05, 0.2), 16)
    path = writer(tmp_path / f"part{suffix}", v, t)
    rv, rt = read_mesh(str(path), (2.0, 2.0, 2.0))
    ref = volume_moments(2.0 * v, t)
    got = volume_moments(rv, rt)
    assert is_closed(rt)
    assert got.measure == pytest.approx(ref.measure, rel=1e-6)  # STL stores float32
    np.testing.assert_allclose(got.covariance, ref.covariance, rtol=1e-5, atol=1e-12)


def test_unreadable_mesh_is_a_value_error(tmp_path):
    bad = tmp_path / "bad.stl"
    bad.write_bytes(b"\x00" * 10)
    with pytest.raises(ValueError):
        read_mesh(str(bad))


# --- the synthetic quadruped ---------------------------------------------------------------------


def _report(path, **identify):
    group, _ = find_symmetries(load_robot(path), samples=16, **identify)  # the shapes need no samples
    return group, geometry_report(group, load_geometry(path))


@pytest.fixture(scope="module")
def mirrored(tmp_path_factory):
    return _report(quadruped(tmp_path_factory.mktemp("quad")))


def test_mirrored_meshes_map_onto_each_other(mirrored):
    group, report = mirrored
    assert group.names == ["e", "s_xz", "s_yz", "r180_z"]
    for name in group.names:
        entry = report.element(name)
        assert entry.mirrored()
        assert entry.worst < 1e-9
        # every link with shapes is compared: base, thigh, and the shin with its foot (one body)
        pairs = [*entry.residuals, *(p for r in entry.residuals for p in r.parts)]
        links = {r.link for r in pairs} | {r.image for r in pairs}
        assert links >= {"base", "FL_thigh", "FR_shin", "HL_foot"}
    assert report.missing == ()


def test_a_foot_five_percent_larger_is_caught_and_located(tmp_path):
    group, report = _report(quadruped(tmp_path, foot_scale={"FL": 1.05}))
    assert "s_xz" in group.names  # the inertials are unchanged: dynamics cannot see it
    for name, partner in (("s_xz", "FR"), ("s_yz", "HL"), ("r180_z", "HR")):
        entry = report.element(name)
        assert not entry.mirrored()
        body = entry.residuals[0]  # the shin and its foot, fixed to it, are one body
        assert {body.link, body.image} == {"FL_shin", f"{partner}_shin"}
        foot = body.parts[0]
        assert {foot.link, foot.image} == {"FL_foot", f"{partner}_foot"}
        # radii of gyration and sqrt(area / 4 pi) scale by 1.05: 0.05 of the larger foot's size
        assert foot.relative == pytest.approx(0.05 / 1.05, rel=1e-5)
        assert foot.distance == pytest.approx(0.05 * FOOT_RADIUS, rel=1e-2)  # a 24-gon sphere's size
        assert all(p.relative < 1e-6 for p in body.parts[1:])
        assert all(r.relative < 1e-6 for r in entry.residuals[1:])
        words = body.describe(group.robot.length_scale)
        assert "most of all FL_foot mesh vs" in words or f"most of all {partner}_foot mesh vs FL_foot" in words


def test_a_moved_primitive_is_measured_exactly(tmp_path):
    shift = 1e-3  # under the tolerance: the primitives are matched one to one, corner by corner
    _, report = _report(quadruped(tmp_path, shin_shift=shift))
    pair = report.element("s_xz").residuals[0].parts[0]
    assert {pair.link, pair.image} == {"FL_shin", "FR_shin"}
    assert pair.method == "primitives"
    assert pair.distance == pytest.approx(shift, rel=1e-9)


def test_missing_mesh_is_reported_once_and_not_fatal(tmp_path):
    group, report = _report(quadruped(tmp_path, missing_foot=True))
    assert len(report.missing) == 1 and "no_such_foot.obj" in report.missing[0]
    entry = report.element("s_xz")
    assert entry.mirrored()
    assert not any("shin" in r.link for r in entry.residuals)  # the shin's body holds the unread foot


def test_rejected_candidates_are_compared_too(mirrored):
    group, report = mirrored
    rejected = {e.name: e.stage for e in report.elements if e.stage}
    assert rejected and set(rejected) <= {r.name for r in group.rejected}


def test_identify_geometry_prints_the_witness(tmp_path):
    from typer.testing import CliRunner

    from morphoid.cli.app import app

    path = quadruped(tmp_path, foot_scale={"FL": 1.05})
    result = CliRunner().invoke(app, ["identify", str(path), "--geometry", "--samples", "16", "-o", str(tmp_path / "q.yaml")])
    assert result.exit_code == 0, result.output
    assert "Geometry (collision shapes" in result.output
    assert "s_xz: shapes not mirrored" in result.output
    assert "most of all FL_foot mesh vs FR_foot mesh" in result.output or \
        "most of all FR_foot mesh vs FL_foot mesh" in result.output


# --- bundled robots: the geometry agrees with the dynamics ----------------------------------------


@pytest.mark.parametrize("name", slow_after(["solo12", "anymal"]))
def test_bundled_meshes_agree_with_the_dynamics(name):
    """talos_full is not here: its s_xz holds for the dynamics (approximate) but its grippers are copied,
    not mirrored, as test_talos_hands_are_copied_not_mirrored shows for talos."""
    group, report = _report(name)
    assert group.order > 1
    for e in group.elements:
        assert report.element(e.name).mirrored(), report.element(e.name).residuals[0].describe(
            group.robot.length_scale)
    broken = [e for e in report.elements if e.stage == "dynamics"]
    assert all(not e.mirrored() for e in broken)


@pytest.mark.slow
def test_talos_hands_are_copied_not_mirrored():
    """talos_reduced's mirror holds for the dynamics within tol, but not for the hands' meshes."""
    group, report = _report("talos", ignore_limits=True)
    entry = report.element("s_xz")
    assert not entry.mirrored()
    bad = {r.link for r in entry.residuals if r.relative > GEOMETRY_TOL}
    assert bad and all("arm" in link or "gripper" in link for link in bad)
    assert any(r.link.startswith("leg_left") and r.relative < 1e-9 for r in entry.residuals)


# --- the geometry verifies where the inertias cannot -----------------------------------------------


def _cli(*args):
    from typer.testing import CliRunner

    from morphoid.cli.app import app

    return CliRunner().invoke(app, [*map(str, args)])


def test_impossible_inertias_get_their_geometric_group(tmp_path):
    from morphoid.symmetry.group import SymmetryGroup

    path = quadruped(tmp_path, impossible_thigh=True)
    refused = _cli("identify", path, "-o", tmp_path / "no.yaml")
    assert refused.exit_code == 2
    assert "triangle inequality" in refused.output and "--geometry" in refused.output
    assert not (tmp_path / "no.yaml").exists()

    done = _cli("identify", path, "--geometry", "--samples", "16", "-o", tmp_path / "q.yaml")
    assert done.exit_code == 0, done.output
    assert "C2xC2 (order 4)" in done.output and "verifies the group" in done.output
    spec = SymmetryGroup.load(tmp_path / "q.yaml")
    assert spec.names == ["e", "s_xz", "s_yz", "r180_z"]
    assert {e.status for e in spec.elements} == {"geometric"}
    assert spec.kinematic_only
    assert any("verified by geometry" in w for w in spec.warnings)
    assert any("triangle inequality" in w and "the geometry did" in w for w in spec.warnings)


def test_geometry_drops_the_elements_a_larger_foot_breaks(tmp_path):
    from morphoid.geometry import geometric_group

    path = quadruped(tmp_path, foot_scale={"FL": 1.05})
    kinematic, _ = find_symmetries(load_robot(path), kinematic_only=True, samples=16)
    assert kinematic.order == 4
    group, report = geometric_group(kinematic, load_geometry(path))
    assert group.names == ["e"] and group.label == "C1"
    dropped = {r.name: r for r in group.rejected if r.stage == "geometry"}
    assert set(dropped) == {"s_xz", "s_yz", "r180_z"}
    assert all("FL_foot mesh" in r.reason for r in dropped.values())


# --- inertials against the shapes ------------------------------------------------------------------


def test_inertials_of_the_mirrored_quadruped_match_its_shapes(tmp_path):
    from morphoid.geometry import inertial_findings

    path = quadruped(tmp_path)
    assert inertial_findings(load_robot(path), load_geometry(path)) == ()


def test_an_inertial_swapped_between_unlike_links_is_flagged(tmp_path):
    from morphoid.geometry import inertial_findings

    path = quadruped(tmp_path, swap_inertials=("FL_thigh", "FL_foot"))
    found = inertial_findings(load_robot(path), load_geometry(path))
    kinds = {(f.kind, f.link) for f in found}
    # the thigh's CoM (0.1 m down its 0.2 m length) on the 3 cm foot sphere: outside its box
    assert ("com-outside", "FL_foot") in kinds
    # the foot sphere's inertia on the 0.2 m thigh: largest radius of gyration 19 mm vs 59 mm
    assert ("inertia-unlike-shape", "FL_thigh") in kinds
    # and the foot now carries the other thighs' numbers: the same tensor on unlike links
    assert any(f.kind == "placeholder" and f.link == "FL_foot" and f.other.endswith("_thigh") for f in found)
    assert not any("FR_foot" in (f.link, f.other) and f.kind != "placeholder" for f in found)
    message = next(f.message for f in found if f.kind == "com-outside")
    assert "70 mm outside" in message and "FL_foot" in message


@pytest.mark.slow
def test_bundled_inertials_that_hold(tmp_path):
    from morphoid.geometry import inertial_findings

    for name in ("solo12", "talos", "go2", "anymal"):
        assert inertial_findings(load_robot(name), load_geometry(name)) == (), name


def test_check_geometry_notes_the_swapped_inertial_on_its_line(tmp_path):
    path = quadruped(tmp_path, swap_inertials=("FL_thigh", "FL_foot"))
    result = _cli("check", path, "--min-order", "1", "--geometry", "--format", "github")
    assert result.exit_code == 0, result.output  # notes do not fail the check
    lines = [x for x in result.output.splitlines() if "MORPHOID009" in x]
    foot_line = next(n for n, text in enumerate(path.read_text().splitlines(), 1) if 'link name="FL_foot"' in text)
    assert any(x.startswith("::notice") and f"line={foot_line}," in x and "FL_foot" in x and "outside" in x
               for x in lines)
    assert "MORPHOID009" not in _cli("check", path, "--min-order", "1", "--format", "github").output


def test_check_reverifies_a_geometric_spec_by_the_shapes(tmp_path):
    from morphoid.check.gate import check_robot

    spec = tmp_path / "q.yaml"
    path = quadruped(tmp_path / "recorded", impossible_thigh=True)
    assert _cli("identify", path, "--geometry", "--samples", "16", "-o", spec).exit_code == 0
    same = check_robot(path, spec)  # loads although the inertias are impossible: the shapes decide
    assert same.holds and [e.status for e in same.elements] == ["holds"] * 3

    larger = check_robot(quadruped(tmp_path / "edited", impossible_thigh=True, foot_scale={"FL": 1.05}), spec)
    assert not larger.holds
    broken = [f for f in larger.findings if f.rule.id == "MORPHOID001"]
    assert {f.element for f in broken} == {"s_xz", "s_yz", "r180_z"}
    assert all(f.target == ("link", "FL_foot") and "verified by geometry" in f.message
               and "FL_foot mesh" in f.message for f in broken)
    assert larger.line_of(broken[0]) is not None  # annotations point at the <link>

    result = _cli("check", tmp_path / "edited" / "meshquad.urdf", "--spec", spec)
    assert result.exit_code == 1 and "MORPHOID001" in result.output


@pytest.fixture(scope="module")
def geometric_spec(tmp_path_factory):
    """A spec the geometry verified (--kinematic-only --geometry) of a robot whose inertias are fine."""
    folder = tmp_path_factory.mktemp("geometric")
    path = quadruped(folder)
    spec = folder / "q.yaml"
    made = _cli("identify", path, "--kinematic-only", "--geometry", "--samples", "16", "-o", spec)
    assert made.exit_code == 0, made.output
    return folder, path, spec


def _samples(robot, n=8):
    rng = np.random.default_rng(0)
    return {"q_js": rng.uniform(-0.5, 0.5, (n, robot.n_js)), "v_js": rng.normal(size=(n, robot.n_js))}


def test_augment_and_decompose_warn_on_a_geometric_spec(geometric_spec):
    import warnings

    from morphoid.augmentation import augment
    from morphoid.errors import GeometricWarning
    from morphoid.harmonic.decompose import decompose_trajectory
    from morphoid.symmetry.group import SymmetryGroup

    _, path, spec = geometric_spec
    group = SymmetryGroup.load(spec)
    robot = load_robot(path)
    arrays = _samples(robot)
    with pytest.warns(GeometricWarning, match="s_xz, s_yz, r180_z were verified by the robot's shapes"):
        augment(arrays, group)
    with pytest.warns(GeometricWarning, match="splitting the energy by them"):
        decompose_trajectory(group, path, q=arrays["q_js"], v=arrays["v_js"], dt=0.01)
    dynamic, _ = find_symmetries(robot, samples=16)  # the same group verified by the dynamics: no warning
    with warnings.catch_warnings():
        warnings.simplefilter("error", GeometricWarning)
        augment(arrays, dynamic)


def test_the_cli_says_the_dynamics_were_not_verified(geometric_spec):
    folder, path, spec = geometric_spec
    data = folder / "walk.npz"
    np.savez(data, **_samples(load_robot(path)))
    augmented = _cli("augment", data, "--spec", spec, "-o", folder / "walk.augmented.npz")
    assert augmented.exit_code == 0, augmented.output
    words = " ".join(augmented.output.split())  # the console wraps long lines
    assert words.count("warning: s_xz, s_yz, r180_z were verified by the robot's shapes, not by its dynamics") == 1
    assert "GeometricWarning" not in words  # in the CLI's words, once
    decomposed = _cli("decompose", data, "--spec", spec, "--q", "q_js", "--v", "v_js")
    assert decomposed.exit_code == 0, decomposed.output
    words = " ".join(decomposed.output.split())
    assert "splitting the energy by them assumes the dynamics share the symmetry" in words
    assert "GeometricWarning" not in words
