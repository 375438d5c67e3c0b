"""The checks that took over verdicts the suite used to build by hand, and the joint-limit check the
"no constraint without a check" lint asked for: each passes on a conformant observation and fails on
one that breaks its rule."""

from __future__ import annotations

import pytest

from checks.builders import CODES, code, message
from conformance.checks import (
    Deviation,
    ExpectedMessage,
    Note,
    activation_refused,
    command_answered,
    equivalent_reply,
    joint_positions_within_limits,
    message_not_sent,
    monitoring_port_served,
    motion_not_answered,
    queued_setting_in_order,
    refused_during_step,
    reply_as_documented,
    reply_for_argument,
    second_control_connection_refused,
    setting_reads_back,
    silence_while_alive,
    state_change_reported,
)
from conformance.spec import SpecSet, load_specs


@pytest.fixture(scope="module")
def specs() -> SpecSet:
    return load_specs()


def test_a_reply_that_fits_the_argument_value_passes(specs: SpecSet) -> None:
    set_eob = specs.commands["SetEob"]
    assert reply_for_argument(set_eob, ["1"], message("[2054][End of block is enabled.]"), specs.codes) == []
    assert reply_for_argument(set_eob, ["0"], message("[2055][End of block is disabled.]"), specs.codes) == []


def test_the_reply_of_another_argument_value_is_a_deviation_on_the_command(specs: SpecSet) -> None:
    (finding,) = reply_for_argument(
        specs.commands["SetEob"], ["1"], message("[2055][End of block is disabled.]"), specs.codes
    )
    assert isinstance(finding, Deviation)
    assert finding.requirement == "CMD-SetEob" and "[2054]" in finding.expected


def test_a_refusal_is_left_to_reply_code_documented(specs: SpecSet) -> None:
    refusal = message("[1003][Argument error.]")
    assert reply_for_argument(specs.commands["SetEob"], ["1"], refusal, specs.codes) == []


def test_an_instantaneous_command_left_unanswered_is_a_deviation(specs: SpecSet) -> None:
    (finding,) = command_answered(specs.commands["GetJointVel"], None)
    assert isinstance(finding, Deviation) and finding.requirement == "CMD-GetJointVel"


def test_an_answered_or_a_queued_command_passes(specs: SpecSet) -> None:
    assert command_answered(specs.commands["GetJointVel"], message("[2152][25.0]")) == []
    assert command_answered(specs.commands["MoveJoints"], None) == []


def test_a_command_a_step_refuses_refused_with_its_code_passes() -> None:
    reply = message("[1011][The robot is in error.]")
    assert refused_during_step("SEQ-ERROR-MODE", "error mode", "SetJointVel(25)", 1011, reply) == []


@pytest.mark.parametrize("reply", [None, "[2085][Command successful.]"])
def test_a_command_a_step_refuses_that_goes_through_is_a_deviation_on_the_sequence(reply: str | None) -> None:
    observed = message(reply) if reply is not None else None
    (finding,) = refused_during_step("SEQ-ERROR-MODE", "error mode", "SetJointVel(25)", 1011, observed)
    assert isinstance(finding, Deviation)
    assert finding.requirement == "SEQ-ERROR-MODE" and "[1011]" in finding.expected


def test_joint_positions_within_the_profile_limits_pass(specs: SpecSet) -> None:
    joints = specs.robot.joints
    on_the_limits = message("[2026][140,-145,-102,3600]")
    assert joint_positions_within_limits(on_the_limits, specs.codes[2026], joints) == []
    stamped = message("[2210][123456,0,0,0,0]")
    assert joint_positions_within_limits(stamped, specs.codes[2210], joints) == []


@pytest.mark.parametrize(
    ("text", "code", "joint"),
    [("[2026][170,0,-50,0]", 2026, "theta1"), ("[2200][99,0,0,5,0]", 2200, "d3")],
)
def test_a_joint_position_beyond_its_limit_is_a_deviation_on_the_code(
    specs: SpecSet, text: str, code: int, joint: str
) -> None:
    (finding,) = joint_positions_within_limits(message(text), specs.codes[code], specs.robot.joints)
    assert isinstance(finding, Deviation)
    assert finding.requirement == f"CODE-{code}" and joint in finding.message


def test_a_message_without_joint_fields_or_with_the_wrong_field_count_is_not_judged(specs: SpecSet) -> None:
    joints = specs.robot.joints
    assert joint_positions_within_limits(message("[2007][1,1,0,0,0,1,0]"), CODES[2007], joints) == []
    assert joint_positions_within_limits(message("[2026][999,0]"), specs.codes[2026], joints) == []


def test_an_open_reply_left_unanswered_is_only_a_note(specs: SpecSet) -> None:
    open_replies = [c for c in specs.commands.values() if "replies" in c.open_keys and c.replies]
    instantaneous = [c for c in open_replies if c.execution != "queued" and c.category != "motion"]
    assert instantaneous, "the specs have no command whose replies are open"
    (finding,) = command_answered(instantaneous[0], None)
    assert isinstance(finding, Note)


def test_a_reply_a_rule_gives_passes_and_any_other_is_a_deviation_on_that_rule() -> None:
    reset = "PROTO-ERROR-MODE-RESET"
    assert reply_as_documented(reset, "ResetError()", message("[2005][The error was reset.]"), {2005}) == []
    (finding,) = reply_as_documented(
        reset, "ResetError()", message("[2006][There was no error to reset.]"), {2005}
    )
    assert isinstance(finding, Deviation) and finding.requirement == reset
    (silent,) = reply_as_documented(reset, "ResetError()", None, {2005})
    assert silent.observed == "no reply"


def test_a_message_ruled_out_for_a_stretch_is_a_deviation_when_it_comes() -> None:
    checkpoint = [ExpectedMessage(3030, ("7",))]
    quiet = [message("[2007][1,1,0,0,1,0,0]"), message("[3030][8]")]
    assert message_not_sent(checkpoint, quiet, "CMD-PauseMotion", "while paused") == []
    (finding,) = message_not_sent(
        checkpoint, [*quiet, message("[3030][7]")], "CMD-PauseMotion", "while paused"
    )
    assert isinstance(finding, Deviation)
    assert finding.requirement == "CMD-PauseMotion" and finding.observed == "[3030][7]"


def test_any_payload_of_a_ruled_out_code_counts() -> None:
    (finding,) = message_not_sent(
        [ExpectedMessage(3000)], [message("[3000][Connected]")], "PROTO-BANNER", "again"
    )
    assert "again" in finding.message


#: A chg message of the monitoring port with a timestamp and a state (as [2226] hard deceleration).
STATE = code(
    2226, ("t", "active"), ("timestamp", "int"), ports=("monitoring",), tables=("monitoring",), chg=True
)


def test_a_state_change_reported_with_the_values_caused_passes() -> None:
    seen = [message("[2226][10,1]"), message("[2226][20,0]")]
    assert state_change_reported(STATE, 1, ["1", "0"], seen, "hard-deceleration") == []


def test_a_state_change_not_reported_or_with_another_value_is_a_deviation() -> None:
    (missing,) = state_change_reported(STATE, 1, ["1", "0"], [message("[2226][10,1]")], "hard-deceleration")
    assert isinstance(missing, Deviation) and "no [2226]" in missing.message
    (wrong,) = state_change_reported(STATE, 1, ["1"], [message("[2226][10,0]")], "hard-deceleration")
    assert wrong.requirement == "CODE-2226" and "not the one caused" in wrong.message


def test_activation_under_an_estop_must_fail_and_leave_the_robot_deactivated(specs: SpecSet) -> None:
    failed = specs.codes[1013]
    refusal = message("[1013][Activation failed.]")
    assert activation_refused(failed, refusal, False, specs.codes, "the E-Stop is pressed") == []
    (activated,) = activation_refused(
        failed, message("[2000][Motors activated.]"), True, specs.codes, "E-Stop"
    )
    assert isinstance(activated, Deviation) and activated.requirement == "CODE-1013"
    (other,) = activation_refused(
        failed, message("[1011][The robot is in error.]"), False, specs.codes, "E-Stop"
    )
    assert isinstance(other, Note)


def test_a_connection_refused_during_an_upgrade_gets_3002_and_is_closed() -> None:
    requirement = "PROTO-CONTROL-UPGRADE-REFUSED"
    upgrade = message("[3002][A firmware upgrade is in progress (connection refused).]")
    assert second_control_connection_refused(requirement, "", upgrade, True, refusal=3002) == []
    (finding,) = second_control_connection_refused(
        requirement, "", message("[3000][Connected]"), True, refusal=3002
    )
    assert "[3002]" in finding.expected


def test_a_setting_that_reads_back_the_value_set_passes(specs: SpecSet) -> None:
    set_joint_vel = specs.commands["SetJointVel"]
    assert setting_reads_back(set_joint_vel, ["12.5"], ["12.500000"]) == []


def test_a_setting_that_reads_back_another_value_or_nothing_is_a_deviation(specs: SpecSet) -> None:
    set_joint_vel = specs.commands["SetJointVel"]
    (other,) = setting_reads_back(set_joint_vel, ["12.5"], ["25"])
    assert isinstance(other, Deviation) and other.requirement == "CMD-SetJointVel"
    (unread,) = setting_reads_back(set_joint_vel, ["12.5"], None)
    assert unread.observed == "no readable reply"


def test_a_queued_setrf_that_waits_for_the_motion_ahead_of_it_passes() -> None:
    start = [100.0, 50.0, 20.0, 0.0]
    after = [100.0, 50.0, 15.0, 0.0]
    assert queued_setting_in_order("PROTO-QUEUED", start, list(start), after, 5.0) == []


def test_a_queued_setrf_applied_early_or_never_is_a_deviation() -> None:
    start = [100.0, 50.0, 20.0, 0.0]
    early = [100.0, 50.0, 15.0, 0.0]
    (before,) = queued_setting_in_order("PROTO-QUEUED", start, early, early, 5.0)
    assert "before the motion queued ahead of it" in before.message
    (never,) = queued_setting_in_order("PROTO-QUEUED", start, start, start, 5.0)
    assert isinstance(never, Deviation) and never.requirement == "PROTO-QUEUED"


def test_a_motion_command_with_only_events_passes_and_with_a_reply_is_a_deviation() -> None:
    events = [message("[3030][4]"), message("[3012][End of block.]")]
    assert motion_not_answered("PROTO-MOTION-NO-SUCCESS-REPLY", events, {3030, 3012}) == []
    answered = [*events, message("[2085][Command successful.]")]
    (finding,) = motion_not_answered("PROTO-MOTION-NO-SUCCESS-REPLY", answered, {3030, 3012})
    assert finding.observed == "[2085][Command successful.]"


def test_a_blank_after_a_comma_that_changes_the_values_is_a_deviation() -> None:
    reference = message("[2117][2200,2201]")
    assert (
        equivalent_reply(
            "PROTO-COMMAND-SYNTAX", "a blank", reference, message("[2117][2200, 2201]"), same_values=True
        )
        == []
    )
    (finding,) = equivalent_reply(
        "PROTO-COMMAND-SYNTAX", "a blank", reference, message("[2117][2200,2202]"), same_values=True
    )
    assert "changed what the command did" in finding.message
    assert equivalent_reply("PROTO-COMMAND-SYNTAX", "a blank", reference, message("[2117][2200,2202]")) == []


def test_silence_is_a_deviation_only_when_the_endpoint_answers_the_liveness_probe() -> None:
    (finding,) = silence_while_alive("CMD-GetJointVel", "[2152]", 5.0, "[2007][1,1,0,0,0,1,0]")
    assert isinstance(finding, Deviation) and finding.requirement == "CMD-GetJointVel"
    assert "alive" in finding.observed
    assert silence_while_alive("CMD-GetJointVel", "[2152]", 5.0, None) == []


def test_a_refused_monitoring_port_is_a_deviation_only_while_the_control_port_answers() -> None:
    (finding,) = monitoring_port_served(10001, "connection refused", "[3000][Connected]")
    assert finding.requirement == "PROTO-MONITOR-PORT"
    assert monitoring_port_served(10001, "connection refused", None) == []
