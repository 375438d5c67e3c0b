"""Client-side checks: what a client (a program driving the robot) sent, judged against the manual.

The robot's checks say whether the robot keeps the protocol; these say whether a recorded client does:
its command frames (terminator, syntax, a known MCS500 command, arity, argument ranges of the robot
profile) and its use of the protocol (motion before activation, a second control connection, commands
in error mode before ResetError, going on after a [3001]). They judge a capture offline, so they take
plain data: command texts with their terminators, and a time-ordered timeline of both directions.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

from conformance.checks._findings import Deviation, Finding, Note
from conformance.checks._registry import check
from conformance.checks._replies import runs_on_model
from conformance.checks._status import status_values
from conformance.protocol import Command, RobotMessage, parse_command
from conformance.spec import CodeSpec, CommandSpec, RobotProfile
from conformance.transcript import TranscriptEntry

NUL, LF, CRLF, CR = b"\x00", b"\n", b"\r\n", b"\r"
ANOTHER_USER = 3001
NOT_ACTIVATED = 1005
#: Replies that say the motors are on / off (Table 2: 2000 activated, 2001 already activated, 2004
#: deactivated, 2005 error reset).
ACTIVATED_CODES = frozenset({2000, 2001})
DEACTIVATED_CODES = frozenset({2004})
ERROR_RESET_CODES = frozenset({2005})


@dataclass(frozen=True)
class ClientFrame:
    """One command as the client framed it: its text bytes and the terminator (b"" = none)."""

    time: float
    connection: int
    data: bytes
    terminator: bytes


def split_client_stream(chunks: Iterable[tuple[float, bytes]], connection: int = 0) -> list[ClientFrame]:
    """The command frames of one connection's client → robot bytes.

    §3 (3.1.3): commands end with NUL; an end-line (LF, or CR LF) may replace it. A CR not followed by LF
    ends a frame too (so the rest is judged on its own) but is no terminator of the API.
    """
    frames: list[ClientFrame] = []
    pending = bytearray()
    pending_time: float | None = None
    previous_cr = False
    for when, data in chunks:
        for byte in data:
            if previous_cr:
                previous_cr = False
                if byte == 0x0A:
                    frames.append(ClientFrame(pending_time or when, connection, bytes(pending), CRLF))
                    pending.clear()
                    pending_time = None
                    continue
                frames.append(ClientFrame(pending_time or when, connection, bytes(pending), CR))
                pending.clear()
                pending_time = None
            if byte == 0x0D:
                previous_cr = True
                pending_time = pending_time if pending_time is not None else when
                continue
            if byte in (0x00, 0x0A):
                frames.append(ClientFrame(pending_time or when, connection, bytes(pending), bytes((byte,))))
                pending.clear()
                pending_time = None
                continue
            if pending_time is None:
                pending_time = when
            pending.append(byte)
    if previous_cr:
        frames.append(ClientFrame(pending_time or 0.0, connection, bytes(pending), CR))
    elif pending:
        frames.append(ClientFrame(pending_time or 0.0, connection, bytes(pending), b""))
    return frames


def _show(data: bytes) -> str:
    return repr(data.decode("ascii", errors="backslashreplace"))[1:-1][:120]


@check(judges=("PROTO-TERMINATOR-*",), enforces=("protocol.framing@client",))
def client_command_terminated(frame: ClientFrame, sections: Mapping[str, str]) -> list[Finding]:
    """Every command the client sends ends with NUL or an end-line (LF; CR LF is left open).

    §3.1.3: "each command must be terminated by a null character (\\0)"; the end-line may replace it.
    A bare CR, or bytes never terminated before the connection ended, is no command the robot can read.
    """
    if frame.terminator in (NUL, LF):
        return []
    if frame.terminator == CRLF:
        return [
            Note(
                requirement="PROTO-TERMINATOR-CRLF",
                section=sections.get("PROTO-TERMINATOR-CRLF", "3.1.3"),
                observed=_show(frame.data) + "\\r\\n",
                message="the client ended a command with CR LF (the manual names NUL and the end-line)",
            )
        ]
    what = "CR only" if frame.terminator == CR else "no terminator before the connection ended"
    return [
        Deviation(
            requirement="PROTO-TERMINATOR-NUL",
            section=sections.get("PROTO-TERMINATOR-NUL", "3.1.3"),
            expected="the command terminated by NUL or an end-line (LF)",
            observed=_show(frame.data) + ("\\r" if frame.terminator == CR else ""),
            message=f"the client sent a command with {what}",
        )
    ]


def _arity_ok(spec: CommandSpec, count: int) -> bool:
    if spec.variadic:
        return count >= 1 or not spec.args
    accepted = set(spec.accepts_arity)
    accepted.add(len(spec.args))
    required = len([arg for arg in spec.args if not arg.optional])
    accepted.update(range(required, len(spec.args) + 1))
    return count in accepted


def _number(text: str) -> float | None:
    try:
        value = float(text)
    except ValueError:
        return None
    return value if math.isfinite(value) else None


def _same(value: float, item: object) -> bool:
    try:
        return math.isclose(value, float(item))  # type: ignore[arg-type]
    except (TypeError, ValueError):
        return False


def _argument_problem(spec: CommandSpec, index: int, text: str, robot: RobotProfile) -> str | None:
    arg = spec.args[min(index, len(spec.args) - 1)] if spec.variadic else spec.args[index]
    if arg.type not in ("int", "float") or arg.profile_by is not None:
        return None
    value = _number(text)
    if value is None:
        return f"{arg.name}={text!r} is not a number"
    if arg.type == "int" and not value.is_integer():
        return f"{arg.name}={text} is not an integer"
    if any(_same(value, item) for item in arg.also_accepts):
        return None
    if arg.may_accept is not None:
        low, high = arg.may_accept
        if (low is None or value >= low) and (high is None or value <= high):
            return None
    values = arg.resolved_values(robot)
    if values is not None and not any(_same(value, item) for item in values):
        return f"{arg.name}={text} is not one of {list(values)}"
    low, high = arg.resolved_range(robot)
    if (low is not None and value < low) or (high is not None and value > high):
        return f"{arg.name}={text} is outside [{low}, {high}]"
    return None


@check(
    judges=("PROTO-COMMAND-SYNTAX", "PROTO-UNKNOWN-COMMAND", "PROTO-ARGUMENT-ERROR", "CMD-*"),
    enforces=("commands.args@client", "robots.joints@arguments", "robots.settings@arguments"),
)
def client_command_conforms(
    frame: ClientFrame,
    commands: Mapping[str, CommandSpec],
    robot: RobotProfile,
    sections: Mapping[str, str],
    model: str | None = None,
) -> list[Finding]:
    """A client command is well formed, names a documented command of the robot, with the documented
    number of arguments, each in the robot profile's range.

    §3.1.3 (syntax ``Name(a,b)``), the command pages (their arguments and ranges) and the robot profile
    (specs/robots/<model>.yaml: joint limits, settings). A name in another case is left open (noted).
    ``model`` is the model whose commands ``robot`` serves (default: ``robot.serves``).
    """
    model = model if model is not None else robot.serves
    text = frame.data.decode("ascii", errors="replace")
    if not text.strip():
        return []  # an empty frame: the robot ignores it (PROTO-EMPTY-FRAME is open)
    parsed = parse_command(text)
    command: Command | None = parsed.command
    if command is None or parsed.issues:
        return [
            Deviation(
                requirement="PROTO-COMMAND-SYNTAX",
                section=sections.get("PROTO-COMMAND-SYNTAX", "3.1.3"),
                expected="Name or Name(a,b,…)",
                observed=_show(frame.data),
                message="the client sent a malformed command: " + "; ".join(i.detail for i in parsed.issues),
            )
        ]
    spec = commands.get(command.name)
    findings: list[Finding] = []
    if spec is None:
        folded = {name.lower(): value for name, value in commands.items()}
        spec = folded.get(command.name.lower())
        if spec is None:
            return [
                Deviation(
                    requirement="PROTO-UNKNOWN-COMMAND",
                    section=sections.get("PROTO-UNKNOWN-COMMAND", "3.1.3"),
                    expected="a documented command name",
                    observed=_show(frame.data),
                    message=f"the client sent {command.name}, which no command page documents",
                )
            ]
        findings.append(
            Note(
                requirement="PROTO-COMMAND-CASE",
                section=sections.get("PROTO-COMMAND-CASE", "3.1.3"),
                observed=command.name,
                message=f"the client spelt {spec.name} as {command.name}",
            )
        )
    if not runs_on_model(spec, model):
        findings.append(
            Deviation(
                requirement=spec.id,
                section=spec.section,
                expected=f"a command of the {model} (this one is for {', '.join(spec.robots)})",
                observed=_show(frame.data),
                message=f"the client sent {spec.name}, which is not a command of the {model}",
            )
        )
        return findings
    args = command.args if command.args != ("",) else ()
    if not _arity_ok(spec, len(args)):
        expected = len(spec.args)
        findings.append(
            Deviation(
                requirement=spec.id,
                section=spec.section,
                expected=f"{spec.name} with {expected} argument{'s' if expected != 1 else ''}",
                observed=_show(frame.data),
                message=f"the client sent {spec.name} with {len(args)} arguments",
            )
        )
        return findings
    for index, value in enumerate(args):
        if not spec.args:
            break
        problem = _argument_problem(spec, index, value.strip(), robot)
        if problem is not None:
            findings.append(
                Deviation(
                    requirement=spec.id,
                    section=spec.section,
                    expected="every argument in its documented range",
                    observed=_show(frame.data),
                    message=f"the client sent {spec.name} with {problem}",
                )
            )
    return findings


@dataclass(frozen=True)
class TimelineItem:
    """One step of a capture in time order: a client command, a robot message, or a connection event."""

    time: float
    connection: int
    channel: str  # control | monitor
    kind: str  # command | message | open | close | eof | reset
    command: Command | None = None
    message: RobotMessage | None = None
    text: str = ""


def timeline_of(
    entries: Sequence[TranscriptEntry],
    frames: Mapping[int, list[ClientFrame]],
    messages: Mapping[int, Sequence[tuple[float, RobotMessage]]] | None = None,
) -> list[TimelineItem]:
    """Robot messages and connection events of ``entries`` merged with the client ``frames`` by time.

    ``messages`` (connection → (time, message)), when given, are the connections' messages already
    parsed; otherwise they are read from the entries' received bytes.
    """
    from conformance.checks._observed import observe_stream

    items: list[TimelineItem] = []
    by_connection: dict[int, list[TranscriptEntry]] = {}
    for entry in entries:
        by_connection.setdefault(entry.connection, []).append(entry)
        if entry.direction in ("open", "close", "eof", "reset"):
            items.append(TimelineItem(entry.time, entry.connection, entry.channel, entry.direction))
    for connection, group in by_connection.items():
        channel = group[0].channel
        if messages is not None and connection in messages:
            decoded = list(messages[connection])
        else:
            received = [(e.time, e.data) for e in group if e.direction == "rx"]
            decoded = [
                (o.time, o.message) for o in observe_stream(received, channel) if o.message is not None
            ]
        for when, message in decoded:
            # The monitoring port matters here only for the robot's state ([2007], MON-STATE-ON-CHANGE).
            if channel == "control" or message.code == 2007:
                items.append(TimelineItem(when, connection, channel, "message", message=message))
    for connection, connection_frames in frames.items():
        channel = by_connection[connection][0].channel if connection in by_connection else "control"
        for frame in connection_frames:
            text = frame.data.decode("ascii", errors="replace")
            parsed = parse_command(text).command
            if parsed is not None:
                items.append(
                    TimelineItem(frame.time, connection, channel, "command", command=parsed, text=text)
                )
    order = {"open": 0, "message": 1, "command": 2, "close": 3, "eof": 3, "reset": 3}
    items.sort(key=lambda item: (item.time, order[item.kind]))
    return items


@check(
    judges=(
        "PROTO-CONTROL-SINGLE",
        "PROTO-CONTROL-SECOND-REFUSED",
        "PROTO-ERROR-MODE-*",
        "CODE-1005",
        "CMD-*",
    ),
    enforces=("commands.requires@client",),
)
def client_session_conforms(
    timeline: Sequence[TimelineItem],
    commands: Mapping[str, CommandSpec],
    codes: Mapping[int, CodeSpec],
    sections: Mapping[str, str],
    asynchronous: frozenset[int] = frozenset(),
) -> list[Finding]:
    """The client keeps the protocol: one control connection at a time, nothing more on a connection
    refused with [3001], no motion before activation, no command in error mode before ResetError.

    §3.1.1 ("Only one control connection is allowed at a time"; Table 1 [3001]: the robot closes that
    connection), the command pages' preconditions ([1005]: the robot is not activated) and §3.3.1 (in error
    mode the robot refuses commands until ResetError).
    """
    findings: list[Finding] = []
    open_control: set[int] = set()
    refused: set[int] = set()
    reported_refused: set[int] = set()
    activated: bool | None = None
    in_error = False
    error_reported = False
    awaiting: dict[int, tuple[TimelineItem, CommandSpec]] = {}  # connection → last command, reply unseen
    background = {code for code, spec in codes.items() if spec.chg or spec.prd} | set(asynchronous)

    def spec_of(command: Command) -> CommandSpec | None:
        spec = commands.get(command.name)
        if spec is None:
            spec = {name.lower(): value for name, value in commands.items()}.get(command.name.lower())
        return spec

    def before_activation(item: TimelineItem, spec: CommandSpec, how: str) -> Deviation:
        return Deviation(
            requirement=spec.id,
            section=spec.section,
            expected=f"{spec.name} only after ActivateRobot (it needs the robot activated)",
            observed=item.text.strip()[:120],
            message=f"the client sent {spec.name} before the robot was activated ({how})",
        )

    for item in timeline:
        if item.channel != "control" and item.kind != "message":
            continue
        if item.kind == "open" or (
            item.kind == "command"
            and item.connection not in open_control
            and item.connection not in refused
            and item.channel == "control"
        ):
            if item.connection not in open_control and open_control:
                findings.append(
                    Deviation(
                        requirement="PROTO-CONTROL-SINGLE",
                        section=sections.get("PROTO-CONTROL-SINGLE", "3.1.1"),
                        expected="one control connection at a time",
                        observed=f"connection {item.connection} opened while connection "
                        f"{min(open_control)} was open",
                        message="the client opened a second control connection",
                    )
                )
            open_control.add(item.connection)
            if item.kind == "open":
                continue
        if item.kind in ("close", "eof", "reset"):
            open_control.discard(item.connection)
            awaiting.pop(item.connection, None)
            continue
        message = item.message
        if item.kind == "message" and message is not None:
            code = message.code
            if code == ANOTHER_USER and item.channel == "control":
                refused.add(item.connection)
                open_control.discard(item.connection)
            if code in ACTIVATED_CODES:
                activated = True
            elif code in DEACTIVATED_CODES:
                activated = False
            if code in ERROR_RESET_CODES:
                in_error, error_reported = False, False
            spec_code = codes.get(code)
            if spec_code is not None and spec_code.error_mode == "enters" and activated is not False:
                in_error = True
            if code == 2007:
                status = status_values(message)
                if status is not None:
                    activated = bool(status.get("as"))
                    if status.get("es") is not None:
                        in_error = bool(status.get("es"))
                        error_reported = error_reported and in_error
            if item.channel == "control" and code not in background:
                pending = awaiting.pop(item.connection, None)
                if pending is not None and code == NOT_ACTIVATED:
                    findings.append(before_activation(pending[0], pending[1], "the robot answered [1005]"))
            continue
        command = item.command
        if item.kind != "command" or command is None:
            continue
        if item.connection in refused:
            if item.connection not in reported_refused:
                reported_refused.add(item.connection)
                findings.append(
                    Deviation(
                        requirement="PROTO-CONTROL-SECOND-REFUSED",
                        section=sections.get("PROTO-CONTROL-SECOND-REFUSED", "3.1.1"),
                        expected="no command on a connection the robot refused with [3001]",
                        observed=item.text.strip()[:120],
                        message=f"the client went on sending ({command.name}) after [3001] on connection "
                        f"{item.connection}",
                    )
                )
            continue
        spec = spec_of(command)
        awaiting.pop(item.connection, None)
        if spec is None:
            continue
        if "activated" in spec.requires and spec.name != "ActivateRobot":
            if activated is False:
                findings.append(before_activation(item, spec, "the robot had said it was not activated"))
            elif activated is None and not command.silent:
                awaiting[item.connection] = (item, spec)
        if (
            in_error
            and not error_reported
            and spec.name != "ResetError"
            and ("not-in-error" in spec.requires or spec.execution == "queued")
        ):
            error_reported = True
            findings.append(
                Deviation(
                    requirement="PROTO-ERROR-MODE-RESET",
                    section=sections.get("PROTO-ERROR-MODE-RESET", "3.3.1"),
                    expected="ResetError before any other command once the robot is in error mode",
                    observed=item.text.strip()[:120],
                    message=f"the client sent {spec.name} while the robot was in error mode, before "
                    f"ResetError",
                )
            )
    return findings
