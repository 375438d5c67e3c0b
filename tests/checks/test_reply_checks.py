"""reply_code_documented and the refusal checks (1001, 1002, 1003, 1005/1026/1011, 3001, 3003, banner)."""

from __future__ import annotations

from checks.builders import CODES, MOTION_ERROR, code, command, message
from conformance.checks import (
    Deviation,
    Note,
    banner_received,
    equivalent_reply,
    error_mode_entered,
    invalid_argument_rejected,
    overlong_command_rejected,
    precondition_refusal,
    refused_in_error_mode,
    reply_code_documented,
    second_control_connection_refused,
    syntax_error_rejected,
    unknown_command_rejected,
)
from conformance.spec import ArgSpec

GET_JOINT_VEL = command("GetJointVel", replies=(2152,), requires=("activated",), errors=(1005,))
SET_JOINT_VEL = command(
    "SetJointVel",
    category="motion",
    execution="queued",
    args=(ArgSpec(name="p", type="float", min=0.001, max=100),),
    errors=(1003, 1005, 1011),
    requires=("activated", "not-in-error"),
)
SET_ROBOT_NAME = command(
    "SetRobotName",
    category="configuration",
    args=(ArgSpec(name="s", type="string"),),
    requires=("deactivated",),
    errors=(1026,),
)
GET_WRF = command("GetWrf", replies=(2014,), errata=("ERRATA-I-2",))
HOME = command("Home", category="control", robots=("meca500",), other_robot_replies=(1001,))


def test_the_documented_reply_is_accepted() -> None:
    assert reply_code_documented(GET_JOINT_VEL, message("[2152][25]"), CODES) == []


def test_a_wrong_reply_code_is_a_deviation_on_the_command() -> None:
    (finding,) = reply_code_documented(GET_JOINT_VEL, message("[2153][25]"), CODES)
    assert isinstance(finding, Deviation)
    assert finding.requirement == "CMD-GetJointVel"


def test_a_generic_code_that_fits_the_command_is_accepted() -> None:
    assert reply_code_documented(SET_JOINT_VEL, message("[1003][Argument error.]"), CODES) == []
    assert reply_code_documented(SET_ROBOT_NAME, message("[2085][Command successful.]"), CODES) == []


def test_a_generic_code_that_does_not_fit_is_a_deviation() -> None:
    (finding,) = reply_code_documented(GET_JOINT_VEL, message("[1026][Deactivation needed.]"), CODES)
    assert isinstance(finding, Deviation)


def test_an_alternate_code_from_another_table_is_a_note() -> None:
    codes = {**CODES, 2013: code(2013, ("x", "y", "z", "g"), ("float",) * 4, commands=("GetWrf",))}
    (finding,) = reply_code_documented(GET_WRF, message("[2013][0,0,0,0]"), codes)
    assert isinstance(finding, Note)
    assert "ERRATA-I-2" in finding.message


def test_1011_for_an_instantaneous_command_is_a_note() -> None:
    (finding,) = reply_code_documented(GET_JOINT_VEL, message("[1011][The robot is in error.]"), CODES)
    assert isinstance(finding, Note)


def test_a_meca500_command_may_get_its_other_robot_reply() -> None:
    assert reply_code_documented(HOME, message("[1001][Empty command or command unrecognized.]"), CODES) == []
    (finding,) = reply_code_documented(HOME, message("[2002][Homing done.]"), CODES)
    assert isinstance(finding, Note)


def test_an_out_of_range_argument_refused_with_1003_passes() -> None:
    assert (
        invalid_argument_rejected(SET_JOINT_VEL, "SetJointVel(101)", message("[1003][Argument error.]")) == []
    )


def test_an_out_of_range_argument_refused_with_1001_is_a_deviation() -> None:
    (finding,) = invalid_argument_rejected(SET_JOINT_VEL, "SetJointVel(101)", message("[1001][Unknown.]"))
    assert isinstance(finding, Deviation)
    assert finding.requirement == "CMD-SetJointVel"


def test_an_out_of_range_argument_accepted_silently_is_a_deviation() -> None:
    (finding,) = invalid_argument_rejected(SET_JOINT_VEL, "SetJointVel(101)", None)
    assert "accepted silently" in finding.observed


def test_a_joint_outside_its_limits_may_get_1007() -> None:
    move = command("MoveJoints", category="motion", execution="queued", errors=(1003, 1007))
    reply = message("[1007][Joint over limit.]")
    assert invalid_argument_rejected(move, "MoveJoints(200,0,0,0)", reply, joint_argument=True) == []
    assert invalid_argument_rejected(move, "MoveJoints(200,0,0,0)", reply) != []


def test_an_unknown_command_answered_1001_passes_and_otherwise_not() -> None:
    assert unknown_command_rejected("Foo()", message("[1001][Empty command or command unrecognized.]")) == []
    (finding,) = unknown_command_rejected("Foo()", message("[1002][Syntax error.]"))
    assert finding.requirement == "PROTO-UNKNOWN-COMMAND"


def test_a_syntax_error_answered_1002_passes_and_otherwise_not() -> None:
    assert syntax_error_rejected("SetJointVel(5", message("[1002][Syntax error, symbol missing.]")) == []
    (finding,) = syntax_error_rejected("SetJointVel(5", message("[1003][Argument error.]"))
    assert finding.requirement == "PROTO-SYNTAX-ERROR"


def test_an_overlong_command_answered_3003_passes_and_otherwise_not() -> None:
    assert overlong_command_rejected(5000, message("[3003][Command has reached the maximum length.]")) == []
    (finding,) = overlong_command_rejected(5000, None)
    assert finding.requirement == "PROTO-MAX-LENGTH"


def test_not_activated_is_refused_with_1005() -> None:
    assert (
        precondition_refusal(GET_JOINT_VEL, "activated", message("[1005][The robot is not activated.]")) == []
    )
    (finding,) = precondition_refusal(GET_JOINT_VEL, "activated", message("[2152][25]"))
    assert isinstance(finding, Deviation)


def test_needing_deactivation_is_refused_with_1026() -> None:
    assert precondition_refusal(SET_ROBOT_NAME, "deactivated", message("[1026][Deactivation needed.]")) == []
    (finding,) = precondition_refusal(SET_ROBOT_NAME, "deactivated", message("[2085][Command successful.]"))
    assert isinstance(finding, Deviation)


def test_an_unstated_refusal_code_is_only_a_note() -> None:
    deactivate = command("DeactivateRobot", category="control", replies=(2004,), requires=("activated",))
    (finding,) = precondition_refusal(deactivate, "activated", message("[2004][Motors deactivated.]"))
    assert isinstance(finding, Note)


def test_a_queued_command_in_error_mode_must_get_1011() -> None:
    assert refused_in_error_mode(SET_JOINT_VEL, message("[1011][The robot is in error.]")) == []
    (finding,) = refused_in_error_mode(SET_JOINT_VEL, None)
    assert isinstance(finding, Deviation)


def test_a_data_request_in_error_mode_is_a_note_either_way() -> None:
    (answered,) = refused_in_error_mode(GET_JOINT_VEL, message("[2152][25]"))
    (refused,) = refused_in_error_mode(GET_JOINT_VEL, message("[1011][The robot is in error.]"))
    assert isinstance(answered, Note)
    assert isinstance(refused, Note)


def test_a_fault_that_enters_error_mode_shows_es_1() -> None:
    assert error_mode_entered(MOTION_ERROR, message("[2007][1,1,0,1,1,1,1]"), True) == []


def test_a_fault_without_error_mode_is_a_deviation() -> None:
    (finding,) = error_mode_entered(MOTION_ERROR, message("[2007][1,1,0,0,0,1,1]"), True)
    assert isinstance(finding, Deviation)
    assert finding.requirement == "CODE-3005"


def test_a_fault_whose_code_never_came_is_a_deviation() -> None:
    findings = error_mode_entered(MOTION_ERROR, message("[2007][1,1,0,1,1,1,1]"), False)
    assert [type(f) for f in findings] == [Deviation]


def test_error_mode_left_open_by_the_manual_is_a_note() -> None:
    unstated = code(1040, text="Command failed.", tables=("error",), error_mode="not-stated")
    (finding,) = error_mode_entered(unstated, message("[2007][1,1,0,0,0,1,1]"), True)
    assert isinstance(finding, Note)


def test_the_same_reply_to_a_variant_passes() -> None:
    ref = message("[2007][0,0,0,0,0,1,1]")
    assert equivalent_reply("PROTO-SILENT-PREFIX", "-GetStatusRobot", ref, ref) == []


def test_a_different_reply_to_a_variant_is_a_deviation() -> None:
    ref = message("[2007][0,0,0,0,0,1,1]")
    (finding,) = equivalent_reply("PROTO-SILENT-PREFIX", "-GetStatusRobot", ref, message("[1001][x]"))
    assert finding.requirement == "PROTO-SILENT-PREFIX"


def test_a_second_control_connection_refused_and_closed_passes() -> None:
    refusal = message("[3001][Another user is already connected, closing connection.]")
    assert second_control_connection_refused("PROTO-CONTROL-SECOND-REFUSED", "3.2.1", refusal, True) == []


def test_a_second_control_connection_accepted_is_a_deviation() -> None:
    banner = message("[3000][Connected to MCS500]")
    findings = second_control_connection_refused("PROTO-CONTROL-SECOND-REFUSED", "3.2.1", banner, False)
    assert len(findings) == 2


def test_a_banner_first_passes_and_a_missing_one_is_a_deviation() -> None:
    banner = message("[3000][Connected to MCS500 R1 v11.1.4]")
    assert banner_received("PROTO-BANNER", "3.2.2", "control", banner, r"Connected to MCS500") == []
    (finding,) = banner_received("PROTO-BANNER", "3.2.2", "control", None)
    assert isinstance(finding, Deviation)


def test_a_banner_text_off_the_profile_pattern_is_a_note() -> None:
    banner = message("[3000][Connected to something else]")
    (finding,) = banner_received("PROTO-BANNER", "3.2.2", "monitoring", banner, r"MCS500")
    assert isinstance(finding, Note)


def test_an_accessory_command_may_be_refused_for_a_missing_module_or_bank() -> None:
    io_sim = command(
        "GetIoSim",
        category="accessory",
        args=(ArgSpec(name="bid", type="int", values=(1,)),),
        replies=(2056,),
    )
    assert (
        reply_code_documented(
            io_sim, message("[1044][There is no vacuum module present on this robot.]"), CODES
        )
        == []
    )
    assert reply_code_documented(io_sim, message("[1043][The specified IO bank is not present]"), CODES) == []


def test_an_argument_may_get_the_range_error_its_spec_names() -> None:
    io_sim = command("GetIoSim", category="accessory", args=(ArgSpec(name="bid", type="int", values=(1,)),))
    reply = message("[1043][The specified IO bank is not present on this robot]")
    assert invalid_argument_rejected(io_sim, "GetIoSim(2)", reply, range_error=1043) == []
    assert invalid_argument_rejected(io_sim, "GetIoSim(2)", reply) != []


def test_a_missing_module_masking_a_precondition_is_only_a_note() -> None:
    grip = command(
        "VacuumGrip",
        category="accessory",
        execution="queued",
        requires=("activated", "not-in-error", "module-present"),
        errors=(1005, 1011),
    )
    reply = message("[1044][There is no vacuum module present on this robot.]")
    (refusal,) = precondition_refusal(grip, "activated", reply)
    (in_error,) = refused_in_error_mode(grip, reply)
    assert isinstance(refusal, Note) and isinstance(in_error, Note)
