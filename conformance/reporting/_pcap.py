"""capture.pcap from the transcript: every byte of every connection, both directions, for Wireshark.

The suite talks through ordinary sockets, so there are no packets to capture; the transcript is turned
into synthetic Ethernet/IPv4/TCP packets on 127.0.0.1 instead: a three-way handshake when a connection
opens, one PSH/ACK segment per chunk of data with the sequence and acknowledgement numbers a real stack
would use, FIN on close and RST on reset, so Wireshark's "Follow TCP stream" reassembles each stream.
scapy is imported here only, and only when a capture is written (architecture.md).
"""

from __future__ import annotations

import os
import socket
import struct
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from conformance.reporting._json import temporary_sibling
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


_FLAG_BITS = {"F": 0x01, "S": 0x02, "R": 0x04, "P": 0x08, "A": 0x10}
_ETHERNET_HEADER = (
    bytes.fromhex(SERVER_MAC.replace(":", "")) + bytes.fromhex(CLIENT_MAC.replace(":", "")) + b"\x08\x00",
    bytes.fromhex(CLIENT_MAC.replace(":", "")) + bytes.fromhex(SERVER_MAC.replace(":", "")) + b"\x08\x00",
)  # (from the client, from the server): destination MAC, source MAC, EtherType IPv4
_LOOPBACK = socket.inet_aton(HOST)


class CaptureWriter:
    """Builds the packets of a transcript; :meth:`write` saves them as a classic pcap (Ethernet).

    Headers are packed with :mod:`struct` (building scapy layer objects costs about 1.5 ms a packet, and
    a run has tens of thousands); scapy computes the checksums and writes the file.
    """

    def __init__(self) -> None:
        from scapy.utils import checksum

        self._checksum = checksum
        self.packets: list[tuple[float, bytes]] = []
        self._streams: dict[int, _Stream] = {}

    def _packet(
        self, stream: _Stream, from_client: bool, flags: str, when: float, payload: bytes = b""
    ) -> None:
        if from_client:
            sport, dport = stream.client_port, stream.server_port
            seq, ack = stream.client_seq, stream.server_seq
        else:
            sport, dport = stream.server_port, stream.client_port
            seq, ack = stream.server_seq, stream.client_seq
        bits = sum(_FLAG_BITS[flag] for flag in flags)
        ack_number = ack % _SEQ_MOD if "A" in flags else 0
        tcp = struct.pack("!HHIIBBHHH", sport, dport, seq % _SEQ_MOD, ack_number, 5 << 4, bits, 65535, 0, 0)
        pseudo = _LOOPBACK + _LOOPBACK + struct.pack("!BBH", 0, socket.IPPROTO_TCP, len(tcp) + len(payload))
        tcp_sum = self._checksum(pseudo + tcp + payload)
        tcp = tcp[:16] + struct.pack("!H", tcp_sum) + tcp[18:]
        total = 20 + len(tcp) + len(payload)
        ip = struct.pack(
            "!BBHHHBBH4s4s", 0x45, 0, total, 0, 0x4000, 64, socket.IPPROTO_TCP, 0, _LOOPBACK, _LOOPBACK
        )
        ip = ip[:10] + struct.pack("!H", self._checksum(ip)) + ip[12:]
        frame = _ETHERNET_HEADER[0 if from_client else 1] + ip + tcp + payload
        self.packets.append((when, frame))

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
        temporary = temporary_sibling(path)
        try:
            writer = PcapWriter(str(temporary), linktype=1, sync=False)
            try:
                writer.write_header(None)
                for when, frame in self.packets:
                    seconds, micros = divmod(round(when * 1_000_000), 1_000_000)
                    writer.write_packet(frame, sec=seconds, usec=micros)
            finally:
                writer.close()
            os.replace(temporary, path)
        except BaseException:
            temporary.unlink(missing_ok=True)
            raise


def write_pcap(entries: Iterable[TranscriptEntry], path: Path) -> int:
    """Write ``entries`` as capture.pcap; return the number of packets."""
    writer = CaptureWriter()
    for entry in entries:
        writer.add(entry)
    writer.write(path)
    return len(writer.packets)
