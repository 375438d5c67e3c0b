"""``meca-conformance analyze CAPTURE``: a pcap or pcapng file judged offline, both directions.

The robot side gets the checks of a live run, through the same code: the transcript rebuilt from the
capture goes to the suite's ``judge_transcript`` (grammar, framing, ASCII, numbers, blanks, port and
payload per codes.yaml, §3.2), then the banner (Table 2 [3000]), the refusal of a second control
connection (§3.1.1), reply codes of instantaneous commands paired with their reply (the command pages),
and the monitoring rules that need no configuration (Table 3 [2230], RC › SetRtc). The client side gets
the client checks of ``conformance.checks`` (terminators, syntax, names, arity, ranges, protocol misuse).
The report directory is the one ``run`` writes; the exit code is ``run``'s.
"""

from __future__ import annotations

import argparse
import os
import pickle
import re
import shutil
import sys
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from types import SimpleNamespace
from typing import TYPE_CHECKING, Any, TextIO, cast

from conformance.capture._read import CaptureError, CaptureStats, read_segments
from conformance.capture._reassembly import ACK, SYN, Segment, TcpConnection, reassemble, transcript_of
from conformance.checks import (
    Deviation,
    Finding,
    Note,
    banner_received,
    check_enabled,
    end_of_cycle_last,
    merge_findings,
    observe_stream,
    reply_code_documented,
    second_control_connection_refused,
    select_checks,
    soften_open,
    timestamps_monotonic,
)
from conformance.checks._client import (
    client_command_conforms,
    client_command_terminated,
    client_session_conforms,
    split_client_stream,
    timeline_of,
)
from conformance.engine import Case, CaseResult, Outcome, RunOptions, RunRecord, Target
from conformance.engine._runner import _VERSION
from conformance.protocol import RobotMessage, parse_command, parse_message
from conformance.transcript import Recorder, TranscriptEntry

if TYPE_CHECKING:
    from conformance.spec import SpecSet

PROG = "meca-conformance"
EXIT_ERROR = 2
JUDGE_SIDES = ("auto", "robot", "client", "both")
DEFAULT_CONTROL_PORT = 10000  # §3.1.1 (PROTO-CONTROL-PORT)
DEFAULT_MONITOR_PORT = 10001  # §3.1.1 (PROTO-MONITOR-PORT)


@dataclass
class _Offline:
    """What ``suite.Driver`` needs of a CaseContext, for a capture: the specs, options, and a sink."""

    specs: Any
    options: Any
    findings: list[Finding] = field(default_factory=list)
    exercised: set[str] = field(default_factory=set)

    def report(self, *findings: Finding) -> None:
        self.findings.extend(findings)

    def exercise(self, *requirements: str) -> None:
        self.exercised.update(requirements)


@dataclass
class _CaseOutcome:
    case: Case
    findings: list[Finding]
    exercised: set[str]
    skip: str = ""
    duration_s: float = 0.0


def _nothing(_ctx: object) -> None:  # the cases of an analysis have no live part
    return None


def _case(
    specs: SpecSet, case_id: str, title: str, requirements: Sequence[str], markers: Iterable[str]
) -> Case:
    requirement = specs.requirements.get(requirements[0]) if requirements else None
    section = getattr(requirement, "section", "") or ""
    return Case(case_id, title, tuple(requirements), section, frozenset(markers), frozenset(), _nothing)


def _result(outcome: _CaseOutcome) -> CaseResult:
    deviations = merge_findings([f for f in outcome.findings if isinstance(f, Deviation)])
    notes = merge_findings([f for f in outcome.findings if isinstance(f, Note)])
    case = outcome.case
    if outcome.skip:
        verdict, reason = Outcome.SKIPPED, outcome.skip
    elif deviations:
        verdict, reason = Outcome.DEVIATION, ""
    elif notes:
        verdict, reason = Outcome.INFORMATIONAL, ""
    else:
        verdict, reason = Outcome.PASSED, ""
    exercised = frozenset(outcome.exercised | set(case.requirements)) if not outcome.skip else frozenset()
    return CaseResult(
        case.id,
        case.title,
        case.requirements,
        case.section,
        verdict,
        outcome.duration_s,
        deviations=deviations,
        expected=tuple(False for _ in deviations),
        notes=notes,
        reason=reason,
        markers=case.markers,
        exercised=exercised,
    )


class Analysis:
    """One capture's connections and transcript, and the judging of both sides."""

    def __init__(
        self,
        specs: SpecSet,
        connections: list[TcpConnection],
        control_port: int,
        monitor_port: int,
        checks: str | None = None,
    ) -> None:
        self.specs = specs
        self.connections = connections
        self.control_port = control_port
        self.monitor_port = monitor_port
        channels = {control_port: "control", monitor_port: "monitor"}
        self._gaps: set[int] = set()
        self.entries = transcript_of(connections, channels, self._gaps)
        self._observed: dict[int, list[tuple[float, RobotMessage]]] = {}
        self.by_index = {connection.index + 1: connection for connection in connections}
        self._selection = None if checks is None else select_checks(checks)
        self.sections = {rid: getattr(req, "section", "") for rid, req in specs.requirements.items()}

    # ----------------------------------------------------------------- helpers
    def _enabled(self, name: str) -> bool:
        return check_enabled(name, self._selection)

    def _soften(self, findings: Iterable[Finding]) -> list[Finding]:
        return list(soften_open(list(findings), self.specs.requirements))

    def _channel(self, connection: TcpConnection) -> str:
        return "control" if connection.server[1] == self.control_port else "monitor"

    def _messages(self, connection: TcpConnection) -> list[RobotMessage]:
        return [message for _time, message in self._timed_messages(connection)]

    def _timed_messages(self, connection: TcpConnection) -> list[tuple[float, RobotMessage]]:
        """The robot's messages on ``connection`` with their arrival times, parsed once for every check."""
        cached = self._observed.get(connection.index)
        if cached is None:
            # observe_stream's framing without its per-message objects (a long monitoring capture
            # has hundreds of thousands): robot messages end with NUL only (§3.2.3 note).
            cached = []
            pending = b""
            for event in connection.events:
                if event.kind != "rx":
                    continue
                frames = (pending + event.data).split(b"\x00")
                pending = frames.pop()
                for frame in frames:
                    message = parse_message(frame).message
                    if message is not None:
                        cached.append((event.time, message))
            self._observed[connection.index] = cached
        return cached

    def _timed(self, function: Callable[[], _CaseOutcome]) -> _CaseOutcome:
        start = time.monotonic()
        outcome = function()
        outcome.duration_s = time.monotonic() - start
        return outcome

    # ----------------------------------------------------------------- robot side
    def robot_messages_case(self) -> _CaseOutcome:
        """The case of :meth:`robot_messages`, without findings yet."""
        from conformance.suite._message_cases import MESSAGE_PASS_REQUIREMENTS

        case = _case(
            self.specs,
            "PROTO-MESSAGE-FORMAT",
            "Every message the robot sent: grammar, framing, blanks, payload and port",
            ["PROTO-MESSAGE-FORMAT", *MESSAGE_PASS_REQUIREMENTS],
            ["code"],
        )
        return _CaseOutcome(case, [], set())

    def robot_messages(self) -> _CaseOutcome:
        from conformance.suite._driver import Driver
        from conformance.suite._message_cases import judge_transcript

        outcome = self.robot_messages_case()
        if not any(e.direction == "rx" for e in self.entries):
            outcome.skip = "the capture holds no byte sent by the robot"
            return outcome
        selection = None if self._selection is None else list(self._selection)
        offline = _Offline(self.specs, SimpleNamespace(checks=selection))
        driver = Driver(cast(Any, offline))
        # A connection the capture joined mid-stream, or with bytes it lost, starts with part of a
        # frame: only the messages after the first NUL are the robot's whole messages.
        codes = judge_transcript(driver, self._whole_frames_only())
        offline.exercise(*(self.specs.codes[code].id for code in codes if code in self.specs.codes))
        outcome.findings, outcome.exercised = offline.findings, offline.exercised
        return outcome

    def _whole_frames_only(self) -> list[TranscriptEntry]:
        result: list[TranscriptEntry] = []
        resync: set[int] = {c.index + 1 for c in self.connections if c.mid_stream}
        for entry in self.entries:
            gap = id(entry) in self._gaps
            if entry.direction == "rx" and (entry.connection in resync or gap):
                cut = entry.data.find(b"\x00")
                if cut < 0:
                    continue
                resync.discard(entry.connection)
                entry = TranscriptEntry(
                    entry.time,
                    entry.channel,
                    entry.direction,
                    entry.data[cut + 1 :],
                    entry.port,
                    entry.connection,
                    entry.local_port,
                )
            result.append(entry)
        return result

    def banners(self) -> _CaseOutcome:
        case = _case(
            self.specs,
            "PROTO-BANNER",
            "The banner [3000] first on every connection the capture saw open",
            ["PROTO-BANNER"],
            ["connection"],
        )
        findings: list[Finding] = []
        judged = 0
        for connection in self.connections:
            if connection.mid_stream or not self._enabled("banner_received"):
                continue
            messages = self._messages(connection)
            first = messages[0] if messages else None
            if first is None and connection.ended is not None and connection.ended != "eof":
                continue  # closed by the client (or reset) before anything came: no verdict
            if first is not None and first.code == 3001:
                continue  # a refused second control connection (judged by PROTO-CONTROL-SECOND-REFUSED)
            judged += 1
            port = self._channel(connection)
            findings.extend(
                banner_received(
                    "PROTO-BANNER",
                    self.sections.get("PROTO-BANNER", "3.1.1"),
                    "control" if port == "control" else "monitoring",
                    first,
                    getattr(self.specs.robot, "banner", {}).get("format")
                    if isinstance(getattr(self.specs.robot, "banner", None), dict)
                    else None,
                )
            )
        if not judged:
            return _CaseOutcome(case, [], set(), skip="the capture saw no connection open")
        return _CaseOutcome(case, self._soften(findings), set())

    def second_control(self) -> _CaseOutcome:
        case = _case(
            self.specs,
            "PROTO-CONTROL-SECOND-REFUSED",
            "A control connection opened while another is open is refused with [3001] and closed",
            ["PROTO-CONTROL-SECOND-REFUSED"],
            ["connection"],
        )
        control = [c for c in self.connections if self._channel(c) == "control"]
        findings: list[Finding] = []
        judged = 0
        for later in control:
            if later.mid_stream or not self._enabled("second_control_connection_refused"):
                continue
            earlier = [
                c
                for c in control
                if c is not later and c.first_time < later.first_time and self._open_at(c, later.first_time)
            ]
            if not earlier:
                continue
            messages = self._messages(later)
            first = messages[0] if messages else None
            closed_by_robot = later.ended in ("eof", "reset")
            if later.ended == "close" or later.ended is None:
                if first is not None and first.code == 3001:
                    judged += 1
                    continue  # the client closed first (or the capture ended): the [3001] is what counts
            judged += 1
            findings.extend(
                second_control_connection_refused(
                    "PROTO-CONTROL-SECOND-REFUSED",
                    self.sections.get("PROTO-CONTROL-SECOND-REFUSED", "3.1.1"),
                    first,
                    closed_by_robot,
                )
            )
        if not judged:
            return _CaseOutcome(case, [], set(), skip="no control connection overlapped another")
        return _CaseOutcome(case, self._soften(findings), set())

    def _open_at(self, connection: TcpConnection, when: float) -> bool:
        ends = [e.time for e in connection.events if e.kind in ("close", "eof", "reset")]
        return not ends or min(ends) > when

    def replies(self) -> _CaseOutcome:
        """Reply codes of instantaneous commands, where the pairing is certain.

        A window is one command sent alone and the messages that come before the next command: the
        robot answers instantaneous commands on receipt (§3.1.4), so its reply is one of them, among
        state and event messages it may send on its own meanwhile (a safety stop's [2044], [2004]). A
        window with a documented reply passes; otherwise its first message that is not a background
        (state, periodic, event) message is judged as the reply. Commands the client got wrong (arity,
        range, unknown) are left to the live cases, which know what the robot must answer to those.
        """
        from conformance.suite._driver import Driver, background_codes

        case = _case(
            self.specs, "robot/replies", "The reply code of every instantaneous command", [], ["command"]
        )
        background = background_codes(self.specs)
        offline = _Offline(self.specs, SimpleNamespace(checks=None))
        driver = Driver(cast(Any, offline))
        model = self.specs.robot.serves  # the model whose commands the profile's robot serves
        judged = 0
        for connection in self.connections:
            if self._channel(connection) != "control" or not self._enabled("reply_code_documented"):
                continue
            order: list[tuple[float, int, Any]] = []
            tx = [(e.time, e.data) for e in connection.events if e.kind == "tx"]
            for frame in split_client_stream(tx, connection.index + 1):
                order.append((frame.time, 1, frame))
            rx = [(e.time, e.data) for e in connection.events if e.kind == "rx"]
            for observed in observe_stream(rx, "control"):
                if observed.message is not None:
                    order.append((observed.time, 0, observed.message))
            order.sort(key=lambda item: (item[0], item[1]))
            if any(kind == 0 and item.code == 3001 for _when, kind, item in order[:1]):
                continue  # a refused connection
            windows: list[tuple[list[Any], list[RobotMessage]]] = []
            for _when, kind, item in order:
                if kind == 1:
                    if not windows or windows[-1][1]:
                        windows.append(([], []))
                    windows[-1][0].append(item)
                elif windows:
                    windows[-1][1].append(item)
            for frames, messages in windows:
                # A code some command of the window documents as its reply is that reply even when the
                # robot may also send it on its own (a real-time [2200] to GetRtTargetJointPos).
                answers = {code for frame in frames for code in self._documented_replies(frame)}
                replies = [m for m in messages if m.code not in background or m.code in answers]
                if not frames or not replies:
                    continue
                if len(frames) == 1:
                    pairs = [(frames[0], replies[0], messages)]
                elif len(frames) == len(replies):
                    # Several commands before any reply: the robot answers in the order received, so
                    # the n-th reply is the n-th command's, when the counts agree exactly.
                    pairs = [(frame, reply, [reply]) for frame, reply in zip(frames, replies, strict=True)]
                else:
                    continue
                for frame, reply, candidates in pairs:
                    spec = self._instantaneous(frame, model)
                    if spec is None:
                        if len(pairs) > 1:
                            break  # a queued or unjudgeable command breaks the pairing of those after it
                        continue
                    judged += 1
                    offline.exercised.add(spec.id)
                    if any(not reply_code_documented(spec, m, self.specs.codes) for m in candidates):
                        continue
                    driver.report(*reply_code_documented(spec, reply, self.specs.codes))
        if not judged:
            return _CaseOutcome(
                case, [], set(), skip="no instantaneous command could be paired with its reply"
            )
        return _CaseOutcome(case, offline.findings, offline.exercised)

    def _documented_replies(self, frame: Any) -> tuple[int, ...]:
        command = parse_command(frame.data.decode("ascii", errors="replace")).command
        spec = None if command is None else self.specs.commands.get(command.name)
        return () if spec is None else tuple(spec.replies or ())

    def _instantaneous(self, frame: Any, model: str) -> Any:
        """The spec of the instantaneous command ``frame`` holds, when its reply can be judged here."""
        parsed = parse_command(frame.data.decode("ascii", errors="replace"))
        command = parsed.command
        if command is None or parsed.issues or command.silent:
            return None
        spec = self.specs.commands.get(command.name)
        if spec is None or spec.execution == "queued" or spec.open or "replies" in spec.open_keys:
            return None
        if spec.replies_by_arg or spec.disruptive:
            return None
        found = client_command_conforms(frame, self.specs.commands, self.specs.robot, self.sections, model)
        if any(isinstance(f, Deviation) for f in found):
            return None  # wrong arity or range: the live cases know what the robot must answer to those
        return spec

    def monitoring(self) -> _CaseOutcome:
        case = _case(
            self.specs,
            "MON-TIMESTAMP-MONOTONIC",
            "Monitoring: timestamps monotonic, [2230] ends each cycle",
            ["MON-TIMESTAMP-MONOTONIC", "MON-END-OF-CYCLE"],
            ["monitoring"],
        )
        findings: list[Finding] = []
        judged = 0
        for connection in self.connections:
            if self._channel(connection) != "monitor":
                continue
            messages = self._messages(connection)
            if not messages:
                continue
            judged += 1
            if self._enabled("timestamps_monotonic"):
                findings.extend(
                    timestamps_monotonic(
                        messages,
                        self.specs.codes,
                        "MON-TIMESTAMP-MONOTONIC",
                        self.sections.get("MON-TIMESTAMP-MONOTONIC", ""),
                    )
                )
            if self._enabled("end_of_cycle_last"):
                findings.extend(
                    end_of_cycle_last(
                        messages,
                        self.specs.codes,
                        "MON-END-OF-CYCLE",
                        self.sections.get("MON-END-OF-CYCLE", ""),
                    )
                )
        if not judged:
            return _CaseOutcome(case, [], set(), skip="the capture holds no monitoring message")
        return _CaseOutcome(case, self._soften(findings), set())

    # ----------------------------------------------------------------- client side
    def client_frames(self) -> dict[int, list[Any]]:
        frames: dict[int, list[Any]] = {}
        for connection in self.connections:
            chunks = [(e.time, e.data) for e in connection.events if e.kind == "tx"]
            # What a client sends on the monitoring port is ignored by the robot (PROTO-MONITOR-COMMANDS,
            # open): only control connections carry commands to judge.
            if not chunks or self._channel(connection) != "control":
                continue
            split = split_client_stream(chunks, connection.index + 1)
            if connection.mid_stream and split:
                split = split[1:]  # the first frame may be the tail of one sent before the capture began
            frames[connection.index + 1] = split
        return frames

    def client_commands(self, frames: dict[int, list[Any]]) -> _CaseOutcome:
        case = _case(
            self.specs,
            "client/commands",
            "Client: every command terminated, well formed, documented, with its arity and ranges",
            ["PROTO-TERMINATOR-NUL", "PROTO-COMMAND-SYNTAX"],
            ["command"],
        )
        findings: list[Finding] = []
        exercised: set[str] = set()
        model = self.specs.robot.serves  # the model whose commands the profile's robot serves
        for connection_frames in frames.values():
            for frame in connection_frames:
                if self._enabled("client_command_terminated"):
                    findings.extend(client_command_terminated(frame, self.sections))
                if self._enabled("client_command_conforms"):
                    found = client_command_conforms(
                        frame, self.specs.commands, self.specs.robot, self.sections, model
                    )
                    findings.extend(found)
                parsed = parse_command(frame.data.decode("ascii", errors="replace")).command
                if parsed is not None and parsed.name in self.specs.commands:
                    exercised.add(self.specs.commands[parsed.name].id)
        if not any(frames.values()):
            return _CaseOutcome(case, [], set(), skip="the capture holds no byte sent by the client")
        return _CaseOutcome(case, findings, exercised)

    def client_session(self, frames: dict[int, list[Any]]) -> _CaseOutcome:
        from conformance.suite._driver import ASYNCHRONOUS_CODES

        case = _case(
            self.specs,
            "client/session",
            "Client: one control connection, nothing after [3001], activation first, ResetError first",
            ["PROTO-CONTROL-SINGLE", "PROTO-ERROR-MODE-RESET"],
            ["connection", "error-mode"],
        )
        if not any(frames.values()):
            return _CaseOutcome(case, [], set(), skip="the capture holds no byte sent by the client")
        if not self._enabled("client_session_conforms"):
            return _CaseOutcome(case, [], set(), skip="check client_session_conforms not selected")
        parsed = {c.index + 1: self._timed_messages(c) for c in self.connections}
        timeline = timeline_of(self.entries, frames, parsed)
        findings = client_session_conforms(
            timeline, self.specs.commands, self.specs.codes, self.sections, ASYNCHRONOUS_CODES
        )
        return _CaseOutcome(case, findings, set())


def _load_specs(args: argparse.Namespace) -> Any:
    from conformance.spec import default_specs_dir, load_specs, select_robot

    specs_dir = args.specs if getattr(args, "specs", None) is not None else default_specs_dir()
    return select_robot(load_specs(specs_dir), getattr(args, "robot", None))


def _target(specs: Any, connections: list[TcpConnection], control_port: int, monitor_port: int) -> Target:
    hosts = sorted({c.server[0] for c in connections}) or ["unknown"]
    target = Target(", ".join(hosts), control_port, monitor_port)
    for connection in connections:
        if connection.server[1] != control_port:
            continue
        data = connection.data(from_client=False)
        end = data.find(b"\x00")
        if end < 0 or connection.mid_stream:
            continue
        first = data[:end].decode("ascii", errors="replace")
        match = re.match(r"\[(\d{4})\]\[(.*)\]$", first, re.S)
        if match is None or match.group(1) != "3000":
            continue
        target.banner = first[:200]
        version = _VERSION.search(match.group(2))
        target.firmware = version.group(1) if version else None
        break
    return target


def analyze_main(args: argparse.Namespace, out: TextIO | None = None, err: TextIO | None = None) -> int:
    """Analyze ``args.capture``; write the report to ``args.report_dir``; return the exit code."""
    from conformance.reporting import (
        CAPTURE_PCAP,
        JUNIT_XML,
        REPORT_JSON,
        print_summary,
        write_junit,
        write_pcap,
        write_report_json,
    )
    from conformance.reporting._coverage import WireTally

    stdout = out if out is not None else sys.stdout
    stderr = err if err is not None else sys.stderr
    report_dir = Path(args.report_dir)
    capture = Path(args.capture)
    given_control, given_monitor = getattr(args, "control_port", None), getattr(args, "monitor_port", None)
    control_port = DEFAULT_CONTROL_PORT if given_control is None else int(given_control)
    monitor_port = DEFAULT_MONITOR_PORT if given_monitor is None else int(given_monitor)
    judge = getattr(args, "judge", "auto") or "auto"
    started = time.monotonic()
    try:
        specs = _load_specs(args)
    except Exception as error:
        specs = None
        message = f"the specs do not load: {error}"
        return _fail(message, None, control_port, monitor_port, report_dir, stderr)
    stats = CaptureStats()
    notes: list[str] = []
    try:
        if control_port == monitor_port:
            raise CaptureError("--control-port and --monitor-port must differ")
        if not capture.is_file():
            raise CaptureError(f"{capture}: no such file")
        segments = list(read_segments(capture, stats))
        inferred = infer_ports(segments, given_control, given_monitor)
        if inferred != (control_port, monitor_port):
            control_port, monitor_port = inferred
            notes.append(f"ports found in the capture: control {control_port}, monitoring {monitor_port}")
        connections = reassemble(segments, (control_port, monitor_port))
        del segments
        if not connections:
            what = "no TCP packet" if stats.tcp == 0 else "no TCP segment with data"
            raise CaptureError(
                f"{capture}: {what} to or from port {control_port} or {monitor_port} "
                f"({stats.packets} packets read, {stats.other} not TCP)"
            )
    except CaptureError as error:
        return _fail(str(error), specs, control_port, monitor_port, report_dir, stderr)
    analysis = Analysis(specs, connections, control_port, monitor_port, getattr(args, "checks", None))
    recorder = Recorder(entries=list(analysis.entries))
    target = _target(specs, connections, control_port, monitor_port)
    sides = _sides(judge, stats)
    target.warnings.extend(notes)
    if stats.other:
        target.warnings.append(f"{stats.other} of {stats.packets} packets are not TCP on the watched ports")
    lost = sum(c.lost_bytes for c in connections)
    if lost:
        target.warnings.append(f"the capture lost {lost} bytes of the TCP streams (gaps in sequence numbers)")
    if any(c.mid_stream for c in connections):
        target.warnings.append(
            "the capture began after some connections had opened: their start is not judged"
        )
    if judge == "auto" and "client" not in sides:
        target.warnings.append(
            "the capture is meca-conformance's own (capture.pcap of a run): its client is the suite, whose "
            "protocol misuse is deliberate, so only the robot side is judged (--judge both to judge it)"
        )
    record = RunRecord(specs, target, RunOptions(), recorder)
    outcomes: list[_CaseOutcome] = []
    if "robot" in sides:
        # The per-message pass is most of the time on a long capture: on a multi-core machine it runs in
        # a forked child while this process does the rest (only for big captures, so a test's threads
        # are never forked).
        background = (
            _Forked(analysis.robot_messages, analysis.robot_messages_case)
            if len(analysis.entries) >= FORK_ABOVE
            else None
        )
        if background is None:
            outcomes.append(analysis._timed(analysis.robot_messages))
        for step in (analysis.banners, analysis.second_control, analysis.replies, analysis.monitoring):
            outcomes.append(analysis._timed(step))
        if background is not None:
            outcomes.insert(0, background.result(analysis))
    if "client" in sides:
        frames = analysis.client_frames()
        outcomes.append(analysis._timed(lambda: analysis.client_commands(frames)))
        outcomes.append(analysis._timed(lambda: analysis.client_session(frames)))
    record.cases = [o.case for o in outcomes]
    record.results = [_result(o) for o in outcomes]
    record.finished_monotonic = time.monotonic()
    record.started_monotonic = started
    write_report_json(record, report_dir / REPORT_JSON, WireTally())
    write_junit(record, report_dir / JUNIT_XML)
    pcap = report_dir / CAPTURE_PCAP
    try:
        if stats.format == "pcap":
            if not pcap.exists() or not pcap.samefile(capture):
                shutil.copyfile(capture, pcap)
        else:
            write_pcap(recorder.entries, pcap)
    except OSError as error:
        stderr.write(f"{PROG}: capture.pcap not written: {error}\n")
    print_summary(record, stdout, report_dir)
    return record.exit_code()


def infer_ports(segments: Sequence[Segment], control: int | None, monitor: int | None) -> tuple[int, int]:
    """The control and monitoring ports: as given, else 10000 and 10001 when the capture uses them, else
    the server ports (those that got a SYN) whose streams look like each: the control port's robot side
    starts with [3000] or [3001] and its client sends commands; the monitoring port's client sends
    nothing. meca-conformance's own runs against the bundled emulator use free ports, hence this."""
    wanted_control = DEFAULT_CONTROL_PORT if control is None else control
    wanted_monitor = DEFAULT_MONITOR_PORT if monitor is None else monitor
    if control is not None and monitor is not None:
        return control, monitor
    servers = {s.dst[1] for s in segments if s.flags & SYN and not s.flags & ACK}
    ports = {s.dst[1] for s in segments} | {s.src[1] for s in segments}
    if wanted_control in ports or wanted_monitor in ports or not servers:
        return wanted_control, wanted_monitor
    score: dict[int, list[int]] = {port: [0, 0, 0] for port in servers}  # [control, monitor, other]
    for connection in reassemble(segments, servers):
        port = connection.server[1]
        robot = connection.data(from_client=False)[:8]
        client = connection.data(from_client=True)
        if robot.startswith((b"[3000]", b"[3001]")):
            score[port][0 if client else 1] += 1
        else:
            score[port][2] += 1
    candidates = [p for p in servers if p not in (control, monitor)]
    if control is None:
        best = max(candidates, key=lambda p: (score[p][0] - score[p][2], -p), default=wanted_control)
        control = best if score.get(best, [0])[0] else wanted_control
    if monitor is None:
        others = [p for p in candidates if p != control]
        best = max(others, key=lambda p: (score[p][1] - score[p][2], -p), default=wanted_monitor)
        monitor = best if score.get(best, [0, 0])[1] else wanted_monitor
    return control, monitor


#: Transcript entries above which the per-message pass runs in a forked child (when there is a core for it).
FORK_ABOVE = 50_000


class _Forked:
    """``step`` run in a forked child; :meth:`result` collects it (or runs it here if the child failed)."""

    def __init__(self, step: Callable[[], _CaseOutcome], blank: Callable[[], _CaseOutcome]) -> None:
        self.step, self.blank = step, blank
        self.pid: int | None = None
        self.started = time.monotonic()
        if not hasattr(os, "fork") or (os.cpu_count() or 1) < 2:
            return
        import conformance.suite._message_cases  # noqa: F401  # imported here: no import lock in the child

        read, write = os.pipe()
        pid = os.fork()
        if pid == 0:  # the child: judge, send the findings, leave without running any cleanup
            status = 0
            try:
                os.close(read)
                outcome = step()
                payload = pickle.dumps((outcome.findings, outcome.exercised, outcome.skip))
                with os.fdopen(write, "wb") as pipe:
                    pipe.write(payload)
            except BaseException:
                status = 1
            os._exit(status)
        os.close(write)
        self.pid, self.read = pid, read

    def result(self, analysis: Analysis) -> _CaseOutcome:
        if self.pid is None:
            return analysis._timed(self.step)
        with os.fdopen(self.read, "rb") as pipe:
            payload = pipe.read()
        _pid, status = os.waitpid(self.pid, 0)
        if status != 0 or not payload:
            return analysis._timed(self.step)  # the child failed: judge here (same verdicts, slower)
        findings, exercised, skip = pickle.loads(payload)
        outcome = self.blank()
        outcome.findings, outcome.exercised, outcome.skip = findings, exercised, skip
        outcome.duration_s = time.monotonic() - self.started
        return outcome


def _sides(judge: str, stats: CaptureStats) -> set[str]:
    if judge == "both":
        return {"robot", "client"}
    if judge in ("robot", "client"):
        return {judge}
    return {"robot"} if stats.suite_capture else {"robot", "client"}


def _fail(
    message: str, specs: Any, control_port: int, monitor_port: int, report_dir: Path, stderr: TextIO
) -> int:
    """One line on stderr, and a report that says why (interfaces.md: the report is still written)."""
    from conformance.reporting import JUNIT_XML, REPORT_JSON, write_junit, write_report_json

    stderr.write(f"{PROG}: error: {message}\n")
    record = RunRecord(specs, Target("unknown", control_port, monitor_port), RunOptions(), Recorder())
    record.error = message
    record.finished_monotonic = time.monotonic()
    try:
        write_report_json(record, report_dir / REPORT_JSON)
        write_junit(record, report_dir / JUNIT_XML)
    except OSError as error:
        stderr.write(f"{PROG}: error: the report could not be written: {error}\n")
    return EXIT_ERROR
