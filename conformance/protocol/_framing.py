"""Framing of the TCP stream (chapter §3 and §3.2.3).

Both directions carry NUL-terminated ASCII strings. From a client, "an end-line character may replace
the null terminator in the TCP stream for convenience": the robot side accepts ``\\n`` and ``\\r\\n``
(errata: the chapter does not say which end-line; both are accepted). The robot separates its messages
with a single NUL, so the client side splits on NUL only and leaves any end-line inside the frame for
the message grammar to report.
"""

from __future__ import annotations

from dataclasses import dataclass

NUL = b"\x00"
LF = b"\n"
CRLF = b"\r\n"


@dataclass(frozen=True)
class Frame:
    """One complete frame without its terminator."""

    data: bytes
    terminator: bytes


@dataclass(frozen=True)
class FrameTooLong:
    """A frame grew past the configured maximum before its terminator (Table 1, code 3003).

    Emitted once, as soon as the limit is passed; the decoder then discards bytes up to and including
    the next terminator, like a robot that answers ``[3003]`` and resynchronises on the next NUL.
    ``prefix`` holds the first bytes of the frame (at most 64) for reports.
    """

    length: int
    prefix: bytes


FrameEvent = Frame | FrameTooLong


class FrameDecoder:
    """Incremental splitter of a byte stream into frames; feed it any chunking of the stream."""

    def __init__(self, max_length: int | None = None, accept_eol: bool = False) -> None:
        if max_length is not None and max_length < 1:
            raise ValueError("max_length must be positive")
        self._max_length = max_length
        self._accept_eol = accept_eol
        self._buffer = bytearray()
        self._discarding = False
        self._discarded = 0

    @property
    def pending(self) -> bytes:
        """Bytes of the frame received so far but not yet terminated."""
        return bytes(self._buffer)

    @property
    def discarding(self) -> bool:
        """True while skipping the rest of an over-long frame."""
        return self._discarding

    def feed(self, data: bytes) -> list[FrameEvent]:
        events: list[FrameEvent] = []
        for byte in data:
            if byte == 0 or (self._accept_eol and byte == 0x0A):
                if self._discarding:
                    self._discarding = False
                    self._discarded = 0
                    self._buffer.clear()
                    continue
                terminator = NUL
                if byte == 0x0A:
                    terminator = LF
                    if self._buffer.endswith(b"\r"):
                        del self._buffer[-1]
                        terminator = CRLF
                events.append(Frame(bytes(self._buffer), terminator))
                self._buffer.clear()
                continue
            if self._discarding:
                self._discarded += 1
                continue
            self._buffer.append(byte)
            if self._max_length is not None and len(self._buffer) > self._max_length:
                events.append(FrameTooLong(len(self._buffer), bytes(self._buffer[:64])))
                self._discarding = True
                self._discarded = len(self._buffer)
                self._buffer.clear()
        return events
