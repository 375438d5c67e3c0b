"""Robot messages ``[dddd][body]`` and their payloads (chapter §3.2).

§3.2: "All responses and messages from the robot are formatted as ASCII strings in the following
structure: [4-digit code][text message OR comma-separated return values]". The body is either a
descriptive text (subject to change: only the code is normative) or comma-separated return values,
"either integers or IEEE-754 floating-point numbers with up to nine decimal places". §3.2.3: "there are
no blank spaces in any of these messages".
"""

from __future__ import annotations

import enum
import operator
import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from itertools import cycle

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


_new = object.__new__


def _robot_message(code: int, body: str) -> RobotMessage:
    """``RobotMessage(code, body)`` without the frozen ``__init__``'s ``object.__setattr__`` calls."""
    message = _new(RobotMessage)
    fields = message.__dict__
    fields["code"] = code
    fields["body"] = body
    return message


#: A frame with nothing to report: "[", four ASCII digits, "][", printable ASCII, "]" (§3.2). Such a
#: frame has no non-ASCII or control byte, its code is four digits, nothing stands between the brackets
#: and the body runs to its last byte, the last "]": exactly the frames the rules below pass silently.
_WELL_FORMED = re.compile(rb"\[([0-9]{4})\]\[([ -~]*)\]").fullmatch
_NON_ASCII = re.compile(b"[\x80-\xff]").search
_CONTROL = re.compile(b"[\x00-\x1f\x7f]").search


def well_formed_message(frame: bytes) -> RobotMessage | None:
    """The message of a frame that breaks no rule of §3.2, or None (then :func:`parse_message` says why)."""
    match = _WELL_FORMED(frame)
    if match is None:
        return None
    return _robot_message(int(match[1]), match[2].decode("ascii"))


def _check_text(frame: bytes, issues: list[ProtocolIssue]) -> str:
    # §3: ASCII strings; the first offending byte of each kind is reported.
    non_ascii = _NON_ASCII(frame)
    if non_ascii is not None:
        offset = non_ascii.start()
        issues.append(ProtocolIssue(IssueRule.NOT_ASCII, f"byte 0x{frame[offset]:02x} is not ASCII", offset))
    control = _CONTROL(frame)
    if control is not None:
        offset = control.start()
        byte = frame[offset]
        issues.append(
            ProtocolIssue(IssueRule.CONTROL_CHARACTER, f"control byte 0x{byte:02x} in a message", offset)
        )
    return frame.decode("ascii", errors="replace")


def _parsed(message: RobotMessage) -> ParsedMessage:
    """``ParsedMessage(message)`` without the frozen ``__init__``'s ``object.__setattr__`` calls."""
    parsed = _new(ParsedMessage)
    fields = parsed.__dict__
    fields["message"] = message
    fields["issues"] = ()
    return parsed


#: The frame parsed last and what it gave: several checks of one message each read its frame
#: (``message_grammar``, ``no_blanks_on_monitoring_port``), so a pass that judges one message at a time
#: parses each frame once. A pure function's memo; the key is an immutable copy of the frame.
_last_parsed: tuple[bytes, ParsedMessage] | None = None


def parse_message(frame: bytes) -> ParsedMessage:
    """Read one frame (without its NUL) as ``[dddd][body]``, reporting every departure from §3.2.

    The body runs to the *last* ``]`` of the frame, as the vendor client reads it, so that a JSON-ish
    payload with brackets stays intact; anything after that bracket is a trailing-bytes issue.
    """
    global _last_parsed
    last = _last_parsed
    if last is not None and last[0] == frame:
        return last[1]
    key = frame if type(frame) is bytes else bytes(frame)
    parsed = _parse_message(key)
    _last_parsed = (key, parsed)
    return parsed


def _parse_message(frame: bytes) -> ParsedMessage:
    message = well_formed_message(frame)
    if message is not None:
        return _parsed(message)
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


@dataclass(frozen=True, eq=False)
class DecodedPayload:
    """Return values decoded per a :class:`PayloadSpec` (None where a value did not decode).

    Equal to any decoded payload with the same values and issues, whichever way it was decoded (a body
    the compiled pattern accepts converts its values when they are first read).
    """

    values: tuple[object, ...]
    issues: tuple[ProtocolIssue, ...] = ()

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, DecodedPayload):
            return NotImplemented
        return self.values == other.values and self.issues == other.issues

    def __hash__(self) -> int:
        return hash((self.values, self.issues))

    def as_dict(self, spec: PayloadSpec) -> dict[str, object]:
        return dict(zip(spec.fields, self.values, strict=False))


_NESTING = re.compile(r'["\[\]{}]').search


def split_fields(body: str) -> list[str]:
    """Split a body on the commas that are not inside brackets, braces or double quotes."""
    if _NESTING(body) is None:
        return body.split(",")  # nothing nests: every comma separates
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

    A body that breaks no rule is decoded by the spec's compiled parser (:class:`_CompiledSpec`, one
    regular expression and one conversion per field); any other body goes through the rules one by
    one, which name every departure.
    """
    if spec.text is not None:
        return _decoded((body,))
    if body:
        entry = _BY_ID.get(id(spec))
        compiled = entry[1] if entry is not None and entry[0] is spec else _compiled(spec)
        match = compiled.match
        if match is not None and match(body) is not None:
            return _ValidatedPayload.of(body, compiled)
    return _decode_rule_by_rule(body, spec)


def _decoded(values: tuple[object, ...]) -> DecodedPayload:
    """``DecodedPayload(values)`` (no issues) without the frozen ``__init__``'s ``object.__setattr__``."""
    decoded = _new(DecodedPayload)
    fields = decoded.__dict__
    fields["values"] = values
    fields["issues"] = ()
    return decoded


class _ValidatedPayload(DecodedPayload):
    """A body the compiled pattern accepts: it breaks no rule, so it has no issue; its values are
    converted when first read (judging a stream needs the verdict, rarely every number). Shown as
    the :class:`DecodedPayload` it equals."""

    def __repr__(self) -> str:
        return f"DecodedPayload(values={self.values!r}, issues=())"

    @classmethod
    def of(cls, body: str, compiled: _CompiledSpec) -> _ValidatedPayload:
        # The frozen ``__init__`` is skipped (its ``object.__setattr__`` per field is most of the cost).
        payload = _new(cls)
        fields = payload.__dict__
        fields["issues"] = ()
        fields["_body"] = body
        fields["_compiled"] = compiled
        return payload

    @property  # the same tuple as the field, computed once
    def values(self) -> tuple[object, ...]:
        fields = self.__dict__
        values = fields.get("_values")
        if values is None:
            values = fields["_values"] = fields["_compiled"].values(fields["_body"])
        return values  # type: ignore[no-any-return]


def _decode_rule_by_rule(body: str, spec: PayloadSpec) -> DecodedPayload:
    """Every rule of §3.2/§3.2.3 on every field, each departure an issue (the path of faulty bodies)."""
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


# ------------------------------------------------------------------------------------------------------
# Compiled payload parsers: one per PayloadSpec, built on first use
# ------------------------------------------------------------------------------------------------------

_DIGITS = "[0-9]{1,300}"  # ASCII digits; at most 300, so no float overflows and no int hits the digit limit
#: The text of a field of each type that breaks no rule (§3.2, §3.2.3: no blanks, nothing empty);
#: anything else, even valid text such as an exponent form, is left to the rule-by-rule path.
_CLEAN_TOKEN: dict[FieldType, str] = {
    FieldType.INT: f"[+-]?{_DIGITS}",
    FieldType.TIMESTAMP: rf"\+?{_DIGITS}",  # non-negative (§3.2.3 example)
    # "up to nine decimal places" (§3.2), plain decimal form only
    FieldType.FLOAT: rf"[+-]?(?:{_DIGITS}(?:\.[0-9]{{0,9}})?|\.[0-9]{{1,9}})",
    FieldType.CONF: rf"(?:\*|[+-]?{_DIGITS})",
    # printable ASCII but blank, comma, quote, brackets and braces (which would nest in split_fields)
    FieldType.STRING: r"[!#-+\--Z\\^-z|~]*",
}


def _conf(token: str) -> object:
    return "*" if token == "*" else int(token)


_CONVERT: dict[FieldType, Callable[[str], object]] = {
    FieldType.INT: int,
    FieldType.TIMESTAMP: int,
    FieldType.FLOAT: float,
    FieldType.CONF: _conf,
    FieldType.STRING: str,
    FieldType.TEXT: str,
}
_INT_VALUED = frozenset({FieldType.INT, FieldType.TIMESTAMP, FieldType.CONF})


def _allowed_token(kind: FieldType, allowed: tuple[int, ...]) -> str:
    """The clean text of an integer field whose value is one of ``allowed`` (codes.yaml ``values``):
    exactly the tokens ``int()`` reads as an allowed value (signs and leading zeros included)."""
    choices = []
    for value in sorted(set(allowed)):
        # At most 300 digits in all, as the clean integer token (_DIGITS).
        zeros = f"0{{0,{300 - len(str(abs(value)))}}}"
        if value > 0:
            choices.append(rf"\+?{zeros}{value}")
        elif value < 0:
            choices.append(rf"-{zeros}{-value}")
        else:
            choices.append(r"[+-]?0{1,300}")
    if kind is FieldType.TIMESTAMP:  # non-negative (§3.2.3): no "-" even before a zero
        choices = [c.replace("[+-]?", r"\+?") for c in choices if not c.startswith("-")]
    if kind is FieldType.CONF:
        choices.insert(0, r"\*")
    return "(?:" + "|".join(choices) + ")" if choices else "(?!)"


class _CompiledSpec:
    """The fast reading of one spec: one regular expression for a body that breaks no rule.

    :meth:`conforms` is true only for bodies the rule-by-rule path finds nothing to report in (it is
    false for some such bodies too, e.g. exponent forms: the caller then takes that path). The field
    count, the types, at most nine decimals, no blank, nothing empty, the minimum repeat count and the
    listed values of integer fields are all in the pattern. :meth:`values` converts an accepted body:
    ``int``/``float`` of the same text, the same strings, as the rules produce them.
    """

    def __init__(self, spec: PayloadSpec) -> None:
        #: fullmatch of the pattern, or None when the spec has none (JSON, text before the last field)
        self.match: Callable[[str], re.Match[str] | None] | None = None
        self._group = len(spec.types)
        self._repeat = spec.repeat
        self._maxsplit = -1
        self._converters = tuple(_CONVERT.get(kind, str) for kind in spec.types)
        self._single = self._converters[0] if len(set(self._converters)) == 1 else None
        tokens: list[str | None] = []
        for name, kind in zip(spec.fields, spec.types, strict=True):
            allowed = spec.values.get(name.split("[", 1)[0]) if kind in _INT_VALUED else None
            tokens.append(_allowed_token(kind, allowed) if allowed is not None else _CLEAN_TOKEN.get(kind))
        if not spec.repeat and spec.types and spec.types[-1] is FieldType.TEXT:
            # A trailing text field keeps its commas and its blanks: the rest of the body, whatever it is.
            tokens[-1] = "(?s:.*)"
            self._maxsplit = len(spec.types) - 1
        if not tokens or any(token is None for token in tokens):
            return  # JSON, or text before the last field: the rule-by-rule path only
        group = ",".join(str(token) for token in tokens)
        if spec.repeat:
            more = f"{{{spec.min_count - 1},}}" if spec.min_count > 1 else "*"
            pattern = f"{group}(?:,{group}){more}"
        else:
            pattern = group
        self.match = re.compile(pattern).fullmatch

    def conforms(self, body: str) -> bool:
        return self.match is not None and self.match(body) is not None

    def values(self, body: str) -> tuple[object, ...]:
        """The values of a body :meth:`conforms` accepted."""
        tokens = body.split(",", self._maxsplit)
        if self._single is not None:
            return tuple(map(self._single, tokens))
        if self._repeat:
            return tuple(map(operator.call, cycle(self._converters), tokens))
        return tuple(map(operator.call, self._converters, tokens))

    def decode(self, body: str) -> tuple[object, ...] | None:
        """The values of a body that breaks no rule, or None (then the rule-by-rule path says why)."""
        return self.values(body) if self.conforms(body) else None


#: Compiled parsers by the identity of the spec (the entry keeps the spec alive, so an id is never
#: reused while cached) and by its content (specs rebuilt per message, as ``CodeSpec.payload_spec()``
#: does, share one parser). Both are bounded. A spec's ``values`` mapping is read when it is compiled:
#: a PayloadSpec is frozen, and so must its mapping be.
_BY_ID: dict[int, tuple[PayloadSpec, _CompiledSpec]] = {}
_BY_CONTENT: dict[object, _CompiledSpec] = {}
_CACHE_SIZE = 1024


def _compiled(spec: PayloadSpec) -> _CompiledSpec:
    entry = _BY_ID.get(id(spec))
    if entry is not None and entry[0] is spec:
        return entry[1]
    key = (
        spec.fields,
        spec.types,
        spec.repeat,
        spec.min_count,
        tuple((name, tuple(allowed)) for name, allowed in spec.values.items()),
    )
    compiled = _BY_CONTENT.get(key)
    if compiled is None:
        if len(_BY_CONTENT) >= _CACHE_SIZE:
            _BY_CONTENT.clear()
        compiled = _BY_CONTENT[key] = _CompiledSpec(spec)
    if len(_BY_ID) >= _CACHE_SIZE:
        _BY_ID.clear()
    _BY_ID[id(spec)] = (spec, compiled)
    return compiled
