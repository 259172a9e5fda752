"""Where the commands print: the rich console on stdout and progress bars on stderr.

Shared by every command (``morphoid.cli.*_cmd``); the app imports the commands, the commands import
this module, never the app.
"""

from __future__ import annotations

import os
import sys
from collections.abc import Callable, Iterator
from contextlib import contextmanager

from rich.console import Console

Progress = Callable[[int, int], None]  # progress(done, total), the library's callback


def console() -> Console:
    """Rich console on stdout; plain when piped, honouring NO_COLOR and FORCE_COLOR."""
    width = int(os.environ["COLUMNS"]) if os.environ.get("COLUMNS", "").isdigit() else None
    if width is None and not sys.stdout.isatty():
        width = 140  # tables of joint maps need room; a pipe has no width of its own
    return Console(width=width, highlight=False, soft_wrap=False)


def on_terminal() -> bool:
    """Both stdout and stderr are terminals: only then may a progress bar be drawn.

    A bar on a piped stderr would put control characters into logs, and one beside a piped stdout
    would interleave with the redirected output's producer.
    """
    return sys.stdout.isatty() and sys.stderr.isatty()


@contextmanager
def progress_bar(label: str, minimum: int = 1, unit: str = "") -> Iterator[Progress | None]:
    """A transient rich progress bar on stderr, as a ``progress(done, total)`` callback for the library.

    Yields None (draw nothing) when not :func:`on_terminal`. The bar appears at the first call,
    and only if its ``total`` reaches ``minimum`` (a bar over a short task would only flicker).
    With a ``unit`` the counts are written with thousands separators and the unit
    ("250,000/1,000,000 samples").
    """
    if not on_terminal():
        yield None
        return
    from rich.progress import BarColumn, TextColumn, TimeRemainingColumn
    from rich.progress import Progress as Bar

    counts = f"{{task.completed:,.0f}}/{{task.total:,.0f}} {unit}" if unit else "{task.completed}/{task.total}"
    bar = Bar(TextColumn(label), BarColumn(), TextColumn(counts),
              TimeRemainingColumn(), console=Console(stderr=True), transient=True)
    task = None

    def update(done: int, total: int) -> None:
        nonlocal task
        if task is None and total >= minimum:
            bar.start()
            task = bar.add_task(label, total=total)
        if task is not None:
            bar.update(task, completed=done, total=total)

    try:
        yield update
    finally:
        bar.stop()
