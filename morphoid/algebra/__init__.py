"""Robot-free group theory: finite groups, their irreducible representations, isotypic bases, point groups."""
