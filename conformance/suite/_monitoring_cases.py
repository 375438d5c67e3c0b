"""Monitoring cases: initial state, default periodic set, interval, SetRealTimeMonitoring (replace, All),
end-of-cycle marker, timestamps, state changes, events, the copy on the control port (§3.1.2, §3.2.3).

Measuring a period means collecting N cycles: the suite waits for N end-of-cycle markers (events), with a
deadline, never for a fixed time.
"""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from typing import TYPE_CHECKING

from conformance.checks import (
    ExpectedMessage,
    cycle_timestamps,
    enabled_set_reported,
    end_of_cycle_last,
    message_not_sent,
    messages_of,
    monitoring_period_conformance,
    no_blanks_on_monitoring_port,
    periodic_set_conformance,
    sent_on_documented_port,
    sequence_step_conformance,
    status_change_announced,
    timestamps_monotonic,
    values_of,
)
from conformance.suite._cases import make_case, rule
from conformance.suite._driver import EVENT_WAIT_S, Driver, documented_reply_codes
from conformance.transport import DeadlineExceeded, MonitoringChannel, ReceivedMessage

if TYPE_CHECKING:
    from conformance.engine import Case, CaseContext
    from conformance.protocol import RobotMessage
    from conformance.spec import SpecSet

END_OF_CYCLE = 2230
#: Cycles collected to judge a periodic set or the order within cycles.
CYCLES = 8
#: Cycles collected to measure a period.
PERIOD_CYCLES = 25
#: The interval the suite sets to measure SetMonitoringInterval (inside 0.001–1 s, RC p. 207).
TEST_INTERVAL_S = 0.03


def collect_cycles(
    driver: Driver, channel: MonitoringChannel, count: int, since: int | None = None, per_cycle_s: float = 0.1
) -> list[ReceivedMessage]:
    """Messages from ``since`` until ``count`` end-of-cycle markers have arrived (or the deadline)."""
    start = channel.mark() if since is None else since
    try:
        return channel.collect(
            lambda ms: sum(1 for m in ms if m.code == END_OF_CYCLE) >= count,
            timeout=driver.wait_s(1.0 + count * per_cycle_s),
            since=start,
        )
    except DeadlineExceeded:
        return channel.since(start)


def default_periodic_codes(specs: SpecSet) -> frozenset[int]:
    """Table 3 prd-and-not-opt codes of the robot under test, without the end-of-cycle marker."""
    return frozenset(
        code
        for code, spec in specs.codes.items()
        if spec.prd and not spec.opt and code != END_OF_CYCLE and specs.robot.serves in spec.robots
    )


def optional_codes(specs: SpecSet) -> frozenset[int]:
    """Codes SetRealTimeMonitoring accepts on an MCS500 (its argument values, RC p. 209), else Table 3."""
    command = specs.commands.get("SetRealTimeMonitoring")
    if command is not None and command.args and command.args[0].values:
        return frozenset(int(v) for v in command.args[0].values if str(v).isdigit())
    return frozenset(
        code for code, spec in specs.codes.items() if spec.opt and specs.robot.serves in spec.robots
    )


def open_default_codes(specs: SpecSet) -> frozenset[int]:
    """Default-periodic codes whose membership the sources disagree on (MON-DEFAULT-PERIODIC-FRAMES, I-22)."""
    requirement = specs.requirements.get("MON-DEFAULT-PERIODIC-FRAMES")
    if requirement is None or requirement.kind != "open":
        return frozenset()
    return frozenset({2228, 2229}) & default_periodic_codes(specs)


def realtime_set(driver: Driver) -> list[str]:
    reply = driver.exchange("GetRealTimeMonitoring()").message
    return values_of(reply) if reply is not None and reply.code == 2117 else []


def set_realtime(driver: Driver, items: Sequence[str]) -> RobotMessage | None:
    return driver.exchange(f"SetRealTimeMonitoring({','.join(items)})").message


@contextmanager
def realtime_set_restored(driver: Driver) -> Iterator[list[str]]:
    """The optional set enabled now (GetRealTimeMonitoring); put back when the block ends."""
    previous = realtime_set(driver)
    try:
        yield previous
    finally:
        set_realtime(driver, previous)


def _judge_periodic_set(
    driver: Driver,
    received: Sequence[ReceivedMessage],
    expected: frozenset[int] | set[int],
    requirement: str,
    section: str,
    min_cycles: int = 2,
) -> None:
    """Every cycle carries the default periodic set plus ``expected`` (disputed default codes are notes)."""
    driver.judge(
        periodic_set_conformance,
        messages_of(received),
        default_periodic_codes(driver.specs) | expected,
        driver.specs.codes,
        requirement,
        open_default_codes(driver.specs),
        min_cycles,
    )


def _judge_stream(driver: Driver, received: Sequence[ReceivedMessage]) -> None:
    """Blanks and documented ports for every monitoring message seen by a case."""
    replies = documented_reply_codes(driver.specs)
    for item in received:
        driver.judge(no_blanks_on_monitoring_port, item, driver.specs.codes)
        driver.judge(sent_on_documented_port, item, driver.specs.codes, False, (), replies)
    driver.judge_payloads(received, ())


def state_on_connect_case(specs: SpecSet) -> Case:
    requirement = "MON-STATE-ON-CONNECT"

    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        monitor = ctx.open_monitor()
        received = collect_cycles(driver, monitor, 1, since=0)
        _judge_stream(driver, received)
        status = [ExpectedMessage(2007)]
        step = "a new monitoring connection, up to its first complete cycle"
        driver.judge(sequence_step_conformance, status, messages_of(received), True, requirement, step)

    return make_case(
        specs,
        "MON-STATE-ON-CONNECT",
        "A new monitoring connection gets the initial state [2007] with its first cycle",
        run,
        requirements=["MON-STATE-ON-CONNECT-SET"],
        markers=["monitoring"],
    )


def default_set_case(specs: SpecSet) -> Case:
    requirement, section = rule(specs, "MON-DEFAULT-PERIODIC")

    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        driver.known_state(activated=None)
        with realtime_set_restored(driver) as previous:
            monitor = ctx.open_monitor()
            if previous:
                set_realtime(driver, [])
            received = collect_cycles(driver, monitor, CYCLES + 2)
            _judge_stream(driver, received)
            _judge_periodic_set(driver, received, frozenset(), requirement, section)

    return make_case(
        specs,
        "MON-DEFAULT-PERIODIC",
        "Without SetRealTimeMonitoring every cycle has the default periodic set and no optional code",
        run,
        requirements=["MON-DEFAULT-PERIODIC-FRAMES", "MON-OPTIONAL-OFF-BY-DEFAULT", "MON-END-OF-CYCLE"],
        markers=["monitoring"],
    )


def interval_case(specs: SpecSet) -> Case:
    requirement = "MON-INTERVAL"

    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        driver.known_state(activated=None)
        reply = driver.exchange("GetMonitoringInterval()").message
        current = values_of(reply)[0] if reply is not None and reply.code == 2116 and reply.body else None
        monitor = ctx.open_monitor()
        try:
            for interval in ([float(current)] if current else []) + [TEST_INTERVAL_S]:
                if interval == TEST_INTERVAL_S:
                    driver.exchange(f"SetMonitoringInterval({TEST_INTERVAL_S})")
                # Skip the cycle under way when the interval changed: collect from the next marker on.
                start = monitor.mark()
                collect_cycles(driver, monitor, 1, since=start, per_cycle_s=interval * 3)
                received = collect_cycles(driver, monitor, PERIOD_CYCLES, per_cycle_s=interval * 3)
                ends = [m for m in received if m.code == END_OF_CYCLE]
                driver.judge(
                    monitoring_period_conformance,
                    cycle_timestamps(messages_of(received)),
                    interval,
                    requirement,
                    0.25,
                    [m.time for m in ends],
                )
        finally:
            if current is not None:
                driver.exchange(f"SetMonitoringInterval({current})")

    return make_case(
        specs,
        "MON-INTERVAL",
        "The monitoring period is the interval, by default and after SetMonitoringInterval",
        run,
        requirements=["CMD-SetMonitoringInterval"],
        markers=["monitoring"],
        budget_s=30.0,
    )


def replace_case(specs: SpecSet) -> Case:
    requirement, section = rule(specs, "MON-REALTIME-REPLACE")

    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        driver.known_state(activated=None)
        with realtime_set_restored(driver):
            monitor = ctx.open_monitor()
            set_realtime(driver, ["All"])
            reply = set_realtime(driver, ["2201"])
            driver.judge(enabled_set_reported, reply, {2201}, requirement)
            read = driver.exchange("GetRealTimeMonitoring()").message
            driver.judge(enabled_set_reported, read, {2201}, requirement)
            received = collect_cycles(driver, monitor, CYCLES + 2)
            _judge_stream(driver, received)
            _judge_periodic_set(driver, received, {2201}, requirement, section)

    return make_case(
        specs,
        "MON-REALTIME-REPLACE",
        "SetRealTimeMonitoring(All) then SetRealTimeMonitoring(2201) leaves only 2201 enabled",
        run,
        requirements=["MON-OPTIONAL-ENABLED", "CMD-SetRealTimeMonitoring"],
        markers=["monitoring"],
    )


def all_case(specs: SpecSet) -> Case:
    requirement, section = rule(specs, "MON-REALTIME-ALL")

    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        driver.known_state(activated=None)
        everything = optional_codes(specs)
        with realtime_set_restored(driver):
            monitor = ctx.open_monitor()
            reply = set_realtime(driver, ["All"])
            driver.judge(enabled_set_reported, reply, everything, requirement)
            received = collect_cycles(driver, monitor, CYCLES + 2)
            _judge_stream(driver, received)
            periodic = {code for code in everything if specs.codes[code].prd}
            _judge_periodic_set(driver, received, periodic, requirement, section)

    return make_case(
        specs,
        "MON-REALTIME-ALL",
        "SetRealTimeMonitoring(All) enables every optional code of the MCS500",
        run,
        requirements=["MON-OPTIONAL-ENABLED"],
        markers=["monitoring"],
    )


def _with_all_enabled(
    specs: SpecSet, case_id: str, title: str, judge: Callable[[Driver, list[RobotMessage]], None]
) -> Case:
    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        driver.known_state(activated=None)
        with realtime_set_restored(driver):
            monitor = ctx.open_monitor()
            set_realtime(driver, ["All"])  # every optional message carries a timestamp
            received = collect_cycles(driver, monitor, CYCLES + 1)
            _judge_stream(driver, received)
            judge(driver, messages_of(received))

    return make_case(specs, case_id, title, run, markers=["monitoring"])


def end_of_cycle_case(specs: SpecSet) -> Case:
    requirement, section = rule(specs, "MON-END-OF-CYCLE")

    def judge(driver: Driver, messages: list[RobotMessage]) -> None:
        driver.judge(end_of_cycle_last, messages, specs.codes, requirement, section)

    return _with_all_enabled(specs, "MON-END-OF-CYCLE", "[2230] is the last message of every cycle", judge)


def timestamps_case(specs: SpecSet) -> Case:
    requirement, section = rule(specs, "MON-TIMESTAMP-MONOTONIC")

    def judge(driver: Driver, messages: list[RobotMessage]) -> None:
        driver.judge(timestamps_monotonic, messages, specs.codes, requirement, section)

    return _with_all_enabled(specs, "MON-TIMESTAMP-MONOTONIC", "Monitoring timestamps never go back", judge)


def _status_announcer(activation: int) -> Callable[[list[ReceivedMessage]], bool]:
    """True once a [2007] with as = ``activation`` is among the messages."""

    def announced(messages: list[ReceivedMessage]) -> bool:
        prefix = f"{activation},"
        return any(m.code == 2007 and (m.body or "").replace(" ", "").startswith(prefix) for m in messages)

    return announced


def state_change_case(specs: SpecSet) -> Case:
    requirement = "MON-STATE-ON-CHANGE"

    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        driver.known_state(activated=True)
        monitor = ctx.open_monitor()
        collect_cycles(driver, monitor, 1, since=0)
        for command, expected in (("DeactivateRobot()", {"as": 0}), ("ActivateRobot()", {"as": 1})):
            mark = monitor.mark()
            if command.startswith("Deactivate"):
                driver.deactivate()
            else:
                driver.activate()
            announced = _status_announcer(expected["as"])
            try:
                received = monitor.collect(announced, timeout=driver.wait_s(EVENT_WAIT_S), since=mark)
            except DeadlineExceeded:
                received = monitor.since(mark)
            driver.judge(
                status_change_announced,
                messages_of(received),
                dict(expected),
                requirement,
                command,
            )

    return make_case(
        specs,
        "MON-STATE-ON-CHANGE",
        "Deactivation and activation are announced by [2007] on the monitoring port",
        run,
        requirements=["CODE-2007"],
        markers=["monitoring"],
        needs=["deactivation"],
    )


def events_case(specs: SpecSet) -> Case:
    requirement = "MON-EVENTS"

    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        driver.known_state(activated=True)
        monitor = ctx.open_monitor()
        collect_cycles(driver, monitor, 1, since=0)
        mark = monitor.mark()
        driver.clear_motion()
        try:
            with contextlib.suppress(DeadlineExceeded):
                monitor.wait_for({2044}, timeout=driver.wait_s(EVENT_WAIT_S), since=mark)
            cleared = messages_of(monitor.since(mark))
            step = "ClearMotion, on the monitoring port"
            driver.judge(sequence_step_conformance, [ExpectedMessage(2044)], cleared, True, requirement, step)
        finally:
            driver.resume()

    return make_case(
        specs,
        "MON-EVENTS",
        "ClearMotion is announced by [2044] on the monitoring port",
        run,
        requirements=["CODE-2044"],
        markers=["monitoring"],
    )


def control_copy_case(specs: SpecSet) -> Case:
    requirement, section = rule(specs, "PROTO-CTRL-PORT-MONITORING")

    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        driver.known_state(activated=None)
        control = driver.control
        monitor = ctx.open_monitor()
        try:
            driver.exchange("SetCtrlPortMonitoring(1)")
            start = control.mark()
            try:
                received = control.wait_until(
                    lambda ms: sum(1 for m in ms if m.code == END_OF_CYCLE) >= CYCLES + 1,
                    timeout=driver.wait_s(1.0 + CYCLES * 0.1),
                    since=start,
                )
            except DeadlineExceeded:
                received = control.since(start)
            for item in received:
                driver.judge(
                    sent_on_documented_port, item, specs.codes, True, (), documented_reply_codes(specs)
                )
            enabled = {int(c) for c in realtime_set(driver) if c.isdigit()}
            periodic = {c for c in optional_codes(specs) if specs.codes[c].prd}
            _judge_periodic_set(driver, received, enabled & periodic, requirement, section, 1)
        finally:
            driver.exchange("SetCtrlPortMonitoring(0)")
        # Off again: after the reply, a full monitoring cycle later, nothing periodic on control.
        mark = control.mark()
        collect_cycles(driver, monitor, 3)
        # One [2230] may already be on its way when the reply comes: a second one means the copy goes on.
        late = messages_of(driver.barrier(mark))
        cycle_ends = [i for i, m in enumerate(late) if m.code == END_OF_CYCLE]
        after_first = late[cycle_ends[0] + 1 :] if cycle_ends else []
        off = "on the control port after SetCtrlPortMonitoring(0) and one more cycle"
        driver.judge(message_not_sent, [ExpectedMessage(END_OF_CYCLE)], after_first, requirement, off)

    return make_case(
        specs,
        "PROTO-CTRL-PORT-MONITORING",
        "SetCtrlPortMonitoring(1) copies the monitoring stream to the control port; (0) stops it",
        run,
        requirements=["CMD-SetCtrlPortMonitoring"],
        markers=["monitoring"],
    )


MONITORING_CASES: tuple[Callable[[SpecSet], Case], ...] = (
    state_on_connect_case,
    default_set_case,
    interval_case,
    replace_case,
    all_case,
    end_of_cycle_case,
    timestamps_case,
    state_change_case,
    events_case,
    control_copy_case,
)


def monitoring_cases(specs: SpecSet) -> list[Case]:
    return [factory(specs) for factory in MONITORING_CASES]
