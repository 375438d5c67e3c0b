"""What a person sees: a live progress line on stderr and a summary table at the end on stdout."""

from __future__ import annotations

import textwrap
import threading
from pathlib import Path
from typing import TextIO

from conformance.engine import Case, CaseResult, Outcome, RunRecord
from conformance.engine._wording import printable

_WIDTH = 110


#: Outcomes that pass: on a terminal, they get no line of their own (the progress line counts them).
PASSING = frozenset({Outcome.PASSED, Outcome.INFORMATIONAL})
#: How often the progress line's elapsed time is refreshed while a case runs.
TICK_S = 1.0

QUIET, NORMAL, VERBOSE = -1, 0, 1


class ConsoleProgress:
    """What the console shows while the run goes on (stderr).

    On a terminal: one progress line rewritten in place — cases done, elapsed time, the current case —
    and a line of its own only for a case that did not pass. Not on a terminal (CI logs): one plain
    line per case. ``-q``: nothing but what did not pass; ``-v``: every case, and the findings of each
    deviation as it is found.
    """

    def __init__(self, stream: TextIO, level: int = NORMAL) -> None:
        self.stream = stream
        self.level = level
        self.live = bool(getattr(stream, "isatty", lambda: False)()) and level > QUIET
        self._lock = threading.Lock()
        self._status = ""
        self._stop = threading.Event()
        self._ticker: threading.Thread | None = None
        self._run: RunRecord | None = None
        self._current = ""
        self._done = 0

    def run_started(self, run: RunRecord) -> None:
        self._run = run
        if self.live:
            self._ticker = threading.Thread(target=self._tick, name="console-progress", daemon=True)
            self._ticker.start()

    def case_started(self, run: RunRecord, case: Case, index: int) -> None:
        self._run, self._current, self._done = run, case.id, index - 1
        if self.live:
            self._redraw()

    def case_finished(self, run: RunRecord, result: CaseResult, index: int) -> None:
        self._done = index
        passing = result.outcome in PASSING
        line = f"[{index}/{len(run.cases)}] {result.case_id} {result.outcome.value}"
        if result.outcome in (Outcome.SKIPPED, Outcome.ERROR, Outcome.BLOCKED) and result.reason:
            line += f" ({result.reason})"
        if self.level >= VERBOSE:
            for deviation, known in zip(result.deviations, result.expected, strict=True):
                line += f"\n    {deviation.requirement}{' (expected)' if known else ''}: {deviation.message}"
                line += f" | observed {deviation.observed}"
        if passing and (self.level == QUIET or (self.live and self.level == NORMAL)):
            if self.live:
                self._redraw()
            return
        self._print(line)

    def run_finished(self, run: RunRecord) -> None:
        self._stop.set()
        if self._ticker is not None:
            self._ticker.join(timeout=2 * TICK_S)
        if self.live:
            with self._lock:
                self.stream.write("\r\x1b[K")
                self.stream.flush()

    def _tick(self) -> None:
        while not self._stop.wait(TICK_S):
            self._redraw()

    def _progress(self) -> str:
        run = self._run
        total = len(run.cases) if run is not None else 0
        elapsed = run.duration_s if run is not None else 0.0
        minutes, seconds = divmod(int(elapsed), 60)
        return f"[{self._done}/{total}] {minutes:02d}:{seconds:02d} {self._current}"

    def _redraw(self) -> None:
        with self._lock:
            if self._stop.is_set():
                return
            self.stream.write("\r\x1b[K" + printable(self._progress())[:_WIDTH])
            self.stream.flush()

    def _print(self, text: str) -> None:
        text = printable(text)
        with self._lock:
            if self.live:
                # the kept line replaces the progress line, which is drawn again below it
                self.stream.write("\r\x1b[K" + text + "\n" + printable(self._progress())[:_WIDTH])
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


def short_summary(record: RunRecord, report_dir: Path | None = None) -> str:
    """The ``-q`` summary: the counts on one line, and where the report is."""
    counts = record.counts()
    shown = ", ".join(f"{counts[o]} {o.value}" for o in Outcome if counts[o] or o is Outcome.PASSED)
    lines = [f"meca-conformance: {len(record.results)} cases: {shown}; exit {record.exit_code()}"]
    stale = record.stale_baseline()
    if stale:
        lines.append(f"stale baseline entries: {len(stale)}" + (" (allowed)" if record.allow_stale else ""))
    if record.error:
        lines.append(f"run error: {record.error}")
    if report_dir is not None:
        lines.append(f"report: {report_dir}/report.html")
    return printable("\n".join(lines)) + "\n"


def print_summary(
    record: RunRecord, stream: TextIO, report_dir: Path | None = None, level: int = NORMAL
) -> None:
    stream.write(short_summary(record, report_dir) if level == QUIET else summary_text(record, report_dir))
    stream.flush()
