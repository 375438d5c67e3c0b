"""TCP stream reassembly from captured segments: pure, no capture library (architecture.md).

A capture is a list of segments ``(time, src, dst, seq, flags, payload)``; this module rebuilds, per TCP
connection to a server port of interest, the byte stream each side sent, in sequence-number order:
retransmitted bytes are kept once, out-of-order segments wait for the bytes before them, a capture that
starts after the handshake starts at the first segment seen, and the same address pair reused by a new
connection (a new SYN after FIN or RST) is a new connection. What comes out is the same shape the suite
records live (``conformance.transcript.TranscriptEntry``), so the offline verdicts are the live ones.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field

from conformance.transcript import TranscriptEntry

FIN = 0x01
SYN = 0x02
RST = 0x04
PSH = 0x08
ACK = 0x10
_MOD = 1 << 32
_HALF = 1 << 31

Endpoint = tuple[str, int]


@dataclass(frozen=True)
class Segment:
    """One captured TCP segment (addresses as text, so IPv4 and IPv6 look alike)."""

    time: float
    src: Endpoint
    dst: Endpoint
    seq: int
    flags: int
    payload: bytes = b""


@dataclass
class _Direction:
    """One side's byte stream: the next expected sequence number and the segments that came early."""

    next_seq: int | None = None
    early: dict[int, tuple[float, bytes]] = field(default_factory=dict)
    fin_seq: int | None = None
    finished: bool = False
    retransmitted: int = 0  # bytes seen twice
    lost: int = 0  # bytes the capture never had (a gap before later data)

    def offset(self, seq: int) -> int:
        """``seq`` relative to the next expected byte, unwrapped (negative: already delivered)."""
        assert self.next_seq is not None
        diff = (seq - self.next_seq) % _MOD
        return diff - _MOD if diff >= _HALF else diff


@dataclass(frozen=True)
class StreamEvent:
    """Something one connection did: data from a side, or how it opened or ended."""

    time: float
    kind: str  # tx (client→server) | rx | open | close (client FIN) | eof (server FIN) | reset
    data: bytes = b""
    gap_before: bool = False  # bytes before this data were not captured


@dataclass
class TcpConnection:
    """One TCP connection to a watched server port, as the capture saw it."""

    index: int
    client: Endpoint
    server: Endpoint
    first_time: float
    saw_handshake: bool
    events: list[StreamEvent] = field(default_factory=list)
    ended: str | None = None  # close | eof | reset, whichever came first
    last_time: float = 0.0
    sides: dict[bool, _Direction] = field(default_factory=lambda: {True: _Direction(), False: _Direction()})

    @property
    def mid_stream(self) -> bool:
        """The capture began after this connection's handshake."""
        return not self.saw_handshake

    @property
    def lost_bytes(self) -> int:
        return self.sides[True].lost + self.sides[False].lost

    @property
    def retransmitted_bytes(self) -> int:
        return self.sides[True].retransmitted + self.sides[False].retransmitted

    def data(self, from_client: bool) -> bytes:
        kind = "tx" if from_client else "rx"
        return b"".join(event.data for event in self.events if event.kind == kind)


class Reassembler:
    """Feed segments in capture order with :meth:`add`; :meth:`finish` returns the connections."""

    def __init__(self, server_ports: Iterable[int]) -> None:
        self.server_ports = frozenset(server_ports)
        self.connections: list[TcpConnection] = []
        self._live: dict[tuple[Endpoint, Endpoint], TcpConnection] = {}
        self._ended: dict[tuple[Endpoint, Endpoint], TcpConnection] = {}
        self.ignored = 0  # segments to or from no watched port

    def add(self, segment: Segment) -> None:
        if segment.dst[1] in self.server_ports:
            client, server, from_client = segment.src, segment.dst, True
        elif segment.src[1] in self.server_ports:
            client, server, from_client = segment.dst, segment.src, False
        else:
            self.ignored += 1
            return
        key = (client, server)
        connection = self._live.get(key)
        syn = bool(segment.flags & SYN)
        if connection is not None and syn and from_client and not segment.flags & ACK:
            side = connection.sides[True]
            # A new SYN from the client: a retransmitted one (same ISN) or a new connection on the same
            # address pair (after FIN or RST, or the old one was never seen to end).
            if side.next_seq is None or (segment.seq + 1) % _MOD != side.next_seq or connection.ended:
                self._end(connection)
                connection = None
        if connection is None:
            if not syn and key in self._ended:
                # A late retransmission or the last ACK of a connection that has ended.
                self._ended[key].sides[from_client].retransmitted += len(segment.payload)
                return
            if not syn and not segment.payload:
                return  # an ACK or a reset of a connection whose data the capture has not seen
            connection = TcpConnection(
                len(self.connections), client, server, segment.time, saw_handshake=syn and from_client
            )
            self.connections.append(connection)
            self._live[key] = connection
            if connection.saw_handshake:
                connection.events.append(StreamEvent(segment.time, "open"))
        connection.last_time = segment.time
        self._segment(connection, segment, from_client)

    def _segment(self, connection: TcpConnection, segment: Segment, from_client: bool) -> None:
        side = connection.sides[from_client]
        if segment.flags & RST:
            if connection.ended is None:
                connection.ended = "reset"
            connection.events.append(StreamEvent(segment.time, "reset"))
            connection.sides[True].finished = connection.sides[False].finished = True
            self._end(connection)
            return
        if side.finished:
            side.retransmitted += len(segment.payload)
            return
        seq = segment.seq
        if segment.flags & SYN:
            if side.next_seq is None:
                side.next_seq = (seq + 1) % _MOD
            seq = (seq + 1) % _MOD  # a SYN occupies one sequence number; data on it follows
        if side.next_seq is None:
            # The capture starts mid-stream: this side's stream starts at the first segment seen.
            side.next_seq = seq
        if segment.flags & FIN:
            side.fin_seq = (seq + len(segment.payload)) % _MOD
        if segment.payload:
            offset = side.offset(seq)
            if offset > 0:
                previous = side.early.get(seq)
                if previous is None or len(previous[1]) < len(segment.payload):
                    side.early[seq] = (segment.time, segment.payload)
            else:
                self._deliver(connection, side, from_client, segment.time, seq, segment.payload)
        self._drain(connection, side, from_client)

    def _deliver(
        self,
        connection: TcpConnection,
        side: _Direction,
        from_client: bool,
        when: float,
        seq: int,
        payload: bytes,
        gap: bool = False,
    ) -> None:
        offset = side.offset(seq)
        if offset < 0:
            already = min(-offset, len(payload))
            side.retransmitted += already
            payload = payload[already:]
        if not payload:
            return
        connection.events.append(StreamEvent(when, "tx" if from_client else "rx", payload, gap))
        assert side.next_seq is not None
        side.next_seq = (side.next_seq + len(payload)) % _MOD

    def _drain(self, connection: TcpConnection, side: _Direction, from_client: bool) -> None:
        while side.early:
            ready = [seq for seq in side.early if side.offset(seq) <= 0]
            if not ready:
                break
            for seq in ready:
                when, payload = side.early.pop(seq)
                self._deliver(connection, side, from_client, when, seq, payload)
        if side.fin_seq is not None and side.next_seq == side.fin_seq and not side.early:
            self._finish_side(connection, side, from_client)

    def _finish_side(self, connection: TcpConnection, side: _Direction, from_client: bool) -> None:
        if side.finished:
            return
        side.finished = True
        kind = "close" if from_client else "eof"
        if connection.ended is None:
            connection.ended = kind
        connection.events.append(StreamEvent(connection.last_time, kind))
        if connection.sides[not from_client].finished:
            self._end(connection)

    def _end(self, connection: TcpConnection) -> None:
        """Flush what waits behind a gap (the capture lost those bytes) and forget the address pair."""
        for from_client in (True, False):
            side = connection.sides[from_client]
            while side.early:
                seq = min(side.early, key=side.offset)
                when, payload = side.early.pop(seq)
                lost = side.offset(seq)
                if lost > 0:
                    side.lost += lost
                    assert side.next_seq is not None
                    side.next_seq = seq
                self._deliver(connection, side, from_client, when, seq, payload, gap=lost > 0)
            if side.fin_seq is not None and not side.finished:
                self._finish_side(connection, side, from_client)
        key = (connection.client, connection.server)
        if self._live.get(key) is connection:
            del self._live[key]
        self._ended[key] = connection

    def finish(self) -> list[TcpConnection]:
        for connection in list(self._live.values()):
            self._end(connection)
        return self.connections


def reassemble(segments: Iterable[Segment], server_ports: Iterable[int]) -> list[TcpConnection]:
    """The TCP connections to ``server_ports`` in ``segments`` (capture order), each with its streams."""
    reassembler = Reassembler(server_ports)
    for segment in segments:
        reassembler.add(segment)
    return reassembler.finish()


def transcript_of(
    connections: Iterable[TcpConnection], channels: Mapping[int, str], gaps: set[int] | None = None
) -> list[TranscriptEntry]:
    """The connections as one transcript, in time order (``channels``: server port → channel name).

    ``gaps``, when given, receives the ``id()`` of every entry whose data follows bytes the capture lost.
    """
    entries: list[TranscriptEntry] = []
    marked: list[TranscriptEntry] = []
    for connection in connections:
        channel = channels.get(connection.server[1], str(connection.server[1]))
        for event in connection.events:
            entries.append(
                TranscriptEntry(
                    event.time,
                    channel,
                    event.kind,
                    event.data,
                    connection.server[1],
                    connection.index + 1,
                    connection.client[1],
                )
            )
            if event.gap_before:
                marked.append(entries[-1])
    if gaps is not None:
        gaps.update(id(entry) for entry in marked)
    entries.sort(key=lambda entry: entry.time)  # stable: one connection's order is kept
    return entries
