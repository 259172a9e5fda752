"""The morphoid command-line application (typer)."""

# The subpackage's public modules (imported on use: `from morphoid.cli import ...`).
__all__ = ["app", "augment_cmd", "basis_cmd", "check_cmd", "console", "decompose_cmd", "errors",
           "export_cmd", "identify_cmd", "options", "render", "robots_cmd", "show_cmd", "wording"]
