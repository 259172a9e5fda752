"""A quadruped with meshes written by the test itself (STL and OBJ tessellated from primitives).

Rectangular base (box collision), four legs at (+-0.25, +-0.12, 0): hip (x axis) -> thigh link
(a cylinder mesh, STL) -> knee (y axis) -> shin link (a box primitive) -> fixed foot (a sphere
mesh, OBJ). Mirrored placement, one mesh file per part: by construction the symmetry group is
C2xC2 (s_xz, s_yz, r180_z) and every shape maps onto its partner's exactly. Inertias are those
of the solids, so dynamics agrees; the knobs break one thing at a time.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from morphoid.geometry.surface import tessellate, write_obj, write_stl

LEGS = {"FL": (0.25, 0.12), "FR": (0.25, -0.12), "HL": (-0.25, 0.12), "HR": (-0.25, -0.12)}
FOOT_RADIUS = 0.03
THIGH = (0.025, 0.2)  # cylinder radius, length


def solid_box(m, a, b, c):
    return m / 12.0 * np.diag([b * b + c * c, a * a + c * c, a * a + b * b])


def solid_cylinder(m, r, h):
    return m * np.diag([(3 * r * r + h * h) / 12, (3 * r * r + h * h) / 12, r * r / 2])


def solid_sphere(m, r):
    return 0.4 * m * r * r * np.eye(3)


def _inertial(m, com, inertia) -> str:
    i = np.asarray(inertia, dtype=float).tolist()
    com = [float(c) for c in com]
    return (f'<inertial><origin xyz="{com[0]!r} {com[1]!r} {com[2]!r}"/><mass value="{m!r}"/>'
            f'<inertia ixx="{i[0][0]!r}" ixy="{i[0][1]!r}" ixz="{i[0][2]!r}" iyy="{i[1][1]!r}" '
            f'iyz="{i[1][2]!r}" izz="{i[2][2]!r}"/></inertial>')


def write_meshes(folder: Path) -> dict[str, str]:
    """thigh.stl (cylinder along z, centred) and foot.obj (sphere), relative file names."""
    folder.mkdir(parents=True, exist_ok=True)
    write_stl(folder / "thigh.stl", *tessellate("cylinder", THIGH, 24))
    write_obj(folder / "foot.obj", *tessellate("sphere", (FOOT_RADIUS,), 24))
    return {"thigh": "meshes/thigh.stl", "foot": "meshes/foot.obj"}


def quadruped(folder: Path, *, foot_scale: dict[str, float] | None = None, shin_shift: float = 0.0,
              impossible_thigh: bool = False, swap_inertials: tuple[str, str] | None = None,
              missing_foot: bool = False, name: str = "meshquad") -> Path:
    """Write ``folder/NAME.urdf`` and its meshes; return the URDF path.

    ``foot_scale``: leg -> scale of its foot mesh (the inertial stays the unscaled sphere's);
    ``shin_shift``: FL shin box moved along x by this much [m]; ``impossible_thigh``: every
    thigh's inertia violates the triangle inequality (ixx > iyy + izz); ``swap_inertials``: the
    ``<inertial>`` of two links exchanged; ``missing_foot``: the feet name a mesh that is absent.
    """
    files = write_meshes(folder / "meshes")
    foot_scale = foot_scale or {}
    foot_file = "meshes/no_such_foot.obj" if missing_foot else files["foot"]
    inertials = {"base": (8.0, (0.0, 0.0, 0.0), solid_box(8.0, 0.6, 0.3, 0.1))}
    thigh_mass = 2.0 if impossible_thigh else 0.6  # over 5% of the robot: an error, not a warning
    thigh_inertia = np.diag([1.0, 0.1, 0.1]) if impossible_thigh else solid_cylinder(thigh_mass, *THIGH)
    links = []
    for leg in LEGS:
        inertials[f"{leg}_thigh"] = (thigh_mass, (0.0, 0.0, -0.1), thigh_inertia)
        inertials[f"{leg}_shin"] = (0.3, (0.0, 0.0, -0.1), solid_box(0.3, 0.03, 0.03, 0.2))
        inertials[f"{leg}_foot"] = (0.1, (0.0, 0.0, 0.0), solid_sphere(0.1, FOOT_RADIUS))
    if swap_inertials:
        a, b = swap_inertials
        inertials[a], inertials[b] = inertials[b], inertials[a]

    def link(name: str, geometry: str) -> str:
        m, com, inertia = inertials[name]
        return f'<link name="{name}">{_inertial(m, com, inertia)}<collision>{geometry}</collision></link>\n'

    links.append(link("base", '<geometry><box size="0.6 0.3 0.1"/></geometry>'))
    joints = []
    for leg, (x, y) in LEGS.items():
        s = foot_scale.get(leg, 1.0)
        shift = shin_shift if leg == "FL" else 0.0
        links.append(link(f"{leg}_thigh", f'<origin xyz="0 0 -0.1"/><geometry><mesh filename="{files["thigh"]}"/>'
                                          '</geometry>'))
        links.append(link(f"{leg}_shin", f'<origin xyz="{shift!r} 0 -0.1"/><geometry><box size="0.03 0.03 0.2"/>'
                                         '</geometry>'))
        links.append(link(f"{leg}_foot", f'<geometry><mesh filename="{foot_file}" scale="{s!r} {s!r} {s!r}"/>'
                                         '</geometry>'))
        joints.append(f'<joint name="{leg}_hip" type="revolute"><parent link="base"/><child link="{leg}_thigh"/>'
                      f'<origin xyz="{x!r} {y!r} 0"/><axis xyz="1 0 0"/>'
                      '<limit lower="-1" upper="1" effort="10" velocity="10"/></joint>\n')
        joints.append(f'<joint name="{leg}_knee" type="revolute"><parent link="{leg}_thigh"/>'
                      f'<child link="{leg}_shin"/><origin xyz="0 0 -0.2"/><axis xyz="0 1 0"/>'
                      '<limit lower="-2" upper="2" effort="10" velocity="10"/></joint>\n')
        joints.append(f'<joint name="{leg}_ankle" type="fixed"><parent link="{leg}_shin"/>'
                      f'<child link="{leg}_foot"/><origin xyz="0 0 -0.2"/></joint>\n')
    path = folder / f"{name}.urdf"
    path.write_text(f'<robot name="{name}">\n' + "".join(links) + "".join(joints) + "</robot>\n")
    return path
