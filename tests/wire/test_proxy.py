"""The wire proxy does exactly what each rule says, and nothing else when it has no rule.

Rules that the emulator shows best (banner, ActivateRobot, SyncCmdQueue) are checked against a bundled
emulator; the others against a scripted upstream that sends known frames, so the expected bytes are
exact. Every wait is for an event with a deadline; only "nothing more arrives" needs a short window.
"""

from __future__ import annotations

import re
import socket
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

from conformance.emulator import EmulatorConfig, EmulatorThread
from wire.peer import DEADLINE, Peer
from wire.proxy import (
    AddField,
    Delay,
    DelayCommand,
    DropBanner,
    DropCode,
    DropCommand,
    DropField,
    Duplicate,
    ReorderPair,
    ReplaceCode,
    ResetAfter,
    RewriteBody,
    RewriteCommand,
    Rule,
    TruncateBanner,
    WireProxy,
    parse_rule,
)

BANNER = b"[3000][Connected to MCS500 R1 v11.1.4]\0"


class ScriptedUpstream:
    """A fake robot: on each connection it sends ``greeting``, then answers each NUL-terminated command
    with ``answer(command)`` and records every byte it receives."""

    def __init__(self, greeting: bytes = b"", answer: Callable[[bytes], bytes] | None = None) -> None:
        self.greeting = greeting
        self.answer = answer
        self.received = b""
        self.listener = socket.create_server(("127.0.0.1", 0))
        self.port: int = self.listener.getsockname()[1]
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._serve, daemon=True)
        self._connections: list[socket.socket] = []

    def __enter__(self) -> ScriptedUpstream:
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self.listener.close()
        for conn in self._connections:
            conn.close()
        self._thread.join(DEADLINE)

    def _serve(self) -> None:
        self.listener.settimeout(0.05)
        while not self._stop.is_set():
            try:
                conn, _ = self.listener.accept()
            except (TimeoutError, OSError):
                continue
            self._connections.append(conn)
            threading.Thread(target=self._handle, args=(conn,), daemon=True).start()

    def _handle(self, conn: socket.socket) -> None:
        try:
            conn.sendall(self.greeting)
            pending = b""
            while not self._stop.is_set():
                chunk = conn.recv(65536)
                if not chunk:
                    return
                self.received += chunk
                pending += chunk
                *commands, pending = pending.split(b"\0")
                for command in commands:
                    if self.answer is not None:
                        conn.sendall(self.answer(command))
        except OSError:
            return


@pytest.fixture(scope="module")
def robot() -> Iterator[EmulatorThread]:
    with EmulatorThread(EmulatorConfig(control_port=0, monitor_port=0, stimulus_port=0)) as emulator:
        yield emulator


def _through(upstream: ScriptedUpstream, *rules: Rule) -> WireProxy:
    # The scripted upstream serves both ports on one listener: enough for frame rules.
    return WireProxy("127.0.0.1", upstream.port, upstream.port, rules=list(rules))


def test_a_transparent_proxy_delivers_the_emulator_banner_and_a_status_reply_byte_for_byte(
    robot: EmulatorThread,
) -> None:
    direct = Peer(robot.control_port)
    direct.send(b"GetStatusRobot()\0")
    expected = direct.wait_frames(2)
    direct.close()
    with WireProxy("127.0.0.1", robot.control_port, robot.monitor_port) as proxy:
        peer = Peer(proxy.control_port)
        peer.send(b"GetStatusRobot()\0")
        assert peer.wait_frames(2)[:2] == expected[:2]
        assert peer.data.startswith(BANNER)
        monitor = Peer(proxy.monitor_port)
        assert monitor.wait_frames(1)[0] + b"\0" == BANNER
        peer.close()
        monitor.close()


def test_a_transparent_proxy_forwards_arbitrary_bytes_unchanged_in_both_directions() -> None:
    # Not UTF-8, a frame that is not [code][body], an empty frame and an unterminated tail.
    greeting = b"[3000][caf\xe9 \xff\xfe]\0garbage\0\0[2007][1,2]\0tail without NUL"
    with ScriptedUpstream(greeting) as upstream, _through(upstream) as proxy:
        peer = Peer(proxy.control_port)
        sent = b"GetStatusRobot()\nHalf(\0\xff\x00tail"
        for byte in sent:  # one byte at a time: the proxy must not depend on chunk boundaries
            peer.send(bytes([byte]))
        peer.wait_for(lambda p: p.data == greeting)
        deadline = time.monotonic() + DEADLINE
        while upstream.received != sent and time.monotonic() < deadline:
            time.sleep(0.01)
        assert upstream.received == sent
        peer.close()


def test_replace_code_turns_the_activate_robot_reply_2000_into_2001(robot: EmulatorThread) -> None:
    with WireProxy(
        "127.0.0.1", robot.control_port, robot.monitor_port, rules=[ReplaceCode(2000, 2001)]
    ) as proxy:
        peer = Peer(proxy.control_port)
        peer.send(b"DeactivateRobot()\0ActivateRobot()\0")
        frames = peer.wait_code(2001)
        assert b"[2001][Motors activated.]" in frames
        assert not any(frame.startswith(b"[2000]") for frame in frames)
        peer.close()


def test_replace_code_with_a_count_and_a_body_pattern_replaces_only_the_matching_first_frames() -> None:
    greeting = b"[2000][a]\0[2000][b]\0[2000][a]\0[2000][a]\0[9999][end]\0"
    with (
        ScriptedUpstream(greeting) as upstream,
        _through(upstream, ReplaceCode(2000, 2001, when_body="a", count=2)) as p,
    ):
        peer = Peer(p.control_port)
        assert peer.wait_code(9999) == [
            b"[2001][a]",
            b"[2000][b]",
            b"[2001][a]",
            b"[2000][a]",
            b"[9999][end]",
        ]
        peer.close()


def test_replace_code_on_the_monitor_port_only_leaves_the_control_port_alone(robot: EmulatorThread) -> None:
    rules = [ReplaceCode(3000, 3999, port="monitor")]
    with WireProxy("127.0.0.1", robot.control_port, robot.monitor_port, rules=rules) as proxy:
        control, monitor = Peer(proxy.control_port), Peer(proxy.monitor_port)
        assert control.wait_frames(1)[0].startswith(b"[3000]")
        assert monitor.wait_frames(1)[0].startswith(b"[3999]")
        control.close()
        monitor.close()


def test_drop_code_never_delivers_that_code_and_delivers_the_rest_in_order() -> None:
    greeting = b"[2007][1]\0[2026][2]\0[2007][3]\0[9999][end]\0"
    with ScriptedUpstream(greeting) as upstream, _through(upstream, DropCode(2007)) as proxy:
        peer = Peer(proxy.control_port)
        assert peer.wait_code(9999) == [b"[2026][2]", b"[9999][end]"]
        peer.close()


def test_drop_field_and_add_field_change_the_number_of_fields_of_one_code() -> None:
    greeting = b"[2007][1,1,0,0,0,1,1]\0[2026][0.5,1.5]\0[2040][]\0[9999][end]\0"
    rules = [DropField(2007, 0), DropField(2007, -1), AddField(2026, "9.0"), AddField(2040, "x")]
    with ScriptedUpstream(greeting) as upstream, _through(upstream, *rules) as proxy:
        peer = Peer(proxy.control_port)
        assert peer.wait_code(9999) == [
            b"[2007][1,0,0,0,1]",
            b"[2026][0.5,1.5,9.0]",
            b"[2040][x]",
            b"[9999][end]",
        ]
        peer.close()


def test_reorder_pair_swaps_a_directly_following_pair_and_leaves_other_orders_alone() -> None:
    greeting = b"[2044][x]\0[3004][y]\0[2044][a]\0[2007][b]\0[3004][c]\0[9999][end]\0"
    with ScriptedUpstream(greeting) as upstream, _through(upstream, ReorderPair(2044, 3004)) as proxy:
        peer = Peer(proxy.control_port)
        frames = peer.wait_code(9999)
        assert frames == [
            b"[3004][y]",
            b"[2044][x]",
            b"[2044][a]",
            b"[2007][b]",
            b"[3004][c]",
            b"[9999][end]",
        ]
        peer.close()


def test_reorder_pair_delivers_a_lone_first_frame_after_its_flush_deadline() -> None:
    with (
        ScriptedUpstream(b"[2044][alone]\0") as upstream,
        _through(upstream, ReorderPair(2044, 3004)) as proxy,
    ):
        started = time.monotonic()
        peer = Peer(proxy.control_port)
        assert peer.wait_code(2044) == [b"[2044][alone]"]
        assert time.monotonic() - started >= 0.15  # it was held (flush_after = 0.2 s), not lost
        peer.close()


def test_delay_holds_every_frame_back_and_keeps_their_order() -> None:
    greeting = b"[3000][banner]\0"
    with (
        ScriptedUpstream(greeting, answer=lambda cmd: b"[2007][" + cmd + b"]\0") as upstream,
        _through(upstream, Delay(0.5, skip_banner=True)) as proxy,
    ):
        peer = Peer(proxy.control_port)
        peer.wait_code(3000)
        sent = time.monotonic()
        peer.send(b"one\0two\0three\0")
        frames = peer.wait_frames(4)
        assert time.monotonic() - sent >= 0.45
        assert frames == [b"[3000][banner]", b"[2007][one]", b"[2007][two]", b"[2007][three]"]
        peer.close()


def test_delay_of_one_code_also_holds_back_the_frames_behind_it() -> None:
    greeting = b"[2007][slow]\0[2026][fast]\0"
    with ScriptedUpstream(greeting) as upstream, _through(upstream, Delay(0.4, code=2007)) as proxy:
        started = time.monotonic()
        peer = Peer(proxy.control_port)
        assert peer.wait_frames(2) == [b"[2007][slow]", b"[2026][fast]"]
        assert time.monotonic() - started >= 0.35
        peer.close()


def test_duplicate_delivers_each_frame_of_the_code_twice() -> None:
    greeting = b"[2007][1]\0[2026][2]\0[9999][end]\0"
    with ScriptedUpstream(greeting) as upstream, _through(upstream, Duplicate(2007)) as proxy:
        peer = Peer(proxy.control_port)
        assert peer.wait_code(9999) == [b"[2007][1]", b"[2007][1]", b"[2026][2]", b"[9999][end]"]
        peer.close()


def _until(condition: Callable[[], bool], deadline_s: float = 5.0) -> None:
    """Polls ``condition`` (an emulator state the test cannot be told of) until true or the deadline."""
    end = time.monotonic() + deadline_s
    while not condition():
        assert time.monotonic() < end, "condition not reached before the deadline"
        time.sleep(0.01)


def test_truncate_banner_shortens_only_the_first_banner_body_of_each_connection(
    robot: EmulatorThread,
) -> None:
    with WireProxy("127.0.0.1", robot.control_port, robot.monitor_port, rules=[TruncateBanner(9)]) as proxy:
        for _ in range(2):
            peer = Peer(proxy.control_port)
            assert peer.wait_frames(1)[0] == b"[3000][Connected]"
            peer.close()
            # The emulator learns of the close through the proxy; until then a new connection would be
            # refused with [3001] (one control connection at a time, §3.1.1), not banner-greeted.
            _until(lambda: not robot.emulator.control_connected if robot.emulator else True)


def test_truncate_banner_without_framing_cuts_the_frame_itself() -> None:
    greeting = b"[3000][Connected to MCS500 R1 v11.1.4]\0[3000][again]\0"
    with (
        ScriptedUpstream(greeting) as upstream,
        _through(upstream, TruncateBanner(10, keep_framing=False)) as proxy,
    ):
        peer = Peer(proxy.control_port)
        assert peer.wait_frames(2) == [b"[3000][Con", b"[3000][again]"]
        peer.close()


def test_drop_banner_starts_the_connection_with_the_first_reply(robot: EmulatorThread) -> None:
    with WireProxy("127.0.0.1", robot.control_port, robot.monitor_port, rules=[DropBanner()]) as proxy:
        peer = Peer(proxy.control_port)
        peer.send(b"GetStatusRobot()\0")
        assert peer.wait_frames(1)[0].startswith(b"[2007][")
        peer.close()


def test_rewrite_body_applies_a_function_or_a_regex_to_the_chosen_code() -> None:
    greeting = b"[3000][Connected to MCS500]\0[1001][Empty command]\0[2007][1,2]\0"
    rules = [
        RewriteBody(3000, pattern=r"MCS500", repl="M999"),
        RewriteBody(None, func=lambda code, body: body.upper() if code >= 1000 and code < 2000 else body),
    ]
    with ScriptedUpstream(greeting) as upstream, _through(upstream, *rules) as proxy:
        peer = Peer(proxy.control_port)
        assert peer.wait_frames(3) == [b"[3000][Connected to M999]", b"[1001][EMPTY COMMAND]", b"[2007][1,2]"]
        peer.close()


def test_drop_command_leaves_sync_cmd_queue_unanswered_while_get_status_robot_is_answered(
    robot: EmulatorThread,
) -> None:
    with WireProxy(
        "127.0.0.1", robot.control_port, robot.monitor_port, rules=[DropCommand("SyncCmdQueue")]
    ) as p:
        peer = Peer(p.control_port)
        peer.send(b"SyncCmdQueue(7)\0GetStatusRobot()\0")
        # The robot answers in order: a [2097] that was forwarded would arrive before the [2007].
        frames = peer.wait_code(2007)
        assert not any(frame.startswith(b"[2097]") for frame in frames)
        assert not any(frame.startswith(b"[2097]") for frame in peer.quiet_for().split(b"\0"))
        peer.close()


def test_rewrite_command_forwards_the_rewritten_command_with_its_terminator() -> None:
    rule = RewriteCommand("SyncCmdQueue", lambda text: text.replace("7", "8"))
    with (
        ScriptedUpstream(answer=lambda cmd: b"[2097][" + cmd + b"]\0") as upstream,
        _through(upstream, rule) as proxy,
    ):
        peer = Peer(proxy.control_port)
        peer.send(b"SyncCmdQueue(7)\0Other(7)\0")
        assert peer.wait_frames(2) == [b"[2097][SyncCmdQueue(8)]", b"[2097][Other(7)]"]
        peer.close()


def test_delay_command_holds_back_that_command_and_those_behind_it_but_not_earlier_ones() -> None:
    received: list[tuple[bytes, float]] = []

    def answer(command: bytes) -> bytes:
        received.append((command, time.monotonic()))
        return b"[2097][" + command + b"]\0"

    with ScriptedUpstream(answer=answer) as upstream, _through(upstream, DelayCommand(0.4, "Slow")) as proxy:
        peer = Peer(proxy.control_port)
        sent = time.monotonic()
        peer.send(b"Fast()\0Slow()\0After()\0")
        assert peer.wait_frames(3) == [b"[2097][Fast()]", b"[2097][Slow()]", b"[2097][After()]"]
        assert received[0][1] - sent < 0.3
        assert received[1][1] - sent >= 0.35 and received[2][1] >= received[1][1]
        peer.close()


def _refused(port: int) -> bool:
    try:
        socket.create_connection(("127.0.0.1", port), timeout=DEADLINE).close()
    except ConnectionRefusedError:
        return True
    return False


def test_reset_after_seconds_resets_every_connection_and_then_refuses_new_ones(robot: EmulatorThread) -> None:
    rules = [ResetAfter(seconds=0.5)]
    with WireProxy("127.0.0.1", robot.control_port, robot.monitor_port, rules=rules) as proxy:
        control, monitor = Peer(proxy.control_port), Peer(proxy.monitor_port)
        control.wait_code(3000)
        control.wait_closed()
        monitor.wait_closed()
        assert isinstance(control.error, ConnectionResetError)
        assert isinstance(monitor.error, ConnectionResetError)
        assert proxy.dead
        assert _refused(proxy.control_port) and _refused(proxy.monitor_port)


def test_reset_after_frames_resets_once_that_many_frames_were_delivered() -> None:
    greeting = b"[3000][banner]\0"
    with (
        ScriptedUpstream(greeting, answer=lambda cmd: b"[2007][" + cmd + b"]\0") as upstream,
        _through(upstream, ResetAfter(frames=2)) as proxy,
    ):
        peer = Peer(proxy.control_port)
        peer.send(b"one\0")
        peer.wait_closed()
        assert peer.frames() == [b"[3000][banner]", b"[2007][one]"]
        assert isinstance(peer.error, ConnectionResetError)
        assert _refused(proxy.control_port)


def test_a_proxy_without_a_monitoring_listener_refuses_the_monitoring_port(robot: EmulatorThread) -> None:
    with WireProxy("127.0.0.1", robot.control_port, robot.monitor_port, monitor_listen=False) as proxy:
        assert proxy.monitor_port not in (0, proxy.control_port)
        assert _refused(proxy.monitor_port)
        peer = Peer(proxy.control_port)
        assert peer.wait_frames(1)[0] + b"\0" == BANNER
        peer.close()


def test_every_rule_describes_itself_in_words_that_name_what_it_changes() -> None:
    rules: list[Rule] = [
        ReplaceCode(2000, 2001, count=1),
        DropCode(2007, port="monitor"),
        DropField(2007, 2),
        AddField(2026, "1"),
        ReorderPair(2044, 3004),
        Delay(2.0),
        Duplicate(2007),
        TruncateBanner(5),
        DropBanner(),
        RewriteBody(1001, pattern="a", repl="b"),
        DropCommand("SyncCmdQueue"),
        ResetAfter(seconds=3),
    ]
    for rule in rules:
        text = rule.describe()
        assert text and not text.startswith("<"), rule
    assert "[2001]" in rules[0].describe() and "first 1" in rules[0].describe()
    assert "monitor port" in rules[1].describe()
    assert "SyncCmdQueue" in rules[10].describe()


def test_reset_after_needs_exactly_one_of_seconds_and_frames() -> None:
    with pytest.raises(ValueError):
        ResetAfter()
    with pytest.raises(ValueError):
        ResetAfter(seconds=1, frames=2)


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("replace 2000 2001", ReplaceCode(2000, 2001)),
        (
            "replace 2000 2001 count=1 when=^M control",
            ReplaceCode(2000, 2001, when_body="^M", count=1, port="control"),
        ),
        ("drop 2007 monitor", DropCode(2007, port="monitor")),
        ("drop-field 2007 3", DropField(2007, 3)),
        ("add-field 2026 1.0", AddField(2026, "1.0")),
        ("reorder 2044 3004", ReorderPair(2044, 3004)),
        ("delay 2 control", Delay(2.0, port="control")),
        ("delay 0.5 2007", Delay(0.5, 2007)),
        ("duplicate 2007", Duplicate(2007)),
        ("truncate-banner 4", TruncateBanner(4)),
        ("drop-banner", DropBanner()),
        ("rewrite * Motors Rotors", RewriteBody(None, pattern="Motors", repl="Rotors")),
        ("drop-command SyncCmdQueue", DropCommand("SyncCmdQueue")),
        ("delay-command 0.1 MoveJointsRel", DelayCommand(0.1, "MoveJointsRel")),
        ("reset-after 3", ResetAfter(seconds=3.0)),
        ("reset-after-frames 10", ResetAfter(frames=10)),
        ("no-monitor", None),
    ],
)
def test_the_command_line_rule_syntax_builds_the_documented_rule(text: str, expected: Rule | None) -> None:
    assert parse_rule(text) == expected


@pytest.mark.parametrize("text", ["", "explode 1", "replace 2000", "delay soon"])
def test_a_malformed_command_line_rule_is_refused_with_a_value_error(text: str) -> None:
    with pytest.raises(ValueError):
        parse_rule(text)


def test_the_command_line_proxy_serves_with_its_rules_and_stops_on_sigterm(robot: EmulatorThread) -> None:
    script = Path(__file__).with_name("proxy.py")
    command = [sys.executable, str(script), "--upstream-control", str(robot.control_port)]
    command += [
        "--upstream-monitor",
        str(robot.monitor_port),
        "--listen-control",
        "0",
        "--listen-monitor",
        "0",
    ]
    command += ["--rule", "rewrite 3000 MCS500 M999 control"]
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert process.stdout is not None
        line = process.stdout.readline()
        match = re.search(r"control 127\.0\.0\.1:(\d+) monitor 127\.0\.0\.1:(\d+)", line)
        assert match, line
        peer = Peer(int(match.group(1)))
        assert peer.wait_frames(1)[0] == b"[3000][Connected to M999 R1 v11.1.4]"
        peer.close()
        process.terminate()
        assert process.wait(DEADLINE) == 0
        assert process.stderr is not None and process.stderr.read() == ""
    finally:
        process.kill()
        process.wait()


def test_stopping_the_proxy_ends_its_threads_and_closes_open_connections(robot: EmulatorThread) -> None:
    before = set(threading.enumerate())
    proxy = WireProxy("127.0.0.1", robot.control_port, robot.monitor_port, rules=[Delay(5.0)]).start()
    peer = Peer(proxy.control_port)
    peer.send(b"GetStatusRobot()\0")
    deadline = time.monotonic() + DEADLINE
    while not proxy.accepted and time.monotonic() < deadline:
        time.sleep(0.01)
    proxy.stop()
    peer.wait_closed()
    assert {t for t in threading.enumerate() if t not in before and t.name.startswith("proxy-")} == set()
    peer.close()
