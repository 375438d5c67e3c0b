"""The monitoring stream: periodic set, [2230] last, timestamps, optional data, state messages (§3.2.3)."""

from __future__ import annotations

import re
import time

from conformance.emulator import EmulatorThread
from conformance.protocol import RobotMessage

from .conftest import Wire, activate

NUMBER = re.compile(r"-?\d+(?:\.(\d+))?\Z")


def one_cycle(monitor: Wire) -> list[RobotMessage]:
    monitor.wait_for(2230)
    return monitor.collect_until(2230)


def test_each_cycle_has_the_default_periodic_set_and_ends_with_2230(monitor: Wire) -> None:
    cycle = one_cycle(monitor)
    codes = [m.code for m in cycle]
    assert codes[-1] == 2230
    assert {2026, 2027} <= set(codes)
    # GetJoints / GetPose payloads: four values, no timestamp (RT › GetJoints, GetPose; SCARA: 4 joints)
    for message in cycle:
        if message.code in (2026, 2027):
            assert len(message.body.split(",")) == 4, message


def test_timestamps_are_monotonic_integer_microseconds(monitor: Wire) -> None:
    stamps = []
    for _ in range(5):
        stamps.append(monitor.wait_for(2230).body)
    assert all(s.isdigit() for s in stamps)
    values = [int(s) for s in stamps]
    assert values == sorted(values) and len(set(values)) == len(values)
    assert 5_000 <= (values[-1] - values[0]) / 4 <= 60_000  # about 15 ms apart, in µs


def test_messages_have_no_blanks_and_at_most_nine_decimals(monitor: Wire) -> None:
    for message in one_cycle(monitor) + one_cycle(monitor):
        assert " " not in message.body
        for field in message.body.split(","):
            match = NUMBER.match(field)
            assert match is not None, message
            assert match.group(1) is None or len(match.group(1)) <= 9


def test_state_messages_are_sent_on_connection(monitor: Wire) -> None:
    codes = {m.code for m in monitor.received}
    monitor.wait_for(2230)
    codes |= {m.code for m in monitor.received}
    assert {2007, 2015, 3032, 3069, 3070, 3080, 3086, 3087, 2228, 2229, 2189, 2163, 2165, 2167, 2181} <= codes


def test_status_changes_reach_the_monitoring_port(control: Wire, monitor: Wire) -> None:
    activate(control)
    assert monitor.wait_for(lambda m: m.code == 2007 and m.body.startswith("1,1")).code == 2007


def test_real_time_monitoring_adds_optional_data_and_is_not_cumulative(control: Wire, monitor: Wire) -> None:
    control.request("SetRealTimeMonitoring(2200,2211)")
    monitor.wait_for(2230)
    codes = {m.code for m in one_cycle(monitor)}
    assert {2200, 2211} <= codes
    control.request("SetRealTimeMonitoring(TargetCartPos)")
    monitor.wait_for(2230)
    codes = {m.code for m in one_cycle(monitor)}
    assert 2201 in codes and 2200 not in codes and 2211 not in codes


def test_on_change_optional_data_is_sent_only_when_it_changes(control: Wire, monitor: Wire) -> None:
    control.request("SetRealTimeMonitoring(2218)")
    monitor.wait_for(2218)
    later = one_cycle(monitor) + one_cycle(monitor)
    assert 2218 not in [m.code for m in later]


def test_monitoring_interval_changes_the_period(control: Wire, monitor: Wire) -> None:
    control.request("SetMonitoringInterval(0.1)")
    monitor.wait_for(2230)
    first = int(monitor.wait_for(2230).body)
    second = int(monitor.wait_for(2230).body)
    assert 80_000 <= second - first <= 130_000


def test_positions_in_the_stream_follow_the_motion(control: Wire, monitor: Wire) -> None:
    activate(control)
    control.send("SetJointVel(100)")
    control.send("MoveJoints(30,0,0,0)")
    control.wait_for(3012)
    deadline = time.monotonic() + 2
    while time.monotonic() < deadline:
        joints = monitor.wait_for(2026)
        if joints.body.startswith("30.0"):
            return
    raise AssertionError("the monitoring stream never showed the target joint set")


def test_pose_in_the_stream_accounts_for_the_tool_frame(control: Wire, monitor: Wire) -> None:
    activate(control)
    control.send("SetTrf(10,0,5,0)")
    control.barrier()
    # Boot joints (0, 90, -50, 0): flange at (125, 100, 150) facing +y, so the tool's x offset adds to y.
    assert control.request("GetPose").body == "125.000000,110.000000,155.000000,90.000000"
    monitor.wait_for(
        lambda m: (
            m.code == 2229 and m.body.split(",")[1:] == ["10.000000", "0.000000", "5.000000", "0.000000"]
        )
    )


def test_fifty_monitoring_clients_each_get_the_stream(emulator: EmulatorThread) -> None:
    wires = [Wire(emulator.monitor_port) for _ in range(50)]
    try:
        for wire in wires:
            wire.wait_for(2230)
    finally:
        for wire in wires:
            wire.close()
