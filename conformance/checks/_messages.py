"""Checks on single messages: grammar, framing, blanks, payload shape, and the port they came on."""

from __future__ import annotations

import re
from collections.abc import Collection, Mapping
from typing import TYPE_CHECKING, Any

from conformance.checks._findings import Deviation, Finding, Note
from conformance.checks._observed import MONITORING, Observed, frame_bytes, port_name
from conformance.checks._registry import check
from conformance.checks._requirements import (
    ASCII_ONLY,
    CODE_ONLY,
    CONTROL_BLANKS,
    MESSAGE_FRAMING,
    MESSAGE_GRAMMAR,
    NO_BLANKS,
    NUMBER_FORMAT,
)
from conformance.protocol import (
    FieldType,
    IssueRule,
    PayloadSpec,
    ProtocolIssue,
    RobotMessage,
    decode_payload,
    parse_message,
)
from conformance.transcript import TranscriptEntry

if TYPE_CHECKING:
    from conformance.spec import CodeSpec

# Issues of parse_message that break §3.2's "[4-digit code][…]" structure, and its "ASCII strings".
# Blanks are judged per port by no_blanks_on_monitoring_port.
_STRUCTURE_RULES = frozenset(
    {IssueRule.MISSING_BRACKETS, IssueRule.CODE_NOT_FOUR_DIGITS, IssueRule.TRAILING_BYTES}
)
_TEXT_RULES = frozenset({IssueRule.NOT_ASCII, IssueRule.CONTROL_CHARACTER})
_BLANK_RULES = frozenset({IssueRule.BLANK_BETWEEN_BRACKETS, IssueRule.BLANK_IN_PAYLOAD})
_END_LINE = re.compile(rb"\](\r\n|\n|\r)")


@check(judges=("PROTO-MESSAGE-FORMAT", "PROTO-ASCII"))
def message_grammar(observed: Observed, transcript: tuple[TranscriptEntry, ...] = ()) -> list[Finding]:
    """Every robot message is ASCII ``[dddd][body]`` with a four-digit code and nothing after the body.

    §3.2: "All responses and messages from the robot are formatted as ASCII strings in the following
    structure: [4-digit code][text message OR comma-separated return values]". A byte above 0x7F or a
    control character breaks the ASCII rule; an end-line closing a message is left to message_framing.
    """
    frame = frame_bytes(observed)
    issues = parse_message(frame).issues
    structure = [issue for issue in issues if issue.rule in _STRUCTURE_RULES]
    text = [issue for issue in issues if issue.rule in _TEXT_RULES]
    if frame.endswith((b"\n", b"\r")):
        text = [issue for issue in text if issue.rule is not IssueRule.CONTROL_CHARACTER]
    findings: list[Finding] = []
    port = port_name(observed.port)
    if structure:
        findings.append(
            Deviation(
                requirement=MESSAGE_GRAMMAR.id,
                expected="[dddd][body], nothing before, between or after the brackets",
                observed=_show(frame),
                message=f"malformed message on the {port} port: "
                + "; ".join(str(issue) for issue in structure),
                transcript=transcript,
            )
        )
    if text:
        findings.append(
            Deviation(
                requirement=ASCII_ONLY.id,
                expected="printable ASCII only",
                observed=_show(frame),
                message=f"non-ASCII or control byte in a message on the {port} port: "
                + "; ".join(str(issue) for issue in text),
                transcript=transcript,
            )
        )
    return findings


@check(judges=("PROTO-MESSAGE-NUL",), enforces=("protocol.framing@robot",))
def message_framing(stream: bytes, port: str, transcript: tuple[TranscriptEntry, ...] = ()) -> list[Finding]:
    """The robot ends every message with a single NUL: no end-line terminators, no empty frames.

    §3 intro: the robot exchanges "null-terminated ASCII strings"; §3.2.3 note: "multiple ASCII messages
    are separated by a single null-character". ``stream`` is every byte one connection received.
    """
    findings: list[Finding] = []
    frames = stream.split(b"\x00")
    tail = frames.pop()  # bytes after the last NUL: an unterminated frame (or nothing)
    end_lines = sum(1 for frame in frames if _END_LINE.search(frame)) + len(_END_LINE.findall(tail))
    if end_lines:
        findings.append(
            Deviation(
                requirement=MESSAGE_FRAMING.id,
                expected="each message terminated by one NUL (0x00)",
                observed=f"{end_lines} message(s) followed by an end-line; first bytes {_show(stream[:80])}",
                message=f"messages on the {port_name(port)} port are terminated by an end-line instead "
                f"of NUL",
                transcript=transcript,
            )
        )
    empty = sum(1 for frame in frames if frame == b"")
    if empty:
        findings.append(
            Deviation(
                requirement=MESSAGE_FRAMING.id,
                expected="a single NUL between messages",
                observed=f"{empty} empty frame(s) (consecutive NULs)",
                message=f"messages on the {port_name(port)} port are separated by more than one NUL",
                transcript=transcript,
            )
        )
    if not findings and tail.startswith(b"[") and tail.endswith(b"]") and len(tail) >= 8:
        findings.append(
            Deviation(
                requirement=MESSAGE_FRAMING.id,
                expected="each message terminated by one NUL (0x00)",
                observed=f"unterminated message {_show(tail[-80:])}",
                message=f"the last message on the {port_name(port)} port was never terminated",
                transcript=transcript,
            )
        )
    return findings


@check(judges=("PROTO-MONITOR-NO-BLANKS", "PROTO-CONTROL-BLANKS"))
def no_blanks_on_monitoring_port(
    observed: Observed,
    codes: Mapping[int, CodeSpec],
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """Messages on the monitoring port contain no blank between brackets or among return values.

    §3.2.3 note: "there are no blank spaces in any of these messages". Descriptive texts (the banner) are
    words and keep their blanks. On the control port the manual typesets templates with blanks, so a
    blank there is only a note (errata I-7, T17).
    """
    frame = frame_bytes(observed)
    parsed = parse_message(frame)
    if parsed.message is None:
        return []
    message = parsed.message
    issues: list[ProtocolIssue] = [i for i in parsed.issues if i.rule is IssueRule.BLANK_BETWEEN_BRACKETS]
    spec = codes.get(message.code)
    payload = _payload_spec(spec) if spec is not None else None
    if payload is not None and not payload.is_descriptive and " " in message.body:
        issues.append(ProtocolIssue(IssueRule.BLANK_IN_PAYLOAD, f"blank in return values {message.body!r}"))
    if not issues:
        return []
    text = "; ".join(str(issue) for issue in issues)
    if port_name(observed.port) != MONITORING:
        return [
            Note(
                requirement=CONTROL_BLANKS.id,
                observed=_show(frame),
                message=f"blank in a control-port message ({text}); the chapter forbids blanks only on the "
                "monitoring port",
            )
        ]
    return [
        Deviation(
            requirement=NO_BLANKS.id,
            expected="no blank spaces in monitoring-port messages",
            observed=_show(frame),
            message=f"blank in a monitoring-port message: {text}",
            transcript=transcript,
        )
    ]


@check(
    judges=("CODE-*", "PROTO-NUMBER-FORMAT"),
    enforces=("codes.payload@control", "codes.payload@monitoring", "protocol.number_format"),
)
def payload_conforms(
    message: RobotMessage,
    code: CodeSpec,
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """The body of a message has the documented field count, field types and allowed values.

    Types are those of ``specs/codes.yaml``; floats have at most nine decimals (§3.2). A body that fits
    only one of the code's other readings (errata) is a note, not a deviation. Blanks are judged by
    ``no_blanks_on_monitoring_port``.
    """
    spec = _payload_spec(code)
    if spec is None or spec.is_descriptive:
        return []
    issues = [i for i in decode_payload(message.body, spec).issues if i.rule not in _BLANK_RULES]
    if not issues:
        return []
    findings: list[Finding] = []
    decimals = [i for i in issues if i.rule is IssueRule.TOO_MANY_DECIMALS]
    others = [i for i in issues if i.rule is not IssueRule.TOO_MANY_DECIMALS]
    if decimals:
        findings.append(
            Deviation(
                requirement=NUMBER_FORMAT.id,
                expected="floating-point return values with at most nine decimals",
                observed=str(message),
                message=f"[{message.code}]: " + "; ".join(str(i) for i in decimals),
                transcript=transcript,
            )
        )
    if others:
        for reading_spec, label in _reading_specs(code, spec):
            reading_issues = [
                i for i in decode_payload(message.body, reading_spec).issues if i.rule not in _BLANK_RULES
            ]
            if not [i for i in reading_issues if i.rule is not IssueRule.TOO_MANY_DECIMALS]:
                findings.append(
                    Note(
                        requirement=code.id,
                        observed=str(message),
                        message=f"[{message.code}] follows the other reading {label}, not the chosen one "
                        f"({_describe(spec)})",
                    )
                )
                return findings
        findings.append(
            Deviation(
                requirement=code.id,
                expected=_describe(spec),
                observed=str(message),
                message=f"payload of [{message.code}] does not conform: " + "; ".join(str(i) for i in others),
                transcript=transcript,
            )
        )
    return findings


@check(judges=("CODE-*", "PROTO-CODE-ONLY"), enforces=("codes.ports",))
def sent_on_documented_port(
    observed: Observed,
    codes: Mapping[int, CodeSpec],
    control_port_monitoring: bool = False,
    transcript: tuple[TranscriptEntry, ...] = (),
    reply_codes: Collection[int] = (),
) -> list[Finding]:
    """A message comes only on a port its code is documented for; a code outside the tables is a note.

    §3.2.1: Table 1 errors are "sent on the control port"; §3.2.2 Table 2 lists control-port responses;
    §3.2.3 Table 3 the monitoring port. After ``SetCtrlPortMonitoring(1)`` the monitoring data is copied to
    the control port (§3.1.2 note), so monitoring codes are documented there too; so is a code that
    commands.yaml names as a command's reply (``reply_codes``). A port only another reading gives
    (errata) is a note.
    """
    message = observed.message
    if message is None:
        return []
    port = port_name(observed.port)
    spec = codes.get(message.code)
    if spec is None:
        return [
            Note(
                requirement=CODE_ONLY.id,
                observed=str(message),
                message=f"[{message.code}] on the {port} port is in none of the chapter's tables (a firmware "
                "difference, e.g. codes known to the vendor client only)",
            )
        ]
    ports = set(spec.ports)
    if port in ports or (port != MONITORING and control_port_monitoring and MONITORING in ports):
        return []
    if port != MONITORING and message.code in set(reply_codes):
        return []
    for reading in getattr(spec, "readings", ()) or ():
        if port in tuple(_get(reading, "ports") or ()):
            return [
                Note(
                    requirement=spec.id,
                    observed=f"{message} on the {port} port",
                    message=f"[{message.code}] on the {port} port follows another reading: "
                    f"{_get(reading, 'source')}",
                )
            ]
    return [
        Deviation(
            requirement=spec.id,
            expected=f"[{message.code}] only on the {' and '.join(sorted(ports)) or 'no'} port",
            observed=f"{message} on the {port} port",
            message=f"[{message.code}] was sent on the {port} port, which its table does not list",
            transcript=transcript,
        )
    ]


def _payload_spec(code: CodeSpec | None) -> PayloadSpec | None:
    if code is None:
        return None
    return code.payload_spec()


def _reading_specs(code: CodeSpec, chosen: PayloadSpec) -> list[tuple[PayloadSpec, str]]:
    """PayloadSpecs of a code's other readings (``readings:``), each labelled with its source/erratum."""
    result: list[tuple[PayloadSpec, str]] = []
    for reading in getattr(code, "readings", ()) or ():
        spec = _reading_payload(reading, chosen)
        if spec is None:
            continue
        source = _get(reading, "source") or "another source"
        erratum = _get(reading, "errata")
        label = f"{source}" + (f" ({erratum})" if erratum else "")
        result.append((spec, label))
    return result


def _reading_payload(reading: Any, chosen: PayloadSpec) -> PayloadSpec | None:
    maker = getattr(reading, "payload_spec", None)
    if callable(maker):
        made = maker()
        return made if isinstance(made, PayloadSpec) else None
    payload = _get(reading, "payload")
    if payload is None:
        return None
    maker = getattr(payload, "payload_spec", None)
    if callable(maker):
        made = maker()
        return made if isinstance(made, PayloadSpec) else None
    text = _get(payload, "text")
    if text:
        return PayloadSpec.descriptive(str(text))
    fields = tuple(str(name) for name in (_get(payload, "fields") or ()))
    if not fields:
        return None
    raw_types = _get(payload, "types")
    types: tuple[FieldType, ...]
    if raw_types:
        types = tuple(t if isinstance(t, FieldType) else FieldType(str(t)) for t in raw_types)
    else:
        by_name = dict(zip(chosen.fields, chosen.types, strict=False))
        types = tuple(
            by_name.get(name, FieldType.TIMESTAMP if name == "t" else FieldType.FLOAT) for name in fields
        )
    if len(types) != len(fields):
        return None
    own_values = _get(payload, "values")
    values = (
        {str(k): tuple(int(v) for v in vs) for k, vs in dict(own_values).items()}
        if own_values
        else chosen.values
    )
    return PayloadSpec(
        fields,
        types,
        repeat=bool(_get(payload, "repeat") or False),
        min_count=int(_get(payload, "min_count") or 0),
        values=values,
    )


def _get(item: Any, key: str) -> Any:
    if isinstance(item, Mapping):
        return item.get(key)
    return getattr(item, key, None)


def _describe(spec: PayloadSpec) -> str:
    if spec.is_descriptive:
        return f"a descriptive text ({spec.text})"
    fields = ", ".join(f"{name}:{kind.value}" for name, kind in zip(spec.fields, spec.types, strict=True))
    suffix = " (repeated)" if spec.repeat else ""
    return f"[{fields}]{suffix}"


def _show(data: bytes) -> str:
    return repr(data)[2:-1] if data else "(nothing)"
