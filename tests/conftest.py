import os

import pytest

os.environ.setdefault("COLUMNS", "160")  # pin rich's width for CLI output assertions
os.environ.pop("FORCE_COLOR", None)


@pytest.fixture(scope="session")
def identified():
    """``identify(robot, **options)``, computed once per session (per xdist worker) for each robot and options.

    Many modules identify the same bundled robots with the same options; a SymmetryGroup is a frozen
    dataclass that the tests only read, so each gets the same group a fresh call would return.
    """
    from morphoid import identify

    cache = {}

    def get(robot: str, **options):
        key = (robot, tuple(sorted(options.items())))
        if key not in cache:
            cache[key] = identify(robot, **options)
        return cache[key]

    return get


@pytest.fixture(scope="session")
def solo12_group(identified):
    return identified("solo12")
