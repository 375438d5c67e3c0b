"""Error mode and every safety-stop sequence through the stimulus port (§3.3.1–§3.3.11, facts §5)."""

from __future__ import annotations

from collections.abc import Callable

import pytest

from conformance.emulator import EmulatorThread
from conformance.protocol import RobotMessage

from .conftest import Stimulus, Wire, activate, status, wait_moving


def state_message(code: int, value: int) -> Callable[[RobotMessage], bool]:
    return lambda m: m.code == code and m.body == str(value)


def clear_stop(control: Wire, stimulus: Stimulus, code: int, release: str | None = None) -> None:
    """The stop's cause goes away (``release``, for a stop that has one): its state goes to 2, "no longer
    present, not reset"; then the Reset button clears it to 0 (§3.3.3, §3.3.7; RT › GetSafetyStopStatus)."""
    if release is not None:
        assert stimulus.send(release) == "ok"
    control.wait_for(state_message(code, 2))
    assert stimulus.send("reset") == "ok"
    control.wait_for(state_message(code, 0))


def start_moving(control: Wire) -> None:
    control.send("SetJointVel(5)")
    control.send("MoveJoints(60,0,0,0)")
    control.send("SetCheckpoint(77)")
    wait_moving(control)


def test_estop_deactivates_and_needs_release_reset_and_activation(control: Wire, stimulus: Stimulus) -> None:
    activate(control)
    start_moving(control)
    assert stimulus.send("estop 1") == "ok"
    messages = control.collect_until(2004)
    messages += control.barrier()
    codes = [m.code for m in messages]
    assert {3070, 2044, 2004, 3040} <= set(codes)
    assert status(control)[0] == 0
    assert control.request("MoveJoints(0,0,0,0)").code == 1005
    assert control.request("ActivateRobot").code == 1013
    clear_stop(control, stimulus, 3070, release="estop 0")
    assert control.request("ActivateRobot").code == 2000


def test_pstop1_deactivates_like_the_estop(control: Wire, stimulus: Stimulus, monitor: Wire) -> None:
    activate(control)
    stimulus.send("pstop1 1")
    monitor.wait_for(state_message(3069, 1))
    control.wait_for(2004)
    clear_stop(control, stimulus, 3069, release="pstop1 0")
    activate(control)


def test_pstop2_clear_motion_refuses_motion_until_resumed(control: Wire, stimulus: Stimulus) -> None:
    activate(control)
    start_moving(control)
    stimulus.send("pstop2 1")
    messages = control.collect_until(state_message(3032, 1))
    messages += control.barrier()
    assert "77" in [m.body for m in messages if m.code == 3040]
    assert status(control)[0] == 1  # motors stay powered
    control.send("MoveJoints(0,0,0,0)")
    control.wait_for(state_message(3032, 1))  # ignored, [3032][1] again
    stimulus.send("pstop2 0")
    control.wait_for(state_message(3032, 2))
    control.send("ResumeMotion")
    messages = control.collect_until(2043)
    messages += control.barrier()
    assert (3032, "0") in [(m.code, m.body) for m in messages]


def test_pstop2_pause_motion_keeps_the_queue(emulator: EmulatorThread, stimulus: Stimulus) -> None:
    control = Wire(emulator.control_port)
    control.wait_for(3000)
    assert control.request("SetPStop2Cfg(2)").code == 2178
    activate(control)
    start_moving(control)
    stimulus.send("pstop2 1")
    control.wait_for(state_message(3032, 1))
    assert int(control.request("GetCmdPendingCount").body) >= 1
    stimulus.send("pstop2 0")
    control.wait_for(state_message(3032, 2))
    control.send("SetJointVel(100)")
    control.send("ResumeMotion")
    control.wait_for(2043)
    assert control.wait_for(3030).body == "77"
    control.close()


def test_enabling_device_in_manual_mode_pauses_and_resumes(control: Wire, stimulus: Stimulus) -> None:
    assert stimulus.send("operation-mode manual") == "ok"
    clear_stop(control, stimulus, 3080)
    assert control.request("ActivateRobot").code == 1013  # enabling device not pressed half-way
    stimulus.send("enabling-device 1")
    control.wait_for(state_message(3081, 2))
    control.send("ResumeMotion")  # still deactivated: 1005
    control.wait_for(1005)
    activate(control)
    stimulus.send("enabling-device 0")
    control.wait_for(state_message(3081, 1))
    assert status(control)[4] == 1
    stimulus.send("enabling-device 1")
    control.wait_for(state_message(3081, 2))
    control.send("ResumeMotion")
    messages = control.collect_until(2043)
    assert (3081, "0") in [(m.code, m.body) for m in messages]


def test_operation_mode_switch_to_locked_reports_1(control: Wire, stimulus: Stimulus) -> None:
    activate(control)
    stimulus.send("operation-mode locked")
    control.wait_for(state_message(3080, 1))
    control.wait_for(2004)
    assert control.request("GetOperationMode").body == "0"
    clear_stop(control, stimulus, 3080, release="operation-mode automatic")
    activate(control)


def test_voltage_fluctuation_goes_1_then_2_then_0(control: Wire, stimulus: Stimulus) -> None:
    activate(control)
    stimulus.send("voltage-fluctuation")
    control.wait_for(state_message(3082, 1))
    control.wait_for(state_message(3082, 2))
    assert status(control)[0] == 0
    stimulus.send("reset")
    control.wait_for(state_message(3082, 0))


def test_reboot_closes_connections_and_needs_a_reset(emulator: EmulatorThread, stimulus: Stimulus) -> None:
    control = Wire(emulator.control_port)
    control.wait_for(3000)
    activate(control)
    stimulus.send("reboot")
    assert control.closed_by_peer()
    control.close()
    control = Wire(emulator.control_port)
    control.wait_for(3000)
    assert control.request("GetSafetyStopStatus(3083)").body == "2"
    assert status(control)[0] == 0
    assert control.request("ActivateRobot").code == 1013
    stimulus.send("reset")
    control.wait_for(state_message(3083, 0))
    activate(control)
    control.close()


def test_redundancy_fault_needs_a_reboot(control: Wire, stimulus: Stimulus) -> None:
    activate(control)
    stimulus.send("redundancy-fault")
    control.wait_for(state_message(3084, 1))
    stimulus.send("reset")
    assert control.request("GetSafetyStopStatus(3084)").body == "1"


def test_standstill_fault_goes_1_then_2_then_0(control: Wire, stimulus: Stimulus) -> None:
    activate(control)
    control.send("PauseMotion")
    stimulus.send("standstill-fault")
    control.wait_for(state_message(3085, 1))
    clear_stop(control, stimulus, 3085)


def test_minor_error_is_reset_after_its_cause_resolves(control: Wire, stimulus: Stimulus) -> None:
    activate(control)
    stimulus.send("minor-error 1")
    control.wait_for(state_message(3087, 1))
    control.wait_for(2004)
    clear_stop(control, stimulus, 3087, release="minor-error 0")
    activate(control)


def test_motion_error_fault_enters_error_mode(control: Wire, stimulus: Stimulus, monitor: Wire) -> None:
    activate(control)
    start_moving(control)
    stimulus.send("fault 3005")
    messages = control.collect_until(3005)
    messages += control.barrier()
    assert "77" in [m.body for m in messages if m.code == 3040]
    monitor.wait_for(lambda m: m.code == 2007 and m.body.split(",")[3:5] == ["1", "1"])
    assert control.request("MoveJoints(0,0,0,0)").code == 1011
    assert control.request("ResetError").code == 2005


def test_fault_while_deactivated_is_reported_without_error_mode(control: Wire, stimulus: Stimulus) -> None:
    stimulus.send("fault 3005")
    control.wait_for(3005)
    assert status(control)[3] == 0


def test_drive_communication_error_cannot_be_reset(control: Wire, stimulus: Stimulus) -> None:
    activate(control)
    stimulus.send("fault 3006")
    control.wait_for(3006)
    assert control.request("ResetError").code == 1025


@pytest.mark.parametrize("code", [3026, 3027, 3037, 3041, 3043, 3044, 3045, 3049])
def test_resettable_fault_enters_error_mode_until_reset(control: Wire, stimulus: Stimulus, code: int) -> None:
    activate(control)
    assert stimulus.send(f"fault {code}") == "ok"
    control.wait_for(code)
    assert status(control)[3:5] == (1, 1)
    assert control.request("MoveJoints(0,0,0,0)").code == 1011
    assert control.request("ResetError").code == 2005
    assert control.request("ResumeMotion").code == 2043
    assert status(control)[3:5] == (0, 0)


@pytest.mark.parametrize("code", [3006, 3009, 3046, 3047, 3050])
def test_non_resettable_fault_needs_a_reboot(emulator: EmulatorThread, stimulus: Stimulus, code: int) -> None:
    control = Wire(emulator.control_port)
    control.wait_for(3000)
    activate(control)
    assert stimulus.send(f"fault {code}") == "ok"
    text = control.wait_for(code).body
    assert text and text.isascii()
    assert control.request("ResetError").code == 1025
    assert status(control)[3] == 1
    assert stimulus.send("reboot") == "ok"
    assert control.closed_by_peer()
    control.close()
    assert stimulus.send("reset") == "ok"
    again = Wire(emulator.control_port)
    again.wait_for(3000)
    activate(again)
    assert status(again)[3] == 0
    again.close()


@pytest.mark.parametrize("code", [3014, 3042])
def test_reported_only_fault_leaves_no_error_mode(control: Wire, stimulus: Stimulus, code: int) -> None:
    activate(control)
    assert stimulus.send(f"fault {code}") == "ok"
    control.wait_for(code)
    assert status(control)[3] == 0


def test_unknown_fault_code_is_refused_by_the_stimulus_port(stimulus: Stimulus) -> None:
    assert stimulus.send("fault 3030").startswith("error:")


@pytest.mark.parametrize(("severity", "expected"), [(1, 3028), (4, 3029)])
def test_torque_limit_follows_its_severity(
    control: Wire, stimulus: Stimulus, severity: int, expected: int
) -> None:
    activate(control)
    control.send(f"SetTorqueLimitsCfg({severity},2)")
    control.barrier()
    stimulus.send("torque-limit 1")
    control.wait_for(expected)
    assert control.request("GetTorqueLimitsStatus").body == "1"
    assert status(control)[3] == (1 if severity == 4 else 0)


def test_drop_connection_stimulus_closes_the_control_connection(control: Wire, stimulus: Stimulus) -> None:
    assert stimulus.send("drop-connection") == "ok"
    assert control.closed_by_peer()


def test_connection_watchdog_expiry_stops_and_closes(emulator: EmulatorThread, monitor: Wire) -> None:
    control = Wire(emulator.control_port)
    control.wait_for(3000)
    activate(control)
    reply = control.request("ConnectionWatchdog(0.3)")
    assert (reply.code, reply.body) == (2177, "1")
    assert control.closed_by_peer(timeout=3)
    monitor.wait_for(state_message(3086, 1))
    control.close()
    control = Wire(emulator.control_port)
    control.wait_for(3000)
    control.wait_for(state_message(3086, 2))
    control.send("ResumeMotion")
    messages = control.collect_until(2043)
    assert (3086, "0") in [(m.code, m.body) for m in messages]
    control.close()


def test_connection_watchdog_refresh_and_cancel(control: Wire) -> None:
    assert control.request("ConnectionWatchdog(2)").body == "1"
    control.send("ConnectionWatchdog(2)")  # a refresh: no [2177][1] again
    assert [m.code for m in control.barrier()] in ([], [2007])
    assert control.request("ConnectionWatchdog(0)").body == "0"


def test_stimulus_port_rejects_unknown_commands(stimulus: Stimulus) -> None:
    assert stimulus.send("launch-missiles").startswith("error:")
    assert stimulus.send("estop 3").startswith("error:")
    assert stimulus.send("status").startswith("ok status=")
