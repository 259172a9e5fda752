"""``morphoid robots``: the robots that can be loaded by name."""

from __future__ import annotations

import typer

from morphoid.cli.console import console
from morphoid.cli.options import Command


def robots() -> None:
    """List the robots bundled in example-robot-data that morphoid can load by name."""
    from rich.table import Table

    from morphoid.errors import MorphoidError
    from morphoid.robot.bundled import bundled_robots, portable_source

    found = bundled_robots()
    if not found:
        raise MorphoidError("example-robot-data is not installed: pip install example-robot-data")
    table = Table(title=f"{len(found)} bundled robots")
    for col in ("name", "base", "description"):
        table.add_column(col)
    for name in sorted(found):
        b = found[name]
        table.add_row(name, "floating" if b.floating_base else "fixed", portable_source(b.path))
    console().print(table)


def register(app: typer.Typer) -> None:
    """Add ``robots`` to the ``morphoid`` app."""
    app.command("robots", cls=Command)(robots)
