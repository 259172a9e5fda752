"""Evidence for GEOMETRY_TOL: the shape residuals of every bundled robot's elements.

For each robot of example-robot-data: identify it (as ``morphoid identify``; with
``kinematic_only`` where its inertias are unusable), then compare the collision shapes (visual
where a link has none) of every element of the group and every candidate rejected after its joint
action was derived. Prints one line per element: robot, element, stage, dynamics worst residual,
geometry worst residual and its pair; then the largest residual among elements the dynamics
accepts and the smallest among those it rejects. ``python tools/geometry_evidence.py [NAMES]``.
"""

from __future__ import annotations

import sys
import time
import warnings

from morphoid.errors import MorphoidError
from morphoid.geometry import geometry_report, load_geometry
from morphoid.robot.bundled import bundled_robots
from morphoid.robot.load import load_robot
from morphoid.symmetry.identify import find_symmetries


def main(names: list[str]) -> None:
    """Print the evidence for the robots named (every bundled robot if none)."""
    warnings.simplefilter("ignore")
    robots = bundled_robots()
    accepted, rejected = [], []
    for name in names or sorted(robots):
        start = time.perf_counter()
        try:
            try:
                robot = load_robot(name)
                kinematic = False
            except MorphoidError:
                robot, kinematic = load_robot(name, kinematic_only=True), True
            group, _ = find_symmetries(robot, kinematic_only=kinematic)
            report = geometry_report(group, load_geometry(name))
        except MorphoidError as e:
            print(f"{name}: {e}")
            continue
        dynamics = {e.name: e.verification.worst for e in group.elements}
        dynamics |= {r.name: max((v for k, v in r.residuals.items() if k != "parameters"), default=float("nan"))
                     for r in group.rejected}
        for e in report.elements:
            where = e.residuals[0].describe(report.length_scale) if e.residuals else "no geometry"
            print(f"{name:24s} {e.name:8s} {e.stage or 'group':10s} dynamics {dynamics.get(e.name, float('nan')):.2e}"
                  f"  geometry {e.worst:.2e}  {where}")
            if e.name != "e" and e.residuals and not kinematic:
                (accepted if e.stage == "" else rejected).append((e.worst, name, e.name, where))
        print(f"{name:24s} {time.perf_counter() - start:.2f} s, {report.links_with_geometry} links with shapes, "
              f"{len(report.missing)} meshes not read")
    if accepted:
        print("largest among elements the dynamics accepts:", max(accepted))
    if rejected:
        print("smallest among candidates the dynamics rejects:", min(rejected))


if __name__ == "__main__":
    main(sys.argv[1:])
