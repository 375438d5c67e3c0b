"""The state model of specs/states.yaml: preconditions, effects, stimuli and what the suite derives."""

from __future__ import annotations

import pytest

from conformance.spec import STATUS_FIELDS, STATUS_VARIABLES, SpecSet, State, StateModel


@pytest.fixture(scope="module")
def model(repository_specs: SpecSet) -> StateModel:
    return repository_specs.state_model


def _activated(model: StateModel) -> State:
    return model.apply("ActivateRobot", model.boot_state())


def test_the_status_variables_are_the_fields_of_2007() -> None:
    assert STATUS_VARIABLES == STATUS_FIELDS


def test_every_command_of_commands_yaml_has_a_rule(repository_specs: SpecSet, model: StateModel) -> None:
    missing = [name for name in repository_specs.commands if model.rule(name) is None]
    assert missing == []


def test_the_boot_state_has_every_variable_at_its_boot_value(model: StateModel) -> None:
    state = model.boot_state()
    assert set(state) == set(model.variables)
    assert (state["as"], state["es"], state["pm"], state["eob"], state["eom"]) == (0, 0, 0, 1, 1)
    assert state["user_variables"] == frozenset()


def test_a_queued_command_is_refused_with_1005_until_the_robot_is_activated(model: StateModel) -> None:
    assert model.precondition_failure("MoveJoints", model.boot_state()) == 1005
    assert model.precondition_failure("MoveJoints", _activated(model)) is None


def test_error_mode_refuses_queued_commands_with_1011_and_reset_error_clears_it(model: StateModel) -> None:
    in_error = model.stimulate("fault", _activated(model), "3005")
    assert (in_error["es"], in_error["pm"]) == (1, 1)
    assert model.precondition_failure("SetJointVel", in_error, ["25"]) == 1011
    code, after = model.step("ResetError", in_error)
    assert code is None and (after["es"], after["pm"]) == (0, 1)  # still paused (ERRATA-R-5)
    assert model.step("ResumeMotion", after)[1]["pm"] == 0


def test_an_unresettable_fault_makes_reset_error_answer_1025(model: StateModel) -> None:
    in_error = model.stimulate("fault", _activated(model), "3006")
    assert model.precondition_failure("ResetError", in_error) == 1025


def test_a_configuration_command_needs_a_deactivated_robot_and_simulation_answers_1027(
    model: StateModel,
) -> None:
    activated = _activated(model)
    assert model.precondition_failure("SetJointLimitsCfg", activated, ["1"]) == 1026
    assert model.precondition_failure("ActivateSim", activated) == 1027
    assert model.precondition_failure("ActivateSim", model.boot_state()) is None


def test_activate_sim_takes_its_mode_from_the_argument_else_from_the_setting(model: StateModel) -> None:
    boot = model.boot_state()
    assert model.apply("ActivateSim", boot, ["2"])["sm"] == 2
    assert model.apply("ActivateSim", boot)["sm"] == 1  # SetSimModeCfg's default (CC p. 187)
    assert model.apply("ActivateSim", boot, settings={"SetSimModeCfg": ["2"]})["sm"] == 2


def test_module_commands_need_the_module_and_the_io_bank_1(model: StateModel) -> None:
    boot = model.boot_state()
    assert model.precondition_failure("VacuumGrip_Immediate", boot) == 1044
    with_module = model.with_values(boot, io_module=1)
    assert model.precondition_failure("VacuumGrip_Immediate", with_module) is None
    assert model.precondition_failure("SetOutputState_Immediate", with_module, ["2", "1", "1"]) == 1043
    assert model.apply("SetIoSim", boot, ["1", "1"])["io_module"] == 1


def test_an_estop_deactivates_and_blocks_activation_until_released_and_reset(model: StateModel) -> None:
    stopped = model.stimulate("estop", _activated(model), "1")
    assert (stopped["as"], stopped["estop"]) == (0, 1)
    assert model.precondition_failure("MoveJoints", stopped) == 1005
    assert model.precondition_failure("ActivateRobot", stopped) == 1013
    released = model.stimulate("estop", stopped, "0")
    assert released["estop"] == 2 and model.precondition_failure("ActivateRobot", released) == 1013
    reset = model.stimulate("reset", released)
    assert reset["estop"] == 0 and model.step("ActivateRobot", reset)[1]["as"] == 1


def test_manual_mode_needs_the_enabling_device_pressed_to_activate(model: StateModel) -> None:
    manual = model.stimulate("operation-mode", model.boot_state(), "manual")
    manual = model.stimulate("reset", manual)
    assert model.precondition_failure("ActivateRobot", manual) == 1013
    pressed = model.stimulate("enabling-device", manual, "1")
    assert model.precondition_failure("ActivateRobot", pressed) is None


def test_resume_motion_repeats_a_present_pstop2_and_clears_a_gone_one(model: StateModel) -> None:
    stopped = model.stimulate("pstop2", _activated(model), "1")
    assert stopped["pm"] == 1 and model.precondition_failure("ResumeMotion", stopped) == 3032
    gone = model.stimulate("pstop2", stopped, "0")
    code, resumed = model.step("ResumeMotion", gone)
    assert code is None and (resumed["pstop2"], resumed["pm"]) == (0, 0)


def test_variables_exist_between_create_and_delete(model: StateModel) -> None:
    boot = model.boot_state()
    assert model.precondition_failure("GetVariable", boot, ["v"]) == 1551
    created = model.apply("CreateVariable", boot, ["v", "1"])
    assert model.precondition_failure("GetVariable", created, ["v"]) is None
    assert model.precondition_failure("GetVariable", created, ["w"]) == 1551
    deleted = model.apply("DeleteVariable", created, ["v"])
    assert model.precondition_failure("DeleteVariable", deleted, ["v"]) == 1553


def test_a_reboot_brings_every_variable_back_to_boot_with_the_reboot_stop_awaiting_reset(
    model: StateModel,
) -> None:
    rebooted = model.stimulate("reboot", model.stimulate("estop", _activated(model), "1"))
    assert rebooted["estop"] == 0 and rebooted["as"] == 0 and rebooted["reboot_stop"] == 2


def test_an_unknown_stimulus_or_command_changes_nothing(model: StateModel) -> None:
    boot = model.boot_state()
    assert model.stimulate("no-such-stimulus", boot) == boot
    assert model.apply("NoSuchCommand", boot) == boot
    assert model.precondition_failure("NoSuchCommand", boot) is None


# ------------------------------------------------------------------------------- what the suite derives
# The tables the suite held by hand before states.yaml; deriving them must give the same cases.
_STATE_BEFORE = {
    "ActivateRobot": False,
    "DeactivateRobot": True,
    "ActivateSim": False,
    "DeactivateSim": False,
}
_STATUS_AFTER = {
    "ActivateRobot": {"as": 1, "es": 0},
    "DeactivateRobot": {"as": 0},
    "DeactivateSim": {"sm": 0},
    "ResetError": {"es": 0},
    "PauseMotion": {"pm": 1},
    "ResumeMotion": {"pm": 0},
    "ClearMotion": {"pm": 1},
}
_UNDO = {
    "ActivateSim": ("DeactivateSim()",),
    "ConnectionWatchdog": ("ConnectionWatchdog(0)",),
    "CreateVariable": ("DeleteVariable(conformance.v1)",),
    "SetCtrlPortMonitoring": ("SetCtrlPortMonitoring(0)",),
    "TcpDump": ("TcpDumpStop()",),
    "PauseMotion": ("ResumeMotion()",),
    "ClearMotion": ("ResumeMotion()",),
    "StartSaving": ("StopSaving()",),
    "SetEob": ("SetEob(1)",),
    "SetEom": ("SetEom(0)",),
    "VacuumGrip": ("VacuumRelease()",),
    "VacuumGrip_Immediate": ("VacuumRelease_Immediate()",),
}
_SETUP = {
    name: ("CreateVariable(conformance.v1,1)",) for name in ("DeleteVariable", "GetVariable", "SetVariable")
}
_CLEANUP = {name: ("DeleteVariable(conformance.v1)",) for name in ("GetVariable", "SetVariable")}


def _example_args(specs: SpecSet, name: str) -> list[str]:
    from conformance.suite._arguments import valid_args

    return valid_args(specs, specs.commands[name])


def test_the_activation_state_before_is_derived_for_the_commands_that_change_it(
    repository_specs: SpecSet, model: StateModel
) -> None:
    derived = {n: model.activation_before(n) for n in repository_specs.commands}
    assert {n: v for n, v in derived.items() if v is not None} == _STATE_BEFORE


def test_the_status_after_each_command_is_derived_from_its_stated_effect(
    repository_specs: SpecSet, model: StateModel
) -> None:
    derived = {n: dict(model.status_after(n)) for n in repository_specs.commands}
    assert {n: v for n, v in derived.items() if v} == _STATUS_AFTER
    assert set(model.status_from_args("ActivateSim")) == {"sm"}


def test_undo_setup_and_cleanup_are_derived_with_the_commands_arguments(
    repository_specs: SpecSet, model: StateModel
) -> None:
    args = {n: _example_args(repository_specs, n) for n in repository_specs.commands}
    for derive, expected in ((model.undo, _UNDO), (model.setup, _SETUP), (model.cleanup, _CLEANUP)):
        derived = {n: derive(n, args[n]) for n in repository_specs.commands}
        assert {n: v for n, v in derived.items() if v} == expected


def test_the_asynchronous_codes_are_the_events_of_states_yaml(model: StateModel) -> None:
    from conformance.suite._driver import ASYNCHRONOUS_CODES

    assert ASYNCHRONOUS_CODES == model.event_codes
    assert {3004, 3012, 3030, 3040, 2230, 3032, 3070, 3086} <= ASYNCHRONOUS_CODES
    assert 2000 not in ASYNCHRONOUS_CODES  # a reply, never sent on its own


def test_usage_restrictions_are_the_guards_that_state_requires_and_the_bank_comes_before_the_module(
    model: StateModel,
) -> None:
    stopped = model.stimulate("estop", _activated(model), "1")
    assert model.precondition_failure("ActivateRobot", stopped) == 1013
    assert model.usage_restriction_failure("ActivateRobot", stopped) is None  # the command's own check
    paused = model.stimulate("pstop2", _activated(model), "1")
    assert model.usage_restriction_failure("ResumeMotion", paused) is None
    assert model.usage_restriction_failure("ResumeMotion", model.boot_state()) == 1005
    no_module = _activated(model)
    assert model.usage_restriction_failure("SetOutputState", no_module, ["2", "1", "1"]) == 1043
    assert model.usage_restriction_failure("SetOutputState", no_module, ["1", "1", "1"]) == 1044
