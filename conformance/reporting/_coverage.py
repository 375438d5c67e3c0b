"""Coverage of a run: requirements exercised, commands sent, codes observed, sequences exercised.

Commands and codes are read back from the transcript (every byte of the run), so they count what really
went over the wire, not what cases meant to do.
"""

from __future__ import annotations

import re
from collections import defaultdict
from collections.abc import Mapping, Sequence
from typing import Any

from conformance.engine import RunRecord
from conformance.transcript import TranscriptEntry

_COMMAND_NAME = re.compile(rb"\s*-?\s*([A-Za-z_][A-Za-z0-9_]*)")


class WireTally:
    """Command names sent and codes received, read incrementally from the transcript.

    Frames are split with ``bytes.split`` per connection (a run's transcript can hold megabytes of
    monitoring data, and the report is rewritten after every case): commands end with NUL or an end of
    line (§3), robot messages with NUL (§3.2.3).
    """

    def __init__(self) -> None:
        self.commands: set[str] = set()
        self.codes: set[int] = set()
        self._pending: dict[tuple[int, str], bytes] = defaultdict(bytes)
        self._consumed = 0

    def update(self, entries: Sequence[TranscriptEntry]) -> None:
        """Read the entries not seen yet (``entries`` is the run's whole, growing, transcript)."""
        for entry in entries[self._consumed :]:
            self._consume(entry)
        self._consumed = max(self._consumed, len(entries))

    def _consume(self, entry: TranscriptEntry) -> None:
        if entry.direction == "tx" and entry.channel == "control":
            for frame in self._frames(entry, _COMMAND_TERMINATORS):
                match = _COMMAND_NAME.match(frame)
                if match is not None:
                    self.commands.add(match.group(1).decode("ascii"))
        elif entry.direction == "rx" and entry.channel in ("control", "monitor"):
            for frame in self._frames(entry, _MESSAGE_TERMINATOR):
                match = _MESSAGE_CODE.match(frame)
                if match is not None:
                    self.codes.add(int(match.group(1)))

    def _frames(self, entry: TranscriptEntry, terminators: re.Pattern[bytes]) -> list[bytes]:
        key = (entry.connection, entry.direction)
        pieces = terminators.split(self._pending[key] + entry.data)
        self._pending[key] = pieces[-1][-4096:]
        return pieces[:-1]


_COMMAND_TERMINATORS = re.compile(rb"\x00|\r?\n")
_MESSAGE_TERMINATOR = re.compile(rb"\x00")
_MESSAGE_CODE = re.compile(rb"\s*\[(\d{4})\]")


def sent_command_names(entries: Sequence[TranscriptEntry]) -> set[str]:
    """Names of the commands sent on control connections."""
    tally = WireTally()
    tally.update(entries)
    return tally.commands


def observed_codes(entries: Sequence[TranscriptEntry]) -> set[int]:
    """Distinct message codes received on control and monitoring connections."""
    tally = WireTally()
    tally.update(entries)
    return tally.codes


def _keys(mapping: object) -> list[Any]:
    return list(mapping.keys()) if isinstance(mapping, Mapping) else []


def _errata_applied(specs: object, exercised: set[str]) -> set[str]:
    """Errata whose reading was applied: one of the requirements an erratum affects was exercised.

    An erratum is not a behaviour of its own; it is the reading the checks use when they judge the
    requirements it names (errata.yaml ``affects``), so it is exercised exactly when one of those is.
    """
    errata = getattr(specs, "errata", None)
    if not isinstance(errata, Mapping):
        return set()
    return {
        erratum_id
        for erratum_id, erratum in errata.items()
        if any(affected in exercised for affected in getattr(erratum, "affects", ()))
    }


def _not_applicable(specs: object) -> set[str]:
    """Requirements that do not apply to the profile's robot model (e.g. Meca500-only codes on an MCS500).

    Meca500-only *commands* stay applicable: what an MCS500 answers them is itself judged
    (commands.yaml ``other_robot_replies``); a Meca500-only *code* can never be produced by an MCS500.
    """
    robot = getattr(specs, "robot", None)
    model = getattr(robot, "model", None)
    codes = getattr(specs, "codes", None)
    if model is None or not isinstance(codes, Mapping):
        return set()
    other_model = {code.id for code in codes.values() if model not in getattr(code, "robots", (model,))}
    # An erratum is the reading of the requirements it affects (see _errata_applied): when none of them
    # applies to this model (ERRATA-I-10, the field name of a Meca500-only message), neither does it.
    errata = getattr(specs, "errata", None)
    if isinstance(errata, Mapping):
        other_model |= {
            erratum_id
            for erratum_id, erratum in errata.items()
            if (affects := tuple(getattr(erratum, "affects", ()))) and set(affects) <= other_model
        }
    return other_model


def _by_group(specs: object, attribute: str, seen: set[Any], key: str) -> dict[str, dict[str, int]]:
    """Totals and what was seen per group: commands per ``category`` (motion, control, …), codes per
    manual table (``tables``: a code listed in two tables counts in both)."""
    groups: dict[str, dict[str, int]] = {}
    if not isinstance(specs, Mapping):
        return groups
    for name, spec in specs.items():
        value = getattr(spec, attribute, None)
        for group in (value,) if isinstance(value, str) else tuple(value or ()):
            tally = groups.setdefault(str(group), {"total": 0, key: 0})
            tally["total"] += 1
            tally[key] += name in seen
    return dict(sorted(groups.items()))


def coverage(record: RunRecord, tally: WireTally | None = None) -> dict[str, dict[str, Any]]:
    """The ``coverage`` object of report.json (``tally`` carries what earlier calls already read)."""
    specs = record.specs
    tally = tally if tally is not None else WireTally()
    tally.update(record.recorder.entries)
    requirement_ids = set(_keys(getattr(specs, "requirements", None)))
    command_names = _keys(getattr(specs, "commands", None))
    code_numbers = _keys(getattr(specs, "codes", None))
    sequence_ids = set(_keys(getattr(specs, "sequences", None)))

    exercised = record.exercised_requirements()
    exercised |= _errata_applied(specs, exercised)
    known_exercised = exercised & requirement_ids if requirement_ids else exercised
    not_applicable = _not_applicable(specs) & requirement_ids
    applicable = requirement_ids - not_applicable
    applied = known_exercised & applicable
    by_lower = {str(name).lower(): str(name) for name in command_names}
    sent = {by_lower[name.lower()] for name in tally.commands if name.lower() in by_lower}
    codes = set(tally.codes)
    known_codes = {code for code in codes if code in set(code_numbers)}
    sequences = exercised & sequence_ids
    return {
        "requirements": {
            "total": len(requirement_ids),
            "exercised": len(known_exercised),
            "not_applicable": len(not_applicable),
            "percent_of_applicable": round(100.0 * len(applied) / len(applicable), 1) if applicable else 0.0,
            "exercised_ids": sorted(known_exercised),
            "not_exercised_ids": sorted(applicable - known_exercised),
            "not_applicable_ids": sorted(not_applicable),
            "unknown_ids": sorted(exercised - requirement_ids) if requirement_ids else [],
        },
        "commands": {
            "total": len(command_names),
            "exercised": len(sent),
            "exercised_names": sorted(sent),
            "by_category": _by_group(getattr(specs, "commands", None), "category", sent, "exercised"),
        },
        "codes": {
            "total": len(code_numbers),
            "observed": len(known_codes),
            "observed_codes": sorted(codes),
            "undocumented_codes": sorted(codes - set(code_numbers)) if code_numbers else [],
            "by_table": _by_group(getattr(specs, "codes", None), "tables", known_codes, "observed"),
        },
        "sequences": {
            "total": len(sequence_ids),
            "exercised": len(sequences),
            "exercised_ids": sorted(sequences),
        },
    }
