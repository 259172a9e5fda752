"""morphoid: find, verify and use the morphological symmetries of a robot from its URDF.

>>> import morphoid
>>> group = morphoid.identify("solo12")
>>> group.label, group.order
('C2xC2xC2', 8)
"""

from .errors import DescriptionError, MorphoidError, RobotNotFound, SpecError, UnsupportedDescription
from .identify import DEFAULT_TOL, find_symmetries, identify
from .loading import load_robot
from .symmetry_group import SymmetryGroup

__all__ = [
    "DEFAULT_TOL",
    "DescriptionError",
    "MorphoidError",
    "RobotNotFound",
    "SpecError",
    "SymmetryGroup",
    "UnsupportedDescription",
    "find_symmetries",
    "identify",
    "load_robot",
]

__version__ = "0.1.0"
