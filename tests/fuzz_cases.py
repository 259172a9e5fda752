"""A seeded generator of hostile inputs for the error contract (run by ``tests/test_fuzz.py``).

Each :class:`Case` is one command line run in a fresh copy of a base folder (a small biped,
its spec and NPZ, a trajectory, a dataset, a xacro), after mutating or adding files. The
contract checked for every case: bad input gives exit code 2 and exactly one stderr line
``morphoid: error: ...`` naming the culprit (a file or an option), and changes nothing on disk
(no new file, no temporary file, every existing file byte for byte the same); valid input gives
exit 0. ``expect="either"`` marks mutations that may or may not be valid (a random number in a
random attribute): then exit 0 or the error form, nothing else.

Categories (issue 14): ``description`` (URDF edits, XML attacks, huge robots), ``xacro``
(runaway evaluation), ``spec`` (YAML and NPZ edits, read by every command), ``data``
(trajectories, datasets, configurations), ``output`` (hostile -o paths), ``options``
(numeric options and usage errors). Issue 21: ``codegen`` (hostile names in a hand-edited spec
and a layout; the generated module is imported in a subprocess, which must create nothing, and
the MorphoSymm YAML must hold exactly its keys), ``layout`` (sizes, depth, non-regular files,
backtracking regexes), ``morphosymm`` (config numbers, labels), ``defaults`` (parents outside
the config's folder, chains), ``input-output`` (``-o`` naming an input by path, symlink or hard
link), ``signals`` (SIGTERM/SIGHUP sent to a real augment process while it writes: exit 128 + n,
the folder as it was).
"""

from __future__ import annotations

import copy
import io
import os
import random
import re
import zipfile
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import urdf_factory
import yaml

SPEC = "spec.symmetry.yaml"
NPZ = "spec.symmetry.npz"
CATEGORIES = ("description", "xacro", "spec", "data", "output", "options", "codegen", "layout", "morphosymm",
              "defaults", "input-output", "signals")


@dataclass
class Case:
    """One command on one (possibly hostile) set of files."""

    name: str
    category: str
    argv: list[str]
    files: dict[str, bytes | None] = field(default_factory=dict)  # None deletes the file
    culprit: str | None = None  # must appear in the error line
    expect: str = "error"  # "error", "ok" or "either"
    setup: Callable[[Path], None] | None = None  # e.g. make a FIFO
    after: Callable[[Path], list[str]] | None = None  # more checks on the folder after the run
    signal: int | None = None  # run as a subprocess and send this signal while it writes
    forbidden: str | None = None  # must not appear in the output (a file's content, say)

    def __str__(self) -> str:
        """The case as its id in the test report."""
        return f"{self.category}:{self.name}"


# --------------------------------------------------------------------------- the base folder


def xacro_text(body: str) -> str:
    """A xacro robot around ``body``."""
    return ('<?xml version="1.0"?>\n<robot name="x" xmlns:xacro="http://www.ros.org/wiki/xacro">\n'
            f'<link name="base"/>\n{body}\n</robot>\n')


def make_base(folder: Path, run) -> None:
    """Write the valid inputs every case starts from; ``run(argv, cwd)`` runs morphoid."""
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "robot.urdf").write_text(urdf_factory.biped())
    (folder / "other.urdf").write_text(urdf_factory.star(3))
    code, _, err = run(["identify", "robot.urdf", "-o", SPEC, "--samples", "16"], folder)
    assert code == 0, err
    code, _, err = run(["identify", "other.urdf", "-o", "other.symmetry.yaml", "--samples", "16"], folder)
    assert code == 0, err
    rng = np.random.default_rng(0)
    q = rng.uniform(-0.3, 0.3, (20, 6))
    np.savez(folder / "traj.npz", q=q, v=rng.normal(size=(20, 6)), dt=np.array(0.01))
    np.savez(folder / "data.npz", q_js=q[:10], v_js=rng.normal(size=(10, 6)))
    np.save(folder / "q.npy", q[0])
    (folder / "robot.urdf.xacro").write_text(xacro_text(
        '<xacro:property name="m" value="1.0"/>'
        '<link name="leg"><inertial><mass value="${m}"/><inertia ixx="0.01" ixy="0" ixz="0" '
        'iyy="0.01" iyz="0" izz="0.01"/></inertial></link>'
        '<joint name="j" type="revolute"><parent link="base"/><child link="leg"/>'
        '<axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>'))
    joints = [j["name"] for j in yaml.safe_load((folder / SPEC).read_text())["joints"]]
    (folder / LAYOUT).write_text(yaml.safe_dump(base_layout(joints), sort_keys=False))
    code, _, err = run(["export", SPEC, "--to", "morphosymm", "-o", CONFIG], folder)
    assert code == 0, err


LAYOUT = "layout.yaml"
CONFIG = "ms.yaml"
EXPORT_RL = ["export", SPEC, "--to", "isaaclab", "--layout", LAYOUT, "-o", "out/robot_symmetry.py"]
CHECK_CONFIG = ["check", "robot.urdf", "--spec", CONFIG]


def base_layout(joints: list[str]) -> dict:
    """A valid layout of the base robot: every kind of term."""
    return {"joint_order": joints, "default_joint_pos": {".*knee": 0.0},
            "groups": {"policy": [{"term": "lin", "rep": "R3"}, {"term": "ang", "rep": "R3_pseudo", "history": 2},
                                  {"term": "q", "rep": "Q_js"}, {"term": "scan", "rep": "grid", "shape": [3, 5],
                                                                 "axes": ["y", "x"]},
                                  {"term": "phase", "rep": "invariant", "size": 2}]},
            "actions": {"rep": "TqQ_js"}}


# --------------------------------------------------------------------------- helpers

def _npy(array: np.ndarray) -> bytes:
    buffer = io.BytesIO()
    np.save(buffer, array, allow_pickle=True)
    return buffer.getvalue()


def _npz(members: dict[str, bytes]) -> bytes:
    buffer = io.BytesIO()
    with zipfile.ZipFile(buffer, "w") as archive:
        for name, data in members.items():
            archive.writestr(f"{name}.npy", data)
    return buffer.getvalue()


def _lying_npy(shape: tuple[int, ...]) -> bytes:
    """An .npy whose header declares ``shape`` but that holds 64 bytes of data."""
    buffer = io.BytesIO()
    np.lib.format.write_array_header_1_0(buffer, {"descr": "<f8", "fortran_order": False, "shape": shape})
    return buffer.getvalue() + bytes(64)


def _fifo(name: str) -> Callable[[Path], None]:
    def setup(folder: Path) -> None:
        import os

        (folder / name).unlink(missing_ok=True)
        os.mkfifo(folder / name)

    return setup


def _folder(name: str) -> Callable[[Path], None]:
    def setup(folder: Path) -> None:
        (folder / name).unlink(missing_ok=True)
        (folder / name).mkdir()

    return setup


_HOSTILE_NUMBERS = ["nan", "inf", "-inf", "1e400", "1e300", "-1e300", "5e-324", "", "abc", "1 2",
                    "0x1F", "1,5", "9" * 400, "--1", "1e", "\u0661", "-0", "1e-300", "+.5", "1_0"]
_NUMERIC_ATTR = re.compile(r'\b(xyz|rpy|value|ixx|ixy|ixz|iyy|iyz|izz|lower|upper|effort|velocity)="([^"]*)"')
_ELEMENT = re.compile(r"<(link|joint) name=\"[^\"]*\"[^>]*>.*?</\1>\n?", re.S)


def _mutated_number(rng: random.Random, text: str) -> tuple[str, str]:
    spots = list(_NUMERIC_ATTR.finditer(text))
    m = rng.choice(spots)
    bad = rng.choice(_HOSTILE_NUMBERS)
    if m[1] in ("xyz", "rpy") and rng.random() < 0.7:
        parts = m[2].split() or ["0", "0", "0"]
        parts[rng.randrange(len(parts))] = bad or "0"
        bad = " ".join(parts)
    return text[:m.start(2)] + bad + text[m.end(2):], f"{m[1]}={bad[:12]!r}"


# --------------------------------------------------------------------------- categories

IDENTIFY = ["identify", "robot.urdf", "-o", "out/robot.symmetry.yaml", "--samples", "8"]


def description_cases(rng: random.Random, base: Path, n: int) -> list[Case]:
    """URDF edits: the issue's named cases, then random numeric and structural mutations."""
    text = (base / "robot.urdf").read_text()
    axis = re.search(r'<axis xyz="[^"]*"/>', text)[0]
    origin = re.search(r'<origin xyz="[^"]*" rpy="[^"]*"/>', text.split("<joint", 1)[1])[0]
    named = {
        "axis-without-xyz": text.replace(axis, "<axis/>", 1),
        "axis-norm-1e-300": text.replace(axis, '<axis xyz="0 0 1e-300"/>', 1),
        "axis-denormal": text.replace(axis, '<axis xyz="0 5e-324 0"/>', 1),
        "axis-norm-1e300": text.replace(axis, '<axis xyz="1e300 0 0"/>', 1),
        "origin-1e300": text.replace(origin, '<origin xyz="1e300 0 0" rpy="0 0 0"/>', 1),
        "negative-effort": text.replace('effort="10"', 'effort="-10"', 1),
        "negative-velocity": text.replace('velocity="10"', 'velocity="-1"', 1),
        "parameter-entity": '<?xml version="1.0"?>\n<!DOCTYPE robot [<!ENTITY % pe "<!ENTITY x \'y\'>"> %pe;]>\n' + text,
        "external-entity": '<?xml version="1.0"?>\n<!DOCTYPE robot [<!ENTITY x SYSTEM "file:///etc/passwd">]>\n'
                           + text.replace('<robot name="biped">', '<robot name="biped&x;">'),
        "billion-laughs": '<?xml version="1.0"?>\n<!DOCTYPE robot [<!ENTITY a "aaaaaaaaaa">'
                          + "".join(f'<!ENTITY {c} "{("&" + p + ";") * 10}">' for p, c in zip("abcdefgh", "bcdefghi"))
                          + ']>\n' + text.replace('<robot name="biped">', '<robot name="&i;">'),
        "unknown-encoding": '<?xml version="1.0" encoding="x-klingon"?>\n' + text,
        "utf16-declared": '<?xml version="1.0" encoding="UTF-16"?>\n' + text,
        "latin1-bytes": text.replace('name="pelvis"', 'name="pelv\udce9s"'),
        "empty-file": "",
        "not-xml": "\x00\x01\x02 binary",
        "truncated": text[: len(text) // 2],
        "root-not-robot": text.replace("<robot", "<robots", 1).replace("</robot>", "</robots>"),
        "5MB-link-name": text.replace('"pelvis"', '"' + "p" * 5_000_000 + '"', 1),
        "chain-5000": urdf_factory.chain_text(4999),
        "fan-2000": urdf_factory.chain_text(2000, "fan"),
        "ring-64-legs": urdf_factory.star(64, radius=0.5),
        "loop": text.replace('<child link="left_hip_link"/>', '<child link="pelvis"/>', 1),
    }
    cases = []
    for name, body in named.items():
        data = body.encode("utf-8", "surrogateescape")
        cases.append(Case(name, "description", IDENTIFY, {"robot.urdf": data}, "robot.urdf"))
    cases.append(Case("valid", "description", IDENTIFY, {}, expect="ok"))
    for k in range(n):
        kind = rng.random()
        if kind < 0.55:
            body, what = _mutated_number(rng, text)
            cases.append(Case(f"number-{k}-{what}", "description", IDENTIFY, {"robot.urdf": body.encode()},
                              "robot.urdf", expect="either"))
            continue
        if kind < 0.7:
            elements = list(_ELEMENT.finditer(text))
            m = rng.choice(elements)
            body, what = text[:m.start()] + text[m.end():], "delete"
            if rng.random() < 0.5:
                body, what = text[:m.end()] + m[0] + text[m.end():], "duplicate"
        elif kind < 0.8:
            cut = rng.randrange(1, len(text))
            body, what = text[:cut], f"truncate-{cut}"
        elif kind < 0.9:
            names = re.findall(r'link="([^"]*)"', text)
            old = rng.choice(names)
            body, what = text.replace(f'link="{old}"', f'link="{old}_x"', 1), "dangling"
        else:
            spot = rng.randrange(len(text))
            junk = bytes(rng.randrange(256) for _ in range(rng.randrange(1, 16)))
            data = text.encode()[:spot] + junk + text.encode()[spot:]
            cases.append(Case(f"bytes-{k}", "description", IDENTIFY, {"robot.urdf": data}, "robot.urdf",
                              expect="either"))
            continue
        cases.append(Case(f"{what}-{k}", "description", IDENTIFY, {"robot.urdf": body.encode()}, "robot.urdf",
                          expect="either"))
    return cases


def xacro_cases() -> list[Case]:
    """Runaway or broken xacro: bounded in time and size, always one line."""
    argv = ["identify", "robot.urdf.xacro", "-o", "out/x.symmetry.yaml", "--samples", "8"]
    twice = ('<xacro:macro name="m" params="n"><xacro:if value="${n > 0}"><xacro:m n="${n-1}"/>'
             '<xacro:m n="${n-1}"/></xacro:if></xacro:macro><xacro:m n="40"/>')
    bodies = {
        "exponential-macro": twice,
        "power-tower": '<xacro:property name="p" value="${9**9**9}"/><link name="l${p}"/>',
        "infinite-recursion": '<xacro:macro name="m"><xacro:m/></xacro:macro><xacro:m/>',
        "undefined-property": '<link name="${nope}"/>',
        "missing-include": '<xacro:include filename="does_not_exist.xacro"/>',
        "unknown-macro": "<xacro:nothing/>",
        "huge-output": ('<xacro:macro name="m" params="n"><xacro:if value="${n > 0}"><link name="l${n}_'
                        + "x" * 1000 + '"/><xacro:m n="${n-1}"/></xacro:if></xacro:macro><xacro:m n="900"/>'),
        "bad-python": '<xacro:property name="p" value="${__import__(\'os\').getcwd()}"/>',
        "not-xml": "<link",
    }
    cases = [Case(name, "xacro", argv, {"robot.urdf.xacro": xacro_text(body).encode()}, "robot.urdf.xacro",
                  expect="either" if name == "bad-python" else "error")  # xacro allows Python
             for name, body in bodies.items()]
    cases.append(Case("valid", "xacro", argv, {}, expect="ok"))
    return cases


def _spec_commands() -> list[list[str]]:
    return [
        ["basis", SPEC],
        ["basis", SPEC, "--rep", "TqQ_js+R3"],
        ["export", SPEC, "--to", "morphosymm", "-o", "out/m.yaml"],
        ["augment", "data.npz", "-s", SPEC, "-o", "out/aug.npz"],
        ["decompose", "traj.npz", "--spec", SPEC, "-o", "out/iso.npz"],
        ["show", SPEC, "-o", "out/pic.png", "--q", "neutral"],
        ["check", "robot.urdf", "--spec", SPEC, "-o", "out/report.txt"],
    ]


def _spec_documents(doc: dict, rng: random.Random) -> dict[str, dict]:
    """Named edits of a spec document that every reader must refuse."""
    import copy

    def edit(fn):
        d = copy.deepcopy(doc)
        fn(d)
        return d

    elements = doc["group"]["elements"]
    k = rng.randrange(len(elements))
    j = rng.randrange(len(doc["joints"]))

    def set_r(value):
        return lambda d: d["group"]["elements"][k]["R"].__setitem__(0, [value, 0.0, 0.0])

    return {
        "R-1e300": edit(set_r(1e300)),
        "R-nan": edit(set_r(float("nan"))),
        "R-diag-2-1-1": edit(lambda d: d["group"]["elements"][k].__setitem__(
            "R", [[2.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])),
        "tol-nan": edit(lambda d: d["identification"].__setitem__("tol", float("nan"))),
        "tol-negative": edit(lambda d: d["identification"].__setitem__("tol", -0.1)),
        "tol-zero": edit(lambda d: d["identification"].__setitem__("tol", 0.0)),
        "samples-huge": edit(lambda d: d["identification"].__setitem__("samples", 10**40)),
        "samples-zero": edit(lambda d: d["identification"].__setitem__("samples", 0)),
        "joint-renamed": edit(lambda d: d["joints"][j].__setitem__("name", "renamed_joint")),
        "joint-duplicated": edit(lambda d: d["joints"][j].__setitem__("name", d["joints"][(j + 1) % len(d["joints"])]["name"])),
        "perm-not-permutation": edit(lambda d: d["group"]["elements"][k]["joint_space"].__setitem__(
            "perm", [0] * len(d["joints"]))),
        "sign-2": edit(lambda d: d["group"]["elements"][k]["joint_space"]["sign"].__setitem__(0, 2)),
        "offset-inf": edit(lambda d: d["group"]["elements"][k]["joint_space"]["offset"].__setitem__(0, float("inf"))),
        "perm-short": edit(lambda d: d["group"]["elements"][k]["joint_space"]["perm"].pop()),
        "cayley-broken": edit(lambda d: d["group"]["cayley"][0].__setitem__(0, 1)),
        "order-wrong": edit(lambda d: d["group"].__setitem__("order", d["group"]["order"] + 1)),
        "npz-path-escape": edit(lambda d: d["artifacts"]["representations"].__setitem__("file", "../../../../etc/passwd")),
        "npz-dev-zero": edit(lambda d: d["artifacts"]["representations"].__setitem__("file", "/dev/zero")),
        "npz-absent-name": edit(lambda d: d["artifacts"]["representations"].__setitem__("file", "missing.npz")),
        "npz-sha-wrong": edit(lambda d: d["artifacts"]["representations"].__setitem__("sha256", "0" * 64)),
        "schema-version": edit(lambda d: d.__setitem__("schema_version", 99)),
        "no-group": edit(lambda d: d.pop("group")),
    }


def spec_cases(rng: random.Random, base: Path, n: int) -> list[Case]:
    """Spec YAML and NPZ edits, each read by a random command (every command verifies specs)."""
    text = (base / SPEC).read_text()
    doc = yaml.safe_load(text)
    npz = (base / NPZ).read_bytes()
    other_npz = (base / "other.symmetry.npz").read_bytes()
    edits: dict[str, dict[str, bytes | None]] = {
        name: {SPEC: yaml.safe_dump(d).encode()} for name, d in _spec_documents(doc, rng).items()
    }
    edits.update({
        "yaml-binary": {SPEC: bytes(range(256)) * 4},
        "yaml-empty": {SPEC: b""},
        "yaml-truncated": {SPEC: text[: len(text) // 3].encode()},
        "yaml-bomb": {SPEC: b'a: &a ["x","x","x","x","x","x","x","x","x"]\n' + b"".join(
            f"{c}: &{c} [*{p},*{p},*{p},*{p},*{p},*{p},*{p},*{p},*{p}]\n".encode()
            for p, c in zip("abcdefgh", "bcdefghi"))},
        "yaml-deep": {SPEC: b"[" * 20000 + b"]" * 20000},
        "yaml-python-tag": {SPEC: b"!!python/object/apply:os.system ['true']\n"},
        "yaml-list": {SPEC: b"- 1\n- 2\n"},
        "npz-missing": {NPZ: None},
        "npz-empty": {NPZ: b""},
        "npz-truncated": {NPZ: npz[: len(npz) // 2]},
        "npz-random": {NPZ: bytes(rng.randrange(256) for _ in range(len(npz)))},
        "npz-other-robot": {NPZ: other_npz},
    })
    commands = _spec_commands()
    cases = []
    for name, files in edits.items():
        argv = rng.choice(commands)
        cases.append(Case(f"{name}/{argv[0]}", "spec", argv, dict(files), "spec.symmetry"))
    cases.append(Case(f"npz-folder/{commands[0][0]}", "spec", commands[0], {NPZ: None}, "spec.symmetry",
                      setup=_folder(NPZ)))
    cases.append(Case(f"npz-fifo/{commands[3][0]}", "spec", commands[3], {NPZ: None}, "spec.symmetry",
                      setup=_fifo(NPZ)))
    cases.append(Case("spec-fifo/basis", "spec", ["basis", "fifo.yaml"], {}, "fifo.yaml", setup=_fifo("fifo.yaml")))
    cases.append(Case("spec-folder/basis", "spec", ["basis", "out"], {}, "out", setup=_folder("out")))
    for argv in commands:
        cases.append(Case(f"valid/{argv[0]}", "spec", argv, {}, expect="ok"))
    names = list(edits)
    for k in range(n):  # the same edits, more command pairings (seeded)
        name = rng.choice(names)
        argv = rng.choice(commands)
        cases.append(Case(f"{name}/{argv[0]}/{k}", "spec", argv, dict(edits[name]), "spec.symmetry"))
    return cases


def data_cases(rng: random.Random, n: int) -> list[Case]:
    """Trajectories (decompose), datasets (augment) and configurations (show --q)."""
    q = np.zeros((5, 6))
    decompose = ["decompose", "traj.npz", "--spec", SPEC, "-o", "out/iso.npz"]
    augment = ["augment", "data.npz", "-s", SPEC, "-o", "out/aug.npz"]
    traj = {
        "strings": _npz({"q": _npy(np.array([["a"] * 6] * 5)), "v": _npy(q), "dt": _npy(np.array(0.01))}),
        "empty-arrays": _npz({"q": _npy(np.zeros((0, 6))), "v": _npy(np.zeros((0, 6))), "dt": _npy(np.array(0.01))}),
        "object-array": _npz({"q": _npy(np.array([None] * 6, dtype=object))}),
        "declares-1e12-rows": _npz({"q": _lying_npy((10**12, 6)), "v": _npy(q)}),
        "dt-50-values": _npz({"q": _npy(q), "v": _npy(q), "dt": _npy(np.full(50, 0.01))}),
        "dt-negative": _npz({"q": _npy(q), "v": _npy(q), "dt": _npy(np.array(-0.01))}),
        "dt-nan": _npz({"q": _npy(q), "v": _npy(q), "dt": _npy(np.array(np.nan))}),
        "4d-q": _npz({"q": _npy(np.zeros((5, 2, 3, 6))), "v": _npy(q), "dt": _npy(np.array(0.01))}),
        "nan-rows": _npz({"q": _npy(np.full((5, 6), np.nan)), "v": _npy(q), "dt": _npy(np.array(0.01))}),
        "wrong-columns": _npz({"q": _npy(np.zeros((5, 5))), "v": _npy(q), "dt": _npy(np.array(0.01))}),
        "lengths-differ": _npz({"q": _npy(q), "v": _npy(np.zeros((4, 6))), "dt": _npy(np.array(0.01))}),
        "complex": _npz({"q": _npy(q.astype(complex)), "v": _npy(q), "dt": _npy(np.array(0.01))}),
        "no-arrays": _npz({}),
        "bad-header": _npz({"q": b"\x93NUMPY\x01\x00\x10\x00{'descr': 'xx'}   \n"}),
        "zero-bytes": b"",
        "random-bytes": bytes(range(256)) * 8,
        "zip-not-npy": b"PK\x03\x04" + bytes(100),
    }
    cases = [Case(name, "data", decompose, {"traj.npz": data}, "traj.npz") for name, data in traj.items()]
    csv_argv = ["decompose", "traj.csv", "--spec", SPEC]
    header = ",".join([f"q_{i}" for i in range(6)] + [f"v_{i}" for i in range(6)] + ["t"])
    row = ",".join(["0.1"] * 12)
    csvs = {
        "header-only": f"{header}\n".encode(),
        "binary": bytes(range(256)) * 4,
        "latin-1": f"{header}\n{row},0.0\n# caf\xe9\n".encode("latin-1"),
        "field-131kB": f"{header}\n{row},{'1' * 131_073}\n".encode(),
        "nul-byte": f"{header}\n{row},0\x00.0\n".encode(),
        "ragged": f"{header}\n{row}\n".encode(),
        "numeric-header": f"{row},0\n{row},1\n".encode(),
        "words": f"{header}\n{row},zero\n".encode(),
        "zero-bytes": b"",
    }
    cases += [Case(f"csv-{name}", "data", csv_argv, {"traj.csv": data}, "traj.csv") for name, data in csvs.items()]
    datasets = {
        "strings": _npz({"q_js": _npy(np.array([["a"] * 6] * 3)), "v_js": _npy(q[:3])}),
        "empty": _npz({"q_js": _npy(np.zeros((0, 6))), "v_js": _npy(np.zeros((0, 6)))}),
        "4d": _npz({"q_js": _npy(np.zeros((3, 2, 2, 6)))}),
        "no-arrays": _npz({}),
        "declares-1e12-rows": _npz({"q_js": _lying_npy((10**12, 6))}),
        "zero-bytes": b"",
        "scalar": _npz({"q_js": _npy(np.array(1.0))}),
        "unmapped": _npz({"mystery": _npy(q)}),
    }
    cases += [Case(f"dataset-{name}", "data", augment, {"data.npz": data}, "data.npz")
              for name, data in datasets.items()]
    show = ["show", SPEC, "-o", "out/pic.png", "--q", "conf.npy"]
    configurations = {
        "zero-bytes": b"",
        "declares-1e12": _lying_npy((10**12,)),
        "strings": _npy(np.array(["a"] * 6)),
        "object": _npy(np.array([None], dtype=object)),
        "2x6": _npy(np.zeros((2, 6))),
        "nan": _npy(np.full(6, np.nan)),
        "random-bytes": bytes(range(200)),
    }
    cases += [Case(f"q-{name}", "data", show, {"conf.npy": data}, "conf.npy") for name, data in configurations.items()]
    cases.append(Case("valid/decompose", "data", decompose, {}, expect="ok"))
    cases.append(Case("valid/augment", "data", augment, {}, expect="ok"))
    for k in range(n):  # random shapes and dtypes of q
        shape = tuple(rng.choice([0, 1, 2, 5, 6, 7]) for _ in range(rng.randrange(0, 4)))
        dtype = rng.choice(["<f8", "<i4", "|b1", "<f4", "<U3", "<c16"])
        array = np.zeros(shape, dtype=dtype)
        data = _npz({"q": _npy(array), "v": _npy(q), "dt": _npy(np.array(0.01))})
        cases.append(Case(f"random-q-{k}-{shape}-{dtype}", "data", decompose, {"traj.npz": data}, "traj.npz",
                          expect="either"))
    return cases


def output_cases() -> list[Case]:
    """Hostile -o paths: refused before any work, nothing replaced, nothing left behind."""
    writers = {
        "identify": ["identify", "robot.urdf", "--samples", "8", "-o"],
        "augment": ["augment", "data.npz", "-s", SPEC, "-o"],
        "decompose": ["decompose", "traj.npz", "--spec", SPEC, "-o"],
        "export": ["export", SPEC, "--to", "morphosymm", "-o"],
        "show": ["show", SPEC, "--q", "neutral", "-o"],
        "check": ["check", "robot.urdf", "--spec", SPEC, "-o"],
    }
    suffix = {"identify": ".yaml", "augment": ".npz", "decompose": ".npz", "export": ".yaml",
              "show": ".png", "check": ".txt"}
    cases = []
    for command, argv in writers.items():
        ext = suffix[command]
        cases += [
            Case(f"{command}-folder", "output", [*argv, "outdir"], {}, "outdir", setup=_folder("outdir")),
            Case(f"{command}-trailing-slash", "output", [*argv, "newdir/"], {}, "newdir"),
            Case(f"{command}-fifo", "output", [*argv, f"pipe{ext}"], {}, f"pipe{ext}", setup=_fifo(f"pipe{ext}")),
            Case(f"{command}-dev-null", "output", [*argv, "/dev/null"], {}, "/dev/null"),
            Case(f"{command}-proc", "output", [*argv, f"/proc/self/x{ext}"], {}, "/proc/self"),
            Case(f"{command}-under-a-file", "output", [*argv, f"robot.urdf/x{ext}"], {}, "robot.urdf"),
        ]
    cases.append(Case("identify-npz-beside-is-fifo", "output", [*writers["identify"], "fifo.yaml"], {},
                      "fifo", setup=_fifo("fifo.npz")))
    # bad input with an existing output: the output must stay as it was
    cases.append(Case("existing-output-kept", "output", [*writers["augment"], "old.npz"],
                      {"old.npz": b"precious", "data.npz": b""}, "data.npz"))
    cases.append(Case("existing-spec-kept", "output", [*writers["identify"], "old.yaml"],
                      {"old.yaml": b"precious", "old.npz": b"precious too", "robot.urdf": b"<robot"}, "robot.urdf"))
    return cases


def option_cases() -> list[Case]:
    """Numeric options out of range and usage errors, each one line naming the option."""
    identify = ["identify", "robot.urdf", "-o", "out/s.yaml"]
    cases = []
    for value in ["abc", "nan", "inf", "-1", "0", "1e400", "-inf"]:
        cases.append(Case(f"tol-{value}", "options", [*identify, "--tol", value], {}, "--tol"))
    for value in ["0", "-1", "100000000", "9" * 40, "abc", "1.5"]:
        cases.append(Case(f"samples-{value[:12]}", "options", [*identify, "--samples", value], {}, "--samples"))
    augment = ["augment", "data.npz", "-s", SPEC, "-o", "out/a.npz"]
    for value in ["0", "-5", "abc"]:
        cases.append(Case(f"chunk-{value[:12]}", "options", [*augment, "--chunk", value], {}, "--chunk"))
    cases.append(Case("chunk-40-digits", "options", [*augment, "--chunk", "9" * 40], {}, "--chunk",
                      expect="either"))  # one block of every sample
    cases += [
        Case("rep-2000-terms", "options", ["basis", SPEC, "--rep", "+".join(["R3"] * 2000)], {}, "representation"),
        Case("rep-unknown", "options", ["basis", SPEC, "--rep", "nonsense"], {}, "nonsense"),
        Case("rep-empty-term", "options", ["basis", SPEC, "--rep", "R3++R3"], {}, "R3++R3"),
        Case("subgroup-unknown", "options", ["basis", SPEC, "--elements", "e,zz"], {}, "zz"),
        Case("elements-unknown", "options", [*augment, "--elements", "zz"], {}, "zz"),
        Case("field-no-equals", "options", [*augment, "--field", "abc"], {}, "abc"),
        Case("unknown-option", "options", ["identify", "robot.urdf", "--frobnicate"], {}, "--frobnicate"),
        Case("missing-argument", "options", ["identify"], {}, "identify"),
        Case("unknown-command", "options", ["frobnicate"], {}, "frobnicate"),
        Case("check-tol-nan", "options", ["check", "robot.urdf", "--spec", SPEC, "--tol", "nan"], {}, "--tol"),
        Case("check-format", "options", ["check", "robot.urdf", "--spec", SPEC, "--format", "xml"], {}, "--format"),
        Case("export-to", "options", ["export", SPEC, "--to", "nowhere"], {}, "--to"),
        Case("xacro-arg", "options", ["identify", "robot.urdf.xacro", "--xacro-arg", "novalue"], {}, "--xacro-arg"),
        Case("long-robot-name", "options", ["identify", "r" * 100_000], {}, "rrrr"),
        Case("show-q-word", "options", ["show", SPEC, "-o", "out/p.png", "--q", "sideways"], {}, "sideways"),
    ]
    return cases


# --------------------------------------------------------------------------- issue 21 categories
_PIECES = ('"""', "'''", '"', "'", "\\", "\\N", "\\N{", "\n", "\r\n", "\u00e9", "\u540d", "#", "{}", "\t", "*/")
_PAYLOAD = "__import__('pathlib').Path('PWNED').touch()"
_IMPORT_CHECK = (
    "import importlib.util, os, sys\n"
    "spec = importlib.util.spec_from_file_location('generated', sys.argv[1])\n"
    "module = importlib.util.module_from_spec(spec); spec.loader.exec_module(module)\n"
    "assert os.listdir('.') == [], os.listdir('.')\n"
    "import numpy as np\n"
    "group, (dim, _) = next(iter(module.LAYOUT.items()))\n"
    "out, _ = module.compute_symmetric_states(None, obs={group: np.ones((2, dim))})\n"
    "assert out[group].shape == (2 * len(module.ELEMENTS), dim) and os.listdir('.') == []\n"
    "print(module.describe()[:0] + 'ok')\n"
)


def _hostile_name(rng: random.Random) -> str:
    pieces = [rng.choice(_PIECES) for _ in range(rng.randint(1, 4))]
    pieces.insert(rng.randint(0, len(pieces)), f"\n{_PAYLOAD}\n")
    return "n" + "".join(pieces) + "z"


def _imports_cleanly(module: str) -> Callable[[Path], list[str]]:
    def after(folder: Path) -> list[str]:
        import subprocess
        import sys
        import tempfile

        with tempfile.TemporaryDirectory() as empty:
            done = subprocess.run([sys.executable, "-c", _IMPORT_CHECK, str(folder / module)], cwd=empty,
                                  capture_output=True, text=True, timeout=120)
            ran = os.listdir(empty)
        problems = [] if done.returncode == 0 and done.stdout.strip() == "ok" else [
            f"the generated module does not import cleanly: {done.stderr[-300:]!r}"]
        return problems + ([f"importing it created {ran}"] if ran else [])

    return after


def _yaml_keys(path: str, keys: list[str]) -> Callable[[Path], list[str]]:
    def after(folder: Path) -> list[str]:
        found = list(yaml.safe_load((folder / path).read_text()))
        return [] if found == keys else [f"{path} holds keys {found[:20]}, not {keys}"]

    return after


def codegen_cases(rng: random.Random, base: Path, n: int) -> list[Case]:
    """Hostile names in a hand-edited spec (robot.name) and a layout (terms, groups): nothing runs."""
    spec = yaml.safe_load((base / SPEC).read_text())
    layout = yaml.safe_load((base / LAYOUT).read_text())
    config_keys = list(yaml.safe_load((base / CONFIG).read_text()))
    cases = []
    for k in range(n):
        doc, lay = copy.deepcopy(spec), copy.deepcopy(layout)
        doc["robot"]["name"] = _hostile_name(rng)
        terms = lay["groups"].pop("policy")
        for term in terms:
            term["term"] = _hostile_name(rng)
        lay["groups"][_hostile_name(rng)] = terms
        files = {SPEC: yaml.safe_dump(doc, allow_unicode=True).encode(),
                 LAYOUT: yaml.safe_dump(lay, allow_unicode=True).encode()}
        cases.append(Case(f"isaaclab-{k}", "codegen", EXPORT_RL, files, expect="ok",
                          after=_imports_cleanly("out/robot_symmetry.py")))
        cases.append(Case(f"morphosymm-{k}", "codegen", ["export", SPEC, "--to", "morphosymm", "-o", "out/m.yaml"],
                          {SPEC: files[SPEC]}, expect="ok", after=_yaml_keys("out/m.yaml", config_keys)))
    return cases


def _backtracking_pattern(rng: random.Random) -> str:
    """A regex that makes a backtracking matcher take exponential or high-polynomial time."""
    x = rng.choice(["l", "le", "[a-z]", r"\w", "."])
    return rng.choice([f"({x}|{x})+$", f"({x}+)+!", f"({x}*)*!", "(.*)" * rng.randint(8, 30) + "!",
                       f"(({x})+)+" + "!" * rng.randint(1, 3), f"(?:{x}|{x}{x})+#"])


def layout_cases(rng: random.Random, base: Path, n: int) -> list[Case]:
    """Layout sizes, nesting, non-regular files and regexes: exit 2 naming the layout, never a hang."""
    layout = yaml.safe_load((base / LAYOUT).read_text())
    joints = layout["joint_order"]

    def edited(edit) -> bytes:
        doc = copy.deepcopy(layout)
        edit(doc)
        return yaml.safe_dump(doc, sort_keys=False).encode()

    def term(doc, k):
        return doc["groups"]["policy"][k]

    mutations = [
        ("grid", lambda d: term(d, 3).update(shape=[rng.randint(65, 30000), rng.randint(65, 30000)])),
        ("history", lambda d: term(d, 1).update(history=rng.choice([4097, 10**6, 10**9, 10**18, 10**40]))),
        ("group-history", lambda d: d["groups"].update(policy={"history": rng.randint(4097, 10**12),
                                                               "terms": d["groups"]["policy"]})),
        ("invariant", lambda d: term(d, 4).update(size=rng.choice([4097, 2**31, 2**62, 10**30]))),
        ("group-sum", lambda d: d["groups"]["policy"].extend(
            {"term": f"big{k}", "rep": "invariant", "size": 4000} for k in range(2))),
        ("joint-order", lambda d: d.update(joint_order=joints + [f"x{k}" for k in range(rng.randint(300, 20000))])),
        ("groups", lambda d: d["groups"].update({f"g{k}": [{"term": "w", "rep": "R3"}]
                                                 for k in range(rng.randint(65, 500))})),
        ("terms", lambda d: d["groups"]["policy"].extend({"term": f"t{k}", "rep": "R3"}
                                                         for k in range(rng.randint(257, 2000)))),
        ("regex", lambda d: d.update(default_joint_pos={_backtracking_pattern(rng): 0.1})),
        ("regex-backref", lambda d: d.update(default_joint_pos={r"(l)\1.*": 0.0})),
    ]
    cases = []
    for k in range(n):
        label, edit = mutations[k % len(mutations)]
        cases.append(Case(f"{label}-{k}", "layout", EXPORT_RL, {LAYOUT: edited(edit)}, LAYOUT))
    depth = rng.randint(2000, 20000)
    cases += [
        Case("deep-lists", "layout", EXPORT_RL, {LAYOUT: b"groups: " + b"[" * depth + b"]" * depth}, LAYOUT),
        Case("deep-maps", "layout", EXPORT_RL, {LAYOUT: b"groups: " + b"{a: " * depth + b"1" + b"}" * depth}, LAYOUT),
        Case("huge-int", "layout", EXPORT_RL, {LAYOUT: b"groups: {p: [{term: w, rep: R3, history: "
                                               + b"9" * rng.randint(4400, 9000) + b"}]}"}, LAYOUT),
        Case("2MB", "layout", EXPORT_RL, {LAYOUT: b"joint_order: [" + b"j, " * 700_000 + b"]"}, LAYOUT),
        Case("fifo", "layout", EXPORT_RL, {}, LAYOUT, setup=_fifo(LAYOUT)),
        Case("folder", "layout", EXPORT_RL, {}, LAYOUT, setup=_folder(LAYOUT)),
        Case("valid", "layout", EXPORT_RL, {}, expect="ok", after=_imports_cleanly("out/robot_symmetry.py")),
    ]
    return cases


def _bad_entry(rng: random.Random, dim: int, reflection: bool):
    if reflection:
        return rng.choice([0, 2, -2, 0.5, -0.999, float("nan"), float("inf"), 1e300, True, "1", None, [1]])
    return rng.choice([float("nan"), float("inf"), -float("inf"), 1e300, 10**30, 2**63, -1, dim, dim + 7,
                       round(rng.uniform(0, dim - 1), 1) + 0.05, True, "0", None, [0]])


def morphosymm_cases(rng: random.Random, base: Path, n: int) -> list[Case]:
    """Config numbers (NaN, 1e300, huge, fractions, wrong types) and labels: exit 2 naming the config."""
    config = yaml.safe_load((base / CONFIG).read_text())
    dim = len(config["permutation_TqQ_js"][0])
    keys = ["permutation_Q_js", "reflection_Q_js", "permutation_TqQ_js", "reflection_TqQ_js"]
    cases = []
    for k in range(n):
        doc = copy.deepcopy(config)
        choice = k % 4
        if choice < 2:
            key = rng.choice(keys)
            row = doc[key][0]
            row[rng.randrange(len(row))] = _bad_entry(rng, dim, key.startswith("reflection"))
            label = key
        elif choice == 2:
            doc["q_zero"][rng.randrange(len(doc["q_zero"]))] = rng.choice(
                [float("nan"), float("inf"), -1e300, 10**40, "1e999*np.pi", "__import__('os')", [1], None])
            label = "q_zero"
        else:
            doc["group_label"] = rng.choice([f"C{rng.randint(17, 10**6)}", "C" + "9" * rng.randint(30, 5000),
                                             "C0", "C1", "D8", "K4" * 30, 7, None])
            label = "group_label"
        cases.append(Case(f"{label}-{k}", "morphosymm", CHECK_CONFIG, {CONFIG: yaml.safe_dump(doc).encode()}, CONFIG))
    return cases


def _linked(name: str, target: str, hard: bool = False) -> Callable[[Path], None]:
    def setup(folder: Path) -> None:
        (folder / name).unlink(missing_ok=True)
        (folder / name).parent.mkdir(parents=True, exist_ok=True)
        if hard:
            os.link(folder / target, folder / name)
        else:
            (folder / name).symlink_to(os.path.relpath(folder / target, (folder / name).parent))

    return setup


def defaults_cases(rng: random.Random, base: Path, n: int) -> list[Case]:
    """``defaults`` reaching outside the config's folder, and chains past the limits: exit 2, nothing echoed."""
    config = yaml.safe_load((base / CONFIG).read_text())
    secret = yaml.safe_dump({"group_label": "SECRET-CONTENT", "permutation_Q_js": "SECRET-CONTENT"}).encode()
    cases = []
    for k in range(n):
        kind = k % 4
        doc = copy.deepcopy(config)
        files = {"outside/secret.yaml": secret}
        setup = None
        if kind == 0:
            doc["defaults"] = ["../" * rng.randint(1, 4) + "outside/secret"]
        elif kind == 1:
            doc["defaults"] = [str(base.parent / "outside" / "secret"), "/etc/passwd"][rng.randint(0, 1):][:1]
        elif kind == 2:
            doc["defaults"] = [f"cfg{k}"]
            setup = _linked(f"cfg/cfg{k}.yaml", "outside/secret.yaml")
        else:  # a chain deeper than the limit, each file naming the next several times
            depth, fan = rng.randint(9, 14), rng.randint(2, 12)
            for level in range(depth):
                files[f"cfg/c{level}.yaml"] = yaml.safe_dump({"defaults": [f"c{level + 1}"] * fan}).encode()
            files[f"cfg/c{depth}.yaml"] = b"x: 1\n"
            doc["defaults"] = ["c0"]
        files[f"cfg/{CONFIG}"] = yaml.safe_dump(doc).encode()
        case = Case(f"defaults-{kind}-{k}", "defaults", ["check", "robot.urdf", "--spec", f"cfg/{CONFIG}"],
                    files, CONFIG, setup=setup)
        case.forbidden = "SECRET"
        cases.append(case)
    return cases


def input_output_cases(rng: random.Random, n: int) -> list[Case]:
    """``-o`` naming one of the command's inputs: the same path, another spelling, a symlink or a hard link."""
    commands = [
        (["identify", "robot.urdf", "--samples", "8", "-o"], ["robot.urdf"]),
        (["check", "robot.urdf", "--spec", SPEC, "-o"], ["robot.urdf", SPEC]),
        (["augment", "data.npz", "-s", SPEC, "-o"], ["data.npz", NPZ]),
        (["decompose", "traj.npz", "--spec", SPEC, "-o"], ["traj.npz", NPZ]),
        (["decompose", "traj.npz", "--spec", SPEC, "--plot"], [SPEC]),
        (["export", SPEC, "--to", "morphosymm", "-o"], [SPEC]),
        (["export", SPEC, "--to", "isaaclab", "--layout", LAYOUT, "-o"], [LAYOUT]),
        (["export", SPEC, "--to", "index-map", "--layout", LAYOUT, "-o"], [LAYOUT]),
        (["show", SPEC, "--q", "neutral", "-o"], [SPEC]),
    ]
    suffix = {"augment": ".npz", "decompose": ".npz", "isaaclab": ".py", "index-map": ".json", "show": ".png",
              "--plot": ".png", "identify": ".yaml", "morphosymm": ".yaml", "check": ".txt"}
    cases = []
    for k in range(n):
        argv, inputs = commands[k % len(commands)]
        target = rng.choice(inputs)
        how = rng.choice(["same", "dot", "symlink", "hardlink"])
        key = next((w for w in reversed(argv) if w in suffix), argv[0])
        name = f"links/out{k}{suffix[key]}"
        setup = None
        if how == "same" and target.endswith(suffix[key]):
            out = target
        elif how == "dot" and target.endswith(suffix[key]):
            out = f"./links/../{target}"
        else:
            out, setup = name, _linked(name, target, hard=how == "hardlink")
        cases.append(Case(f"{argv[0]}-{how}-{k}", "input-output", [*argv, out], {}, "this command reads",
                          setup=setup))
    return cases


def signal_cases(rng: random.Random) -> list[Case]:
    """SIGTERM and SIGHUP sent to a real augment process while it writes its temporary file."""
    import signal

    rows = 30_000
    data = io.BytesIO()
    np.savez(data, q_js=np.random.default_rng(1).normal(size=(rows, 6)),
             v_js=np.random.default_rng(2).normal(size=(rows, 6)))
    cases = []
    for signum in (signal.SIGTERM, signal.SIGHUP):
        for k in range(2):
            chunk = str(rng.choice([1, 2, 3]))
            cases.append(Case(f"{signal.Signals(signum).name}-{k}", "signals",
                              ["augment", "big.npz", "-s", SPEC, "-o", "big.aug.npz", "--chunk", chunk],
                              {"big.npz": data.getvalue()}, signal=signum))
    return cases


def generate(base: Path, seed: int = 14, random_cases: int = 120) -> list[Case]:
    """Every case: the named ones of each category, plus ``random_cases`` seeded mutations."""
    rng = random.Random(seed)
    share = max(1, random_cases // 3)
    hostile = random.Random(seed + 21)  # the issue 21 categories: their own stream, the others' unchanged
    return [*description_cases(rng, base, share), *xacro_cases(), *spec_cases(rng, base, share),
            *data_cases(rng, random_cases - 2 * share), *output_cases(), *option_cases(),
            *codegen_cases(hostile, base, 4), *layout_cases(hostile, base, 20), *morphosymm_cases(hostile, base, 24),
            *defaults_cases(hostile, base, 12), *input_output_cases(hostile, 18), *signal_cases(hostile)]
