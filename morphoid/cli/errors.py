"""One place that turns library errors into a one-line message and an exit code."""

from __future__ import annotations

import functools
import sys

import typer

from morphoid.cli.wording import cli_wording
from morphoid.errors import MorphoidError


def report(error: MorphoidError) -> None:
    """Print ``morphoid: error: ...`` on stderr (no traceback, no markup), in the flags' wording."""
    sys.stderr.write(f"morphoid: error: {cli_wording(str(error))}\n")


def handle_errors(command):
    """Decorate a typer command: a MorphoidError becomes one line on stderr and exit code 2."""

    @functools.wraps(command)
    def wrapper(*args, **kwargs):
        try:
            return command(*args, **kwargs)
        except MorphoidError as e:
            report(e)
            raise typer.Exit(e.exit_code) from None

    return wrapper
