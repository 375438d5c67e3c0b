"""What a person sees: a live progress line on stderr and a summary table at the end on stdout."""

from __future__ import annotations

import textwrap
from pathlib import Path
from typing import TextIO

from conformance.engine import Case, CaseResult, Outcome, RunRecord
from conformance.engine._wording import printable

_WIDTH = 110


class ConsoleProgress:
    """``[12/240] CMD-SetJointVel passed`` per case; on a terminal the line is rewritten in place."""

    def __init__(self, stream: TextIO) -> None:
        self.stream = stream
        self.live = bool(getattr(stream, "isatty", lambda: False)())

    def run_started(self, run: RunRecord) -> None:
        pass

    def case_started(self, run: RunRecord, case: Case, index: int) -> None:
        if self.live:
            self._line(f"[{index}/{len(run.cases)}] {case.id} …", final=False)

    def case_finished(self, run: RunRecord, result: CaseResult, index: int) -> None:
        line = f"[{index}/{len(run.cases)}] {result.case_id} {result.outcome.value}"
        if result.outcome in (Outcome.SKIPPED, Outcome.ERROR, Outcome.BLOCKED) and result.reason:
            line += f" ({result.reason})"
        keep = result.outcome in (Outcome.DEVIATION, Outcome.ERROR) or not self.live
        self._line(line, final=keep)

    def run_finished(self, run: RunRecord) -> None:
        if self.live:
            self.stream.write("\r\x1b[K")
            self.stream.flush()

    def _line(self, text: str, *, final: bool) -> None:
        text = printable(text)
        if self.live:
            self.stream.write("\r\x1b[K" + text[:_WIDTH] + ("\n" if final else ""))
        else:
            self.stream.write(text + "\n")
        self.stream.flush()


def _row(cells: list[str], widths: list[int]) -> str:
    return "  ".join(cell.ljust(width) for cell, width in zip(cells, widths, strict=True)).rstrip()


def summary_text(record: RunRecord, report_dir: Path | None = None) -> str:
    """Outcome counts, then every deviation with requirement, section, expected and observed."""
    counts = record.counts()
    lines = [""]
    target = "the bundled emulator" if record.target.emulated else record.target.host
    lines.append(
        f"meca-conformance: {len(record.results)} cases against {target} in {record.duration_s:.1f} s"
    )
    if record.target.banner:
        lines.append(f"banner: {printable(record.target.banner)}")
    for warning in record.target.warnings:
        lines.append(f"warning: {printable(warning)}")
    widths = [20, 6]
    lines.append(_row(["outcome", "cases"], widths))
    lines.append(_row(["-" * 20, "-" * 6], widths))
    for outcome in Outcome:
        lines.append(_row([outcome.value, str(counts[outcome])], widths))
    deviating = [r for r in record.results if r.deviations and r.outcome is not Outcome.ERROR]
    if deviating:
        lines.append("")
        lines.append("deviations:")
        widths = [30, 28, _WIDTH - 30 - 28 - 4]
        lines.append(_row(["case", "requirement", "section"], widths))
        lines.append(_row(["-" * w for w in widths], widths))
        for result in deviating:
            for deviation, known in zip(result.deviations, result.expected, strict=True):
                requirement = deviation.requirement + (" (expected)" if known else "")
                if deviation.count > 1:
                    requirement += f" ×{deviation.count}"
                lines.append(_row([result.case_id, requirement, deviation.section], widths))
                for label, text in (
                    ("expected", deviation.expected),
                    ("observed", deviation.observed),
                    ("why", deviation.message),
                ):
                    wrapped = textwrap.wrap(f"{label}: {text}", _WIDTH - 4, subsequent_indent="    ")
                    lines.extend(f"    {line}" for line in wrapped)
    blocked = [r for r in record.results if r.outcome is Outcome.BLOCKED]
    if blocked:
        by_reason: dict[str, int] = {}
        for result in blocked:
            by_reason[result.reason] = by_reason.get(result.reason, 0) + 1
        lines.append("")
        lines.append(f"blocked ({len(blocked)}; a deviation above kept them from their set-up):")
        for reason, count in sorted(by_reason.items(), key=lambda item: -item[1]):
            lines.append(f"  {count:4d} × {reason}"[:_WIDTH])
    errors = [r for r in record.results if r.outcome is Outcome.ERROR]
    if errors:
        lines.append("")
        lines.append(f"errors ({len(errors)}; the suite or the link failed, not the endpoint):")
        for result in errors[:20]:
            lines.append(f"  {result.case_id}: {result.reason}"[:_WIDTH])
        if len(errors) > 20:
            lines.append(f"  … and {len(errors) - 20} more (see report.json)")
    stale = record.stale_baseline()
    if stale:
        allowed = "allowed by --allow-stale" if record.allow_stale else "the run fails on them: exit 1"
        lines.append("")
        lines.append(f"stale baseline entries ({len(stale)}; they no longer deviate, {allowed}):")
        for entry in stale:
            lines.append(f"  {entry.case} / {entry.requirement}: {entry.reason}"[:_WIDTH])
    if record.error:
        lines.append("")
        lines.append(f"run error: {record.error}")
    if report_dir is not None:
        lines.append("")
        lines.append(f"report: {report_dir}/report.json, report.html, junit.xml, capture.pcap")
    return printable("\n".join(lines)) + "\n"


def print_summary(record: RunRecord, stream: TextIO, report_dir: Path | None = None) -> None:
    stream.write(summary_text(record, report_dir))
    stream.flush()
