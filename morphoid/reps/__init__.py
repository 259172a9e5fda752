"""Representations of a symmetry group on the robot's spaces, and the modes of its isotypic basis."""
