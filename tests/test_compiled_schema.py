"""The compiled spec schema against its oracle, jsonschema's Draft202012Validator: one verdict.

``morphoid.io.spec.validate`` trusts the compiled check to say "valid"; jsonschema is only asked
to word an error. A document the check passes and jsonschema refuses would be a lost check, so
both are run on the committed specs, the fuzz suite's edits and random edits of a spec.
"""

from __future__ import annotations

import copy
import math
import random
from pathlib import Path

import jsonschema
import pytest
import yaml
from fuzz_cases import _spec_documents
from hypothesis import given, settings
from hypothesis import strategies as st

from morphoid.io.compiled_schema import UnsupportedKeyword, compile_schema, json_equal
from morphoid.io.spec import schema

ROOT = Path(__file__).resolve().parents[1]
SPECS = sorted((ROOT / "robot_specs").glob("**/*.symmetry.yaml"))
CHECK = compile_schema(schema())
ORACLE = jsonschema.Draft202012Validator(schema())


def oracle(document) -> bool:
    return next(iter(ORACLE.iter_errors(document)), None) is None


def _document(name: str = "solo12") -> dict:
    return yaml.safe_load((ROOT / "robot_specs" / f"{name}.symmetry.yaml").read_text())


@pytest.mark.parametrize("path", SPECS, ids=lambda p: p.name)
def test_every_committed_spec_is_valid_to_both(path):
    document = yaml.safe_load(path.read_text())
    assert CHECK(document) and oracle(document)


def test_the_fuzz_suites_spec_edits_get_the_oracles_verdict():
    for name, document in _spec_documents(_document(), random.Random(0)).items():
        assert CHECK(document) == oracle(document), name


# Values a YAML file can hold where the schema expects something else (numbers JSON cannot
# write, booleans that are ints to Python, floats that are integers to JSON Schema).
_SCALARS = st.one_of(
    st.none(), st.booleans(), st.integers(-3, 5), st.integers(), st.sampled_from([1.0, 2.0, -1.0, 0.5]),
    st.floats(allow_nan=True, allow_infinity=True), st.text(max_size=4),
    st.sampled_from(["", "a" * 64, "0" * 64, "G" * 64, "floating", "fixed", "mjcf", "exact", "SO(2)",
                     "mass", "ball", "kinematics", "revolute"]),
)
_VALUES = st.recursive(_SCALARS, lambda inner: st.one_of(
    st.lists(inner, max_size=4), st.dictionaries(st.text(max_size=6), inner, max_size=3)), max_leaves=8)


def _paths(node, at=()):
    """Every (container, key) of the document, so that any node can be replaced or removed."""
    if isinstance(node, dict):
        for key, value in node.items():
            yield at + (key,)
            yield from _paths(value, at + (key,))
    elif isinstance(node, list):
        for k, value in enumerate(node):
            yield at + (k,)
            yield from _paths(value, at + (k,))


BASES = [_document("solo12"), _document("talos_full"), _document("a1")]
PATHS = [list(_paths(b)) for b in BASES]


@settings(max_examples=400, deadline=None)
@given(base=st.integers(0, len(BASES) - 1), pick=st.integers(0, 10**9), value=_VALUES,
       action=st.sampled_from(["replace", "remove", "add"]))
def test_random_edits_of_a_spec_get_the_oracles_verdict(base, pick, value, action):
    document = copy.deepcopy(BASES[base])
    path = PATHS[base][pick % len(PATHS[base])]
    parent = document
    for key in path[:-1]:
        parent = parent[key]
    key = path[-1]
    if action == "replace":
        parent[key] = value
    elif action == "remove":
        del parent[key]
    elif isinstance(parent, dict):
        parent[f"extra_{pick % 7}"] = value
    else:
        parent.append(value)
    assert CHECK(document) == oracle(document)


@pytest.mark.parametrize("sub, instance", [
    ({"type": "integer"}, 1.0), ({"type": "integer"}, True), ({"type": "number"}, False),
    ({"type": "number"}, math.nan), ({"type": "integer"}, math.inf), ({"enum": [1, 2]}, True),
    ({"enum": [1, 2]}, 1.0), ({"const": 1}, True), ({"const": "SO(2)"}, "SO(2)"),
    ({"type": ["number", "null"], "minimum": 0}, None), ({"type": ["number", "null"], "minimum": 0}, -1),
    ({"minimum": 0}, "negative"), ({"pattern": "^a$"}, 5), ({"pattern": "^a$"}, "ab"),
    ({"minItems": 1}, {}), ({"items": {"type": "string"}}, ["a", 1]),
    ({"additionalProperties": False, "properties": {"a": {}}}, {"a": 1, 2: 3}),
    ({"additionalProperties": {"type": "number"}}, {"a": True}), ({"required": ["a"]}, ["a"]),
])
def test_json_schema_semantics_as_the_oracle(sub, instance):
    assert compile_schema(sub)(instance) == jsonschema.Draft202012Validator(sub).is_valid(instance)


def test_json_equal_keeps_booleans_apart_from_numbers():
    assert json_equal(1, 1.0) and not json_equal(True, 1) and json_equal([1, "a"], [1.0, "a"])
    assert not json_equal({"a": False}, {"a": 0})


def test_a_keyword_it_does_not_implement_is_refused_when_compiled():
    with pytest.raises(UnsupportedKeyword, match="anyOf"):
        compile_schema({"anyOf": [{"type": "string"}]})
    with pytest.raises(UnsupportedKeyword, match="references"):
        compile_schema({"$ref": "https://example.com/other.json"})
