"""The checks that took over verdicts the suite used to build by hand, and the joint-limit check the
"no constraint without a check" lint asked for: each passes on a conformant observation and fails on
one that breaks its rule."""

from __future__ import annotations

import pytest

from checks.builders import CODES, message
from conformance.checks import (
    Deviation,
    Note,
    command_answered,
    joint_positions_within_limits,
    refused_during_step,
    reply_for_argument,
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
