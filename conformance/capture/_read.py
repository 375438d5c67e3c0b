"""Reading a pcap or pcapng file into TCP segments: the only module of analyze that touches scapy.

scapy is imported lazily, when a capture is read (architecture.md), and only for its container readers
(``RawPcapReader``, which hands pcapng files to ``RawPcapNgReader``): link, IP and TCP headers are
unpacked here with :mod:`struct`, because building scapy layers costs far more per packet than a long
monitoring capture can afford.
"""

from __future__ import annotations

import ipaddress
import logging
import os
import struct
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from conformance.capture._reassembly import Segment

#: Link types read (tcpdump.org/linktypes.html).
ETHERNET, NULL, RAW, RAW_ALT, LINUX_SLL, LOOP, IPV4, IPV6, LINUX_SLL2 = 1, 0, 101, 12, 113, 108, 228, 229, 276
_TCP = 6
_IPV6_EXTENSIONS = {0, 43, 60}
#: The locally administered MAC addresses of conformance/reporting/_pcap.py's synthetic capture.
SUITE_CLIENT_MAC = bytes.fromhex("020000000001")
SUITE_SERVER_MAC = bytes.fromhex("020000000002")


class CaptureError(Exception):
    """The file is not a capture this command can read (one line says why)."""


@dataclass
class CaptureStats:
    """What the reading saw besides the TCP segments it returned."""

    packets: int = 0
    tcp: int = 0
    other: int = 0  # not IPv4/IPv6 TCP (ARP, UDP, ICMP, fragments …)
    link_types: set[int] = field(default_factory=set)
    suite_capture: bool = True  # every Ethernet frame has the suite's synthetic addresses
    truncated_packets: int = 0  # caplen shorter than the headers need (snaplen)
    format: str = ""


_IP_TEXT: dict[bytes, str] = {}


def _ip_text(raw: bytes) -> str:
    text = _IP_TEXT.get(raw)
    if text is None:
        text = _IP_TEXT.setdefault(raw, str(ipaddress.ip_address(raw)))
    return text


def _decode(frame: bytes, linktype: int, when: float, stats: CaptureStats) -> Segment | None:
    """The TCP segment of one link-layer frame, or None (not TCP, or cut short by the snap length)."""
    start = 0
    ethertype: int | None = None
    if linktype == ETHERNET:
        if len(frame) < 14:
            return None
        if frame[0:6] != SUITE_SERVER_MAC and frame[0:6] != SUITE_CLIENT_MAC:
            stats.suite_capture = False
        ethertype, start = int.from_bytes(frame[12:14], "big"), 14
        while ethertype in (0x8100, 0x88A8) and len(frame) >= start + 4:  # VLAN tags
            ethertype, start = int.from_bytes(frame[start + 2 : start + 4], "big"), start + 4
    elif linktype in (NULL, LOOP):
        if len(frame) < 4:
            return None
        family = struct.unpack("=I" if linktype == NULL else "!I", frame[:4])[0]
        if family > 0xFFFF:  # written on a host of the other byte order
            family = struct.unpack("<I" if struct.pack("=I", 1)[0] == 0 else ">I", frame[:4])[0]
        ethertype, start = (0x0800 if family == 2 else 0x86DD if family in (10, 24, 28, 30) else None), 4
    elif linktype == LINUX_SLL:
        ethertype, start = (int.from_bytes(frame[14:16], "big") if len(frame) >= 16 else None), 16
    elif linktype == LINUX_SLL2:
        ethertype, start = (int.from_bytes(frame[0:2], "big") if len(frame) >= 20 else None), 20
    elif linktype in (RAW, RAW_ALT, IPV4, IPV6):
        version = frame[0] >> 4 if frame else 0
        ethertype = 0x0800 if version == 4 else 0x86DD if version == 6 else None
    else:
        raise CaptureError(f"unsupported link type {linktype} (Ethernet, loopback, Linux cooked or raw IP)")
    stats.suite_capture = stats.suite_capture and linktype == ETHERNET
    if ethertype == 0x0800:
        if len(frame) < start + 20:
            return None
        ihl = (frame[start] & 0x0F) * 4
        total = int.from_bytes(frame[start + 2 : start + 4], "big")
        fragment = int.from_bytes(frame[start + 6 : start + 8], "big")
        if frame[start + 9] != _TCP or fragment & 0x3FFF:
            return None
        src, dst = _ip_text(frame[start + 12 : start + 16]), _ip_text(frame[start + 16 : start + 20])
        end = start + total if total else len(frame)
        start += ihl
    elif ethertype == 0x86DD:
        if len(frame) < start + 40:
            return None
        next_header = frame[start + 6]
        end = start + 40 + int.from_bytes(frame[start + 4 : start + 6], "big")
        src, dst = _ip_text(frame[start + 8 : start + 24]), _ip_text(frame[start + 24 : start + 40])
        start += 40
        while next_header in _IPV6_EXTENSIONS and len(frame) >= start + 8:
            next_header, start = frame[start], start + 8 + frame[start + 1] * 8
        if next_header != _TCP:
            return None
    else:
        return None
    if len(frame) < start + 20:
        stats.truncated_packets += 1
        return None
    sport, dport, seq = struct.unpack_from("!HHI", frame, start)
    offset = (frame[start + 12] >> 4) * 4
    flags = frame[start + 13]
    payload = frame[start + offset : end]
    if len(frame) < end:
        stats.truncated_packets += 1  # snap length: the payload is cut; the gap shows in reassembly
    return Segment(when, (src, sport), (dst, dport), seq, flags, payload)


def read_segments(path: Path, stats: CaptureStats) -> Iterator[Segment]:
    """The TCP segments of the pcap or pcapng file ``path``, in file order.

    Raises :class:`CaptureError` for a file that is not a capture, an unsupported link type, or a file
    that ends inside a packet record.
    """
    try:
        from scapy.error import Scapy_Exception
        from scapy.utils import RawPcapNgReader, RawPcapReader
    except ImportError as error:
        raise CaptureError(f"reading a capture needs scapy (pip install scapy): {error}") from None
    logging.getLogger("scapy.runtime").setLevel(logging.ERROR)  # scapy warns on stderr otherwise
    try:
        reader: Any = RawPcapReader(str(path))
    except Scapy_Exception as error:
        raise CaptureError(f"{path}: not a pcap or pcapng file ({error})") from None
    except OSError as error:
        raise CaptureError(f"{path}: cannot read: {error.strerror or error}") from None
    ng = isinstance(reader, RawPcapNgReader)
    stats.format = "pcapng" if ng else "pcap"
    try:
        while True:
            try:
                data, meta = reader._read_packet(size=1 << 20)
            except EOFError:
                break
            except (Scapy_Exception, struct.error) as error:
                raise CaptureError(f"{path}: damaged {stats.format} record: {error}") from None
            stats.packets += 1
            if ng:
                linktype = meta.linktype
                when = ((meta.tshigh << 32) | meta.tslow) / meta.tsresol
            else:
                linktype = reader.linktype
                when = meta.sec + meta.usec / (1e9 if reader.nano else 1e6)
                if len(data) < meta.caplen:
                    raise CaptureError(f"{path}: truncated: the file ends inside packet {stats.packets}")
            stats.link_types.add(linktype)
            segment = _decode(data, linktype, when, stats)
            if segment is None:
                stats.other += 1
                continue
            stats.tcp += 1
            yield segment
        if not ng and reader.f.tell() != os.path.getsize(path) and not _gzipped(path):
            raise CaptureError(f"{path}: truncated: the file ends inside a packet header")
    finally:
        reader.close()


def _gzipped(path: Path) -> bool:
    with path.open("rb") as handle:
        return handle.read(2) == b"\x1f\x8b"
