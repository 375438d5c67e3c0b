"""capture.pcap from the transcript: every byte of every connection, both directions, for Wireshark.

The suite talks through ordinary sockets, so there are no packets to capture; the transcript is turned
into synthetic Ethernet/IPv4/TCP packets on 127.0.0.1 instead: a three-way handshake when a connection
opens, one PSH/ACK segment per chunk of data with the sequence and acknowledgement numbers a real stack
would use, FIN on close and RST on reset, so Wireshark's "Follow TCP stream" reassembles each stream.
scapy is imported here only, and only when a capture is written (architecture.md).
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from conformance.transcript import TranscriptEntry

HOST = "127.0.0.1"
CLIENT_MAC = "02:00:00:00:00:01"
SERVER_MAC = "02:00:00:00:00:02"
#: Largest payload per synthetic segment (loopback MTU is 64 KiB; stay well inside an IPv4 datagram).
SEGMENT = 16384
_SEQ_MOD = 1 << 32


@dataclass
class _Stream:
    """One TCP connection being replayed: the ports and the next sequence number of each side."""

    client_port: int
    server_port: int
    client_seq: int
    server_seq: int
    open: bool = False
    finished: bool = False


class CaptureWriter:
    """Builds the packets of a transcript; :meth:`write` saves them as a classic pcap (Ethernet)."""

    def __init__(self) -> None:
        from scapy.layers.inet import IP, TCP
        from scapy.layers.l2 import Ether
        from scapy.packet import Raw

        self._ether, self._ip, self._tcp, self._raw = Ether, IP, TCP, Raw
        self.packets: list[Any] = []
        self._streams: dict[int, _Stream] = {}

    def _packet(
        self, stream: _Stream, from_client: bool, flags: str, when: float, payload: bytes = b""
    ) -> None:
        if from_client:
            mac_src, mac_dst = CLIENT_MAC, SERVER_MAC
            sport, dport = stream.client_port, stream.server_port
            seq, ack = stream.client_seq, stream.server_seq
        else:
            mac_src, mac_dst = SERVER_MAC, CLIENT_MAC
            sport, dport = stream.server_port, stream.client_port
            seq, ack = stream.server_seq, stream.client_seq
        tcp = self._tcp(sport=sport, dport=dport, flags=flags, seq=seq % _SEQ_MOD, window=65535)
        if "A" in flags:
            tcp.ack = ack % _SEQ_MOD
        packet = self._ether(src=mac_src, dst=mac_dst) / self._ip(src=HOST, dst=HOST) / tcp
        if payload:
            packet = packet / self._raw(load=payload)
        packet.time = when
        self.packets.append(packet)

    def _stream(self, entry: TranscriptEntry) -> _Stream:
        stream = self._streams.get(entry.connection)
        if stream is None:
            client_isn = (entry.connection * 0x01000193) % _SEQ_MOD
            stream = _Stream(
                client_port=entry.local_port or 40000 + entry.connection % 20000,
                server_port=entry.port,
                client_seq=client_isn,
                server_seq=(client_isn + 0x00800000) % _SEQ_MOD,
            )
            self._streams[entry.connection] = stream
        if not stream.open and not stream.finished:
            self._handshake(stream, entry.time)
        return stream

    def _handshake(self, stream: _Stream, when: float) -> None:
        self._packet(stream, True, "S", when)
        stream.client_seq += 1
        self._packet(stream, False, "SA", when)
        stream.server_seq += 1
        self._packet(stream, True, "A", when)
        stream.open = True

    def add(self, entry: TranscriptEntry) -> None:
        stream = self._stream(entry)
        if stream.finished:
            return
        if entry.direction in ("tx", "rx"):
            from_client = entry.direction == "tx"
            for start in range(0, len(entry.data), SEGMENT):
                chunk = entry.data[start : start + SEGMENT]
                self._packet(stream, from_client, "PA", entry.time, chunk)
                if from_client:
                    stream.client_seq += len(chunk)
                else:
                    stream.server_seq += len(chunk)
        elif entry.direction in ("close", "eof"):
            from_client = entry.direction == "close"
            self._packet(stream, from_client, "FA", entry.time)
            if from_client:
                stream.client_seq += 1
            else:
                stream.server_seq += 1
            self._packet(stream, not from_client, "FA", entry.time)
            if from_client:
                stream.server_seq += 1
            else:
                stream.client_seq += 1
            self._packet(stream, from_client, "A", entry.time)
            stream.finished = True
        elif entry.direction == "reset":
            self._packet(stream, False, "R", entry.time)
            stream.finished = True

    def write(self, path: Path) -> None:
        from scapy.utils import PcapWriter

        path.parent.mkdir(parents=True, exist_ok=True)
        handle, temporary = tempfile.mkstemp(prefix=f".{path.name}.", dir=path.parent)
        os.close(handle)
        try:
            writer = PcapWriter(temporary, linktype=1, sync=False)
            try:
                if self.packets:
                    writer.write(self.packets)
                else:
                    writer.write_header(None)
            finally:
                writer.close()
            os.replace(temporary, path)
        except BaseException:
            Path(temporary).unlink(missing_ok=True)
            raise


def write_pcap(entries: Iterable[TranscriptEntry], path: Path) -> int:
    """Write ``entries`` as capture.pcap; return the number of packets."""
    writer = CaptureWriter()
    for entry in entries:
        writer.add(entry)
    writer.write(path)
    return len(writer.packets)
