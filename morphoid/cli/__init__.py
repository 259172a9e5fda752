"""The morphoid command-line application (typer)."""
