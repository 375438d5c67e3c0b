"""Connection rules: banner, one control connection, framing, silent prefix, length limit (§3.1, §3)."""

from __future__ import annotations

import ipaddress
import re

import pytest

from conformance.emulator import EmulatorConfig, EmulatorThread
from conformance.emulator._server import stimulus_host

from .conftest import Wire

BANNER = re.compile(r"Connected to MCS500 R1 v(\d+\.\d+\.\d+)\Z")


def test_control_port_sends_the_banner_first(emulator: EmulatorThread) -> None:
    wire = Wire(emulator.control_port)
    first = wire.wait_for(lambda m: True)
    assert first.code == 3000
    match = BANNER.match(first.body)
    assert match is not None and match.group(1) == "11.1.4"
    wire.close()


def test_monitoring_port_sends_the_banner_then_the_state(emulator: EmulatorThread) -> None:
    wire = Wire(emulator.monitor_port)
    assert wire.wait_for(lambda m: True).code == 3000
    status = wire.wait_for(2007)
    assert status.body == "0,0,0,0,0,1,1"
    wire.close()


def test_second_control_connection_is_refused_with_3001(emulator: EmulatorThread, control: Wire) -> None:
    second = Wire(emulator.control_port)
    refusal = second.wait_for(lambda m: True)
    assert refusal.code == 3001
    assert second.closed_by_peer()
    assert control.request("GetStatusRobot", 2007).code == 2007  # the first connection is unaffected
    second.close()


def test_a_new_control_connection_is_accepted_after_the_first_closes(emulator: EmulatorThread) -> None:
    first = Wire(emulator.control_port)
    first.wait_for(3000)
    first.close()
    for _ in range(50):
        second = Wire(emulator.control_port)
        if second.wait_for(lambda m: True).code == 3000:
            second.close()
            return
        second.close()
    raise AssertionError("the control port never accepted a second client")


def test_many_monitoring_connections_are_served(emulator: EmulatorThread) -> None:
    wires = [Wire(emulator.monitor_port) for _ in range(5)]
    for wire in wires:
        wire.wait_for(3000)
        wire.wait_for(2230)
    for wire in wires:
        wire.close()


def test_nul_lf_and_crlf_terminate_commands(control: Wire) -> None:
    for terminator in (b"\0", b"\n", b"\r\n"):
        control.send("GetFwVersion", terminator)
        assert control.wait_for(lambda m: m.code not in (2007,)).code == 2081


def test_a_lone_empty_frame_is_ignored(control: Wire) -> None:
    control.send_bytes(b"\0")
    assert control.barrier() == []


def test_silent_prefix_behaves_like_the_plain_command(emulator: EmulatorThread, control: Wire) -> None:
    assert control.request("-GetFwVersion").body == control.request("GetFwVersion").body
    log = emulator.emulator.command_log if emulator.emulator is not None else []
    assert "GetFwVersion" in log and "-GetFwVersion" not in log


def test_over_long_command_is_answered_with_3003(emulator: EmulatorThread, control: Wire) -> None:
    limit = emulator.emulator.max_command_length if emulator.emulator is not None else 4096
    control.send("A" * (limit + 10))
    assert control.wait_for(lambda m: True).code == 3003
    assert control.request("GetFwVersion").code == 2081  # resynchronised on the next NUL


def test_firmware_version_replies_agree_with_the_banner(emulator: EmulatorThread) -> None:
    wire = Wire(emulator.control_port)
    banner = BANNER.match(wire.wait_for(3000).body)
    assert banner is not None
    version = banner.group(1)
    assert wire.request("GetFwVersion").body == f"v{version}"
    full = wire.request("GetFwVersionFull").body
    assert full.startswith(f"{version}.") and full.split(".")[3].isdigit()
    wire.close()


def test_banner_follows_the_configured_firmware() -> None:
    with EmulatorThread(EmulatorConfig(firmware="10.2.1")) as emulator:
        wire = Wire(emulator.control_port)
        assert wire.wait_for(3000).body == "Connected to MCS500 R1 v10.2.1"
        wire.close()


def test_ctrl_port_monitoring_copies_the_stream_and_sends_the_status(control: Wire) -> None:
    control.send("SetCtrlPortMonitoring(1)")
    reply = control.wait_for(2096)
    assert "enabled" in reply.body
    control.wait_for(2007)
    control.wait_for(2026)
    control.wait_for(2230)
    control.send("SetCtrlPortMonitoring(0)")
    control.wait_for(2096)
    control.barrier()
    assert all(m.code not in (2230, 2026) for m in control.barrier())


@pytest.mark.parametrize(
    ("host", "stimulus"),
    [
        ("127.0.0.1", "127.0.0.1"),
        ("127.0.0.2", "127.0.0.2"),
        ("::1", "::1"),
        ("localhost", "localhost"),
        ("0.0.0.0", "127.0.0.1"),
        ("192.168.0.100", "127.0.0.1"),
        ("robot.example", "127.0.0.1"),
    ],
)
def test_the_stimulus_port_listens_on_loopback_whatever_the_host(host: str, stimulus: str) -> None:
    assert stimulus_host(host) == stimulus


def test_the_bundled_emulator_listens_on_loopback_only(emulator: EmulatorThread) -> None:
    running = emulator.emulator
    assert running is not None
    for server in running._servers:
        for sock in server.sockets:
            assert ipaddress.ip_address(sock.getsockname()[0]).is_loopback
