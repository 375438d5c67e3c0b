"""``meca-conformance analyze CAPTURE``: captures of clean, broken and misbehaving peers, judged offline."""

from __future__ import annotations

import json
import socket
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from mutants.mutants import WrongJointVelReplyCode

from captures.pcapfile import CaptureBuilder
from captures.recorder import RecordingForwarder
from conformance.cli import main
from conformance.emulator import EmulatorConfig, EmulatorThread
from conformance.engine import Runner, RunOptions, Target, TransportChannelFactory
from conformance.engine._options import DEFAULT_EMULATOR_VELOCITY_PERCENT, Profile
from conformance.reporting import write_pcap
from conformance.spec import load_specs
from conformance.suite import collect_cases

BANNER = b"[3000][Connected to MCS500 R1 v11.1.4]\x00"


def analyze(capture: Path, report_dir: Path, *flags: str) -> tuple[int, dict[str, Any]]:
    code = main(["analyze", str(capture), "--report-dir", str(report_dir), *flags])
    return code, json.loads((report_dir / "report.json").read_text())


def deviations(report: dict[str, Any], case_prefix: str = "") -> list[tuple[str, str, str]]:
    return [
        (case["id"], d["requirement"], d["message"])
        for case in report["cases"]
        if case["id"].startswith(case_prefix)
        for d in case["deviations"]
    ]


@pytest.fixture
def emulator() -> Iterator[EmulatorThread]:
    thread = EmulatorThread(EmulatorConfig())
    thread.start()
    try:
        yield thread
    finally:
        thread.stop()


def run_suite_capture(path: Path, patterns: tuple[str, ...], **config: Any) -> Path:
    """Run the suite cases matching ``patterns`` against an emulator; write the run's capture.pcap."""
    specs = load_specs()
    cases = [c for c in collect_cases(specs) if any(c.id == p or c.id.startswith(p + "/") for p in patterns)]
    thread = EmulatorThread(EmulatorConfig(**config))
    thread.start()
    try:
        target = Target(
            "127.0.0.1", thread.control_port, thread.monitor_port, thread.stimulus_port, emulated=True
        )
        options = RunOptions(
            allow_motion=True, profile=Profile.QUICK, velocity_percent=DEFAULT_EMULATOR_VELOCITY_PERCENT
        )
        record = Runner(
            specs=specs, target=target, options=options, factory=TransportChannelFactory(target)
        ).run(cases)
    finally:
        thread.stop()
    write_pcap(tuple(record.recorder.entries), path)
    return path


CLEAN_CASES = (
    "CMD-GetJointVel",
    "CMD-SetJointVel",
    "PROTO-BANNER",
    "PROTO-CONTROL-SECOND-REFUSED",
    "MON-TIMESTAMP-MONOTONIC",
    "MON-END-OF-CYCLE",
    "CMD-MoveJoints",
)


def test_the_capture_of_a_clean_emulator_run_analyzes_with_exit_0_and_no_robot_deviation(
    tmp_path: Path,
) -> None:
    capture = run_suite_capture(tmp_path / "capture.pcap", CLEAN_CASES)
    code, report = analyze(capture, tmp_path / "out")
    assert deviations(report) == []
    assert code == 0
    judged = {case["id"]: case["outcome"] for case in report["cases"]}
    assert judged["PROTO-MESSAGE-FORMAT"] == "passed"
    assert judged["PROTO-BANNER"] == "passed"
    assert judged["robot/replies"] == "passed"
    assert "client/commands" not in judged  # the suite's own capture: its deliberate misuse is not judged
    assert report["target"]["firmware"] == "11.1.4"


def test_the_capture_of_a_broken_emulator_exits_1_on_the_requirement_it_breaks(tmp_path: Path) -> None:
    capture = run_suite_capture(
        tmp_path / "capture.pcap", ("CMD-GetJointVel",), robot_class=WrongJointVelReplyCode
    )
    code, report = analyze(capture, tmp_path / "out")
    assert code == 1
    found = deviations(report)
    assert [(case, requirement) for case, requirement, _ in found] == [("robot/replies", "CMD-GetJointVel")]
    assert "[2153]" in report["cases"][3]["deviations"][0]["observed"]


mdr = pytest.importorskip("mecademicpy.robot", reason="mecademicpy is installed by the 'test' extra")


def test_the_vendor_client_recorded_against_the_emulator_has_no_client_side_deviation(
    tmp_path: Path, emulator: EmulatorThread
) -> None:
    with RecordingForwarder([emulator.control_port]) as forwarder:
        robot = mdr.Robot()
        robot.Connect(
            address=f"127.0.0.1:{forwarder.ports[emulator.control_port]}",
            timeout=5,
            disconnect_on_exception=False,
        )
        try:
            robot.ActivateRobot()
            robot.WaitActivated(timeout=5)
            robot.SetJointVel(100)
            robot.MoveJoints(20, -20, -50, 45)
            robot.WaitIdle(timeout=10)
            robot.GetRtTargetJointPos(synchronous_update=True, timeout=5)
            robot.MoveJoints(200, 0, 0, 0)  # joint 1 beyond +140°: [1007] → error mode (the robot's doing)
            robot.WaitForError(timeout=5)
            robot.ResetError()
            robot.WaitErrorReset(timeout=5)
            robot.ResumeMotion()
            robot.WaitMotionResumed(timeout=5)
            robot.DeactivateRobot()
            robot.WaitDeactivated(timeout=5)
        finally:
            robot.Disconnect()
        time.sleep(0.1)
        capture = forwarder.write(tmp_path / "vendor.pcapng", pcapng=True)
    code, report = analyze(capture, tmp_path / "out")
    judged = {case["id"]: case for case in report["cases"]}
    client = deviations(report, "client/")
    # MoveJoints(200, …) is outside joint 1's range: the one client-side finding, on purpose.
    assert [(case, req) for case, req, _ in client] == [("client/commands", "CMD-MoveJoints")]
    assert judged["client/session"]["outcome"] == "passed"
    assert deviations(report, "robot/") + deviations(report, "PROTO-") == []
    assert code == 1


def _read_message(sock: socket.socket, code: bytes, timeout: float = 3.0) -> bytes:
    sock.settimeout(timeout)
    data = b""
    deadline = time.monotonic() + timeout
    while code not in data and time.monotonic() < deadline:
        chunk = sock.recv(4096)
        if not chunk:
            break
        data += chunk
    return data


def test_a_misbehaving_client_exits_1_with_each_of_its_violations(
    tmp_path: Path, emulator: EmulatorThread
) -> None:
    with RecordingForwarder([emulator.control_port]) as forwarder:
        port = forwarder.ports[emulator.control_port]
        first = socket.create_connection(("127.0.0.1", port))
        _read_message(first, b"[3000]")
        first.sendall(b"MoveJoints(0,0,0,0)\x00")  # before ActivateRobot
        _read_message(first, b"[1005]")
        first.sendall(b"SetJointVel(10,20)\x00")  # one argument too many
        _read_message(first, b"[1003]")
        first.sendall(b"NoSuchCommand()\x00")  # documented nowhere
        _read_message(first, b"[1001]")
        first.sendall(b"GetStatusRobot()\r")  # CR only: no terminator of the API
        time.sleep(0.1)
        first.sendall(b"\x00ActivateRobot()\x00")
        _read_message(first, b"[2000]")
        first.sendall(b"MoveJoints(200,0,0,0)\x00")  # joint 1 beyond +140°: [1007], error mode
        _read_message(first, b"[1007]")
        first.sendall(b"MoveJoints(0,0,0,0)\x00")  # in error mode, without ResetError
        _read_message(first, b"[1011]")
        second = socket.create_connection(("127.0.0.1", port))  # a second control connection
        _read_message(second, b"[3001]")
        try:
            second.sendall(b"GetStatusRobot()\x00")  # ignores the [3001]
        except OSError:
            pass
        time.sleep(0.2)
        second.close()
        first.close()
        time.sleep(0.2)
        capture = forwarder.write(tmp_path / "bad.pcap")
    code, report = analyze(capture, tmp_path / "out")
    assert code == 1
    found = {(case, requirement) for case, requirement, _ in deviations(report, "client/")}
    assert ("client/session", "CMD-MoveJoints") in found  # motion before activation
    assert ("client/commands", "CMD-SetJointVel") in found  # arity
    assert ("client/commands", "PROTO-UNKNOWN-COMMAND") in found
    assert ("client/commands", "PROTO-TERMINATOR-NUL") in found  # CR only
    assert ("client/session", "PROTO-CONTROL-SINGLE") in found
    assert ("client/session", "PROTO-CONTROL-SECOND-REFUSED") in found  # went on after [3001]
    assert ("client/session", "PROTO-ERROR-MODE-RESET") in found


def _session(builder: CaptureBuilder, control: int = 10000) -> None:
    c = builder.open(40000, control)
    builder.send(c, False, BANNER)
    builder.send(c, True, b"GetJointVel()\x00")
    builder.send(c, False, b"[2152][25.000]\x00")
    builder.close(c)


def test_ports_other_than_10000_and_10001_are_given_by_flag(tmp_path: Path) -> None:
    builder = CaptureBuilder()
    _session(builder, control=20000)
    monitoring = builder.open(40001, 20001)
    builder.send(monitoring, False, BANNER + b"[2230][1000]\x00[2230][2000]\x00")
    capture = builder.write(tmp_path / "ports.pcap")
    code, report = analyze(capture, tmp_path / "out", "--control-port", "20000", "--monitor-port", "20001")
    assert (report["target"]["control_port"], report["target"]["monitor_port"]) == (20000, 20001)
    assert {case["id"]: case["outcome"] for case in report["cases"]}["robot/replies"] == "passed"
    assert code == 0


def test_a_wrong_reply_code_in_a_synthetic_capture_is_a_deviation(tmp_path: Path) -> None:
    builder = CaptureBuilder()
    c = builder.open(40000, 10000)
    builder.send(c, False, BANNER)
    builder.send(c, True, b"GetJointVel()\x00")
    builder.send(c, False, b"[2153][25.000]\x00")
    code, report = analyze(builder.write(tmp_path / "wrong.pcapng", pcapng=True), tmp_path / "out")
    assert code == 1
    assert [(case, req) for case, req, _ in deviations(report)] == [("robot/replies", "CMD-GetJointVel")]


def test_a_capture_that_starts_mid_stream_judges_the_whole_messages_only(tmp_path: Path) -> None:
    builder = CaptureBuilder()
    c = builder.open(40000, 10001)
    builder.packets.clear()  # the capture begins after the handshake, inside a message
    builder.send(c, False, b"0000,0.0]\x00[2230][1000]\x00[2230][2000]\x00")
    code, report = analyze(builder.write(tmp_path / "mid.pcap"), tmp_path / "out")
    outcomes = {case["id"]: case["outcome"] for case in report["cases"]}
    assert outcomes["PROTO-MESSAGE-FORMAT"] == "passed"
    assert outcomes["PROTO-BANNER"] == "skipped"
    assert code == 0


def _garbage(path: Path) -> Path:
    path.write_text("this is not a capture\n")
    return path


def _truncated(path: Path) -> Path:
    builder = CaptureBuilder()
    _session(builder)
    full = builder.write(path).read_bytes()
    path.write_bytes(full[:-7])
    return path


def _udp_only(path: Path) -> Path:
    builder = CaptureBuilder()
    ip = bytearray(28)
    ip[0], ip[9] = 0x45, 17  # IPv4, UDP
    builder.raw(b"\x00" * 12 + b"\x08\x00" + bytes(ip))
    return builder.write(path)


@pytest.mark.parametrize(
    ("make", "says"),
    [
        (_garbage, "not a pcap or pcapng"),
        (_truncated, "truncated"),
        (_udp_only, "no TCP packet"),
        (lambda path: path, "no such file"),
    ],
)
def test_malformed_input_exits_2_with_one_line_and_a_report(
    tmp_path: Path, capsys: pytest.CaptureFixture[str], make: Any, says: str
) -> None:
    capture = make(tmp_path / "input.pcap")
    code, report = analyze(capture, tmp_path / "out")
    err = capsys.readouterr().err
    assert code == 2
    assert len(err.strip().splitlines()) == 1 and says in err and "Traceback" not in err
    assert says in report["error"]
    assert (tmp_path / "out" / "junit.xml").exists()


def test_a_big_capture_judged_in_a_forked_child_gets_the_same_verdicts(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from conformance.capture import _analyze

    builder = CaptureBuilder()
    c = builder.open(40000, 10001)
    builder.send(c, False, BANNER + b"[2230][1000]\x00[2026][2000,1.0000000001,0,0,0]\x00[2230][2000]\x00")
    capture = builder.write(tmp_path / "ten-decimals.pcap")
    here_code, here = analyze(capture, tmp_path / "here")
    monkeypatch.setattr(_analyze, "FORK_ABOVE", 0)
    forked_code, forked = analyze(capture, tmp_path / "forked")
    assert here_code == forked_code == 1
    assert deviations(here) == deviations(forked) != []
