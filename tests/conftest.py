import os

import pytest

os.environ.setdefault("COLUMNS", "160")  # pin rich's width for CLI output assertions
os.environ.pop("FORCE_COLOR", None)


@pytest.fixture(scope="session")
def solo12_group():
    from morphoid import identify

    return identify("solo12")
