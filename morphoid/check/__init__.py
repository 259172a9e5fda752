"""The symmetry gate for CI: compare a robot with its recorded spec and report the findings."""
