"""Commands: ``Name``, ``Name()``, ``Name(a,b)``, blanks after commas and the silent prefix (§3.1.3)."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from conformance.protocol import (
    NEED_DATA,
    Command,
    CommandReceived,
    CommandTooLong,
    EndOfStream,
    IssueRule,
    MalformedCommand,
    RobotConnection,
    command,
    encode_command,
    parse_command,
)
from conformance.protocol._connection import RobotEvent


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("ActivateRobot()", Command("ActivateRobot")),
        ("ActivateRobot", Command("ActivateRobot", parens=False)),
        ("SetJointVel(50)", Command("SetJointVel", ("50",))),
        ("MoveJoints(20,-20,-50,45)", Command("MoveJoints", ("20", "-20", "-50", "45"))),
        ("MoveJoints(20, -20, -50, 45)", Command("MoveJoints", ("20", "-20", "-50", "45"))),
        ("-MoveLin(208,50,40,0,0,90)", Command("MoveLin", ("208", "50", "40", "0", "0", "90"), silent=True)),
        ("-GetRobotSerial", Command("GetRobotSerial", silent=True, parens=False)),
        ("SetRealTimeMonitoring(All)", Command("SetRealTimeMonitoring", ("All",))),
        ("CreateVariable(v, [1,2], 0)", Command("CreateVariable", ("v", "[1,2]", "0"))),
    ],
)
def test_documented_command_forms_parse_without_issues(text: str, expected: Command) -> None:
    parsed = parse_command(text)
    assert parsed.command == expected
    assert parsed.issues == ()


@pytest.mark.parametrize(
    ("text", "rule", "syntax"),
    [
        ("", IssueRule.EMPTY_COMMAND, False),
        ("   ", IssueRule.EMPTY_COMMAND, False),
        ("9Move(1)", IssueRule.BAD_COMMAND_NAME, False),
        ("Move Joints(1)", IssueRule.BAD_COMMAND_NAME, False),
        ("SetJointVel(50", IssueRule.UNBALANCED_PARENTHESES, True),
        ("SetJointVel(50))", IssueRule.UNBALANCED_PARENTHESES, True),
        ("SetJointVel(50)x", IssueRule.TEXT_AFTER_ARGUMENTS, True),
        ("MoveJoints(20 -20,-50,45)", IssueRule.MISSING_COMMA, True),
    ],
)
def test_each_departure_from_the_command_grammar_names_its_rule(
    text: str, rule: IssueRule, syntax: bool
) -> None:
    parsed = parse_command(text)
    assert rule in {issue.rule for issue in parsed.issues}
    assert parsed.syntax_error is syntax


def test_encoding_adds_no_blanks_and_the_chosen_terminator() -> None:
    assert encode_command(command("MoveJoints", 20, -20.0, -50.5, 45)) == b"MoveJoints(20,-20,-50.5,45)\x00"
    assert encode_command(Command("ActivateRobot", parens=False), b"\r\n") == b"ActivateRobot\r\n"
    assert encode_command(Command("GetStatusRobot", silent=True), b"\n") == b"-GetStatusRobot()\n"
    with pytest.raises(ValueError):
        encode_command(Command("X"), b"\r")


def drain(connection: RobotConnection) -> list[RobotEvent]:
    events: list[RobotEvent] = []
    while (event := connection.next_event()) is not NEED_DATA:
        assert not isinstance(event, type(NEED_DATA))
        events.append(event)
    return events


STREAM = (
    b"\x00ActivateRobot\x00SetJointVel(50)\nMoveJoints(1,2,3,4)\r\nFoo(\x00" + b"x" * 50 + b"\x00GetJoints"
)


@pytest.mark.parametrize("step", [len(STREAM), 1, 7])
def test_robot_connection_yields_the_same_events_for_every_chunking(step: int) -> None:
    connection = RobotConnection(max_frame_length=40)
    for index in range(0, len(STREAM), step):
        connection.receive_data(STREAM[index : index + step])
    connection.receive_data(b"")
    events = drain(connection)
    kinds = [type(event) for event in events]
    assert kinds == [
        MalformedCommand,
        CommandReceived,
        CommandReceived,
        CommandReceived,
        CommandReceived,
        CommandTooLong,
        EndOfStream,
    ]
    first = events[0]
    assert isinstance(first, MalformedCommand) and first.empty
    terminators = [event.terminator for event in events if isinstance(event, CommandReceived)]
    assert terminators == [b"\x00", b"\n", b"\r\n", b"\x00"]
    unbalanced = events[4]
    assert isinstance(unbalanced, CommandReceived) and unbalanced.syntax_error
    end = events[-1]
    assert isinstance(end, EndOfStream) and end.unterminated == b"GetJoints"


def test_robot_connection_reports_non_ascii_commands_as_malformed() -> None:
    connection = RobotConnection()
    connection.receive_data("SetRobotName(é)\x00".encode())
    (event,) = drain(connection)
    assert isinstance(event, MalformedCommand)
    assert {issue.rule for issue in event.issues} == {IssueRule.NOT_ASCII}


names = st.from_regex(r"[A-Za-z_][A-Za-z0-9_]{0,20}", fullmatch=True)
arguments = st.lists(st.from_regex(r"[A-Za-z0-9_.*+-]{1,10}", fullmatch=True), max_size=6)


@given(names, arguments, st.booleans(), st.sampled_from([b"\x00", b"\n", b"\r\n"]))
def test_encoding_then_parsing_a_command_is_the_identity(
    name: str, args: list[str], silent: bool, terminator: bytes
) -> None:
    original = Command(name, tuple(args), silent=silent)
    connection = RobotConnection()
    connection.receive_data(encode_command(original, terminator))
    (event,) = drain(connection)
    assert isinstance(event, CommandReceived)
    assert event.command == original
    assert event.terminator == terminator
