"""Checks on the monitoring stream: period, periodic set, end-of-cycle marker, timestamps (facts §6)."""

from __future__ import annotations

from collections.abc import Collection, Mapping, Sequence
from typing import TYPE_CHECKING

from conformance.checks._findings import Deviation, Finding, Note
from conformance.checks._registry import check
from conformance.checks._values import timestamp_of, values_of
from conformance.protocol import RobotMessage
from conformance.transcript import TranscriptEntry

if TYPE_CHECKING:
    from conformance.spec import CodeSpec

END_OF_CYCLE = 2230  # Table 3: "[2230][t] End of cycle indication (all data for current cycle has been sent)"
REALTIME_SET_REPLY = 2117  # Table 2: "[2117][n1, n2, …]" enabled real-time codes


def periodic_codes(codes: Mapping[int, CodeSpec]) -> frozenset[int]:
    """Codes Table 3 ticks in the prd column (sent every monitoring interval when enabled)."""
    return frozenset(code for code, spec in codes.items() if spec.prd and code != END_OF_CYCLE)


def split_cycles(messages: Sequence[RobotMessage]) -> list[list[RobotMessage]]:
    """Complete monitoring cycles: the messages after one [2230] up to and including the next one.

    What precedes the first [2230] may be the tail of a cycle that began before the collection, and what
    follows the last one is unfinished; both are left out.
    """
    cycles: list[list[RobotMessage]] = []
    current: list[RobotMessage] | None = None
    for message in messages:
        if message.code == END_OF_CYCLE:
            if current is not None:
                current.append(message)
                cycles.append(current)
            current = []
        elif current is not None:
            current.append(message)
    return cycles


def cycle_timestamps(messages: Sequence[RobotMessage]) -> list[int]:
    """The µs timestamps of the [2230] end-of-cycle messages, in arrival order."""
    stamps: list[int] = []
    for message in messages:
        if message.code == END_OF_CYCLE:
            values = values_of(message)
            if values and values[0].isdigit():
                stamps.append(int(values[0]))
    return stamps


@check(
    judges=("MON-*", "CMD-*"),
    enforces=("robots.monitoring@period",),
)
def monitoring_period_conformance(
    cycle_stamps_us: Sequence[int],
    interval_s: float,
    requirement: str,
    tolerance: float = 0.25,
    arrival_times: Sequence[float] = (),
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """The mean period between end-of-cycle timestamps is the monitoring interval, within a tolerance.

    §3.2.3: periodic messages are sent "every 15 ms or as defined by the SetMonitoringInterval command".
    The mean over N cycles of the robot's own µs timestamps is compared; when arrival times are given,
    their mean period must agree too (with twice the tolerance: the network adds jitter).
    """
    if len(cycle_stamps_us) < 3:
        return [
            Deviation(
                requirement=requirement,
                expected=f"periodic cycles every {interval_s} s",
                observed=f"{len(cycle_stamps_us)} end-of-cycle message(s)",
                message="too few monitoring cycles arrived to measure the period",
                transcript=transcript,
            )
        ]
    findings: list[Finding] = []
    spans = len(cycle_stamps_us) - 1
    mean = (cycle_stamps_us[-1] - cycle_stamps_us[0]) / spans / 1e6
    slack = tolerance * interval_s + 0.0002
    if abs(mean - interval_s) > slack:
        findings.append(
            Deviation(
                requirement=requirement,
                expected=f"mean period {interval_s * 1000:.3f} ms ± {slack * 1000:.3f} ms",
                observed=f"mean period {mean * 1000:.3f} ms over {spans} cycles (robot timestamps)",
                message="the monitoring period differs from the monitoring interval",
                transcript=transcript,
            )
        )
    if len(arrival_times) >= 3:
        arrival_mean = (arrival_times[-1] - arrival_times[0]) / (len(arrival_times) - 1)
        if abs(arrival_mean - interval_s) > 2 * slack:
            findings.append(
                Deviation(
                    requirement=requirement,
                    expected=f"cycles arriving every {interval_s * 1000:.3f} ms ± {2 * slack * 1000:.3f} ms",
                    observed=f"mean arrival period {arrival_mean * 1000:.3f} ms over "
                    f"{len(arrival_times) - 1} cycles",
                    message="the monitoring cycles do not arrive at the monitoring interval",
                    transcript=transcript,
                )
            )
    return findings


@check(judges=("MON-*", "PROTO-*", "CMD-*"), enforces=("codes.prd@monitoring", "codes.opt@monitoring"))
def periodic_set_conformance(
    messages: Sequence[RobotMessage],
    expected: Collection[int],
    codes: Mapping[int, CodeSpec],
    requirement: str,
    open_codes: Collection[int] = (),
    skip_cycles: int = 0,
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """Every monitoring cycle carries exactly the enabled periodic codes: each expected one, no other.

    §3.1.2: by default "joint and Cartesian positions"; Table 3 prd/opt columns; RC › SetRealTimeMonitoring:
    the set is replaced, not extended, by each call. Codes whose default membership the sources disagree
    on (``open_codes``, errata I-22) are reported as notes either way.
    """
    cycles = split_cycles(messages)[skip_cycles:]
    if not cycles:
        return [
            Deviation(
                requirement=requirement,
                expected=f"monitoring cycles with {sorted(expected)} closed by [2230]",
                observed=f"{len(messages)} message(s), no complete cycle",
                message="no complete monitoring cycle was received",
                transcript=transcript,
            )
        ]
    periodic = periodic_codes(codes)
    wanted = set(expected)
    opened = set(open_codes)
    missing: dict[int, int] = {}
    extra: dict[int, int] = {}
    opened_seen: dict[int, int] = {code: 0 for code in opened}
    for cycle in cycles:
        present = {m.code for m in cycle}
        for code in wanted - present - opened:
            missing[code] = missing.get(code, 0) + 1
        for code in (present & periodic) - wanted - opened:
            extra[code] = extra.get(code, 0) + 1
        for code in opened & present:
            opened_seen[code] += 1
    total = len(cycles)
    findings: list[Finding] = []
    for code, count in sorted(missing.items()):
        findings.append(
            Deviation(
                requirement=requirement,
                expected=f"[{code}] in every cycle",
                observed=f"[{code}] missing from {count} of {total} cycle(s)",
                message=f"the periodic message [{code}] is missing from the monitoring cycles",
                transcript=transcript,
            )
        )
    for code, count in sorted(extra.items()):
        findings.append(
            Deviation(
                requirement=requirement,
                expected=f"only {sorted(wanted)} periodically",
                observed=f"[{code}] in {count} of {total} cycle(s)",
                message=f"the periodic message [{code}] is sent although it is not enabled",
                transcript=transcript,
            )
        )
    for code, count in sorted(opened_seen.items()):
        findings.append(
            Note(
                requirement=requirement,
                observed=f"[{code}] in {count} of {total} cycle(s)",
                message=f"the sources disagree whether [{code}] is periodic by default (errata)",
            )
        )
    return findings


@check(judges=("MON-*",), enforces=("codes.prd@monitoring",))
def end_of_cycle_last(
    messages: Sequence[RobotMessage],
    codes: Mapping[int, CodeSpec],
    requirement: str,
    section: str,
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """[2230] closes each monitoring cycle: no data of a cycle comes after its [2230], none repeats before.

    Table 3: "[2230][t] End of cycle indication (all data for current cycle has been sent)". A periodic
    message stamped at or before the last [2230]'s time arrived after its cycle was closed; a periodic code
    seen twice without a [2230] between means a cycle was never closed.
    ``section`` is not used (a finding's section comes from its requirement): it stays while
    ``capture/_analyze`` passes it.
    """
    del section
    periodic = periodic_codes(codes)
    # chg+prd codes (2228, 2229) may also come on change, between cycles: they cannot repeat wrongly.
    periodic_only = {code for code in periodic if not codes[code].chg}
    closed_at: int | None = None
    since_close: set[int] = set()
    late: list[str] = []
    unclosed: list[str] = []
    saw_end = False
    saw_periodic = False
    for message in messages:
        if message.code == END_OF_CYCLE:
            saw_end = True
            values = values_of(message)
            closed_at = int(values[0]) if values and values[0].isdigit() else closed_at
            since_close = set()
            continue
        if message.code not in periodic:
            continue
        saw_periodic = True
        stamp = timestamp_of(message, codes.get(message.code))
        if closed_at is not None and stamp is not None and stamp <= closed_at:
            late.append(f"{message} after [2230][{closed_at}]")
        if message.code in since_close and message.code in periodic_only:
            unclosed.append(f"[{message.code}] twice without [2230] between")
        since_close.add(message.code)
    findings: list[Finding] = []
    if saw_periodic and not saw_end:
        findings.append(
            Deviation(
                requirement=requirement,
                expected="every cycle closed by [2230][t]",
                observed="periodic data but no [2230]",
                message="the monitoring stream has no end-of-cycle message",
                transcript=transcript,
            )
        )
    if late:
        findings.append(
            Deviation(
                requirement=requirement,
                expected="[2230] is the last message of its cycle",
                observed=f"{len(late)} message(s) of a closed cycle, first: {late[0]}",
                message="data of a monitoring cycle arrived after the cycle's [2230]",
                transcript=transcript,
            )
        )
    if unclosed:
        findings.append(
            Deviation(
                requirement=requirement,
                expected="one [2230] after each cycle's data",
                observed=f"{len(unclosed)} time(s): {unclosed[0]}",
                message="a monitoring cycle was not closed by [2230]",
                transcript=transcript,
            )
        )
    return findings


@check(judges=("MON-*",))
def timestamps_monotonic(
    messages: Sequence[RobotMessage],
    codes: Mapping[int, CodeSpec],
    requirement: str,
    section: str,
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """Timestamps never go back: per code they do not decrease, and [2230] timestamps strictly increase.

    RC › SetRtc: the µs timestamps come from "an internal monotonic timer that cannot be reset"; each
    [2230][t] stamps a new cycle.
    ``section`` is not used (a finding's section comes from its requirement): it stays while
    ``capture/_analyze`` passes it.
    """
    del section
    last: dict[int, int] = {}
    backwards: list[str] = []
    for message in messages:
        spec = codes.get(message.code)
        if message.code == END_OF_CYCLE:
            values = values_of(message)
            stamp = int(values[0]) if values and values[0].isdigit() else None
            strict = True
        else:
            stamp = timestamp_of(message, spec)
            strict = False
        if stamp is None:
            continue
        previous = last.get(message.code)
        if previous is not None and (stamp < previous or (strict and stamp == previous)):
            backwards.append(f"[{message.code}] {previous} then {stamp}")
        last[message.code] = stamp
    if not backwards:
        return []
    return [
        Deviation(
            requirement=requirement,
            expected="monotonic µs timestamps (strictly increasing for [2230])",
            observed=f"{len(backwards)} step(s) back, first: {backwards[0]}",
            message="monitoring timestamps went backwards",
            transcript=transcript,
        )
    ]


@check(judges=("MON-*", "PROTO-*", "CMD-*"))
def enabled_set_reported(
    reply: RobotMessage | None,
    expected: Collection[int],
    requirement: str,
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """SetRealTimeMonitoring / GetRealTimeMonitoring answer [2117] listing exactly the enabled codes.

    RC › SetRealTimeMonitoring (p. 209): the reply "[2117][n1, n2 …]" is the list of enabled codes; the
    call replaces the set (not cumulative).
    """
    wanted = sorted(set(expected))
    if reply is not None and reply.code == REALTIME_SET_REPLY:
        listed = values_of(reply)
        if all(value.isdigit() for value in listed) and sorted({int(v) for v in listed}) == wanted:
            return []
    return [
        Deviation(
            requirement=requirement,
            expected=f"[2117][{','.join(str(code) for code in wanted)}]",
            observed=str(reply) if reply is not None else "no reply",
            message="the enabled real-time set reported is not the one requested",
            transcript=transcript,
        )
    ]


@check(judges=("CODE-*",), enforces=("codes.chg@monitoring",))
def state_change_reported(
    code: CodeSpec,
    field: int,
    values: Sequence[str],
    seen: Sequence[RobotMessage],
    cause: str,
    transcript: tuple[TranscriptEntry, ...] = (),
) -> list[Finding]:
    """A state change is sent on the monitoring port as its code, whose state field takes each value the
    change causes, in order.

    Table 3, chg column: the robot sends the message when the state changes (e.g. [3048] drive overload,
    [2226] hard deceleration start and end). ``seen`` are the first [code] messages after ``cause``.
    """
    if len(seen) < len(values):
        return [
            Deviation(
                requirement=code.id,
                expected=f"[{code.code}] on the monitoring port after {cause!r} (Table 3)",
                observed=" ".join(str(m) for m in seen) or "nothing",
                message=f"{cause}: no [{code.code}] on the monitoring port",
                transcript=transcript,
            )
        ]
    findings: list[Finding] = []
    name = code.payload.fields[field] if field < len(code.payload.fields) else f"field {field + 1}"
    for message, expected in zip(seen, values, strict=False):
        fields = values_of(message)
        if len(fields) > field and fields[field].strip() != expected:
            findings.append(
                Deviation(
                    requirement=code.id,
                    expected=f"[{code.code}] with {name} = {expected}",
                    observed=str(message),
                    message=f"{cause}: the state reported is not the one caused",
                    transcript=transcript,
                )
            )
    return findings
