"""Write a synthetic URDF (tests/urdf_factory.py) as the same robot in MJCF.

Each link becomes a ``<body>``, each joint the ``<joint>`` of its child body (fixed joints none);
joint origins become body ``pos``/``euler`` (``eulerseq="XYZ"``: URDF's roll-pitch-yaw about fixed
axes). The options reproduce MJCF patterns found in MuJoCo Menagerie:

- ``degrees``: ``compiler angle="degree"`` (MuJoCo's default) for ranges, refs and eulers;
- ``classes``: joint ranges and damping from a ``childclass`` default, overridden per joint;
- ``refs``: ``{joint: ref}``, the body written at qpos = ref (cassie's knees), so the MJCF robot at
  qpos equals the URDF robot at q = qpos;
- ``geom_bodies``: links written with a box geom of the link's mass instead of ``<inertial>`` (the
  box's edges recovered from its diagonal inertia), so pinocchio computes their inertia;
- ``free``: a ``<freejoint/>`` on the root body (a floating base, as morphoid gives the URDF);
- ``inertia_as``: ``full`` (``fullinertia``), or ``quat``/``euler``: principal moments
  (``diaginertia``) in a principal frame given by a ``quat`` (w x y z) or an ``euler``;
- ``body_quat``: body orientations as ``quat`` instead of ``euler``.
"""

from __future__ import annotations

import math

import numpy as np
from lxml import etree


def _v(text: str | None, n: int = 3) -> list[float]:
    return [float(x) for x in text.split()] if text else [0.0] * n


def _fmt(values) -> str:
    return " ".join(repr(float(x)) for x in values)


def urdf_to_mjcf(urdf: str, *, degrees: bool = False, classes: bool = False,
                 refs: dict[str, float] | None = None, geom_bodies: set[str] = frozenset(),
                 free: bool = True, inertia_as: str = "full", body_quat: bool = False) -> str:
    """The MJCF text of the same robot (see the module docstring)."""
    refs = refs or {}
    root = etree.fromstring(urdf.encode())
    links = {lk.get("name"): lk for lk in root.iter("link")}
    joint_of = {j.find("child").get("link"): j for j in root.iter("joint")}
    children: dict[str, list[str]] = {}
    for child, j in joint_of.items():
        children.setdefault(j.find("parent").get("link"), []).append(child)
    (base,) = [n for n in links if n not in joint_of]
    unit = 180 / math.pi if degrees else 1.0

    def body(name: str, depth: int) -> str:
        pad = "  " * depth
        attrs = f'name="{name}"'
        lines = []
        j = joint_of.get(name)
        if j is not None:
            origin = j.find("origin")
            xyz = _v(origin.get("xyz") if origin is not None else None)
            rpy = _v(origin.get("rpy") if origin is not None else None)
            axis = _v(j.find("axis").get("xyz")) if j.find("axis") is not None else [1, 0, 0]
            ref = refs.get(j.get("name"), 0.0)
            if ref:  # the body as written is the URDF link at q = ref
                rpy = _rpy_after(rpy, axis, ref)
            if body_quat:
                attrs += f' pos="{_fmt(xyz)}" quat="{_fmt(_quat(_rot(rpy)))}"'
            else:
                attrs += f' pos="{_fmt(xyz)}" euler="{_fmt(np.array(rpy) * unit)}"'
            if j.get("type") != "fixed":
                kind = "slide" if j.get("type") == "prismatic" else "hinge"
                limit = j.find("limit")
                jattrs = f'name="{j.get("name")}" type="{kind}" axis="{_fmt(axis)}"'
                if limit is not None and j.get("type") != "continuous":
                    scale = unit if kind == "hinge" else 1.0
                    lo, hi = float(limit.get("lower")) * scale, float(limit.get("upper")) * scale
                    if not (classes and (lo, hi) == (-2.0 * unit, 2.0 * unit)):
                        jattrs += f' range="{_fmt([lo, hi])}"'
                if ref:
                    jattrs += f' ref="{ref * (unit if kind == "hinge" else 1.0)!r}"'
                lines.append(f"{pad}  <joint {jattrs}/>")
        if classes and depth == 2:
            attrs += ' childclass="leg"'
        inertial = links[name].find("inertial")
        if inertial is not None:
            mass = float(inertial.find("mass").get("value"))
            com = _v(inertial.find("origin").get("xyz"))
            t = inertial.find("inertia")
            xx, yy, zz, xy, xz, yz = (float(t.get(k)) for k in ("ixx", "iyy", "izz", "ixy", "ixz",
                                                                  "iyz"))
            if name in geom_bodies:
                edges = np.sqrt(6 / mass * np.array([yy + zz - xx, xx + zz - yy, xx + yy - zz]))
                lines.append(f'{pad}  <geom type="box" size="{_fmt(edges / 2)}" '
                             f'pos="{_fmt(com)}" mass="{mass!r}"/>')
            elif inertia_as == "full":
                lines.append(f'{pad}  <inertial pos="{_fmt(com)}" mass="{mass!r}" '
                             f'fullinertia="{_fmt([xx, yy, zz, xy, xz, yz])}"/>')
            else:
                tensor = np.array([[xx, xy, xz], [xy, yy, yz], [xz, yz, zz]])
                moments, frame = np.linalg.eigh(tensor)
                frame[:, 2] *= np.linalg.det(frame)  # a rotation
                if inertia_as == "quat":
                    where = f'quat="{_fmt(_quat(frame))}"'
                else:
                    import pinocchio as pin

                    where = f'euler="{_fmt(pin.rpy.matrixToRpy(frame) * unit)}"'
                lines.append(f'{pad}  <inertial pos="{_fmt(com)}" mass="{mass!r}" {where} '
                             f'diaginertia="{_fmt(moments)}"/>')
        if free and depth == 1:
            lines.insert(0, f"{pad}  <freejoint/>")
        for child in children.get(name, []):
            lines.append(body(child, depth + 1))
        return f"{pad}<body {attrs}>\n" + "\n".join(lines) + f"\n{pad}</body>"

    angle = "degree" if degrees else "radian"
    default = ""
    if classes:
        lim = _fmt([-2.0 * unit, 2.0 * unit])
        default = ('  <default>\n    <joint damping="0.1"/>\n    <default class="leg">\n'
                   f'      <joint range="{lim}" damping="0.5"/>\n    </default>\n  </default>\n')
    return (f'<mujoco model="{root.get("name")}">\n'
            f'  <compiler angle="{angle}" eulerseq="XYZ" autolimits="true"/>\n{default}'
            f"  <worldbody>\n{body(base, 1)}\n  </worldbody>\n</mujoco>\n")


def _rpy_after(rpy, axis, angle) -> list[float]:
    """URDF rpy of the frame Rz(y) Ry(p) Rx(r) turned by ``angle`` about its own ``axis``."""
    import pinocchio as pin

    r, p, y = rpy
    rot = pin.rpy.rpyToMatrix(r, p, y) @ pin.exp3(np.array(axis, float) * angle)
    return list(pin.rpy.matrixToRpy(rot))


def _rot(rpy) -> np.ndarray:
    import pinocchio as pin

    return pin.rpy.rpyToMatrix(*rpy)


def _quat(rot: np.ndarray) -> list[float]:
    """w x y z of a rotation matrix."""
    import pinocchio as pin

    q = pin.Quaternion(rot)
    return [q.w, q.x, q.y, q.z]


# --- robots with ball joints (no URDF twin: URDF has no ball joint) ---------------------------

_HIP_COM = np.array([0.012, 0.021, -0.18])  # the front-left thigh, base axes [m]
_HIP_INERTIA = np.array([[0.020, 0.001, 0.002], [0.001, 0.021, -0.003], [0.002, -0.003, 0.005]])
_SHIN_COM = np.array([0.006, -0.004, -0.19])
_SHIN_INERTIA = np.array([[0.010, 0.0005, 0.001], [0.0005, 0.011, 0.0002], [0.001, 0.0002, 0.002]])


def ball_legged(legs: int = 2, *, tilted: bool = True, loops: str = "") -> str:
    """A floating base with 2 (left/right: C2) or 4 (K4 = C2xC2) legs, each a ball hip and a knee.

    Leg k is the front-left leg reflected by S_k = diag(sx, sy, 1): hip at (sx a, sy b, 0), CoMs
    S c and inertias S I S. With ``tilted`` each thigh frame is turned (the front-left one by
    (0.3, -0.2, 0.5) rad, leg k's by S_k Q S_k), so the ball rotations B = det(R) F_i^T R F_j of
    the mirrors are not diagonal. ``loops`` is written into an ``<equality>`` as it is.
    """
    import pinocchio as pin

    signs = [(1, 1), (1, -1)] if legs == 2 else [(1, 1), (1, -1), (-1, 1), (-1, -1)]
    names = {(1, 1): "fl", (1, -1): "fr", (-1, 1): "hl", (-1, -1): "hr"}
    q0 = pin.exp3(np.array([0.3, -0.2, 0.5])) if tilted else np.eye(3)
    bodies = []
    for sx, sy in signs:
        S = np.diag([sx, sy, 1.0])
        F = S @ q0 @ S  # proper: a rotation conjugated by a reflection
        n = names[(sx, sy)] if legs == 4 else {1: "l", -1: "r"}[sy]
        hip = S @ np.array([0.15 if legs == 4 else 0.0, 0.1, -0.05])

        def local(x, F=F, S=S):
            return F.T @ (S @ x)

        def tensor(inertia, F=F, S=S):
            t = F.T @ S @ inertia @ S @ F
            return [t[0, 0], t[1, 1], t[2, 2], t[0, 1], t[0, 2], t[1, 2]]

        knee_pos = local(np.array([0.0, 0.02, -0.4]))
        bodies.append(
            f'      <body name="{n}_thigh" pos="{_fmt(hip)}" quat="{_fmt(_quat(F))}">\n'
            f'        <joint name="{n}_hip" type="ball"/>\n'
            f'        <inertial pos="{_fmt(local(_HIP_COM))}" mass="1.5" '
            f'fullinertia="{_fmt(tensor(_HIP_INERTIA))}"/>\n'
            f'        <body name="{n}_shin" pos="{_fmt(knee_pos)}">\n'
            f'          <joint name="{n}_knee" type="hinge" axis="{_fmt(local(np.array([0.0, 1.0, 0.0])))}" '
            f'range="-1 1"/>\n'
            f'          <inertial pos="{_fmt(local(_SHIN_COM))}" mass="0.8" '
            f'fullinertia="{_fmt(tensor(_SHIN_INERTIA))}"/>\n'
            f"        </body>\n      </body>")
    equality = f"  <equality>\n{loops}\n  </equality>\n" if loops else ""
    return (f'<mujoco model="ball{legs}">\n  <compiler angle="radian" autolimits="true"/>\n'
            '  <worldbody>\n    <body name="pelvis" pos="0 0 1">\n      <freejoint/>\n'
            '      <inertial pos="0 0 0" mass="5" diaginertia="0.1 0.08 0.05"/>\n'
            + "\n".join(bodies) + f"\n    </body>\n  </worldbody>\n{equality}</mujoco>\n")


def assert_refused_in_one_line(tmp_path, text: str, expected: str) -> None:
    """``text`` as an MJCF file: load_robot refuses it in one line naming the file and ``expected``;
    identify exits 2 with that line (no traceback, no internal error) and writes nothing."""
    import pytest
    from typer.testing import CliRunner

    from morphoid.cli.app import app
    from morphoid.errors import DescriptionError
    from morphoid.robot.load import load_robot

    path = tmp_path / "robot.xml"
    path.write_text(text)
    with pytest.raises(DescriptionError) as raised:
        load_robot(path)
    message = str(raised.value)
    assert message.startswith(f"{path}: ") and expected in message and "\n" not in message
    result = CliRunner().invoke(app, ["identify", str(path), "-o", str(tmp_path / "out.yaml")])
    assert result.exit_code == 2 and "Traceback" not in result.output
    assert "internal error" not in result.output
    assert not (tmp_path / "out.yaml").exists()
