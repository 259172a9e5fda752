"""Export a symmetry group for reinforcement learning (index maps, Isaac Lab)."""
