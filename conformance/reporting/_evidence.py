"""What report.html draws, read from the run's transcript: the monitoring period over the run, the
events of each safety sequence and the transcript excerpt of each failing case.

Kept in report.json (``monitoring``, ``cases[].timeline``, ``cases[].excerpt``) so that the page can be
rebuilt from report.json alone (``meca-conformance report REPORT --html OUT``). Read incrementally like
:class:`~conformance.reporting._coverage.WireTally`: the report is rewritten after every case and a
run's transcript holds megabytes of monitoring data.
"""

from __future__ import annotations

import re
import statistics
from collections import defaultdict
from collections.abc import Collection, Mapping, Sequence
from typing import Any

from conformance.engine import CaseResult, Outcome, RunRecord
from conformance.engine._wording import printable
from conformance.transcript import TranscriptEntry

#: "[2230][t] End of one monitoring cycle; t µs" (Table 3): consecutive timestamps give the period.
END_OF_CYCLE = 2230
_END_OF_CYCLE = re.compile(rb"\s*\[2230\]\[\s*(\d+)\s*\]")
_CODE = re.compile(r"^\s*\[(\d{4})\]")
_MESSAGE_TERMINATOR = re.compile(rb"\x00")
_COMMAND_TERMINATORS = re.compile(rb"\x00|\r?\n")

#: At most this many points of the monitoring period reach report.json (min and max per bucket).
MAX_PERIOD_POINTS = 1200
#: Events kept per safety-sequence timeline and per failing case's excerpt.
MAX_TIMELINE_EVENTS = 300
MAX_EXCERPT_EVENTS = 60
#: Longer frame texts are cut (a hostile endpoint may send megabytes in one frame).
MAX_TEXT = 240


def _cut(text: str) -> str:
    text = printable(text)
    return text if len(text) <= MAX_TEXT else text[: MAX_TEXT - 1] + "…"


class MonitoringTally:
    """Monitoring cycles ([2230] timestamps) per monitoring connection, read incrementally."""

    def __init__(self) -> None:
        #: (receive time, period in ms by the endpoint's own timestamps)
        self.points: list[tuple[float, float]] = []
        self._last_stamp: dict[int, int] = {}
        self._pending: dict[int, bytes] = defaultdict(bytes)
        self._consumed = 0

    def update(self, entries: Sequence[TranscriptEntry]) -> None:
        for entry in entries[self._consumed :]:
            if entry.channel == "monitor" and entry.direction == "rx":
                self._consume(entry)
            elif entry.channel == "monitor" and entry.direction in ("open", "eof", "reset", "close"):
                # A new connection's first cycle has no predecessor: no period across two connections.
                self._last_stamp.pop(entry.connection, None)
                self._pending.pop(entry.connection, None)
        self._consumed = max(self._consumed, len(entries))

    def _consume(self, entry: TranscriptEntry) -> None:
        pieces = _MESSAGE_TERMINATOR.split(self._pending[entry.connection] + entry.data)
        self._pending[entry.connection] = pieces[-1][-4096:]
        for frame in pieces[:-1]:
            match = _END_OF_CYCLE.match(frame)
            if match is None:
                continue
            stamp = int(match.group(1))
            previous = self._last_stamp.get(entry.connection)
            self._last_stamp[entry.connection] = stamp
            if previous is not None and stamp > previous:
                self.points.append((entry.time, (stamp - previous) / 1000.0))

    def summary(self, run_start: float) -> dict[str, Any]:
        """The ``monitoring`` object of report.json: the period over the run, at most
        :data:`MAX_PERIOD_POINTS` points (each bucket of time keeps its shortest and longest period, so a
        late or missed cycle stays visible however long the run)."""
        periods = [ms for _t, ms in self.points]
        return {
            "cycles": len(self.points),
            "period_ms": {
                "min": round(min(periods), 3) if periods else None,
                "median": round(statistics.median(periods), 3) if periods else None,
                "max": round(max(periods), 3) if periods else None,
            },
            "points": [[round(t - run_start, 3), round(ms, 3)] for t, ms in _thin(self.points)],
        }


def _thin(points: list[tuple[float, float]]) -> list[tuple[float, float]]:
    if len(points) <= MAX_PERIOD_POINTS:
        return points
    buckets = MAX_PERIOD_POINTS // 2
    start, end = points[0][0], points[-1][0]
    width = (end - start) / buckets or 1.0
    grouped: dict[int, list[tuple[float, float]]] = defaultdict(list)
    for point in points:
        grouped[min(buckets - 1, int((point[0] - start) / width))].append(point)
    thinned: list[tuple[float, float]] = []
    for index in sorted(grouped):
        group = grouped[index]
        low, high = min(group, key=lambda p: p[1]), max(group, key=lambda p: p[1])
        thinned.extend(sorted({low, high}))
    return thinned


def case_events(
    entries: Sequence[TranscriptEntry], start: float, periodic_codes: Collection[int]
) -> list[dict[str, Any]]:
    """The events of a case: what went each way on each connection, time from ``start`` (s), without
    the periodic monitoring stream (``periodic_codes``: Table 3's prd and opt messages) that would bury
    the messages a sequence is about. ``text`` is the endpoint's text as received (control characters
    escaped): whoever shows it must escape it for its medium."""
    events: list[dict[str, Any]] = []
    pending: dict[tuple[int, str], bytes] = defaultdict(bytes)
    for entry in entries:
        at = round(max(0.0, entry.time - start), 4)
        if entry.direction in ("tx", "rx"):
            key = (entry.connection, entry.direction)
            terminators = _COMMAND_TERMINATORS if entry.direction == "tx" else _MESSAGE_TERMINATOR
            if entry.channel == "stimulus":
                terminators = _COMMAND_TERMINATORS
            pieces = terminators.split(pending[key] + entry.data)
            pending[key] = pieces[-1][-4096:]
            for frame in pieces[:-1]:
                text = frame.decode("latin-1")
                if not text.strip():
                    continue
                code = _CODE.match(text)
                if entry.channel == "monitor" and code is not None and int(code.group(1)) in periodic_codes:
                    continue
                events.append(
                    {"t": at, "channel": entry.channel, "direction": entry.direction, "text": _cut(text)}
                )
        else:
            events.append({"t": at, "channel": entry.channel, "direction": entry.direction, "text": ""})
    return events


def periodic_codes(specs: object) -> frozenset[int]:
    """Codes the endpoint sends every monitoring interval or only on request of SetRealTimeMonitoring
    (Table 3 "prd" and "opt"), when the specs say so; the legacy periodic set otherwise."""
    codes = getattr(specs, "codes", None)
    if not isinstance(codes, Mapping):
        return frozenset({2026, 2027, 2228, 2229, END_OF_CYCLE})
    return frozenset(
        spec.code for spec in codes.values() if getattr(spec, "prd", None) or getattr(spec, "opt", None)
    )


NOT_RUN_OUTCOMES = frozenset({Outcome.BLOCKED, Outcome.SKIPPED})
#: Outcomes whose report entry carries the case's transcript excerpt.
EXCERPT_OUTCOMES = frozenset({Outcome.DEVIATION, Outcome.EXPECTED_DEVIATION, Outcome.ERROR})


class CaseEvidence:
    """Timelines (safety sequences) and excerpts (failing cases) per case, computed once per case."""

    def __init__(self) -> None:
        self._by_case: dict[str, dict[str, Any]] = {}
        self._periodic: frozenset[int] | None = None

    def of(self, record: RunRecord, result: CaseResult) -> dict[str, Any]:
        # A blocked or skipped sequence sent nothing: there is no timeline to draw.
        wants_timeline = "safety" in result.markers and result.outcome not in NOT_RUN_OUTCOMES
        wants_excerpt = result.outcome in EXCERPT_OUTCOMES
        if not (wants_timeline or wants_excerpt):
            return {}
        known = self._by_case.get(result.case_id)
        if known is not None:
            return known
        if self._periodic is None:
            self._periodic = periodic_codes(record.specs)
        first, end = result.transcript_span
        entries = record.recorder.entries[first:end]
        start = entries[0].time if entries else 0.0
        events = case_events(entries, start, self._periodic)
        evidence: dict[str, Any] = {}
        if wants_timeline:
            evidence["timeline"] = events[:MAX_TIMELINE_EVENTS]
        if wants_excerpt:
            evidence["excerpt"] = events[-MAX_EXCERPT_EVENTS:]
        self._by_case[result.case_id] = evidence
        return evidence
