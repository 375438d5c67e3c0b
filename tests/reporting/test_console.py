"""The console while a run goes on: a progress line on a terminal, plain lines in CI logs, -q and -v."""

from __future__ import annotations

import io
import time
from pathlib import Path

import pytest

import conformance.reporting._console as console_module
from conformance.checks import Deviation
from conformance.engine import Case, CaseResult, Outcome, RunOptions, RunRecord, Target
from conformance.reporting._console import NORMAL, QUIET, VERBOSE, ConsoleProgress, short_summary
from conformance.transcript import Recorder


class Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def _case(case_id: str) -> Case:
    return Case(
        case_id, f"title of {case_id}", (case_id,), "3.2.1", frozenset(), frozenset(), lambda ctx: None
    )


DEVIATION = Deviation(
    requirement="CODE-2007",
    section="3.2.2",
    expected="[as, hs]",
    observed="[2007][0,<b>]",
    message="one field too many",
)


def _results() -> list[CaseResult]:
    return [
        CaseResult("A-PASS", "t", ("A",), "3.1", Outcome.PASSED, 0.1),
        CaseResult(
            "B-DEV", "t", ("B",), "3.2", Outcome.DEVIATION, 0.1, deviations=(DEVIATION,), expected=(False,)
        ),
        CaseResult("C-INFO", "t", ("C",), "3.1", Outcome.INFORMATIONAL, 0.1),
        CaseResult("D-SKIP", "t", ("D",), "3.1", Outcome.SKIPPED, 0.0, reason="needs motion"),
    ]


def _drive(stream: io.StringIO, level: int) -> str:
    results = _results()
    record = RunRecord(None, Target("127.0.0.1", 1, 2), RunOptions(), Recorder())
    record.cases = [_case(r.case_id) for r in results]
    console = ConsoleProgress(stream, level)
    console.run_started(record)
    for index, (case, result) in enumerate(zip(record.cases, results, strict=True), start=1):
        console.case_started(record, case, index)
        record.results.append(result)
        console.case_finished(record, result, index)
    console.run_finished(record)
    return stream.getvalue()


def test_on_a_terminal_one_line_is_rewritten_and_only_what_did_not_pass_gets_a_line_of_its_own() -> None:
    shown = _drive(Terminal(), NORMAL)
    kept = [line.split("\r\x1b[K")[-1] for line in shown.split("\n")[:-1]]
    assert kept == ["[2/4] B-DEV deviation", "[4/4] D-SKIP skipped (needs motion)"]
    assert "\r\x1b[K[2/4] 00:00 C-INFO" in shown  # the progress line: done, elapsed, current case
    assert shown.endswith("\r\x1b[K")  # cleared at the end, before the summary


def test_not_on_a_terminal_every_case_is_one_plain_line() -> None:
    shown = _drive(io.StringIO(), NORMAL)
    assert "\r" not in shown and "\x1b" not in shown
    assert shown.splitlines() == [
        "[1/4] A-PASS passed",
        "[2/4] B-DEV deviation",
        "[3/4] C-INFO informational",
        "[4/4] D-SKIP skipped (needs motion)",
    ]


def test_quiet_shows_only_what_did_not_pass_even_on_a_terminal() -> None:
    for stream in (io.StringIO(), Terminal()):
        assert _drive(stream, QUIET).splitlines() == [
            "[2/4] B-DEV deviation",
            "[4/4] D-SKIP skipped (needs motion)",
        ]


def test_verbose_shows_every_case_and_each_finding_as_it_is_found() -> None:
    shown = _drive(Terminal(), VERBOSE)
    assert "[1/4] A-PASS passed\n" in shown
    assert "    CODE-2007: one field too many | observed [2007][0,<b>]" in shown


def test_the_progress_line_keeps_counting_the_elapsed_time_of_a_long_case(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.setattr(console_module, "TICK_S", 0.05)
    stream = Terminal()
    record = RunRecord(None, Target("127.0.0.1", 1, 2), RunOptions(), Recorder())
    record.cases = [_case("LONG")]
    record.started_monotonic -= 65  # a run 65 s old
    console = ConsoleProgress(stream, NORMAL)
    console.run_started(record)
    console.case_started(record, record.cases[0], 1)
    deadline = time.monotonic() + 5
    while stream.getvalue().count("[0/1] 01:0") < 3 and time.monotonic() < deadline:
        time.sleep(0.02)
    console.run_finished(record)
    assert stream.getvalue().count("[0/1] 01:0") >= 3  # redrawn while the case ran, with the time


def test_the_quiet_summary_is_the_counts_the_exit_status_and_where_the_page_is() -> None:
    record = RunRecord(None, Target("127.0.0.1", 1, 2), RunOptions(), Recorder())
    record.results = _results()
    assert short_summary(record, Path("out")).splitlines() == [
        "meca-conformance: 4 cases: 1 passed, 1 deviation, 1 informational, 1 skipped; exit 1",
        "report: out/report.html",
    ]
