"""Names for isometries and Schoenflies symbols for finite groups of them (subgroups of O(3)).

Words are for people ("reflection through the xz-plane", "rotation by 120 deg about z"); names are
short and unique identifiers for the spec ("s_xz", "r120_z"). The Schoenflies symbol follows the
usual flowchart: principal axis of highest order n, perpendicular two-fold axes (D family), then
horizontal and vertical mirrors. Point groups are always printed with their order beside them.
"""

from __future__ import annotations

import numpy as np

_AXES = {"x": np.array([1.0, 0, 0]), "y": np.array([0, 1.0, 0]), "z": np.array([0, 0, 1.0])}
_PLANES = {"x": "yz", "y": "xz", "z": "xy"}


def _canonical_axis(u: np.ndarray) -> np.ndarray:
    u = u / np.linalg.norm(u)
    first = next(k for k in range(3) if abs(u[k]) > 1e-6)
    return u if u[first] > 0 else -u


def _axis_name(u: np.ndarray) -> str:
    for name, e in _AXES.items():
        if abs(abs(u @ e) - 1.0) < 1e-6:
            return name
    return "[" + ",".join(f"{(0.0 if abs(c) < 5e-4 else c):.3g}" for c in u) + "]"


def _rotation_axis_angle(R: np.ndarray) -> tuple[np.ndarray, float]:
    """Axis (canonical direction) and angle in [0, 360) deg of a proper rotation."""
    values, vectors = np.linalg.eig(R)
    axis = np.real(vectors[:, int(np.argmin(np.abs(values - 1.0)))])
    axis = _canonical_axis(axis)
    cos = np.clip((np.trace(R) - 1.0) / 2.0, -1.0, 1.0)
    sin = 0.5 * axis @ np.array([R[2, 1] - R[1, 2], R[0, 2] - R[2, 0], R[1, 0] - R[0, 1]])
    angle = np.degrees(np.arctan2(sin, cos)) % 360.0
    return axis, float(np.round(angle, 6) % 360.0)


def _fmt_deg(angle: float) -> str:
    return f"{angle:.0f}" if abs(angle - round(angle)) < 1e-4 else f"{angle:.2f}"


def describe(R: np.ndarray) -> tuple[str, str, str]:
    """(name, words, kind) of an isometry; kind is identity|rotation|reflection|inversion|rotoreflection."""
    if np.allclose(R, np.eye(3), atol=1e-9):
        return "e", "identity", "identity"
    if np.linalg.det(R) > 0:
        axis, angle = _rotation_axis_angle(R)
        ax = _axis_name(axis)
        return f"r{_fmt_deg(angle)}_{ax}", f"rotation by {_fmt_deg(angle)} deg about {ax}", "rotation"
    if np.allclose(R, -np.eye(3), atol=1e-9):
        return "i", "inversion through the base origin", "inversion"
    if np.allclose(R, R.T, atol=1e-9) and abs(np.trace(R) - 1.0) < 1e-6:
        values, vectors = np.linalg.eigh(R)
        normal = _canonical_axis(vectors[:, int(np.argmin(values))])
        ax = _axis_name(normal)
        plane = _PLANES.get(ax)
        if plane:
            return f"s_{plane}", f"reflection through the {plane}-plane", "reflection"
        return f"s_n{ax}", f"reflection through the plane with normal {ax}", "reflection"
    axis, angle = _rotation_axis_angle(-R)
    angle = (angle + 180.0) % 360.0
    ax = _axis_name(axis)
    return (f"rr{_fmt_deg(angle)}_{ax}", f"rotoreflection by {_fmt_deg(angle)} deg about {ax}",
            "rotoreflection")


def _reflection_normal(R: np.ndarray) -> np.ndarray | None:
    if np.linalg.det(R) < 0 and np.allclose(R, R.T, atol=1e-9) and abs(np.trace(R) - 1.0) < 1e-6:
        values, vectors = np.linalg.eigh(R)
        return vectors[:, int(np.argmin(values))]
    return None


def schoenflies(rotations: list[np.ndarray]) -> str:
    """Schoenflies symbol of a finite subgroup of O(3) given by all its matrices.

    The flowchart: no rotation (C1, Ci, Cs); several axes of order >= 3 (the cubic and icosahedral
    groups, by their number of rotations); else the principal axis of order n, n perpendicular
    two-fold axes (the D family), then the horizontal and vertical mirrors.
    """
    proper = [R for R in rotations if np.linalg.det(R) > 0 and not np.allclose(R, np.eye(3), atol=1e-9)]
    improper = [R for R in rotations if np.linalg.det(R) < 0]
    inversion = any(np.allclose(R, -np.eye(3), atol=1e-9) for R in improper)
    if not proper:
        return ("Ci" if inversion else "Cs") if improper else "C1"
    orders = _axis_orders(proper)
    if sum(k >= 3 for _, k in orders) > 1:
        return _polyhedral(len(proper) + 1, bool(improper), inversion, len(rotations))
    normals = [v for v in (_reflection_normal(R) for R in improper) if v is not None]
    return _axial(orders, normals, bool(improper))


def _axial(orders: list[tuple[np.ndarray, int]], normals: list[np.ndarray], improper: bool) -> str:
    """One principal axis of order n: the D family (n perpendicular two-fold axes), else C, S."""
    principal, order = max(orders, key=lambda t: t[1])
    perpendicular_c2 = sum(k == 2 and abs(a @ principal) < 1e-6 for a, k in orders)
    sigma_h = any(abs(abs(v @ principal) - 1.0) < 1e-6 for v in normals)
    if perpendicular_c2 >= 2 if order == 2 else perpendicular_c2 == order:
        return f"D{order}h" if sigma_h else (f"D{order}d" if improper else f"D{order}")
    if sigma_h:
        return f"C{order}h"
    if any(abs(v @ principal) < 1e-6 for v in normals):
        return f"C{order}v"
    return f"S{2 * order}" if improper else f"C{order}"


def _axis_orders(proper: list[np.ndarray]) -> list[tuple[np.ndarray, int]]:
    """Each rotation axis with its order (the number of rotations about it, plus the identity)."""
    axes: list[tuple[np.ndarray, int]] = []
    for R in proper:
        axis, _ = _rotation_axis_angle(R)
        k = next((k for k, (a, _) in enumerate(axes) if abs(abs(a @ axis) - 1.0) < 1e-6), None)
        if k is None:
            axes.append((axis, 2))
        else:
            axes[k] = (axes[k][0], axes[k][1] + 1)
    return axes


def _polyhedral(proper_count: int, improper: bool, inversion: bool, n: int) -> str:
    """T, Td, Th (12 rotations), O, Oh (24), I, Ih (60); ``G<n>`` for anything else."""
    if proper_count == 12:
        return "Th" if inversion else ("Td" if improper else "T")
    if proper_count == 24:
        return "Oh" if improper else "O"
    if proper_count == 60:
        return "Ih" if improper else "I"
    return f"G{n}"
