"""What the checks judge: messages as observed on a port, from a live channel or from a transcript.

Checks never import the transport; they accept anything shaped like ``conformance.transport``'s
``ReceivedMessage`` (the :class:`Observed` protocol). :func:`observe_stream` rebuilds the same view from
the raw bytes of a recorded transcript or a capture, so a run can be re-judged offline.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import Protocol

from conformance.protocol import NUL, FrameDecoder, ProtocolIssue, RobotMessage, parse_message

CONTROL = "control"
MONITORING = "monitoring"


class Observed(Protocol):
    """One message received from the endpoint (``conformance.transport.ReceivedMessage`` fits)."""

    @property
    def message(self) -> RobotMessage | None: ...

    @property
    def raw(self) -> bytes: ...

    @property
    def issues(self) -> Sequence[ProtocolIssue]: ...

    @property
    def time(self) -> float: ...

    @property
    def port(self) -> str: ...


@dataclass(frozen=True)
class ObservedMessage:
    """A concrete :class:`Observed`: one frame as read offline (``raw`` without its terminator)."""

    message: RobotMessage | None
    raw: bytes
    issues: tuple[ProtocolIssue, ...]
    time: float
    port: str


def port_name(port: str) -> str:
    """The spec's port name (``control`` / ``monitoring``) for a channel or port label."""
    lowered = port.lower()
    if lowered.startswith("mon") or lowered == "10001":
        return MONITORING
    if lowered.startswith("con") or lowered.startswith("ctrl") or lowered == "10000":
        return CONTROL
    return lowered


def frame_bytes(observed: Observed) -> bytes:
    """The frame of ``observed`` without its terminator (the transport may or may not keep the NUL)."""
    raw = observed.raw
    return raw[:-1] if raw.endswith(NUL) else raw


def messages_of(observed: Iterable[Observed | RobotMessage]) -> list[RobotMessage]:
    """The readable messages among ``observed`` (either already messages, or received messages)."""
    result: list[RobotMessage] = []
    for item in observed:
        if isinstance(item, RobotMessage):
            result.append(item)
        elif item.message is not None:
            result.append(item.message)
    return result


def observe_stream(chunks: Iterable[tuple[float, bytes]], port: str) -> list[ObservedMessage]:
    """Split the bytes one connection received (``(time, data)`` chunks) into observed messages.

    Robot → client messages are NUL-separated (§3.2.3 note), so only NUL ends a frame here; an end-line
    left inside a frame is reported by :func:`parse_message` as a control character.
    """
    decoder = FrameDecoder()
    observed: list[ObservedMessage] = []
    for time, data in chunks:
        for event in decoder.feed(data):
            frame = getattr(event, "data", b"")
            parsed = parse_message(frame)
            observed.append(ObservedMessage(parsed.message, frame, parsed.issues, time, port_name(port)))
    return observed
