"""Robustness: random bytes and random command text never crash the emulator or stall its stream.

Hypothesis runs with a deterministic profile (derandomize) and a modest number of examples, so the run
is reproducible and stays within the time budget of the test suite.
"""

from __future__ import annotations

import socket
import threading
from collections.abc import Callable
from typing import TypeVar

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from conformance.emulator import EmulatorConfig, EmulatorThread, load_spec_set

from .conftest import Wire

Example = TypeVar("Example")

ROBUST = settings(
    derandomize=True,
    max_examples=40,
    deadline=None,
    suppress_health_check=[HealthCheck.too_slow],
)
COMMAND_NAMES = sorted(load_spec_set(None).commands)
ARGUMENT = st.one_of(
    st.integers(-100_000, 100_000).map(str),
    st.floats(allow_nan=True, allow_infinity=True).map(repr),
    st.text(alphabet="abcXYZ019.,-+()*eE[] ", max_size=8),
)
COMMAND_TEXT = st.builds(
    lambda prefix, name, args, parens: f"{prefix}{name}" + (f"({','.join(args)})" if parens else ""),
    st.sampled_from(["", "-"]),
    st.sampled_from(COMMAND_NAMES),
    st.lists(ARGUMENT, max_size=7),
    st.booleans(),
)


class _Session:
    """One emulator, a monitoring client and a control client reopened when the emulator closed it."""

    def __init__(self, emulator: EmulatorThread) -> None:
        self.emulator = emulator
        self.monitor = Wire(emulator.monitor_port)
        self.control = Wire(emulator.control_port)

    def check_alive(self) -> None:
        """The emulator still answers and its monitoring stream still flows."""
        if self.control.eof or self.control.closed_by_peer(timeout=0.01):
            self.control.close()
            self.control = Wire(self.emulator.control_port)
        self.control.barrier(timeout=5)
        # The stream may be at 1 s after a random SetMonitoringInterval: restore the default first.
        self.control.send("SetMonitoringInterval(0.015)")
        self.control.barrier(timeout=5)
        if self.monitor.eof:
            self.monitor.close()
            self.monitor = Wire(self.emulator.monitor_port)
        self.monitor.wait_for(2230, timeout=3)
        self.monitor.wait_for(2230, timeout=3)

    def close(self) -> None:
        self.control.close()
        self.monitor.close()


def _no_emulator_errors(caplog: pytest.LogCaptureFixture) -> None:
    failures = [r for r in caplog.records if r.name.startswith("conformance.emulator") and r.levelno >= 40]
    assert failures == [], failures[0].getMessage() if failures else ""


def _fuzz_control_port(
    strategy: st.SearchStrategy[Example],
    send: Callable[[Wire, Example], None],
    caplog: pytest.LogCaptureFixture,
) -> None:
    """Send every example on the control port of one emulator; after each, the emulator must still
    answer and stream, and at the end it must have logged no failure."""
    with EmulatorThread(EmulatorConfig()) as emulator:
        session = _Session(emulator)

        @ROBUST
        @given(strategy)
        def feed(example: Example) -> None:
            send(session.control, example)
            session.check_alive()

        try:
            feed()
        finally:
            session.close()
    _no_emulator_errors(caplog)


def _send_bytes(control: Wire, data: bytes) -> None:
    control.send_bytes(data + b"\0")


def _send_commands(control: Wire, commands: list[str]) -> None:
    for text in commands:
        control.send(text)


def test_random_bytes_never_crash_the_emulator_or_stall_monitoring(caplog: pytest.LogCaptureFixture) -> None:
    _fuzz_control_port(st.binary(max_size=300), _send_bytes, caplog)


def test_random_command_text_never_crashes_the_emulator_or_stalls_monitoring(
    caplog: pytest.LogCaptureFixture,
) -> None:
    _fuzz_control_port(st.lists(COMMAND_TEXT, min_size=1, max_size=5), _send_commands, caplog)


def test_hundred_concurrent_control_connections_admit_exactly_one(emulator: EmulatorThread) -> None:
    results: list[tuple[socket.socket, bytes]] = []
    lock = threading.Lock()
    barrier = threading.Barrier(100)
    sockets: list[socket.socket] = []

    def connect() -> None:
        barrier.wait()
        sock = socket.create_connection(("127.0.0.1", emulator.control_port), timeout=10)
        with lock:
            sockets.append(sock)
        data = b""
        while b"\0" not in data:
            chunk = sock.recv(4096)
            if not chunk:
                break
            data += chunk
        with lock:
            results.append((sock, data.split(b"\0", 1)[0]))

    threads = [threading.Thread(target=connect) for _ in range(100)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(20)
    try:
        assert len(results) == 100
        accepted = [sock for sock, first in results if first.startswith(b"[3000]")]
        refused = [sock for sock, first in results if first.startswith(b"[3001]")]
        assert len(accepted) == 1 and len(refused) == 99
        for sock in refused:  # each refused connection is closed by the emulator
            sock.settimeout(5)
            while sock.recv(4096):
                pass
    finally:
        for sock in sockets:
            sock.close()
