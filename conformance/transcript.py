"""Every byte exchanged with an endpoint: port, direction and time (what a failure replays from)."""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass, field


@dataclass(frozen=True)
class TranscriptEntry:
    """One event on one connection.

    ``channel`` is ``control``, ``monitor`` or ``stimulus``; ``direction`` is ``tx`` (suite to endpoint),
    ``rx`` (endpoint to suite), or a connection event: ``open``, ``close`` (by the suite), ``eof`` (by the
    peer), ``reset``.
    """

    time: float
    channel: str
    direction: str
    data: bytes
    port: int
    connection: int
    local_port: int = 0


@dataclass
class Recorder:
    """Thread-safe append-only list of transcript entries shared by every channel of a run."""

    entries: list[TranscriptEntry] = field(default_factory=list)
    _lock: threading.Lock = field(default_factory=threading.Lock, repr=False)
    _next_connection: int = 0

    def new_connection_id(self) -> int:
        with self._lock:
            self._next_connection += 1
            return self._next_connection

    def record(
        self, channel: str, direction: str, data: bytes, port: int, connection: int, local_port: int = 0
    ) -> TranscriptEntry:
        entry = TranscriptEntry(time.time(), channel, direction, data, port, connection, local_port)
        with self._lock:
            self.entries.append(entry)
        return entry

    def mark(self) -> int:
        with self._lock:
            return len(self.entries)

    def since(self, mark: int) -> tuple[TranscriptEntry, ...]:
        with self._lock:
            return tuple(self.entries[mark:])
