"""Fixtures for the emulator self-tests: a live emulator on loopback ports and a small wire client.

No fixed sleep decides a verdict: every wait is for a message, with a deadline.
"""

from __future__ import annotations

import socket
import time
from collections.abc import Callable, Iterator

import pytest

from conformance.emulator import EmulatorConfig, EmulatorThread
from conformance.protocol import NEED_DATA, ClientConnection, MessageReceived, RobotMessage

DEADLINE = 5.0

Match = int | tuple[int, ...] | Callable[[RobotMessage], bool]


def _matcher(match: Match) -> Callable[[RobotMessage], bool]:
    if isinstance(match, int):
        return lambda message: message.code == match
    if isinstance(match, tuple):
        codes = match
        return lambda message: message.code in codes
    return match


class Wire:
    """A raw TCP client of one emulator port: send text commands, wait for messages with deadlines."""

    def __init__(self, port: int, host: str = "127.0.0.1") -> None:
        self.sock = socket.create_connection((host, port), timeout=DEADLINE)
        self.codec = ClientConnection()
        self.received: list[RobotMessage] = []
        self.raw: list[bytes] = []
        self._unread: list[RobotMessage] = []
        self.eof = False
        self._sync = 0

    def send(self, text: str, terminator: bytes = b"\0") -> None:
        self.sock.sendall(text.encode("ascii") + terminator)

    def send_bytes(self, data: bytes) -> None:
        self.sock.sendall(data)

    def _pump(self, timeout: float) -> bool:
        """Read once; False on timeout or EOF."""
        if self.eof:
            return False
        self.sock.settimeout(max(timeout, 0.001))
        try:
            data = self.sock.recv(65536)
        except TimeoutError:
            return False
        except (ConnectionResetError, OSError):
            data = b""
        self.codec.receive_data(data)
        if data == b"":
            self.eof = True
        while True:
            event = self.codec.next_event()
            if event is NEED_DATA:
                break
            if isinstance(event, MessageReceived):
                self.received.append(event.message)
                self.raw.append(event.raw)
                self._unread.append(event.message)
        return not self.eof

    def wait_for(self, match: Match, timeout: float = DEADLINE) -> RobotMessage:
        """The first unread message matching; earlier unread messages are consumed."""
        predicate = _matcher(match)
        deadline = time.monotonic() + timeout
        while True:
            while self._unread:
                message = self._unread.pop(0)
                if predicate(message):
                    return message
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                raise AssertionError(f"no message matching {match!r} within {timeout} s")
            if not self._pump(remaining) and self.eof and not self._unread:
                raise AssertionError(f"connection closed before a message matching {match!r}")

    def collect_until(self, match: Match, timeout: float = DEADLINE) -> list[RobotMessage]:
        """Every unread message up to and including the first matching one."""
        predicate = _matcher(match)
        collected: list[RobotMessage] = []
        deadline = time.monotonic() + timeout
        while True:
            while self._unread:
                message = self._unread.pop(0)
                collected.append(message)
                if predicate(message):
                    return collected
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                raise AssertionError(f"no message matching {match!r} within {timeout} s: {collected}")
            if not self._pump(remaining) and self.eof and not self._unread:
                raise AssertionError(f"connection closed before {match!r}: {collected}")

    def request(self, text: str, match: Match | None = None, timeout: float = DEADLINE) -> RobotMessage:
        """Send a command and return the first reply that is not a status or monitoring message."""
        self.barrier()
        self.send(text)
        if match is None:
            return self.wait_for(lambda m: m.code not in (2007, 2015), timeout)
        return self.wait_for(match, timeout)

    def barrier(self, timeout: float = DEADLINE) -> list[RobotMessage]:
        """SyncCmdQueue(n): return everything received before [2097][n] (architecture.md, barriers)."""
        self._sync += 1
        marker = str(self._sync)
        self.send(f"SyncCmdQueue({marker})")
        collected = self.collect_until(lambda m: m.code == 2097 and m.body == marker, timeout)
        return collected[:-1]

    def closed_by_peer(self, timeout: float = DEADLINE) -> bool:
        deadline = time.monotonic() + timeout
        while not self.eof and time.monotonic() < deadline:
            self._pump(deadline - time.monotonic())
        return self.eof

    def close(self) -> None:
        try:
            self.sock.close()
        except OSError:
            pass


class Stimulus:
    """The stimulus port: one line per command, one reply line."""

    def __init__(self, port: int) -> None:
        self.sock = socket.create_connection(("127.0.0.1", port), timeout=DEADLINE)
        self.buffer = b""

    def send(self, text: str) -> str:
        self.sock.sendall(text.encode("ascii") + b"\n")
        while b"\n" not in self.buffer:
            data = self.sock.recv(4096)
            if not data:
                raise AssertionError("stimulus port closed")
            self.buffer += data
        line, self.buffer = self.buffer.split(b"\n", 1)
        return line.decode("ascii")

    def close(self) -> None:
        self.sock.close()


@pytest.fixture
def emulator_config() -> EmulatorConfig:
    return EmulatorConfig()


@pytest.fixture
def emulator(emulator_config: EmulatorConfig) -> Iterator[EmulatorThread]:
    thread = EmulatorThread(emulator_config)
    thread.start()
    try:
        yield thread
    finally:
        thread.stop()


def _greeted_wire(port: int) -> Iterator[Wire]:
    """A client of ``port`` that has read the [3000] banner (§3.1.1, §3.1.2), closed afterwards."""
    wire = Wire(port)
    wire.wait_for(3000)
    try:
        yield wire
    finally:
        wire.close()


@pytest.fixture
def control(emulator: EmulatorThread) -> Iterator[Wire]:
    yield from _greeted_wire(emulator.control_port)


@pytest.fixture
def monitor(emulator: EmulatorThread) -> Iterator[Wire]:
    yield from _greeted_wire(emulator.monitor_port)


@pytest.fixture
def stimulus(emulator: EmulatorThread) -> Iterator[Stimulus]:
    assert emulator.stimulus_port is not None
    port = Stimulus(emulator.stimulus_port)
    try:
        yield port
    finally:
        port.close()


def activate(control: Wire) -> None:
    control.send("ActivateRobot")
    control.wait_for(2000)
    assert status(control)[:2] == (1, 1)


def wait_status(
    control: Wire, predicate: Callable[[tuple[int, ...]], bool], timeout: float = DEADLINE
) -> None:
    """Poll GetStatusRobot until ``predicate`` holds (each poll is a reply, not a sleep)."""
    deadline = time.monotonic() + timeout
    while not predicate(status(control)):
        if time.monotonic() > deadline:
            raise AssertionError("the status never reached the expected state")


def wait_moving(control: Wire) -> None:
    """Until the robot moves (eob = eom = 0)."""
    wait_status(control, lambda fields: fields[5:] == (0, 0))


def status(control: Wire) -> tuple[int, ...]:
    reply = control.request("GetStatusRobot", 2007)
    return tuple(int(v) for v in reply.body.split(","))
