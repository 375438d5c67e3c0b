"""The checks that took over the verdicts the generated cases (GEN-…) used to build by hand: each passes
on a conformant observation and fails on one that breaks its rule."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

from checks.builders import CODES, code, command, message, observed
from conformance.checks import (
    Deviation,
    Note,
    frames_answered_in_order,
    open_forms_recorded,
    refused_motion_not_carried_out,
    registered_checks,
    valid_invocation_accepted,
)

ARGUMENT_ERROR = code(1003, text="Argument error.", tables=("error",))
UNKNOWN = code(1001, text="Empty command or command unrecognized.", tables=("error",))
SYNTAX = code(1002, text="Syntax error, symbol missing.", tables=("error",))
TABLES = {**CODES, 1003: ARGUMENT_ERROR, 1001: UNKNOWN, 1002: SYNTAX}
SET_JOINT_VEL = command("SetJointVel", category="motion", execution="queued", replies=(2152,))
MOVE_JOINTS = command("MoveJoints", category="motion", execution="queued")


@dataclass(frozen=True)
class Frame:
    text: str
    codes: frozenset[int]
    requirement: str = "PROTO-TERMINATOR-NUL"
    optional: bool = False
    exact: bool = True


GET_JOINT_VEL = Frame("GetJointVel()", frozenset({2152}))
EMPTY = Frame("", frozenset({1001}), "PROTO-EMPTY-FRAME", optional=True)
FRAGMENT = Frame("GetJoi", frozenset({1001}), "PROTO-TERMINATOR-EOL", exact=False)


def test_a_valid_invocation_answered_with_its_reply_or_not_at_all_passes() -> None:
    assert valid_invocation_accepted(SET_JOINT_VEL, "SetJointVel(50)", message("[2152][50]"), TABLES) == []
    assert valid_invocation_accepted(SET_JOINT_VEL, "SetJointVel(50)", None, TABLES) == []


def test_a_valid_invocation_refused_is_a_deviation_on_the_command_naming_its_success_code() -> None:
    (finding,) = valid_invocation_accepted(
        SET_JOINT_VEL, "SetJointVel(100)", message("[1003][Argument error.]"), TABLES
    )
    assert isinstance(finding, Deviation)
    assert finding.requirement == "CMD-SetJointVel"
    assert finding.expected.startswith("[2152] for SetJointVel(100)")
    assert "1003" in finding.observed


def test_a_code_no_table_lists_counts_as_a_refusal_of_a_valid_invocation() -> None:
    (finding,) = valid_invocation_accepted(
        SET_JOINT_VEL, "SetJointVel(5)", message("[1999][?]"), TABLES, "no refusal, then [3030][5]"
    )
    assert finding.expected.startswith("no refusal, then [3030][5] for SetJointVel(5)")


def test_a_refused_move_that_left_the_joints_where_they_were_passes() -> None:
    assert (
        refused_motion_not_carried_out(
            MOVE_JOINTS, "MoveJoints(999,0,0,0)", [0, 0, 0, 0], [0.005, 0, 0, 0], 0.01
        )
        == []
    )


def test_a_refused_move_that_moved_a_joint_is_a_deviation_on_the_command() -> None:
    (finding,) = refused_motion_not_carried_out(
        MOVE_JOINTS, "MoveJoints(999,0,0,0)", [0, 0, 0, 0], [0, 3.0, 0, 0], 0.01
    )
    assert isinstance(finding, Deviation)
    assert finding.requirement == "CMD-MoveJoints"
    assert finding.message == "an invalid MoveJoints moved the robot"


def test_frames_answered_in_order_pass_an_empty_frame_may_go_unanswered_a_fragment_take_any_refusal() -> None:
    replies = [observed(b"[2152][50]\x00"), observed(b"[1002][?]\x00")]
    frames = [GET_JOINT_VEL, EMPTY, FRAGMENT]
    assert frames_answered_in_order(frames, replies, TABLES, "write", "coalesced") == []


def test_a_frame_left_unanswered_is_a_deviation_on_its_requirement() -> None:
    frames = [GET_JOINT_VEL, Frame("GetJointVel()", frozenset({2152}), "PROTO-TERMINATOR-EOL")]
    (finding,) = frames_answered_in_order(frames, [observed(b"[2152][50]\x00")], TABLES, "w", "mixed")
    assert finding.requirement == "PROTO-TERMINATOR-EOL"
    assert finding.observed == "no reply"
    assert finding.expected.startswith("[2152] then [2152]: frame 2 of 2")


def test_a_frame_answered_with_the_wrong_code_is_a_deviation_showing_the_reply() -> None:
    replies = [observed(b"[1002][x]\x00")]
    (finding,) = frames_answered_in_order([GET_JOINT_VEL], replies, TABLES, "w", "split")
    assert finding.requirement == "PROTO-TERMINATOR-NUL"
    assert finding.observed == "[1002][x]"


def test_a_write_answered_more_times_than_it_has_frames_is_a_deviation() -> None:
    replies = [observed(b"[2152][50]\x00"), observed(b"[2152][50]\x00")]
    (finding,) = frames_answered_in_order([GET_JOINT_VEL], replies, TABLES, "w", "split")
    assert finding.expected == "1 replies (one per frame)"


def test_the_answers_to_open_forms_are_recorded_as_one_note_per_rule() -> None:
    answers = {"exponent": Counter({"accepted": 3, "refused [1003]": 5}), "many-decimals": Counter()}
    (finding,) = open_forms_recorded("PROTO-ARGUMENT-NUMBERS", answers)
    assert isinstance(finding, Note)
    assert finding.requirement == "PROTO-ARGUMENT-NUMBERS"
    assert finding.observed == "exponent: refused [1003] ×5, accepted ×3"


def test_no_open_form_sent_records_no_note() -> None:
    assert open_forms_recorded("PROTO-COMMAND-CASE", {}) == []


def test_the_generated_cases_checks_are_registered_with_what_they_judge_and_enforce() -> None:
    checks = registered_checks()
    for name in ("valid_invocation_accepted", "refused_motion_not_carried_out", "frames_answered_in_order"):
        assert checks[name].judges and checks[name].enforces, name
    assert checks["frames_answered_in_order"].judges_requirement("CODE-3003")
    assert not checks["open_forms_recorded"].judges_requirement("CMD-SetJointVel")
