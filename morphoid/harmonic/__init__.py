"""Dynamics' harmonic analysis: decompose trajectories into the isotypic subspaces."""
