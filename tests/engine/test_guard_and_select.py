"""The motion guard (belt and braces) and the --select expression."""

from __future__ import annotations

import pytest
from engine_fakes import case, fake_specs, status_passes

from conformance.engine import (
    MotionGuard,
    MotionNotAllowed,
    SelectionError,
    motion_command_names,
    select_cases,
)
from conformance.protocol import Command


def _guard(allowed: bool = False) -> MotionGuard:
    return MotionGuard(motion_command_names(fake_specs().commands.values()), allowed=allowed)


def test_motion_and_queued_commands_of_the_specs_are_guarded() -> None:
    assert motion_command_names(fake_specs().commands.values()) == {
        "MoveJoints",
        "SetJointVel",
        "GripperOpen",
    }


@pytest.mark.parametrize(
    "data",
    [
        "MoveJoints(0,0,0,0)",
        b"MoveJoints(0,0,0,0)\x00",
        b"GetStatusRobot()\x00MoveJoints(1,2,3,4)\x00",
        b"  -movejoints(1,2,3,4)\n",
        Command("SetJointVel", ("10",)),
        b"GripperOpen",
    ],
)
def test_the_guard_refuses_a_motion_command_in_any_form(data: object) -> None:
    with pytest.raises(MotionNotAllowed, match="motion is not allowed"):
        _guard().check(data)


def test_the_guard_sees_a_command_split_across_writes() -> None:
    guard = _guard()
    guard.check(b"MoveJ")
    with pytest.raises(MotionNotAllowed):
        guard.check(b"oints(0,0,0,0)\x00")


def test_the_guard_lets_other_commands_and_allowed_motion_through() -> None:
    _guard().check(b"GetStatusRobot()\x00SyncCmdQueue(3)\x00")
    _guard().check(Command("ActivateRobot"))
    _guard(allowed=True).check(b"MoveJoints(0,0,0,0)\x00")


def test_a_forked_guard_keeps_its_own_unterminated_tail() -> None:
    guard = _guard()
    guard.check(b"MoveJ")
    guard.fork().check(b"oints(0,0,0,0)\x00")  # a different connection: "oints" is no command


CASES = [
    case("CMD-GetStatusRobot", status_passes, markers=["command"], title="Status of the robot"),
    case("CMD-MoveJoints", status_passes, markers=["motion", "command"]),
    case("CODE-3001", status_passes, markers=["connection", "code"]),
    case("SEQ-ESTOP", status_passes, markers=["safety", "error-mode"]),
]


def _ids(expression: str) -> list[str]:
    return [selected.id for selected in select_cases(CASES, expression)]


def test_select_matches_substrings_globs_and_comma_separated_terms() -> None:
    assert _ids("GetStatus") == ["CMD-GetStatusRobot"]
    assert _ids("CMD-*") == ["CMD-GetStatusRobot", "CMD-MoveJoints"]
    assert _ids("SEQ-ESTOP,CODE-3001") == ["CODE-3001", "SEQ-ESTOP"]
    assert _ids("cmd-getstatusrobot") == ["CMD-GetStatusRobot"]


def test_select_takes_pytest_style_keyword_expressions_over_ids_titles_and_markers() -> None:
    assert _ids("command and not motion") == ["CMD-GetStatusRobot"]
    assert _ids("(safety or connection) and not CODE") == ["SEQ-ESTOP"]
    assert _ids("error_mode") == ["SEQ-ESTOP"]
    assert _ids("robot") == ["CMD-GetStatusRobot"]


@pytest.mark.parametrize("expression", ["", "and", "(motion", "motion or", "not"])
def test_a_malformed_selection_is_a_selection_error(expression: str) -> None:
    with pytest.raises(SelectionError):
        select_cases(CASES, expression)
