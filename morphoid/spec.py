"""The symmetry spec file: ``SymmetryGroup`` <-> YAML, validated against the shipped JSON Schema.

Schema: ``morphoid/schema/symmetry_spec.schema.json`` (``schema_version: 1``). Every file written
or read is validated; writes go to a temporary file that is renamed into place, so a failure never
leaves a half-written spec.
"""

from __future__ import annotations

import contextlib
import json
import os
import tempfile
from functools import lru_cache
from importlib import resources
from pathlib import Path

import jsonschema
import numpy as np
import yaml

from .branches import BranchType
from .errors import SpecError
from .group import Rejection, SymmetryElement
from .joint_action import JointAction
from .selection import Rung
from .symmetry_group import BodyClass, RobotInfo, SymmetryGroup
from .verify import Discrepancy, Verification

SCHEMA_VERSION = 1
GENERATOR = "morphoid 0.1.0"


@lru_cache(maxsize=1)
def schema() -> dict:
    """The JSON Schema of spec files."""
    text = resources.files("morphoid").joinpath("schema/symmetry_spec.schema.json").read_text()
    return json.loads(text)


def validate(document: dict, where: str) -> None:
    """Raise SpecError naming the first schema violation (path inside the document)."""
    validator = jsonschema.Draft202012Validator(schema())
    errors = sorted(validator.iter_errors(document), key=lambda e: list(e.absolute_path))
    if errors:
        error = errors[0]
        at = "/".join(str(p) for p in error.absolute_path) or "(top level)"
        more = f" (and {len(errors) - 1} more)" if len(errors) > 1 else ""
        raise SpecError(f"{where}: {at}: {error.message}{more}; regenerate it with morphoid identify")


def _float(x: float) -> float:
    x = float(x)
    return 0.0 if x == 0 else x


def _matrix(R: np.ndarray) -> list[list[float]]:
    return [[_float(v) for v in row] for row in R]


def _discrepancy(d: Discrepancy) -> dict:
    out = {"source_link": d.source_link, "image_link": d.image_link, "quantity": d.quantity,
           "source_value": d.source_value, "image_value": d.image_value,
           "relative": _float(min(d.relative, 1e300))}
    if d.scaled is not None:
        out.update(scaled=float(f"{min(d.scaled, 1e300):.6g}"), scale=d.scale)
    if d.contribution is not None:
        out.update(test=d.test, contribution=float(f"{d.contribution:.3g}"))
    return out


def _rung(r) -> dict:
    return {"tol": float(f"{r.tol:.3g}") if r.tol >= 1e-12 else 0.0, "label": r.label, "order": r.order,
            "point_group": r.point_group, "elements": list(r.elements),
            "keeps_gravity": bool(r.keeps_gravity), "broken_by": r.broken_by}


def _residuals(res: dict[str, float]) -> dict[str, float]:
    """Residuals to 3 significant digits, floating-point noise (< 1e-12) as 0.

    Specs must not drift between machines whose BLAS round differently.
    """
    return {k: 0.0 if v < 1e-12 else float(f"{min(v, 1e300):.3g}") for k, v in res.items()}


def _fingerprint(components) -> list[float]:
    """A pair's fingerprint to 6 significant digits (enough to see a 1e-4 relative edit), noise as 0.

    One number per ``verify.FINGERPRINT_COMPONENTS``.
    """
    return [0.0 if x < 1e-12 else float(f"{min(float(x), 1e300):.6g}") for x in components]


def to_document(group: SymmetryGroup) -> dict:
    """The spec as plain data (what YAML and ``--json`` print)."""
    r = group.robot
    elements = []
    for e in group.elements:
        v = e.verification
        elements.append({
            "name": e.name, "description": e.words, "R": _matrix(e.R),
            "joint_space": {"perm": [int(p) for p in e.action.perm],
                            "sign": [int(s) for s in e.action.sign],
                            "offset": [_float(o) for o in e.action.offset]},
            "status": e.status,
            "preserves_gravity": bool(v.preserves_gravity),
            "feasible_limits": bool(v.feasible_limits),
            "limit_mismatch": _float(min(v.limit_mismatch, 1e300)),
            "limit_violations": [{"joint": j, "amount": float(f"{a:.6g}")} for j, a in v.limit_violations],
            "residuals": _residuals(v.residuals),
            "diagnosis": [_discrepancy(d) for d in v.discrepancies],
            "link_residuals": {k: _fingerprint(x) for k, x in v.link_residuals.items()},
            "branch_permutations": {k: [int(x) for x in p]
                                    for k, p in group.branch_permutations.get(e.name, {}).items()},
        })
    doc = {
        "schema_version": SCHEMA_VERSION,
        "generator": GENERATOR,
        "robot": {"name": r.name, "source": r.source, "sha256": r.sha256, "base": r.base,
                  "length_scale": _float(r.length_scale), "mass": _float(r.mass),
                  **({"format": r.format} if r.format != "urdf" else {})},
        "joints": [{"name": n, "type": t, "nq": int(nq), "nv": int(nv)} for n, t, nq, nv in r.joints],
        "identification": {"tol": float(group.tol), "samples": int(group.samples),
                           "kinematic_only": bool(group.kinematic_only),
                           "ignore_limits": bool(group.ignore_limits), "keep_gravity": bool(group.keep_gravity),
                           "warnings": list(group.warnings)},
        "branches": [{"label": b.label, "dof": b.dof, "instances": list(b.instance_names)}
                     for b in group.branches],
        "body_classes": [{"links": list(c.links), "mass": _float(c.mass),
                          "principal_moments": [_float(m) for m in c.principal_moments]}
                         for c in group.body_classes],
        "group": {"label": group.label, "order": group.order, "point_group": group.point_group,
                  "generators": list(group.generators),
                  "cayley": [[int(x) for x in row] for row in group.cayley],
                  "elements": elements},
        "ladder": [_rung(r) for r in group.ladder],
        "rejected": [{"name": x.name, "description": x.words, "R": _matrix(x.R), "stage": x.stage,
                      "reason": x.reason, "residuals": _residuals(x.residuals),
                      "diagnosis": [_discrepancy(d) for d in x.discrepancies]}
                     for x in group.rejected],
    }
    if group.artifacts:
        doc["artifacts"] = {k: dict(v) for k, v in group.artifacts.items()}
    return doc


def _check_consistency(doc: dict, where: str) -> None:
    """What a schema cannot say: sizes agree, the Cayley table is a group table of that order."""
    n_js = len(doc["joints"])
    g = doc["group"]
    order = g["order"]
    if len(g["elements"]) != order or len(g["cayley"]) != order:
        raise SpecError(f"{where}: group: order {order} but {len(g['elements'])} elements and "
                        f"{len(g['cayley'])} Cayley rows; regenerate it with morphoid identify")
    for e in g["elements"]:
        js = e["joint_space"]
        if not (len(js["perm"]) == len(js["sign"]) == len(js["offset"]) == n_js):
            raise SpecError(f"{where}: group/elements/{e['name']}/joint_space: expected {n_js} "
                            "entries (one per joint); regenerate it with morphoid identify")
        if sorted(js["perm"]) != list(range(n_js)):
            raise SpecError(f"{where}: group/elements/{e['name']}/joint_space/perm is not a permutation")
    table = np.array(g["cayley"])
    if table.shape != (order, order) or table.max(initial=0) >= order or any(
        sorted(row) != list(range(order)) for row in table
    ):
        raise SpecError(f"{where}: group/cayley is not the table of a group of order {order}")


def from_document(doc: dict, where: str = "<spec>") -> SymmetryGroup:
    """Rebuild a SymmetryGroup from validated plain data (no pinocchio model attached)."""
    validate(doc, where)
    _check_consistency(doc, where)
    r = doc["robot"]
    info = RobotInfo(
        name=r["name"], source=r["source"], sha256=r["sha256"], base=r["base"],
        joints=tuple((j["name"], j["type"], j["nq"], j["nv"]) for j in doc["joints"]),
        length_scale=r["length_scale"], mass=r["mass"], format=r.get("format", "urdf"),
    )

    def discrepancies(items):
        return tuple(Discrepancy(**d) for d in items)

    elements = []
    for e in doc["group"]["elements"]:
        js = e["joint_space"]
        action = JointAction(perm=np.array(js["perm"], dtype=int), sign=np.array(js["sign"], dtype=float),
                             offset=np.array(js["offset"], dtype=float))
        check = Verification(
            residuals=dict(e["residuals"]), preserves_gravity=e["preserves_gravity"],
            feasible_limits=e["feasible_limits"], limit_mismatch=e.get("limit_mismatch", 0.0),
            discrepancies=discrepancies(e["diagnosis"]),
            limit_violations=tuple((x["joint"], float(x["amount"])) for x in e.get("limit_violations", [])),
            link_residuals={k: tuple(float(x) for x in v) for k, v in e.get("link_residuals", {}).items()},
        )
        elements.append(SymmetryElement(e["name"], e["description"], np.array(e["R"], dtype=float),
                                        action, e["status"], check))
    names = [j["name"] for j in doc["joints"]]
    branches = tuple(
        BranchType(label=b["label"], dof=b["dof"], instances=tuple(names.index(n) for n in b["instances"]),
                   instance_names=tuple(b["instances"]))
        for b in doc.get("branches", [])
    )
    ident = doc["identification"]
    return SymmetryGroup(
        robot=info, elements=tuple(elements),
        rejected=tuple(
            Rejection(x["name"], x["description"], np.array(x["R"], dtype=float), x["stage"], x["reason"],
                      dict(x.get("residuals", {})), discrepancies(x["diagnosis"]))
            for x in doc["rejected"]
        ),
        cayley=np.array(doc["group"]["cayley"], dtype=int), generators=tuple(doc["group"]["generators"]),
        label=doc["group"]["label"], point_group=doc["group"]["point_group"],
        tol=ident["tol"], kinematic_only=ident["kinematic_only"], samples=ident["samples"],
        branches=branches,
        branch_permutations={e["name"]: dict(e["branch_permutations"]) for e in doc["group"]["elements"]},
        body_classes=tuple(BodyClass(tuple(c["links"]), c["mass"], tuple(c["principal_moments"]))
                           for c in doc.get("body_classes", [])),
        warnings=tuple(ident.get("warnings", [])),
        ladder=tuple(Rung(**r) for r in doc.get("ladder", [])),
        ignore_limits=ident.get("ignore_limits", False), keep_gravity=ident.get("keep_gravity", False),
        artifacts={k: dict(v) for k, v in doc.get("artifacts", {}).items()},
    )


def dump_yaml(doc: dict) -> str:
    """YAML text of a spec document, keys in schema order, short lists on one line."""

    class Dumper(yaml.SafeDumper):
        pass

    def represent_list(dumper, data):
        flow = all(not isinstance(x, (dict, list)) for x in data) or (
            all(isinstance(x, list) and all(not isinstance(y, (dict, list)) for y in x) for x in data)
        )
        return dumper.represent_sequence("tag:yaml.org,2002:seq", data, flow_style=flow)

    def represent_dict(dumper, data):
        flat = all(not isinstance(x, (dict, list)) for x in data.values()) and len(data) <= 4
        return dumper.represent_mapping("tag:yaml.org,2002:map", data, flow_style=flat or None)

    Dumper.add_representer(list, represent_list)
    Dumper.add_representer(dict, represent_dict)
    return yaml.dump(doc, Dumper=Dumper, sort_keys=False, width=100, allow_unicode=True)


@contextlib.contextmanager
def atomic_open(path: Path):
    """A binary file handle whose content appears at ``path`` only when the block succeeds.

    It writes to a temporary file beside ``path`` and renames it into place; on any error the
    temporary file is removed and ``path`` is untouched.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as handle:
            yield handle
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes 0600; a spec is an ordinary shared file
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def atomic_write(path: Path, data: str | bytes) -> None:
    """Write to a temporary file beside ``path`` and rename it into place."""
    with atomic_open(path) as handle:
        handle.write(data.encode() if isinstance(data, str) else data)


def spec_text(group: SymmetryGroup, path: Path) -> str:
    """The validated YAML text of a spec (SpecError naming ``path`` if it is not valid)."""
    doc = to_document(group)
    validate(doc, str(path))
    _check_consistency(doc, str(path))
    return dump_yaml(doc)


def save_spec(group: SymmetryGroup, path: Path) -> Path:
    """Validate and write the spec YAML atomically."""
    atomic_write(path, spec_text(group, path))
    return path


def load_spec(path: Path) -> SymmetryGroup:
    """Read, validate and rebuild a spec; SpecError with the file and the problem otherwise."""
    try:
        text = path.read_text()
    except FileNotFoundError as e:
        raise SpecError(f"{path}: no such spec file; create it with morphoid identify ROBOT -o {path}") from e
    except OSError as e:
        raise SpecError(f"{path}: cannot read the spec: {e.strerror}") from e
    try:
        doc = yaml.safe_load(text)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        line = f" line {mark.line + 1}" if mark else ""
        raise SpecError(f"{path}:{line}: not valid YAML; regenerate it with morphoid identify") from e
    if not isinstance(doc, dict):
        raise SpecError(f"{path}: not a morphoid spec (expected a mapping with schema_version)")
    return from_document(doc, str(path))
