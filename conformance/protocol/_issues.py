"""Typed protocol issues: every departure from the TCP/Text API grammar names the rule it breaks.

Like h11's split between local and remote protocol errors, decoders never raise on bad input from the
peer: they report :class:`ProtocolIssue` values and let the caller (a check, or the emulator) decide what
the issue means. The rule ids are stable; they are what reports and checks refer to.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass


class IssueRule(enum.Enum):
    """The grammar rule an issue breaks; the value is the stable rule id."""

    # Framing (chapter §3: NUL-terminated ASCII strings; an end-line may replace NUL from a client).
    FRAME_TOO_LONG = "frame-too-long"
    FRAME_UNTERMINATED = "frame-unterminated"
    NOT_ASCII = "not-ascii"
    CONTROL_CHARACTER = "control-character"
    # Robot messages (§3.2: "[4-digit code][text or comma-separated return values]").
    MISSING_BRACKETS = "missing-brackets"
    CODE_NOT_FOUR_DIGITS = "code-not-four-digits"
    BLANK_BETWEEN_BRACKETS = "blank-between-brackets"
    TRAILING_BYTES = "trailing-bytes"
    # Payloads (§3.2: integers or IEEE-754 floats with at most nine decimals; §3.2.3: no blanks).
    FIELD_COUNT = "field-count"
    NOT_AN_INTEGER = "not-an-integer"
    NOT_A_NUMBER = "not-a-number"
    TOO_MANY_DECIMALS = "too-many-decimals"
    BLANK_IN_PAYLOAD = "blank-in-payload"
    EMPTY_FIELD = "empty-field"
    VALUE_NOT_ALLOWED = "value-not-allowed"
    NOT_A_TIMESTAMP = "not-a-timestamp"
    # Commands (§3.1.3: Name, Name(), Name(a,b) with optional blanks after commas; '-' prefix).
    EMPTY_COMMAND = "empty-command"
    BAD_COMMAND_NAME = "bad-command-name"
    UNBALANCED_PARENTHESES = "unbalanced-parentheses"
    TEXT_AFTER_ARGUMENTS = "text-after-arguments"
    MISSING_COMMA = "missing-comma"


@dataclass(frozen=True)
class ProtocolIssue:
    """One departure from the grammar: which rule, what was seen, and where (offset in the frame)."""

    rule: IssueRule
    detail: str
    offset: int | None = None

    def __str__(self) -> str:
        where = f" at offset {self.offset}" if self.offset is not None else ""
        return f"{self.rule.value}{where}: {self.detail}"
