"""Sockets on the suite side: control, monitoring and stimulus channels with a deadline on every wait.

Each channel has a reader thread that drains the socket into the sans-IO :class:`ClientConnection` as
bytes arrive, so the arrival time of every message is known and the endpoint never blocks on a full
socket buffer. Every byte goes to the run's :class:`Recorder` with port, direction and time.

Failures of the link — refused, reset, closed, half-open — raise :class:`LinkError`: the engine turns
them into ``error`` outcomes, never into deviations blamed on the robot (h11 keeps local and remote
protocol errors apart for the same reason). A deadline that passes raises :class:`DeadlineExceeded`
(a ``LinkError`` to the code that catches link failures): silence is the link's failure only until the
engine has asked the endpoint whether it is alive — silence from an endpoint that still answers is a
deviation on the requirement that asked for the message.
"""

from __future__ import annotations

import itertools
import socket
import threading
import time
from collections.abc import Callable, Collection
from dataclasses import dataclass

from conformance.protocol import (
    NEED_DATA,
    ClientConnection,
    Command,
    EndOfStream,
    MalformedMessage,
    MessageReceived,
    ProtocolIssue,
    RobotMessage,
    encode_command,
    parse_command,
)
from conformance.transcript import Recorder

DEFAULT_TIMEOUT = 5.0


class LinkError(Exception):
    """The connection failed (refused, reset, closed, timed out): the suite's or the link's failure."""


class DeadlineExceeded(LinkError):
    """An awaited message did not arrive before its deadline.

    ``awaited`` says what was expected ("[2000] on the control port"), ``timeout`` how long the wait
    was; ``requirement`` is the requirement that demanded the message when the waiting code knows it
    (the engine falls back to the case's own requirement).
    """

    def __init__(
        self, message: str, *, awaited: str = "", timeout: float = 0.0, requirement: str | None = None
    ) -> None:
        super().__init__(message)
        self.awaited = awaited or message
        self.timeout = timeout
        self.requirement = requirement


@dataclass(frozen=True)
class ReceivedMessage:
    """One frame received from the endpoint: the message when readable, the raw bytes and the issues."""

    message: RobotMessage | None
    raw: bytes
    issues: tuple[ProtocolIssue, ...]
    time: float
    port: str  # "control" or "monitor"
    index: int

    @property
    def code(self) -> int | None:
        return None if self.message is None else self.message.code

    @property
    def body(self) -> str | None:
        return None if self.message is None else self.message.body


MessageMatch = Collection[int] | Callable[[ReceivedMessage], bool]


def _matcher(match: MessageMatch) -> Callable[[ReceivedMessage], bool]:
    if callable(match):
        return match
    codes = frozenset(match)
    return lambda received: received.code in codes


def _describe(match: MessageMatch) -> str:
    """What a wait is for, to follow "no ..." in a message: "matching message", "message with code [2000]"."""
    if callable(match):
        return "matching message"
    codes = sorted(match)
    listed = ", ".join(f"[{code:04d}]" for code in codes)
    return f"message with code {listed}" if len(codes) == 1 else f"message with a code among {listed}"


class _MessageChannel:
    """A TCP connection to a port that sends robot messages (control or monitoring)."""

    channel_name = "control"

    def __init__(self, sock: socket.socket, port: int, recorder: Recorder) -> None:
        self._sock = sock
        self._port = port
        self._recorder = recorder
        self._connection_id = recorder.new_connection_id()
        self._local_port = sock.getsockname()[1]
        self._codec = ClientConnection()
        self._condition = threading.Condition()
        self._messages: list[ReceivedMessage] = []
        self._eof = False
        self._failure: str | None = None
        self._closed_by_us = False
        self._recorder.record(self.channel_name, "open", b"", port, self._connection_id, self._local_port)
        self._reader = threading.Thread(
            target=self._read_loop, name=f"{self.channel_name}-reader", daemon=True
        )
        self._reader.start()

    @classmethod
    def _open(cls, host: str, port: int, timeout: float) -> socket.socket:
        try:
            sock = socket.create_connection((host, port), timeout=timeout)
        except OSError as error:
            raise LinkError(f"cannot connect to {host}:{port}: {error.strerror or error}") from None
        sock.settimeout(None)
        sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        return sock

    # -- reading -----------------------------------------------------------------------------------
    def _read_loop(self) -> None:
        while True:
            try:
                data = self._sock.recv(65536)
            except OSError as error:
                with self._condition:
                    if not self._closed_by_us:
                        self._failure = f"connection reset: {error.strerror or error}"
                        self._recorder.record(
                            self.channel_name, "reset", b"", self._port, self._connection_id, self._local_port
                        )
                    self._eof = True
                    self._condition.notify_all()
                return
            now = time.time()
            if data:
                self._recorder.record(
                    self.channel_name, "rx", data, self._port, self._connection_id, self._local_port
                )
            self._codec.receive_data(data)
            with self._condition:
                while (event := self._codec.next_event()) is not NEED_DATA:
                    if isinstance(event, MessageReceived):
                        self._append(event.message, event.raw, event.issues, now)
                    elif isinstance(event, MalformedMessage):
                        self._append(None, event.raw, event.issues, now)
                    elif isinstance(event, EndOfStream):
                        self._eof = True
                if not data:
                    self._eof = True
                    if not self._closed_by_us:
                        self._recorder.record(
                            self.channel_name, "eof", b"", self._port, self._connection_id, self._local_port
                        )
                self._condition.notify_all()
            if not data:
                return

    def _append(
        self, message: RobotMessage | None, raw: bytes, issues: tuple[ProtocolIssue, ...], now: float
    ) -> None:
        self._messages.append(
            ReceivedMessage(message, raw, issues, now, self.channel_name, len(self._messages))
        )

    # -- queries -----------------------------------------------------------------------------------
    @property
    def port(self) -> int:
        return self._port

    @property
    def messages(self) -> list[ReceivedMessage]:
        """Every message received so far, in arrival order (a copy)."""
        with self._condition:
            return list(self._messages)

    @property
    def closed(self) -> bool:
        """True once the peer closed or reset the connection (or we closed it)."""
        with self._condition:
            return self._eof or self._closed_by_us

    def mark(self) -> int:
        """Position in :attr:`messages`; pass it as ``since`` to wait for later messages only."""
        with self._condition:
            return len(self._messages)

    def since(self, mark: int) -> list[ReceivedMessage]:
        with self._condition:
            return list(self._messages[mark:])

    def wait_for(
        self, match: MessageMatch, timeout: float = DEFAULT_TIMEOUT, since: int = 0
    ) -> ReceivedMessage:
        """The first message at or after ``since`` that matches; waits up to ``timeout`` seconds."""
        predicate = _matcher(match)
        deadline = time.monotonic() + timeout
        position = since
        with self._condition:
            while True:
                while position < len(self._messages):
                    candidate = self._messages[position]
                    position += 1
                    if predicate(candidate):
                        return candidate
                if self._eof or self._closed_by_us:
                    reason = self._failure or "connection closed by the endpoint"
                    raise LinkError(f"{reason} while waiting for a {_describe(match)} on {self.channel_name}")
                remaining = deadline - time.monotonic()
                if remaining <= 0:
                    where = f"{self.channel_name} port {self._port}"
                    raise DeadlineExceeded(
                        f"no {_describe(match)} on {where} within {timeout:g} s",
                        awaited=f"a {_describe(match)} on the {where}",
                        timeout=timeout,
                    )
                self._condition.wait(remaining)

    def wait_until(
        self,
        condition: Callable[[list[ReceivedMessage]], bool],
        timeout: float = DEFAULT_TIMEOUT,
        since: int = 0,
    ) -> list[ReceivedMessage]:
        """Wait until ``condition(messages since mark)`` holds; returns those messages."""
        deadline = time.monotonic() + timeout
        with self._condition:
            while True:
                window = self._messages[since:]
                if condition(window):
                    return list(window)
                if self._eof or self._closed_by_us:
                    raise LinkError(
                        f"{self._failure or 'connection closed by the endpoint'} on {self.channel_name}"
                    )
                remaining = deadline - time.monotonic()
                if remaining <= 0:
                    raise DeadlineExceeded(
                        f"the awaited messages did not come on {self.channel_name} within {timeout:g} s",
                        awaited=f"the awaited messages on the {self.channel_name} port {self._port}",
                        timeout=timeout,
                    )
                self._condition.wait(remaining)

    def closed_by_peer(self, timeout: float = DEFAULT_TIMEOUT) -> bool:
        """Whether the endpoint closes (or resets) the connection within ``timeout`` seconds."""
        deadline = time.monotonic() + timeout
        with self._condition:
            while not self._eof:
                remaining = deadline - time.monotonic()
                if remaining <= 0:
                    return False
                self._condition.wait(remaining)
            return True

    def send_raw(self, data: bytes) -> int:
        """Send bytes as they are; returns the :meth:`mark` taken just before sending.

        On the control port this is for framing tests (the motion guard does not look inside); on the
        monitoring port, whether the robot reads anything at all is left open (errata X-7).
        """
        mark = self.mark()
        if self.closed:
            raise LinkError(f"{self.channel_name} connection to port {self._port} is closed")
        # Recorded before it goes out: the reader thread may record the reply before sendall returns,
        # and the transcript must never show an answer ahead of its question.
        self._recorder.record(
            self.channel_name, "tx", data, self._port, self._connection_id, self._local_port
        )
        try:
            self._sock.sendall(data)
        except OSError as error:
            reason = error.strerror or error
            raise LinkError(f"cannot send on {self.channel_name} port {self._port}: {reason}") from None
        return mark

    def close(self) -> None:
        with self._condition:
            if self._closed_by_us:
                return
            self._closed_by_us = True
            self._condition.notify_all()
        self._recorder.record(
            self.channel_name, "close", b"", self._port, self._connection_id, self._local_port
        )
        try:
            self._sock.shutdown(socket.SHUT_RDWR)
        except OSError:
            pass
        self._sock.close()
        self._reader.join(timeout=2.0)

    def __enter__(self) -> _MessageChannel:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class ControlChannel(_MessageChannel):
    """The control port (10000): commands out, replies and messages in (§3.1.1)."""

    channel_name = "control"
    _sync_ids = itertools.count(1)

    def __init__(self, sock: socket.socket, port: int, recorder: Recorder) -> None:
        super().__init__(sock, port, recorder)
        self.banner: ReceivedMessage | None = None
        self.banner_missing = False  # the banner was awaited and did not come
        # Set by the engine: called with each command before it is sent; raises to refuse it (the motion
        # guard for real targets).
        self.send_guard: Callable[[Command], None] | None = None

    @classmethod
    def connect(
        cls,
        host: str,
        port: int,
        recorder: Recorder,
        timeout: float = DEFAULT_TIMEOUT,
        read_banner: bool = True,
    ) -> ControlChannel:
        """Connect and, unless ``read_banner`` is False, wait for the first message (the [3000] banner).

        An endpoint that accepts the connection but sends nothing before the deadline still gives a
        channel, with ``banner`` None and ``banner_missing`` True: whether that is a deviation
        (PROTO-BANNER) is for the suite to judge, and the run goes on with what the endpoint answers.
        Only a connection that cannot be made, or is closed before anything came, raises.
        """
        channel = cls(cls._open(host, port, timeout), port, recorder)
        if read_banner:
            try:
                channel.banner = channel.wait_for(lambda _message: True, timeout=timeout)
            except DeadlineExceeded:
                channel.banner_missing = True
            except LinkError:
                channel.close()
                raise
        return channel

    def send(self, cmd: Command | str, terminator: bytes = b"\x00") -> int:
        """Send one command; returns the :meth:`mark` taken just before sending."""
        if isinstance(cmd, str):
            parsed = parse_command(cmd).command
            data = cmd.encode("ascii", errors="replace") + terminator
            if parsed is not None and self.send_guard is not None:
                self.send_guard(parsed)
        else:
            if self.send_guard is not None:
                self.send_guard(cmd)
            data = encode_command(cmd, terminator)
        return self.send_raw(data)

    def request(
        self, cmd: Command | str, expect: MessageMatch, timeout: float = DEFAULT_TIMEOUT
    ) -> ReceivedMessage:
        """Send ``cmd`` and return the first later message that matches ``expect``."""
        mark = self.send(cmd)
        return self.wait_for(expect, timeout=timeout, since=mark)

    def barrier(self, timeout: float = DEFAULT_TIMEOUT, since: int | None = None) -> list[ReceivedMessage]:
        """Prove nothing earlier is pending: send ``SyncCmdQueue(n)`` and wait for ``[2097][n]``.

        RC › SyncCmdQueue: a marker in the reply stream, replies after it are newer than the request.
        Returns the messages received from ``since`` (default: the moment of the barrier) up to, not
        including, the marker.
        """
        token = next(self._sync_ids)
        mark = self.send(Command("SyncCmdQueue", (str(token),)))
        start = mark if since is None else since
        try:
            marker = self.wait_for(
                lambda received: received.code == 2097 and (received.body or "").strip() == str(token),
                timeout=timeout,
                since=mark,
            )
        except DeadlineExceeded:
            raise DeadlineExceeded(
                f"no [2097][{token}] reply to SyncCmdQueue({token}) on control port {self._port} "
                f"within {timeout:g} s",
                awaited=f"[2097][{token}] in reply to the barrier SyncCmdQueue({token})",
                timeout=timeout,
                requirement="CMD-SyncCmdQueue",
            ) from None
        return [received for received in self.since(start) if received.index < marker.index]

    def exchange(self, cmd: Command | str, timeout: float = DEFAULT_TIMEOUT) -> list[ReceivedMessage]:
        """Send ``cmd`` then a barrier; returns every message that arrived between (its replies)."""
        mark = self.send(cmd)
        return self.barrier(timeout=timeout, since=mark)


class MonitoringChannel(_MessageChannel):
    """The monitoring port (10001): state changes and periodic real-time data (§3.1.2)."""

    channel_name = "monitor"

    @classmethod
    def connect(
        cls, host: str, port: int, recorder: Recorder, timeout: float = DEFAULT_TIMEOUT
    ) -> MonitoringChannel:
        return cls(cls._open(host, port, timeout), port, recorder)

    def collect(
        self, until: Callable[[list[ReceivedMessage]], bool], timeout: float = DEFAULT_TIMEOUT, since: int = 0
    ) -> list[ReceivedMessage]:
        """Messages from ``since`` until ``until(messages)`` holds (e.g. N end-of-cycle markers)."""
        return self.wait_until(until, timeout=timeout, since=since)


class StimulusChannel:
    """An emulator's stimulus port: one text command, one reply line (``ok`` or ``error: why``)."""

    def __init__(self, sock: socket.socket, port: int, recorder: Recorder) -> None:
        self._sock = sock
        self._port = port
        self._recorder = recorder
        self._connection_id = recorder.new_connection_id()
        self._local_port = sock.getsockname()[1]
        self._buffer = b""
        recorder.record("stimulus", "open", b"", port, self._connection_id, self._local_port)

    @classmethod
    def connect(
        cls, host: str, port: int, recorder: Recorder, timeout: float = DEFAULT_TIMEOUT
    ) -> StimulusChannel:
        return cls(_MessageChannel._open(host, port, timeout), port, recorder)

    def send(self, text: str, timeout: float = DEFAULT_TIMEOUT) -> str:
        data = text.encode("ascii") + b"\n"
        try:
            self._recorder.record("stimulus", "tx", data, self._port, self._connection_id, self._local_port)
            self._sock.sendall(data)
            self._sock.settimeout(timeout)
            while b"\n" not in self._buffer:
                chunk = self._sock.recv(4096)
                if not chunk:
                    raise LinkError(
                        f"stimulus port {self._port} closed while waiting for a reply to {text!r}"
                    )
                self._recorder.record(
                    "stimulus", "rx", chunk, self._port, self._connection_id, self._local_port
                )
                self._buffer += chunk
        except TimeoutError:
            raise DeadlineExceeded(
                f"no reply to stimulus {text!r} within {timeout:g} s",
                awaited=f"a reply to the stimulus {text!r}",
                timeout=timeout,
            ) from None
        except OSError as error:
            raise LinkError(f"stimulus port {self._port}: {error.strerror or error}") from None
        line, self._buffer = self._buffer.split(b"\n", 1)
        return line.decode("ascii", errors="replace").strip("\r\x00 ")

    def close(self) -> None:
        self._recorder.record("stimulus", "close", b"", self._port, self._connection_id, self._local_port)
        try:
            self._sock.close()
        except OSError:
            pass
