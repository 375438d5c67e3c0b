"""One case per sequence of specs/safety.yaml (§3.3), driven through the stimulus port.

Each step's stimulus or command is followed by a wait for the messages the step expects (on the control
and monitoring ports), with a deadline: the wait ends as soon as they are all there. Then the [2007]
fields and the refusals the step lists are judged. Setup steps that fail make the case an error (the
sequence could not start); recovery steps run whatever happened and are never verdicts. Every stimulus
left active is released afterwards.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, NoReturn

from conformance.checks import (
    messages_of,
    refused_during_step,
    sequence_connection_closed,
    sequence_motion_stopped,
    sequence_step_conformance,
    status_after_command,
    values_of,
)
from conformance.engine import WAIT_SECONDS, SuiteError, Wait
from conformance.suite._cases import make_case
from conformance.suite._driver import REPLY_WAIT_S, Driver
from conformance.suite._errors import stimulate
from conformance.transport import (
    ControlChannel,
    DeadlineExceeded,
    LinkError,
    MonitoringChannel,
    ReceivedMessage,
)

if TYPE_CHECKING:
    from conformance.engine import Case, CaseContext
    from conformance.spec import ExpectedMessage, SequenceSpec, SpecSet, Step

#: How long a step may take to produce its messages (a reboot or a connection-drop detection is slow).
STEP_WAIT_S = WAIT_SECONDS[Wait.STEP]
#: How long the robot may take to close a connection the sequence says it closes (§3.3.6).
CLOSE_WAIT_S = WAIT_SECONDS[Wait.EVENT]
#: Before judging a standstill: time for a real robot to decelerate, then the gap between the samples
#: (counted in monitoring cycles).
STANDSTILL_SETTLE_S = 0.3
STANDSTILL_GAP_S = 0.2
#: Stimuli that assert a condition ("estop 1") and the command that releases it.
RELEASES = {
    "estop": "estop 0",
    "pstop1": "pstop1 0",
    "pstop2": "pstop2 0",
    "minor-error": "minor-error 0",
    "torque-limit": "torque-limit 0",
}


class _Observer:
    """Messages of a sequence on the control and the monitoring port, across reconnections."""

    def __init__(self, driver: Driver) -> None:
        self.driver = driver
        self.monitor: MonitoringChannel | None = None
        self._open_monitor()
        self.last_control: ControlChannel | None = self._control_if_open()

    def _open_monitor(self) -> None:
        try:
            self.monitor = self.driver.ctx.open_monitor()
        except LinkError:
            self.monitor = None

    def marks(self) -> tuple[ControlChannel | None, int, MonitoringChannel | None, int]:
        """Where the step starts on each port; a connection opened since the last step counts whole
        (what a robot sends on connection, e.g. [3086][2] after a drop, belongs to the step)."""
        control = self._control_if_open()
        fresh = control is not self.last_control
        self.last_control = control
        monitor = self.monitor
        return (
            control,
            0 if control is None or fresh else control.mark(),
            monitor,
            monitor.mark() if monitor is not None else 0,
        )

    def _control_if_open(self) -> ControlChannel | None:
        try:
            return self.driver.control
        except LinkError:
            return None

    def observed(
        self, start: tuple[ControlChannel | None, int, MonitoringChannel | None, int], port: str | None
    ) -> list[ReceivedMessage]:
        control_then, control_mark, monitor_then, monitor_mark = start
        received: list[ReceivedMessage] = []
        if port in (None, "control"):
            if control_then is not None:
                received += control_then.since(control_mark)
            current = self._control_if_open() if control_then is None or control_then.closed else control_then
            if current is not None and current is not control_then:
                received += current.since(0)
        if port in (None, "monitoring"):
            if monitor_then is not None:
                received += monitor_then.since(monitor_mark)
            if self.monitor is not None and self.monitor is not monitor_then:
                received += self.monitor.since(0)
        return sorted(received, key=lambda r: r.time)

    def wait_event(self, timeout: float) -> None:
        """Block until the monitoring port says something (it does every cycle), or reconnect it."""
        monitor = self.monitor
        if monitor is None or monitor.closed:
            self._open_monitor()
            if self.monitor is None:
                time.sleep(min(timeout, 0.2))  # the robot is rebooting: no event to wait for yet
            return
        try:
            monitor.wait_for(lambda _r: True, timeout=timeout, since=monitor.mark())
        except DeadlineExceeded:
            return
        except LinkError:
            self._open_monitor()


def _complete(step: Step, messages: Sequence[ReceivedMessage]) -> bool:
    expectation = step.expect
    if expectation is None:
        return True
    findings = sequence_step_conformance(
        [m for m in expectation.messages if not m.optional],
        messages_of(messages),
        expectation.any_order,
        "",
        "",
    )
    return not findings


Marks = tuple[ControlChannel | None, int, MonitoringChannel | None, int]


def _run_step(
    driver: Driver,
    observer: _Observer,
    sequence: SequenceSpec,
    step: Step,
    label: str,
    judged: bool,
    previous: Marks | None = None,
    deferred: list[_DeferredOptional] | None = None,
    history: Sequence[Marks] = (),
    recovering: bool = False,
) -> Marks:
    """Run one step; returns where it started. A step that only waits continues the previous window:
    what it waits for may already have come while the previous step's messages were awaited.

    The optional messages of a stimulus step are judged at the end of the sequence (``deferred``): a
    robot's reaction to a physical signal has no barrier, so only its later events bound the window.
    """
    if step.stimulus and driver.ctx.control_open:
        # The stimulus goes to another port than the commands before it: without a barrier it can
        # overtake them (a move still in flight when the connection is dropped leaves an idle robot,
        # and §3.3.6 then rightly sends no [3086][1]). Replies come in order on one connection, so
        # once the barrier is answered every earlier command has been received.
        _barrier(driver)
    start = previous if previous is not None and not step.stimulus and not step.send else observer.marks()
    since = step.expect.since_step if step.expect is not None else None
    # A window that opens at an earlier step (lint since-step-earlier): the manual places the message
    # after one of several steps (§3.3.11 "following a reset", ERRATA-I-42).
    window = history[since - 1] if judged and since is not None and since <= len(history) else start
    if not judged and _setup_by_state(driver, step):
        return start
    if step.stimulus:
        stimulate(driver, step.stimulus)
        _await_closed_connection(driver, step.stimulus)
    text = ""
    sent_on: ControlChannel | None = None
    if step.send:
        text = step.send if "(" in step.send else f"{step.send}()"
        sent_on = driver.control
        sent_on.send(text)
    expectation = step.expect
    if expectation is not None:
        deadline = time.monotonic() + driver.wait_s(STEP_WAIT_S)
        ports = {m.port for m in expectation.messages}
        port = ports.pop() if len(ports) == 1 else None
        while True:
            messages = observer.observed(window, port)
            if _complete(step, messages) or time.monotonic() >= deadline:
                break
            if sent_on is not None and sent_on.closed:
                # The robot closed the connection the command went out on (a drop, a watchdog expiry):
                # "sending reopens the control connection" — send it once more on the new one.
                sent_on = None
                driver.control.send(text)
            observer.wait_event(min(0.5, max(0.01, deadline - time.monotonic())))
        if step.send and any(m.optional for m in expectation.messages):
            _barrier(driver)
        messages = observer.observed(window, port)
        expected = expectation.messages
        if judged and step.stimulus and deferred is not None and any(m.optional for m in expected):
            deferred.append(_DeferredOptional(tuple(m for m in expected if m.optional), label, start, port))
            expected = tuple(m for m in expected if not m.optional)
        if judged:
            driver.judge(
                sequence_step_conformance,
                expected,
                messages_of(messages),
                expectation.any_order,
                sequence.id,
                label,
            )
        elif not recovering and not _complete(step, messages):
            # Recovery steps are never verdicts: an incomplete one only means the next step starts early.
            _setup_step_failed(driver, sequence, label, expectation.messages, messages)
    if not judged:
        return start
    if step.connection == "closed":
        _judge_closed(driver, sequence, label, start)
    if step.motion == "stopped":
        driver.judge(sequence_motion_stopped, _joint_samples(driver, observer), sequence.id, label)
    if step.status:
        driver.judge(
            status_after_command,
            driver.status_message(),
            dict(step.status),
            sequence.id,
            label,
        )
    for refusal in step.refused:
        text = refusal.send if "(" in refusal.send else f"{refusal.send}()"
        exchange = driver.exchange(text)
        driver.judge(
            refused_during_step, sequence.id, label, text, refusal.code, exchange.message, exchange.transcript
        )
    return start


#: Stimuli after which the robot closes the control connection: a reboot closes every connection
#: (§3.3.8), a dropped connection is closed by the robot (§3.3.6).
CLOSES_CONTROL = frozenset({"reboot", "drop-connection"})


def _await_closed_connection(driver: Driver, stimulus: str) -> None:
    """Wait (with a deadline) until the robot has closed the control connection the stimulus ends.

    Without it the next step may send on a connection that is about to close — through a proxy the
    close arrives a moment later — and lose the command with it. Whether the robot closes it at all is
    judged by the sequence's own expectations, so a deadline passing here is not a verdict.
    """
    if stimulus.split(" ", 1)[0] not in CLOSES_CONTROL:
        return
    channel = driver.ctx.control_if_open()
    if channel is not None:
        channel.closed_by_peer(driver.wait_s(STEP_WAIT_S))


def _judge_closed(driver: Driver, sequence: SequenceSpec, label: str, start: Marks) -> None:
    """§3.3.6 "the robot will drop the TCP connection": the connection the step started on is closed."""
    channel = start[0]
    waited = driver.wait_s(CLOSE_WAIT_S)
    closed = channel is None or channel.closed or channel.closed_by_peer(timeout=waited)
    driver.judge(sequence_connection_closed, closed, waited, sequence.id, label)


def _joint_samples(driver: Driver, observer: _Observer) -> list[list[float]]:
    """Joint positions of two [2026] (Table 3, periodic) a while apart, after the step's messages.

    The first is taken once a real robot has had the time to decelerate (STANDSTILL_SETTLE_S); a robot
    still moving then has not stopped "immediately" (§3.3.6). The time is counted in the robot's own
    monitoring cycles ([2230] end of cycle, at the interval it announces), never by a sleep.
    """
    samples: list[list[float]] = []
    monitor = observer.monitor
    if monitor is None or monitor.closed:
        return samples
    for span in (STANDSTILL_SETTLE_S, STANDSTILL_GAP_S):
        try:
            received = _after_cycles(driver, monitor, span)
        except (DeadlineExceeded, LinkError):
            return samples
        if received is None or received.message is None:
            return samples
        try:
            samples.append([float(value) for value in values_of(received.message)])
        except ValueError:
            return samples
    return samples


def _after_cycles(driver: Driver, monitor: MonitoringChannel, span_s: float) -> ReceivedMessage | None:
    """The last [2026] once the monitoring stream has run ``span_s`` seconds' worth of cycles."""
    interval = _monitoring_interval_s(driver)
    cycles = max(2, math.ceil(span_s / interval))
    mark = monitor.mark()
    window = monitor.wait_until(
        lambda messages: sum(1 for m in messages if m.code == 2230) >= cycles,
        timeout=driver.wait_s(REPLY_WAIT_S + cycles * interval),
        since=mark,
    )
    joints = [m for m in window if m.code == 2026]
    return joints[-1] if joints else None


def _monitoring_interval_s(driver: Driver) -> float:
    """The robot's monitoring interval (GetMonitoringInterval → [2116], seconds), else the default."""
    configured = driver.specs.robot.monitoring["interval"].default
    default = float(configured) if isinstance(configured, int | float) else 0.015
    exchange = driver.exchange("GetMonitoringInterval()")
    if exchange.message is None or exchange.message.code != 2116:
        return default
    try:
        value = float(values_of(exchange.message)[0])
    except (IndexError, ValueError):
        return default
    return value if value > 0 else default


#: Set-up steps whose goal is a state: they are judged by the state they leave, as the driver's own
#: set-ups are (a wrong reply is recorded once; a state not reached blocks the case).
_STATE_STEPS: dict[str, Callable[[Driver], object]] = {
    "ActivateRobot()": Driver.activate,
    "DeactivateRobot()": Driver.deactivate,
    "ResetError()": Driver.reset_error,
    "ResumeMotion()": Driver.resume,
    "ClearMotion()": Driver.clear_motion,
}


def _setup_by_state(driver: Driver, step: Step) -> bool:
    """Run a plain set-up command step through the driver's set-up by state; False for other steps."""
    if step.stimulus or not step.send or step.status or step.refused:
        return False
    text = step.send if "(" in step.send else f"{step.send}()"
    setup = _STATE_STEPS.get(text)
    if setup is None:
        return False
    setup(driver)
    return True


def _setup_step_failed(
    driver: Driver,
    sequence: SequenceSpec,
    label: str,
    expected: Sequence[ExpectedMessage],
    messages: Sequence[ReceivedMessage],
) -> NoReturn:
    """A set-up step of the sequence did not produce what the chapter says: the endpoint's deviation
    when it is alive (the sequence cannot go on: its case ends on it), the link's failure otherwise."""
    driver.ctx.judge_silence(SuiteError(f"{sequence.id}: {label}"))
    alive = driver.ctx.probe_alive()
    if alive is None:
        raise SuiteError(f"{sequence.id}: {label} did not produce {[m.code for m in expected]}")
    required = [m for m in expected if not m.optional]
    driver.judge(
        sequence_step_conformance,
        required,
        messages_of(messages),
        True,
        sequence.id,
        label,
    )
    if not driver.ctx.deviations:  # judged complete after all (a late message): go on is not possible
        raise SuiteError(f"{sequence.id}: {label} did not complete in time")
    driver.ctx.block(
        f"sequence-setup:{sequence.id}",
        sequence.id,
        f"{label} did not produce {[m.code for m in required]}",
    )


@dataclass(frozen=True)
class _DeferredOptional:
    """Optional messages of a stimulus step, judged once the sequence's later steps have happened."""

    messages: tuple[ExpectedMessage, ...]
    label: str
    start: Marks
    port: str | None


def _judge_deferred(
    driver: Driver, observer: _Observer, sequence: SequenceSpec, deferred: list[_DeferredOptional]
) -> None:
    for item in deferred:
        driver.judge(
            sequence_step_conformance,
            item.messages,
            messages_of(observer.observed(item.start, item.port)),
            True,
            sequence.id,
            item.label,
        )


def _barrier(driver: Driver) -> None:
    """Wait until the robot has answered everything sent before (SyncCmdQueue): an optional reply such
    as [2043] to ResumeMotion is then judged present or absent, never by how fast it came."""
    try:
        driver.barrier(driver.control.mark())
    except LinkError:
        return  # no barrier (a connection lost, a robot that does not answer): the window stays as it is


def _describe(step: Step, index: int) -> str:
    what = step.stimulus or step.send or "wait"
    return f"step {index} ({what})"


def _needs(specs: SpecSet, sequence: SequenceSpec) -> list[str]:
    needs = [need for need in sequence.needs]
    for step in sequence.all_steps():
        for text in [step.send or "", *(refusal.send for refusal in step.refused)]:
            command = specs.command(text) if text and _known(specs, text) else None
            if command is not None and (command.execution == "queued" or command.category == "motion"):
                needs.append("motion")
    if any(need.startswith("stimulus:") for need in needs):
        needs.append("stimulus")
    return sorted(set(needs))


def _known(specs: SpecSet, text: str) -> bool:
    try:
        specs.command(text)
    except KeyError:
        return False
    return True


def sequence_case(specs: SpecSet, sequence: SequenceSpec) -> Case:
    def run(ctx: CaseContext) -> None:
        driver = Driver(ctx)
        driver.known_state(activated=True)
        observer = _Observer(driver)
        asserted: list[str] = []
        try:
            for index, step in enumerate(sequence.setup, start=1):
                if step.stimulus:
                    asserted.append(step.stimulus)  # released afterwards even if the set-up stops here
                _run_step(driver, observer, sequence, step, f"setup {_describe(step, index)}", judged=False)
            marks: Marks | None = None
            deferred: list[_DeferredOptional] = []
            history: list[Marks] = []
            for index, step in enumerate(sequence.steps, start=1):
                if step.stimulus:
                    asserted.append(step.stimulus)
                label = _describe(step, index)
                marks = _run_step(driver, observer, sequence, step, label, True, marks, deferred, history)
                history.append(marks)
            _judge_deferred(driver, observer, sequence, deferred)
        finally:
            _recover(driver, observer, sequence, asserted)

    stimuli = [need.split(":", 1)[1] for need in sequence.needs if need.startswith("stimulus:")]
    return make_case(
        specs,
        sequence.id,
        sequence.title,
        run,
        requirements=list(sequence.errata),
        section=sequence.section,
        markers=["safety"],
        needs=_needs(specs, sequence),
        planned=tuple(f"stimulus {name}" for name in stimuli),
        budget_s=60.0,
    )


def _recover(driver: Driver, observer: _Observer, sequence: SequenceSpec, asserted: list[str]) -> None:
    """Recovery steps (never verdicts), then release every stimulus still asserted, then a known state."""
    for step in sequence.recovery:
        try:
            _run_step(driver, observer, sequence, step, "recovery", judged=False, recovering=True)
        except (SuiteError, LinkError):
            continue
    releases = [
        RELEASES[s.split(" ", 1)[0]] for s in asserted if s.split(" ", 1)[0] in RELEASES and s.endswith(" 1")
    ]
    if releases or asserted:
        for text in [*releases, "reset"]:
            try:
                driver.ctx.stimulus().send(text, timeout=driver.wait_s(REPLY_WAIT_S))
            except LinkError:
                continue
    for text in ("ConnectionWatchdog(0)", "ResetError()", "ResumeMotion()"):
        try:
            driver.exchange(text)
        except LinkError:
            continue
    driver.known_state(activated=True)


def sequence_cases(specs: SpecSet) -> list[Case]:
    return [sequence_case(specs, sequence) for sequence in specs.sequences.values()]
