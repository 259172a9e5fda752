"""The symmetry gate for CI: compare a robot with its recorded spec and report the findings."""

# The subpackage's public modules (imported on use: `from morphoid.check import ...`).
__all__ = ["gate", "report", "run"]
