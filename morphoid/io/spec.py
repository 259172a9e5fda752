"""The symmetry spec file: ``SymmetryGroup`` <-> YAML, validated against the shipped JSON Schema.

Schema: ``morphoid/io/schema/symmetry_spec.schema.json`` (``schema_version: 1``). One save and one
load: :func:`save_spec` writes ``SPEC.npz`` and ``SPEC.yaml`` as one transaction (a failure never
leaves a half-written or mismatched pair); :func:`load_spec` validates the YAML and checks the NPZ
it references (:mod:`morphoid.io.artifacts`).
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import re
import stat
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from morphoid._numerics import SIGNIFICANT_DIGITS, rotation_entry, significant, stored_measure, wrap_angle
from morphoid._version import GENERATOR
from morphoid.errors import SpecError
from morphoid.io.artifacts import (
    ARTIFACT_KEY,
    COMPOSITION_TOL,
    artifact_arrays,
    artifact_name,
    encode_artifacts,
    npz_path_for,
    read_artifacts,
)
from morphoid.io.atomic import atomic_write_all
from morphoid.io.compiled_schema import compile_schema
from morphoid.robot.model import JointInfo
from morphoid.symmetry.action import joint_space_affine
from morphoid.symmetry.group import (
    UNVERIFIED,
    BodyClass,
    BranchType,
    ContinuousSymmetry,
    Discrepancy,
    JointAction,
    Rejection,
    RobotInfo,
    Rung,
    SymmetryElement,
    SymmetryGroup,
    Verification,
)
from morphoid.symmetry.matching import matching_robot  # noqa: F401 (its old home; morphoid.symmetry.matching)

SCHEMA_VERSION = 1
# libyaml's reader when it is there (5x faster on a spec), the same safe constructors either way
_YAML_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


@lru_cache(maxsize=1)
def schema() -> dict:
    """The JSON Schema of spec files."""
    text = resources.files("morphoid.io").joinpath("schema/symmetry_spec.schema.json").read_text()
    return json.loads(text)


@lru_cache(maxsize=1)
def _schema_check():
    """The schema compiled once (:mod:`morphoid.io.compiled_schema`): document -> valid or not."""
    return compile_schema(schema())


def validate(document: dict, where: str) -> None:
    """Raise SpecError naming the first schema violation (path inside the document).

    The compiled check decides; jsonschema, imported only then, words what is wrong.
    """
    if _schema_check()(document):
        return
    import jsonschema

    validator = jsonschema.Draft202012Validator(schema())
    errors = sorted(validator.iter_errors(document), key=lambda e: [str(p) for p in e.absolute_path])
    if errors:
        error = errors[0]
        at = "/".join(str(p) for p in error.absolute_path) or "(top level)"
        more = f" (and {len(errors) - 1} more)" if len(errors) > 1 else ""
        raise SpecError(f"{where}: {at}: {error.message}{more}; regenerate it with morphoid identify")


def _float(x: float) -> float:
    x = float(x)
    return 0.0 if x == 0 else x


def _matrix(R: np.ndarray) -> list[list[float]]:
    """A rotation's entries as written (:func:`morphoid._numerics.rotation_entry`)."""
    return [[rotation_entry(float(v)) for v in row] for row in R]


def _discrepancy(d: Discrepancy) -> dict:
    out = {"source_link": d.source_link, "image_link": d.image_link, "quantity": d.quantity,
           "source_value": d.source_value, "image_value": d.image_value,
           "relative": significant(min(d.relative, 1e300))}
    if d.scaled is not None:
        out.update(scaled=float(f"{min(d.scaled, 1e300):.6g}"), scale=d.scale)
    if d.contribution is not None:
        out.update(test=d.test, contribution=float(f"{d.contribution:.3g}"))
    return out


def _rung(r) -> dict:
    return {"tol": float(f"{r.tol:.3g}") if r.tol >= 1e-12 else 0.0, "label": r.label, "order": r.order,
            "point_group": r.point_group, "elements": list(r.elements),
            "keeps_gravity": bool(r.keeps_gravity), "broken_by": r.broken_by}


def _continuous(c) -> dict:
    return {"group": c.group, "joint": c.joint, "axis": [_float(x) for x in c.axis],
            "keeps_gravity": c.keeps_gravity, "keeps_limits": c.keeps_limits, "members": list(c.members)}


def _residuals(res: dict[str, float]) -> dict[str, float]:
    """Residuals to 3 significant digits, round-off (<= ``NOISE_RTOL``) as 0.

    Specs must not drift between machines whose BLAS round differently.
    """
    return {k: stored_measure(v, 3) for k, v in res.items()}


def _fingerprint(components) -> list[float]:
    """A pair's fingerprint to 6 significant digits (enough to see a 1e-4 relative edit), round-off as 0.

    One number per ``comparison.FINGERPRINT_COMPONENTS``.
    """
    return [stored_measure(x, 6) for x in components]


def _joint_space(action: JointAction, joint_names: list[str]) -> dict:
    """An element's joint-space map; ``ball`` (only with ball joints): image joint -> its B.

    (g.v)_i = B_i v[perm_i] and (g.Q)_i = B_i Q[perm_i] B_i^T for a ball joint i, whose sign is
    1 and offset 0 (:mod:`morphoid.symmetry.joint_action`).
    """
    out = {"perm": [int(p) for p in action.perm], "sign": [int(s) for s in action.sign],
           "offset": [_float(o) for o in action.offset]}
    if action.balls:
        out["ball"] = {joint_names[i]: _matrix(B) for i, B in sorted(action.balls.items())}
    return out


def _balls(joint_space: dict, joint_names: list[str], where: str) -> dict[int, np.ndarray]:
    """The ``ball`` record back to image joint index -> B, each a rotation, one per ball joint."""
    out = {}
    for name, B in joint_space.get("ball", {}).items():
        if name not in joint_names:
            raise SpecError(f"{where}/ball: joint {name!r} is not in joints; regenerate it with "
                            "morphoid identify")
        B = np.array(B, dtype=float)
        _check_isometry(B, f"{where}/ball/{name}")
        if np.linalg.det(B) < 0:
            raise SpecError(f"{where}/ball/{name} is a reflection; a ball joint's rotation maps by a "
                            "proper rotation: regenerate the spec with morphoid identify")
        out[joint_names.index(name)] = B
    return out


def _verification(e: SymmetryElement) -> Verification:
    """An element's verification; a spec holds verified elements only."""
    if e.verification is None:
        raise SpecError(f"element {e.name!r} was never verified; a spec holds verified elements only "
                        "(build the group with identify)")
    return e.verification


def to_document(group: SymmetryGroup) -> dict:
    """The spec as plain data (what YAML and ``--json`` print)."""
    r = group.robot
    elements = []
    for e in group.elements:
        v = _verification(e)
        elements.append({
            "name": e.name, "description": e.words, "R": _matrix(e.R),
            "joint_space": _joint_space(e.action, r.joint_names),
            "status": e.status,
            "preserves_gravity": bool(v.preserves_gravity),
            "feasible_limits": bool(v.feasible_limits),
            "limit_mismatch": stored_measure(v.limit_mismatch, SIGNIFICANT_DIGITS),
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
        **({"continuous_symmetry": _continuous(group.continuous)} if group.continuous is not None else {}),
        "rejected": [{"name": x.name, "description": x.words, "R": _matrix(x.R), "stage": x.stage,
                      "reason": x.reason, "residuals": _residuals(x.residuals),
                      "diagnosis": [_discrepancy(d) for d in x.discrepancies]}
                     for x in group.rejected],
    }
    if group.artifacts:
        doc["artifacts"] = {k: dict(v) for k, v in group.artifacts.items()}
    head = {"schema_version": doc.pop("schema_version"), "generator": doc.pop("generator")}
    if group.written_by not in ("", GENERATOR):  # loaded from an edited or older spec: saving it vouches for nothing
        return {**head, **doc}
    return {**head, "document_sha256": document_sha256({**head, **doc}), **doc}


def document_sha256(doc: dict) -> str:
    """The digest of a spec's content: sha256 of its canonical JSON (sorted keys, ASCII), read as written.

    ``document_sha256`` itself and ``artifacts`` (the NPZ's name and digest, checked on their own)
    are left out, so a spec saved under another name keeps its digest. A spec whose digest still
    matches was not edited since morphoid wrote it (:func:`load_spec` records its ``generator``
    in ``SymmetryGroup.written_by`` then), which lets the check gate trust it.
    """
    content = {k: v for k, v in doc.items() if k not in ("document_sha256", "artifacts")}
    text = json.dumps(content, sort_keys=True, separators=(",", ":"), ensure_ascii=True, allow_nan=False)
    return hashlib.sha256(text.encode("ascii")).hexdigest()


MAX_SPEC_BYTES = 64 * 2**20  # a spec of a 1000-joint robot is a few MB
MAX_SAMPLES = 100_000  # random configurations per verification test (identify --samples)
ORTHOGONALITY_TOL = 1e-6  # |R R^T - I| and ||det R| - 1| of a stored isometry (printed to 17 digits)


REGENERATE = "regenerate it with morphoid identify"


def _check_consistency(doc: dict, where: str) -> None:
    """Check what a schema cannot say.

    Numbers are finite, sizes agree, R is orthogonal, perms are permutations, the Cayley table
    is a group table of that order, the NPZ is named by a plain file name.
    """
    _check_finite(doc, where, "")
    _check_identification(doc["identification"], where)
    _check_joints(doc["joints"], where)
    _check_group(doc, where)
    names = [j["name"] for j in doc["joints"]]
    for b in doc.get("branches", []):
        unknown = [n for n in b["instances"] if n not in names]
        if unknown:
            raise SpecError(f"{where}: branches/{b['label']}: joint {unknown[0]!r} is not in joints; "
                            f"{REGENERATE}")
    entry = doc.get("artifacts", {}).get(ARTIFACT_KEY)
    if entry is not None:
        artifact_name(entry["file"], where)


def _check_identification(ident: dict, where: str) -> None:
    if not ident["tol"] > 0:
        raise SpecError(f"{where}: identification/tol is {ident['tol']}; a tolerance must be a finite "
                        f"number > 0 (the default is 7e-2); {REGENERATE}")
    if not 1 <= ident["samples"] <= MAX_SAMPLES:
        raise SpecError(f"{where}: identification/samples is {ident['samples']}; expected 1 to "
                        f"{MAX_SAMPLES}; {REGENERATE}")


def _check_joints(joints: list[dict], where: str) -> None:
    """Joint names are unique; each joint's nq and nv fit its type."""
    names = [j["name"] for j in joints]
    twice = sorted({n for n in names if names.count(n) > 1}) if len(set(names)) != len(names) else []
    if twice:
        raise SpecError(f"{where}: joints: joint {twice[0]!r} is listed twice; {REGENERATE}")
    for j in joints:
        sizes = (j["nq"], j["nv"])
        if sizes != (4, 3) if j["type"] == "ball" else sizes not in ((1, 1), (2, 1)):
            raise SpecError(f"{where}: joints: joint {j['name']!r} is {j['type']} with nq {j['nq']} and "
                            f"nv {j['nv']}; a ball joint has nq 4 and nv 3, every other joint nq 1 or 2 "
                            f"and nv 1; {REGENERATE}")


def _check_group(doc: dict, where: str) -> None:
    """Order, element names, generators, isometries, joint maps and the Cayley table agree."""
    g = doc["group"]
    order = g["order"]
    if len(g["elements"]) != order or len(g["cayley"]) != order:
        raise SpecError(f"{where}: group: order {order} but {len(g['elements'])} elements and "
                        f"{len(g['cayley'])} Cayley rows; {REGENERATE}")
    element_names = [e["name"] for e in g["elements"]]
    if len(set(element_names)) != len(element_names):
        raise SpecError(f"{where}: group/elements: two elements share a name; {REGENERATE}")
    for gen in g["generators"]:
        if gen not in element_names:
            raise SpecError(f"{where}: group/generators: {gen!r} is not an element; {REGENERATE}")
    for kind, items in (("group/elements", g["elements"]), ("rejected", doc["rejected"])):
        for e in items:
            _check_isometry(np.array(e["R"], dtype=float), f"{where}: {kind}/{e['name']}/R")
    for e in g["elements"]:
        _check_joint_space(e, doc["joints"], where)
    table = np.array(g["cayley"])
    if table.shape != (order, order) or table.max(initial=0) >= order or any(
        sorted(row) != list(range(order)) for row in table
    ):
        raise SpecError(f"{where}: group/cayley is not the table of a group of order {order}")


def _check_joint_space(e: dict, joints: list[dict], where: str) -> None:
    """An element's perm is a permutation of the joints, mapping ball joints onto ball joints."""
    js, n_js = e["joint_space"], len(joints)
    if not (len(js["perm"]) == len(js["sign"]) == len(js["offset"]) == n_js):
        raise SpecError(f"{where}: group/elements/{e['name']}/joint_space: expected {n_js} "
                        f"entries (one per joint); {REGENERATE}")
    if sorted(js["perm"]) != list(range(n_js)):
        raise SpecError(f"{where}: group/elements/{e['name']}/joint_space/perm is not a "
                        f"permutation of 0..{n_js - 1}; {REGENERATE}")
    ball = [j["type"] == "ball" for j in joints]
    if sorted(js.get("ball", {})) != sorted(j["name"] for j, b in zip(joints, ball) if b) or any(
            ball[p] != ball[i] for i, p in enumerate(js["perm"])):
        raise SpecError(f"{where}: group/elements/{e['name']}/joint_space: its perm or its ball "
                        f"record does not map each ball joint onto a ball joint; {REGENERATE}")


def _check_finite(node, where: str, at: str) -> None:
    """Every number of the document is finite (YAML's .nan and .inf pass a JSON Schema)."""
    if isinstance(node, dict):
        for key, value in node.items():
            _check_finite(value, where, f"{at}/{key}" if at else str(key))
    elif isinstance(node, list):
        for k, value in enumerate(node):
            _check_finite(value, where, f"{at}/{k}")
    elif isinstance(node, float) and not np.isfinite(node):
        raise SpecError(f"{where}: {at or '(top level)'} is {node}; every number of a spec is finite; "
                        "regenerate it with morphoid identify")


def _check_isometry(R: np.ndarray, where: str) -> None:
    if not np.all(np.abs(R) <= 1 + ORTHOGONALITY_TOL):  # an orthogonal matrix has entries in [-1, 1]
        raise SpecError(f"{where} has an entry of magnitude {float(np.abs(R).max()):.3g}, so it is not "
                        "orthogonal; regenerate the spec with morphoid identify")
    error = float(np.abs(R @ R.T - np.eye(3)).max())
    if not error <= ORTHOGONALITY_TOL or not abs(abs(np.linalg.det(R)) - 1) <= ORTHOGONALITY_TOL:
        raise SpecError(f"{where} is not orthogonal with det +-1 (|R R^T - I| = {error:.3g}); "
                        "regenerate the spec with morphoid identify")


def from_document(doc: dict, where: str = "<spec>") -> SymmetryGroup:
    """Rebuild a SymmetryGroup from validated plain data (no pinocchio model attached)."""
    validate(doc, where)
    _check_consistency(doc, where)
    r = doc["robot"]
    info = RobotInfo(
        name=r["name"], source=r["source"], sha256=r["sha256"], base=r["base"],
        joints=tuple(JointInfo(j["name"], j["type"], j["nq"], j["nv"]) for j in doc["joints"]),
        length_scale=r["length_scale"], mass=r["mass"], format=r.get("format", "urdf"),
    )

    def discrepancies(items):
        return tuple(Discrepancy(**d) for d in items)

    elements = []
    for e in doc["group"]["elements"]:
        js = e["joint_space"]
        action = JointAction(perm=np.array(js["perm"], dtype=int), sign=np.array(js["sign"], dtype=float),
                             offset=np.array(js["offset"], dtype=float),
                             balls=_balls(js, info.joint_names, f"{where}: group/elements/{e['name']}/joint_space"))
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
        continuous=_continuous_from(doc.get("continuous_symmetry")),
        ignore_limits=ident.get("ignore_limits", False), keep_gravity=ident.get("keep_gravity", False),
        artifacts={k: dict(v) for k, v in doc.get("artifacts", {}).items()},
        written_by=doc["generator"] if _unedited(doc) else UNVERIFIED,
    )


def _unedited(doc: dict) -> bool:
    """The document carries the digest morphoid wrote for exactly this content (no digest: no)."""
    recorded = doc.get("document_sha256")
    return isinstance(recorded, str) and recorded == _content_digest(doc)


def _content_digest(doc: dict) -> str | None:
    """:func:`document_sha256` of a document read from a file (None if its numbers cannot be written as JSON)."""
    try:
        return document_sha256(doc)
    except (TypeError, ValueError):  # a YAML-only value (a date) or a NaN: never a digest morphoid wrote
        return None


def _continuous_from(entry: dict | None) -> ContinuousSymmetry | None:
    if entry is None:
        return None
    x, y, z = (float(v) for v in entry["axis"])  # the schema's three numbers
    return ContinuousSymmetry(entry["group"], entry["joint"], (x, y, z),
                              bool(entry["keeps_gravity"]), bool(entry["keeps_limits"]), tuple(entry["members"]))


_C_DUMPER = getattr(yaml, "CSafeDumper", None)
_PRINTABLE_ASCII = re.compile(r"[ -~]*")
_KEY_CHARACTERS = 100  # the emitters disagree on keys from 123 characters


def _writes_alike(node) -> bool:
    """Both emitters write ``node`` alike: its strings printable ASCII (U+0020 to U+007E), its keys 1 to 100 of them."""
    if isinstance(node, str):
        return _PRINTABLE_ASCII.fullmatch(node) is not None
    if isinstance(node, dict):
        return all(isinstance(k, str) and 0 < len(k) <= _KEY_CHARACTERS and _writes_alike(k) and _writes_alike(v)
                   for k, v in node.items())
    if isinstance(node, list):
        return all(_writes_alike(x) for x in node)
    return True


def dump_yaml(doc: dict, allow_unicode: bool = True) -> str:
    """YAML text of a spec document, keys in schema order, short lists on one line.

    ``allow_unicode=False`` escapes every non-ASCII character: PyYAML writes U+0085 and U+2028
    raw otherwise, and reads them back as line breaks.
    """
    # libyaml's emitter writes the same bytes as PyYAML's (tests/test_spec_save.py holds them to
    # it) when every string is printable ASCII and every key a short one; it folds long escaped
    # or non-ASCII strings at other columns and writes empty keys, and keys of some 123
    # characters and more, as simple keys, so those documents keep the pure-Python emitter.
    base = _C_DUMPER if _C_DUMPER is not None and _writes_alike(doc) else yaml.SafeDumper
    Dumper: Any = type("Dumper", (base,), {})  # a class of its own: the representers below stay on it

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
    return yaml.dump(doc, Dumper=Dumper, sort_keys=False, width=100, allow_unicode=allow_unicode)


def spec_text(group: SymmetryGroup, path: Path) -> str:
    """The validated YAML text of a spec (SpecError naming ``path`` if it is not valid)."""
    doc = to_document(group)
    validate(doc, str(path))
    _check_consistency(doc, str(path))
    return dump_yaml(doc)


def save_spec(group: SymmetryGroup, path: str | Path) -> SymmetryGroup:
    """Write ``SPEC.npz`` and ``SPEC.yaml`` referencing it, as one transaction; the group as saved.

    The arrays are computed from the group (:func:`morphoid.io.artifacts.artifact_arrays`), the
    NPZ is named after the YAML (:func:`~morphoid.io.artifacts.npz_path_for`) and the YAML is
    validated before either file is touched; both go to temporary files and are renamed NPZ
    first, so a full disk, a refused spec or Ctrl-C leaves the old pair as it was
    (:func:`~morphoid.io.atomic.atomic_write_all`). Any NPZ entry the group was loaded with is
    replaced by the new one.
    """
    path = Path(path)
    npz_path = npz_path_for(path)
    data, sha256 = encode_artifacts(artifact_arrays(group))
    group = dataclasses.replace(group, artifacts={
        **group.artifacts, ARTIFACT_KEY: {"file": npz_path.name, "sha256": sha256}})
    atomic_write_all([(npz_path, data), (path, spec_text(group, path))])
    return group


def load_spec(path: Path) -> SymmetryGroup:
    """Read, validate and rebuild a spec; SpecError with the file and the problem otherwise.

    Every command reads specs through here: the YAML is checked against the schema and for
    consistency (:func:`_check_consistency`), and the NPZ it references is checked by name,
    file type, size and sha256 (:func:`artifact_bytes`).
    """
    path = Path(path)
    try:
        info = path.stat()
        if stat.S_ISDIR(info.st_mode):
            raise SpecError(f"{path}: is a folder; pass the spec file (SPEC.symmetry.yaml)")
        if not stat.S_ISREG(info.st_mode):
            raise SpecError(f"{path}: is not a regular file; pass the spec file written by "
                            "morphoid identify")
        if info.st_size > MAX_SPEC_BYTES:
            raise SpecError(f"{path}: {info.st_size} bytes, over the {MAX_SPEC_BYTES >> 20} MB of "
                            "a spec; pass the spec file written by morphoid identify")
        raw = path.read_bytes()
    except FileNotFoundError as e:
        raise SpecError(f"{path}: no such spec file; create it with identify(ROBOT).save('{path}')") from e
    except OSError as e:
        raise SpecError(f"{path}: cannot read the spec: {e.strerror}") from e
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        raise SpecError(f"{path}: not a text file (byte {e.start} is not UTF-8); pass the spec "
                        "YAML written by morphoid identify") from e
    try:
        doc = yaml.load(text, Loader=_YAML_LOADER)
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        line = f" line {mark.line + 1}" if mark else ""
        raise SpecError(f"{path}:{line}: not valid YAML; regenerate it with morphoid identify") from e
    except (RecursionError, MemoryError, ValueError, OverflowError) as e:
        raise SpecError(f"{path}: not a morphoid spec ({type(e).__name__}); regenerate it with "
                        "morphoid identify") from e
    if not isinstance(doc, dict):
        raise SpecError(f"{path}: not a morphoid spec (expected a mapping with schema_version)")
    group = from_document(doc, str(path))
    if ARTIFACT_KEY in group.artifacts:
        read_artifacts(path, group)
    _check_composition(group, str(path))
    return group


def _check_composition(group: SymmetryGroup, where: str) -> None:
    """The elements compose as the Cayley table says: R_a R_b = R_ab and (g_a g_b).q = g_a.(g_b.q).

    A schema-valid edit of one element (another R, a flipped sign) leaves every entry plausible
    on its own; only the group law ties them together. Offsets of revolute angles compose modulo
    a full turn, those of prismatic joints exactly.
    """
    if group.order == 1:
        return
    joints = group.robot.joints
    pairs = [joint_space_affine(joints, e.action) for e in group.elements]
    A, offsets = [a for a, _ in pairs], [b for _, b in pairs]
    periodic = np.array([kind == "revolute" for _, kind, nq, _ in joints for _ in range(int(nq))], dtype=bool)
    R = np.array([e.R for e in group.elements], dtype=float)
    for a in range(group.order):
        for b in range(group.order):
            c = int(group.cayley[a][b])
            what = f"{group.names[a]} * {group.names[b]} is {group.names[c]} by group/cayley"
            if np.abs(R[a] @ R[b] - R[c]).max() > COMPOSITION_TOL:
                raise SpecError(f"{where}: group/elements: {what}, but their R do not compose to its R; "
                                "an element was edited: regenerate the spec with morphoid identify")
            d = A[a] @ offsets[b] + offsets[a] - offsets[c]
            d = np.where(periodic, wrap_angle(d), d)
            moved = np.abs(A[a] @ A[b] - A[c]).max(initial=0)
            if moved > COMPOSITION_TOL or np.abs(d).max(initial=0) > COMPOSITION_TOL:
                raise SpecError(f"{where}: group/elements: {what}, but their joint_space maps do not compose "
                                "to its map; an element was edited: regenerate the spec with morphoid identify")
