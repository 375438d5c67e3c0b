"""Commands answered as commands.yaml says: replies, refusals, settings and their persistence."""

from __future__ import annotations

from pathlib import Path

from conformance.emulator import EmulatorConfig, EmulatorThread

from .conftest import Wire, activate, status


def test_unknown_command_is_answered_with_1001(control: Wire) -> None:
    reply = control.request("NoSuchCommand(1)")
    assert reply.code == 1001 and "NoSuchCommand(1)" in reply.body


def test_syntax_error_is_answered_with_1002(control: Wire) -> None:
    assert control.request("SetJointVel(10").code == 1002


def test_wrong_argument_count_is_answered_with_1003(control: Wire) -> None:
    activate(control)
    assert control.request("MoveJoints(1,2,3)").code == 1003


def test_out_of_range_argument_is_answered_with_1003(control: Wire) -> None:
    activate(control)
    assert control.request("SetJointVel(1000)").code == 1003
    assert control.request("SetEob(7)").code == 1003


def test_motion_command_while_deactivated_is_answered_with_1005(control: Wire) -> None:
    assert control.request("MoveJoints(0,0,0,0)").code == 1005
    assert status(control)[3] == 0  # a refusal on receipt never enters error mode


def test_configuration_command_while_activated_is_answered_with_1026(control: Wire) -> None:
    activate(control)
    assert control.request("SetPStop2Cfg(2)").code == 1026


def test_module_command_without_an_io_module_is_answered_with_1044(control: Wire) -> None:
    assert control.request("VacuumGrip_Immediate").code == 1044


def test_meca500_only_home_is_answered_with_2002(control: Wire) -> None:
    assert control.request("Home").code == 2002


def test_status_reports_activation_and_homing(control: Wire) -> None:
    assert status(control) == (0, 0, 0, 0, 0, 1, 1)
    activate(control)
    assert status(control) == (1, 1, 0, 0, 0, 1, 1)


def test_activate_robot_twice_answers_2000_again(control: Wire) -> None:
    activate(control)
    assert control.request("ActivateRobot").code == 2000


def test_queued_setter_is_read_back_after_receipt(control: Wire) -> None:
    activate(control)
    control.send("SetJointVel(42.5)")
    reply = control.request("GetJointVel")
    assert reply.code == 2152 and float(reply.body) == 42.5


def test_deactivation_resets_motion_settings(control: Wire) -> None:
    activate(control)
    control.send("SetJointVel(42.5)")
    control.send("DeactivateRobot")
    control.wait_for(2004)
    activate(control)
    assert float(control.request("GetJointVel").body) == 25.0


def test_boot_settings_survive_deactivation(control: Wire) -> None:
    activate(control)
    assert control.request("SetEom(1)").code == 2052
    control.send("DeactivateRobot")
    control.wait_for(2004)
    activate(control)
    control.send("MoveJointsRel(1,0,0,0)")
    control.wait_for(3004)


def test_cartesian_commands_accept_the_vendor_six_value_form(control: Wire) -> None:
    activate(control)
    control.send("SetTrf(0,0,10,0,0,30)")
    reply = control.request("GetTrf")
    assert [float(v) for v in reply.body.split(",")] == [0.0, 0.0, 10.0, 30.0]
    assert control.request("SetTrf(0,0,10,5,0,30)").code == 1003


def test_set_conf_accepts_the_vendor_three_value_form(control: Wire) -> None:
    activate(control)
    assert control.request("GetConf").body == "*"
    control.send("SetConf(0,-1,0)")
    assert control.request("GetConf").body == "-1"


def test_data_requests_are_answered_in_error_mode(control: Wire) -> None:
    activate(control)
    control.send("MoveJoints(0,160,0,0)")
    control.wait_for(1007)
    assert control.request("GetRtTargetJointPos").code == 2200
    assert control.request("MoveJoints(0,0,0,0)").code == 1011


def test_persistent_settings_survive_a_restart(tmp_path: Path) -> None:
    config = EmulatorConfig(state_dir=tmp_path)
    with EmulatorThread(config) as emulator:
        wire = Wire(emulator.control_port)
        wire.wait_for(3000)
        assert wire.request("SetPStop2Cfg(2)").code == 2178
        assert wire.request("SetEob(0)").code == 2055
        wire.close()
    with EmulatorThread(EmulatorConfig(state_dir=tmp_path)) as emulator:
        wire = Wire(emulator.control_port)
        wire.wait_for(3000)
        assert wire.request("GetPStop2Cfg").body == "2"
        activate(wire)
        wire.send("MoveJointsRel(1,0,0,0)")
        wire.wait_for(3012)  # SetEob is a boot setting: back to enabled after the restart
        wire.close()


def test_joint_limits_and_product_type_are_reported(control: Wire) -> None:
    assert control.request("GetJointLimits(2)").body == "2,-145.000000,145.000000"
    assert control.request("GetProductType").body == "MCS500"
    assert control.request("GetJointLimits(9)").code == 1003


def test_user_joint_limits_apply_when_enabled(control: Wire) -> None:
    assert control.request("SetJointLimits(1,-10,10)").code == 2092
    assert control.request("SetJointLimitsCfg(1)").code == 2093
    assert control.request("GetJointLimits(1)").body == "1,-10.000000,10.000000"
    activate(control)
    control.send("MoveJoints(20,0,0,0)")
    assert control.wait_for((1007, 3012)).code == 1007


def test_safety_stop_status_is_answered_per_code(control: Wire) -> None:
    reply = control.request("GetSafetyStopStatus(3070)")
    assert (reply.code, reply.body) == (3070, "0")
    assert control.request("GetSafetyStopStatus(1234)").code == 1003


def test_sync_cmd_queue_echoes_its_marker(control: Wire) -> None:
    reply = control.request("SyncCmdQueue(4294967295)")
    assert (reply.code, reply.body) == (2097, "4294967295")


def test_real_time_monitoring_selection_is_read_back(control: Wire) -> None:
    assert control.request("SetRealTimeMonitoring(All)").body.count(",") == 12  # the 13 codes of RC p. 209
    reply = control.request("SetRealTimeMonitoring(TargetCartPos)")
    assert (reply.code, reply.body) == (2117, "2201")
    assert control.request("GetRealTimeMonitoring").body == "2201"
    assert control.request("SetRealTimeMonitoring(2200,2202)").body == "2200,2202"


def test_monitoring_interval_is_read_back_and_range_checked(control: Wire) -> None:
    assert float(control.request("GetMonitoringInterval").body) == 0.015
    control.request("SetMonitoringInterval(0.05)")
    assert float(control.request("GetMonitoringInterval").body) == 0.05
    assert control.request("SetMonitoringInterval(5)").code == 1003


def test_simulation_mode_changes_only_while_deactivated(control: Wire) -> None:
    assert control.request("ActivateSim").code == 2045
    assert status(control)[2] == 1
    activate(control)
    assert control.request("DeactivateSim").code == 1027
