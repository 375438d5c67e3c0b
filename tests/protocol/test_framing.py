"""Framing (chapter §3): every decoder fed the whole buffer, one byte at a time, and with trailing bytes."""

from __future__ import annotations

from collections.abc import Iterator

import pytest
from hypothesis import given
from hypothesis import strategies as st

from conformance.protocol import CRLF, LF, NUL, Frame, FrameDecoder, FrameEvent, FrameTooLong


def chunkings(data: bytes) -> Iterator[list[bytes]]:
    yield [data]
    yield [data[i : i + 1] for i in range(len(data))]
    yield [data[:3], data[3:]]


def feed_all(decoder: FrameDecoder, chunks: list[bytes]) -> list[FrameEvent]:
    events: list[FrameEvent] = []
    for chunk in chunks:
        events.extend(decoder.feed(chunk))
    return events


@pytest.mark.parametrize("chunking", range(3))
def test_nul_terminated_frames_are_split_whatever_the_chunking(chunking: int) -> None:
    data = b"ActivateRobot\x00GetStatusRobot()\x00"
    chunks = list(chunkings(data))[chunking]
    assert feed_all(FrameDecoder(), chunks) == [Frame(b"ActivateRobot", NUL), Frame(b"GetStatusRobot()", NUL)]


@pytest.mark.parametrize("chunking", range(3))
def test_robot_side_accepts_lf_and_crlf_in_place_of_nul(chunking: int) -> None:
    data = b"A\nB\r\nC\x00"
    chunks = list(chunkings(data))[chunking]
    events = feed_all(FrameDecoder(accept_eol=True), chunks)
    assert events == [Frame(b"A", LF), Frame(b"B", CRLF), Frame(b"C", NUL)]


def test_client_side_does_not_split_on_end_lines() -> None:
    assert FrameDecoder().feed(b"[2000][a\nb]\x00") == [Frame(b"[2000][a\nb]", NUL)]


def test_trailing_bytes_stay_pending_until_their_terminator() -> None:
    decoder = FrameDecoder()
    assert decoder.feed(b"[3000][x]\x00[20") == [Frame(b"[3000][x]", NUL)]
    assert decoder.pending == b"[20"
    assert decoder.feed(b"07][1]\x00") == [Frame(b"[2007][1]", NUL)]
    assert decoder.pending == b""


def test_empty_frame_is_reported_as_an_empty_frame() -> None:
    assert FrameDecoder().feed(b"\x00") == [Frame(b"", NUL)]


@pytest.mark.parametrize("chunking", range(3))
def test_over_long_frame_is_signalled_once_and_skipped_to_the_next_terminator(chunking: int) -> None:
    data = b"x" * 20 + b"\x00ok\x00"
    chunks = list(chunkings(data))[chunking]
    events = feed_all(FrameDecoder(max_length=8), chunks)
    assert len(events) == 2
    assert isinstance(events[0], FrameTooLong)
    assert events[0].length == 9
    assert events[1] == Frame(b"ok", NUL)


def test_frame_of_exactly_the_maximum_length_is_accepted() -> None:
    assert FrameDecoder(max_length=4).feed(b"abcd\x00") == [Frame(b"abcd", NUL)]


def test_a_non_positive_maximum_is_refused() -> None:
    with pytest.raises(ValueError):
        FrameDecoder(max_length=0)


frame_text = st.binary(max_size=30).map(lambda b: b.replace(b"\x00", b"").replace(b"\n", b""))


@given(st.lists(frame_text, max_size=8), st.integers(min_value=1, max_value=7))
def test_any_chunking_of_a_stream_yields_the_same_frames(frames: list[bytes], step: int) -> None:
    stream = b"".join(frame + b"\x00" for frame in frames)
    whole = FrameDecoder(accept_eol=True).feed(stream)
    decoder = FrameDecoder(accept_eol=True)
    pieces = [stream[i : i + step] for i in range(0, len(stream), step)]
    assert feed_all(decoder, pieces) == whole
    assert [event.data for event in whole if isinstance(event, Frame)] == frames
