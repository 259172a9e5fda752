"""Output formats of ``morphoid check``: rich text, JSON, GitHub annotations, SARIF 2.1.0, JUnit XML.

Every format renders the same :class:`morphoid.check.gate.CheckResult` list plus the input errors
(robots that could not be checked, as ``(robot, message)``); the library prints nothing.
:data:`REPORTERS` maps each format name to its renderer, so a Python caller gets every format
with :func:`render` and the CLI offers exactly these names; adding a format is adding one entry.
"""

from __future__ import annotations

import hashlib
import io
import json
import os
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

from rich.console import Console
from rich.text import Text

from morphoid._version import GENERATOR, VERSION
from morphoid.errors import UsageError

if TYPE_CHECKING:  # the gate and the XML writer are imported by the formats that use them: the CLI
    # imports this module for every command (tests/test_imports.py)
    from morphoid.check.gate import CheckResult, Finding

SARIF_SCHEMA = "https://json.schemastore.org/sarif-2.1.0.json"
_LEVEL_STYLE = {"error": "bold red", "note": "cyan"}

InputError = tuple[str, str]  # (robot argument, one-line message)
UNCHANGED = "unchanged since the spec: same description sha256 and morphoid version, not identified again"
TEXT_WIDTH = 140  # columns of the plain-text report written to a file


def exit_code(results: list[CheckResult], errors: list[InputError]) -> int:
    """``morphoid check``'s exit status: 2 if a robot could not be checked, 1 if one is broken, else 0."""
    return 2 if errors else (1 if any(not r.holds for r in results) else 0)


def display_path(path: str) -> str:
    """``path`` relative to the working directory when it is inside it (what CI tools expect)."""
    try:
        return Path(path).resolve().relative_to(Path.cwd().resolve()).as_posix()
    except ValueError:
        return Path(path).as_posix()


def _where(result: CheckResult, finding: Finding) -> str:
    line = result.line_of(finding)
    target = finding.target[1] if finding.target else ""
    if line is not None:
        return f"{display_path(result.path)}:{line}" + (f" ({target})" if target else "")
    return target


def summary_line(results: list[CheckResult], errors: list[InputError]) -> str:
    """'3 descriptions checked: 2 hold, 1 broken, 1 could not be checked'."""
    broken = sum(not r.holds for r in results)
    parts = [f"{len(results) - broken} hold", f"{broken} broken"]
    if errors:
        parts.append(f"{len(errors)} could not be checked")
    n = len(results) + len(errors)
    recorded = sum(r.recorded for r in results)
    unchanged = (f" ({recorded} unchanged since their spec, passed on the recorded verification "
                 "without identifying them again; --recheck identifies them)") if recorded else ""
    return f"{n} description{'s' if n != 1 else ''} checked: {', '.join(parts)}{unchanged}"


# --- text ------------------------------------------------------------------------------------


def render_text(console: Console, results: list[CheckResult], errors: list[InputError]) -> None:
    """One line per description, then one per finding; plain when piped (rich decides)."""
    for r in results:
        head = Text()
        head.append("holds " if r.holds else "BROKEN", style="bold green" if r.holds else "bold red")
        head.append(f" {r.robot} ", style="bold")
        head.append(display_path(r.path))
        if r.spec:
            head.append(f" vs {display_path(r.spec)}", style="dim")
        head.append(f": {r.title}")
        if r.expected_label and (r.expected_label, r.expected_order) != (r.label, r.order):
            order = f" (order {r.expected_order})" if r.expected_order else ""
            head.append(f", expected {r.expected_label}{order}")
        if r.recorded:
            head.append(f" ({UNCHANGED})", style="dim")
        console.print(head)
        for f in r.findings:
            line = Text("  ")
            line.append(f"{f.rule.id} {f.rule.name}", style=_LEVEL_STYLE[f.level])
            where = _where(r, f)
            if where:
                line.append(f" {where}", style="bold")
            line.append(f": {f.message}")
            console.print(line)
    for robot, message in errors:
        said = message if message.startswith(f"{robot}: ") else f"{robot}: {message}"  # the file once
        console.print(Text.assemble(("ERROR ", "bold red"), said))
    console.print(Text(summary_line(results, errors), style="bold"))


def to_text(results: list[CheckResult], errors: list[InputError]) -> str:
    """:func:`render_text` as plain text (no colour, no wrapping), as written to a file."""
    buffer = io.StringIO()
    render_text(Console(file=buffer, width=TEXT_WIDTH, force_terminal=False, no_color=True,
                        highlight=False, soft_wrap=True), results, errors)
    return buffer.getvalue()


# --- json ------------------------------------------------------------------------------------


def _finding_data(result: CheckResult, f: Finding) -> dict:
    return {
        "rule_id": f.rule.id, "rule": f.rule.name, "level": f.level, "element": f.element,
        "message": f.message, "file": display_path(result.path), "line": result.line_of(f),
        "target": {"kind": f.target[0], "name": f.target[1]} if f.target else None,
        "links": list(f.links), "joints": list(f.joints),
        "causes": [{"source_link": c.discrepancy.source_link, "image_link": c.discrepancy.image_link,
                    "quantity": c.discrepancy.quantity, "source_value": c.discrepancy.source_value,
                    "image_value": c.discrepancy.image_value,
                    "relative": min(float(c.discrepancy.relative), 1e300),
                    "recorded": c.recorded} for c in f.causes],
    }


def to_json(results: list[CheckResult], errors: list[InputError]) -> str:
    """The whole check as one JSON document, for scripts."""
    code = exit_code(results, errors)
    document = {
        "generator": GENERATOR, "holds": code == 0, "exit_code": code,
        "summary": summary_line(results, errors),
        "results": [{
            "robot": r.robot, "file": display_path(r.path),
            "spec": display_path(r.spec) if r.spec else None, "holds": r.holds, "recorded": r.recorded, "tol": r.tol,
            "group": {"label": r.label, "order": r.order, "point_group": r.point_group},
            "expected": {"label": r.expected_label, "order": r.expected_order},
            "elements": [{"name": e.name, "description": e.words, "status": e.status,
                          "recorded_status": e.recorded_status, "worst": e.worst,
                          "recorded_worst": e.recorded_worst} for e in r.elements],
            "findings": [_finding_data(r, f) for f in r.findings],
        } for r in results],
        "errors": [{"robot": robot, "message": message} for robot, message in errors],
    }
    return json.dumps(document, indent=2) + "\n"


# --- GitHub Actions --------------------------------------------------------------------------


def _escape_data(text: str) -> str:
    return text.replace("%", "%25").replace("\r", "%0D").replace("\n", "%0A")


def _escape_property(text: str) -> str:
    return _escape_data(text).replace(":", "%3A").replace(",", "%2C")


def github_annotations(results: list[CheckResult], errors: list[InputError]) -> str:
    """Workflow commands ``::error file=...,line=...,title=...::message``, one per finding.

    GitHub shows only the first 10 annotations of a step; :func:`step_summary` has them all.
    """
    lines = []
    for r in results:
        for f in r.findings:
            props = [f"file={_escape_property(display_path(r.path))}"]
            line = r.line_of(f)
            if line is not None:
                props.append(f"line={line}")
            props.append(f"title={_escape_property(f'{f.rule.id} {f.rule.name} ({r.robot})')}")
            command = "error" if f.level == "error" else "notice"
            lines.append(f"::{command} {','.join(props)}::{_escape_data(f.message)}")
    for robot, message in errors:
        lines.append(f"::error title={_escape_property(f'morphoid check ({robot})')}::"
                     f"{_escape_data(message)}")
    lines.append(summary_line(results, errors))
    return "\n".join(lines) + "\n"


def _md(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def step_summary(results: list[CheckResult], errors: list[InputError]) -> str:
    """The full report as Markdown, for ``$GITHUB_STEP_SUMMARY``."""
    out = ["## morphoid check", "", summary_line(results, errors), "",
           "| description | spec | group | result |", "|---|---|---|---|"]
    for r in results:
        out.append(f"| {_md(display_path(r.path))} | {_md(display_path(r.spec)) if r.spec else '-'} "
                   f"| {_md(r.title)} | {'holds' if r.holds else '**broken**'} |")
    for r in results:
        if not r.findings:
            continue
        out += ["", f"### {_md(r.robot)} ({_md(display_path(r.path))})", "",
                "| rule | where | finding |", "|---|---|---|"]
        for f in r.findings:
            out.append(f"| {f.rule.id} {f.rule.name} | {_md(_where(r, f)) or '-'} | {_md(f.message)} |")
    if errors:
        out += ["", "### Could not be checked", ""] + [f"- `{robot}`: {_md(m)}" for robot, m in errors]
    return "\n".join(out) + "\n"


def write_step_summary(results: list[CheckResult], errors: list[InputError]) -> Path | None:
    """Append :func:`step_summary` to ``$GITHUB_STEP_SUMMARY`` when running in GitHub Actions."""
    target = os.environ.get("GITHUB_STEP_SUMMARY")
    if os.environ.get("GITHUB_ACTIONS") != "true" or not target:
        return None
    with open(target, "a", encoding="utf-8") as handle:
        handle.write(step_summary(results, errors))
    return Path(target)


# --- SARIF -----------------------------------------------------------------------------------


def _sarif_level(level: str) -> str:
    return "error" if level == "error" else "note"


def to_sarif(results: list[CheckResult], errors: list[InputError]) -> str:
    """SARIF 2.1.0 for code scanning; rule ids MORPHOID001... are stable across versions."""
    from morphoid.check.gate import RULES

    index = {rule.id: k for k, rule in enumerate(RULES)}
    rules = [{"id": rule.id, "name": rule.name, "shortDescription": {"text": rule.summary},
              "fullDescription": {"text": rule.summary},
              "defaultConfiguration": {"level": _sarif_level(rule.level)},
              "help": {"text": f"{rule.summary} If the change is intended, regenerate the spec "
                               "with `morphoid identify ROBOT -o SPEC.yaml`."}}
             for rule in RULES]
    sarif_results = []
    for r in results:
        uri = display_path(r.path)
        for f in r.findings:
            location = {"artifactLocation": {"uri": uri}}
            line = r.line_of(f)
            if line is not None:
                location["region"] = {"startLine": line}
            identity = "|".join((r.robot, f.rule.id, f.element, *(f.target or ())))
            sarif_results.append({
                "ruleId": f.rule.id, "ruleIndex": index[f.rule.id], "level": _sarif_level(f.level),
                "message": {"text": f.message},
                "locations": [{"physicalLocation": location}],
                "partialFingerprints": {"morphoidFinding/v1": hashlib.sha256(identity.encode()).hexdigest()},
                "properties": {"robot": r.robot, "element": f.element, "links": list(f.links),
                               "joints": list(f.joints)},
            })
    notifications = [{"level": "error", "message": {"text": f"{robot}: {message}"}}
                     for robot, message in errors]
    document = {
        "$schema": SARIF_SCHEMA, "version": "2.1.0",
        "runs": [{
            "tool": {"driver": {"name": "morphoid", "version": VERSION,
                                "semanticVersion": VERSION, "rules": rules}},
            "invocations": [{"executionSuccessful": not errors,
                             "toolExecutionNotifications": notifications}],
            "results": sarif_results,
        }],
    }
    return json.dumps(document, indent=2) + "\n"


# --- JUnit -----------------------------------------------------------------------------------


def to_junit(results: list[CheckResult], errors: list[InputError]) -> str:
    """JUnit XML: one suite per description, one case per recorded element plus the group."""
    from xml.etree import ElementTree as ET

    suites = ET.Element("testsuites", name="morphoid check")
    total = failures = n_errors = 0
    for r in results:
        suite = ET.SubElement(suites, "testsuite", name=f"{r.robot} ({display_path(r.path)})")
        cases = [("group", [f for f in r.findings if not f.element])]
        cases += [(e.name, [f for f in r.findings if f.element == e.name]) for e in r.elements]
        n_failed = 0
        for name, found in cases:
            case = ET.SubElement(suite, "testcase", name=name, classname=f"morphoid.check.gate.{r.robot}",
                                 file=display_path(r.path))
            failed = [f for f in found if f.level == "error"]
            if failed:
                n_failed += 1
                failure = ET.SubElement(case, "failure", message=failed[0].message,
                                        type=failed[0].rule.id)
                failure.text = "\n".join(f"{f.rule.id} {f.rule.name} {_where(r, f)}: {f.message}"
                                         for f in failed)
            notes = [f for f in found if f.level != "error"]
            if notes:
                ET.SubElement(case, "system-out").text = "\n".join(f.message for f in notes)
        suite.set("tests", str(len(cases)))
        suite.set("failures", str(n_failed))
        suite.set("errors", "0")
        total += len(cases)
        failures += n_failed
    if errors:
        suite = ET.SubElement(suites, "testsuite", name="inputs", tests=str(len(errors)),
                              failures="0", errors=str(len(errors)))
        for robot, message in errors:
            case = ET.SubElement(suite, "testcase", name=robot, classname="morphoid.check.gate.inputs")
            ET.SubElement(case, "error", message=message, type="MorphoidError").text = message
        total += len(errors)
        n_errors = len(errors)
    suites.set("tests", str(total))
    suites.set("failures", str(failures))
    suites.set("errors", str(n_errors))
    ET.indent(suites)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(suites, encoding="unicode") + "\n"


# --- registry --------------------------------------------------------------------------------
Reporter = Callable[[list["CheckResult"], list[InputError]], str]
REPORTERS: dict[str, Reporter] = {
    "text": to_text,
    "json": to_json,
    "github": github_annotations,
    "sarif": to_sarif,
    "junit": to_junit,
}
"""Every output format of the check by name, in the order ``--format`` lists them."""


def render(fmt: str, results: list[CheckResult], errors: list[InputError] = ()) -> str:
    """The report in format ``fmt`` (a key of REPORTERS); UsageError naming the formats if unknown."""
    if fmt not in REPORTERS:
        raise UsageError(f"unknown check format {fmt!r}; formats: {', '.join(REPORTERS)}")
    return REPORTERS[fmt](list(results), list(errors))
