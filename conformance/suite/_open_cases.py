"""Cases on behaviour the sources leave open: what the endpoint does is recorded, never a deviation.

protocol.yaml marks these rules ``kind: open``; each case makes the endpoint show its behaviour and
reports a :class:`~conformance.checks.Note` describing it (interfaces.md: outcome ``informational``).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from conformance.checks import Note
from conformance.suite._cases import make_case
from conformance.suite._driver import EVENT_WAIT_S, Driver
from conformance.transport import DeadlineExceeded

if TYPE_CHECKING:
    from conformance.engine import Case, CaseContext
    from conformance.spec import SpecSet

# Only a query: a command on the monitoring port must not change anything on a real robot.
_MONITOR_PROBE = "GetRobotSerial"
_SERIAL_REPLY = 2083


def _monitor_commands(ctx: CaseContext) -> None:
    # ERRATA-X-7: §3.1.2 says what the monitoring port sends, not whether it reads commands.
    driver = Driver(ctx)
    requirement = ctx.specs.requirements["PROTO-MONITOR-COMMANDS"]
    monitor = ctx.open_monitor()
    mark = monitor.send_raw(_MONITOR_PROBE.encode("ascii") + b"\x00")
    try:
        reply = monitor.wait_for({_SERIAL_REPLY}, timeout=driver.wait_s(EVENT_WAIT_S), since=mark)
        observed = f"{_MONITOR_PROBE} on the monitoring port was answered {reply.raw!r}"
    except DeadlineExceeded:
        observed = f"{_MONITOR_PROBE} on the monitoring port got no [{_SERIAL_REPLY}] within 1 s"
    still_open = not monitor.closed
    driver.report(
        Note(
            requirement=requirement.id,
            observed=f"{observed}; the connection {'stayed open' if still_open else 'was closed'}",
            message="whether commands sent on port 10001 are processed is not stated (recorded only)",
        )
    )


# Spellings beyond the plain decimals of the manual's examples (§3.1.3), sent to a harmless setter.
_SPELLINGS = ("1e2", "+100", "100.0000000000", "100.")


def _argument_numbers(ctx: CaseContext) -> None:
    driver = Driver(ctx)
    requirement = ctx.specs.requirements["PROTO-ARGUMENT-NUMBERS"]
    setter = ctx.specs.commands["SetTimeScaling"]
    original = driver.read_setting(setter)
    answers: list[str] = []
    try:
        for spelling in _SPELLINGS:
            exchange = driver.exchange(f"SetTimeScaling({spelling})")
            answers.append(
                f"{spelling} -> {exchange.message if exchange.message is not None else 'no reply'}"
            )
    finally:
        driver.restore_setting(setter, original)
    driver.report(
        Note(
            requirement=requirement.id,
            observed="; ".join(answers),
            message="exponent forms, a leading '+' and more than nine decimals are not documented "
            "(recorded only)",
        )
    )


def open_cases(specs: SpecSet) -> list[Case]:
    cases: list[Case] = []
    if "PROTO-MONITOR-COMMANDS" in specs.requirements:
        cases.append(
            make_case(
                specs,
                "PROTO-MONITOR-COMMANDS",
                "A query sent on the monitoring port: answered, ignored or refused (recorded only)",
                _monitor_commands,
                requirements=["ERRATA-X-7"],
                markers=["connection"],
                planned=[_MONITOR_PROBE],
            )
        )
    if "PROTO-ARGUMENT-NUMBERS" in specs.requirements and "SetTimeScaling" in specs.commands:
        cases.append(
            make_case(
                specs,
                "PROTO-ARGUMENT-NUMBERS",
                "Undocumented number spellings in arguments (exponent, '+', ten decimals): recorded only",
                _argument_numbers,
                markers=["command"],
                planned=[f"SetTimeScaling({spelling})" for spelling in _SPELLINGS],
            )
        )
    return cases
