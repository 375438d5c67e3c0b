"""Hypothesis strategies for the bytes of the control connection: frames and how they are written.

§3 (intro): commands are "null-terminated ASCII strings"; an end-of-line may replace the NUL
(PROTO-TERMINATOR-EOL; CR LF is open, PROTO-TERMINATOR-CRLF). TCP is a stream, so one command split
across writes or several in one write must be read as the same frames (PROTO-TERMINATOR-NUL). Each
:class:`FramePlan` lists the writes and, per frame the robot should see, what answers it.

Plans are built from *queries* the caller gives (a command text and its success code): commands that
change nothing, so that however an endpoint splits the bytes, nothing runs that the suite did not mean.
"""

from __future__ import annotations

import enum
import itertools
from collections.abc import Sequence
from dataclasses import dataclass

from hypothesis import strategies as st

from conformance.protocol import parse_command
from conformance.strategies._commands import MALFORMED_CODES, SYNTAX_ERROR, UNKNOWN_COMMAND

NUL, LF, CRLF = b"\x00", b"\n", b"\r\n"
#: The rule each terminator is judged by (protocol.yaml; CR LF is ``kind: open``).
TERMINATOR_RULES = {NUL: "PROTO-TERMINATOR-NUL", LF: "PROTO-TERMINATOR-EOL", CRLF: "PROTO-TERMINATOR-CRLF"}


class FrameKind(enum.StrEnum):
    SPLIT = "split"  # one command in 2–5 writes
    COALESCED = "coalesced"  # several commands in one write
    MIXED_TERMINATORS = "mixed-terminators"  # NUL, LF and CR LF in one write
    NO_TERMINATOR = "no-terminator"  # a command left unterminated, then another: one frame
    EMBEDDED_NUL = "embedded-nul"  # a NUL inside a command: two frames
    OVERLONG = "overlong"  # more characters than the robot's command buffer before the terminator


@dataclass(frozen=True)
class Query:
    """A command that changes nothing, as sent, and the code of its success reply."""

    text: str
    code: int


@dataclass(frozen=True)
class ExpectedFrame:
    """One frame the endpoint must see and the codes that may answer it.

    ``requirement`` judges it; ``optional`` frames may get no answer at all (an empty frame, open:
    PROTO-EMPTY-FRAME); ``exact`` is False where the manual names no single code (a malformed
    fragment gets some Table 1 refusal: which one is recorded, not judged).
    """

    text: str
    codes: frozenset[int]
    requirement: str
    optional: bool = False
    exact: bool = True


@dataclass(frozen=True)
class FramePlan:
    kind: FrameKind
    writes: tuple[bytes, ...]
    frames: tuple[ExpectedFrame, ...]

    def __str__(self) -> str:
        shown = " | ".join(repr(w)[2:-1] if len(w) <= 80 else f"<{len(w)} bytes>" for w in self.writes)
        return f"{self.kind.value}: {len(self.writes)} write(s): {shown}"


def _cuts(length: int, pieces: int) -> st.SearchStrategy[list[int]]:
    return st.lists(st.integers(1, length - 1), min_size=pieces - 1, max_size=pieces - 1, unique=True).map(
        sorted
    )


def _split(data: bytes, cuts: Sequence[int]) -> tuple[bytes, ...]:
    bounds = [0, *cuts, len(data)]
    return tuple(data[a:b] for a, b in itertools.pairwise(bounds) if b > a)


def _answered(query: Query, requirement: str = "PROTO-TERMINATOR-NUL") -> ExpectedFrame:
    return ExpectedFrame(query.text, frozenset({query.code}), requirement)


def fragment_frame(text: str, queries: Sequence[Query], known: frozenset[str]) -> ExpectedFrame:
    """What a frame of ``text`` gets: a query's reply when it is one (with or without its empty
    parentheses, PROTO-COMMAND-NO-PARENS), nothing or [1001] when empty (PROTO-EMPTY-FRAME, open), else
    a refusal — [1001] for an unknown name, [1002] for a parenthesis omitted (Table 1), some Table 1
    code for a fragment the manual does not classify."""
    stripped = text.strip()
    if stripped == "":
        return ExpectedFrame(
            text, frozenset({UNKNOWN_COMMAND}), "PROTO-EMPTY-FRAME", optional=True, exact=False
        )
    for query in queries:
        bare = query.text[:-2] if query.text.endswith("()") else None
        if text == query.text or (bare is not None and text == bare):
            rule = "PROTO-TERMINATOR-NUL" if text == query.text else "PROTO-COMMAND-NO-PARENS"
            return ExpectedFrame(text, frozenset({query.code}), rule)
    parsed = parse_command(text)
    if parsed.command is not None and not parsed.issues and parsed.command.name.lower() not in known:
        return ExpectedFrame(text, frozenset({UNKNOWN_COMMAND}), "PROTO-UNKNOWN-COMMAND")
    rules = {issue.rule.value for issue in parsed.issues}
    if parsed.command is not None and rules == {"unbalanced-parentheses"}:
        return ExpectedFrame(text, frozenset({SYNTAX_ERROR}), "PROTO-SYNTAX-ERROR")
    return ExpectedFrame(text, MALFORMED_CODES, "PROTO-UNKNOWN-COMMAND", exact=False)


def frame_plans(
    queries: Sequence[Query], known_names: frozenset[str], max_length: int
) -> st.SearchStrategy[FramePlan]:
    """Every kind of plan, over ``queries``; ``known_names`` (lower case) are the commands of the spec;
    ``max_length`` is the command length the over-long plan exceeds (protocol.yaml framing)."""
    if not queries:
        return st.nothing()
    pick = st.sampled_from(list(queries))

    def split(query: Query) -> st.SearchStrategy[FramePlan]:
        data = query.text.encode("ascii") + NUL
        return st.integers(2, min(5, len(data))).flatmap(
            lambda pieces: _cuts(len(data), pieces).map(
                lambda cuts: FramePlan(FrameKind.SPLIT, _split(data, cuts), (_answered(query),))
            )
        )

    coalesced = st.lists(pick, min_size=2, max_size=6).map(
        lambda chosen: FramePlan(
            FrameKind.COALESCED,
            (b"".join(q.text.encode("ascii") + NUL for q in chosen),),
            tuple(_answered(q) for q in chosen),
        )
    )

    def mixed(chosen: list[tuple[Query, bytes]]) -> FramePlan:
        data = b"".join(q.text.encode("ascii") + end for q, end in chosen)
        frames = tuple(_answered(q, TERMINATOR_RULES[end]) for q, end in chosen)
        return FramePlan(FrameKind.MIXED_TERMINATORS, (data,), frames)

    terminators = st.sampled_from([NUL, LF, CRLF])
    mixed_plans = st.lists(st.tuples(pick, terminators), min_size=2, max_size=5).map(mixed)

    def unterminated(pair: tuple[Query, Query]) -> FramePlan:
        first, second = pair
        text = first.text + second.text
        frame = ExpectedFrame(text, MALFORMED_CODES, "PROTO-TERMINATOR-NUL", exact=False)
        writes = (first.text.encode("ascii"), second.text.encode("ascii") + NUL)
        return FramePlan(FrameKind.NO_TERMINATOR, writes, (frame,))

    no_terminator = st.tuples(pick, pick).map(unterminated)

    def embedded(query: Query) -> st.SearchStrategy[FramePlan]:
        def at(position: int) -> FramePlan:
            head, tail = query.text[:position], query.text[position:]
            data = head.encode("ascii") + NUL + tail.encode("ascii") + NUL
            frames = (fragment_frame(head, queries, known_names), fragment_frame(tail, queries, known_names))
            return FramePlan(FrameKind.EMBEDDED_NUL, (data,), frames)

        return st.integers(1, len(query.text) - 1).map(at)

    def overlong(extra: int, pieces: int, then: Query) -> st.SearchStrategy[FramePlan]:
        data = b"X" * (max_length + extra) + NUL
        frame = ExpectedFrame(f"<{max_length + extra} characters>", frozenset({3003}), "CODE-3003")
        return _cuts(len(data), pieces).map(
            lambda cuts: FramePlan(
                FrameKind.OVERLONG,
                (*_split(data, cuts), then.text.encode("ascii") + NUL),
                (frame, _answered(then)),
            )
        )

    overlong_plans = st.tuples(st.integers(1, max_length), st.integers(1, 4), pick).flatmap(
        lambda item: overlong(*item)
    )
    return st.one_of(
        pick.flatmap(split),
        coalesced,
        mixed_plans,
        no_terminator,
        pick.flatmap(embedded),
        overlong_plans,
    )


def explicit_frame_plans(
    queries: Sequence[Query], known_names: frozenset[str], max_length: int
) -> list[FramePlan]:
    """One plan of each kind, run before Hypothesis draws: a command split inside its name and before
    its terminator, three coalesced, every terminator in one write (NUL, LF, CR LF, NUL), one left
    unterminated, a NUL just before the parentheses, and one character more than the limit."""
    if len(queries) < 3:
        return []
    first, second, third = queries[0], queries[1], queries[2]
    data = first.text.encode("ascii") + NUL
    mixed = [(first, NUL), (second, LF), (third, CRLF), (first, NUL)]
    head = first.text[:-2] if first.text.endswith("()") else first.text[:1]
    long_data = b"X" * (max_length + 1) + NUL
    return [
        FramePlan(FrameKind.SPLIT, _split(data, [3, len(data) - 1]), (_answered(first),)),
        FramePlan(
            FrameKind.COALESCED,
            (b"".join(q.text.encode("ascii") + NUL for q in (first, second, third)),),
            tuple(_answered(q) for q in (first, second, third)),
        ),
        FramePlan(
            FrameKind.MIXED_TERMINATORS,
            (b"".join(q.text.encode("ascii") + end for q, end in mixed),),
            tuple(_answered(q, TERMINATOR_RULES[end]) for q, end in mixed),
        ),
        FramePlan(
            FrameKind.NO_TERMINATOR,
            (first.text.encode("ascii"), second.text.encode("ascii") + NUL),
            (ExpectedFrame(first.text + second.text, MALFORMED_CODES, "PROTO-TERMINATOR-NUL", exact=False),),
        ),
        FramePlan(
            FrameKind.EMBEDDED_NUL,
            (head.encode("ascii") + NUL + first.text[len(head) :].encode("ascii") + NUL,),
            (
                fragment_frame(head, queries, known_names),
                fragment_frame(first.text[len(head) :], queries, known_names),
            ),
        ),
        FramePlan(
            FrameKind.OVERLONG,
            (*_split(long_data, [len(long_data) // 2]), second.text.encode("ascii") + NUL),
            (
                ExpectedFrame(f"<{max_length + 1} characters>", frozenset({3003}), "CODE-3003"),
                _answered(second),
            ),
        ),
    ]
