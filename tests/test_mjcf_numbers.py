"""Malformed MJCF numbers and settings: exit 2, one line naming the file, the element, its line, the fix.

Each case is a file MuJoCo refuses (or one whose numbers have no physical reading), which
morphoid used to read as something else: a default class, degrees, an internal error.
"""

from __future__ import annotations

import pytest
from mjcf_factory import assert_refused_in_one_line
from typer.testing import CliRunner

from morphoid.robot.load import load_robot

runner = CliRunner()


def _file(leg: str = '<geom size="0.1"/>', head: str = "", body: str = 'pos="0 0 0"') -> str:
    return (f'<mujoco model="bad">{head}<worldbody><body name="base"><freejoint/>'
            '<inertial pos="0 0 0" mass="2" diaginertia="0.1 0.1 0.1"/>'
            f'\n<body name="leg" {body}><joint name="j" axis="0 1 0"/>\n{leg}\n</body>'
            "</body></worldbody></mujoco>")


CASES = {
    "unknown class": (_file('<geom class="nope" size="0.1"/>'),
                      '<geom> (line 3) in body "leg": class="nope" names no <default class>'),
    "unknown childclass": (_file(body='childclass="nope"'),
                           'body "leg" (line 2): childclass="nope" names no <default class>'),
    "nan body pos": (_file(body='pos="nan 0 0"'), 'body "leg" (line 2): pos="nan 0 0" is not finite'),
    "short body pos": (_file(body='pos="1 2"'), 'body "leg" (line 2): pos="1 2" is not 3 numbers'),
    "huge body pos": (_file(body='pos="1e300 0 0"'), 'pos="1e300 0 0" exceeds 1e+06 m'),
    "zero quat": (_file(body='quat="0 0 0 0"'), 'body "leg" (line 2): quat="0 0 0 0" has norm 0'),
    "nan quat": (_file(body='quat="nan 1 0 0"'), 'quat="nan 1 0 0" is not finite'),
    "zero axisangle": (_file(body='axisangle="0 0 0 30"'), 'axisangle="0 0 0 30" has norm 0'),
    "zero zaxis": (_file(body='zaxis="0 0 0"'), 'zaxis="0 0 0" has norm 0'),
    "parallel xyaxes": (_file(body='xyaxes="1 0 0 2 0 0"'), "has parallel x and y axes"),
    "two orientations": (_file(body='quat="1 0 0 0" euler="0 0 1"'),
                         "has quat and euler, several orientations"),
    "huge axis": (_file().replace('axis="0 1 0"', 'axis="1e308 1e308 0"'),
                  'joint "j" (line 2): axis="1e308 1e308 0" has norm 1.41e+308, outside'),
    "nan geom size": (_file('<geom size="nan"/>'), '<geom> (line 3) in body "leg": size="nan" is not finite'),
    "negative geom size": (_file('<geom size="-0.1"/>'), 'size="-0.1" is negative'),
    "nan density": (_file('<geom size="0.1" density="nan"/>'), 'density="nan" is not finite'),
    "negative density": (_file('<geom size="0.1" density="-5"/>'), 'density="-5" is negative'),
    "nan geom mass": (_file('<geom size="0.1" mass="nan"/>'), 'mass="nan" is not finite'),
    "tiny mass": (_file('<inertial pos="0 0 0" mass="1e-300" diaginertia="1 1 1"/>'),
                  "body \"leg\" (line 2) <inertial>: mass=\"1e-300\" kg is below MuJoCo's smallest"),
    "nan inertial orientation": (_file('<inertial pos="0 0 0" quat="0 0 0 0" mass="1" '
                                       'diaginertia="1 1 1"/>'),
                                 'body "leg" (line 2) <inertial>: quat="0 0 0 0" has norm 0'),
    "words in inertiagrouprange": (_file(head='<compiler inertiagrouprange="zero five"/>'),
                                   'compiler: inertiagrouprange="zero five" is not two whole numbers'),
    "angle rad": (_file(head='<compiler angle="rad"/>'), 'compiler: angle="rad" is not degree or radian'),
    "eulerseq": (_file(head='<compiler eulerseq="xyw"/>'), 'compiler: eulerseq="xyw" is not three'),
    "duplicate default class": (_file(head='<default><default class="a"><geom size="1"/></default>'
                                           '\n<default class="a"/></default>'),
                                '<default class="a"> (line 2): repeats the class of line 1'),
    "entities": ('<!DOCTYPE mujoco [<!ENTITY m "2">]>' + _file().replace('mass="2"', 'mass="&m;"'),
                 "mujoco: declares XML entities"),
    "limited without range": (_file().replace('axis="0 1 0"', 'axis="0 1 0" limited="true"'),
                              'joint "j" (line 2): is limited="true" but has no range'),
    "limited word": (_file().replace('axis="0 1 0"', 'axis="0 1 0" limited="yes"'),
                     'joint "j" (line 2): limited="yes" is not true, false or auto'),
    "default limited without range": (_file(head='<default><joint limited="true"/></default>'),
                                      'joint "j" (line 2): is limited="true" but has no range'),
    "nan joint range": (_file().replace('axis="0 1 0"', 'axis="0 1 0" range="0 nan"'),
                        'joint "j" (line 2): range="0 nan" is not finite'),
    "bad replicate count": (_file('<replicate count="many"><geom size="0.1"/></replicate>'),
                            '<replicate> (line 3): count="many" is not a whole number'),
    "nan connect anchor": (_file().replace("</mujoco>", '<equality>\n<connect body1="leg" body2="base" '
                                           'anchor="nan 0 0"/></equality></mujoco>'),
                           '<connect> (line 5): anchor="nan 0 0" is not finite'),
    "short weld relpose": (_file().replace("</mujoco>", '<equality>\n<weld body1="leg" relpose="0 0 1"/>'
                                           "</equality></mujoco>"),
                           '<weld> (line 5): relpose="0 0 1" is not 7 numbers'),
    "nan frame": (_file('<frame pos="0 nan 0"><geom size="0.1"/></frame>'),
                  '<frame> (line 3) in body "leg": pos="0 nan 0" is not finite'),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_mjcf_numbers_are_one_line_exit_2(tmp_path, case):
    assert_refused_in_one_line(tmp_path, *CASES[case])


def test_radian_and_degree_read_every_angle_alike(tmp_path):
    """euler, axisangle, joint range and ref in degrees give the robot the radian file gives."""
    import numpy as np

    def robot(unit: str, k: float) -> str:
        return (f'<mujoco><compiler angle="{unit}"/><worldbody><body name="b"><freejoint/><geom size="0.1"/>'
                f'<body name="a" euler="{0.3 * k!r} 0 {0.2 * k!r}"><joint name="j1" axis="0 1 0" range="{-0.5 * k!r} {1.1 * k!r}" ref="{0.1 * k!r}"/>'
                f'<geom size="0.05" pos="0.2 0 0"/><body name="c" axisangle="1 0 0 {0.4 * k!r}">'
                f'<joint name="j2" range="{-1.0 * k!r} {0.7 * k!r}"/><geom size="0.05" pos="0.2 0 0"/></body></body>'
                '</body></worldbody></mujoco>')

    (tmp_path / "rad.xml").write_text(robot("radian", 1.0))
    (tmp_path / "deg.xml").write_text(robot("degree", 180 / np.pi))
    rad, deg = load_robot(tmp_path / "rad.xml").model, load_robot(tmp_path / "deg.xml").model
    np.testing.assert_allclose(rad.lowerPositionLimit, deg.lowerPositionLimit, atol=1e-12)
    np.testing.assert_allclose(rad.upperPositionLimit, deg.upperPositionLimit, atol=1e-12)
    for i in range(rad.njoints):
        np.testing.assert_allclose(rad.jointPlacements[i].homogeneous,
                                   deg.jointPlacements[i].homogeneous, atol=1e-12)
