"""Dynamics' harmonic analysis: decompose trajectories into the isotypic subspaces."""

# The subpackage's public modules (imported on use: `from morphoid.harmonic import ...`).
__all__ = ["decompose", "inertia", "inputs", "plot", "readings", "series", "window"]
