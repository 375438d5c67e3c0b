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

from conformance.protocol._commands import Command, ParsedCommand, encode_command, parse_command
from conformance.protocol._framing import Frame, FrameDecoder, FrameTooLong
from conformance.protocol._issues import IssueRule, ProtocolIssue
from conformance.protocol._messages import RobotMessage, encode_message, parse_message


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


class ClientConnection:
    """Client side: commands out, robot messages in (robot messages are NUL-separated, §3.2.3)."""

    def __init__(self, max_frame_length: int | None = None) -> None:
        self._decoder = FrameDecoder(max_length=max_frame_length, accept_eol=False)
        self._events: deque[ClientEvent] = deque()
        self._ended = False

    def send_command(self, cmd: Command, terminator: bytes = b"\x00") -> bytes:
        return encode_command(cmd, terminator)

    def receive_data(self, data: bytes) -> None:
        if self._ended:
            return
        if data == b"":
            self._ended = True
            self._events.append(EndOfStream(self._decoder.pending))
            return
        for event in self._decoder.feed(data):
            if isinstance(event, FrameTooLong):
                issue = ProtocolIssue(IssueRule.FRAME_TOO_LONG, f"{event.length} bytes without NUL")
                self._events.append(MalformedMessage(event.prefix, (issue,)))
                continue
            parsed = parse_message(event.data)
            if parsed.message is None:
                self._events.append(MalformedMessage(event.data, parsed.issues))
            else:
                self._events.append(MessageReceived(parsed.message, event.data, parsed.issues))

    def next_event(self) -> ClientEvent | _Sentinel:
        return self._events.popleft() if self._events else NEED_DATA


class RobotConnection:
    """Robot side: client commands in (NUL, LF or CR LF terminated, §3), robot messages out."""

    def __init__(self, max_frame_length: int | None = 4096, accept_eol: bool = True) -> None:
        self._decoder = FrameDecoder(max_length=max_frame_length, accept_eol=accept_eol)
        self._events: deque[RobotEvent] = deque()
        self._ended = False

    def send_message(self, code: int, body: str) -> bytes:
        return encode_message(code, body)

    def receive_data(self, data: bytes) -> None:
        if self._ended:
            return
        if data == b"":
            self._ended = True
            self._events.append(EndOfStream(self._decoder.pending))
            return
        for event in self._decoder.feed(data):
            if isinstance(event, FrameTooLong):
                self._events.append(CommandTooLong(event.length, event.prefix))
                continue
            self._events.append(_command_event(event))

    def next_event(self) -> RobotEvent | _Sentinel:
        return self._events.popleft() if self._events else NEED_DATA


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
