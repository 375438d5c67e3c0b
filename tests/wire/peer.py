"""A raw test client of one proxy or endpoint port: collect what arrives, wait for it with deadlines."""

from __future__ import annotations

import socket
import time
from collections.abc import Callable

DEADLINE = 5.0
# Long enough for a loopback frame to arrive if one is coming, short enough to keep the files quick.
QUIET_WINDOW = 0.3


class Peer:
    """A raw client of one port that collects what arrives and waits for it with deadlines."""

    def __init__(self, port: int) -> None:
        self.sock = socket.create_connection(("127.0.0.1", port), timeout=DEADLINE)
        self.data = b""
        self.eof = False
        self.error: OSError | None = None

    def send(self, data: bytes) -> None:
        self.sock.sendall(data)

    def frames(self) -> list[bytes]:
        return [frame for frame in self.data.split(b"\0")[:-1]]

    def _receive_once(self, timeout: float) -> None:
        self.sock.settimeout(max(timeout, 0.001))
        try:
            chunk = self.sock.recv(65536)
        except TimeoutError:
            return
        except OSError as exc:
            self.error, self.eof = exc, True
            return
        if not chunk:
            self.eof = True
        self.data += chunk

    def wait_for(self, predicate: Callable[[Peer], bool], deadline: float = DEADLINE) -> None:
        end = time.monotonic() + deadline
        while not predicate(self):
            remaining = end - time.monotonic()
            if remaining <= 0 or self.eof:
                raise AssertionError(
                    f"timed out; received {self.data!r} (eof={self.eof}, error={self.error})"
                )
            self._receive_once(remaining)

    def wait_frames(self, count: int, deadline: float = DEADLINE) -> list[bytes]:
        self.wait_for(lambda peer: len(peer.frames()) >= count, deadline)
        return self.frames()

    def wait_code(self, code: int, deadline: float = DEADLINE) -> list[bytes]:
        prefix = b"[%04d]" % code
        self.wait_for(lambda peer: any(f.startswith(prefix) for f in peer.frames()), deadline)
        return self.frames()

    def wait_closed(self, deadline: float = DEADLINE) -> None:
        end = time.monotonic() + deadline
        while not self.eof:
            remaining = end - time.monotonic()
            if remaining <= 0:
                raise AssertionError(f"still open; received {self.data!r}")
            self._receive_once(remaining)

    def quiet_for(self, seconds: float = QUIET_WINDOW) -> bytes:
        """What arrives within a short window (used only to show that nothing more comes)."""
        before = len(self.data)
        end = time.monotonic() + seconds
        while not self.eof and (remaining := end - time.monotonic()) > 0:
            self._receive_once(remaining)
        return self.data[before:]

    def close(self) -> None:
        self.sock.close()
