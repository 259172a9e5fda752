"""The error contract on the new reader paths: MJCF include, frame, replicate, numbers; URDF
namespaces; xacro saved as .urdf (issues 21 and 24).

Seeded cases, named then random, run through the real entry point by :func:`test_fuzz.violations`
(exit 0, or exit 2 with one ``morphoid: error:`` line naming the file; nothing left behind).
``FUZZ_SEED`` and ``FUZZ_READER_CASES`` change the seed and the number of random mutations
(defaults 24 and 60). ``python tests/test_fuzz_readers.py`` prints the counts per category.
"""

from __future__ import annotations

import os
import random
import re
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))
import mjcf_shapes  # noqa: E402
import urdf_factory  # noqa: E402
from fuzz_cases import Case  # noqa: E402
from test_fuzz import violations  # noqa: E402

pytestmark = pytest.mark.slow

ROBOT = "robot.xml"
IDENTIFY = ["identify", ROBOT, "-o", "out/robot.symmetry.yaml", "--samples", "8"]
CATEGORIES = ("include", "frame", "replicate", "numbers", "namespace", "xacro-in-urdf")
_HOSTILE = ["nan", "inf", "-inf", "1e400", "1e308", "-1e300", "5e-324", "0", "-1", "", "abc",
            "1 2", "0 0 0 0", "1e-300", "0x10", "1,2,3", "+", "2" * 400]
_HOSTILE_PATHS = ["../outside.xml", "/etc/passwd", "~/x.xml", "parts/../../outside.xml", "",
                  ROBOT, "parts", "parts/missing.xml", "parts/legs.xml/..", "C:/x.xml",
                  "parts//legs.xml", "./" * 200 + "parts/legs.xml", "\x00", "parts/%2e%2e/x.xml"]
_NUMERIC = re.compile(r'\b(pos|quat|euler|axisangle|axis|range|mass|diaginertia|size|count|offset|'
                      r'density|ref|fromto|zaxis|xyaxes)="([^"]*)"')


def make_base(folder: Path) -> None:
    """A star whose legs come from a replicate, in an included file, under a frame."""
    (folder / "parts").mkdir(parents=True)
    (folder / "out").mkdir()
    star = mjcf_shapes.star(6, sep="_")
    head, rest = star.split('<replicate', 1)
    replicate, tail = ('<replicate' + rest).split("</replicate>", 1)
    (folder / "parts" / "legs.xml").write_text(
        f'<mujoco>\n<frame pos="0 0 0.01" euler="0 0 15">\n{replicate}</replicate>\n</frame>\n'
        "</mujoco>\n")
    (folder / "defaults.xml").write_text('<mujoco>\n<default>\n<joint damping="0.1"/>\n'
                                         '<default class="leg"><geom density="500"/></default>\n'
                                         "</default>\n</mujoco>\n")
    (folder / ROBOT).write_text(head.replace("<worldbody>", '<include file="defaults.xml"/>\n'
                                             "  <worldbody>")
                                + '\n<include file="parts/legs.xml"/>\n' + tail)
    (folder.parent / "outside.xml").write_text("<mujoco/>")  # beside the tree: never read
    plain = urdf_factory.star(4)
    (folder / "spot.urdf").write_text(plain.replace("</robot>", '<drake:joint name="x"/></robot>'))
    (folder / "base.urdf").write_text(plain.replace(
        '<robot name="', '<robot xmlns:xacro="http://www.ros.org/wiki/xacro" name="', 1)
        .replace("</robot>", '<xacro:property name="p" value="1"/></robot>'))


def _mutate_number(rng: random.Random, text: str) -> str:
    found = list(_NUMERIC.finditer(text))
    match = rng.choice(found)
    value = rng.choice(_HOSTILE)
    return text[:match.start(2)] + value + text[match.end(2):]


def named_cases(base: Path) -> list[Case]:
    robot = (base / ROBOT).read_text()
    legs = (base / "parts" / "legs.xml").read_text()
    spot = (base / "spot.urdf").read_text()
    xurdf = (base / "base.urdf").read_text()
    def mj(name, category, files, expect="error", culprit=ROBOT):
        return Case(name, category, IDENTIFY, {k: v.encode() for k, v in files.items()}, culprit, expect)
    cases = [
        mj("valid", "include", {}, "ok"),
        mj("include-self", "include", {ROBOT: robot.replace("defaults.xml", ROBOT)}),
        mj("include-parent", "include", {"parts/legs.xml": legs.replace("<frame", '<include file="../robot.xml"/><frame')}),
        mj("include-etc", "include", {ROBOT: robot.replace("defaults.xml", "/etc/hostname")}),
        mj("include-deep-dots", "include", {ROBOT: robot.replace("defaults.xml", "parts/../../" * 20 + "x.xml")}),
        mj("include-twelve-each", "include", {"parts/legs.xml": legs.replace("<frame", '<include file="../defaults.xml"/>' * 80 + "<frame")}),
        mj("include-not-mujoco-text", "include", {"defaults.xml": "\x00\x01binary"}),
        mj("include-entity", "include", {"defaults.xml": '<!DOCTYPE m [<!ENTITY x "y">]><mujoco/>'}),
        mj("frame-nan", "frame", {"parts/legs.xml": legs.replace('pos="0 0 0.01"', 'pos="0 nan 0"')}),
        mj("frame-zero-quat", "frame", {"parts/legs.xml": legs.replace('euler="0 0 15"', 'quat="0 0 0 0"')}),
        mj("frame-unknown-class", "frame", {"parts/legs.xml": legs.replace("<frame ", '<frame childclass="nope" ')}),
        mj("frame-known-class", "frame", {"parts/legs.xml": legs.replace("<frame ", '<frame childclass="leg" ')}, "ok"),
        mj("frame-empty", "frame", {"parts/legs.xml": legs.replace("<frame", "<frame/><frame")}, "ok"),
        mj("replicate-zero", "replicate", {"parts/legs.xml": re.sub(r'count="\d+"', 'count="0"', legs)}),
        mj("replicate-huge", "replicate", {"parts/legs.xml": re.sub(r'count="\d+"', 'count="99999999999"', legs)}),
        mj("replicate-nested-huge", "replicate", {"parts/legs.xml": legs.replace("<replicate", '<replicate count="300"><replicate count="300"').replace("</replicate>", "</replicate></replicate></replicate>")}),
        mj("replicate-nan-offset", "replicate", {"parts/legs.xml": legs.replace("<replicate ", '<replicate offset="nan 0 0" ')}),
        mj("replicate-sep-quote", "replicate", {"parts/legs.xml": legs.replace('sep="_"', 'sep="&quot;&lt;"')}, "either"),
        mj("duplicate-class", "numbers", {"defaults.xml": (base / "defaults.xml").read_text().replace("</default>\n</mujoco>", '<default class="leg"/></default>\n</mujoco>')}),
        mj("angle-rad", "numbers", {ROBOT: robot.replace('angle="degree"', 'angle="rad"')}),
        mj("limited-no-range", "numbers", {"defaults.xml": (base / "defaults.xml").read_text().replace('damping="0.1"', 'limited="true"'),
                                           "parts/legs.xml": legs.replace('range="-30 30"', "")}),
        Case("drake-valid", "namespace", ["identify", "spot.urdf", "-o", "out/s.yaml", "--samples", "8"], expect="ok"),
        Case("drake-and-broken", "namespace", ["identify", "spot.urdf", "-o", "out/s.yaml"],
             {"spot.urdf": spot.replace("</robot>", "<drake:x></robot>").encode()}, "spot.urdf"),
        Case("xacro-urdf-valid", "xacro-in-urdf", ["identify", "base.urdf", "-o", "out/b.yaml", "--samples", "8"], expect="ok"),
        Case("xacro-urdf-bad-expr", "xacro-in-urdf", ["identify", "base.urdf", "-o", "out/b.yaml"],
             {"base.urdf": xurdf.replace('value="1"', 'value="${1/0}"').replace('name="base"', 'name="${p}"', 1).encode()}, "base.urdf"),
        Case("xacro-arg-for-plain", "xacro-in-urdf", ["identify", "spot.urdf", "--xacro-arg", "a:=b", "-o", "out/s.yaml"],
             culprit="spot.urdf"),
    ]
    return cases


def random_cases(rng: random.Random, base: Path, n: int) -> list[Case]:
    files = {"numbers": [ROBOT, "parts/legs.xml"], "frame": ["parts/legs.xml"],
             "replicate": ["parts/legs.xml"]}
    cases = []
    for k in range(n):
        category = rng.choice(["include", "numbers", "frame", "replicate", "namespace", "xacro-in-urdf"])
        if category == "include":
            name = rng.choice([ROBOT, "parts/legs.xml"])
            text = (base / name).read_text()
            text = text.replace('file="', f'file="{rng.choice(_HOSTILE_PATHS)}" x="', 1) \
                if 'file="' in text else text.replace("<frame", f'<include file="{rng.choice(_HOSTILE_PATHS)}"/><frame')
            cases.append(Case(f"r{k}", category, IDENTIFY, {name: text.encode("utf-8", "replace")}, ROBOT, "either"))
        elif category in files:
            name = rng.choice(files[category])
            text = _mutate_number(rng, (base / name).read_text())
            cases.append(Case(f"r{k}", category, IDENTIFY, {name: text.encode()}, ROBOT, "either"))
        elif category == "namespace":
            text = (base / "spot.urdf").read_text()
            at = rng.choice([m.end() for m in re.finditer(r"<link name=\"[^\"]*\">|</joint>", text)])
            prefix = rng.choice(["drake", "gz", "a.b", "xmlns", "xml", "ros2_control"])
            text = text[:at] + f'<{prefix}:thing {prefix}:v="{rng.choice(_HOSTILE)}"/>' + text[at:]
            cases.append(Case(f"r{k}", category, ["identify", "spot.urdf", "-o", "out/s.yaml", "--samples", "8"],
                              {"spot.urdf": text.encode()}, "spot.urdf", "either"))
        else:
            text = (base / "base.urdf").read_text()
            expr = rng.choice(["${p*2}", "${undefined}", "${", "$(arg nope)", "${'a'*9}", "$(find nowhere)",
                               "${__import__('os').system('touch PWNED')}", "${1e400}"])
            text = text.replace('name="base"', f'name="base{expr}"', 1)
            cases.append(Case(f"r{k}", category, ["identify", "base.urdf", "-o", "out/b.yaml", "--samples", "8"],
                              {"base.urdf": text.encode()}, "base.urdf", "either"))
    return cases


def generate(base: Path) -> list[Case]:
    seed = int(os.environ.get("FUZZ_SEED", "24"))
    n = int(os.environ.get("FUZZ_READER_CASES", "60"))
    return named_cases(base) + random_cases(random.Random(seed), base, n)


@pytest.fixture(scope="module")
def base(tmp_path_factory):
    folder = tmp_path_factory.mktemp("fuzz_readers") / "base"
    make_base(folder)
    return folder


def test_reader_fuzz_cases_keep_the_contract(base, tmp_path_factory, monkeypatch):
    monkeypatch.setenv("COLUMNS", "160")
    cases = generate(base)
    assert {c.category for c in cases} == set(CATEGORIES)
    failures = []
    for i, case in enumerate(cases):
        folder = tmp_path_factory.mktemp("case") / f"c{i}"
        problems = violations(case, base, folder)
        if (folder / "PWNED").exists():
            problems.append("xacro ran code from the description")
        if problems:
            failures.append(f"{case}: {'; '.join(problems)}")
    assert not failures, "\n".join(failures)


if __name__ == "__main__":
    import tempfile

    with tempfile.TemporaryDirectory() as tmp:
        make_base(Path(tmp) / "base")
        counts: dict[str, int] = {}
        for case in generate(Path(tmp) / "base"):
            counts[case.category] = counts.get(case.category, 0) + 1
        print(counts)
