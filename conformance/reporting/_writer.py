"""Writes the report directory: report.json, report.html and junit.xml after every case, capture.pcap
at the end.

Writing after every case means that a run the endpoint kills, or a person stops, still leaves a report
of everything done so far; the final write (in a ``finally``) completes it.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

from conformance.engine import Case, CaseResult, Outcome, RunRecord, motion_command_names
from conformance.engine._channels import describe_error
from conformance.reporting._coverage import WireTally
from conformance.reporting._json import Evidence, write_report_json
from conformance.reporting._junit import write_junit
from conformance.reporting._pcap import write_pcap

REPORT_JSON = "report.json"
JUNIT_XML = "junit.xml"
CAPTURE_PCAP = "capture.pcap"


#: The outcomes that leave a transcript of the case in the report directory.
FAILED_OUTCOMES = frozenset({Outcome.DEVIATION, Outcome.ERROR})

#: Between two incremental writes at least this long passes (the final write is never skipped).
REWRITE_INTERVAL_S = 1.0


class ReportWriter:
    """A run listener that keeps ``report_dir`` up to date."""

    def __init__(self, report_dir: Path) -> None:
        self.report_dir = report_dir
        self._tally = WireTally()
        self._evidence = Evidence()
        self._last_write: float | None = None
        self._transcripts_written: set[str] = set()

    @property
    def report_path(self) -> Path:
        return self.report_dir / REPORT_JSON

    def run_started(self, run: RunRecord) -> None:
        self.write(run, final=False)
        self._last_write = None  # the first case's result is written at once

    def case_started(self, run: RunRecord, case: Case, index: int) -> None:
        pass

    def case_finished(self, run: RunRecord, result: CaseResult, index: int) -> None:
        if self._last_write is None or time.monotonic() - self._last_write >= REWRITE_INTERVAL_S:
            self.write(run, final=False)

    def run_finished(self, run: RunRecord) -> None:
        pass

    def write(self, run: RunRecord, *, final: bool) -> None:
        self._last_write = time.monotonic()
        self.write_transcripts(run)
        write_report_json(run, self.report_dir / REPORT_JSON, self._tally, self._evidence)
        write_junit(run, self.report_dir / JUNIT_XML)
        if final:
            try:
                write_pcap(tuple(run.recorder.entries), self.report_dir / CAPTURE_PCAP)
            except ImportError as error:  # scapy missing: the report must still be complete otherwise
                sys.stderr.write(f"meca-conformance: capture.pcap not written: {describe_error(error)}\n")

    def write_transcripts(self, run: RunRecord) -> None:
        """``transcripts/<case-id>.yaml`` for every case whose outcome is deviation or error, once: what
        the case sent and received, replayable by ``meca-conformance replay`` (docs/transcripts.md)."""
        from conformance.transcripts import dump_transcript
        from conformance.transcripts._record import failing_case_transcript, transcript_file_name

        motion_commands: frozenset[str] = frozenset()
        periodic_codes: frozenset[int] = frozenset()
        for result in run.results:
            if result.outcome not in FAILED_OUTCOMES or result.case_id in self._transcripts_written:
                continue
            self._transcripts_written.add(result.case_id)
            if not motion_commands and run.specs is not None:
                # A run's specs may be a partial stand-in (tests): what it lacks is not guarded.
                commands = getattr(run.specs, "commands", {})
                codes = getattr(run.specs, "codes", {})
                motion_commands = motion_command_names(
                    c for c in commands.values() if hasattr(c, "category") and hasattr(c, "execution")
                )
                periodic_codes = frozenset(code for code, spec in codes.items() if getattr(spec, "prd", None))
            first, end = result.transcript_span
            document = failing_case_transcript(
                result.case_id,
                result.title,
                result.requirements,
                result.section,
                tuple(run.recorder.entries[first:end]),
                result.deviations,
                result.reason,
                motion_commands=motion_commands,
                periodic_codes=periodic_codes,
            )
            path = self.report_dir / transcript_file_name(result.case_id)
            try:
                path.parent.mkdir(parents=True, exist_ok=True)
                path.write_text(dump_transcript(document), encoding="utf-8")
            except OSError as error:
                sys.stderr.write(
                    f"meca-conformance: transcript not written to {path}: {describe_error(error)}\n"
                )
