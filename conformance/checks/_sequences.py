"""Checks on the steps of the documented sequences (specs/safety.yaml; chapter §3.3)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

from conformance.checks._findings import Deviation, Finding, Note
from conformance.checks._registry import check
from conformance.checks._values import values_of
from conformance.protocol import RobotMessage
from conformance.transcript import TranscriptEntry


class ExpectedLike(Protocol):
    """What a step expects of one message (``conformance.spec.ExpectedMessage`` fits)."""

    @property
    def code(self) -> int: ...

    @property
    def payload(self) -> tuple[str, ...] | None: ...

    @property
    def optional(self) -> bool: ...


@dataclass(frozen=True)
class ExpectedMessage:
    """A message a step must produce: its code and, when given, its return values (as text).

    ``alternates`` are codes another source gives for the same message (errata, e.g. I-1: [3081] or
    [3086] for a connection drop): seeing one is a note. An ``optional`` message whose presence the
    manual leaves open is a note when missing.
    """

    code: int
    payload: tuple[str, ...] | None = None
    alternates: tuple[int, ...] = ()
    optional: bool = False

    def __str__(self) -> str:
        return describe_expected(self)


def describe_expected(item: ExpectedLike) -> str:
    body = ",".join(item.payload) if item.payload is not None else "…"
    return f"[{item.code}][{body}]"


def _matches(item: ExpectedLike, message: RobotMessage, code: int) -> bool:
    if message.code != code:
        return False
    return item.payload is None or values_of(message) == [str(value).strip() for value in item.payload]


@check(
    judges=("SEQ-*", "PROTO-*", "CMD-*", "CODE-*", "MON-*"),
    enforces=("safety.expect@control", "safety.expect@monitoring"),
)
def sequence_step_conformance(
    expected: Sequence[ExpectedLike],
    observed: Sequence[RobotMessage],
    any_order: bool,
    requirement: str,
    step: str,
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """A step of a documented sequence produces its expected messages, in order unless any order is allowed.

    §3.3: e.g. E-Stop "sends the message [3070][1], along with the messages [2044] … and [2004] …": the
    manual joins them with "along with" only, so the spec marks them ``any_order``. Other messages may be
    interleaved (status, monitoring data).
    """
    used: set[int] = set()
    missing: list[ExpectedLike] = []
    alternates: list[str] = []
    absent_optional: list[ExpectedLike] = []
    cursor = 0
    for item in expected:
        start = 0 if any_order else cursor
        index = _find(item, observed, used, start, item.code)
        alternate_code: int | None = None
        if index is None:
            for code in tuple(getattr(item, "alternates", ()) or ()):
                index = _find(item, observed, used, start, code)
                if index is not None:
                    alternate_code = code
                    break
        if index is None:
            (absent_optional if item.optional else missing).append(item)
            continue
        used.add(index)
        if not any_order:
            cursor = index + 1
        if alternate_code is not None:
            alternates.append(f"{observed[index]} instead of {describe_expected(item)}")
    findings: list[Finding] = []
    seen = " ".join(str(m) for m in observed[:12]) or "nothing"
    if missing:
        order = "in any order" if any_order else "in this order"
        findings.append(
            Deviation(
                requirement=requirement,
                expected=f"{step}: {' '.join(describe_expected(item) for item in expected)} ({order})",
                observed=seen,
                message=f"{step}: missing {' '.join(describe_expected(item) for item in missing)}",
                transcript=transcript,
            )
        )
    for text in alternates:
        findings.append(
            Note(requirement=requirement, observed=text, message=f"{step}: the other reading's code was sent")
        )
    for item in absent_optional:
        findings.append(
            Note(
                requirement=requirement,
                observed=seen,
                message=f"{step}: {describe_expected(item)} (left open by the manual) not sent",
            )
        )
    return findings


def _find(
    item: ExpectedLike, observed: Sequence[RobotMessage], used: set[int], start: int, code: int
) -> int | None:
    for index in range(start, len(observed)):
        if index not in used and _matches(item, observed[index], code):
            return index
    return None


@check(judges=("SEQ-*", "PROTO-*", "CMD-*"), enforces=("safety.connection@step",))
def sequence_connection_closed(
    closed: bool,
    waited_s: float,
    requirement: str,
    step: str,
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """The robot closes the control connection where the sequence says it does.

    §3.3.6: "If the connection watchdog is enabled and the robot does not receive a ConnectionWatchdog
    message before the established timeout, the robot will drop the TCP connection".
    """
    if closed:
        return []
    return [
        Deviation(
            requirement=requirement,
            expected=f"{step}: the robot closes the control connection",
            observed=f"the connection was still open {waited_s:g} s after the step's messages",
            message=f"{step}: the control connection was not closed",
            transcript=transcript,
        )
    ]


#: Two joint positions closer than this (degrees) are the same posture (the [2026] values' rounding).
STANDSTILL_TOLERANCE_DEG = 1e-3


@check(judges=("SEQ-*", "PROTO-*"), enforces=("safety.motion@step",))
def sequence_motion_stopped(
    samples: Sequence[Sequence[float]],
    requirement: str,
    step: str,
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """The robot stands still once the step's messages are there: its joint positions no longer change.

    §3.3.6: "If the robot detects that the TCP connection has dropped while it is moving, it will
    immediately stop the motion". ``samples`` are joint positions of successive [2026] messages taken
    after the step's messages; fewer than two cannot be judged (a note).
    """
    if len(samples) < 2:
        return [
            Note(
                requirement=requirement,
                observed="fewer than two [2026] after the step",
                message=f"{step}: standstill not judged",
            )
        ]
    first = samples[0]
    for later in samples[1:]:
        moved = max((abs(a - b) for a, b in zip(first, later, strict=False)), default=0.0)
        if moved > STANDSTILL_TOLERANCE_DEG:
            return [
                Deviation(
                    requirement=requirement,
                    expected=f"{step}: the robot stops at once (joint positions of [2026] unchanged)",
                    observed=f"joints moved by {moved:.3f} deg between {list(first)} and {list(later)}",
                    message=f"{step}: the robot was still moving",
                    transcript=transcript,
                )
            ]
    return []


@check(judges=("SEQ-*", "PROTO-*", "CMD-*", "CODE-*", "MON-*"))
def message_not_sent(
    forbidden: Sequence[ExpectedLike],
    observed: Sequence[RobotMessage],
    requirement: str,
    during: str,
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """A message that a rule rules out for a stretch of the exchange does not come during it.

    MC › PauseMotion: queued motion waits while paused (its [3030][n] only after ResumeMotion); §3.3.1:
    the motion queue error mode clears never runs; Table 2: the banner [3000] is "Sent only at initial
    connection"; RC › SetCtrlPortMonitoring(0): no more monitoring data on the control port.
    """
    sent = [message for message in observed for item in forbidden if _matches(item, message, item.code)]
    if not sent:
        return []
    more = f" (+{len(sent) - 3})" if len(sent) > 3 else ""
    return [
        Deviation(
            requirement=requirement,
            expected=f"no {' '.join(describe_expected(item) for item in forbidden)} {during}",
            observed=" ".join(str(message) for message in sent[:3]) + more,
            message=f"{describe_expected(forbidden[0])} came {during}",
            transcript=transcript,
        )
    ]
