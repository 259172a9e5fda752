import doctest
import subprocess
import sys

import morphoid


def test_package_docstring_examples_run():
    result = doctest.testmod(morphoid)
    assert result.attempted >= 4 and result.failed == 0


def test_identify_does_not_import_the_heavy_optional_modules():
    code = "import sys, morphoid; morphoid.symmetry.identify; print('scipy.linalg' in sys.modules, 'matplotlib' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.split() == ["False", "False"]


def test_lazy_exports_resolve():
    for name in morphoid.__all__:
        assert getattr(morphoid, name) is not None
