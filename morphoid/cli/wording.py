"""How the command line words a library message: the library names a parameter, the user typed a flag.

Library messages name what a Python caller can pass (``drop_nan=True``, ``package_dirs=[DIR]``,
``TrajectoryKeys(q=NAME)``); on the command line the same advice is a flag. :data:`FLAG_WORDING`
is the one table from the first to the second, applied to every error line the CLI prints.
"""

from __future__ import annotations

import re
from collections.abc import Callable

FLAG_WORDING: tuple[tuple[re.Pattern, str | Callable[[re.Match], str]], ...] = (
    (re.compile(r"\bdrop_nan=True\b"), "--drop-nan"),
    (re.compile(r"\bTrajectoryKeys\((q|v|tau|t|dt)=NAME\)"), r"--\1 NAME"),
    (re.compile(r"\bpackage_dirs=\[DIR\]"), "--package-dir DIR"),
    (re.compile(r"\bpackage_dirs\b"), "--package-dir"),
    (re.compile(r"\bxacro_args=\{'([^']*)': 'value'\}"), r"--xacro-arg \1:=value"),
    (re.compile(r"\bxacro_args=\.\.\. applies"), "--xacro-arg applies"),
    (re.compile(r"\bkinematic_only=True\b"), "--kinematic-only"),
    (re.compile(r"^fixed_base=True:"), "--fixed-base:"),
    (re.compile(r"\bdrop fixed_base=True\b"), "drop --fixed-base"),
    (re.compile(r"\bmake a spec with identify\(ROBOT, fixed_base=True\)"),
     "make a spec with morphoid identify ROBOT --fixed-base"),
    (re.compile(r"^a MorphoSymm config as the spec checks its own group_label; drop expect_group and min_order"),
     "--spec with a MorphoSymm config checks its own group_label; drop --expect-group / --min-order"),
    (re.compile(r"\bidentify it with fixed_base=True\b"), "identify it with --fixed-base"),
    (re.compile(r"^tol must be positive\b"), "--tol must be positive"),
    (re.compile(r"\bexpected=SPEC, expect_group=LABEL or min_order=N\b"),
     "--spec SPEC.yaml, --specs DIR, --expect-group LABEL or --min-order N"),
    (re.compile(r"\bmin_order=N must\b"), "--min-order must"),
    (re.compile(r"\bdata in MuJoCo's order\b"), "--qpos-order mujoco"),
    (re.compile(r"\bload the robot from its \.xml\b"), "pass --robot ROBOT.xml"),
    (re.compile(r"\bfields=\{'NAME': 'REP'\} \(e\.g\. \{'imu_acc': 'R3', 'energy': 'invariant'\}\)"),
     "--field NAME=REP (e.g. --field imu_acc=R3, --field energy=invariant)"),
    (re.compile(r"\bfields=\{'NAME': '([^']+)'\}"), r"--field NAME=\1"),
    (re.compile(r"\bexpected NAME=REP, e\.g\. 'imu_acc=R3'"), "expected NAME=REP, e.g. --field imu_acc=R3"),
    (re.compile(r"\bpass the same xacro_args\b"), "pass the same --xacro-arg NAME:=VALUE, with --robot FILE"),
    (re.compile(r"\bthe configuration q is random, neutral\b"), "--q takes random, neutral"),
    (re.compile(r"\bdraw its symmetries instead \(symmetry_picture\)"), "drop --modes"),
    (re.compile(r"\bsubgroup=\[([^\]]*)\]"), lambda m: "--elements " + m[1].replace("'", "").replace(", ", ",")),
    (re.compile(r"\bpass name='\.\.\.' to set another\b"), "pass --name to set another"),
    (re.compile(r"\bwith elements=\.\.\."), "with --elements"),
    (re.compile(r"\btopic='/TOPIC'"), "--topic /TOPIC"),
    (re.compile(r"\bwith invariant=\[NAME, \.\.\.\]"), "with --field NAME=invariant"),
    (re.compile(r"\binvariant=\['([^']*)'\]"), r"--field \1=invariant"),
    (re.compile(r"\bcameras='drop'"), "--cameras drop"),
    (re.compile(r"\bbase_topic='/TOPIC'"), "--base-topic /TOPIC"),
    (re.compile(r"\bbase_topic='([^']*)' is for"), r"--base-topic \1 is for"),
    (re.compile(r"\bengine='dask' needs"), "--engine dask needs"),
    (re.compile(r"\btopic='([^']*)' is for ROS bags"), r"--topic \1 is for ROS bags"),
    (re.compile(r"\belements='(gravity|all)'"), r"--elements \1"),
    (re.compile(r"^expect_group='([^']*)'"), r"--expect-group \1"),
    (re.compile(r"\bidentify\(ROBOT\)\.save\('([^']*)'\)"), r"morphoid identify ROBOT -o \1"),
)


def cli_wording(message: str) -> str:
    """``message`` with each parameter the library names replaced by the flag that sets it."""
    for pattern, flag in FLAG_WORDING:
        message = pattern.sub(flag, message)
    return message
