"""Write a pip constraints file that pins every dependency pyproject.toml declares to its floor.

Each requirement's ``>=`` bound is the lowest version the project claims to work with; the file
pins it (``numpy==2.2``), so that

    python tools/lowest_constraints.py -o lowest.txt
    pip install -c lowest.txt -e ".[test]"

installs the declared lowest versions of the direct dependencies (their own dependencies resolve
as pip picks them) and the tests can prove the floors true. ``.ci/run`` does this in a separate
virtual environment and runs the fast suite there. The core dependencies and every extra are
pinned (``--extras`` picks fewer); a requirement without a floor is an error, listed with the others.
"""

from __future__ import annotations

import argparse
import re
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
# name, optional [extras], then the specifiers up to an environment marker
REQUIREMENT = re.compile(r"^\s*([A-Za-z0-9][A-Za-z0-9._-]*)\s*(?:\[[^\]]*\])?\s*([^;]*)")
FLOOR = re.compile(r">=\s*([0-9][A-Za-z0-9.+!-]*)")


def _read_pyproject(path: Path) -> dict:
    try:
        import tomllib
    except ModuleNotFoundError:  # Python 3.10
        import tomli as tomllib  # type: ignore[no-redef]
    return tomllib.loads(path.read_text())


def floors(requirements: list[str]) -> tuple[dict[str, str], list[str]]:
    """Map each distribution (lower-case) to its ``>=`` floor; also the requirements that have none."""
    pins: dict[str, str] = {}
    missing: list[str] = []
    for requirement in requirements:
        match = REQUIREMENT.match(requirement)
        floor = FLOOR.search(match.group(2)) if match else None
        if match is None or floor is None:
            missing.append(requirement)
            continue
        name = match.group(1).lower().replace("_", "-")
        if pins.get(name, floor.group(1)) != floor.group(1):
            missing.append(f"{requirement} (another entry says {name}>={pins[name]})")
        pins[name] = floor.group(1)
    return pins, missing


def declared(pyproject: dict, extras: list[str] | None) -> list[str]:
    """The core dependencies and those of ``extras`` (every extra when None)."""
    project = pyproject["project"]
    optional = project.get("optional-dependencies", {})
    unknown = sorted(set(extras or ()) - set(optional))
    if unknown:
        raise SystemExit(f"lowest_constraints: no extra named {', '.join(unknown)} "
                         f"(pyproject has {', '.join(optional)})")
    chosen = optional if extras is None else {e: optional[e] for e in extras}
    return list(project.get("dependencies", [])) + [r for reqs in chosen.values() for r in reqs]


def constraints_text(pins: dict[str, str]) -> str:
    """The constraints file: a header, then ``name==floor`` one a line, sorted."""
    header = "# The declared floors of pyproject.toml (tools/lowest_constraints.py); pip install -c this-file\n"
    return header + "".join(f"{name}=={version}\n" for name, version in sorted(pins.items()))


def main(argv: list[str] | None = None) -> int:
    """Write the constraints to ``-o`` or stdout; exit 1 when a requirement has no floor."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pyproject", type=Path, default=ROOT / "pyproject.toml")
    parser.add_argument("--extras", help="comma-separated extras to pin besides the core (default: every extra)")
    parser.add_argument("-o", "--output", type=Path, help="the constraints file (default: stdout)")
    args = parser.parse_args(argv)
    extras = [e.strip() for e in args.extras.split(",") if e.strip()] if args.extras is not None else None
    pins, missing = floors(declared(_read_pyproject(args.pyproject), extras))
    if missing:
        sys.stderr.write("lowest_constraints: declare a floor (>=) for " + "; ".join(missing) + "\n")
        return 1
    text = constraints_text(pins)
    if args.output is None:
        sys.stdout.write(text)
    else:
        args.output.write_text(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
