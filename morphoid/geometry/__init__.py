"""Geometry as a second witness: link shapes (meshes, primitives) checked under each symmetry.

``shapes`` reads every link's collision or visual shapes (meshes through coal, which pinocchio
brings), ``mjcf_geoms`` every MJCF body's geoms, ``load`` either; ``surface`` integrates
triangle surfaces and solids; ``mirror`` compares a body's shapes with its image's; ``witness``
gives the verdict on a group and the group the geometry verifies; ``inertials`` holds each
``<inertial>`` against its link's shapes.
"""

from morphoid.geometry.inertials import InertialFinding, inertial_findings
from morphoid.geometry.load import load_geometry
from morphoid.geometry.mirror import GEOMETRY_TOL, PairResidual, geometry_residuals
from morphoid.geometry.shapes import RobotGeometry, Shape
from morphoid.geometry.witness import GEOMETRIC, GeometryReport, geometric_group, geometry_report

__all__ = [
    "GEOMETRIC",
    "GEOMETRY_TOL",
    "GeometryReport",
    "InertialFinding",
    "PairResidual",
    "RobotGeometry",
    "Shape",
    "geometric_group",
    "geometry_report",
    "geometry_residuals",
    "inertial_findings",
    "load_geometry",
]
