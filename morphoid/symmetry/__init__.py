"""Identification: unique bodies, candidate isometries, branches, joint actions, verification, the group."""

# The subpackage's public modules (imported on use: `from morphoid.symmetry import ...`).
__all__ = ["acceptance", "action", "branches", "candidates", "comparison", "continuous",
           "diagnosis", "element_selection", "elements", "group", "identify", "joint_action",
           "ladder", "limits", "loops", "matching", "verify"]
