"""Connection and framing cases: banners, one control client, several monitoring clients, terminators,
the silent prefix, over-long commands, the bare-name form, unknown and malformed commands (§3, §3.1)."""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from typing import TYPE_CHECKING

from conformance.checks import (
    ExpectedMessage,
    Note,
    banner_received,
    equivalent_reply,
    message_framing,
    message_not_sent,
    messages_of,
    overlong_command_rejected,
    reply_as_documented,
    second_control_connection_refused,
    sequence_step_conformance,
    status_after_command,
    syntax_error_rejected,
    unknown_command_rejected,
    variant_handled,
)
from conformance.engine import WAIT_SECONDS, Wait
from conformance.suite._cases import make_case, rule
from conformance.suite._driver import EVENT_WAIT_S, Driver
from conformance.transport import ControlChannel, DeadlineExceeded, LinkError, MonitoringChannel

if TYPE_CHECKING:
    from conformance.engine import Case, CaseContext
    from conformance.protocol import RobotMessage
    from conformance.spec import SpecSet

#: How long a new connection may take to say something (banner) before it counts as silent.
FIRST_MESSAGE_WAIT_S = WAIT_SECONDS[Wait.FIRST_MESSAGE]
UNKNOWN_COMMAND = "MecaConformanceNoSuchCommand()"
#: §3.1.3 / Table 1 [1002]: a parenthesis omitted (GetJointLimits runs in any state, changes nothing).
SYNTAX_ERROR = "GetJointLimits(1"


#: Table 3: [2230][t] closes each monitoring cycle.
END_OF_CYCLE = 2230


def _raw_control(driver: Driver) -> ControlChannel:
    """A control connection that does not wait for the banner (to observe what comes first)."""
    return driver.ctx.open_control(read_banner=False)


def _first_message(channel: ControlChannel | MonitoringChannel, timeout: float) -> RobotMessage | None:
    try:
        return channel.wait_for(lambda _r: True, timeout=timeout).message
    except (DeadlineExceeded, LinkError):
        return None


def _require_alive(driver: Driver, channel: ControlChannel | None, port: str) -> None:
    """Silence on a new connection is the endpoint's deviation only when it is provably alive: it
    answers a command on that connection, or the liveness probe. Otherwise the link failed."""
    driver.ctx.judge_silence(LinkError(f"nothing on a new {port} connection"))
    if channel is not None and not channel.closed:
        try:
            mark = channel.send("GetStatusRobot()")
            channel.wait_for(lambda _r: True, timeout=driver.ctx.wait(Wait.LIVENESS), since=mark)
            return
        except LinkError:
            pass
    if driver.ctx.probe_alive() is None:
        raise LinkError(f"the endpoint sent nothing on a new {port} connection and answers nothing else")


def _received_bytes(driver: Driver, mark: int, channel: str, port: int) -> bytes:
    return b"".join(
        e.data
        for e in driver.transcript_since(mark)
        if e.channel == channel and e.direction == "rx" and e.port == port
    )


def banner_control_case(specs: SpecSet) -> Case:
    requirement, section = rule(specs, "PROTO-BANNER")

    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        ctx.release_control()
        mark = ctx.recorder.mark()
        channel = _raw_control(driver)
        try:
            first = _first_message(channel, driver.wait_s(FIRST_MESSAGE_WAIT_S))
            stream = _received_bytes(driver, mark, "control", ctx.target.control_port)
            transcript = driver.transcript_since(mark)
            driver.judge(message_framing, stream, "control", transcript)
            if first is None and b"[3000]" in stream and ctx.deviations:
                return  # a banner that is there but not NUL-terminated: the framing deviation says it
            if first is None and not stream:
                _require_alive(driver, channel, "control")
            driver.judge(banner_received, requirement, section, "control", first, None, transcript)
            _banner_text_note(driver, first)
            if first is not None and first.code == 3000:
                # Table 2: "Sent only at initial connection" — not again on the same connection.
                exchange = driver.exchange("GetStatusRobot()", channel=channel)
                # Every [3000] of the connection after the first: one right behind the first is
                # already buffered before the exchange, so the exchange's window alone would miss it.
                later = messages_of(channel.messages)[1:]
                driver.judge(
                    message_not_sent,
                    [ExpectedMessage(3000)],
                    later,
                    requirement,
                    "again on the same control connection",
                    exchange.transcript,
                )
        finally:
            channel.close()

    return make_case(
        specs,
        "PROTO-BANNER/control",
        "A new control connection gets the banner [3000] first, once",
        run,
        requirements=["PROTO-BANNER-FIRST", "PROTO-BANNER-TEXT", "PROTO-MESSAGE-NUL", "PROTO-CONTROL-PORT"],
        markers=["connection"],
    )


def _banner_text_note(driver: Driver, first: RobotMessage | None) -> None:
    pattern = driver.specs.robot.banner
    if first is None or first.code != 3000 or pattern is None:
        return
    if not driver.specs.robot.banner_matches(first.body):
        requirement = "PROTO-BANNER-TEXT"
        driver.report(
            Note(
                requirement=requirement,
                observed=str(first),
                message=f"banner text does not match {pattern!r}",
            )
        )


def banner_monitoring_case(specs: SpecSet) -> Case:
    requirement, section = rule(specs, "PROTO-BANNER")

    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        mark = ctx.recorder.mark()
        monitor = ctx.open_monitor()
        first = _first_message(monitor, driver.wait_s(FIRST_MESSAGE_WAIT_S))
        try:
            monitor.wait_until(
                lambda ms: sum(1 for m in ms if m.code == 2230) >= 2, timeout=driver.wait_s(EVENT_WAIT_S)
            )
        except DeadlineExceeded:
            pass  # framing and period are judged below and by the monitoring cases
        stream = _received_bytes(driver, mark, "monitor", ctx.target.monitor_port)
        transcript = driver.transcript_since(mark)
        driver.judge(message_framing, stream, "monitor", transcript)
        if first is None and b"[3000]" in stream and ctx.deviations:
            return  # a banner that is there but not NUL-terminated: the framing deviation says it
        if first is None and not stream:
            _require_alive(driver, None, "monitoring")
        driver.judge(banner_received, requirement, section, "monitoring", first, None, transcript)
        _banner_text_note(driver, first)

    return make_case(
        specs,
        "PROTO-BANNER/monitoring",
        "A new monitoring connection gets the banner [3000] first",
        run,
        requirements=["PROTO-BANNER-FIRST", "PROTO-MESSAGE-NUL", "PROTO-MONITOR-PORT"],
        markers=["connection", "monitoring"],
    )


def _working_control(driver: Driver) -> ControlChannel:
    """A control connection that answers GetStatusRobot, retried while the robot may still hold the
    connection just released (§3.1.1: it takes one client; it notices a closed one a moment later).

    The retries are bounded by the connect timeout; their back-off decides no verdict.
    """
    deadline = time.monotonic() + driver.ctx.connect_timeout
    pause = 0.02
    while True:
        channel = driver.ctx.open_control()
        try:
            driver.exchange("GetStatusRobot()", channel=channel)
            return channel
        except LinkError:
            channel.close()
            if time.monotonic() + pause > deadline:
                raise
        threading.Event().wait(pause)
        pause = min(pause * 2, 0.5)


def second_control_case(specs: SpecSet) -> Case:
    requirement, section = rule(specs, "PROTO-CONTROL-SECOND-REFUSED")
    single = "PROTO-CONTROL-SINGLE"

    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        ctx.release_control()
        # The first connection works before the attempt: a failure afterwards is then the endpoint's
        # answer to the second connection, not a link that was already broken (an error, not a deviation).
        first = _working_control(driver)
        mark = ctx.recorder.mark()
        second = _raw_control(driver)
        try:
            message = _first_message(second, driver.wait_s(FIRST_MESSAGE_WAIT_S))
            closed = second.closed_by_peer(timeout=driver.wait_s(FIRST_MESSAGE_WAIT_S))
            driver.judge(
                second_control_connection_refused,
                requirement,
                section,
                message,
                closed,
                driver.transcript_since(mark),
            )
        finally:
            second.close()
        try:
            answer = driver.exchange("GetStatusRobot()", channel=first).message
            observed = str(answer) if answer is not None else "no reply"
        except LinkError as error:
            answer, observed = None, f"no reply ({error})"
        if answer is not None and answer.code == 2007:
            return
        if not first.closed:
            # Silent rather than closed: blame the endpoint only if it is still there for a new client.
            first.close()
            probe = _raw_control(driver)
            if _first_message(probe, driver.wait_s(FIRST_MESSAGE_WAIT_S)) is None:
                raise LinkError(f"the endpoint stopped answering altogether ({observed})")
            probe.close()
        sent = "GetStatusRobot() on the first control connection after a second one was attempted"
        driver.judge(reply_as_documented, single, sent, answer, {2007})

    return make_case(
        specs,
        "PROTO-CONTROL-SECOND-REFUSED",
        "A second control connection gets [3001] and is closed; the first keeps working",
        run,
        requirements=["PROTO-CONTROL-SINGLE", "CODE-3001"],
        markers=["connection"],
    )


def multiple_monitoring_case(specs: SpecSet) -> Case:
    requirement = "PROTO-MONITOR-MULTIPLE"

    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        monitors = [ctx.open_monitor() for _ in range(3)]
        for index, monitor in enumerate(monitors, start=1):
            try:
                messages = monitor.wait_until(
                    lambda ms: any(m.code == 3000 for m in ms) and sum(1 for m in ms if m.code == 2230) >= 2,
                    timeout=driver.wait_s(EVENT_WAIT_S),
                )
            except DeadlineExceeded:
                messages = monitor.messages
            served = messages_of(messages)
            step = f"monitoring connection {index} of 3 at once: the banner and two cycles"
            expected = [ExpectedMessage(3000), ExpectedMessage(END_OF_CYCLE), ExpectedMessage(END_OF_CYCLE)]
            driver.judge(sequence_step_conformance, expected, served, True, requirement, step)

    return make_case(
        specs,
        "PROTO-MONITOR-MULTIPLE",
        "Three monitoring connections at once each get the banner and the periodic stream",
        run,
        markers=["connection", "monitoring"],
    )


def _reference_pair(
    specs: SpecSet,
    case_id: str,
    title: str,
    variants: list[tuple[str, str, bytes]],
    requirements: list[str] | None = None,
    *,
    replies_by: str | None = None,
) -> Case:
    """Canonical command vs its variants (text, label, terminator): the replies must be equivalent.

    With ``replies_by`` the case's own requirement demands only that the variant is handled (not refused
    as unknown or malformed) and the equivalence of the replies is judged on ``replies_by`` (an open rule
    where no source states it, ERRATA-R-10).
    """
    requirement = case_id.split("/", 1)[0]
    same_replies = replies_by if replies_by else requirement

    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        driver.known_state(activated=None)
        for canonical, variant, terminator in variants:
            reference = driver.exchange(canonical)
            observed = driver.exchange(variant, terminator=terminator)
            label = f"{variant!r} terminated by {terminator!r}"
            if replies_by:
                driver.judge(
                    variant_handled,
                    requirement,
                    label,
                    reference.message,
                    observed.message,
                    observed.transcript,
                )
            driver.judge(
                equivalent_reply,
                same_replies,
                label,
                reference.message,
                observed.message,
                observed.transcript,
            )

    extra = [replies_by] if replies_by else []
    return make_case(
        specs, case_id, title, run, requirements=[*(requirements or []), *extra], markers=["connection"]
    )


def unknown_command_case(specs: SpecSet) -> Case:
    requirement = "PROTO-UNKNOWN-COMMAND"
    on_receipt = "PROTO-ERROR-MODE-REJECTED-ON-RECEIPT-NO-ERROR"

    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        driver.known_state(activated=None)
        exchange = driver.exchange(UNKNOWN_COMMAND)
        driver.judge(
            unknown_command_rejected,
            UNKNOWN_COMMAND,
            exchange.message,
            requirement,
            exchange.transcript,
        )
        driver.judge(
            status_after_command,
            driver.status_message(),
            {"es": 0},
            on_receipt,
            UNKNOWN_COMMAND,
        )

    return make_case(
        specs,
        "PROTO-UNKNOWN-COMMAND",
        "An unknown command is answered [1001] and does not put the robot in error",
        run,
        requirements=["CODE-1001", "PROTO-ERROR-MODE-REJECTED-ON-RECEIPT-NO-ERROR"],
        markers=["connection", "code"],
    )


def syntax_error_case(specs: SpecSet) -> Case:
    requirement = "PROTO-SYNTAX-ERROR"

    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        driver.known_state(activated=None)
        exchange = driver.exchange(SYNTAX_ERROR)
        driver.judge(syntax_error_rejected, SYNTAX_ERROR, exchange.message, requirement, exchange.transcript)

    return make_case(
        specs,
        "PROTO-SYNTAX-ERROR",
        "A command with a missing parenthesis is answered [1002]",
        run,
        requirements=["CODE-1002"],
        markers=["connection", "code"],
    )


def overlong_case(specs: SpecSet) -> Case:
    limit = int(str(specs.protocol.framing.get("max_command_length", 4096)))

    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        driver.known_state(activated=None)
        # The limit is the emulator's own choice (protocol.yaml framing); against other endpoints the
        # result is informational (PROTO-MAX-LENGTH is open, ERRATA-X-1).
        judged = "CODE-3003" if ctx.target.emulated else "PROTO-MAX-LENGTH"
        requirement = judged
        text = "X" * (limit + 64)
        exchange = driver.exchange(text)
        driver.judge(overlong_command_rejected, len(text), exchange.message, requirement, exchange.transcript)
        after = driver.exchange("GetStatusRobot()")
        sent = "GetStatusRobot() after an over-long command"
        driver.judge(reply_as_documented, requirement, sent, after.message, {2007}, after.transcript)

    return make_case(
        specs,
        "PROTO-MAX-LENGTH",
        f"A command of more than {limit} characters is answered [3003]",
        run,
        requirements=["CODE-3003"],
        markers=["connection", "code"],
    )


def empty_frame_case(specs: SpecSet) -> Case:
    requirement = "PROTO-EMPTY-FRAME"

    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        driver.known_state(activated=None)
        mark = driver.control.send_raw(b"\x00")
        window = driver.barrier(mark)
        codes = [m.code for m in window]
        if codes not in ([], [1001]):
            driver.report(
                Note(
                    requirement=requirement,
                    observed=f"codes {codes}",
                    message="a lone NUL got something else than nothing or [1001]",
                )
            )

    return make_case(
        specs,
        "PROTO-EMPTY-FRAME",
        "A lone NUL gets no reply or [1001]",
        run,
        markers=["connection"],
    )


def command_case_case(specs: SpecSet) -> Case:
    requirement = "PROTO-COMMAND-CASE"

    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        driver.known_state(activated=None)
        exchange = driver.exchange("getstatusrobot()")
        driver.report(
            Note(
                requirement=requirement,
                observed=str(exchange.message) if exchange.message else "no reply",
                message="reply to the name in lower case (case sensitivity is not stated)",
            )
        )

    return make_case(
        specs, "PROTO-COMMAND-CASE", "A name in another case (recorded only)", run, markers=["connection"]
    )


def argument_blanks_case(specs: SpecSet) -> Case:
    """§3.1.3 / MC introduction: arguments "separated by commas and spaces (optional)"."""
    requirement = "PROTO-COMMAND-SYNTAX"

    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        driver.known_state(activated=None)
        before = driver.exchange("GetRealTimeMonitoring()").message
        previous = before.body if before is not None and before.code == 2117 else ""
        try:
            reference = driver.exchange("SetRealTimeMonitoring(2200,2201)")
            observed = driver.exchange("SetRealTimeMonitoring(2200, 2201)")
            driver.judge(
                equivalent_reply,
                requirement,
                "arguments with a blank after the comma",
                reference.message,
                observed.message,
                observed.transcript,
                same_values=True,
            )
        finally:
            driver.exchange(f"SetRealTimeMonitoring({previous.replace(' ', '')})")

    return make_case(
        specs,
        "PROTO-COMMAND-SYNTAX",
        "A blank after a comma between arguments is accepted",
        run,
        markers=["connection"],
    )


CONNECTION_CASES: tuple[Callable[[SpecSet], Case], ...] = (
    banner_control_case,
    banner_monitoring_case,
    second_control_case,
    multiple_monitoring_case,
    unknown_command_case,
    syntax_error_case,
    overlong_case,
    empty_frame_case,
    command_case_case,
    argument_blanks_case,
)


def connection_cases(specs: SpecSet) -> list[Case]:
    cases = [factory(specs) for factory in CONNECTION_CASES]
    cases.append(
        _reference_pair(
            specs,
            "PROTO-TERMINATOR-NUL",
            "A NUL-terminated command is handled (the canonical form)",
            [("GetStatusRobot()", "GetStatusRobot()", b"\x00")],
        )
    )
    cases.append(
        _reference_pair(
            specs,
            "PROTO-TERMINATOR-EOL/lf",
            "A command terminated by LF gets the same reply as with NUL",
            [
                ("GetStatusRobot()", "GetStatusRobot()", b"\n"),
                ("GetJointLimits(1)", "GetJointLimits(1)", b"\n"),
            ],
        )
    )
    cases.append(
        _reference_pair(
            specs,
            "PROTO-TERMINATOR-EOL/crlf",
            "A command terminated by CR LF gets the same reply as with NUL (informational, ERRATA-R-10)",
            [
                ("GetStatusRobot()", "GetStatusRobot()", b"\r\n"),
                ("GetJointLimits(1)", "GetJointLimits(1)", b"\r\n"),
            ],
            replies_by="PROTO-TERMINATOR-CRLF",
        )
    )
    cases.append(
        _reference_pair(
            specs,
            "PROTO-SILENT-PREFIX",
            "A command with the silent prefix '-' is handled (the same reply is informational)",
            [
                ("GetStatusRobot()", "-GetStatusRobot()", b"\x00"),
                ("GetJointLimits(1)", "-GetJointLimits(1)", b"\x00"),
            ],
            replies_by="PROTO-SILENT-PREFIX-REPLIES",
        )
    )
    cases.append(
        _reference_pair(
            specs,
            "PROTO-COMMAND-NO-PARENS",
            "A command without arguments sent without parentheses gets the same reply",
            [
                ("GetStatusRobot()", "GetStatusRobot", b"\x00"),
                ("GetRobotSerial()", "GetRobotSerial", b"\x00"),
            ],
        )
    )
    return cases
