"""Representations of a symmetry group on the robot's spaces, and the modes of its isotypic basis."""

# The subpackage's public modules (imported on use: `from morphoid.reps import ...`).
__all__ = ["fields", "fixed_point", "modes", "representations", "spec_arrays"]
