"""``meca-conformance baseline update REPORT [--from OLD] [--output FILE] [--reason TEXT]``.

Writes a baseline (format: :mod:`conformance.engine._baseline`) accepting every deviation of REPORT. An
entry of OLD that still applies keeps its reason, link and firmware range (and its wildcards); one that
REPORT judged without its deviation is stale and dropped; one REPORT cannot judge (its case did not
reach a verdict, or its firmware range excludes REPORT's firmware) is kept as it is.
"""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TextIO

from conformance.engine._baseline import (
    ANY,
    BASELINE_SCHEMA_ID,
    Baseline,
    BaselineEntry,
    BaselineError,
    load_baseline,
)
from conformance.reporting._read import ReportFileError, load_report

PROG = "meca-conformance"
#: Outcomes of report.json that are a verdict on the endpoint.
VERDICTS = frozenset({"passed", "deviation", "expected-deviation", "informational"})


@dataclass
class BaselineUpdate:
    """The new entries and what happened to the old ones."""

    entries: list[BaselineEntry] = field(default_factory=list)
    kept: list[BaselineEntry] = field(default_factory=list)  # still deviate: reason kept
    added: list[BaselineEntry] = field(default_factory=list)  # new in the report
    stale: list[BaselineEntry] = field(default_factory=list)  # no longer deviate: dropped
    not_judged: list[BaselineEntry] = field(default_factory=list)  # kept untouched

    def document(self) -> dict[str, Any]:
        return {"schema": BASELINE_SCHEMA_ID, "entries": [entry.as_json() for entry in self.entries]}


def found_deviations(report: dict[str, Any]) -> list[tuple[str, str]]:
    """(case, requirement) of every deviation of the report, expected ones included, in report order."""
    found: list[tuple[str, str]] = []
    for case in report.get("cases", []):
        if case.get("outcome") not in ("deviation", "expected-deviation"):
            continue
        for deviation in case.get("deviations") or []:
            pair = (str(case["id"]), str(deviation["requirement"]))
            if pair not in found:
                found.append(pair)
    return found


def update_baseline(report: dict[str, Any], old: Baseline, new_reason: str) -> BaselineUpdate:
    firmware = report.get("target", {}).get("firmware")
    found = found_deviations(report)
    judged = {str(c["id"]) for c in report.get("cases", []) if c.get("outcome") in VERDICTS}
    update = BaselineUpdate()
    for entry in old.entries:
        if not entry.applies_to(firmware) or not any(entry.case in (ANY, case) for case in judged):
            update.not_judged.append(entry)
        elif any(entry.matches(case, requirement) for case, requirement in found):
            update.kept.append(entry)
        else:
            update.stale.append(entry)
    accepting = Baseline(tuple(update.kept))
    for case, requirement in found:
        if accepting.entry_for(case, requirement, firmware) is None:
            update.added.append(BaselineEntry(case, requirement, new_reason))
    update.entries = [e for e in old.entries if e in update.kept or e in update.not_judged] + update.added
    return update


def update_main(args: argparse.Namespace, out: TextIO | None = None, err: TextIO | None = None) -> int:
    stdout = out if out is not None else sys.stdout
    stderr = err if err is not None else sys.stderr
    try:
        report = load_report(Path(args.report))
        old = load_baseline(Path(args.from_baseline)) if args.from_baseline is not None else Baseline()
    except (ReportFileError, BaselineError) as error:
        stderr.write(f"{PROG}: error: {error}\n")
        return 2
    firmware = report.get("target", {}).get("firmware") or "unknown firmware"
    reason = args.reason or f"new in {args.report} ({firmware}); not reviewed yet"
    update = update_baseline(report, old, reason)
    text = json.dumps(update.document(), indent=2, ensure_ascii=False) + "\n"
    output = args.output if args.output is not None else args.from_baseline
    if output is None:
        stdout.write(text)
    else:
        try:
            Path(output).write_text(text, encoding="utf-8")
        except OSError as error:
            stderr.write(f"{PROG}: error: cannot write {output}: {error.strerror or error}\n")
            return 2
    stderr.write(
        f"{PROG}: baseline: {len(update.entries)} entries ({len(update.kept)} kept with their reasons, "
        f"{len(update.added)} new, {len(update.not_judged)} not judged by this report kept as they are); "
        f"{len(update.stale)} stale dropped" + (f", written to {output}" if output is not None else "") + "\n"
    )
    for entry in update.stale:
        stderr.write(f"  stale: {entry.case} / {entry.requirement}: {entry.reason}\n")
    return 0
