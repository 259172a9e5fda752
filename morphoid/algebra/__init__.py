"""Robot-free group theory: finite groups, their irreducible representations, isotypic bases, point groups."""

# The subpackage's public modules (imported on use: `from morphoid.algebra import ...`).
__all__ = ["assignment", "finite_group", "group_names", "isotypic", "point_group"]
