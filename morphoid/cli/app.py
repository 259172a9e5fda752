"""The ``morphoid`` command line: parses options, calls the library, renders with rich.

This module only assembles the app: each command lives in ``morphoid.cli.<name>_cmd`` and imports
what it shares from ``console`` and ``options``, never this module. Every outcome (library errors,
usage errors, Ctrl-C) becomes an exit code in one place, :func:`morphoid.cli.errors.exit_code`,
which the app's click group runs for every invocation: from the console script, ``python -m
morphoid``, ``app()`` or typer's ``CliRunner`` alike.
"""

from __future__ import annotations

import sys
from typing import Annotated

import typer
from typer.core import TyperGroup

from morphoid.cli import (
    augment_cmd,
    basis_cmd,
    check_cmd,
    decompose_cmd,
    export_cmd,
    identify_cmd,
    robots_cmd,
    show_cmd,
)
from morphoid.cli.errors import exit_code

COMMANDS = (identify_cmd, robots_cmd, basis_cmd, export_cmd, show_cmd, augment_cmd, check_cmd, decompose_cmd)


class MorphoidGroup(TyperGroup):
    """The app's click group: every invocation goes through the one error map."""

    def main(self, args=None, prog_name=None, complete_var=None, standalone_mode=True, **extra):
        """Run a command; exit (standalone) or return its exit code, errors printed as one line."""
        argv = list(sys.argv[1:] if args is None else args)
        code = exit_code(lambda: super(MorphoidGroup, self).main(
            argv, prog_name, complete_var, standalone_mode=False, **extra), argv)
        if standalone_mode:
            sys.exit(code)
        return code


app = typer.Typer(
    name="morphoid",
    cls=MorphoidGroup,
    help="Find, verify and use the morphological symmetries of a robot from its URDF, xacro or MJCF.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,  # help texts say "[default: ...]" literally; rich would eat the brackets
    context_settings={"help_option_names": ["-h", "--help"]},
)


def _print_version(value: bool) -> None:
    if value:
        from morphoid import __version__

        sys.stdout.write(f"morphoid {__version__}\n")
        raise typer.Exit(0)


@app.callback()
def _options(
    version: Annotated[bool, typer.Option("--version", is_eager=True, callback=_print_version,
                                          help="Print the version and exit.")] = False,
) -> None:
    """Find, verify and use the morphological symmetries of a robot from its URDF, xacro or MJCF."""


for _command in COMMANDS:
    _command.register(app)


def main() -> None:
    """Entry point of the console script and ``python -m morphoid``."""
    app()


if __name__ == "__main__":
    main()
