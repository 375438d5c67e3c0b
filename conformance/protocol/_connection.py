"""One connection object per role, fed with bytes and drained of events (after h11's ``Connection``).

``ClientConnection`` is the suite's (or any client's) side: it encodes commands and turns the robot's
byte stream into :class:`MessageReceived` / :class:`MalformedMessage` events. ``RobotConnection`` is the
robot's side, used by the emulator: it turns a client's byte stream into commands and encodes messages.
Neither touches a socket; ``receive_data(b"")`` signals the end of the stream.
"""

from __future__ import annotations

import enum
from collections import deque
from dataclasses import dataclass
from typing import Generic, TypeVar

from conformance.protocol._commands import Command, ParsedCommand, encode_command, parse_command
from conformance.protocol._framing import NUL, Frame, FrameDecoder, FrameTooLong
from conformance.protocol._issues import IssueRule, ProtocolIssue
from conformance.protocol._messages import _WELL_FORMED, RobotMessage, encode_message, parse_message


class _Sentinel(enum.Enum):
    NEED_DATA = "NEED_DATA"


NEED_DATA = _Sentinel.NEED_DATA
"""Returned by ``next_event`` when more bytes are needed."""


@dataclass(frozen=True)
class MessageReceived:
    """A robot message whose structure is readable; ``issues`` lists any grammar departures."""

    message: RobotMessage
    raw: bytes
    issues: tuple[ProtocolIssue, ...] = ()


@dataclass(frozen=True)
class MalformedMessage:
    """A frame from the robot that is not a readable ``[dddd][body]`` message."""

    raw: bytes
    issues: tuple[ProtocolIssue, ...]


@dataclass(frozen=True)
class CommandReceived:
    """A command from a client, with the terminator it came with and any issues."""

    command: Command
    raw: bytes
    terminator: bytes
    issues: tuple[ProtocolIssue, ...] = ()

    @property
    def syntax_error(self) -> bool:
        return ParsedCommand(self.command, self.issues).syntax_error


@dataclass(frozen=True)
class MalformedCommand:
    """A frame from a client that is not a command (empty, bad name, unbalanced parentheses)."""

    raw: bytes
    terminator: bytes
    issues: tuple[ProtocolIssue, ...]

    @property
    def empty(self) -> bool:
        return any(issue.rule is IssueRule.EMPTY_COMMAND for issue in self.issues)


@dataclass(frozen=True)
class CommandTooLong:
    """A client frame passed the maximum length before its terminator (Table 1: 3003)."""

    length: int
    prefix: bytes


@dataclass(frozen=True)
class EndOfStream:
    """The peer closed its side; ``unterminated`` holds the bytes of a frame left without terminator."""

    unterminated: bytes


ClientEvent = MessageReceived | MalformedMessage | EndOfStream
RobotEvent = CommandReceived | MalformedCommand | CommandTooLong | EndOfStream
_Event = TypeVar("_Event")


class _StreamConnection(Generic[_Event]):
    """The part both roles share: frames in, events queued, ``b""`` as the end of the stream."""

    def __init__(self, decoder: FrameDecoder) -> None:
        self._decoder = decoder
        self._events: deque[_Event | EndOfStream] = deque()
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

    def next_event(self) -> _Event | EndOfStream | _Sentinel:
        return self._events.popleft() if self._events else NEED_DATA

    def events(self) -> list[_Event | EndOfStream]:
        """Every pending event at once, in order (``next_event`` until NEED_DATA, in one call)."""
        pending = list(self._events)
        self._events.clear()
        return pending

    def _frame(self, frame: Frame) -> _Event:
        raise NotImplementedError

    def _too_long(self, event: FrameTooLong) -> _Event:
        raise NotImplementedError


#: Robot messages are short (the longest documented payload has a dozen numbers); a frame this long
#: without NUL is a broken or hostile endpoint, reported instead of buffered without end.
DEFAULT_MAX_MESSAGE_LENGTH = 65536


class ClientConnection(_StreamConnection[MessageReceived | MalformedMessage]):
    """Client side: commands out, robot messages in (robot messages are NUL-separated, §3.2.3)."""

    def __init__(self, max_frame_length: int | None = DEFAULT_MAX_MESSAGE_LENGTH) -> None:
        super().__init__(FrameDecoder(max_length=max_frame_length, accept_eol=False))

    def send_command(self, cmd: Command, terminator: bytes = b"\x00") -> bytes:
        return encode_command(cmd, terminator)

    def receive_data(self, data: bytes) -> None:
        # The hot path of a monitoring stream: one split of the chunk on NUL (§3.2.3), one match per
        # frame; frames with anything to report, over-long frames and the end go the general way.
        frames = None if self._ended or not data else self._decoder.split_nul(data)
        if frames is None:
            super().receive_data(data)
            return
        append = self._events.append
        match = _WELL_FORMED
        new = _new
        for raw in frames:
            found = match(raw)
            if found is None:
                append(self._frame(Frame(raw, NUL)))
                continue
            # well_formed_message and MessageReceived(message, raw) inlined: this loop runs once per
            # message of a monitoring stream (the frozen classes' __init__ is skipped, see _new).
            message = new(RobotMessage)
            fields = message.__dict__
            fields["code"] = int(found[1])
            fields["body"] = found[2].decode("ascii")
            event = new(MessageReceived)
            fields = event.__dict__
            fields["message"] = message
            fields["raw"] = raw
            fields["issues"] = ()
            append(event)

    def _frame(self, frame: Frame) -> MessageReceived | MalformedMessage:
        parsed = parse_message(frame.data)
        if parsed.message is None:
            return MalformedMessage(frame.data, parsed.issues)
        return MessageReceived(parsed.message, frame.data, parsed.issues)

    def _too_long(self, event: FrameTooLong) -> MalformedMessage:
        issue = ProtocolIssue(IssueRule.FRAME_TOO_LONG, f"{event.length} bytes without NUL")
        return MalformedMessage(event.prefix, (issue,))


class RobotConnection(_StreamConnection[CommandReceived | MalformedCommand | CommandTooLong]):
    """Robot side: client commands in (NUL, LF or CR LF terminated, §3), robot messages out."""

    def __init__(self, max_frame_length: int | None = 4096, accept_eol: bool = True) -> None:
        super().__init__(FrameDecoder(max_length=max_frame_length, accept_eol=accept_eol))

    def send_message(self, code: int, body: str) -> bytes:
        return encode_message(code, body)

    def _frame(self, frame: Frame) -> CommandReceived | MalformedCommand:
        return _command_event(frame)

    def _too_long(self, event: FrameTooLong) -> CommandTooLong:
        return CommandTooLong(event.length, event.prefix)


_new = object.__new__


def _message_received(message: RobotMessage, raw: bytes) -> MessageReceived:
    """``MessageReceived(message, raw)`` without the frozen ``__init__``'s ``object.__setattr__`` calls."""
    event = _new(MessageReceived)
    fields = event.__dict__
    fields["message"] = message
    fields["raw"] = raw
    fields["issues"] = ()
    return event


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
