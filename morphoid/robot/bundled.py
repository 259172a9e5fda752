"""The robots bundled in example-robot-data, under the names of its own loader.

``morphoid identify go1`` (or ``erd:go1``, which no file or folder of the working folder
shadows), ``morphoid identify path/to/robot.urdf`` and a spec's recorded source
``example-robot-data:go1_description/urdf/go1.urdf`` all go through :func:`resolve_robot`;
:func:`portable_source` writes that last form.
"""

from __future__ import annotations

import difflib
import functools
import importlib.metadata
import os
import sys
from dataclasses import dataclass
from pathlib import Path

from morphoid.errors import RobotNotFound

__all__ = ["BUNDLED_NAME_PREFIX", "BUNDLED_PREFIX", "BundledRobot", "bundled_robots", "portable_source",
           "resolve_robot", "robots_dir"]

BUNDLED_PREFIX = "example-robot-data:"  # how a spec's source names a file of example-robot-data
BUNDLED_NAME_PREFIX = "erd:"  # a bundled robot by name, whatever the working folder holds

# name -> (URDF path under example-robot-data's robots/ folder, floating base).
# Names and files follow example_robot_data.robots_loader.ROBOTS (6.0). Floating base is its
# free_flyer, except for so100/so101: desk arms that its loader gives a free flyer.
CATALOGUE: dict[str, tuple[str, bool]] = {
    "a1": ("a1_description/urdf/a1.urdf", True),
    "alex_nub_hands": ("alex_description/urdf/alex_nub_hands.urdf", False),
    "alex_psyonic_hands": ("alex_description/urdf/alex_psyonic_hands.urdf", False),
    "alex_sake_hands": ("alex_description/urdf/alex_sake_hands.urdf", False),
    "alexander": ("alexander_description/urdf/alexander_v1.lowerBodyOnly.urdf", True),
    "allegro_left_hand": ("allegro_hand_description/urdf/allegro_left_hand.urdf", False),
    "allegro_right_hand": ("allegro_hand_description/urdf/allegro_right_hand.urdf", False),
    "anymal": ("anymal_b_simple_description/robots/anymal.urdf", True),
    "anymal_c": ("anymal_c_simple_description/urdf/anymal.urdf", True),
    "anymal_kinova": ("anymal_b_simple_description/robots/anymal-kinova.urdf", True),
    "asr_twodof": ("asr_twodof_description/urdf/TwoDofs.urdf", False),
    "b1": ("b1_description/urdf/b1.urdf", True),
    "b1_z1": ("b1_description/urdf/b1-z1.urdf", True),
    "baxter": ("baxter_description/urdf/baxter.urdf", False),
    "bolt": ("bolt_description/robots/bolt.urdf", True),
    "borinot": ("borinot_description/urdf/borinot_flying_arm_2.urdf", True),
    "centauro": ("centauro_description/urdf/centauro.urdf", True),
    "double_pendulum": ("double_pendulum_description/urdf/double_pendulum.urdf", False),
    "double_pendulum_continuous": (
        "double_pendulum_description/urdf/double_pendulum_continuous.urdf", False),
    "double_pendulum_simple": ("double_pendulum_description/urdf/double_pendulum_simple.urdf",
                               False),
    "finger_edu": ("finger_edu_description/robots/finger_edu.urdf", False),
    "g1": ("g1_description/urdf/g1_29dof_rev_1_0.urdf", True),
    "g1_with_hands": ("g1_description/urdf/g1_29dof_with_hand_rev_1_0.urdf", True),
    "go1": ("go1_description/urdf/go1.urdf", True),
    "go2": ("go2_description/urdf/go2.urdf", True),
    "hector": ("hector_description/robots/quadrotor_base.urdf", True),
    "hextilt": ("hextilt_description/urdf/hextilt_flying_arm_5.urdf", True),
    "human": ("human_description/robots/human.urdf", True),
    "hyq": ("hyq_description/robots/hyq_no_sensors.urdf", True),
    "icub": ("icub_description/robots/icub.urdf", True),
    "icub_reduced": ("icub_description/robots/icub_reduced.urdf", True),
    "iris": ("iris_description/robots/iris_simple.urdf", True),
    "kinova": ("kinova_description/robots/kinova.urdf", False),
    "laikago": ("laikago_description/urdf/laikago.urdf", True),
    "panda": ("panda_description/urdf/panda.urdf", False),
    "panda_collision": ("panda_description/urdf/panda_collision.urdf", False),
    "pr2": ("pr2_description/urdf/pr2.urdf", True),
    "quadruped": ("quadruped_description/urdf/quadruped.urdf", True),
    "romeo": ("romeo_description/urdf/romeo.urdf", True),
    "simple_humanoid": ("simple_humanoid_description/urdf/simple_humanoid.urdf", True),
    "simple_humanoid_classical": (
        "simple_humanoid_description/urdf/simple_humanoid_classical.urdf", True),
    "so100": ("so_arm_description/urdf/so100.urdf", False),
    "so101": ("so_arm_description/urdf/so101.urdf", False),
    "solo8": ("solo_description/robots/solo.urdf", True),
    "solo12": ("solo_description/robots/solo12.urdf", True),
    "talos": ("talos_data/robots/talos_reduced.urdf", True),
    "talos_arm": ("talos_data/robots/talos_left_arm.urdf", False),
    "talos_box": ("talos_data/robots/talos_reduced_box.urdf", True),
    "talos_full": ("talos_data/robots/talos_full_v2.urdf", True),
    "talos_full_box": ("talos_data/robots/talos_full_v2_box.urdf", True),
    "tiago": ("tiago_description/robots/tiago.urdf", False),
    "tiago_dual": ("tiago_description/robots/tiago_dual.urdf", False),
    "tiago_no_hand": ("tiago_description/robots/tiago_no_hand.urdf", False),
    "tiago_pro": ("tiago_pro_description/robots/tiago_pro.urdf", False),
    "ur3": ("ur_description/urdf/ur3_robot.urdf", False),
    "ur3_gripper": ("ur_description/urdf/ur3_gripper.urdf", False),
    "ur3_limited": ("ur_description/urdf/ur3_joint_limited_robot.urdf", False),
    "ur5": ("ur_description/urdf/ur5_robot.urdf", False),
    "ur5_gripper": ("ur_description/urdf/ur5_gripper.urdf", False),
    "ur5_limited": ("ur_description/urdf/ur5_joint_limited_robot.urdf", False),
    "ur10": ("ur_description/urdf/ur10_robot.urdf", False),
    "ur10_limited": ("ur_description/urdf/ur10_joint_limited_robot.urdf", False),
    "xarm7": ("xarm_description/urdf/xarm7.urdf", False),
    "z1": ("z1_description/urdf/z1.urdf", False),
}


@dataclass(frozen=True)
class BundledRobot:
    """A robot of example-robot-data.

    ``package_root`` is the folder holding the ``example-robot-data`` package folder: passed as a
    package dir (to :func:`~morphoid.robot.description.read_description` or pinocchio), it resolves the
    ``package://example-robot-data/robots/...`` URIs of the bundled URDFs.
    """

    name: str
    path: Path
    floating_base: bool
    package_root: Path

    @property
    def package_dirs(self) -> tuple[Path, Path]:
        """Package dirs resolving every mesh URI, including b1's ``package://b1_description/``."""
        return self.package_root, self.package_root / "example-robot-data" / "robots"


def robots_dir() -> Path | None:
    """Find the ``robots/`` folder of the installed example-robot-data; None if missing."""
    for candidate in _candidate_dirs():
        if candidate is not None and candidate.is_dir():
            return candidate
    return None


def bundled_robots() -> dict[str, BundledRobot]:
    """Map names to the catalogued robots whose URDF is installed (empty if none is)."""
    return dict(_bundled_robots())


def resolve_robot(arg: str) -> tuple[Path, BundledRobot | None]:
    """Find the description named by a robot argument: a file path, a bundled name, or a source.

    A source is how a spec records a bundled file (``example-robot-data:<path in robots/>``,
    :func:`portable_source`). Any existing file is returned: whether morphoid can read it is
    morphoid.robot.load.READERS' call.
    """
    if arg.startswith(BUNDLED_PREFIX):
        return _from_portable_source(arg)
    if arg.startswith(BUNDLED_NAME_PREFIX):
        return _by_name(arg[len(BUNDLED_NAME_PREFIX):], arg)
    path = Path(arg).expanduser()
    try:
        path.stat()
    except FileNotFoundError:
        pass
    except OSError as e:  # a name too long for the file system, a loop of links, ...
        raise RobotNotFound(f"{arg}: not a readable file ({e.strerror}); pass the robot's URDF or xacro, "
                            "or a bundled name") from e
    if path.is_file():
        return path, None
    robots = _bundled_robots()
    key = arg.strip().lower().replace("-", "_")
    if path.is_dir():
        bundled = (f'; the bundled robot of that name is "{BUNDLED_NAME_PREFIX}{key}"'
                   if key in robots else "")
        raise RobotNotFound(f"{arg}: is a folder, not a robot description; pass the .urdf, .xacro "
                            f"or .xml file inside it{bundled}")
    if key in robots:
        return robots[key].path, robots[key]
    if os.sep in arg or path.suffix:  # bundled names have no suffix: this was meant as a file
        raise RobotNotFound(f"{arg}: no such file")
    return _by_name(arg, arg)


def _by_name(name: str, arg: str) -> tuple[Path, BundledRobot]:
    """The bundled robot ``name``; RobotNotFound with the closest names if there is none."""
    robots = _bundled_robots()
    key = name.strip().lower().replace("-", "_")
    if key in robots:
        return robots[key].path, robots[key]
    if not robots:
        raise RobotNotFound(f'"{arg}" is not a file, and no bundled robots are available because '
                            "example-robot-data is not installed (pip install example-robot-data)")
    close = difflib.get_close_matches(key, list(robots), n=3, cutoff=0.5)
    hint = f"did you mean {', '.join(close)}? " if close else ""
    raise RobotNotFound(f'"{arg}" is neither a file nor a bundled robot; {hint}'
                        "`morphoid robots` lists them all")


def portable_source(path: Path) -> str:
    """How a spec records where the robot came from: bundled files by their place in the data."""
    root = robots_dir()
    if root is not None:
        try:
            return BUNDLED_PREFIX + path.resolve().relative_to(root.resolve()).as_posix()
        except ValueError:
            pass
    return str(path)


def _from_portable_source(arg: str) -> tuple[Path, BundledRobot | None]:
    """The file a spec's ``example-robot-data:...`` source names, and its catalogue entry if any."""
    root = robots_dir()
    relative = arg[len(BUNDLED_PREFIX):]
    if root is None or not (root / relative).is_file():
        raise RobotNotFound(f"{arg}: not in the installed example-robot-data "
                            "(pip install example-robot-data, or pass the description file itself)")
    for bundled in bundled_robots().values():
        if bundled.path.resolve() == (root / relative).resolve():
            return bundled.path, bundled
    return root / relative, None


@functools.cache
def _bundled_robots() -> dict[str, BundledRobot]:
    root = robots_dir()
    if root is None:
        return {}
    package_root = root.parent.parent
    return {
        name: BundledRobot(name, root / relative, floating, package_root)
        for name, (relative, floating) in CATALOGUE.items()
        if (root / relative).is_file()
    }


def _candidate_dirs():
    share = Path("share", "example-robot-data", "robots")
    try:  # example-robot-data >= 5 ships data only, in its cmeel prefix
        dist = importlib.metadata.distribution("example-robot-data")
        yield Path(dist.locate_file(Path("cmeel.prefix") / share))
    except importlib.metadata.PackageNotFoundError:
        pass
    try:  # example-robot-data 4.x ships a module that knows its install folder
        from example_robot_data.path import EXAMPLE_ROBOT_DATA_MODEL_DIR

        yield Path(EXAMPLE_ROBOT_DATA_MODEL_DIR)
    except ImportError:
        pass
    try:  # installed alongside pinocchio in the same prefix (cmeel, conda, robotpkg)
        import pinocchio

        for parent in Path(pinocchio.__file__).resolve().parents:
            yield parent / share
    except ImportError:
        pass
    prefixes = [sys.prefix, *os.environ.get("CMAKE_PREFIX_PATH", "").split(os.pathsep),
                *os.environ.get("AMENT_PREFIX_PATH", "").split(os.pathsep), "/opt/openrobots"]
    for prefix in filter(None, prefixes):
        yield Path(prefix) / share
        yield Path(prefix) / "cmeel.prefix" / share
