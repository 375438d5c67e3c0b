"""junit.xml for CI: one testcase per case.

deviation → ``<failure>``, error → ``<error>``, skipped → ``<skipped>``; expected deviations and
informational outcomes pass, with what was observed in ``<system-out>`` (an expected deviation is known,
an informational one is where the sources leave the behaviour open: neither may fail a build).
"""

from __future__ import annotations

import xml.etree.ElementTree as ElementTree
from pathlib import Path

from conformance.engine import CaseResult, Outcome, RunRecord
from conformance.reporting._json import _write_atomically


def _deviation_lines(result: CaseResult) -> list[str]:
    lines = []
    for deviation, known in zip(result.deviations, result.expected, strict=True):
        prefix = "expected deviation" if known else "deviation"
        lines.append(
            f"{prefix} of {deviation.requirement} ({deviation.section}): {deviation.message}\n"
            f"  expected: {deviation.expected}\n  observed: {deviation.observed}"
        )
    return lines


def _note_lines(result: CaseResult) -> list[str]:
    return [
        f"note on {n.requirement} ({n.section}): {n.message}\n  observed: {n.observed}" for n in result.notes
    ]


def _classname(result: CaseResult) -> str:
    prefix = result.case_id.split("-", 1)[0].lower() if "-" in result.case_id else "case"
    return f"conformance.{prefix}"


def build_junit(record: RunRecord) -> ElementTree.ElementTree[ElementTree.Element]:
    counts = record.counts()
    # A run refused before any case (specs that do not load, …) is one errored test, so that a CI job
    # reading junit.xml fails on it instead of seeing an empty, green suite.
    refused = record.error is not None and not record.results
    suites = ElementTree.Element("testsuites", name="meca-conformance")
    suite = ElementTree.SubElement(
        suites,
        "testsuite",
        name="meca-conformance",
        tests=str(len(record.results) + refused),
        failures=str(counts[Outcome.DEVIATION]),
        errors=str(counts[Outcome.ERROR] + refused),
        skipped=str(counts[Outcome.SKIPPED] + counts[Outcome.BLOCKED]),
        time=f"{record.duration_s:.3f}",
        timestamp=record.started_at.isoformat(timespec="seconds"),
        hostname=record.target.host,
    )
    properties = ElementTree.SubElement(suite, "properties")
    for name, value in (
        ("profile", record.options.profile.value),
        ("seed", str(record.options.seed)),
        ("emulated", str(record.target.emulated).lower()),
        ("banner", record.target.banner or ""),
    ):
        ElementTree.SubElement(properties, "property", name=name, value=value)
    for result in record.results:
        case = ElementTree.SubElement(
            suite,
            "testcase",
            classname=_classname(result),
            name=result.case_id,
            time=f"{result.duration_s:.3f}",
        )
        text = "\n".join([result.title, *_deviation_lines(result), *_note_lines(result)])
        if result.outcome is Outcome.DEVIATION:
            failure = ElementTree.SubElement(
                case, "failure", type="deviation", message=_first_unexpected(result)
            )
            failure.text = text
        elif result.outcome is Outcome.ERROR:
            error = ElementTree.SubElement(case, "error", type="error", message=result.reason)
            error.text = "\n".join(part for part in (result.reason, result.detail) if part)
        elif result.outcome is Outcome.SKIPPED:
            ElementTree.SubElement(case, "skipped", message=result.reason)
        elif result.outcome is Outcome.BLOCKED:
            # Neither a pass nor an error: the deviation that blocks it fails its own test case.
            ElementTree.SubElement(case, "skipped", type="blocked", message=result.reason)
        elif result.outcome in (Outcome.INFORMATIONAL, Outcome.EXPECTED_DEVIATION):
            ElementTree.SubElement(case, "system-out").text = f"{result.outcome.value}\n{text}"
    if record.error is not None:
        if refused:
            run = ElementTree.SubElement(
                suite, "testcase", classname="meca-conformance", name="run", time="0.000"
            )
            ElementTree.SubElement(run, "error", type="error", message=record.error).text = record.error
        ElementTree.SubElement(suite, "system-err").text = record.error
    ElementTree.indent(suites)
    return ElementTree.ElementTree(suites)


def _first_unexpected(result: CaseResult) -> str:
    unexpected = result.unexpected_deviations
    if not unexpected:
        return "deviation"
    first = unexpected[0]
    more = f" (+{len(unexpected) - 1} more)" if len(unexpected) > 1 else ""
    return f"{first.requirement}: {first.message}{more}"


def write_junit(record: RunRecord, path: Path) -> None:
    tree = build_junit(record)
    text = ElementTree.tostring(tree.getroot(), encoding="unicode", xml_declaration=True)
    _write_atomically(path, text + "\n")
