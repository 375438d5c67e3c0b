"""Matching received messages against an ``expect`` step: pure, usable offline (a capture, a test).

Items are matched in order from the start of the window; other messages may come between them unless
the step says ``nothing_else``. The members of an ``any_order`` group may come in any order among
themselves. An ``optional`` message is never missing (the manual leaves its presence open).
"""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

from conformance.transcripts._model import AnyOrder, FieldMatch, Item, MessageMatch


class Observed(Protocol):
    """What the matcher reads of a received message (the transport's ReceivedMessage has these)."""

    @property
    def code(self) -> int | None: ...

    @property
    def body(self) -> str | None: ...


@dataclass(frozen=True)
class Message:
    """A received message for offline matching."""

    code: int | None
    body: str | None


@dataclass(frozen=True)
class MatchResult:
    """How a window of messages met a step: ``matched`` maps each found matcher to its position."""

    complete: bool  # every non-optional item found
    missing: tuple[MessageMatch, ...]
    matched: tuple[tuple[MessageMatch, int], ...]
    extra: tuple[int, ...]  # positions of messages no item took (a verdict only with nothing_else)
    end: int  # one past the last message taken (where the next step's window starts)


def field_matches(matcher: FieldMatch, value: str) -> bool:
    """One payload field: exact text (blanks around it are the codec's business), number, regex."""
    if matcher.kind == "any":
        return True
    if matcher.kind == "exact":
        return value.strip() == matcher.text.strip()
    if matcher.kind == "regex":
        return re.fullmatch(matcher.text, value.strip()) is not None
    try:
        number = float(value)
    except ValueError:
        return False
    return math.isfinite(number) and abs(number - matcher.number) <= matcher.tolerance + 1e-12


def message_matches(matcher: MessageMatch, message: Observed) -> bool:
    """``message`` has the matcher's code and a payload that meets every field matcher."""
    if message.code != matcher.code:
        return False
    body = message.body if message.body is not None else ""
    if matcher.text is not None:
        return body == matcher.text
    if matcher.regex is not None:
        return re.fullmatch(matcher.regex, body) is not None
    values = body.split(",") if body != "" else []
    if matcher.payload is not None:
        if len(values) != len(matcher.payload):
            return False
        return all(field_matches(m, v) for m, v in zip(matcher.payload, values, strict=True))
    for position, _name, field_matcher in matcher.fields:
        if position < 0 or position >= len(values) or not field_matches(field_matcher, values[position]):
            return False
    return True


def match_items(items: Sequence[Item], messages: Sequence[Observed], *, exact: bool = False) -> MatchResult:
    """Match ``items`` against ``messages``; ``exact`` (nothing_else) takes them without gaps.

    Greedy: each item takes the first fitting message after the previous item's (an any-order group
    takes, for each member, the first fitting message after the group's start not already taken).
    """
    taken: set[int] = set()
    matched: list[tuple[MessageMatch, int]] = []
    missing: list[MessageMatch] = []
    position = 0

    def find(matcher: MessageMatch, start: int) -> int | None:
        for index in range(start, len(messages)):
            if index in taken:
                continue
            if message_matches(matcher, messages[index]):
                return index
            if exact and not matcher.optional:
                # nothing else: the next untaken message must be this one.
                return None
        return None

    for item in items:
        members = item.members if isinstance(item, AnyOrder) else (item,)
        group_end = position
        for member in members:
            if isinstance(item, AnyOrder) and exact:
                index = _find_anywhere(member, messages, position, taken)
            else:
                index = find(member, position if isinstance(item, AnyOrder) else group_end)
            if index is None:
                if not member.optional:
                    missing.append(member)
                continue
            taken.add(index)
            matched.append((member, index))
            group_end = max(group_end, index + 1)
        position = group_end
    end = max((index + 1 for _m, index in matched), default=0)
    extra = tuple(i for i in range(len(messages)) if i not in taken)
    return MatchResult(not missing, tuple(missing), tuple(matched), extra, end)


def _find_anywhere(
    matcher: MessageMatch, messages: Sequence[Observed], start: int, taken: set[int]
) -> int | None:
    for index in range(start, len(messages)):
        if index not in taken and message_matches(matcher, messages[index]):
            return index
    return None


def shown(message: Observed) -> str:
    """A received message as a report shows it, its control characters escaped."""
    code = message.code
    body = message.body if message.body is not None else ""
    text = f"[{code:04d}][{body}]" if code is not None else repr(getattr(message, "raw", b"?"))
    text = "".join(ch if ch.isprintable() else f"\\x{ord(ch):02x}" for ch in text)
    return text if len(text) <= 100 else text[:97] + "..."


def describe_window(messages: Sequence[Observed], limit: int = 8) -> str:
    if not messages:
        return "nothing"
    listed = [shown(m) for m in messages[:limit]]
    more = len(messages) - limit
    return ", ".join(listed) + (f" and {more} more" if more > 0 else "")
