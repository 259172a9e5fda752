"""Files: symmetry specs and their arrays, data files, trajectories, MorphoSymm configs."""

# The subpackage's public modules (imported on use: `from morphoid.io import ...`).
__all__ = ["arrays", "artifacts", "atomic", "compiled_schema", "engines", "lerobot", "morphosymm", "mujoco_state",
           "rosbag", "spec", "trajectory"]
