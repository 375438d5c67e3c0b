"""Robot messages ``[dddd][body]`` and their payloads (chapter §3.2).

§3.2: "All responses and messages from the robot are formatted as ASCII strings in the following
structure: [4-digit code][text message OR comma-separated return values]". The body is either a
descriptive text (subject to change: only the code is normative) or comma-separated return values,
"either integers or IEEE-754 floating-point numbers with up to nine decimal places". §3.2.3: "there are
no blank spaces in any of these messages".
"""

from __future__ import annotations

import enum
from collections.abc import Mapping
from dataclasses import dataclass, field

from conformance.protocol._issues import IssueRule, ProtocolIssue
from conformance.protocol._numbers import MAX_DECIMALS, decimals_of, parse_float, parse_int


@dataclass(frozen=True)
class RobotMessage:
    """One robot message: its four-digit code and the raw text between the second pair of brackets."""

    code: int
    body: str

    def __str__(self) -> str:
        return f"[{self.code:04d}][{self.body}]"


def encode_message(code: int, body: str) -> bytes:
    """The bytes a robot sends for one message, NUL-terminated (§3.2.3 note: one NUL between messages)."""
    if not 0 <= code <= 9999:
        raise ValueError(f"code must have four digits: {code}")
    return f"[{code:04d}][{body}]".encode("ascii") + b"\x00"


@dataclass(frozen=True)
class ParsedMessage:
    """A frame read as a robot message: the message when its structure is readable, and every issue."""

    message: RobotMessage | None
    issues: tuple[ProtocolIssue, ...] = ()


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


class FieldType(enum.Enum):
    """Type of one return value (codes.yaml ``payload.types``)."""

    INT = "int"
    FLOAT = "float"
    TIMESTAMP = "timestamp"  # µs from a monotonic timer: a non-negative integer (§3.2.3 example)
    TEXT = "text"  # free text running to the end of the body (may contain commas)
    STRING = "string"  # one comma-free token (serial, name, version)
    CONF = "conf"  # -1, 0 or 1, or '*' when automatic selection is on (GetConf/GetConfTurn)
    JSON = "json"  # a JSON value of the variables commands (arrays keep their commas)


@dataclass(frozen=True)
class PayloadSpec:
    """The documented shape of a message body: a descriptive text, or named typed return values."""

    fields: tuple[str, ...] = ()
    types: tuple[FieldType, ...] = ()
    repeat: bool = False
    min_count: int = 0
    text: str | None = None
    values: Mapping[str, tuple[int, ...]] = field(default_factory=dict)

    def __post_init__(self) -> None:
        if self.text is None and len(self.fields) != len(self.types):
            raise ValueError("fields and types must have the same length")

    @classmethod
    def descriptive(cls, text: str) -> PayloadSpec:
        return cls(text=text)

    @property
    def is_descriptive(self) -> bool:
        return self.text is not None


@dataclass(frozen=True)
class DecodedPayload:
    """Return values decoded per a :class:`PayloadSpec` (None where a value did not decode)."""

    values: tuple[object, ...]
    issues: tuple[ProtocolIssue, ...] = ()

    def as_dict(self, spec: PayloadSpec) -> dict[str, object]:
        return dict(zip(spec.fields, self.values, strict=False))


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
