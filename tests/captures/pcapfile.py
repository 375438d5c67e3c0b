"""Synthetic captures for the analyze tests and bench: TCP packets on loopback, written as pcap or pcapng.

Written with :mod:`struct` (no scapy), with the all-zero MAC addresses a Linux loopback capture has, so
the files look like ``tcpdump -i lo`` output rather than meca-conformance's own capture.pcap.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass, field
from pathlib import Path

FIN, SYN, RST, PSH, ACK = 0x01, 0x02, 0x04, 0x08, 0x10
LOOPBACK = bytes((127, 0, 0, 1))
ETHERNET = b"\x00" * 12 + b"\x08\x00"


def tcp_frame(sport: int, dport: int, seq: int, ack: int, flags: int, payload: bytes = b"") -> bytes:
    """An Ethernet/IPv4/TCP frame 127.0.0.1 → 127.0.0.1 (checksums left zero: analyze does not read them)."""
    tcp = struct.pack(
        "!HHIIBBHHH", sport, dport, seq % (1 << 32), ack % (1 << 32), 5 << 4, flags, 65535, 0, 0
    )
    ip = struct.pack("!BBHHHBBH4s4s", 0x45, 0, 40 + len(payload), 0, 0x4000, 64, 6, 0, LOOPBACK, LOOPBACK)
    return ETHERNET + ip + tcp + payload


@dataclass
class Connection:
    """One TCP connection being written: ports and the next sequence number of each side."""

    client_port: int
    server_port: int
    client_seq: int = 1000
    server_seq: int = 500000


@dataclass
class CaptureBuilder:
    """Packets in order; ``write`` saves them (``pcapng=True`` for the pcapng format)."""

    packets: list[tuple[float, bytes]] = field(default_factory=list)
    clock: float = 1_700_000_000.0

    def tick(self, seconds: float = 0.0001) -> float:
        self.clock += seconds
        return self.clock

    def raw(self, frame: bytes, when: float | None = None) -> None:
        self.packets.append((self.tick() if when is None else when, frame))

    def open(self, client_port: int, server_port: int, isn: int = 1000) -> Connection:
        c = Connection(client_port, server_port, isn, isn + 0x100000)
        self.raw(tcp_frame(client_port, server_port, c.client_seq, 0, SYN))
        self.raw(tcp_frame(server_port, client_port, c.server_seq, c.client_seq + 1, SYN | ACK))
        c.client_seq += 1
        c.server_seq += 1
        self.raw(tcp_frame(client_port, server_port, c.client_seq, c.server_seq, ACK))
        return c

    def send(self, c: Connection, from_client: bool, payload: bytes, *, seq: int | None = None) -> None:
        """A data segment; ``seq`` given: sent at that sequence number (a retransmission or out of order)
        without moving the stream's next number."""
        if from_client:
            at = c.client_seq if seq is None else seq
            self.raw(tcp_frame(c.client_port, c.server_port, at, c.server_seq, PSH | ACK, payload))
            if seq is None:
                c.client_seq += len(payload)
        else:
            at = c.server_seq if seq is None else seq
            self.raw(tcp_frame(c.server_port, c.client_port, at, c.client_seq, PSH | ACK, payload))
            if seq is None:
                c.server_seq += len(payload)

    def close(self, c: Connection, by_client: bool = True) -> None:
        first = (c.client_port, c.server_port) if by_client else (c.server_port, c.client_port)
        seqs = [c.client_seq, c.server_seq] if by_client else [c.server_seq, c.client_seq]
        self.raw(tcp_frame(first[0], first[1], seqs[0], seqs[1], FIN | ACK))
        self.raw(tcp_frame(first[1], first[0], seqs[1], seqs[0] + 1, FIN | ACK))
        self.raw(tcp_frame(first[0], first[1], seqs[0] + 1, seqs[1] + 1, ACK))

    def fin(self, c: Connection, from_client: bool) -> None:
        """One side's FIN (a half close: the other side may go on sending)."""
        if from_client:
            self.raw(tcp_frame(c.client_port, c.server_port, c.client_seq, c.server_seq, FIN | ACK))
            c.client_seq += 1
        else:
            self.raw(tcp_frame(c.server_port, c.client_port, c.server_seq, c.client_seq, FIN | ACK))
            c.server_seq += 1

    def reset(self, c: Connection, by_client: bool = False) -> None:
        if by_client:
            self.raw(tcp_frame(c.client_port, c.server_port, c.client_seq, 0, RST))
        else:
            self.raw(tcp_frame(c.server_port, c.client_port, c.server_seq, 0, RST))

    def write(self, path: Path, *, pcapng: bool = False) -> Path:
        with path.open("wb") as out:
            if pcapng:
                out.write(_block(0x0A0D0D0A, struct.pack("<IHHq", 0x1A2B3C4D, 1, 0, -1)))
                out.write(_block(1, struct.pack("<HHI", 1, 0, 262144)))
                for when, frame in self.packets:
                    micros = round(when * 1_000_000)
                    body = struct.pack("<IIIII", 0, micros >> 32, micros & 0xFFFFFFFF, len(frame), len(frame))
                    out.write(_block(6, body + frame + b"\x00" * (-len(frame) % 4)))
            else:
                out.write(struct.pack("<IHHiIII", 0xA1B2C3D4, 2, 4, 0, 0, 262144, 1))
                for when, frame in self.packets:
                    seconds, micros = divmod(round(when * 1_000_000), 1_000_000)
                    out.write(struct.pack("<IIII", seconds, micros, len(frame), len(frame)) + frame)
        return path


def _block(kind: int, body: bytes) -> bytes:
    length = 12 + len(body)
    return struct.pack("<II", kind, length) + body + struct.pack("<I", length)
