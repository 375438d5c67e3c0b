"""Coverage of a run: requirements exercised, commands sent, codes observed, sequences exercised.

Commands and codes are read back from the transcript (every byte of the run), so they count what really
went over the wire, not what cases meant to do.
"""

from __future__ import annotations

import re
from collections import defaultdict
from collections.abc import Iterable, Mapping
from typing import Any

from conformance.engine import RunRecord
from conformance.protocol import FrameDecoder, parse_message
from conformance.transcript import TranscriptEntry

_COMMAND_NAME = re.compile(rb"\s*-?\s*([A-Za-z_][A-Za-z0-9_]*)")


def sent_command_names(entries: Iterable[TranscriptEntry]) -> set[str]:
    """Names of the commands sent on control connections (NUL or end-of-line terminated)."""
    decoders: dict[int, FrameDecoder] = defaultdict(lambda: FrameDecoder(accept_eol=True))
    names: set[str] = set()
    for entry in entries:
        if entry.channel != "control" or entry.direction != "tx":
            continue
        for frame in decoders[entry.connection].feed(entry.data):
            data = getattr(frame, "data", None)
            if data is None:
                continue
            match = _COMMAND_NAME.match(data)
            if match is not None:
                names.add(match.group(1).decode("ascii"))
    return names


def observed_codes(entries: Iterable[TranscriptEntry]) -> set[int]:
    """Distinct message codes received on control and monitoring connections."""
    decoders: dict[int, FrameDecoder] = defaultdict(FrameDecoder)
    codes: set[int] = set()
    for entry in entries:
        if entry.channel not in ("control", "monitor") or entry.direction != "rx":
            continue
        for frame in decoders[entry.connection].feed(entry.data):
            data = getattr(frame, "data", None)
            if data is None:
                continue
            message = parse_message(data).message
            if message is not None:
                codes.add(message.code)
    return codes


def _keys(mapping: object) -> list[Any]:
    return list(mapping.keys()) if isinstance(mapping, Mapping) else []


def coverage(record: RunRecord) -> dict[str, dict[str, Any]]:
    """The ``coverage`` object of report.json."""
    specs = record.specs
    entries = tuple(record.recorder.entries)
    requirement_ids = set(_keys(getattr(specs, "requirements", None)))
    command_names = _keys(getattr(specs, "commands", None))
    code_numbers = _keys(getattr(specs, "codes", None))
    sequence_ids = set(_keys(getattr(specs, "sequences", None)))

    exercised = record.exercised_requirements()
    known_exercised = exercised & requirement_ids if requirement_ids else exercised
    by_lower = {str(name).lower(): str(name) for name in command_names}
    sent = {by_lower[name.lower()] for name in sent_command_names(entries) if name.lower() in by_lower}
    codes = observed_codes(entries)
    known_codes = {code for code in codes if code in set(code_numbers)}
    sequences = exercised & sequence_ids
    return {
        "requirements": {
            "total": len(requirement_ids),
            "exercised": len(known_exercised),
            "exercised_ids": sorted(known_exercised),
            "unknown_ids": sorted(exercised - requirement_ids) if requirement_ids else [],
        },
        "commands": {"total": len(command_names), "exercised": len(sent), "exercised_names": sorted(sent)},
        "codes": {
            "total": len(code_numbers),
            "observed": len(known_codes),
            "observed_codes": sorted(codes),
            "undocumented_codes": sorted(codes - set(code_numbers)) if code_numbers else [],
        },
        "sequences": {
            "total": len(sequence_ids),
            "exercised": len(sequences),
            "exercised_ids": sorted(sequences),
        },
    }
