"""Regenerate ``docs/solo12_symmetries.png``, the picture in the README.

    python tools/readme_picture.py           # redraw it
    python tools/readme_picture.py --check   # exit 1 if what it draws has changed

It is what ``morphoid show robot_specs/solo12.symmetry.yaml -o docs/solo12_symmetries.png``
writes. Pixels vary with the matplotlib and FreeType versions, so the check compares what is
drawn instead: the PNG records, in a tEXt chunk, the sha256 of the panels' titles and points
(rounded to 1 um); ``--check`` recomputes it from the committed spec and compares, along with
the image size. ``tests/test_show.py`` runs the check.
"""

from __future__ import annotations

import argparse
import hashlib
import struct
import sys
import zlib
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
SPEC = ROOT / "robot_specs" / "solo12.symmetry.yaml"
PICTURE = ROOT / "docs" / "solo12_symmetries.png"
DIGEST_KEY = "morphoid-geometry-sha256"
COMMAND = "morphoid show robot_specs/solo12.symmetry.yaml -o docs/solo12_symmetries.png"


def readme_picture():
    """The Picture the README shows: every element of Solo12's group at a seeded random q, its meshes drawn."""
    from morphoid.io.spec import matching_robot
    from morphoid.show import scene as show
    from morphoid.show.meshes import drawable_geometry
    from morphoid.symmetry.group import SymmetryGroup

    group = SymmetryGroup.load(SPEC)
    robot = matching_robot(group)
    q = show.configuration(robot, "random", seed=0)
    geometry, _ = drawable_geometry(robot)
    meshes = show.picture_meshes(robot, geometry) if geometry is not None else None
    return show.symmetry_picture(group, robot, q, caption="q random (seed 0)", meshes=meshes)


def geometry_digest(picture) -> str:
    """sha256 of every panel's titles and drawn points (sticks and mesh vertices), rounded to 1e-6 m."""
    h = hashlib.sha256(picture.title.encode())
    for panel in picture.panels:
        h.update(f"{panel.title}\n{panel.subtitle}\n".encode())
        points = np.vstack([panel.points(), panel.environment.points()])
        h.update(np.round(points, 6).astype("<f8").tobytes() + b"\0")
    return h.hexdigest()


def png_text(path: Path) -> tuple[tuple[int, int], dict[str, str]]:
    """(width, height) and the tEXt chunks of a PNG."""
    data = path.read_bytes()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG")
    size, text, at = (0, 0), {}, 8
    while at < len(data):
        length, kind = struct.unpack(">I4s", data[at:at + 8])
        body = data[at + 8:at + 8 + length]
        if kind == b"IHDR":
            size = struct.unpack(">II", body[:8])
        elif kind == b"tEXt":
            key, _, value = body.partition(b"\0")
            text[key.decode("latin-1")] = value.decode("latin-1")
        elif kind == b"zTXt":
            key, _, rest = body.partition(b"\0")
            text[key.decode("latin-1")] = zlib.decompress(rest[1:]).decode("latin-1")
        at += 12 + length
    return size, text


def main() -> int:
    """Redraw the picture, or with --check compare it with a fresh computation."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="exit 1 if the picture is stale")
    args = parser.parse_args()
    from morphoid.show import scene as show

    picture = readme_picture()
    digest = geometry_digest(picture)
    if args.check:
        if not PICTURE.is_file():
            print(f"{PICTURE.relative_to(ROOT)} is missing; run python tools/readme_picture.py")
            return 1
        size, text = png_text(PICTURE)
        problems = []
        if text.get(DIGEST_KEY) != digest:
            problems.append("the drawn geometry changed")
        if tuple(size) != picture.pixels:
            problems.append(f"size {size[0]}x{size[1]} px, expected "
                            f"{picture.pixels[0]}x{picture.pixels[1]}")
        if problems:
            print(f"{PICTURE.relative_to(ROOT)} is stale ({'; '.join(problems)}); "
                  "run python tools/readme_picture.py")
            return 1
        print(f"{PICTURE.relative_to(ROOT)} is up to date")
        return 0
    show.render(picture, PICTURE, metadata={DIGEST_KEY: digest, "Description": COMMAND})
    print(f"wrote {PICTURE.relative_to(ROOT)} ({picture.pixels[0]}x{picture.pixels[1]} px)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
