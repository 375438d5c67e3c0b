"""report.json (interfaces.md, "Report directory"), validated against ``report.schema.json``."""

from __future__ import annotations

import json
import os
import threading
from functools import cache
from importlib import resources
from pathlib import Path
from typing import Any

from conformance import __version__
from conformance.engine import CaseResult, Outcome, RunRecord
from conformance.reporting._coverage import WireTally, coverage
from conformance.reporting._evidence import CaseEvidence, MonitoringTally
from conformance.reporting._html import render_html
from conformance.reporting._qualification import qualification
from conformance.transcripts._record import transcript_file_name

REPORT_SCHEMA_ID = "meca-conformance/report/1"
REPORT_HTML = "report.html"

#: summary key for each outcome (interfaces.md names the first six; informational is an extension).
SUMMARY_KEYS: dict[Outcome, str] = {
    Outcome.PASSED: "passed",
    Outcome.DEVIATION: "deviations",
    Outcome.EXPECTED_DEVIATION: "expected_deviations",
    Outcome.SKIPPED: "skipped",
    Outcome.ERROR: "errors",
    Outcome.INFORMATIONAL: "informational",
    Outcome.BLOCKED: "blocked",
}


@cache
def report_schema() -> dict[str, Any]:
    """The JSON Schema of report.json (shipped as ``conformance/reporting/report.schema.json``)."""
    text = resources.files("conformance.reporting").joinpath("report.schema.json").read_text(encoding="utf-8")
    schema: dict[str, Any] = json.loads(text)
    return schema


class Evidence:
    """What report.json keeps of the transcript for report.html, read once (see ``_evidence``)."""

    def __init__(self) -> None:
        self.monitoring = MonitoringTally()
        self.cases = CaseEvidence()


def _case_entry(result: CaseResult, evidence: dict[str, Any]) -> dict[str, Any]:
    return evidence | {
        "id": result.case_id,
        "title": result.title,
        "requirements": list(result.requirements),
        "section": result.section,
        "outcome": result.outcome.value,
        "duration_s": round(result.duration_s, 6),
        "deviations": [
            {
                "requirement": deviation.requirement,
                "section": deviation.section,
                "expected": deviation.expected,
                "observed": deviation.observed,
                "message": deviation.message,
                "expected_deviation": known,
                "count": deviation.count,
                "last_observed": deviation.last_observed or None,
            }
            for deviation, known in zip(result.deviations, result.expected, strict=True)
        ],
        "notes": [
            {
                "requirement": n.requirement,
                "section": n.section,
                "observed": n.observed,
                "message": n.message,
                "count": n.count,
                "last_observed": n.last_observed or None,
            }
            for n in result.notes
        ],
        "reason": result.reason or None,
        "detail": result.detail or None,
        "markers": sorted(result.markers),
        "transcript": {"first": result.transcript_span[0], "end": result.transcript_span[1]},
        # Written by ReportWriter for every deviation or error (docs/transcripts.md, failing cases).
        "transcript_file": transcript_file_name(result.case_id)
        if result.outcome in (Outcome.DEVIATION, Outcome.ERROR)
        else None,
    }


def _baseline_entry(record: RunRecord) -> dict[str, Any] | None:
    """The baseline the run used (``suite.baseline`` is its path), with the entries found stale."""
    if record.baseline is None:
        return None
    accepted = sum(sum(r.expected) for r in record.results)
    return {
        "path": record.baseline,
        "entries": len(record.known_deviations.entries),
        "accepted_findings": accepted,
        "stale": [entry.as_json() for entry in record.stale_baseline()],
        "allow_stale": record.allow_stale,
    }


def _spec_version(specs: object) -> str | None:
    version = getattr(specs, "version", None)
    return None if version is None else str(version)


def build_report(
    record: RunRecord, tally: WireTally | None = None, evidence: Evidence | None = None
) -> dict[str, Any]:
    """The report.json document of ``record`` (complete or not: a run that died still has one)."""
    evidence = evidence if evidence is not None else Evidence()
    evidence.monitoring.update(record.recorder.entries)
    counts = record.counts()
    summary: dict[str, int] = {"cases": len(record.results)}
    summary.update({SUMMARY_KEYS[outcome]: counts[outcome] for outcome in Outcome})
    summary["selected"] = len(record.cases)
    summary["unexpected_deviation_findings"] = sum(len(r.unexpected_deviations) for r in record.results)
    target = record.target
    options = record.options
    cases = [_case_entry(result, evidence.cases.of(record, result)) for result in record.results]
    covered = coverage(record, tally)
    return {
        "schema": REPORT_SCHEMA_ID,
        "suite": {
            "version": __version__,
            "spec_version": _spec_version(record.specs),
            "profile": options.profile.value,
            "seed": options.seed,
            "started_at": record.started_at.isoformat(timespec="seconds").replace("+00:00", "Z"),
            "duration_s": round(record.duration_s, 3),
            "allow_motion": options.allow_motion,
            "velocity_percent": options.velocity_percent,
            "examples": options.examples,
            "select": record.select,
            "baseline": record.baseline,
            "complete": record.complete,
            "interrupted": record.interrupted,
            "interrupted_by": record.interrupted_by,
            "exit_code": record.exit_code(),
            "bound_s": options.run_bound_s,
        },
        "target": {
            "host": target.host,
            "control_port": target.control_port,
            "monitor_port": target.monitor_port,
            "stimulus_port": target.stimulus_port,
            "banner": target.banner,
            "firmware": target.firmware,
            "emulated": target.emulated,
            "warnings": list(target.warnings),
        },
        "summary": summary,
        "cases": cases,
        "coverage": covered,
        "qualification": qualification(record, cases, covered),
        "monitoring": evidence.monitoring.summary(record.started_at.timestamp()),
        "baseline": _baseline_entry(record),
        "error": record.error,
    }


def write_report_json(
    record: RunRecord, path: Path, tally: WireTally | None = None, evidence: Evidence | None = None
) -> dict[str, Any]:
    """Write report.json atomically (a reader never sees half a file), and report.html next to it,
    built from the same document (so that every writer of report.json, analyze's too, leaves the
    page); return the document."""
    document = build_report(record, tally, evidence)
    _write_atomically(path, json.dumps(document, indent=2, ensure_ascii=False) + "\n")
    write_report_html(document, path.with_name(REPORT_HTML))
    return document


def write_report_html(document: dict[str, Any], path: Path) -> None:
    """report.html of ``document``, written atomically."""
    _write_atomically(path, render_html(document))


def temporary_sibling(path: Path) -> Path:
    """A file next to ``path`` to write first and then rename over it (created with the umask's mode)."""
    return path.with_name(f".{path.name}.{os.getpid()}.{threading.get_ident()}.tmp")


def _write_atomically(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    temporary = temporary_sibling(path)
    try:
        temporary.write_text(text, encoding="utf-8")
        os.replace(temporary, path)
    except BaseException:
        temporary.unlink(missing_ok=True)
        raise
