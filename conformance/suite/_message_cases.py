"""The last case of a run: every message received during the run, re-judged from the transcript.

Grammar, ASCII, NUL framing, blanks on the monitoring port, payload shape per codes.yaml and documented
ports, for every reply code observed on every connection (§3.2, §3.2.3). The same checks a recorded
transcript or a capture gets offline: the verdicts come from the bytes, not from the live channels.
Repeated findings of one kind (same check, requirement and code) are reported once, with a count.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from dataclasses import replace
from typing import TYPE_CHECKING

from conformance.checks import (
    Finding,
    ObservedMessage,
    joint_positions_within_limits,
    message_framing,
    message_grammar,
    no_blanks_on_monitoring_port,
    payload_conforms,
    port_name,
    sent_on_documented_port,
)
from conformance.protocol import FrameDecoder, parse_command, parse_message
from conformance.suite._cases import make_case
from conformance.suite._driver import Driver, documented_reply_codes
from conformance.transcript import TranscriptEntry

if TYPE_CHECKING:
    from conformance.engine import Case, CaseContext
    from conformance.spec import SpecSet


def _connections(entries: Iterable[TranscriptEntry]) -> dict[tuple[str, int], list[TranscriptEntry]]:
    grouped: dict[tuple[str, int], list[TranscriptEntry]] = {}
    for entry in entries:
        if entry.channel in ("control", "monitor"):
            grouped.setdefault((entry.channel, entry.connection), []).append(entry)
    return grouped


def _control_port_monitoring_windows(entries: list[TranscriptEntry]) -> list[tuple[float, float]]:
    """(from, until) arrival times during which the monitoring stream may be copied to this control
    connection (RC › SetCtrlPortMonitoring, p. 204).

    A window opens when the suite sends SetCtrlPortMonitoring(1) and closes when the reply [2096] to
    SetCtrlPortMonitoring(0) arrives: the robot answers commands in order, so copies sent before that
    reply were still on; a switch-off that is never confirmed leaves the window open. The endpoint's own
    reply, not a guess of how long a copy may be in flight, decides.
    """
    windows: list[tuple[float, float]] = []
    opened: float | None = None
    closing = False
    for entry in entries:
        if entry.direction == "rx" and closing and b"[2096]" in entry.data:
            if opened is not None:
                windows.append((opened, entry.time))
            opened, closing = None, False
            continue
        if entry.direction != "tx":
            continue
        for piece in entry.data.replace(b"\r", b"\x00").replace(b"\n", b"\x00").split(b"\x00"):
            parsed = parse_command(piece.decode("ascii", errors="replace")).command
            if parsed is None or parsed.name != "SetCtrlPortMonitoring" or not parsed.args:
                continue
            if parsed.args[0].strip() == "1":
                opened = entry.time if opened is None else opened
                closing = False
            else:
                closing = opened is not None
    if opened is not None:
        windows.append((opened, float("inf")))
    return windows


def _observed_one_at_a_time(chunks: list[tuple[float, bytes]], channel: str) -> Iterator[ObservedMessage]:
    """:func:`observe_stream`'s messages, each yielded as soon as its frame is parsed.

    The checks of a message each read its frame again; judged before the next frame is parsed, they
    get :func:`parse_message`'s memo of the frame parsed last: every message is parsed once.
    """
    decoder = FrameDecoder()
    port = port_name(channel)
    for time, data in chunks:
        for event in decoder.feed(data):
            frame = getattr(event, "data", b"")
            parsed = parse_message(frame)
            yield ObservedMessage(parsed.message, frame, parsed.issues, time, port)


def _monitoring_on(windows: list[tuple[float, float]], at: float) -> bool:
    return any(start <= at <= end for start, end in windows)


class _Summary:
    """Findings of one kind reported once, with how many messages had them."""

    def __init__(self) -> None:
        self.first: dict[tuple[str, str, int | None], Finding] = {}
        self.count: dict[tuple[str, str, int | None], int] = {}

    def add(self, check: str, code: int | None, findings: Iterable[Finding]) -> None:
        for finding in findings:
            key = (check, finding.requirement, code)
            self.first.setdefault(key, finding)
            self.count[key] = self.count.get(key, 0) + 1

    def findings(self) -> list[Finding]:
        result: list[Finding] = []
        for key, finding in self.first.items():
            count = self.count[key]
            suffix = f" ({count} messages)" if count > 1 else ""
            result.append(replace(finding, message=finding.message + suffix))
        return result


def judge_transcript(driver: Driver, entries: Iterable[TranscriptEntry]) -> set[int]:
    """Judge every received message of ``entries``; returns the codes observed."""
    specs = driver.specs
    summary = _Summary()
    observed_codes: set[int] = set()
    replies = documented_reply_codes(specs)
    for (channel, _connection), items in _connections(entries).items():
        received = [(e.time, e.data) for e in items if e.direction == "rx"]
        stream = b"".join(data for _time, data in received)
        summary.add("message_framing", None, message_framing(stream, channel))
        switches = _control_port_monitoring_windows(items) if channel == "control" else []
        # Whether a code is on a documented port depends on the code, the port and the copy window
        # only: the findings of the first message of each such kind are the ones reported (the summary
        # keeps the first and counts the rest), so the check runs once per kind.
        on_port: dict[tuple[int, bool], list[Finding]] = {}
        for observed in _observed_one_at_a_time(received, channel):
            code = observed.message.code if observed.message is not None else None
            summary.add("message_grammar", code, message_grammar(observed))
            if observed.message is None or code is None:
                continue
            observed_codes.add(code)
            summary.add(
                "no_blanks_on_monitoring_port", code, no_blanks_on_monitoring_port(observed, specs.codes)
            )
            copy = bool(switches) and _monitoring_on(switches, observed.time)
            port_findings = on_port.get((code, copy))
            if port_findings is None:
                port_findings = sent_on_documented_port(observed, specs.codes, copy, (), replies)
                on_port[(code, copy)] = port_findings
            summary.add("sent_on_documented_port", code, port_findings)
            spec = specs.codes.get(code)
            if spec is not None:
                summary.add("payload_conforms", code, payload_conforms(observed.message, spec))
                summary.add(
                    "joint_positions_within_limits",
                    code,
                    joint_positions_within_limits(observed.message, spec, specs.robot.joints),
                )
    by_check: dict[str, list[Finding]] = {}
    for (check, _requirement, _code), finding in zip(summary.first, summary.findings(), strict=True):
        by_check.setdefault(check, []).append(finding)
    for check, findings in by_check.items():
        if driver.check_selected(check):
            driver.report(*findings)
    return observed_codes


#: The rules the pass over every message judges besides PROTO-MESSAGE-FORMAT itself (the same pass
#: judges blanks on the control port and descriptive texts, so those rules are exercised here too);
#: ``analyze`` runs the same pass on a capture.
MESSAGE_PASS_REQUIREMENTS = (
    "PROTO-ASCII",
    "PROTO-MESSAGE-NUL",
    "PROTO-NUMBER-FORMAT",
    "PROTO-MONITOR-NO-BLANKS",
    "PROTO-CONTROL-BLANKS",
    "PROTO-CODE-ONLY",
)


def all_messages_case(specs: SpecSet) -> Case:
    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        codes = judge_transcript(driver, ctx.recorder.since(0))
        driver.exercise(*(specs.codes[code].id for code in codes if code in specs.codes))
        # A code documented on no TCP port (codes.yaml ``ports: []``, e.g. [3031] of the EtherNet/IP input
        # assembly, ERRATA-R-3) has one rule a TCP run can judge: it never comes. This pass judged that
        # on every message received (``sent_on_documented_port``), so its requirement is exercised too.
        driver.exercise(*(spec.id for spec in specs.codes.values() if not spec.ports))

    return make_case(
        specs,
        "PROTO-MESSAGE-FORMAT",
        "Every message received during the run: grammar, framing, blanks, payload and port",
        run,
        # The same pass judges blanks on the control port (open: noted) and descriptive texts (only the
        # code is stable, §3.2: a changed text is noted), so those rules are exercised here too.
        requirements=list(MESSAGE_PASS_REQUIREMENTS),
        markers=["code"],
        budget_s=60.0,
    )
