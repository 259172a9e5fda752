"""Regenerate ``robot_specs/``, the verified symmetry specs of the bundled robots.

Every robot bundled in example-robot-data gets one, plus ``robot_specs/README.md``, a table.
When the MuJoCo Menagerie test files are present (``../shared/robots/mjcf`` above the project, or
``MORPHOID_MJCF_DIR``), each of them gets one in ``robot_specs/mjcf/`` (or its refusal in the
table); when they are absent, the committed MJCF specs and their table are left as they are.

    python tools/robot_specs.py           # rewrite every spec
    python tools/robot_specs.py --check   # exit 1 if a committed spec drifted from a fresh run
    python tools/robot_specs.py --mjcf-only   # only robot_specs/mjcf/ and its README section

``tests/test_robot_specs.py`` runs the same comparison, so CI fails on drift.
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
SPECS = ROOT / "robot_specs"
MJCF_SPECS = SPECS / "mjcf"
MJCF_SOURCE_PREFIX = "mujoco_menagerie:"  # + the file's path in the shared folder (portable)
MJCF_HEADING = "## MuJoCo Menagerie (MJCF)"
RESIDUAL_RTOL = 5e-2  # residuals are stored to 3 digits; BLAS rounding may move the last one


def fresh_document(name: str) -> dict:
    """Identify a bundled robot with the defaults and return its spec document."""
    from morphoid import identify
    from morphoid.io.spec import to_document

    return to_document(identify(name))


def shared_mjcf_dir() -> Path | None:
    """The folder of the shared Menagerie MJCF files, or None when it is absent."""
    import os

    if os.environ.get("MORPHOID_MJCF_DIR"):
        folder = Path(os.environ["MORPHOID_MJCF_DIR"])
        return folder if folder.is_dir() else None
    for parent in ROOT.parents:
        if (parent / "shared" / "robots" / "mjcf").is_dir():
            return parent / "shared" / "robots" / "mjcf"
    return None


def mjcf_files() -> dict[str, Path]:
    """Spec name (the file's stem) -> MJCF file of the shared folder; empty when it is absent."""
    folder = shared_mjcf_dir()
    if folder is None:
        return {}
    return {path.stem: path for path in sorted(folder.glob("*/*.xml"))}


def mjcf_group(path: Path):
    """Identify a shared MJCF file, its source recorded portably (the shared folder's path)."""
    import dataclasses

    from morphoid.robot.load import load_robot
    from morphoid.symmetry.identify import find_symmetries

    robot = load_robot(path)
    relative = path.resolve().relative_to(shared_mjcf_dir().resolve()).as_posix()
    robot = dataclasses.replace(robot, source=MJCF_SOURCE_PREFIX + relative)
    return find_symmetries(robot)[0]


def fresh_mjcf_document(name: str) -> dict:
    """The spec document of a fresh identification of shared MJCF file ``name``."""
    from morphoid.io.spec import to_document

    return to_document(mjcf_group(mjcf_files()[name]))


def drift(committed, fresh, path: str = "") -> list[str]:
    """Differences between two spec documents: text and integers exactly, numbers within a tolerance.

    Specs carry no round-off (values below ``morphoid._numerics.NOISE_RTOL`` of their scale are
    0, measures are rounded), so the tolerance only absorbs a measure rounded at a digit
    boundary: 1e-9 relative, ``RESIDUAL_RTOL`` for residuals (3 digits).
    """
    if isinstance(committed, dict) and isinstance(fresh, dict):
        out = []
        for key in sorted(set(committed) | set(fresh)):
            if key == "artifacts":
                continue  # checked through the arrays, not the zip bytes
            if key == "document_sha256":
                continue  # the digest of the rest, which is compared here within its tolerances
            if key not in committed or key not in fresh:
                out.append(f"{path}/{key}: only in {'fresh run' if key in fresh else 'committed spec'}")
                continue
            out += drift(committed[key], fresh[key], f"{path}/{key}")
        return out
    if isinstance(committed, list) and isinstance(fresh, list):
        if len(committed) != len(fresh):
            return [f"{path}: {len(committed)} entries committed, {len(fresh)} fresh"]
        return [d for k, (a, b) in enumerate(zip(committed, fresh)) for d in drift(a, b, f"{path}/{k}")]
    if isinstance(committed, float) or isinstance(fresh, float):
        rtol = RESIDUAL_RTOL if "/residuals/" in path + "/" else 1e-9
        if not math.isclose(float(committed), float(fresh), rel_tol=rtol, abs_tol=1e-12):
            return [f"{path}: committed {committed}, fresh {fresh}"]
        return []
    if committed != fresh:  # text carries no round-off (morphoid._numerics): compared exactly
        return [f"{path}: committed {committed!r}, fresh {fresh!r}"]
    return []


def write_all() -> None:
    """Regenerate every spec (YAML and, when available, NPZ) and the README table."""
    from morphoid import identify
    from morphoid.io.spec import save_spec
    from morphoid.robot.bundled import bundled_robots

    SPECS.mkdir(exist_ok=True)
    rows = []
    for name in sorted(bundled_robots()):
        group = identify(name)
        out = SPECS / f"{name}.symmetry.yaml"
        group = save_spec(group, out)
        status = ", ".join(f"{e.name} ({e.status})" for e in group.elements[1:]) or "-"
        rows.append(f"| {name} | {group.robot.base} | {len(group.robot.joints)} | {group.label} | {group.order} "
                    f"| {group.point_group} | {status} |")
        print(f"{name}: {group.title}", flush=True)
    table = "\n".join(rows)
    readme = SPECS / "README.md"
    old = readme.read_text() if readme.exists() else ""
    mjcf_section = _write_mjcf() if mjcf_files() else old[old.index(MJCF_HEADING):] \
        if MJCF_HEADING in old else ""
    readme.write_text(
        "# Verified symmetry specs of the robots bundled in example-robot-data\n\n"
        "Generated by `python tools/robot_specs.py` with morphoid's defaults (tol 2e-2, 128 samples);\n"
        "`tests/test_robot_specs.py` fails when a fresh run drifts from these files.\n"
        "Statuses: exact (every residual < 1e-9), approximate (<= tol). Rejected candidates and the links\n"
        "that break them are in each YAML file under `rejected`.\n\n"
        "| robot | base | joints | group | order | point group | elements |\n"
        "|---|---|---|---|---|---|---|\n" + table + "\n"
        + ("\n" + mjcf_section if mjcf_section else "")
    )


def _write_mjcf() -> str:
    """Write the shared MJCF robots' specs; return their README section."""
    from morphoid.errors import MorphoidError
    from morphoid.io.spec import save_spec

    MJCF_SPECS.mkdir(exist_ok=True)
    rows = []
    for name, path in mjcf_files().items():
        relative = path.relative_to(shared_mjcf_dir()).as_posix()
        try:
            group = mjcf_group(path)
        except MorphoidError as e:
            reason = str(e).split(": ", 1)[1].replace("|", "/")
            rows.append(f"| {relative} | - | - | refused | - | - | {reason} |")
            print(f"{name}: refused: {reason}", flush=True)
            continue
        group = save_spec(group, MJCF_SPECS / f"{name}.symmetry.yaml")
        status = ", ".join(f"{e.name} ({e.status})" for e in group.elements[1:]) or "-"
        rows.append(f"| {relative} | {group.robot.base} | {len(group.robot.joints)} | {group.label} "
                    f"| {group.order} | {group.point_group} | {status} |")
        print(f"{name} (MJCF): {group.title}", flush=True)
    return (f"{MJCF_HEADING}\n\n"
            "The MJCF files of `../shared/robots/mjcf` (test data from MuJoCo Menagerie, not part of\n"
            "this repository), in `mjcf/`; written only when that folder is present, and checked\n"
            "against a fresh run only then. Specs record the source as `mujoco_menagerie:<path>`:\n"
            "pass the file with `--robot` to commands that reload the robot.\n\n"
            "| file | base | joints | group | order | point group | elements |\n"
            "|---|---|---|---|---|---|---|\n" + "\n".join(rows) + "\n")


def _report_drift(label: str, path: Path, fresh: dict) -> int:
    """Print the first difference between a committed spec and a fresh run; 1 if there is one."""
    problems = drift(yaml.safe_load(path.read_text()), fresh)
    if problems:
        print(f"{label}: {len(problems)} difference(s), first: {problems[0]}")
    return 1 if problems else 0


def check_all() -> int:
    """Compare every committed spec against a fresh run; print the drift; 0 if none."""
    from morphoid.robot.bundled import bundled_robots

    failures = 0
    for name in sorted(bundled_robots()):
        path = SPECS / f"{name}.symmetry.yaml"
        if not path.exists():
            print(f"{name}: no committed spec {path}")
            failures += 1
            continue
        failures += _report_drift(name, path, fresh_document(name))
    for path in sorted(MJCF_SPECS.glob("*.symmetry.yaml")) if mjcf_files() else ():
        name = path.name.removesuffix(".symmetry.yaml")
        if name not in mjcf_files():
            print(f"{name}: committed MJCF spec {path} has no file in {shared_mjcf_dir()}")
            failures += 1
            continue
        failures += _report_drift(f"{name} (MJCF)", path, fresh_mjcf_document(name))
    return 1 if failures else 0


def main() -> None:
    """Write the specs, or compare them with ``--check``."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="compare instead of writing")
    parser.add_argument("--mjcf-only", action="store_true",
                        help="write only the shared MJCF robots' specs and their README section")
    args = parser.parse_args()
    if args.mjcf_only and not args.check:
        sys.exit(write_mjcf_only())
    sys.exit(check_all() if args.check else write_all())


def write_mjcf_only() -> int:
    """Rewrite robot_specs/mjcf/ and the README's MJCF section, keeping the rest of the README."""
    if not mjcf_files():
        print("the shared MJCF folder is absent: nothing written")
        return 1
    readme = SPECS / "README.md"
    old = readme.read_text()
    head = old[:old.index(MJCF_HEADING)].rstrip("\n") + "\n" if MJCF_HEADING in old else old
    readme.write_text(head + "\n" + _write_mjcf())
    return 0


if __name__ == "__main__":
    main()
