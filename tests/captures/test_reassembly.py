"""TCP stream reassembly from (time, src, dst, seq, flags, payload) segments: conformance.capture."""

from __future__ import annotations

from conformance.capture import Segment, reassemble, transcript_of
from conformance.capture._reassembly import ACK, FIN, PSH, RST, SYN

CLIENT = ("127.0.0.1", 40000)
SERVER = ("127.0.0.1", 10000)


def handshake(
    t: float = 0.0, client: tuple[str, int] = CLIENT, isn: int = 100, server_isn: int = 900
) -> list[Segment]:
    return [
        Segment(t, client, SERVER, isn, SYN),
        Segment(t, SERVER, client, server_isn, SYN | ACK),
        Segment(t, client, SERVER, isn + 1, ACK),
    ]


def data(
    t: float, seq: int, payload: bytes, from_client: bool = False, client: tuple[str, int] = CLIENT
) -> Segment:
    src, dst = (client, SERVER) if from_client else (SERVER, client)
    return Segment(t, src, dst, seq, PSH | ACK, payload)


def test_a_stream_is_the_bytes_in_sequence_order() -> None:
    segments = [*handshake(), data(1, 901, b"[3000][hi]\x00"), data(2, 101, b"Get()\x00", from_client=True)]
    (connection,) = reassemble(segments, [10000])
    assert connection.data(from_client=False) == b"[3000][hi]\x00"
    assert connection.data(from_client=True) == b"Get()\x00"
    assert connection.saw_handshake and not connection.mid_stream


def test_retransmitted_bytes_are_kept_once() -> None:
    segments = [
        *handshake(),
        data(1, 901, b"[3000][hi]\x00"),
        data(2, 901, b"[3000][hi]\x00"),
        data(3, 907, b"[hi]\x00[2007][0]\x00"),
    ]
    (connection,) = reassemble(segments, [10000])
    assert connection.data(from_client=False) == b"[3000][hi]\x00[2007][0]\x00"
    assert connection.retransmitted_bytes == 11 + 5


def test_out_of_order_segments_wait_for_the_bytes_before_them() -> None:
    segments = [*handshake(), data(1, 906, b"[b]\x00"), data(2, 901, b"[a]\x00"), data(3, 910, b"[c]\x00")]
    (connection,) = reassemble(segments, [10000])
    assert connection.data(from_client=False) == b"[a]\x00[b]\x00[c]\x00"


def test_a_capture_that_starts_mid_stream_starts_at_the_first_segment_seen() -> None:
    segments = [data(1, 5000, b"ll]\x00[2007][1]\x00"), data(2, 5016, b"[2230][9]\x00")]
    (connection,) = reassemble(segments, [10000])
    assert connection.mid_stream
    assert connection.data(from_client=False) == b"ll]\x00[2007][1]\x00[2230][9]\x00"


def test_two_connections_in_sequence_on_the_same_ports_are_two_connections() -> None:
    first = [
        *handshake(0),
        data(1, 901, b"[3000][a]\x00"),
        Segment(2, CLIENT, SERVER, 101, FIN | ACK),
        Segment(2, SERVER, CLIENT, 911, FIN | ACK),
        Segment(2, CLIENT, SERVER, 102, ACK),
    ]
    second = [*handshake(3, isn=7000, server_isn=8000), data(4, 8001, b"[3000][b]\x00")]
    connections = reassemble(first + second, [10000])
    assert [c.data(from_client=False) for c in connections] == [b"[3000][a]\x00", b"[3000][b]\x00"]
    assert connections[0].ended == "close"
    assert connections[1].ended is None


def test_fin_from_the_server_and_rst_end_a_connection() -> None:
    by_server = [*handshake(), data(1, 901, b"[3001][busy]\x00"), Segment(2, SERVER, CLIENT, 914, FIN | ACK)]
    reset = [*handshake(3, client=("127.0.0.1", 40001)), Segment(4, SERVER, ("127.0.0.1", 40001), 901, RST)]
    first, second = reassemble(by_server + reset, [10000])
    assert first.ended == "eof"
    assert second.ended == "reset"
    kinds = [e.direction for e in transcript_of([first, second], {10000: "control"})]
    assert kinds == ["open", "rx", "eof", "open", "reset"]


def test_a_fin_waits_for_the_data_before_it() -> None:
    segments = [*handshake(), Segment(2, SERVER, CLIENT, 905, FIN | ACK), data(1, 901, b"[a]\x00")]
    (connection,) = reassemble(segments, [10000])
    assert connection.data(from_client=False) == b"[a]\x00"
    assert connection.ended == "eof"


def test_bytes_the_capture_lost_leave_a_gap_and_the_rest_is_kept() -> None:
    segments = [*handshake(), data(1, 901, b"[a]\x00"), data(2, 920, b"[c]\x00")]
    (connection,) = reassemble(segments, [10000])
    assert connection.data(from_client=False) == b"[a]\x00[c]\x00"
    assert connection.lost_bytes == 15
    assert [e.gap_before for e in connection.events if e.kind == "rx"] == [False, True]


def test_sequence_numbers_wrap_around() -> None:
    isn = (1 << 32) - 3
    segments = [*handshake(server_isn=isn), data(1, isn + 1, b"[a]"), data(2, 1, b"\x00[b]\x00")]
    (connection,) = reassemble(segments, [10000])
    assert connection.data(from_client=False) == b"[a]\x00[b]\x00"


def test_segments_of_other_ports_are_ignored() -> None:
    other = Segment(0, ("127.0.0.1", 5000), ("127.0.0.1", 6000), 1, PSH | ACK, b"x")
    assert reassemble([other], [10000, 10001]) == []
