"""Checks on how the frames of a write are answered (§3: a command ends at NUL, or at an end-line)."""

from __future__ import annotations

from collections.abc import Collection, Mapping, Sequence
from typing import TYPE_CHECKING, Protocol

from conformance.checks._findings import Deviation, Finding
from conformance.checks._invocations import is_refusal
from conformance.checks._observed import Observed
from conformance.checks._registry import check
from conformance.transcript import TranscriptEntry

if TYPE_CHECKING:
    from conformance.spec import CodeSpec


class FrameExpectation(Protocol):
    """One frame a write holds and what may answer it (``conformance.strategies.ExpectedFrame`` fits).

    ``optional``: the frame may go unanswered (an empty frame, PROTO-EMPTY-FRAME is open); ``exact``
    False: the manual names no single code for it, so any Table 1 refusal answers it.
    """

    @property
    def text(self) -> str: ...

    @property
    def codes(self) -> Collection[int]: ...

    @property
    def requirement(self) -> str: ...

    @property
    def optional(self) -> bool: ...

    @property
    def exact(self) -> bool: ...


def _code(observed: Observed) -> int | None:
    return observed.message.code if observed.message is not None else None


def _shown(observed: Observed) -> str:
    """As a report shows a received message: ``[2007][0,0,…]`` (cut short), or its raw bytes."""
    message = observed.message
    text = f"[{message.code:04d}][{message.body}]" if message is not None else repr(observed.raw[:60])
    return text if len(text) <= 80 else text[:77] + "..."


@check(
    judges=("PROTO-TERMINATOR-*", "PROTO-EMPTY-FRAME", "PROTO-COMMAND-NO-PARENS", "PROTO-UNKNOWN-COMMAND",
            "PROTO-SYNTAX-ERROR", "PROTO-MAX-LENGTH", "CODE-3003"),
    enforces=("protocol.framing@client",),
)  # fmt: skip
def frames_answered_in_order(
    frames: Sequence[FrameExpectation],
    replies: Sequence[Observed],
    codes: Mapping[int, CodeSpec],
    write: str,
    kind: str,
    extra_requirement: str = "PROTO-TERMINATOR-NUL",
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """The frames of a write are answered one by one, in order, and nothing else answers the write.

    §3: "Each command must end with the NUL character", and "an end-line may replace the NUL"; a frame
    is one command, so a write split over several sends, or several commands in one send, get one reply
    per frame in the order the frames came. ``replies`` are the write's replies (events and periodic
    codes left out). The first mismatch is reported (the order is lost after it): a frame whose place
    the next frame's reply took got no reply at all. More replies than frames is a deviation on
    ``extra_requirement``.
    """
    queue = list(replies)
    answered: list[int] = []  # codes of the frames answered so far (where a missing one belongs)
    for position, frame in enumerate(frames, start=1):
        reply = queue[0] if queue else None
        code = _code(reply) if reply is not None else None
        if code is not None and code in frame.codes:
            answered.append(code)
            queue.pop(0)
            continue
        if frame.optional:
            continue
        if code is not None and not frame.exact and is_refusal(code, codes):
            answered.append(code)
            queue.pop(0)
            continue
        later = [f for f in frames[position:] if code is not None and code in f.codes]
        dropped = reply is None or bool(later)
        wanted = " or ".join(f"[{c}]" for c in sorted(frame.codes))
        before = f"[{answered[-1]}] then " if dropped and answered else ""
        if reply is None:
            observed = "no reply"
        elif dropped:
            observed = f"no reply (the next was {code})"
        else:
            observed = _shown(reply)
        return [
            Deviation(
                requirement=frame.requirement,
                expected=f"{before}{wanted}: frame {position} of {len(frames)} ({frame.text!r}) answered",
                observed=observed,
                message=f"a {kind} write was not answered frame by frame: {write}",
                transcript=transcript,
            )
        ]
    if queue:
        return [
            Deviation(
                requirement=extra_requirement,
                expected=f"{len(frames)} replies (one per frame)",
                observed=f"{len(replies)} replies: {[_shown(m) for m in replies][:6]}",
                message=f"a {kind} write got more replies than it has frames: {write}",
                transcript=transcript,
            )
        ]
    return []
