"""Framing of the TCP stream (chapter §3 and §3.2.3).

Both directions carry NUL-terminated ASCII strings. From a client, "an end-line character may replace
the null terminator in the TCP stream for convenience": the robot side accepts ``\\n`` and ``\\r\\n``
(errata: the chapter does not say which end-line; both are accepted). The robot separates its messages
with a single NUL, so the client side splits on NUL only and leaves any end-line inside the frame for
the message grammar to report.
"""

from __future__ import annotations

import re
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


def _frame(data: bytes, terminator: bytes) -> Frame:
    """``Frame(data, terminator)`` without the frozen ``__init__``'s per-field ``object.__setattr__``
    (the same instance, built three times faster: the decoder makes one per message)."""
    frame = _new(Frame)
    fields = frame.__dict__
    fields["data"] = data
    fields["terminator"] = terminator
    return frame


_new = object.__new__
#: The first terminator at or after a position when an end-line also ends a frame (one C scan, so a
#: stream of NUL-terminated frames without any LF is not rescanned for an LF at every frame).
_NUL_OR_LF = re.compile(b"[\x00\n]")


class FrameDecoder:
    """Incremental splitter of a byte stream into frames; feed it any chunking of the stream.

    The stream is cut with ``bytes.split``/``re.search`` over whole chunks, never byte by byte; the
    events are those of a byte-at-a-time reading of the same stream, whatever its chunking.
    """

    def __init__(self, max_length: int | None = None, accept_eol: bool = False) -> None:
        if max_length is not None and max_length < 1:
            raise ValueError("max_length must be positive")
        self._max_length = max_length
        self._accept_eol = accept_eol
        self._buffer = b""
        self._discarding = False

    @property
    def pending(self) -> bytes:
        """Bytes of the frame received so far but not yet terminated."""
        return self._buffer

    @property
    def discarding(self) -> bool:
        """True while skipping the rest of an over-long frame."""
        return self._discarding

    def feed(self, data: bytes) -> list[FrameEvent]:
        if not self._accept_eol:
            frames = self.split_nul(data)
            if frames is not None:
                return [_frame(frame, NUL) for frame in frames]
        return self._feed_general(data)

    def split_nul(self, data: bytes) -> list[bytes] | None:
        """The frames ``data`` completes, NUL-terminated without an over-long one, or None (nothing fed).

        The common case of a client reading a robot (§3.2.3: one NUL between messages): one
        ``bytes.split`` for the whole chunk. None means "use :meth:`feed`": an end-line terminates
        frames too, a frame passes the maximum, or the rest of an over-long frame is being skipped.
        """
        if self._accept_eol or self._discarding:
            return None
        parts = data.split(NUL)
        if self._buffer:
            parts[0] = self._buffer + parts[0]
        limit = self._max_length
        if limit is not None and len(self._buffer) + len(data) > limit and max(map(len, parts)) > limit:
            return None
        self._buffer = parts.pop()
        return parts

    def _feed_general(self, data: bytes) -> list[FrameEvent]:
        events: list[FrameEvent] = []
        limit = self._max_length
        size = len(data)
        position = 0
        while position < size:
            if self._accept_eol:
                found = _NUL_OR_LF.search(data, position)
                end = -1 if found is None else found.start()
            else:
                end = data.find(NUL, position)
            if self._discarding:
                # The rest of an over-long frame is dropped up to and including its terminator.
                if end < 0:
                    break
                self._discarding = False
                position = end + 1
                continue
            segment = data[position:] if end < 0 else data[position:end]
            if limit is not None and len(self._buffer) + len(segment) > limit:
                # Table 1, 3003: signalled once, as soon as the frame passes the maximum (a CR before
                # an LF counts: it is part of the frame until the LF arrives), then skipped.
                passed = (self._buffer + segment)[: limit + 1]
                events.append(FrameTooLong(len(passed), passed[:64]))
                self._buffer = b""
                self._discarding = end < 0
                if end < 0:
                    break
                position = end + 1
                continue
            if end < 0:
                self._buffer += segment
                break
            frame = self._buffer + segment if self._buffer else segment
            self._buffer = b""
            terminator = NUL
            if data[end] == 0x0A:
                # §3: an end-line may replace NUL from a client; CR LF counts as one terminator.
                terminator = LF
                if frame.endswith(b"\r"):
                    frame = frame[:-1]
                    terminator = CRLF
            events.append(_frame(frame, terminator))
            position = end + 1
        return events
