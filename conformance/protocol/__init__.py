"""Sans-IO codec of the Mecademic TCP/Text API: framing, robot messages, payloads and commands.

No sockets, threads, YAML, Hypothesis or scapy in here: bytes in, events out, and back. The suite and
the emulator share this one codec (architecture.md: the protocol layer).
"""

from conformance.protocol._commands import Command, ParsedCommand, command, encode_command, parse_command
from conformance.protocol._connection import (
    NEED_DATA,
    ClientConnection,
    ClientEvent,
    CommandReceived,
    CommandTooLong,
    EndOfStream,
    MalformedCommand,
    MalformedMessage,
    MessageReceived,
    RobotConnection,
    RobotEvent,
)
from conformance.protocol._framing import CRLF, LF, NUL, Frame, FrameDecoder, FrameEvent, FrameTooLong
from conformance.protocol._issues import IssueRule, ProtocolIssue
from conformance.protocol._messages import (
    DecodedPayload,
    FieldType,
    ParsedMessage,
    PayloadSpec,
    RobotMessage,
    decode_payload,
    encode_message,
    parse_message,
    split_fields,
)
from conformance.protocol._numbers import MAX_DECIMALS, decimals_of, format_number, parse_float, parse_int

__all__ = [
    "CRLF",
    "LF",
    "MAX_DECIMALS",
    "NEED_DATA",
    "NUL",
    "ClientConnection",
    "ClientEvent",
    "Command",
    "CommandReceived",
    "CommandTooLong",
    "DecodedPayload",
    "EndOfStream",
    "FieldType",
    "Frame",
    "FrameDecoder",
    "FrameEvent",
    "FrameTooLong",
    "IssueRule",
    "MalformedCommand",
    "MalformedMessage",
    "MessageReceived",
    "ParsedCommand",
    "ParsedMessage",
    "PayloadSpec",
    "ProtocolIssue",
    "RobotConnection",
    "RobotEvent",
    "RobotMessage",
    "command",
    "decimals_of",
    "decode_payload",
    "encode_command",
    "encode_message",
    "format_number",
    "parse_command",
    "parse_float",
    "parse_int",
    "parse_message",
    "split_fields",
]
