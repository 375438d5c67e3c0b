"""The fast codec against the reference one (tests/protocol/reference_codec.py, the codec before the
rewrite): the same events, issues, values and pending bytes for random and adversarial input, cut at
random chunk boundaries."""

from __future__ import annotations

import itertools
from typing import Any

from hypothesis import given, settings
from hypothesis import strategies as st
from protocol import reference_codec as ref

from conformance.protocol import (
    NEED_DATA,
    ClientConnection,
    FieldType,
    FrameDecoder,
    PayloadSpec,
    RobotConnection,
    decode_payload,
    parse_message,
    split_fields,
)

#: Pieces a stream is made of: terminators, brackets, digits, blanks, NUL/CR/LF, non-ASCII and control
#: bytes, well-formed messages and long runs that pass small maxima.
ATOMS = st.one_of(
    st.sampled_from(
        [
            b"\x00",
            b"\n",
            b"\r",
            b"\r\n",
            b"[",
            b"]",
            b"][",
            b",",
            b" ",
            b"\t",
            b"\xe9",
            b"\x7f",
            b"\x01",
            b"[2007][",
            b"[20",
            b"0",
            b"9",
            b"1.5",
            b"-",
            b".",
            b"{",
            b'"',
            b"(",
            b")",
            b"Move",
            b"*",
        ]
    ),
    st.binary(max_size=12),
    st.builds(
        lambda code, body: f"[{code:04d}][{body}]\x00".encode(), st.integers(0, 9999), st.text(max_size=8)
    ),
    st.integers(1, 40).map(lambda n: b"x" * n),
)
streams = st.lists(ATOMS, max_size=30).map(b"".join)


def cut(data: bytes, points: list[int]) -> list[bytes]:
    bounds = sorted({0, len(data), *(p % (len(data) + 1) for p in points)})
    return [data[a:b] for a, b in itertools.pairwise(bounds)] or [data]


chunkings = st.lists(st.integers(0, 10_000), max_size=12)
maxima = st.one_of(st.none(), st.integers(1, 24))


@settings(max_examples=400)
@given(streams, chunkings, maxima, st.booleans())
def test_frame_decoder_matches_the_reference(
    data: bytes, points: list[int], limit: int | None, eol: bool
) -> None:
    new, old = FrameDecoder(limit, eol), ref.FrameDecoder(limit, eol)
    for chunk in cut(data, points):
        assert new.feed(chunk) == old.feed(chunk)
        assert (new.pending, new.discarding) == (old.pending, old.discarding)


def drain(connection: Any) -> list[object]:
    events = []
    while (event := connection.next_event()) is not NEED_DATA:
        events.append(event)
    return events


@settings(max_examples=400)
@given(streams, chunkings, maxima)
def test_client_connection_matches_the_reference(data: bytes, points: list[int], limit: int | None) -> None:
    new, old = ClientConnection(limit), ref.ClientConnection(limit)
    for chunk in [*cut(data, points), b""]:
        new.receive_data(chunk)
        old.receive_data(chunk)
        assert drain(new) == drain(old)


@settings(max_examples=300)
@given(streams, chunkings, maxima, st.booleans())
def test_robot_connection_matches_the_reference(
    data: bytes, points: list[int], limit: int | None, eol: bool
) -> None:
    new, old = RobotConnection(limit, eol), ref.RobotConnection(limit, eol)
    for chunk in [*cut(data, points), b""]:
        new.receive_data(chunk)
        old.receive_data(chunk)
        assert drain(new) == drain(old)


frames = st.one_of(streams, st.binary(max_size=40)).map(lambda b: b.replace(b"\x00", b""))


@settings(max_examples=500)
@given(frames)
def test_parse_message_matches_the_reference(frame: bytes) -> None:
    assert parse_message(frame) == ref.parse_message(frame)


#: Body text: numbers in every form (signs, exponents, many decimals, huge, leading dots), blanks,
#: empty fields, brackets, quotes, non-ASCII digits and the replacement character.
TOKENS = st.one_of(
    st.sampled_from(
        [
            "0",
            "1",
            "-1",
            "+2",
            "-0",
            "2.5",
            "-0.000000",
            "1.",
            ".5",
            "+.5",
            "1e5",
            "1E-3",
            "inf",
            "nan",
            "*",
            "1.1234567891",
            "1.123456789",
            "9" * 400,
            "1" * 301,
            "",
            " ",
            " 1",
            "1 ",
            "a b",
            "[1,2]",
            '"a,b"',
            "{",
            "}",
            "]",
            "\\",
            "\u0661",
            "\ufffd",
            "\t",
            "\x1f",
            "x",
            "On",
            "0.0000",
            "123456789012345",
        ]
    ),
    st.text(max_size=6),
    st.floats(allow_nan=False, allow_infinity=False).map(lambda f: f"{f:.6f}"),
    st.integers(-(10**12), 10**12).map(str),
)
bodies = st.lists(TOKENS, max_size=9).map(",".join)
kinds = st.sampled_from(list(FieldType))


@st.composite
def payload_specs(draw: st.DrawFn) -> PayloadSpec:
    if draw(st.integers(0, 9)) == 0:
        return PayloadSpec.descriptive("Text.")
    types = tuple(draw(st.lists(kinds, max_size=6)))
    fields = tuple(draw(st.sampled_from(["t", "a", "b[0]", "c"])) + str(i) for i in range(len(types)))
    values = {
        name: tuple(draw(st.lists(st.integers(-2, 3), max_size=3)))
        for name in fields
        if draw(st.integers(0, 2)) == 0
    }
    return PayloadSpec(fields, types, draw(st.booleans()), draw(st.integers(0, 3)), values=values)


@settings(max_examples=800)
@given(bodies, payload_specs())
def test_decode_payload_matches_the_reference(body: str, spec: PayloadSpec) -> None:
    assert decode_payload(body, spec) == ref.decode_payload(body, spec)


MONITORING = PayloadSpec(("t", "x", "y", "z", "g"), (FieldType.TIMESTAMP, *[FieldType.FLOAT] * 4))


@st.composite
def nearly_valid_bodies(draw: st.DrawFn) -> str:
    """A good monitoring body ``t,x,y,z,g`` with one field (or none) replaced by an adversarial token."""
    fields = [str(draw(st.integers(0, 10**12))), *(f"{draw(st.floats(-1e4, 1e4)):.6f}" for _ in range(4))]
    index = draw(st.integers(0, 5))
    if index < 5:
        decimals = draw(st.integers(0, 12))
        fields[index] = draw(st.one_of(TOKENS, st.floats(-1e4, 1e4).map(lambda f: f"{f:.{decimals}f}")))
    return ",".join(fields)


@settings(max_examples=500)
@given(st.one_of(bodies, nearly_valid_bodies()))
def test_decode_payload_of_a_monitoring_shape_matches_the_reference(body: str) -> None:
    assert decode_payload(body, MONITORING) == ref.decode_payload(body, MONITORING)


@settings(max_examples=300)
@given(bodies)
def test_split_fields_matches_the_reference(body: str) -> None:
    assert split_fields(body) == ref.split_fields(body)
