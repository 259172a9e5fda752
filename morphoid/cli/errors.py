"""The one map from what a command raised to a line on stderr and an exit code.

0 success, 1 a check that found something broken, 2 a library error (:class:`MorphoidError`) or a
usage error (one line, no traceback), 130 Ctrl-C, 1 an internal error (one line, asking for a
report; ``MORPHOID_DEBUG=1`` re-raises it). :func:`exit_code` is used by the app's ``main`` for
the console script, ``python -m morphoid``, ``app()`` and typer's ``CliRunner`` alike.
"""

from __future__ import annotations

import glob
import os
import sys
from collections.abc import Callable

import typer

from morphoid.cli.wording import cli_wording
from morphoid.errors import MorphoidError, UsageError, shorten

OUTPUT_OPTIONS = ("-o", "--output", "--plot")
# click's usage-error base, reached through typer's public BadParameter (a click UsageError):
# typer up to 0.15 re-exports click's exceptions, later ones vendor click; no private module either way.
CLICK_ERROR = next(c for c in typer.BadParameter.__mro__ if c.__name__ == "ClickException")


def _asks_for_help(error: BaseException) -> bool:
    """True for click 8.2's NoArgsIsHelpError (a command run without its arguments); 8.1 prints the help itself."""
    return any(c.__name__ == "NoArgsIsHelpError" for c in type(error).__mro__)


def report(error: MorphoidError) -> None:
    """Print ``morphoid: error: ...`` on stderr (no traceback, no markup), in the flags' wording."""
    sys.stderr.write(f"morphoid: error: {cli_wording(str(error))}\n")


def exit_code(invoke: Callable[[], object], argv: list[str]) -> int:
    """Run ``invoke`` (click in non-standalone mode) on ``argv``; print errors as one line; the exit code."""
    try:
        refuse_folder_outputs(argv)
        code = invoke()  # non-standalone click returns Exit codes instead of raising
        return code if isinstance(code, int) else 0
    except MorphoidError as e:
        report(e)
        return e.exit_code
    except (typer.Exit, SystemExit) as e:
        code = getattr(e, "exit_code", getattr(e, "code", 0))
        return code if isinstance(code, int) else 0
    except typer.Abort as e:
        # click turns EOFError into Abort as well as Ctrl-C; only Ctrl-C is an interruption
        if isinstance(e.__cause__, EOFError):
            report(MorphoidError(f"an input ended unexpectedly ({e.__cause__ or 'EOFError'}); "
                                 "check that the files given are complete"))
            return 2
        sys.stderr.write("morphoid: interrupted\n")
        return 130
    except CLICK_ERROR as e:
        if _asks_for_help(e):
            # `morphoid` alone asks for help, as `morphoid -h` does: help on stdout, exit 0 (click 8.2+ would exit 2)
            ctx = getattr(e, "ctx", None)
            sys.stdout.write(ctx.get_help() + "\n" if ctx is not None else str(e) + "\n")
            return 0
        report(MorphoidError(usage_message(e)))
        return 2
    except Exception as e:
        if os.environ.get("MORPHOID_DEBUG"):
            raise
        message = shorten(f"{type(e).__name__}: {e}")
        sys.stderr.write(f"morphoid: internal error: {message} "
                         "(set MORPHOID_DEBUG=1 for the traceback and please report it)\n")
        return 1


def refuse_folder_outputs(argv: list[str]) -> None:
    """Refuse ``-o DIR/``: click turns it into Path("DIR"), a file, before any check sees the slash.

    ``augment FOLDER`` or ``augment "GLOB"`` writes one file per recording into the folder ``-o``
    names, so there the slash is what it means.
    """
    if _augments_many(argv):
        return
    for k, arg in enumerate(argv):
        option, _, value = arg.partition("=")
        if option in OUTPUT_OPTIONS and not value and k + 1 < len(argv):
            value = argv[k + 1]
        elif option not in OUTPUT_OPTIONS or not value:
            continue
        if value.endswith(("/", os.sep)):
            raise UsageError(f"{option} {value}: names a folder; name a file in it, e.g. {option} "
                             f"{value}out.yaml")


def _augments_many(argv: list[str]) -> bool:
    """``augment`` given a folder or a glob, wherever it stands among the options.

    The other arguments augment takes are files, names and numbers.
    """
    if not argv or argv[0] != "augment":
        return False
    outputs = {argv[k + 1] for k, a in enumerate(argv[:-1]) if a in OUTPUT_OPTIONS}
    return any(glob.has_magic(a) or os.path.isdir(a) for a in argv[1:]
               if not a.startswith("-") and a not in outputs)


def usage_message(error: Exception) -> str:
    """A click usage error on one line: the command, what is wrong, where to read the usage."""
    ctx = getattr(error, "ctx", None)
    command = ctx.command_path if ctx is not None else "morphoid"
    return f"{command}: {error.format_message().rstrip('.')}; see {command} --help"
