"""Cost of the geometry path per robot, as a ratio to identification itself (issue 28 item 6).

    python benchmarks/bench_geometry.py [ROBOT ...]

For each robot (default solo12, anymal, talos, icub), measured in one process, one run each:
identification (find_symmetries), reading the collision shapes, reading the visual shapes, the
mirror comparison of every element and rejected candidate (geometry_report) and the inertial
checks; then the geometry path's total over identification; then ``show``'s picture of every
element with the meshes drawn (shapes read, decimated, rendered to PNG) over the stick picture,
and the triangles drawn per panel. Without ``--geometry``, identify neither imports
morphoid.geometry nor reads a mesh: printed last, checked in a fresh process.
"""

from __future__ import annotations

import subprocess
import sys
import time
import warnings

DEFAULT = ("solo12", "anymal", "talos", "icub")


def timed(fn, *args, **kwargs):
    start = time.perf_counter()
    value = fn(*args, **kwargs)
    return value, time.perf_counter() - start


def main(names: list[str]) -> None:
    warnings.simplefilter("ignore")
    from morphoid.geometry import geometry_report, inertial_findings, load_geometry
    from morphoid.geometry.mirror import local_moments
    from morphoid.geometry.shapes import read_mesh
    from morphoid.robot.load import load_robot
    from morphoid.symmetry.identify import find_symmetries

    print(f"{'robot':10s} {'identify':>9s} {'collision':>10s} {'visual':>8s} {'mirror':>8s} {'inertials':>10s}"
          f" {'geometry / identify':>20s} {'show meshes / sticks':>21s} {'triangles':>16s}")
    for name in names or DEFAULT:
        read_mesh.cache_clear()
        local_moments.cache_clear()
        robot = load_robot(name, kinematic_only=True)
        (group, _), t_identify = timed(find_symmetries, robot)
        collision, t_collision = timed(load_geometry, name)
        visual, t_visual = timed(load_geometry, name, kind="visual")
        _, t_mirror = timed(geometry_report, group, collision, inertial_shapes=visual)
        _, t_inertials = timed(inertial_findings, robot, visual)
        total = t_collision + t_visual + t_mirror
        read_mesh.cache_clear()
        (_, meshes), t_meshes = timed(_picture, robot, group, True)
        _, t_sticks = timed(_picture, robot, group, False)
        drawn = f"{meshes.faces}/{meshes.faces_read}" if meshes is not None else "none"
        print(f"{name:10s} {t_identify:8.2f}s {t_collision:9.2f}s {t_visual:7.2f}s {t_mirror:7.2f}s "
              f"{t_inertials:9.2f}s {total / t_identify:19.2f}x {t_meshes / t_sticks:20.2f}x {drawn:>16s}")
    code = ("import sys, morphoid.cli.identify_cmd, morphoid.symmetry.identify; "
            "print(any(m.startswith('morphoid.geometry') for m in sys.modules))")
    loaded = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.strip()
    print(f"morphoid.geometry imported by identify without --geometry: {loaded}")


def _picture(robot, group, meshes: bool):
    """Render every element's panel to PNG in memory, as ``morphoid show`` does; (picture, meshes)."""
    import io

    from morphoid.show import scene
    from morphoid.show.meshes import drawable_geometry

    drawn = None
    if meshes:
        geometry, _ = drawable_geometry(robot)
        drawn = scene.picture_meshes(robot, geometry) if geometry is not None else None
    picture = scene.symmetry_picture(group, robot, scene.configuration(robot, "random", seed=0), meshes=drawn)
    scene.draw(picture).savefig(io.BytesIO(), format="png", dpi=picture.dpi)
    return picture, drawn


if __name__ == "__main__":
    main(sys.argv[1:])
