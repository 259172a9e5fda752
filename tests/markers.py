"""The ``slow`` marker for suites parametrized over robots or groups.

``python -m pytest -m "not slow"`` (the developer's fast run) keeps the first values, which cover
the mechanism; the full run (.ci/run) takes them all.
"""

from __future__ import annotations

import pytest


def slow_after(values, fast: int = 1) -> list:
    """``values`` as pytest params, all but the first ``fast`` marked slow (tuples unpack)."""
    return [pytest.param(*(v if isinstance(v, tuple) else (v,)), marks=() if k < fast else pytest.mark.slow)
            for k, v in enumerate(values)]
