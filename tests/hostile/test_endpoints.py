"""Each hostile endpoint misbehaves exactly as its description says, and stops cleanly.

Every wait is for an event with a deadline; "sends nothing" can only be shown by a short quiet window.
"""

from __future__ import annotations

import re
import socket
import threading
import time

import pytest
from wire.peer import DEADLINE, Peer

from conformance.spec import load_specs
from hostile.endpoints import (
    BANNER,
    HOSTILE_DESCRIPTIONS,
    HOSTILE_ENDPOINTS,
    HOSTILE_TEXT,
    BannerThenClose,
    FloodWithoutTerminators,
    MonitorRefuses,
    NeverAnswers,
    RandomBytes,
    RandomCodes,
    ResetMidRun,
    Silent,
    SlowReplies,
)

FRAME = re.compile(rb"\A\[(\d{4})\]\[(.*)\]\Z", re.DOTALL)


def _refused(port: int) -> bool:
    try:
        socket.create_connection(("127.0.0.1", port), timeout=DEADLINE).close()
    except ConnectionRefusedError:
        return True
    return False


def test_silent_accepts_both_ports_and_sends_nothing_even_when_asked() -> None:
    with Silent() as endpoint:
        control, monitor = Peer(endpoint.control_port), Peer(endpoint.monitor_port)
        control.send(b"GetStatusRobot()\0")
        assert control.quiet_for() == b"" and not control.eof
        assert monitor.quiet_for() == b"" and not monitor.eof
        control.close()
        monitor.close()


def test_banner_then_close_sends_the_banner_and_closes_on_both_ports() -> None:
    with BannerThenClose() as endpoint:
        for port in (endpoint.control_port, endpoint.monitor_port):
            peer = Peer(port)
            peer.wait_closed()
            assert peer.data == BANNER
            peer.close()


def _collect(port: int, size: int) -> bytes:
    peer = Peer(port)
    peer.wait_for(lambda p: len(p.data) >= size)
    peer.close()
    return peer.data[:size]


def test_random_bytes_sends_seeded_bursts_that_contain_nuls_and_repeat_for_the_same_seed() -> None:
    with RandomBytes(seed=7) as first, RandomBytes(seed=7) as again, RandomBytes(seed=8) as other:
        data = _collect(first.control_port, 20000)
        assert b"\0" in data
        assert _collect(again.control_port, 20000) == data
        assert _collect(other.control_port, 20000) != data


def test_random_bytes_stops_after_its_total_byte_budget() -> None:
    with RandomBytes(total_bytes=30000) as endpoint:
        peer = Peer(endpoint.control_port)
        peer.wait_for(lambda p: len(p.data) >= 30000)
        assert peer.quiet_for() == b""
        assert endpoint.bytes_left == 0
        peer.close()


def test_flood_without_terminators_never_sends_a_nul_and_is_bounded() -> None:
    with FloodWithoutTerminators(total_bytes=40000) as endpoint:
        peer = Peer(endpoint.control_port)
        peer.send(b"GetStatusRobot()\0" * 100)  # its replies are read and thrown away
        peer.wait_for(lambda p: len(p.data) >= 40000 + len(BANNER) - 2)
        assert b"\0" not in peer.data
        assert peer.data.startswith(b"[3000][Connected")
        assert peer.quiet_for() == b""
        peer.close()


def test_a_flood_is_rate_limited_instead_of_spinning() -> None:
    with FloodWithoutTerminators(bytes_per_second=100_000) as endpoint:
        peer = Peer(endpoint.control_port)
        peer.quiet_for(0.5)
        # At most one burst of bytes_per_second/10 per 50 ms: 0.5 s brings at most ~11 bursts.
        assert len(peer.data) <= 12 * 10_000
        peer.close()


def test_never_answers_greets_both_ports_and_then_answers_no_command() -> None:
    with NeverAnswers() as endpoint:
        control, monitor = Peer(endpoint.control_port), Peer(endpoint.monitor_port)
        control.wait_frames(1)
        monitor.wait_frames(1)
        control.send(b"GetStatusRobot()\0ActivateRobot()\n")
        deadline = time.monotonic() + DEADLINE
        while len(endpoint.commands) < 2 and time.monotonic() < deadline:
            time.sleep(0.01)
        assert endpoint.commands == [b"GetStatusRobot()", b"ActivateRobot()"]
        assert control.quiet_for() == b"" and control.data == BANNER
        assert monitor.data == BANNER
        control.close()
        monitor.close()


def test_random_codes_answers_each_command_with_one_documented_code() -> None:
    documented = set(load_specs().codes)
    with RandomCodes(seed=3) as endpoint:
        peer = Peer(endpoint.control_port)
        commands = [b"GetStatusRobot()\0", b"ActivateRobot()\n", b"Nonsense(1,2)\0"] * 10
        peer.send(b"".join(commands))
        frames = peer.wait_frames(1 + len(commands))
        assert frames[0] + b"\0" == BANNER
        codes = []
        for frame in frames[1:]:
            match = FRAME.match(frame)
            assert match, frame
            codes.append(int(match.group(1)))
        assert set(codes) <= documented
        assert len(set(codes)) > 1  # random, not one fixed answer
        assert peer.quiet_for() == b""  # one answer per command, no more
        peer.close()


def test_random_codes_gives_the_same_answers_for_the_same_seed() -> None:
    def answers(seed: int) -> bytes:
        with RandomCodes(seed=seed) as endpoint:
            peer = Peer(endpoint.control_port)
            peer.send(b"GetStatusRobot()\0" * 5)
            peer.wait_frames(6)
            peer.close()
            return peer.data

    assert answers(5) == answers(5)


def test_hostile_texts_inject_markup_and_escapes_into_texts_but_keep_codes_and_numbers() -> None:
    with HOSTILE_ENDPOINTS["hostile_texts"]() as endpoint:
        peer = Peer(endpoint.control_port)
        peer.send(b"Nonsense()\0GetStatusRobot()\0")
        frames = peer.wait_code(2007)
        assert frames[0] == b"[3000][Connected to MCS500 R1 v11.1.4" + HOSTILE_TEXT.encode() + b"]"
        error = next(frame for frame in frames if frame.startswith(b"[1001]"))
        assert HOSTILE_TEXT.encode() in error
        status = next(frame for frame in frames if frame.startswith(b"[2007]"))
        assert re.fullmatch(rb"\[2007\]\[[0-9,]+\]", status)
        monitor = Peer(endpoint.monitor_port)
        assert HOSTILE_TEXT.encode() in monitor.wait_frames(1)[0]
        peer.close()
        monitor.close()


def test_slow_replies_greets_at_once_and_answers_two_seconds_late() -> None:
    with SlowReplies() as endpoint:
        started = time.monotonic()
        peer = Peer(endpoint.control_port)
        peer.wait_code(3000, deadline=1.5)
        sent = time.monotonic()
        peer.send(b"GetStatusRobot()\0")
        peer.wait_code(2007)
        assert time.monotonic() - sent >= 1.9
        assert sent - started < 1.5
        peer.close()


def test_reset_mid_run_resets_every_connection_and_then_refuses_both_ports() -> None:
    with ResetMidRun(seconds=0.5) as endpoint:
        control, monitor = Peer(endpoint.control_port), Peer(endpoint.monitor_port)
        control.wait_code(3000)
        control.wait_closed()
        monitor.wait_closed()
        assert isinstance(control.error, ConnectionResetError)
        assert _refused(endpoint.control_port) and _refused(endpoint.monitor_port)


def test_monitor_refuses_serves_the_control_port_and_refuses_the_monitoring_port() -> None:
    with MonitorRefuses() as endpoint:
        assert _refused(endpoint.monitor_port)
        peer = Peer(endpoint.control_port)
        peer.send(b"GetStatusRobot()\0")
        assert peer.wait_code(2007)[0] + b"\0" == BANNER
        peer.close()


@pytest.mark.parametrize("kind", sorted(HOSTILE_ENDPOINTS))
def test_every_registered_endpoint_serves_loopback_ports_without_stimulus_and_stops_cleanly(
    kind: str,
) -> None:
    before = set(threading.enumerate())
    with HOSTILE_ENDPOINTS[kind]() as endpoint:
        assert endpoint.host == "127.0.0.1"
        assert endpoint.stimulus_port is None
        assert 0 < endpoint.control_port != endpoint.monitor_port > 0
        Peer(endpoint.control_port).close()
    deadline = time.monotonic() + DEADLINE
    while time.monotonic() < deadline:
        leftover = {t for t in threading.enumerate() if t not in before and t.is_alive()}
        if not leftover:
            break
        time.sleep(0.01)
    assert leftover == set()
    assert HOSTILE_DESCRIPTIONS[kind] and "\n" not in HOSTILE_DESCRIPTIONS[kind]
