"""Checks of numeric options, each failing with one line and exit code 2 (a UsageError)."""

from __future__ import annotations

import math
import re

from morphoid.errors import UsageError
from morphoid.io.spec import MAX_SAMPLES


def check_tol(tol: float | None, option: str = "--tol") -> float | None:
    """A tolerance is a finite number > 0 (``nan`` and ``inf`` parse as floats)."""
    if tol is not None and not (math.isfinite(tol) and tol > 0):
        raise UsageError(f"{option} {tol}: must be a finite number > 0, e.g. {option} 7e-2")
    return tol


def check_samples(samples: int, option: str = "--samples") -> int:
    """Random configurations per test: 1 to ``MAX_SAMPLES`` (memory and time grow with it)."""
    if not 1 <= samples <= MAX_SAMPLES:
        shown = str(samples) if len(str(samples)) <= 20 else f"{str(samples)[:12]}... ({len(str(samples))} digits)"
        raise UsageError(f"{option} {shown}: must be between 1 and {MAX_SAMPLES}, e.g. {option} 128")
    return samples


def safe_stem(name: str, fallback: str = "robot") -> str:
    """A robot name usable as a default file name: no folders, no odd characters, short."""
    stem = re.sub(r"[^A-Za-z0-9_.+-]", "_", str(name)).strip(".")[:100]
    return stem or fallback
