"""Suite-side channels against tiny scripted endpoints on 127.0.0.1: deadlines, barriers, link failures."""

from __future__ import annotations

import socket
import struct
import threading
import time
from collections.abc import Callable, Iterator

import pytest

from conformance.protocol import Command
from conformance.transcript import Recorder
from conformance.transport import (
    ControlChannel,
    DeadlineExceeded,
    LinkError,
    MonitoringChannel,
    StimulusChannel,
)

Script = Callable[[socket.socket], None]


@pytest.fixture
def endpoint() -> Iterator[Callable[[Script], int]]:
    """Start a one-connection TCP endpoint on a free loopback port that runs ``script``."""
    servers: list[socket.socket] = []
    threads: list[threading.Thread] = []

    def start(script: Script) -> int:
        server = socket.create_server(("127.0.0.1", 0))
        servers.append(server)

        def serve() -> None:
            try:
                conn, _ = server.accept()
            except OSError:
                return
            with conn:
                script(conn)

        thread = threading.Thread(target=serve, daemon=True)
        thread.start()
        threads.append(thread)
        return int(server.getsockname()[1])

    yield start
    for server in servers:
        server.close()
    for thread in threads:
        thread.join(timeout=5)


def read_frame(conn: socket.socket) -> bytes:
    data = b""
    while not data.endswith(b"\x00"):
        chunk = conn.recv(1)
        if not chunk:
            break
        data += chunk
    return data[:-1]


def echo_robot(conn: socket.socket) -> None:
    conn.sendall(b"[3000][Connected to MCS500 R1 v11.1.4]\x00")
    while True:
        frame = read_frame(conn)
        if not frame:
            return
        text = frame.decode()
        if text.startswith("SyncCmdQueue("):
            conn.sendall(b"[2097][" + text[13:-1].encode() + b"]\x00")
        elif text == "GetJointVel":
            conn.sendall(b"[3012][End of block.]\x00[2152][25.000]\x00")


def test_the_banner_is_read_on_connect(endpoint: Callable[[Script], int]) -> None:
    port = endpoint(echo_robot)
    with ControlChannel.connect("127.0.0.1", port, Recorder(), timeout=2) as channel:
        assert channel.banner is not None and channel.banner.code == 3000


def test_request_returns_the_first_matching_reply(endpoint: Callable[[Script], int]) -> None:
    port = endpoint(echo_robot)
    with ControlChannel.connect("127.0.0.1", port, Recorder(), timeout=2) as channel:
        reply = channel.request(Command("GetJointVel", parens=False), expect={2152}, timeout=2)
        assert reply.body == "25.000"


def test_exchange_returns_every_message_before_the_barrier(endpoint: Callable[[Script], int]) -> None:
    port = endpoint(echo_robot)
    with ControlChannel.connect("127.0.0.1", port, Recorder(), timeout=2) as channel:
        replies = channel.exchange(Command("GetJointVel", parens=False), timeout=2)
        assert [reply.code for reply in replies] == [3012, 2152]
        assert channel.exchange("Nothing", timeout=2) == []


def test_waiting_past_the_deadline_raises_deadline_exceeded(endpoint: Callable[[Script], int]) -> None:
    port = endpoint(echo_robot)
    with ControlChannel.connect("127.0.0.1", port, Recorder(), timeout=2) as channel:
        with pytest.raises(DeadlineExceeded):
            channel.wait_for({9999}, timeout=0.2)


def test_a_refused_connection_is_a_link_error() -> None:
    probe = socket.create_server(("127.0.0.1", 0))
    port = probe.getsockname()[1]
    probe.close()
    with pytest.raises(LinkError, match="cannot connect"):
        ControlChannel.connect("127.0.0.1", port, Recorder(), timeout=1)


def test_an_endpoint_that_closes_is_a_link_error_not_a_timeout(endpoint: Callable[[Script], int]) -> None:
    def banner_then_close(conn: socket.socket) -> None:
        conn.sendall(b"[3000][Connected to MCS500 R1 v11.1.4]\x00")

    port = endpoint(banner_then_close)
    channel = ControlChannel.connect("127.0.0.1", port, Recorder(), timeout=2)
    assert channel.closed_by_peer(timeout=2)
    with pytest.raises(LinkError) as raised:
        channel.wait_for({2000}, timeout=5)
    assert not isinstance(raised.value, DeadlineExceeded)
    channel.close()


def test_a_reset_connection_is_a_link_error(endpoint: Callable[[Script], int]) -> None:
    def banner_then_reset(conn: socket.socket) -> None:
        conn.sendall(b"[3000][x]\x00")
        conn.setsockopt(socket.SOL_SOCKET, socket.SO_LINGER, struct.pack("ii", 1, 0))

    port = endpoint(banner_then_reset)
    # The reset may already reach the connect (loopback is fast): wherever it lands, it is a link error,
    # and never a deadline that ran out.
    with pytest.raises(LinkError) as raised:
        channel = ControlChannel.connect("127.0.0.1", port, Recorder(), timeout=2)
        try:
            assert channel.closed_by_peer(timeout=2)
            channel.send(Command("GetStatusRobot"))
            channel.wait_for({2007}, timeout=2)
        finally:
            channel.close()
    assert not isinstance(raised.value, DeadlineExceeded)


def test_a_silent_endpoint_gives_a_channel_without_banner_once_the_banner_deadline_passed(
    endpoint: Callable[[Script], int],
) -> None:
    done = threading.Event()
    port = endpoint(lambda conn: done.wait(5))
    started = time.monotonic()
    channel = ControlChannel.connect("127.0.0.1", port, Recorder(), timeout=0.3)
    try:
        assert channel.banner is None and channel.banner_missing
        assert 0.25 < time.monotonic() - started < 2.0
        assert not channel.closed
    finally:
        channel.close()
        done.set()


def test_a_deadline_says_what_was_awaited_and_how_long(endpoint: Callable[[Script], int]) -> None:
    done = threading.Event()
    port = endpoint(lambda conn: done.wait(5))
    channel = ControlChannel.connect("127.0.0.1", port, Recorder(), timeout=0.2, read_banner=False)
    try:
        with pytest.raises(DeadlineExceeded) as raised:
            channel.wait_for({2000}, timeout=0.2)
        assert str(raised.value) == f"no message with code [2000] on control port {port} within 0.2 s"
        assert raised.value.awaited == f"a message with code [2000] on the control port {port}"
        assert raised.value.timeout == 0.2
        with pytest.raises(DeadlineExceeded) as barrier:
            channel.barrier(timeout=0.2)
        assert barrier.value.requirement == "CMD-SyncCmdQueue"
        assert "[2097]" in barrier.value.awaited
    finally:
        channel.close()
        done.set()


def test_every_byte_is_recorded_with_port_and_direction(endpoint: Callable[[Script], int]) -> None:
    recorder = Recorder()
    port = endpoint(echo_robot)
    with ControlChannel.connect("127.0.0.1", port, recorder, timeout=2) as channel:
        channel.exchange(Command("GetJointVel", parens=False), timeout=2)
    directions = [entry.direction for entry in recorder.entries]
    assert directions[0] == "open" and directions[-1] == "close"
    sent = b"".join(entry.data for entry in recorder.entries if entry.direction == "tx")
    received = b"".join(entry.data for entry in recorder.entries if entry.direction == "rx")
    assert sent.startswith(b"GetJointVel\x00SyncCmdQueue(")
    assert received.startswith(b"[3000][Connected")
    assert {entry.port for entry in recorder.entries} == {port}


def test_the_send_guard_can_refuse_a_command(endpoint: Callable[[Script], int]) -> None:
    port = endpoint(echo_robot)
    with ControlChannel.connect("127.0.0.1", port, Recorder(), timeout=2) as channel:

        def refuse_motion(cmd: Command) -> None:
            if cmd.name.startswith("Move"):
                raise LinkError(f"motion not allowed: {cmd}")

        channel.send_guard = refuse_motion
        with pytest.raises(LinkError, match="motion not allowed"):
            channel.send("MoveJoints(0,0,0,0)")
        channel.send("GetJointVel")


def test_monitoring_collects_until_a_condition_holds(endpoint: Callable[[Script], int]) -> None:
    def stream(conn: socket.socket) -> None:
        conn.sendall(b"[3000][x]\x00" + b"".join(b"[2230][%d]\x00" % t for t in range(5)))
        conn.recv(1)

    port = endpoint(stream)
    with MonitoringChannel.connect("127.0.0.1", port, Recorder(), timeout=2) as channel:
        cycles = channel.collect(lambda got: sum(m.code == 2230 for m in got) >= 3, timeout=2)
        assert [m.code for m in cycles][:4] == [3000, 2230, 2230, 2230]


def test_the_stimulus_channel_returns_one_reply_line(endpoint: Callable[[Script], int]) -> None:
    def stimulus(conn: socket.socket) -> None:
        buffer = b""
        while b"\n" not in buffer:
            buffer += conn.recv(64)
        conn.sendall(b"ok\n")

    port = endpoint(stimulus)
    channel = StimulusChannel.connect("127.0.0.1", port, Recorder(), timeout=2)
    assert channel.send("estop 1", timeout=2) == "ok"
    channel.close()
