"""The symmetry spec file: ``SymmetryGroup`` <-> YAML, validated against the shipped JSON Schema.

Schema: ``morphoid/io/schema/symmetry_spec.schema.json`` (``schema_version: 1``). Every file written
or read is validated; writes go to a temporary file that is renamed into place, so a failure never
leaves a half-written spec.
"""

from __future__ import annotations

import hashlib
import json
import stat
from functools import lru_cache
from importlib import resources
from pathlib import Path

import jsonschema
import numpy as np
import yaml

from morphoid._numerics import wrap_angle
from morphoid._version import GENERATOR
from morphoid.errors import ArtifactError, RobotMismatch, RobotNotFound, SpecError
from morphoid.io.atomic import atomic_write
from morphoid.robot.model import JointInfo
from morphoid.symmetry.action import joint_space_affine, signed_permutation
from morphoid.symmetry.branches import BranchType
from morphoid.symmetry.elements import Rejection, SymmetryElement
from morphoid.symmetry.group import BodyClass, RobotInfo, SymmetryGroup
from morphoid.symmetry.joint_action import JointAction
from morphoid.symmetry.selection import Rung
from morphoid.symmetry.verify import Discrepancy, Verification

SCHEMA_VERSION = 1
# libyaml's reader when it is there (5x faster on a spec), the same safe constructors either way
_YAML_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)


@lru_cache(maxsize=1)
def schema() -> dict:
    """The JSON Schema of spec files."""
    text = resources.files("morphoid.io").joinpath("schema/symmetry_spec.schema.json").read_text()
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


def _continuous(c) -> dict:
    return {"group": c.group, "joint": c.joint, "axis": [_float(x) for x in c.axis],
            "keeps_gravity": c.keeps_gravity, "keeps_limits": c.keeps_limits, "members": list(c.members)}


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


def to_document(group: SymmetryGroup) -> dict:
    """The spec as plain data (what YAML and ``--json`` print)."""
    r = group.robot
    elements = []
    for e in group.elements:
        v = e.verification
        elements.append({
            "name": e.name, "description": e.words, "R": _matrix(e.R),
            "joint_space": _joint_space(e.action, r.joint_names),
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
        **({"continuous_symmetry": _continuous(group.continuous)} if group.continuous is not None else {}),
        "rejected": [{"name": x.name, "description": x.words, "R": _matrix(x.R), "stage": x.stage,
                      "reason": x.reason, "residuals": _residuals(x.residuals),
                      "diagnosis": [_discrepancy(d) for d in x.discrepancies]}
                     for x in group.rejected],
    }
    if group.artifacts:
        doc["artifacts"] = {k: dict(v) for k, v in group.artifacts.items()}
    return doc


MAX_SPEC_BYTES = 64 * 2**20  # a spec of a 1000-joint robot is a few MB
MAX_ARTIFACT_BYTES = 512 * 2**20
MAX_SAMPLES = 100_000  # random configurations per verification test (identify --samples)
ORTHOGONALITY_TOL = 1e-6  # |R R^T - I| and ||det R| - 1| of a stored isometry (printed to 17 digits)


def _check_consistency(doc: dict, where: str) -> None:
    """Check what a schema cannot say.

    Numbers are finite, sizes agree, R is orthogonal, perms are permutations, the Cayley table
    is a group table of that order, the NPZ is named by a plain file name.
    """
    regenerate = "regenerate it with morphoid identify"
    _check_finite(doc, where, "")
    ident = doc["identification"]
    if not ident["tol"] > 0:
        raise SpecError(f"{where}: identification/tol is {ident['tol']}; a tolerance must be a finite "
                        f"number > 0 (the default is 7e-2); {regenerate}")
    if not 1 <= ident["samples"] <= MAX_SAMPLES:
        raise SpecError(f"{where}: identification/samples is {ident['samples']}; expected 1 to "
                        f"{MAX_SAMPLES}; {regenerate}")
    names = [j["name"] for j in doc["joints"]]
    twice = sorted({n for n in names if names.count(n) > 1}) if len(set(names)) != len(names) else []
    if twice:
        raise SpecError(f"{where}: joints: joint {twice[0]!r} is listed twice; {regenerate}")
    n_js = len(doc["joints"])
    for j in doc["joints"]:
        sizes = (j["nq"], j["nv"])
        if sizes != (4, 3) if j["type"] == "ball" else sizes not in ((1, 1), (2, 1)):
            raise SpecError(f"{where}: joints: joint {j['name']!r} is {j['type']} with nq {j['nq']} and "
                            f"nv {j['nv']}; a ball joint has nq 4 and nv 3, every other joint nq 1 or 2 "
                            f"and nv 1; {regenerate}")
    g = doc["group"]
    order = g["order"]
    if len(g["elements"]) != order or len(g["cayley"]) != order:
        raise SpecError(f"{where}: group: order {order} but {len(g['elements'])} elements and "
                        f"{len(g['cayley'])} Cayley rows; {regenerate}")
    element_names = [e["name"] for e in g["elements"]]
    if len(set(element_names)) != len(element_names):
        raise SpecError(f"{where}: group/elements: two elements share a name; {regenerate}")
    for gen in g["generators"]:
        if gen not in element_names:
            raise SpecError(f"{where}: group/generators: {gen!r} is not an element; {regenerate}")
    for kind, items in (("group/elements", g["elements"]), ("rejected", doc["rejected"])):
        for e in items:
            _check_isometry(np.array(e["R"], dtype=float), f"{where}: {kind}/{e['name']}/R")
    for e in g["elements"]:
        js = e["joint_space"]
        if not (len(js["perm"]) == len(js["sign"]) == len(js["offset"]) == n_js):
            raise SpecError(f"{where}: group/elements/{e['name']}/joint_space: expected {n_js} "
                            f"entries (one per joint); {regenerate}")
        if sorted(js["perm"]) != list(range(n_js)):
            raise SpecError(f"{where}: group/elements/{e['name']}/joint_space/perm is not a "
                            f"permutation of 0..{n_js - 1}; {regenerate}")
        kinds = [j["type"] for j in doc["joints"]]
        balls = sorted(js.get("ball", {}))
        if balls != sorted(n for n, k in zip(names, kinds) if k == "ball") or any(
                (kinds[p] == "ball") != (kinds[i] == "ball") for i, p in enumerate(js["perm"])):
            raise SpecError(f"{where}: group/elements/{e['name']}/joint_space: its perm or its ball "
                            f"record does not map each ball joint onto a ball joint; {regenerate}")
    for b in doc.get("branches", []):
        unknown = [n for n in b["instances"] if n not in names]
        if unknown:
            raise SpecError(f"{where}: branches/{b['label']}: joint {unknown[0]!r} is not in joints; "
                            f"{regenerate}")
    table = np.array(g["cayley"])
    if table.shape != (order, order) or table.max(initial=0) >= order or any(
        sorted(row) != list(range(order)) for row in table
    ):
        raise SpecError(f"{where}: group/cayley is not the table of a group of order {order}")
    entry = doc.get("artifacts", {}).get("representations")
    if entry is not None:
        artifact_name(entry["file"], where)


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


def artifact_name(name: str, where: str) -> str:
    """The NPZ a spec references: a plain file name in the spec's own folder, nothing else."""
    if not name or name in (".", "..") or "/" in name or "\\" in name or "\0" in name \
            or Path(name).name != name:
        raise SpecError(f"{where}: artifacts/representations/file {name!r} is not a file name "
                        "beside the spec (paths to other folders are refused); regenerate it "
                        "with morphoid identify")
    return name


def artifact_bytes(spec_path: Path, entry: dict, regenerate: str) -> tuple[Path, bytes]:
    """The bytes of the NPZ a spec references, after checking the file and its sha256.

    Refuses a name that leaves the spec's folder, anything but a regular file (``/dev/zero``
    would never end), a file over ``MAX_ARTIFACT_BYTES``, and a sha256 other than the recorded one.
    """
    spec_path = Path(spec_path)
    npz_path = spec_path.parent / artifact_name(entry["file"], str(spec_path))
    try:
        info = npz_path.stat()
        if not stat.S_ISREG(info.st_mode):
            raise ArtifactError(f"{npz_path}: the NPZ referenced by {spec_path} is not a regular file; "
                            f"{regenerate}")
        if info.st_size > MAX_ARTIFACT_BYTES:
            raise ArtifactError(f"{npz_path}: {info.st_size} bytes, over the {MAX_ARTIFACT_BYTES >> 20} MB "
                            f"of a spec's NPZ; {regenerate}")
        with open(npz_path, "rb") as handle:
            data = handle.read(MAX_ARTIFACT_BYTES + 1)
    except OSError as e:
        raise ArtifactError(f"{npz_path}: cannot read the NPZ referenced by {spec_path} "
                        f"({e.strerror}); {regenerate}") from e
    digest = hashlib.sha256(data).hexdigest()
    if digest != entry["sha256"]:
        raise ArtifactError(
            f"{npz_path}: sha256 {digest[:12]}... differs from {str(entry['sha256'])[:12]}... "
            f"recorded in {spec_path} (the NPZ was modified or belongs to another spec); "
            f"{regenerate}"
        )
    return npz_path, data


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
    )


def _continuous_from(entry: dict | None):
    if entry is None:
        return None
    from morphoid.symmetry.continuous import ContinuousSymmetry

    return ContinuousSymmetry(entry["group"], entry["joint"], tuple(float(x) for x in entry["axis"]),
                              bool(entry["keeps_gravity"]), bool(entry["keeps_limits"]), tuple(entry["members"]))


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
    entry = group.artifacts.get("representations")
    if entry is not None:
        fix = f"regenerate both with morphoid identify {group.robot.name} -o {path}"
        npz_path, data = artifact_bytes(path, entry, fix)
        _check_artifact_names(group, npz_path, data, fix)
    _check_composition(group, str(path))
    return group


COMPOSITION_TOL = 1e-6  # stored numbers are printed to 17 digits; an edit is far larger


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


def _check_artifact_names(group: SymmetryGroup, npz_path: Path, data: bytes, fix: str) -> None:
    """The NPZ names the spec's joints and elements (an edited YAML no longer matches it)."""
    import io
    import zipfile

    try:
        with np.load(io.BytesIO(data), allow_pickle=False) as archive:
            coordinates = [str(x) for x in archive["coordinates_TqQ_js"]]
            elements = [str(x) for x in archive["element_names"]]
            stored = {name: archive[name] for name in ("R", "rep_TqQ_js") if name in archive.files}
    except (KeyError, ValueError, OSError, EOFError, zipfile.BadZipFile) as e:
        raise ArtifactError(f"{npz_path}: not an NPZ of plain arrays with the spec's names "
                            f"({type(e).__name__}: {e}); {fix}") from e
    expected_coordinates = group.robot.velocity_coordinates
    if coordinates != expected_coordinates:
        k = next((i for i, (a, b) in enumerate(zip(coordinates, expected_coordinates)) if a != b),
                 min(len(coordinates), len(expected_coordinates)))
        raise ArtifactError(f"{npz_path}: its joints differ from the spec's (joint {k}: "
                            f"{(coordinates[k:k + 1] or ['none'])[0]!r} in the NPZ, "
                            f"{(expected_coordinates[k:k + 1] or ['none'])[0]!r} in the YAML); {fix}")
    if elements != list(group.names):
        raise ArtifactError(f"{npz_path}: its elements differ from the spec's; {fix}")
    # The YAML is what consumers act with; the NPZ must hold the same maps (an edited R or sign in
    # the YAML keeps both files well formed and their hashes right, but they no longer agree).
    expected = {"R": np.array([e.R for e in group.elements], dtype=float),
                "rep_TqQ_js": np.array([signed_permutation(e.action) for e in group.elements]).reshape(
                    group.order, len(expected_coordinates), len(expected_coordinates))}
    for name, values in expected.items():
        array = stored.get(name)
        if array is None or array.shape != values.shape or not np.allclose(array, values, rtol=0,
                                                                          atol=COMPOSITION_TOL):
            k = next((i for i in range(group.order) if array is None or array.shape != values.shape
                      or not np.allclose(array[i], values[i], rtol=0, atol=COMPOSITION_TOL)), 0)
            raise ArtifactError(f"{npz_path}: its {name} of element {group.names[k]!r} differs from the "
                                f"spec's; one of the two was edited; {fix}")


def matching_robot(group: SymmetryGroup, robot=None, *, xacro_args: dict[str, str] | None = None,
                   package_dirs=()):
    """The robot ``group`` was identified on, checked against what the spec records about it.

    ``robot`` is a loaded :class:`~morphoid.robot.model.Robot`, a description (a file or a bundled
    name, loaded with the spec's base and ``xacro_args``/``package_dirs``), or None: the group's own
    robot (identify's), else the description at the spec's source. The one rule: the joints
    (name, type, nq, nv) in pinocchio order, the base (floating or fixed), the description format
    and, when both are recorded, the sha256 of the expanded description equal the spec's. The hash
    covers every axis, limit and inertia, so an edited description is refused even when its joints
    are the same. Raises :class:`RobotMismatch` naming the first difference, or RobotNotFound.
    """
    from morphoid.robot.load import load_robot
    from morphoid.robot.model import Robot

    if robot is None and group.pinocchio_robot is not None:
        robot = group.pinocchio_robot
    if not isinstance(robot, Robot):
        source = str(robot) if robot is not None else group.robot.source
        try:
            robot = load_robot(source, fixed_base=True if group.robot.base == "fixed" else None,
                               xacro_args=xacro_args, package_dirs=package_dirs)
        except RobotNotFound as e:
            raise RobotNotFound(f"{e}; pass the description the spec of {group.robot.name} was made "
                                "from") from e
    difference = _robot_difference(group.robot, robot)
    if difference:
        raise RobotMismatch(f"{robot.source}: {difference}; use the robot the spec was made from, or "
                            f"identify this one's symmetries (morphoid identify {robot.source})")
    return robot


def _robot_difference(spec: RobotInfo, robot) -> str | None:
    """The first way ``robot`` differs from the spec's record of it (:func:`matching_robot`), or None."""
    joints = robot.joint_infos
    expected = tuple(spec.joints)
    if joints != expected:
        k = next((i for i, (a, b) in enumerate(zip(joints, expected)) if a != b),
                 min(len(joints), len(expected)))
        if k >= len(expected):
            where = f"joint {k} ({joints[k][0]}) is not in the spec"
        elif k >= len(joints):
            where = f"the spec's joint {k} ({expected[k][0]}) is missing here"
        else:
            where = (f"joint {k} is {joints[k][0]} ({joints[k][1]}) here, {expected[k][0]} "
                     f"({expected[k][1]}) in the spec")
        return f"{len(joints)} joints, the spec of {spec.name} has {len(expected)}; {where}"
    base = "floating" if robot.floating_base else "fixed"
    if base != spec.base:
        return f"a {base}-base robot, the spec of {spec.name} records a {spec.base} base"
    if robot.source_format != spec.format:
        return (f"a {robot.source_format.upper()} description, the spec of {spec.name} was made from "
                f"a {spec.format.upper()} one")
    if spec.sha256 and robot.sha256 and spec.sha256 != robot.sha256:
        # a spec does not record the xacro arguments it was identified with: other values expand
        # to another URDF, which is the likely cause when the same .xacro is reloaded
        why = ("another robot, an edited description, or other xacro arguments than it was identified "
               "with: pass the same xacro_args" if ".xacro" in str(robot.source) else
               "another robot, or an edited description")
        return (f"{spec.format.upper()} sha256 {robot.sha256[:12]}... differs from {spec.sha256[:12]}... "
                f"recorded in the spec of {spec.name} ({why})")
    return None
