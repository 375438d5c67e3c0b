"""Captures read offline: ``meca-conformance analyze CAPTURE.pcap|pcapng``.

``_reassembly`` rebuilds TCP streams from segments (pure), ``_read`` reads pcap/pcapng files with scapy
(imported lazily), ``_analyze`` judges both directions and writes the report directory.
"""

from conformance.capture._analyze import Analysis, analyze_main
from conformance.capture._read import CaptureError, CaptureStats, read_segments
from conformance.capture._reassembly import (
    Reassembler,
    Segment,
    StreamEvent,
    TcpConnection,
    reassemble,
    transcript_of,
)

__all__ = [
    "Analysis",
    "CaptureError",
    "CaptureStats",
    "Reassembler",
    "Segment",
    "StreamEvent",
    "TcpConnection",
    "analyze_main",
    "read_segments",
    "reassemble",
    "transcript_of",
]
