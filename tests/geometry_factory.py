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


def mjcf_quadruped(folder: Path, *, moved: str | None = None, by: float = 0.01, name: str = "meshquad_mjcf") -> Path:
    """The quadruped of :func:`quadruped` as MJCF: ``folder/NAME.xml``; return its path.

    Every geom type morphoid reads: the torso a box (collision) under a visual ellipsoid (class
    ``visual``: contype and conaffinity 0), each thigh the STL cylinder mesh (asset ``thigh``
    under ``compiler meshdir``) with a visual cylinder by ``fromto``, each shin a capsule by
    ``fromto``, each foot (welded, no joint) the OBJ sphere mesh (an unnamed asset: MuJoCo names
    it ``foot`` after its file). MuJoCo's half sizes are written, so the shapes are those of the
    URDF. ``moved``: the body whose collision geom is moved by ``by`` metres along x. (No knob
    for impossible inertias: MuJoCo itself refuses to compile them.)
    """
    write_meshes(folder / "meshes")

    def shift(body: str) -> float:
        return by if body == moved else 0.0

    def inertial(m, com, inertia) -> str:
        d = [float(x) for x in np.diag(inertia)]
        return (f'<inertial pos="{com[0]!r} {com[1]!r} {com[2]!r}" mass="{m!r}" '
                f'diaginertia="{d[0]!r} {d[1]!r} {d[2]!r}"/>')

    legs = []
    for leg, (x, y) in LEGS.items():
        r, h = THIGH
        legs.append(
            f'<body name="{leg}_thigh" pos="{x!r} {y!r} 0">'
            f'<joint name="{leg}_hip" axis="1 0 0" range="-1 1"/>'
            + inertial(0.6, (0, 0, -0.1), solid_cylinder(0.6, *THIGH))
            + f'<geom type="mesh" mesh="thigh" pos="{shift(leg + "_thigh")!r} 0 -0.1"/>'
            f'<geom class="visual" type="cylinder" fromto="0 0 0 0 0 {-h!r}" size="{r!r}"/>'
            f'<body name="{leg}_shin" pos="0 0 -0.2">'
            f'<joint name="{leg}_knee" axis="0 1 0" range="-2 2"/>'
            + inertial(0.3, (0, 0, -0.1), solid_box(0.3, 0.03, 0.03, 0.2))
            + f'<geom type="capsule" fromto="{shift(leg + "_shin")!r} 0 0 {shift(leg + "_shin")!r} 0 -0.2" '
            'size="0.015"/>'
            f'<body name="{leg}_foot" pos="0 0 -0.2">'
            + inertial(0.1, (0, 0, 0), solid_sphere(0.1, FOOT_RADIUS))
            + f'<geom type="mesh" mesh="foot" pos="{shift(leg + "_foot")!r} 0 0"/>'
            "</body></body></body>\n")
    text = (f'<mujoco model="{name}">\n<compiler angle="radian" meshdir="meshes"/>\n'
            '<default><default class="visual"><geom contype="0" conaffinity="0"/></default></default>\n'
            '<asset><mesh name="thigh" file="thigh.stl"/><mesh file="foot.obj"/></asset>\n'
            '<worldbody>\n<geom type="plane" size="2 2 0.1"/>\n'
            '<body name="torso" pos="0 0 0.5"><freejoint/>'
            + inertial(8.0, (0, 0, 0), solid_box(8.0, 0.6, 0.3, 0.1))
            + f'<geom type="box" pos="{shift("torso")!r} 0 0" size="0.3 0.15 0.05"/>'
            '<geom class="visual" type="ellipsoid" size="0.3 0.15 0.06"/>\n'
            + "".join(legs) + "</body>\n</worldbody>\n</mujoco>\n")
    path = folder / f"{name}.xml"
    path.write_text(text)
    return path
