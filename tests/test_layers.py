"""The layer rule of the package, read from every module's imports (issue 10).

The pipeline is a stack: each layer may import only itself and the layers below it.

    errors, _numerics, _version   nothing in morphoid
    algebra                       robot-free group theory
    robot                         reading descriptions, the model, its kinematics
    symmetry                      identification (robot, algebra)
    geometry                      link shapes checked under each symmetry (robot, symmetry)
    reps                          representations of the group (symmetry)
    io                            files of the core (algebra, robot, symmetry, reps)
    applications                  augment, harmonic, check, show, rl: the core and io, not each other
    cli                           anything; imported by morphoid/__main__.py only
    morphoid (the package)        the public facade: imported by the cli only

Every import counts: at the top of a module, inside a function (lazy), under TYPE_CHECKING, and
``importlib.import_module`` with a literal name; the package facade's lazy table (``_LAZY``) is
read as imports of the package, and any other import_module of a computed name is refused.
The exceptions are the documented conveniences in ALLOWED, each with its reason; they are also
the only import cycles allowed (an edge in ALLOWED is left out of the cycle search). A module's
private names (``_name``) are its own: no other module imports them.
"""

from __future__ import annotations

import ast
import re
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "morphoid"
BASE = {"errors", "_numerics", "_version"}
CORE = ("algebra", "robot", "symmetry", "geometry", "reps")
APPLICATIONS = {"augmentation", "harmonic", "check", "show", "rl"}

# layer -> the layers it may import (besides itself)
MAY_IMPORT: dict[str, set[str]] = {
    "errors": set(),
    "_numerics": set(),
    "_version": set(),
    "algebra": BASE,
    "robot": BASE | {"algebra"},
    "symmetry": BASE | {"algebra", "robot"},
    "geometry": BASE | {"algebra", "robot", "symmetry"},
    "reps": BASE | {"algebra", "robot", "symmetry", "geometry"},
    "io": BASE | set(CORE),
    **{app: BASE | set(CORE) | {"io"} for app in APPLICATIONS},
    "cli": BASE | set(CORE) | {"io"} | APPLICATIONS | {"morphoid"},
    "__main__": {"cli"},
    "morphoid": BASE | set(CORE) | {"io"} | APPLICATIONS,
}

# (importer, imported): why this upward import is a documented convenience. None is left: the two
# there were (SymmetryGroup.rep, .save/.load) are wired by the package facade (symmetry.group.provide).
ALLOWED: dict[tuple[str, str], str] = {}


def module_name(path: Path) -> str:
    parts = path.relative_to(PACKAGE.parent).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def layer(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else "morphoid"


def imports(module: str) -> set[str]:
    """The morphoid modules ``module`` imports anywhere in its source (relative ones resolved)."""
    path = MODULES[module]
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    found = set()
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names if a.name.split(".")[0] == "morphoid"}
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join([*anchor, *([base] if base else [])])
            if base.split(".")[0] != "morphoid":
                continue
            # ``from morphoid.show import scene`` imports the module morphoid.show.scene
            subs = {f"{base}.{a.name}" for a in node.names if f"{base}.{a.name}" in MODULES}
            found |= subs or {base}
            if any(f"{base}.{a.name}" not in MODULES for a in node.names):
                found.add(base)
        elif isinstance(node, ast.Call) and _is_import_module(node.func):
            found.add(_dynamic_target(module, package, node))
        elif module == "morphoid" and isinstance(node, ast.Assign) and \
                any(isinstance(x, ast.Name) and x.id == "_LAZY" for x in node.targets):
            found |= {f"morphoid.{v.value}" for v in node.value.values}  # name -> module, loaded on use
    found.discard(module)
    return found


def _is_import_module(func: ast.expr) -> bool:
    return (isinstance(func, ast.Attribute) and func.attr == "import_module") or (
        isinstance(func, ast.Name) and func.id == "import_module")


def _dynamic_target(module: str, package: str, call: ast.Call) -> str:
    """The module an ``import_module`` call names, resolved like a relative import when it starts with '.'."""
    name = call.args[0] if call.args else None
    if isinstance(name, ast.Constant) and isinstance(name.value, str):
        if name.value.startswith("."):
            return f"{package}{name.value}"
        return name.value
    if module == "morphoid":
        return "morphoid"  # the facade's f".{_LAZY[name]}": its targets are read from _LAZY itself
    return f"<computed import_module in {module}>"  # not in MODULES, so a violation naming it


GRAPH = {module: imports(module) for module in MODULES}


def private_imports() -> set[tuple[str, str, str]]:
    """(importer, module, name) for every ``from morphoid.x import _name`` across modules."""
    out = set()
    for module, path in MODULES.items():
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.ImportFrom) and (node.module or "").split(".")[0] == "morphoid":
                out |= {(module, node.module, a.name) for a in node.names
                        if a.name.startswith("_") and not a.name.startswith("__") and node.module != module}
    return out


def layer_violations(graph: dict[str, set[str]]) -> set[tuple[str, str]]:
    """(importer, imported) pairs that break MAY_IMPORT, ALLOWED left out."""
    out = set()
    for module, targets in graph.items():
        for target in targets:
            if target not in MODULES:
                out.add((module, target))  # an import of something that does not exist
                continue
            a, b = layer(module), layer(target)
            if a != b and b not in MAY_IMPORT[a] and (module, target) not in ALLOWED:
                out.add((module, target))
    return out


def cycles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components with more than one module (Tarjan), sorted."""
    index, low, stack, on_stack, out = {}, {}, [], set(), []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph.get(v, ())):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                out.append(sorted(component))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return sorted(out)


def without(graph: dict[str, set[str]], edges) -> dict[str, set[str]]:
    return {v: {w for w in ws if (v, w) not in edges} for v, ws in graph.items()}


# ----------------------------------------------------------------------------- the rule itself
def test_every_module_has_a_layer():
    assert {layer(m) for m in MODULES} <= set(MAY_IMPORT), sorted({layer(m) for m in MODULES} - set(MAY_IMPORT))


def test_the_import_reader_sees_lazy_relative_and_type_checking_imports(tmp_path, monkeypatch):
    source = ("from __future__ import annotations\nfrom typing import TYPE_CHECKING\n"
              "import morphoid.errors\nif TYPE_CHECKING:\n    from morphoid.io.spec import load_spec\n"
              "def f():\n    from ..cli import app\n    from . import verify\n"
              "    import importlib\n    importlib.import_module('morphoid.io.artifacts')\n"
              "    importlib.import_module('.elements', __package__)\n    importlib.import_module(name)\n")
    fake = tmp_path / "morphoid" / "symmetry" / "fake.py"
    fake.parent.mkdir(parents=True)
    fake.write_text(source)
    monkeypatch.setitem(MODULES, "morphoid.symmetry.fake", fake)
    assert imports("morphoid.symmetry.fake") == {"morphoid.errors", "morphoid.io.spec", "morphoid.cli.app",
                                                  "morphoid.symmetry.verify", "morphoid.io.artifacts",
                                                  "morphoid.symmetry.elements",
                                                  "<computed import_module in morphoid.symmetry.fake>"}
    assert imports("morphoid") >= {"morphoid.augmentation", "morphoid.check.gate", "morphoid.reps.modes"}


def test_the_rule_catches_an_upward_import_and_a_cycle():
    """The checks below fail when a violation is introduced (proved here on a copy of the graph)."""
    upward = {**GRAPH, "morphoid.algebra.isotypic": GRAPH["morphoid.algebra.isotypic"] | {"morphoid.robot.model"}}
    assert ("morphoid.algebra.isotypic", "morphoid.robot.model") in layer_violations(upward)
    looped = {**GRAPH, "morphoid.robot.model": GRAPH["morphoid.robot.model"] | {"morphoid.robot.load"}}
    assert any({"morphoid.robot.load", "morphoid.robot.model"} <= set(c) for c in cycles(looped))


# ----------------------------------------------------------------------------- the package
def test_layers_import_only_downwards():
    found = layer_violations(GRAPH)
    unexpected = sorted(found)
    assert not unexpected, "imports against the layer rule (see this file's docstring):\n" + "\n".join(
        f"  {a} -> {b}" for a, b in unexpected)


def test_no_import_cycles_but_the_allowed_conveniences():
    found = cycles(without(GRAPH, set(ALLOWED)))
    assert not found, "import cycles:\n" + "\n".join("  " + " <-> ".join(c) for c in found)


def test_no_module_imports_another_modules_private_names():
    unexpected = sorted(private_imports())
    assert not unexpected, "private names imported from another module (make them public, or move them):\n" + (
        "\n".join(f"  {a}: from {b} import {c}" for a, b, c in unexpected))


def test_the_allowed_conveniences_are_still_used():
    stale = [edge for edge in ALLOWED if edge[1] not in GRAPH.get(edge[0], set())]
    assert not stale, f"ALLOWED entries no longer needed: {stale}"


def test_only_the_entry_point_imports_the_cli():
    importers = sorted(m for m, targets in GRAPH.items() if layer(m) != "cli"
                       and any(layer(t) == "cli" for t in targets))
    assert importers == ["morphoid.__main__"]


def test_the_readme_layout_names_every_module():
    """The README's Layout section lists the modules of every layer but the CLI's (no drift)."""
    readme = (PACKAGE.parent / "README.md").read_text()
    section = readme.split("### Layout", 1)[1].split("\n### ", 1)[0]
    named = {name.strip("/").removesuffix(".py") for name in re.findall(r"`([^`]+)`", section)}
    modules = {m.rsplit(".", 1)[-1] for m in MODULES
               if layer(m) not in ("cli", "morphoid", "__main__") and m.count(".") > 1 or layer(m) in BASE}
    packages = {layer(m) for m in MODULES if layer(m) in APPLICATIONS | set(CORE) | {"io"}}
    missing = sorted((modules | packages) - named)
    assert not missing, f"add {', '.join(missing)} to the README's Layout section (Development)"


def test_every_subpackage_names_its_public_api():
    """Each subpackage's ``__init__`` has an ``__all__``: its public modules (no underscore, every one),
    or, for a subpackage that re-exports (``geometry``), the names it re-exports, each defined."""
    for init in sorted(PACKAGE.glob("*/__init__.py")):
        tree = ast.parse(init.read_text(), str(init))
        names = [ast.literal_eval(node.value) for node in tree.body if isinstance(node, ast.Assign)
                 and any(isinstance(t, ast.Name) and t.id == "__all__" for t in node.targets)]
        assert len(names) == 1, f"{init.relative_to(PACKAGE.parent)}: one __all__ naming its public API"
        public = sorted({p.stem for p in init.parent.glob("*.py") if not p.stem.startswith("_")}
                        | {p.parent.name for p in init.parent.glob("*/__init__.py")})
        imported = {a.asname or a.name for node in tree.body if isinstance(node, ast.ImportFrom) for a in node.names}
        if set(names[0]) <= set(public):
            assert sorted(names[0]) == public, f"{init.relative_to(PACKAGE.parent)}: __all__ = {public}"
        else:
            assert set(names[0]) <= imported, f"{init.relative_to(PACKAGE.parent)}: __all__ names what it imports"
