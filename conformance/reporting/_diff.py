"""``meca-conformance diff OLD NEW [--json]``: what changed between two report.json (a firmware release
against the last one). Exit 1 on a regression, 0 otherwise, 2 for a file that is not a report.

A deviation is identified by (case, requirement). A *regression* is a new deviation (unexpected in NEW,
absent from OLD), a case newly ``error`` or newly ``blocked``; fixed deviations, new skips and coverage
changes are reported without failing (a narrower ``--select`` changes them too).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any, TextIO

from conformance.reporting._read import ReportFileError, load_report

PROG = "meca-conformance"
VERDICTS = frozenset({"passed", "deviation", "expected-deviation", "informational"})
_COVERAGE = (("requirements", "exercised"), ("commands", "exercised"), ("codes", "observed"),
             ("sequences", "exercised"))  # fmt: skip


def _deviations(report: dict[str, Any]) -> dict[tuple[str, str], dict[str, Any]]:
    found: dict[tuple[str, str], dict[str, Any]] = {}
    for case in report.get("cases", []):
        for deviation in case.get("deviations") or []:
            key = (str(case["id"]), str(deviation["requirement"]))
            found.setdefault(key, deviation | {"case": key[0]})
    return found


def _outcomes(report: dict[str, Any]) -> dict[str, dict[str, Any]]:
    return {str(case["id"]): case for case in report.get("cases", [])}


def requirement_status(report: dict[str, Any]) -> dict[str, str]:
    """Per requirement: ``deviates`` (an unexpected deviation), ``accepted`` (only baseline ones),
    ``conforms`` (exercised without deviation) or ``not exercised``."""
    status: dict[str, str] = {}
    requirements = report.get("coverage", {}).get("requirements", {})
    for requirement in requirements.get("exercised_ids", []):
        status[str(requirement)] = "conforms"
    for requirement in requirements.get("not_exercised_ids", []):
        status.setdefault(str(requirement), "not exercised")
    for deviation in _deviations(report).values():
        requirement = str(deviation["requirement"])
        if not deviation.get("expected_deviation"):
            status[requirement] = "deviates"
        elif status.get(requirement) != "deviates":
            status[requirement] = "accepted"
    return status


def _finding(deviation: dict[str, Any]) -> dict[str, Any]:
    return {
        key: deviation.get(key)
        for key in ("case", "requirement", "section", "expected", "observed", "message")
    }


def diff_reports(old: dict[str, Any], new: dict[str, Any]) -> dict[str, Any]:
    """The comparison document (what ``--json`` prints)."""
    old_deviations, new_deviations = _deviations(old), _deviations(new)
    old_cases, new_cases = _outcomes(old), _outcomes(new)
    appeared = [
        _finding(d)
        for key, d in new_deviations.items()
        if key not in old_deviations and not d.get("expected_deviation")
    ]
    fixed = [
        _finding(d)
        for key, d in old_deviations.items()
        if key not in new_deviations and new_cases.get(key[0], {}).get("outcome") in VERDICTS
    ]

    def newly(outcome: str) -> list[dict[str, Any]]:
        return [
            {"case": case_id, "reason": case.get("reason"), "old": old_cases.get(case_id, {}).get("outcome")}
            for case_id, case in new_cases.items()
            if case.get("outcome") == outcome and old_cases.get(case_id, {}).get("outcome") != outcome
        ]

    changes = [
        {"case": case_id, "old": old_cases[case_id].get("outcome"), "new": case.get("outcome")}
        for case_id, case in new_cases.items()
        if case_id in old_cases and old_cases[case_id].get("outcome") != case.get("outcome")
    ]
    coverage: dict[str, Any] = {}
    for key, seen in _COVERAGE:
        before = old.get("coverage", {}).get(key, {}).get(seen, 0)
        after = new.get("coverage", {}).get(key, {}).get(seen, 0)
        coverage[key] = {"old": before, "new": after, "change": after - before}
    old_ids = set(old.get("coverage", {}).get("requirements", {}).get("exercised_ids", []))
    new_ids = set(new.get("coverage", {}).get("requirements", {}).get("exercised_ids", []))
    coverage["requirements"]["newly_exercised"] = sorted(new_ids - old_ids)
    coverage["requirements"]["no_longer_exercised"] = sorted(old_ids - new_ids)
    old_status, new_status = requirement_status(old), requirement_status(new)
    by_requirement = [
        {"requirement": r, "old": old_status.get(r, "absent"), "new": new_status.get(r, "absent")}
        for r in sorted(set(old_status) | set(new_status))
        if old_status.get(r, "absent") != new_status.get(r, "absent")
    ]
    document: dict[str, Any] = {
        "old": {
            "firmware": old.get("target", {}).get("firmware"),
            "started_at": old["suite"].get("started_at"),
        },
        "new": {
            "firmware": new.get("target", {}).get("firmware"),
            "started_at": new["suite"].get("started_at"),
        },
        "new_deviations": appeared,
        "fixed_deviations": fixed,
        "new_errors": newly("error"),
        "new_blocked": newly("blocked"),
        "new_skips": newly("skipped"),
        "outcome_changes": changes,
        "cases_only_in_old": sorted(set(old_cases) - set(new_cases)),
        "cases_only_in_new": sorted(set(new_cases) - set(old_cases)),
        "coverage": coverage,
        "by_requirement": by_requirement,
    }
    regressions = len(appeared) + len(document["new_errors"]) + len(document["new_blocked"])
    document["regressions"] = regressions
    document["regression"] = regressions > 0
    return document


#: A list of ids longer than this is cut in the text output (``--json`` has them all).
TEXT_LIST_LIMIT = 20


def _some(ids: list[str]) -> str:
    shown = ", ".join(ids[:TEXT_LIST_LIMIT])
    return (
        shown if len(ids) <= TEXT_LIST_LIMIT else f"{shown} … and {len(ids) - TEXT_LIST_LIMIT} more (--json)"
    )


def diff_text(document: dict[str, Any], old_name: str, new_name: str) -> str:
    lines = [
        f"meca-conformance diff: {old_name} ({document['old']['firmware'] or 'firmware unknown'}) → "
        f"{new_name} ({document['new']['firmware'] or 'firmware unknown'})"
    ]

    def findings(title: str, items: list[dict[str, Any]]) -> None:
        lines.append(f"{title}: {len(items)}")
        for item in items:
            lines.append(f"  {item['case']} / {item['requirement']} ({item.get('section') or ''})")
            lines.append(f"      observed: {item.get('observed')}")

    def cases(title: str, items: list[dict[str, Any]]) -> None:
        lines.append(f"{title}: {len(items)}")
        lines.extend(f"  {item['case']} (was {item['old'] or 'absent'}): {item['reason']}" for item in items)

    findings("new deviations", document["new_deviations"])
    findings("fixed deviations", document["fixed_deviations"])
    cases("new errors", document["new_errors"])
    cases("new blocked", document["new_blocked"])
    cases("new skips", document["new_skips"])
    coverage = document["coverage"]
    lines.append(
        "coverage: "
        + ", ".join(f"{key} {coverage[key]['old']} → {coverage[key]['new']}" for key, _seen in _COVERAGE)
    )
    for label, key in (
        ("newly exercised", "newly_exercised"),
        ("no longer exercised", "no_longer_exercised"),
    ):
        if coverage["requirements"][key]:
            lines.append(f"  {label}: {_some(coverage['requirements'][key])}")
    # By requirement, the text shows what changed in deviation (coverage changes are listed above).
    judged = [c for c in document["by_requirement"] if {c["old"], c["new"]} & {"deviates", "accepted"}]
    if judged:
        lines.append(f"requirements whose deviation status changed: {len(judged)}")
        lines.extend(f"  {c['requirement']}: {c['old']} → {c['new']}" for c in judged)
    verdict = f"REGRESSION ({document['regressions']})" if document["regression"] else "no regression"
    lines.append(verdict)
    return "\n".join(lines) + "\n"


def diff_main(args: argparse.Namespace, out: TextIO | None = None, err: TextIO | None = None) -> int:
    stdout = out if out is not None else sys.stdout
    stderr = err if err is not None else sys.stderr
    try:
        old, new = load_report(Path(args.old)), load_report(Path(args.new))
    except ReportFileError as error:
        stderr.write(f"{PROG}: error: {error}\n")
        return 2
    document = diff_reports(old, new)
    if args.json:
        stdout.write(json.dumps(document, indent=2, ensure_ascii=False) + "\n")
    else:
        from conformance.engine._wording import printable

        stdout.write(printable(diff_text(document, str(args.old), str(args.new))))
    return 1 if document["regression"] else 0
