"""Client-side checks (conformance.checks._client): what a recorded client sent, judged offline."""

from __future__ import annotations

from conformance.checks._client import (
    ClientFrame,
    TimelineItem,
    client_command_conforms,
    client_command_terminated,
    client_session_conforms,
    split_client_stream,
)
from conformance.protocol import RobotMessage, parse_command
from conformance.spec import SpecSet, load_specs

SPECS: SpecSet = load_specs()
SECTIONS = {rid: req.section for rid, req in SPECS.requirements.items()}


def frame(data: bytes, terminator: bytes = b"\x00") -> ClientFrame:
    return ClientFrame(0.0, 1, data, terminator)


def requirements(findings: list[object]) -> list[str]:
    return [getattr(f, "requirement", "") for f in findings if type(f).__name__ == "Deviation"]


def test_the_client_stream_splits_on_nul_lf_crlf_and_a_bare_cr() -> None:
    frames = split_client_stream([(1.0, b"A()\x00B()\n"), (2.0, b"C()\r\nD()\rE()")])
    assert [(f.data, f.terminator) for f in frames] == [
        (b"A()", b"\x00"),
        (b"B()", b"\n"),
        (b"C()", b"\r\n"),
        (b"D()", b"\r"),
        (b"E()", b""),
    ]


def test_a_command_ended_by_cr_only_or_never_ended_breaks_the_terminator_rule() -> None:
    assert client_command_terminated(frame(b"GetJointVel()"), SECTIONS) == []
    assert client_command_terminated(frame(b"GetJointVel()", b"\n"), SECTIONS) == []
    assert requirements(client_command_terminated(frame(b"GetJointVel()", b"\r"), SECTIONS)) == [
        "PROTO-TERMINATOR-NUL"
    ]
    assert requirements(client_command_terminated(frame(b"GetJointVel()", b""), SECTIONS)) == [
        "PROTO-TERMINATOR-NUL"
    ]


def conforms(data: bytes) -> list[str]:
    return requirements(client_command_conforms(frame(data), SPECS.commands, SPECS.robot, SECTIONS))


def test_a_documented_command_with_its_arguments_in_range_conforms() -> None:
    assert conforms(b"SetJointVel(50)") == []
    assert conforms(b"MoveJoints(20,-20,-50,45)") == []
    assert conforms(b"ActivateRobot") == []  # no parentheses (errata: the vendor client sends it)


def test_unknown_names_wrong_arity_out_of_range_and_bad_syntax_are_client_deviations() -> None:
    assert conforms(b"NoSuchCommand()") == ["PROTO-UNKNOWN-COMMAND"]
    assert conforms(b"SetJointVel(10,20)") == ["CMD-SetJointVel"]
    assert conforms(b"SetJointVel(101)") == ["CMD-SetJointVel"]
    assert conforms(b"MoveJoints(200,0,0,0)") == ["CMD-MoveJoints"]
    assert conforms(b"GetJointLimits(1") == ["PROTO-COMMAND-SYNTAX"]


def command(when: float, text: str, connection: int = 1) -> TimelineItem:
    return TimelineItem(
        when, connection, "control", "command", command=parse_command(text).command, text=text
    )


def message(when: float, code: int, body: str = "", connection: int = 1) -> TimelineItem:
    return TimelineItem(when, connection, "control", "message", message=RobotMessage(code, body))


def session(*items: TimelineItem) -> list[str]:
    return requirements(client_session_conforms(list(items), SPECS.commands, SPECS.codes, SECTIONS))


def test_a_client_that_activates_before_moving_and_resets_errors_keeps_the_protocol() -> None:
    assert (
        session(
            message(0, 3000, "Connected"),
            command(1, "ActivateRobot()"),
            message(2, 2000, "Motors activated."),
            command(3, "MoveJoints(0,0,0,0)"),
            message(4, 3005, "Error of motion."),
            command(5, "ResetError()"),
            message(6, 2005, "The error was reset."),
            command(7, "MoveJoints(0,0,0,0)"),
        )
        == []
    )


def test_motion_before_activation_and_in_error_mode_are_protocol_misuse() -> None:
    assert session(command(1, "MoveJoints(0,0,0,0)"), message(2, 1005, "not activated")) == ["CMD-MoveJoints"]
    assert session(
        message(0, 2000), message(1, 3005, "Error of motion."), command(2, "MoveJoints(0,0,0,0)")
    ) == ["PROTO-ERROR-MODE-RESET"]


def test_a_second_control_connection_and_commands_after_3001_are_protocol_misuse() -> None:
    found = session(
        TimelineItem(0, 1, "control", "open"),
        TimelineItem(1, 2, "control", "open"),
        message(2, 3001, "Another user is already connected", connection=2),
        command(3, "GetStatusRobot()", connection=2),
    )
    assert found == ["PROTO-CONTROL-SINGLE", "PROTO-CONTROL-SECOND-REFUSED"]
