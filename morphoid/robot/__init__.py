"""The robot: reading descriptions (URDF, xacro, MJCF), validating them, the model and its kinematics."""
