"""A JSON Schema (draft 2020-12) compiled once into a yes/no check, for the spec's keywords.

``jsonschema`` interprets a schema afresh on every document: for a spec that is most of the time
:func:`morphoid.io.spec.load_spec` takes (and importing it, most of what ``identify`` spends
writing one). :func:`compile_schema` turns the schema into nested closures once, with the
keywords' semantics as jsonschema's ``Draft202012Validator`` implements them (its type checker:
``bool`` is neither an integer nor a number, ``1.0`` is an integer; ``enum`` and ``const`` compare
as its ``equal``: ``True`` is not ``1``); a keyword it does not know raises
:class:`UnsupportedKeyword` when the schema is compiled, never a silent pass. The check only says
whether a document is valid: the spec reader asks jsonschema for the message when it is not.
``tests/test_compiled_schema.py`` holds both to the same verdict on every fuzzed spec.
"""

from __future__ import annotations

import numbers
import re
from collections.abc import Callable, Mapping, Sequence

Check = Callable[[object], bool]

# keywords that only annotate (they never change validity)
_ANNOTATIONS = frozenset({"$schema", "$id", "title", "description", "$comment", "default", "examples", "$defs"})


class UnsupportedKeyword(ValueError):
    """The schema uses a keyword :func:`compile_schema` does not implement."""


def _is_number(x) -> bool:
    return not isinstance(x, bool) and isinstance(x, numbers.Number)


def _is_integer(x) -> bool:
    if isinstance(x, bool):
        return False
    return isinstance(x, int) or (isinstance(x, float) and x.is_integer())


_TYPES: dict[str, Check] = {
    "array": lambda x: isinstance(x, list),
    "boolean": lambda x: isinstance(x, bool),
    "integer": _is_integer,
    "null": lambda x: x is None,
    "number": _is_number,
    "object": lambda x: isinstance(x, dict),
    "string": lambda x: isinstance(x, str),
}


_TRUE, _FALSE = object(), object()  # stand-ins that equal nothing but themselves


def _unbool(x):
    return _TRUE if x is True else _FALSE if x is False else x


def json_equal(one, two) -> bool:
    """Equality as JSON Schema means it (jsonschema's ``_utils.equal``): ``True`` is not ``1``."""
    if one is two:
        return True
    if isinstance(one, str) or isinstance(two, str):
        return one == two
    if isinstance(one, Sequence) and isinstance(two, Sequence):
        return len(one) == len(two) and all(json_equal(a, b) for a, b in zip(one, two))
    if isinstance(one, Mapping) and isinstance(two, Mapping):
        return len(one) == len(two) and all(k in two and json_equal(v, two[k]) for k, v in one.items())
    return _unbool(one) == _unbool(two)


def compile_schema(schema: dict) -> Check:
    """The check ``document -> bool`` of ``schema`` (its ``$ref`` s point into its own ``$defs``)."""
    defs: dict[str, Check] = {}
    for name, sub in schema.get("$defs", {}).items():
        defs[name] = _compile(sub, defs)
    return _compile(schema, defs)


def _compile(schema, defs: dict[str, Check]) -> Check:
    if schema is True:
        return lambda x: True
    if schema is False:
        return lambda x: False
    unknown = set(schema) - _ANNOTATIONS - _KEYWORDS
    if unknown:
        raise UnsupportedKeyword(f"compile_schema does not implement {sorted(unknown)}")
    checks: list[Check] = []
    if "$ref" in schema:
        checks.append(_ref(schema["$ref"], defs))
    if "type" in schema:
        types = schema["type"] if isinstance(schema["type"], list) else [schema["type"]]
        tests = tuple(_TYPES[t] for t in types)
        checks.append(tests[0] if len(tests) == 1 else (lambda x: any(t(x) for t in tests)))
    if "enum" in schema:
        options = list(schema["enum"])
        if all(isinstance(o, str) for o in options):
            strings = frozenset(options)
            checks.append(lambda x: isinstance(x, str) and x in strings)
        else:
            checks.append(lambda x: any(json_equal(o, x) for o in options))
    if "const" in schema:
        const = schema["const"]
        checks.append(lambda x: json_equal(x, const))
    checks += _numeric(schema)
    if "minLength" in schema or "pattern" in schema:
        checks.append(_string(schema))
    if {"items", "minItems", "maxItems"} & set(schema):
        checks.append(_array(schema, defs))
    if {"properties", "required", "additionalProperties"} & set(schema):
        checks.append(_object(schema, defs))
    if len(checks) == 1:
        return checks[0]
    checks_t = tuple(checks)

    def check(x) -> bool:
        for c in checks_t:
            if not c(x):
                return False
        return True

    return check


def _ref(ref: str, defs: dict[str, Check]) -> Check:
    prefix = "#/$defs/"
    if not ref.startswith(prefix) or "/" in ref[len(prefix):]:
        raise UnsupportedKeyword(f"compile_schema resolves only #/$defs/NAME references, not {ref!r}")
    name = ref[len(prefix):]
    return lambda x: defs[name](x)  # looked up when called: a definition may come later


def _numeric(schema: dict) -> list[Check]:
    out = []
    if "minimum" in schema:
        low = schema["minimum"]
        out.append(lambda x: not _is_number(x) or not x < low)
    if "exclusiveMinimum" in schema:
        bound = schema["exclusiveMinimum"]
        out.append(lambda x: not _is_number(x) or not x <= bound)
    if "maximum" in schema:
        high = schema["maximum"]
        out.append(lambda x: not _is_number(x) or not x > high)
    return out


def _string(schema: dict) -> Check:
    shortest = schema.get("minLength", 0)
    pattern = re.compile(schema["pattern"]) if "pattern" in schema else None

    def check(x) -> bool:
        if not isinstance(x, str):
            return True
        return len(x) >= shortest and (pattern is None or pattern.search(x) is not None)

    return check


def _array(schema: dict, defs: dict[str, Check]) -> Check:
    shortest, longest = schema.get("minItems", 0), schema.get("maxItems")
    item = _compile(schema["items"], defs) if "items" in schema else None

    def check(x) -> bool:
        if not isinstance(x, list):
            return True
        if len(x) < shortest or (longest is not None and len(x) > longest):
            return False
        if item is not None:
            for v in x:
                if not item(v):
                    return False
        return True

    return check


def _object(schema: dict, defs: dict[str, Check]) -> Check:
    properties = {k: _compile(v, defs) for k, v in schema.get("properties", {}).items()}
    required = tuple(schema.get("required", ()))
    extra = schema.get("additionalProperties", True)
    extra_check = None if extra is True else (lambda x: False) if extra is False else _compile(extra, defs)

    def check(x) -> bool:
        if not isinstance(x, dict):
            return True
        for name in required:
            if name not in x:
                return False
        for key, value in x.items():
            sub = properties.get(key, extra_check)
            if sub is not None and not sub(value):
                return False
        return True

    return check


_KEYWORDS = frozenset({"$ref", "type", "enum", "const", "minimum", "exclusiveMinimum", "maximum", "minLength",
                       "pattern", "items", "minItems", "maxItems", "properties", "required", "additionalProperties"})
