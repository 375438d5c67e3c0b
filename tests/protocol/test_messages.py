"""Robot messages ``[dddd][body]`` and typed payloads (chapter §3.2, §3.2.3)."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from conformance.protocol import (
    ClientConnection,
    FieldType,
    IssueRule,
    MalformedMessage,
    MessageReceived,
    PayloadSpec,
    RobotMessage,
    decode_payload,
    encode_message,
    format_number,
    parse_message,
)
from conformance.protocol._connection import NEED_DATA, ClientEvent, EndOfStream

JOINTS = PayloadSpec(
    ("t", "theta1", "theta2", "d3", "theta4"),
    (FieldType.TIMESTAMP, FieldType.FLOAT, FieldType.FLOAT, FieldType.FLOAT, FieldType.FLOAT),
)


def rules(issues: tuple[object, ...]) -> set[IssueRule]:
    return {issue.rule for issue in issues}  # type: ignore[attr-defined]


def test_a_well_formed_message_parses_without_issues() -> None:
    parsed = parse_message(b"[2007][1,1,0,0,0,1,0]")
    assert parsed.message == RobotMessage(2007, "1,1,0,0,0,1,0")
    assert parsed.issues == ()


def test_an_empty_body_is_a_message() -> None:
    assert parse_message(b"[3012][]").message == RobotMessage(3012, "")


@pytest.mark.parametrize(
    ("frame", "rule"),
    [
        (b"2007][1]", IssueRule.MISSING_BRACKETS),
        (b"[2007", IssueRule.MISSING_BRACKETS),
        (b"[2007]1,1", IssueRule.MISSING_BRACKETS),
        (b"[207][x]", IssueRule.CODE_NOT_FOUR_DIGITS),
        (b"[20070][x]", IssueRule.CODE_NOT_FOUR_DIGITS),
        (b"[20a7][x]", IssueRule.CODE_NOT_FOUR_DIGITS),
        (b"[2166] [Workspace limits set successfully.]", IssueRule.BLANK_BETWEEN_BRACKETS),
        (b"[2000][Motors activated.]junk", IssueRule.TRAILING_BYTES),
        (b"[2000][Motors \xe9]", IssueRule.NOT_ASCII),
        (b"[2000][a\nb]", IssueRule.CONTROL_CHARACTER),
    ],
)
def test_each_departure_from_the_message_grammar_names_its_rule(frame: bytes, rule: IssueRule) -> None:
    assert rule in rules(parse_message(frame).issues)


def test_the_body_runs_to_the_last_bracket_like_the_vendor_client_reads_it() -> None:
    assert parse_message(b"[2551][v,[1,2],0]").message == RobotMessage(2551, "v,[1,2],0")


def test_payload_values_decode_to_their_types() -> None:
    decoded = decode_payload("58675156984,0.0000,-20.5,-50,45", JOINTS)
    assert decoded.values == (58675156984, 0.0, -20.5, -50.0, 45.0)
    assert decoded.issues == ()
    assert decoded.as_dict(JOINTS)["d3"] == -50.0


@pytest.mark.parametrize(
    ("body", "rule"),
    [
        ("1,2,3,4", IssueRule.FIELD_COUNT),
        ("1,2,3,4,5,6", IssueRule.FIELD_COUNT),
        ("1,2, 3,4,5", IssueRule.BLANK_IN_PAYLOAD),
        ("1,2.1234567891,3,4,5", IssueRule.TOO_MANY_DECIMALS),
        ("1,x,3,4,5", IssueRule.NOT_A_NUMBER),
        ("-1,2,3,4,5", IssueRule.NOT_A_TIMESTAMP),
        ("1.5,2,3,4,5", IssueRule.NOT_A_TIMESTAMP),
        ("1,2,,4,5", IssueRule.EMPTY_FIELD),
    ],
)
def test_each_departure_from_the_payload_grammar_names_its_rule(body: str, rule: IssueRule) -> None:
    assert rule in rules(decode_payload(body, JOINTS).issues)


def test_nine_decimals_are_allowed() -> None:
    assert decode_payload("1,2.123456789,3,4,5", JOINTS).issues == ()


def test_integer_fields_refuse_decimals_and_enumerated_values_are_checked() -> None:
    spec = PayloadSpec(("state",), (FieldType.INT,), values={"state": (0, 1, 2)})
    assert rules(decode_payload("1.0", spec).issues) == {IssueRule.NOT_AN_INTEGER}
    assert rules(decode_payload("3", spec).issues) == {IssueRule.VALUE_NOT_ALLOWED}
    assert decode_payload("2", spec).values == (2,)


@pytest.mark.parametrize(
    ("body", "value", "allowed"),
    [
        ("+01", 1, True),
        ("-0", 0, True),
        ("002", 2, True),
        ("-1", -1, False),
        ("-02", -2, False),
        ("+3", 3, False),
    ],
)
def test_an_enumerated_value_is_judged_by_its_integer_whatever_its_sign_and_leading_zeros(
    body: str, value: int, allowed: bool
) -> None:
    spec = PayloadSpec(("state",), (FieldType.INT,), values={"state": (0, 1, 2)})
    decoded = decode_payload(body, spec)
    assert decoded.values == (value,)
    assert rules(decoded.issues) == (set() if allowed else {IssueRule.VALUE_NOT_ALLOWED})


def test_a_repeated_group_below_its_minimum_count_is_a_field_count_issue() -> None:
    spec = PayloadSpec(("code",), (FieldType.INT,), repeat=True, min_count=2)
    assert rules(decode_payload("2200", spec).issues) == {IssueRule.FIELD_COUNT}
    assert decode_payload("2200,2201", spec).values == (2200, 2201)


def test_repeated_fields_accept_any_multiple_including_none() -> None:
    spec = PayloadSpec(("code",), (FieldType.INT,), repeat=True)
    assert decode_payload("", spec).values == ()
    assert decode_payload("2200,2201", spec).values == (2200, 2201)
    at_least_one = PayloadSpec(("drive",), (FieldType.INT,), repeat=True, min_count=1)
    assert rules(decode_payload("", at_least_one).issues) == {IssueRule.FIELD_COUNT}


def test_conf_fields_accept_the_automatic_star() -> None:
    spec = PayloadSpec(("ce",), (FieldType.CONF,))
    assert decode_payload("*", spec).values == ("*",)
    assert decode_payload("-1", spec).values == (-1,)


def test_a_trailing_text_field_keeps_its_commas() -> None:
    spec = PayloadSpec(("n", "message"), (FieldType.INT, FieldType.TEXT))
    assert decode_payload("3,a, b,c", spec).values == (3, "a, b,c")


def test_json_fields_keep_the_commas_of_arrays() -> None:
    spec = PayloadSpec(("name", "value", "cyclicId"), (FieldType.STRING, FieldType.JSON, FieldType.INT))
    assert decode_payload('v,[1,2,"a,b"],0', spec).values == ("v", '[1,2,"a,b"]', 0)


def test_descriptive_payloads_accept_any_text() -> None:
    spec = PayloadSpec.descriptive("Motors activated.")
    assert decode_payload("Motors are now activated", spec).issues == ()


def test_format_number_never_prints_more_than_nine_decimals() -> None:
    assert format_number(1.0, 4) == "1.0000"
    assert format_number(-0.0, 4) == "0.0000"
    assert format_number(-0.00001, 4) == "0.0000"
    assert format_number(7) == "7"
    assert format_number(True) == "1"
    with pytest.raises(ValueError):
        format_number(1.0, 10)
    with pytest.raises(ValueError):
        format_number(float("nan"))


def drain(connection: ClientConnection) -> list[ClientEvent]:
    events: list[ClientEvent] = []
    while (event := connection.next_event()) is not NEED_DATA:
        assert not isinstance(event, type(NEED_DATA))
        events.append(event)
    return events


STREAM = b"[3000][Connected to MCS500 R1 v11.1.4]\x00[2007][1,1,0,0,0,1,0]\x00junk\x00[2230][58675156984]\x00"


def test_events_hands_out_every_pending_event_in_the_order_next_event_would() -> None:
    one, other = ClientConnection(), ClientConnection()
    for connection in (one, other):
        connection.receive_data(STREAM)
    assert one.events() == drain(other)
    assert one.events() == [] and one.next_event() is NEED_DATA


@pytest.mark.parametrize("step", [len(STREAM), 1, 5])
def test_client_connection_yields_the_same_events_for_every_chunking(step: int) -> None:
    connection = ClientConnection()
    for index in range(0, len(STREAM), step):
        connection.receive_data(STREAM[index : index + step])
    connection.receive_data(b"[2000][trailing")
    connection.receive_data(b"")
    events = drain(connection)
    assert [type(event) for event in events] == [
        MessageReceived,
        MessageReceived,
        MalformedMessage,
        MessageReceived,
        EndOfStream,
    ]
    assert isinstance(events[1], MessageReceived) and events[1].message.code == 2007
    assert isinstance(events[-1], EndOfStream) and events[-1].unterminated == b"[2000][trailing"


def test_client_connection_reports_an_over_long_message() -> None:
    connection = ClientConnection(max_frame_length=10)
    connection.receive_data(b"[2000][" + b"x" * 20 + b"]\x00")
    events = drain(connection)
    assert isinstance(events[0], MalformedMessage)
    assert rules(events[0].issues) == {IssueRule.FRAME_TOO_LONG}


bodies = st.text(alphabet=st.characters(min_codepoint=0x20, max_codepoint=0x7E, exclude_characters="[]"))


@given(st.integers(min_value=0, max_value=9999), bodies)
def test_encoding_then_parsing_a_message_is_the_identity(code: int, body: str) -> None:
    frame = encode_message(code, body)
    assert frame.endswith(b"\x00")
    parsed = parse_message(frame[:-1])
    assert parsed.message == RobotMessage(code, body)
    assert parsed.issues == ()


finite = st.floats(allow_nan=False, allow_infinity=False, min_value=-1e6, max_value=1e6)


@given(st.integers(min_value=0, max_value=2**63), st.lists(finite, min_size=4, max_size=4), st.integers(0, 9))
def test_formatted_values_decode_back_within_their_precision(
    timestamp: int, joints: list[float], decimals: int
) -> None:
    body = ",".join([str(timestamp), *(format_number(value, decimals) for value in joints)])
    decoded = decode_payload(body, JOINTS)
    assert decoded.issues == ()
    assert decoded.values[0] == timestamp
    for value, back in zip(joints, decoded.values[1:], strict=True):
        assert isinstance(back, float)
        assert abs(back - value) <= 0.5 * 10**-decimals + 1e-9 * max(1.0, abs(value))


def test_client_connection_bounds_a_frame_without_nul_by_default() -> None:
    connection = ClientConnection()
    connection.receive_data(b"[2000][" + b"x" * 70_000)
    events = drain(connection)
    assert len(events) == 1 and isinstance(events[0], MalformedMessage)
    assert rules(events[0].issues) == {IssueRule.FRAME_TOO_LONG}
    connection.receive_data(b"]\x00[2007][1]\x00")
    (after,) = drain(connection)
    assert isinstance(after, MessageReceived) and after.message.code == 2007
