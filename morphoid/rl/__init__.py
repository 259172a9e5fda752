"""Export a symmetry group for reinforcement learning (index maps, Isaac Lab)."""

# The subpackage's public modules (imported on use: `from morphoid.rl import ...`).
__all__ = ["export", "isaaclab", "layout", "patterns"]
