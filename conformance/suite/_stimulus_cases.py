"""Messages and refusals only a physical condition causes, driven through the stimulus port.

Activation refused while the E-Stop is pressed ([1013]), drive overload ([3048]) and hard deceleration
([2226]) on the monitoring port, connections refused during a firmware upgrade ([3002]), and commands
refused while a condition holds (mastering lost [1024], tool firmware outdated [3039], variable store
unreadable [1550]). A stimulus the
endpoint does not offer skips the case (``stimulate``); a real robot without a stimulus rig never runs them.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING

from conformance.checks import (
    activation_refused,
    messages_of,
    payload_conforms,
    reply_as_documented,
    second_control_connection_refused,
    state_change_reported,
)
from conformance.suite._cases import make_case
from conformance.suite._driver import ACTIVATION_WAIT_S, EVENT_WAIT_S, Driver
from conformance.suite._errors import stimulate
from conformance.transport import DeadlineExceeded, LinkError, MonitoringChannel, ReceivedMessage

if TYPE_CHECKING:
    from conformance.engine import Case, CaseContext
    from conformance.spec import SpecSet


# ------------------------------------------------------------------------------ [1013] activation failed
def activation_refused_under_estop(ctx: CaseContext) -> None:
    """§3.3.3: after an E-Stop "you must first clear the E-Stop condition … Then, press the RESET button"
    before the motors can be reactivated: ActivateRobot meanwhile must fail. RC › ActivateRobot (p. 191):
    the failure is [1013][Activation failed.] (facts: "e.g. SWStop active"); another Table 1 error is our
    reading's alternative (a note), activating all the same is a deviation."""
    driver = Driver(ctx)
    code = driver.specs.codes[1013]
    driver.known_state(activated=True)
    mark = driver.control.mark()
    stimulate(driver, "estop 1")
    try:
        try:
            driver.wait_for({2004}, since=mark, timeout=EVENT_WAIT_S)
        except DeadlineExceeded:
            pass  # the [2004] is judged by SEQ-ESTOP
        exchange = driver.exchange("ActivateRobot()", timeout=ACTIVATION_WAIT_S)
        activated = driver.status().get("as") == 1
        driver.judge(
            activation_refused,
            code,
            exchange.message,
            activated,
            driver.specs.codes,
            "the E-Stop is pressed (§3.3.3)",
            exchange.transcript,
        )
    finally:
        for text in ("estop 0", "reset"):
            stimulate(driver, text)
        driver.known_state(activated=True)


# ------------------------------------------------------------------------------ refusals under a condition
def _refused_while(
    code_number: int, condition: str, command: str, activated: bool
) -> Callable[[CaseContext], None]:
    """While the stimulus ``condition`` holds, ``command`` is refused with [code] (Table 1)."""

    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        code = driver.specs.codes[code_number]
        driver.known_state(activated=activated)
        stimulate(driver, f"{condition} 1")
        try:
            exchange = driver.exchange(command, timeout=ACTIVATION_WAIT_S)
            sent = f"{command} while {condition} (Table 1: {code.title})"
            refused = {code_number}
            if not driver.judge(
                reply_as_documented, code.id, sent, exchange.message, refused, exchange.transcript
            ):
                if exchange.message is not None and exchange.code == code_number:
                    driver.judge(payload_conforms, exchange.message, code, exchange.transcript)
        finally:
            ctx.stimulus().send(f"{condition} 0", timeout=driver.wait_s())
            driver.known_state(activated=True)

    return run


# ------------------------------------------------------------------------------ monitoring-port states
def _monitor_messages(
    driver: Driver, monitor: MonitoringChannel, since: int, code: int, count: int
) -> list[ReceivedMessage]:
    """The first ``count`` [code] on the monitoring port after ``since`` (fewer at the deadline)."""
    try:
        window = monitor.wait_until(
            lambda messages: sum(1 for m in messages if m.code == code) >= count,
            timeout=driver.wait_s(EVENT_WAIT_S),
            since=since,
        )
    except DeadlineExceeded:
        window = monitor.since(since)
    return [m for m in window if m.code == code][:count]


def _state_case_body(
    code_number: int,
    stimuli: Sequence[tuple[str, tuple[str, ...]]],
    field: int,
    releases: Sequence[str],
) -> Callable[[CaseContext], None]:
    """Each stimulus gives [code] messages on the monitoring port (Table 3: a chg message of that port),
    one per value it lists, whose bodies conform and whose field ``field`` takes those values in order."""

    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        code = driver.specs.codes[code_number]
        driver.known_state(activated=True)
        monitor = ctx.open_monitor()
        try:
            for stimulus, values in stimuli:
                mark = monitor.mark()
                stimulate(driver, stimulus)
                seen = messages_of(_monitor_messages(driver, monitor, mark, code_number, len(values)))
                driver.judge(state_change_reported, code, field, values, seen, stimulus)
                for message in seen[: len(values)]:
                    driver.judge(payload_conforms, message, code, ())
        finally:
            for text in releases:
                try:
                    ctx.stimulus().send(text, timeout=driver.wait_s())
                except LinkError:
                    continue
            driver.known_state(activated=True)

    return run


# ------------------------------------------------------------------------------ [3002] firmware upgrade
def upgrade_refuses_connections(ctx: CaseContext) -> None:
    """Table 1 [3002][A firmware upgrade is in progress (connection refused).]: a new control connection
    during an upgrade gets [3002] and is closed (as [3001] is, §3.1.1)."""
    driver = Driver(ctx)
    requirement = "PROTO-CONTROL-UPGRADE-REFUSED"
    driver.known_state(activated=None)
    stimulate(driver, "firmware-upgrade 1")
    try:
        ctx.release_control()
        channel = ctx.open_control(read_banner=False)
        try:
            try:
                first = channel.wait_for(lambda _r: True, timeout=driver.wait_s(EVENT_WAIT_S)).message
            except (DeadlineExceeded, LinkError):
                first = None
            closed = channel.closed_by_peer(timeout=driver.wait_s(EVENT_WAIT_S))
        finally:
            channel.close()
        driver.judge(second_control_connection_refused, requirement, "", first, closed, refusal=3002)
    finally:
        ctx.stimulus().send("firmware-upgrade 0", timeout=driver.wait_s())
        driver.known_state(activated=True)


def stimulus_cases(specs: SpecSet) -> list[Case]:
    cases = [
        make_case(
            specs,
            "CODE-1013",
            "ActivateRobot while the E-Stop is pressed fails with [1013] (§3.3.3)",
            activation_refused_under_estop,
            requirements=["CMD-ActivateRobot"],
            markers=["safety"],
            needs=["stimulus", "stimulus:estop", "stimulus:reset"],
            planned=("stimulus estop 1",),
        ),
        make_case(
            specs,
            "CODE-3048",
            "A drive overload and its end give [3048] on the monitoring port (Table 3)",
            _state_case_body(
                3048, (("drive-overload 1", ("1",)), ("drive-overload 0", ("0",))), 0, ("drive-overload 0",)
            ),
            markers=["monitoring"],
            needs=["stimulus", "stimulus:drive-overload"],
            planned=("stimulus drive-overload 1",),
        ),
        make_case(
            specs,
            "CODE-2226",
            "A hard deceleration gives [2226] started (1) then finished (0) on the monitoring port (Table 3)",
            _state_case_body(2226, (("hard-deceleration", ("1", "0")),), 1, ()),
            markers=["monitoring"],
            needs=["stimulus", "stimulus:hard-deceleration"],
            planned=("stimulus hard-deceleration",),
        ),
        make_case(
            specs,
            "CODE-3002",
            "A control connection during a firmware upgrade gets [3002] and is closed (Table 1)",
            upgrade_refuses_connections,
            requirements=["PROTO-CONTROL-UPGRADE-REFUSED"],
            markers=["connection"],
            needs=["stimulus", "stimulus:firmware-upgrade"],
            planned=("stimulus firmware-upgrade 1",),
        ),
    ]
    cases += [
        make_case(
            specs,
            "CODE-1024",
            "A motion command while mastering is lost gets [1024] (Table 1)",
            _refused_while(1024, "mastering-lost", "MoveJointsRel(0,0,0,0)", activated=True),
            markers=["command"],
            needs=["motion", "stimulus", "stimulus:mastering-lost"],
            planned=("stimulus mastering-lost 1",),
        ),
        make_case(
            specs,
            "CODE-3039",
            "ActivateRobot while the external tool needs a firmware update gets [3039] (Table 1)",
            _refused_while(3039, "tool-firmware-outdated", "ActivateRobot()", activated=False),
            requirements=["CMD-ActivateRobot"],
            markers=["command"],
            needs=["deactivation", "stimulus", "stimulus:tool-firmware-outdated"],
            planned=("stimulus tool-firmware-outdated 1",),
        ),
        make_case(
            specs,
            "CODE-1550",
            "ListVariables while the variable store cannot be read gets [1550][errorMsg] (Table 1)",
            _refused_while(1550, "variable-store-fault", "ListVariables()", activated=False),
            requirements=["CMD-ListVariables"],
            markers=["command"],
            needs=["deactivation", "stimulus", "stimulus:variable-store-fault"],
            planned=("stimulus variable-store-fault 1",),
        ),
    ]
    numbers = (1013, 3048, 2226, 3002, 1024, 3039, 1550)
    return [case for case in cases if all(number in specs.codes for number in numbers)]
