"""The robot: reading descriptions (URDF, xacro, MJCF), validating them, the model and its kinematics."""

# The subpackage's public modules (imported on use: `from morphoid.robot import ...`).
__all__ = ["bundled", "description", "kinematics", "load", "mjcf", "mjcf_expand",
           "mjcf_validation", "model", "sampling", "urdf_xml", "validation"]
