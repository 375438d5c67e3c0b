"""The codec as it was before the fast rewrite (commit 80e45e5), kept verbatim as a test oracle.

Test-only: ``test_differential.py`` runs it against :mod:`conformance.protocol` on random and adversarial
input and asserts the same events, issues and pending bytes. The event and value classes are the
package's own, so results compare with ``==``; the logic (per-byte framing, per-character field
splitting, regex number checks) is the old one. Do not optimise this file.
"""

from __future__ import annotations

import math
import re
from collections import deque

from conformance.protocol import (
    NEED_DATA,
    Command,
    CommandReceived,
    CommandTooLong,
    DecodedPayload,
    EndOfStream,
    FieldType,
    Frame,
    FrameEvent,
    FrameTooLong,
    IssueRule,
    MalformedCommand,
    MalformedMessage,
    MessageReceived,
    ParsedCommand,
    ParsedMessage,
    PayloadSpec,
    ProtocolIssue,
    RobotMessage,
)

NUL = b"\x00"
LF = b"\n"
CRLF = b"\r\n"


MAX_DECIMALS = 9

_INTEGER = re.compile(r"[+-]?\d+\Z")
_DECIMAL = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)\Z")
_FLOAT = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?\Z")


def parse_int(text: str) -> int | None:
    """The integer ``text`` spells, or None (no blanks, no decimal point)."""
    if _INTEGER.match(text) is None:
        return None
    return int(text)


def parse_float(text: str) -> float | None:
    """The finite number ``text`` spells (integer, decimal or exponent form), or None."""
    if _FLOAT.match(text) is None:
        return None
    value = float(text)
    return value if math.isfinite(value) else None


def decimals_of(text: str) -> int:
    """How many digits follow the decimal point in a plain decimal (0 for exponent forms)."""
    if _DECIMAL.match(text) is None or "." not in text:
        return 0
    return len(text.split(".", 1)[1])


class FrameDecoder:
    """Incremental splitter of a byte stream into frames; feed it any chunking of the stream."""

    def __init__(self, max_length: int | None = None, accept_eol: bool = False) -> None:
        if max_length is not None and max_length < 1:
            raise ValueError("max_length must be positive")
        self._max_length = max_length
        self._accept_eol = accept_eol
        self._buffer = bytearray()
        self._discarding = False
        self._discarded = 0

    @property
    def pending(self) -> bytes:
        """Bytes of the frame received so far but not yet terminated."""
        return bytes(self._buffer)

    @property
    def discarding(self) -> bool:
        """True while skipping the rest of an over-long frame."""
        return self._discarding

    def feed(self, data: bytes) -> list[FrameEvent]:
        events: list[FrameEvent] = []
        for byte in data:
            if byte == 0 or (self._accept_eol and byte == 0x0A):
                if self._discarding:
                    self._discarding = False
                    self._discarded = 0
                    self._buffer.clear()
                    continue
                terminator = NUL
                if byte == 0x0A:
                    terminator = LF
                    if self._buffer.endswith(b"\r"):
                        del self._buffer[-1]
                        terminator = CRLF
                events.append(Frame(bytes(self._buffer), terminator))
                self._buffer.clear()
                continue
            if self._discarding:
                self._discarded += 1
                continue
            self._buffer.append(byte)
            if self._max_length is not None and len(self._buffer) > self._max_length:
                events.append(FrameTooLong(len(self._buffer), bytes(self._buffer[:64])))
                self._discarding = True
                self._discarded = len(self._buffer)
                self._buffer.clear()
        return events


def _check_text(frame: bytes, issues: list[ProtocolIssue]) -> str:
    for offset, byte in enumerate(frame):
        if byte >= 0x80:
            issues.append(ProtocolIssue(IssueRule.NOT_ASCII, f"byte 0x{byte:02x} is not ASCII", offset))
            break
    for offset, byte in enumerate(frame):
        if byte < 0x20 or byte == 0x7F:
            issues.append(
                ProtocolIssue(IssueRule.CONTROL_CHARACTER, f"control byte 0x{byte:02x} in a message", offset)
            )
            break
    return frame.decode("ascii", errors="replace")


def parse_message(frame: bytes) -> ParsedMessage:
    """Read one frame (without its NUL) as ``[dddd][body]``, reporting every departure from §3.2.

    The body runs to the *last* ``]`` of the frame, as the vendor client reads it, so that a JSON-ish
    payload with brackets stays intact; anything after that bracket is a trailing-bytes issue.
    """
    issues: list[ProtocolIssue] = []
    text = _check_text(frame, issues)
    if not text.startswith("["):
        issues.append(ProtocolIssue(IssueRule.MISSING_BRACKETS, "message does not start with '['", 0))
        return ParsedMessage(None, tuple(issues))
    close_code = text.find("]")
    if close_code < 0:
        issues.append(ProtocolIssue(IssueRule.MISSING_BRACKETS, "no ']' after the code", len(text)))
        return ParsedMessage(None, tuple(issues))
    code_text = text[1:close_code]
    if len(code_text) != 4 or not code_text.isdigit():
        issues.append(
            ProtocolIssue(IssueRule.CODE_NOT_FOUR_DIGITS, f"code {code_text!r} is not four digits", 1)
        )
        if not code_text.isdigit():
            return ParsedMessage(None, tuple(issues))
    code = int(code_text)
    rest = text[close_code + 1 :]
    open_body = rest.find("[")
    if open_body < 0:
        issues.append(ProtocolIssue(IssueRule.MISSING_BRACKETS, "no '[' opening the body", close_code + 1))
        return ParsedMessage(RobotMessage(code, rest), tuple(issues))
    if open_body > 0:
        between = rest[:open_body]
        rule = IssueRule.BLANK_BETWEEN_BRACKETS if between.strip() == "" else IssueRule.TRAILING_BYTES
        issues.append(ProtocolIssue(rule, f"{between!r} between the code and the body", close_code + 1))
    close_body = rest.rfind("]")
    if close_body < open_body:
        issues.append(ProtocolIssue(IssueRule.MISSING_BRACKETS, "no ']' closing the body", len(text)))
        return ParsedMessage(RobotMessage(code, rest[open_body + 1 :]), tuple(issues))
    body = rest[open_body + 1 : close_body]
    trailing = rest[close_body + 1 :]
    if trailing:
        issues.append(
            ProtocolIssue(
                IssueRule.TRAILING_BYTES, f"{trailing!r} after the body", close_code + 1 + close_body + 1
            )
        )
    return ParsedMessage(RobotMessage(code, body), tuple(issues))


def split_fields(body: str) -> list[str]:
    """Split a body on the commas that are not inside brackets, braces or double quotes."""
    parts: list[str] = []
    depth = 0
    quoted = False
    start = 0
    for index, char in enumerate(body):
        if char == '"' and (index == 0 or body[index - 1] != "\\"):
            quoted = not quoted
        elif not quoted and char in "[{":
            depth += 1
        elif not quoted and char in "]}":
            depth = max(0, depth - 1)
        elif not quoted and depth == 0 and char == ",":
            parts.append(body[start:index])
            start = index + 1
    parts.append(body[start:])
    return parts


def _decode_value(raw: str, kind: FieldType, name: str, issues: list[ProtocolIssue]) -> object:
    token = raw.strip()
    if token != raw and kind is not FieldType.TEXT:
        issues.append(ProtocolIssue(IssueRule.BLANK_IN_PAYLOAD, f"blank around field {name!r}: {raw!r}"))
    if token == "" and kind not in (FieldType.TEXT, FieldType.STRING):
        issues.append(ProtocolIssue(IssueRule.EMPTY_FIELD, f"field {name!r} is empty"))
        return None
    if kind is FieldType.INT:
        value = parse_int(token)
        if value is None:
            issues.append(ProtocolIssue(IssueRule.NOT_AN_INTEGER, f"field {name!r} = {token!r}"))
        return value
    if kind is FieldType.TIMESTAMP:
        value = parse_int(token)
        if value is None or value < 0:
            issues.append(ProtocolIssue(IssueRule.NOT_A_TIMESTAMP, f"field {name!r} = {token!r}"))
            return None
        return value
    if kind is FieldType.FLOAT:
        number = parse_float(token)
        if number is None:
            issues.append(ProtocolIssue(IssueRule.NOT_A_NUMBER, f"field {name!r} = {token!r}"))
            return None
        if decimals_of(token) > MAX_DECIMALS:
            issues.append(
                ProtocolIssue(
                    IssueRule.TOO_MANY_DECIMALS,
                    f"field {name!r} = {token!r} has {decimals_of(token)} decimals (at most {MAX_DECIMALS})",
                )
            )
        return number
    if kind is FieldType.CONF:
        if token == "*":
            return "*"
        value = parse_int(token)
        if value is None:
            issues.append(ProtocolIssue(IssueRule.NOT_AN_INTEGER, f"field {name!r} = {token!r}"))
        return value
    if kind is FieldType.STRING:
        if " " in token:
            issues.append(ProtocolIssue(IssueRule.BLANK_IN_PAYLOAD, f"blank inside field {name!r}"))
        return token
    return raw if kind is FieldType.TEXT else token


def decode_payload(body: str, spec: PayloadSpec) -> DecodedPayload:
    """Decode ``body`` per ``spec``; every departure is an issue, never an exception.

    A descriptive spec accepts any text (§3.2: descriptive text "is subject to change without prior
    notice"), so only its ASCII-ness is judged, by :func:`parse_message`.
    """
    if spec.is_descriptive:
        return DecodedPayload((body,))
    issues: list[ProtocolIssue] = []
    if not spec.fields:
        if body != "":
            issues.append(ProtocolIssue(IssueRule.FIELD_COUNT, f"expected an empty body, got {body!r}"))
        return DecodedPayload((), tuple(issues))
    raw_fields = [] if body == "" else split_fields(body)
    names: list[str]
    kinds: list[FieldType]
    if spec.repeat:
        group = len(spec.fields)
        if len(raw_fields) % group != 0 or len(raw_fields) // group < spec.min_count:
            issues.append(
                ProtocolIssue(
                    IssueRule.FIELD_COUNT,
                    f"{len(raw_fields)} values where a multiple of {group} (at least "
                    f"{spec.min_count * group}) was expected",
                )
            )
        count = len(raw_fields) // group + (1 if len(raw_fields) % group else 0)
        names = [f"{name}[{index}]" for index in range(count) for name in spec.fields]
        kinds = [kind for _ in range(count) for kind in spec.types]
    else:
        names = list(spec.fields)
        kinds = list(spec.types)
        if kinds and kinds[-1] is FieldType.TEXT and len(raw_fields) > len(kinds):
            # A trailing text field keeps its commas.
            head = raw_fields[: len(kinds) - 1]
            raw_fields = [*head, ",".join(raw_fields[len(kinds) - 1 :])]
        if len(raw_fields) != len(kinds):
            issues.append(
                ProtocolIssue(
                    IssueRule.FIELD_COUNT,
                    f"{len(raw_fields)} values where {len(kinds)} ({', '.join(spec.fields)}) were expected",
                )
            )
    values: list[object] = []
    for index, raw in enumerate(raw_fields):
        if index >= len(kinds):
            values.append(raw)
            continue
        values.append(_decode_value(raw, kinds[index], names[index], issues))
    for index, name in enumerate(names[: len(values)]):
        base = name.split("[", 1)[0]
        allowed = spec.values.get(base)
        value = values[index]
        if allowed is not None and isinstance(value, int) and value not in allowed:
            issues.append(
                ProtocolIssue(
                    IssueRule.VALUE_NOT_ALLOWED,
                    f"field {name!r} = {value} not in {sorted(allowed)}",
                )
            )
    return DecodedPayload(tuple(values), tuple(issues))


_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*\Z")


def parse_command(text: str) -> ParsedCommand:
    """Read one frame's text (terminator removed) as a command."""
    issues: list[ProtocolIssue] = []
    stripped = text.strip()
    if stripped == "":
        return ParsedCommand(None, (ProtocolIssue(IssueRule.EMPTY_COMMAND, "empty command", 0),))
    silent = stripped.startswith("-")
    body = stripped[1:] if silent else stripped
    open_paren = body.find("(")
    name = (body if open_paren < 0 else body[:open_paren]).strip()
    if _NAME.match(name) is None:
        issues.append(ProtocolIssue(IssueRule.BAD_COMMAND_NAME, f"{name!r} is not a command name", 0))
        if ")" in body and open_paren < 0:
            issues.append(ProtocolIssue(IssueRule.UNBALANCED_PARENTHESES, "')' without '('"))
        return ParsedCommand(None, tuple(issues))
    if open_paren < 0:
        return ParsedCommand(Command(name, (), silent=silent, parens=False), ())
    close_paren = body.rfind(")")
    if close_paren < open_paren:
        issues.append(
            ProtocolIssue(IssueRule.UNBALANCED_PARENTHESES, "'(' without a closing ')'", open_paren)
        )
        inner = body[open_paren + 1 :]
        partial = tuple(part.strip() for part in split_fields(inner)) if inner.strip() else ()
        return ParsedCommand(Command(name, partial, silent=silent), tuple(issues))
    inner = body[open_paren + 1 : close_paren]
    after = body[close_paren + 1 :]
    if after.strip():
        issues.append(ProtocolIssue(IssueRule.TEXT_AFTER_ARGUMENTS, f"{after!r} after ')'", close_paren + 1))
    if inner.count("(") != inner.count(")"):
        issues.append(ProtocolIssue(IssueRule.UNBALANCED_PARENTHESES, "nested parentheses do not balance"))
    args: tuple[str, ...] = ()
    if inner.strip():
        args = tuple(part.strip() for part in split_fields(inner))
        for arg in args:
            # "1 2" where "1,2" was meant: Table 1's 1002 "a parenthesis or a comma has been omitted".
            if re.fullmatch(r"[+-]?[\d.]+(?:[eE][+-]?\d+)?\s+[+-]?[\d.]+(?:[eE][+-]?\d+)?", arg):
                issues.append(ProtocolIssue(IssueRule.MISSING_COMMA, f"blank between numbers in {arg!r}"))
    return ParsedCommand(Command(name, args, silent=silent), tuple(issues))


class _StreamConnection:
    """The part both roles share: frames in, events queued, ``b""`` as the end of the stream."""

    def __init__(self, decoder: FrameDecoder) -> None:
        self._decoder = decoder
        self._events: deque[object] = deque()
        self._ended = False

    def receive_data(self, data: bytes) -> None:
        if self._ended:
            return
        if data == b"":
            self._ended = True
            self._events.append(EndOfStream(self._decoder.pending))
            return
        for event in self._decoder.feed(data):
            self._events.append(
                self._too_long(event) if isinstance(event, FrameTooLong) else self._frame(event)
            )

    def next_event(self) -> object:
        return self._events.popleft() if self._events else NEED_DATA

    def _frame(self, frame: Frame) -> object:
        raise NotImplementedError

    def _too_long(self, event: FrameTooLong) -> object:
        raise NotImplementedError


class ClientConnection(_StreamConnection):
    """Client side: commands out, robot messages in (robot messages are NUL-separated, §3.2.3)."""

    def __init__(self, max_frame_length: int | None = 65536) -> None:
        super().__init__(FrameDecoder(max_length=max_frame_length, accept_eol=False))

    def _frame(self, frame: Frame) -> MessageReceived | MalformedMessage:
        parsed = parse_message(frame.data)
        if parsed.message is None:
            return MalformedMessage(frame.data, parsed.issues)
        return MessageReceived(parsed.message, frame.data, parsed.issues)

    def _too_long(self, event: FrameTooLong) -> MalformedMessage:
        issue = ProtocolIssue(IssueRule.FRAME_TOO_LONG, f"{event.length} bytes without NUL")
        return MalformedMessage(event.prefix, (issue,))


class RobotConnection(_StreamConnection):
    """Robot side: client commands in (NUL, LF or CR LF terminated, §3), robot messages out."""

    def __init__(self, max_frame_length: int | None = 4096, accept_eol: bool = True) -> None:
        super().__init__(FrameDecoder(max_length=max_frame_length, accept_eol=accept_eol))

    def _frame(self, frame: Frame) -> CommandReceived | MalformedCommand:
        return _command_event(frame)

    def _too_long(self, event: FrameTooLong) -> CommandTooLong:
        return CommandTooLong(event.length, event.prefix)


def _command_event(frame: Frame) -> CommandReceived | MalformedCommand:
    issues: list[ProtocolIssue] = []
    for offset, byte in enumerate(frame.data):
        if byte >= 0x80:
            issues.append(ProtocolIssue(IssueRule.NOT_ASCII, f"byte 0x{byte:02x} is not ASCII", offset))
            return MalformedCommand(frame.data, frame.terminator, tuple(issues))
    parsed = parse_command(frame.data.decode("ascii"))
    if parsed.command is None:
        return MalformedCommand(frame.data, frame.terminator, parsed.issues)
    return CommandReceived(parsed.command, frame.data, frame.terminator, parsed.issues)
