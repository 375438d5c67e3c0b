"""How a case talks to the endpoint: exchanges closed by a barrier, the reply among them, the robot's
state, bringing it to a known state between cases, and snapshots of settings to restore.

No fixed sleep decides anything here: every wait is for an endpoint event ([2000], [2004], [2043],
[3030] …) or for a barrier (``SyncCmdQueue(n)`` answered ``[2097][n]``), each with a deadline.
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Iterable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, NoReturn, ParamSpec

from conformance.checks import (
    STATUS_FIELDS,
    Check,
    Deviation,
    Finding,
    Note,
    alternate_codes,
    check_enabled,
    generic_codes,
    payload_conforms,
    reply_as_documented,
    select_checks,
    setting_value_conforms,
    soften_open,
    values_of,
)
from conformance.engine import WAIT_SECONDS, BarrierMode, SuiteError, Wait
from conformance.engine._wording import shown_message
from conformance.protocol import RobotMessage, parse_float
from conformance.spec import load_specs
from conformance.transcript import TranscriptEntry
from conformance.transport import DeadlineExceeded, ReceivedMessage

P = ParamSpec("P")

if TYPE_CHECKING:
    from conformance.engine import CaseContext
    from conformance.spec import CommandSpec, SpecSet
    from conformance.transport import ControlChannel

#: Messages that arrive on the control port on their own, never as the reply to a command: the events
#: of specs/states.yaml (the suite's own specs: the consumers of this name hold no SpecSet).
ASYNCHRONOUS_CODES = load_specs().state_model.event_codes
#: Default wait for a reply or a barrier (standard profile, seconds; engine/_waits.py is the table).
REPLY_WAIT_S = WAIT_SECONDS[Wait.REPLY]
#: Activation and deactivation move brakes and power stages: a real robot takes a few seconds.
ACTIVATION_WAIT_S = WAIT_SECONDS[Wait.ACTIVATION]
#: A state or event message a command causes.
EVENT_WAIT_S = WAIT_SECONDS[Wait.EVENT]
#: The end of a suite move, and the queue flood's barrier.
MOTION_WAIT_S = WAIT_SECONDS[Wait.MOTION]
#: Set-up goals remembered for the run when the endpoint cannot be brought to them (RunMemory).
STATUS_GOAL = "readable-status"
COMMANDS_GOAL = "commands-answered"
ACTIVATED_GOAL = "activated"
DEACTIVATED_GOAL = "deactivated"
NO_ERROR_GOAL = "out-of-error"
READY_GOAL = "ready-to-move"


@dataclass(frozen=True)
class Exchange:
    """A command as sent, every message up to the barrier after it, and the reply among them."""

    text: str
    messages: tuple[ReceivedMessage, ...]
    reply: ReceivedMessage | None
    transcript: tuple[TranscriptEntry, ...]

    @property
    def message(self) -> RobotMessage | None:
        return None if self.reply is None else self.reply.message

    @property
    def code(self) -> int | None:
        return None if self.reply is None else self.reply.code

    def robot_messages(self) -> list[RobotMessage]:
        return [m.message for m in self.messages if m.message is not None]


def reply_candidates(specs: SpecSet, command: CommandSpec | None) -> frozenset[int]:
    """Codes that can be the reply to ``command``: its own, generic ones, alternates, every Table 1 error.

    Asynchronous messages (checkpoints, EOB/EOM, safety states) are never the reply unless the command's
    own ``replies`` name them (GetSafetyStopStatus, GetTorqueLimitsStatus).
    """
    errors = {code for code, spec in specs.codes.items() if "error" in spec.tables}
    if command is None:
        return frozenset(errors)
    own = set(command.replies) | set(command.errors) | set(command.other_robot_replies)
    others = set(generic_codes(command, specs.robot.serves)) | set(alternate_codes(command, specs.codes))
    return frozenset(own | ((others | errors) - ASYNCHRONOUS_CODES))


def documented_reply_codes(specs: SpecSet) -> frozenset[int]:
    """Every code commands.yaml names as a command's reply (documented on the control port)."""
    return frozenset(code for command in specs.commands.values() for code in command.replies)


def background_codes(specs: SpecSet) -> frozenset[int]:
    """Codes a robot may send on its own on the control port: state (chg) and periodic (prd) messages."""
    return frozenset(code for code, spec in specs.codes.items() if spec.chg or spec.prd) | ASYNCHRONOUS_CODES


def pick_reply(
    messages: Iterable[ReceivedMessage], candidates: Collection[int], background: Collection[int] = ()
) -> ReceivedMessage | None:
    """The reply among ``messages``: the first candidate code, else the first non-asynchronous message."""
    window = list(messages)
    for received in window:
        if received.code in candidates:
            return received
    for received in window:
        if received.code is None or (
            received.code not in ASYNCHRONOUS_CODES and received.code not in background
        ):
            return received
    return None


def _status_text(values: dict[str, int]) -> str:
    return ", ".join(f"{name}={value}" for name, value in values.items()) or "unreadable"


def _activated(wanted: bool) -> Callable[[dict[str, int]], bool]:
    return lambda values: values.get("as") == (1 if wanted else 0)


def _readback_tolerance(values: Sequence[str]) -> float:
    """How far two readbacks of one setting may differ: 1e-4 of the largest value (at least 1e-4), the
    readback's rounding."""
    largest = 1.0
    for value in values:
        number = parse_float(value)
        if number is not None:
            largest = max(largest, abs(number))
    return 1e-4 * largest


def _leading_status(message: RobotMessage) -> dict[str, int]:
    """The [2007] fields that are integers, in documented order (a short status keeps what it has)."""
    values: dict[str, int] = {}
    for name, text in zip(STATUS_FIELDS, values_of(message), strict=False):
        try:
            values[name] = int(text)
        except ValueError:
            break
    return values


class Driver:
    """The suite's hands on the endpoint during one case (wraps the :class:`CaseContext`)."""

    def __init__(self, ctx: CaseContext) -> None:
        self.ctx = ctx
        self.specs: SpecSet = ctx.specs
        selection = ctx.options.checks
        self._selection = None if selection is None else select_checks(selection)

    # ------------------------------------------------------------------ time
    def wait_s(self, seconds: float = REPLY_WAIT_S) -> float:
        return self.ctx.timeout(seconds)

    @property
    def control(self) -> ControlChannel:
        return self.ctx.control

    def transcript_since(self, mark: int) -> tuple[TranscriptEntry, ...]:
        return self.ctx.recorder.since(mark)

    # ------------------------------------------------------------------ verdicts
    def judge(self, check: Check[P], *args: P.args, **kwargs: P.kwargs) -> list[Finding]:
        """Apply a registered check (unless the run's selection leaves it out) and report its findings.

        The arguments are type-checked against the check's own signature. Deviations on requirements
        whose kind is ``open`` become notes (the sources leave them open); so do all findings on a
        command entry marked ``open`` in commands.yaml. A finding on a requirement the check does not
        declare it judges is the suite's defect (``SuiteError``), never the endpoint's.
        """
        if not self.check_selected(check.name):
            return []
        findings = self._apply(check, check(*args, **kwargs))
        if findings:
            self.ctx.report(*findings)
        return findings

    def judge_once(self, key: str, check: Check[P], *args: P.args, **kwargs: P.kwargs) -> list[Finding]:
        """As :meth:`judge`, for a path many cases share (set-ups, the barrier): what the check finds is
        reported the first time only, under ``key``, for the whole run."""
        if not self.check_selected(check.name) or self.ctx.memory.seen(key):
            return []
        findings = self._apply(check, check(*args, **kwargs))
        if findings:
            self.ctx.report_once(key, *findings)
        return findings

    def _apply(self, check: Check[P], found: list[Finding]) -> list[Finding]:
        stray = sorted({f.requirement for f in found if not check.judges_requirement(f.requirement)})
        if stray:
            raise SuiteError(f"check {check.name} reported on {', '.join(stray)}, which it does not judge")
        return [self._open_command(f) for f in soften_open(found, self.specs.requirements)]

    def check_selected(self, name: str) -> bool:
        """True when the run's check selection (``--checks`` / ``--exclude-checks``) includes ``name``."""
        return check_enabled(name, self._selection)

    def _open_command(self, finding: Finding) -> Finding:
        if not isinstance(finding, Deviation) or not finding.requirement.startswith("CMD-"):
            return finding
        command = self.specs.commands.get(finding.requirement[4:].split("/", 1)[0])
        if command is None or not command.open:
            return finding
        return Note(
            requirement=finding.requirement,
            observed=finding.observed,
            message=f"{finding.message} (the manual does not say how an MCS500 behaves here: expected by our "
            f"reading {finding.expected})",
        )

    def report(self, *findings: Finding) -> None:
        softened = [self._open_command(f) for f in soften_open(findings, self.specs.requirements)]
        if softened:
            self.ctx.report(*softened)

    def exercise(self, *requirements: str) -> None:
        self.ctx.exercise(*requirements)

    # ------------------------------------------------------------------ exchanges
    def command_spec(self, text: str) -> CommandSpec | None:
        """The command ``text`` names (names compared without case when no entry matches exactly)."""
        from conformance.spec import command_name_of

        name = command_name_of(text)
        command = self.specs.commands.get(name)
        if command is None:
            lowered = {key.lower(): spec for key, spec in self.specs.commands.items()}
            command = lowered.get(name.lower())
        return command

    def exchange(
        self,
        text: str,
        *,
        timeout: float = REPLY_WAIT_S,
        terminator: bytes = b"\x00",
        channel: ControlChannel | None = None,
        check_payload: bool = True,
    ) -> Exchange:
        """Send ``text``, then a barrier; the messages between are the command's replies.

        When the barrier itself is not answered (a robot in error mode that refuses SyncCmdQueue), the
        first candidate reply that arrived before the deadline is taken instead.
        """
        link = channel if channel is not None else self.control
        command = self.command_spec(text)
        candidates = reply_candidates(self.specs, command)
        record_mark = self.ctx.recorder.mark()
        if terminator == b"\x00":
            mark = link.send(text)
        else:
            mark = link.send_raw(text.encode("ascii") + terminator)
        own_status = 1 if command is not None and 2007 in command.replies else 0
        try:
            window = self.barrier(mark, timeout=timeout, channel=link, own_status=own_status)
        except DeadlineExceeded:
            window = link.since(mark)
            if pick_reply(window, candidates, background_codes(self.specs)) is None:
                raise
        background = background_codes(self.specs)
        reply = pick_reply(window, candidates, background)
        if reply is None and command is not None and command.replies and command.execution != "queued":
            # A slow instantaneous command (activation) may answer after the barrier: wait for it.
            try:
                reply = link.wait_for(
                    lambda r: r.code in candidates, timeout=self.wait_s(timeout), since=mark
                )
            except DeadlineExceeded:
                reply = None
            window = link.since(mark)
        exchange = Exchange(text, tuple(window), reply, self.transcript_since(record_mark))
        if check_payload:
            self.judge_payloads(exchange.messages, exchange.transcript)
        return exchange

    # ------------------------------------------------------------------ barrier
    def barrier(
        self,
        since: int,
        *,
        timeout: float = REPLY_WAIT_S,
        channel: ControlChannel | None = None,
        own_status: int = 0,
    ) -> list[ReceivedMessage]:
        """Prove that nothing sent before is still pending; the messages from ``since`` up to the proof.

        The barrier is ``SyncCmdQueue(n)`` → ``[2097][n]`` (RC › SyncCmdQueue). An endpoint that does
        not answer it is told once (a deviation on CMD-SyncCmdQueue) and the run falls back to
        ``GetStatusRobot()`` → ``[2007]`` (replies come in order, §3.1.1), or, when that is not answered
        either, to a deadline on the first reply itself: one ignored command is not a single point of
        failure for every case. ``own_status`` is how many [2007] the command before the barrier
        answers itself (so the status barrier waits for the one after them).
        """
        self.ctx.check_blocked(COMMANDS_GOAL)
        link = channel if channel is not None else self.control
        memory = self.ctx.memory
        if memory.barrier is BarrierMode.SYNC:
            try:
                return link.barrier(timeout=self.wait_s(timeout), since=since)
            except DeadlineExceeded as silence:
                self._barrier_unanswered(link, silence)
        if memory.barrier is BarrierMode.STATUS:
            return self._status_barrier(link, since, timeout, own_status)
        return self._reply_barrier(link, since, timeout)

    def drain(self) -> None:
        """Wait until every command sent so far has been answered (a barrier with nothing before it).

        Without a barrier the endpoint answers (the ``reply`` fallback) there is nothing to wait for.
        """
        if self.ctx.memory.barrier is not BarrierMode.REPLY:
            self.barrier(self.control.mark())

    def _barrier_unanswered(self, link: ControlChannel, silence: DeadlineExceeded) -> None:
        """SyncCmdQueue went unanswered: find out whether GetStatusRobot is, pick the fallback, say so."""
        self.ctx.judge_silence(silence)
        mark = link.send("GetStatusRobot()")
        try:
            link.wait_for(lambda r: r.code == 2007, timeout=self.ctx.wait(Wait.LIVENESS), since=mark)
            fallback = BarrierMode.STATUS
        except DeadlineExceeded:
            if not link.since(mark):
                self._answers_no_command(silence)
            fallback = BarrierMode.REPLY
        self.ctx.memory.barrier = fallback
        sent = (
            f"SyncCmdQueue(n) (nothing within {silence.timeout:g} s, while the endpoint answers other "
            f"commands; the run falls back to the barrier {fallback.value})"
        )
        self.judge_once("barrier-SyncCmdQueue", reply_as_documented, "CMD-SyncCmdQueue", sent, None, {2097})

    def _answers_no_command(self, silence: DeadlineExceeded) -> NoReturn:
        """Neither SyncCmdQueue nor GetStatusRobot is answered: if the endpoint is alive all the same
        (a new connection gets its banner), that is its deviation, once, and every later case that
        needs an answered command is blocked; if not, the link failed."""
        alive = self.ctx.probe_alive()
        if alive is None:
            raise silence
        self.setup_failed(
            COMMANDS_GOAL,
            "CMD-SyncCmdQueue",
            f"{silence.awaited}, or at least a [2007] reply to GetStatusRobot()",
            f"no reply to either within {silence.timeout:g} s, while the endpoint is alive: {alive}",
        )

    def _status_barrier(
        self, link: ControlChannel, since: int, timeout: float, own_status: int
    ) -> list[ReceivedMessage]:
        link.send("GetStatusRobot()")
        wanted = own_status + 1
        window = link.wait_until(
            lambda messages: sum(1 for m in messages if m.code == 2007) >= wanted,
            timeout=self.wait_s(timeout),
            since=since,
        )
        seen = 0
        for position, received in enumerate(window):
            if received.code == 2007:
                seen += 1
                if seen == wanted:
                    # The barrier's own [2007] is left out, as the [2097] marker is.
                    return window[:position]
        return window

    def _reply_barrier(self, link: ControlChannel, since: int, timeout: float) -> list[ReceivedMessage]:
        """No barrier the endpoint answers: the first reply after ``since``, under its deadline."""
        background = background_codes(self.specs)
        link.wait_for(
            lambda r: r.code is None or (r.code not in ASYNCHRONOUS_CODES and r.code not in background),
            timeout=self.wait_s(timeout),
            since=since,
        )
        return link.since(since)

    def send(self, text: str) -> int:
        """Send without waiting (the caller waits for the event it expects); returns the channel mark."""
        return self.control.send(text)

    def wait_for(
        self, match: Collection[int] | Callable[[ReceivedMessage], bool], since: int, timeout: float
    ) -> ReceivedMessage:
        return self.control.wait_for(match, timeout=self.wait_s(timeout), since=since)

    def judge_payloads(
        self, messages: Iterable[ReceivedMessage], transcript: tuple[TranscriptEntry, ...]
    ) -> None:
        for received in messages:
            if received.message is None:
                continue
            spec = self.specs.codes.get(received.message.code)
            if spec is not None:
                self.judge(payload_conforms, received.message, spec, transcript)

    # ------------------------------------------------------------------ state
    def status(self) -> dict[str, int]:
        """The [2007] fields now (GetStatusRobot), as many as the reply has (judged by the status cases).

        A robot whose status cannot be read blocks the case (and every later one that needs the status):
        nothing can be judged by state. That is the endpoint's deviation on CMD-GetStatusRobot when it
        is alive, and the link's failure when it is not.
        """
        self.ctx.check_blocked(STATUS_GOAL)
        try:
            exchange = self.exchange("GetStatusRobot()", check_payload=False)
        except DeadlineExceeded as silence:
            self.ctx.judge_silence(silence)
            if self.ctx.probe_alive() is None:
                raise
            self.setup_failed(
                STATUS_GOAL,
                "CMD-GetStatusRobot",
                "a [2007] reply to GetStatusRobot()",
                f"nothing within {silence.timeout:g} s",
            )
        for received in [exchange.reply, *reversed(exchange.messages)]:
            if received is not None and received.message is not None and received.message.code == 2007:
                values = _leading_status(received.message)
                if values:
                    return values
        self.setup_failed(
            STATUS_GOAL,
            "CMD-GetStatusRobot",
            "a [2007] reply to GetStatusRobot() with the status fields (§3.2.2)",
            shown_message(exchange.reply) if exchange.reply is not None else "no reply",
        )

    def status_message(self) -> RobotMessage | None:
        exchange = self.exchange("GetStatusRobot()", check_payload=False)
        for received in exchange.messages:
            if received.message is not None and received.message.code == 2007:
                return received.message
        return None

    def await_reply(self, text: str, codes: Collection[int], timeout: float) -> ReceivedMessage:
        """Send ``text`` and wait for one of ``codes`` (or any Table 1 error) — for slow commands."""
        command = self.command_spec(text)
        candidates = set(codes) | set(reply_candidates(self.specs, command) - ASYNCHRONOUS_CODES)
        mark = self.send(text)
        return self.wait_for(lambda r: r.code in candidates, since=mark, timeout=timeout)

    def setup_failed(self, goal: str, requirement: str, expected: str, observed: str) -> NoReturn:
        """The endpoint cannot be brought to ``goal``: one deviation, then this and later cases blocked."""
        self.ctx.report_once(
            f"setup-failed:{goal}",
            Deviation(
                requirement=requirement,
                expected=expected,
                observed=observed,
                message=f"the set-up shared by many cases could not reach '{goal}' on this endpoint",
            ),
        )
        self.ctx.block(goal, requirement, f"expected {expected}; observed {observed}")

    def _setup_step(
        self,
        text: str,
        success: Collection[int],
        wait: Wait,
        goal: str,
        reached: Callable[[dict[str, int]], bool],
    ) -> dict[str, int]:
        """Send a set-up command, take whatever reply comes (or none), then judge by the state it left.

        The state decides: when ``reached(status)`` holds the case goes on, and a wrong or missing reply
        is recorded once for the run as a deviation on the command's own requirement; when it does not,
        the set-up is blocked for the rest of the run (ActivateRobot answered [2001] must cost one wait,
        not one per case).
        """
        self.ctx.check_blocked(goal)
        command = self.command_spec(text)
        requirement = command.id if command is not None else f"CMD-{text.split('(')[0]}"
        background = background_codes(self.specs)
        silent_before = f"setup-silent:{requirement}"
        # Whatever comes first that is not a message of the robot's own (state, periodic, checkpoint).
        # An endpoint that answered nothing before is not waited for long again: the state decides.
        seconds = WAIT_SECONDS[Wait.LIVENESS if self.ctx.memory.seen(silent_before) else wait]
        self.drain()  # a reply still due to a command sent before must not pass for this one's
        mark = self.send(text)
        reply: ReceivedMessage | None
        try:
            reply = self.wait_for(
                lambda r: r.code is None or (r.code not in ASYNCHRONOUS_CODES and r.code not in background),
                since=mark,
                timeout=seconds,
            )
        except DeadlineExceeded as silence:
            self.ctx.judge_silence(silence)
            reply = None
            self.ctx.memory.first_time(silent_before)
        values = self.status()
        expected = "/".join(f"[{code}]" for code in sorted(success))
        observed = "nothing" if reply is None else shown_message(reply)
        if not reached(values):
            if reply is not None and command is not None and reply.code in command.errors:
                # A documented refusal: the state before did not allow the command (a fault that
                # cannot be reset, …). The suite's own state management failed, not the endpoint.
                raise SuiteError(f"{text} was refused with {observed}: the set-up cannot reach '{goal}'")
            self.setup_failed(
                goal, requirement, f"{text} answered {expected} and reaching '{goal}'",
                f"reply {observed}; status then {_status_text(values)}",
            )  # fmt: skip
        sent = f"{text} during a set-up (the robot reached '{goal}' all the same)"
        answer = reply.message if reply is not None else None
        self.judge_once(f"setup-reply:{requirement}", reply_as_documented, requirement, sent, answer, success)
        return values

    def activate(self) -> dict[str, int]:
        return self._setup_step("ActivateRobot()", {2000}, Wait.ACTIVATION, ACTIVATED_GOAL, _activated(True))

    def deactivate(self) -> dict[str, int]:
        return self._setup_step(
            "DeactivateRobot()", {2004}, Wait.ACTIVATION, DEACTIVATED_GOAL, _activated(False)
        )

    def reset_error(self) -> dict[str, int]:
        return self._setup_step(
            "ResetError()", {2005, 2006}, Wait.REPLY, NO_ERROR_GOAL, lambda v: v.get("es") != 1
        )

    def resume(self) -> dict[str, int]:
        return self._setup_step("ResumeMotion()", {2043}, Wait.REPLY, READY_GOAL, lambda v: v.get("pm") != 1)

    def clear_motion(self) -> dict[str, int]:
        # ClearMotion empties the queue; whether it also pauses is judged by its own case.
        return self._setup_step("ClearMotion()", {2044}, Wait.REPLY, READY_GOAL, lambda v: True)

    def known_state(self, activated: bool | None = True) -> dict[str, int]:
        """Bring the robot to a known state: no error, nothing queued, not paused, (de)activated.

        ResetError when in error; ClearMotion and ResumeMotion when paused or busy; ActivateRobot /
        DeactivateRobot as ``activated`` asks (None: leave activation as it is). Each step is judged by
        the state it leaves (``_setup_step``); a goal the endpoint could not reach blocks the case.
        """
        if activated is True:
            self.ctx.check_blocked(ACTIVATED_GOAL)
        elif activated is False:
            self.ctx.check_blocked(DEACTIVATED_GOAL)
        values = self.status()
        if values.get("es") == 1:
            values = self.reset_error()
        if activated is False and values.get("as") == 1:
            values = self.deactivate()
        elif activated is True:
            if values.get("as") != 1:
                values = self.activate()
            if values.get("eob") == 0:
                values = self.clear_motion()
            if values.get("pm") == 1 or values.get("eob") == 0:
                values = self.resume()
        if activated is not None and values.get("as") != (1 if activated else 0):
            goal = ACTIVATED_GOAL if activated else DEACTIVATED_GOAL
            text = "ActivateRobot()" if activated else "DeactivateRobot()"
            requirement = "CMD-ActivateRobot" if activated else "CMD-DeactivateRobot"
            self.setup_failed(goal, requirement, f"as={int(activated)} after {text}", _status_text(values))
        return values

    # ------------------------------------------------------------------ settings
    def read_setting(self, setter: CommandSpec, args: Sequence[str] = ()) -> list[str] | None:
        """The current value of the setting ``setter`` changes, through its ``readback`` (or None)."""
        if not setter.readback or setter.readback == "GetStatusRobot":
            return None
        reader = self.specs.commands.get(setter.readback)
        if reader is None:
            return None
        reader_args = list(args[: len(reader.args)]) if reader.args else []
        exchange = self.exchange(f"{reader.name}({','.join(reader_args)})")
        message = exchange.message
        if message is None or message.code not in set(reader.replies) | set(
            alternate_codes(reader, self.specs.codes)
        ):
            return None
        return values_of(message)

    def restore_setting(self, setter: CommandSpec, values: Sequence[str] | None) -> None:
        """Put a setting back (read before with :meth:`read_setting`); '*' values cannot be written."""
        if values is None or any(value == "*" for value in values):
            return
        count = len(setter.args)
        if setter.variadic:
            args = list(values)
        elif len(values) >= count:
            args = list(values[:count])
        else:
            return
        self.exchange(f"{setter.name}({','.join(args)})")
        # Judged by state, as the other set-ups: the setting must read back as it was, or every later
        # case runs on a setting it did not choose. Said once per setter for the run.
        after = self.read_setting(setter, args)
        if after is not None:
            restored = f"after {setter.name}({','.join(args)}) put it back (later cases run on it)"
            tolerance = _readback_tolerance(values)
            self.judge_once(
                f"restore:{setter.name}",
                setting_value_conforms,
                setter.id,
                setter.readback or setter.name,
                list(values),
                after,
                restored,
                tolerance,
            )
