"""Pictures of a robot's symmetries and modes."""

# The subpackage's public modules (imported on use: `from morphoid.show import ...`).
__all__ = ["meshes", "scene"]
