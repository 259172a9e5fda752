"""Synthetic MJCF files in the ways people write them, each with a hand-expanded twin.

- :func:`humanoid`: a gym/dm_control-like humanoid whose abdomen, hips and shoulders carry two or
  three hinges in one body (``split=True``: the same robot written with one joint per body and
  massless bodies in between, as morphoid reads it);
- :func:`star`: a hexapod-like star whose legs come from ``<replicate>`` (``expanded=True``: the
  legs written out with MuJoCo's name suffixes), or from ``<frame>`` elements (``frames=True``).

Sagittal (x-z plane) mirror: right and left hinges about x and z have opposite axes, about y the
same; every inertia is diagonal in axes the mirror keeps.
"""

from __future__ import annotations

import math

HEADER = '<mujoco model="{name}">\n  <compiler angle="degree"/>\n'
_INERTIA = '<inertial pos="{pos}" mass="{mass}" diaginertia="{diag}"/>'


def _inertial(pos: str, mass: float, diag: str) -> str:
    return _INERTIA.format(pos=pos, mass=mass, diag=diag)


def _chain(name: str, attrs: str, joints: list[str], inner: str, split: bool) -> str:
    """A body with several joints, or (split) its chain of massless bodies, the body last."""
    if not split:
        return f'<body name="{name}" {attrs}>{"".join(joints)}{inner}</body>'
    text = f'<body name="{name}">{joints[-1]}{inner}</body>'
    for joint in reversed(joints[:-1]):
        joint_name = joint.split('name="')[1].split('"')[0]
        text = f'<body name="{name}__{joint_name}">{joint}{text}</body>'
    head, rest = text.split(">", 1)  # the outermost body takes the pose
    return f"{head} {attrs}>{rest}"


def humanoid(split: bool = False) -> str:
    """The humanoid (module docstring): 21 hinges, a free torso, sagittal mirror."""
    legs, arms = [], []
    for side, s in (("right", -1), ("left", 1)):
        foot = _chain(f"{side}_foot", 'pos="0 0 -0.45"',
                      [f'<joint name="{side}_ankle_y" axis="0 1 0" range="-50 50"/>',
                       f'<joint name="{side}_ankle_x" axis="{-s} 0 0" pos="0 0 0.08" '
                       'range="-50 50"/>'],
                      _inertial("0.03 0 -0.02", 1.1, "0.002 0.005 0.006"), split)
        shin = (f'<body name="{side}_shin" pos="0 {0.01 * s} -0.4">'
                f'<joint name="{side}_knee" pos="0 0 0.02" axis="0 -1 0" range="-160 -2"/>'
                + _inertial("0 0 -0.2", 2.6, "0.03 0.03 0.004") + foot + "</body>")
        hips = [f'<joint name="{side}_hip_x" axis="{-s} 0 0" range="-25 5"/>',
                f'<joint name="{side}_hip_z" axis="0 0 {-s}" range="-60 35"/>',
                f'<joint name="{side}_hip_y" axis="0 1 0" range="-110 20"/>']
        legs.append(_chain(f"{side}_thigh", f'pos="0 {0.1 * s} -0.04"', hips,
                           _inertial("0 0 -0.17", 4.5, "0.06 0.06 0.01") + shin, split))
        shoulders = [f'<joint name="{side}_shoulder1" axis="2 {-s} 1" range="-75 75"/>',
                     f'<joint name="{side}_shoulder2" axis="0 {s} 1" range="-80 80"/>']
        lower = (f'<body name="{side}_lower_arm" pos="0.18 {0.18 * s} -0.18">'
                 f'<joint name="{side}_elbow" axis="0 {-s} 1" range="-70 70"/>'
                 + _inertial(f"0.09 {0.09 * s} 0.09", 1.2, "0.006 0.006 0.006") + "</body>")
        arms.append(_chain(f"{side}_upper_arm", f'pos="0 {0.17 * s} 0.06"', shoulders,
                           _inertial(f"0.08 {0.08 * s} -0.08", 1.6, "0.01 0.01 0.01") + lower,
                           split))
    pelvis = ('<body name="pelvis" pos="0 0 -0.165">'
              '<joint name="abdomen_x" pos="0 0 0.1" axis="1 0 0" range="-35 35"/>'
              + _inertial("0 0 0", 5.2, "0.05 0.04 0.06") + "".join(legs) + "</body>")
    abdomen = _chain("lower_waist", 'pos="-0.01 0 -0.26"',
                     ['<joint name="abdomen_z" pos="0 0 0.065" axis="0 0 1" range="-45 45"/>',
                      '<joint name="abdomen_y" pos="0 0 0.065" axis="0 1 0" range="-75 30"/>'],
                     _inertial("0 0 0", 2.4, "0.02 0.015 0.02") + pelvis, split)
    torso = ('<body name="torso" pos="0 0 1.4"><freejoint name="root"/>'
             + _inertial("0 0 0.02", 8.9, "0.3 0.25 0.12") + "".join(arms) + abdomen + "</body>")
    return (HEADER.format(name="humanoid") + "  <worldbody>\n" + torso.replace("><", ">\n<")
            + "\n  </worldbody>\n</mujoco>\n")


def _leg(name: str, attrs: str, suffix: str = "") -> str:
    return (f'<body name="{name}{suffix}" {attrs}><joint name="{name}_hip{suffix}" axis="0 0 1" '
            'range="-30 30"/>' + _inertial("0.1 0 0", 0.4, "0.001 0.004 0.004")
            + f'<body name="{name}_shin{suffix}" pos="0.2 0 0"><joint name="{name}_knee{suffix}" '
            'axis="0 1 0" range="-20 70"/>' + _inertial("0.1 0 -0.05", 0.25, "0.001 0.003 0.003")
            + "</body></body>")


def star(n: int = 6, *, expanded: bool = False, frames: bool = False, sep: str = "_") -> str:
    """A star of ``n`` legs (module docstring); the legs start 0.3 m out, turned about z."""
    step = 360 / n
    if expanded:
        digits = len(str(n))
        legs = []
        for k in range(n):
            a = math.radians(step * k)
            pos = f"{0.3 * math.cos(a)!r} {0.3 * math.sin(a)!r} 0"
            legs.append(_leg("leg", f'pos="{pos}" euler="0 0 {step * k!r}"',
                             f"{sep}{k:0{digits}d}"))
        body = "".join(legs)
    elif frames:
        body = "".join(f'<frame euler="0 0 {step * k!r}"><frame pos="0.3 0 0">'
                       + _leg(f"leg{k}", "") + "</frame></frame>" for k in range(n))
    else:
        body = (f'<replicate count="{n}" euler="0 0 {step!r}" sep="{sep}">'
                + _leg("leg", 'pos="0.3 0 0"') + "</replicate>")
    return (HEADER.format(name="star") + '  <worldbody>\n    <body name="hub" pos="0 0 0.5">'
            '<freejoint name="root"/>' + _inertial("0 0 0", 3.0, "0.02 0.02 0.03")
            + body + "</body>\n  </worldbody>\n</mujoco>\n")


def star_flat_frames(n: int = 6) -> str:
    """:func:`star` with ``frames=True`` written out: each leg at its composed pose."""
    legs = []
    for k in range(n):
        a = math.radians(360 / n * k)
        legs.append(_leg(f"leg{k}", f'pos="{0.3 * math.cos(a)!r} {0.3 * math.sin(a)!r} 0" '
                                    f'euler="0 0 {360 / n * k!r}"'))
    return (HEADER.format(name="star") + '  <worldbody>\n    <body name="hub" pos="0 0 0.5">'
            '<freejoint name="root"/>' + _inertial("0 0 0", 3.0, "0.02 0.02 0.03")
            + "".join(legs) + "</body>\n  </worldbody>\n</mujoco>\n")
