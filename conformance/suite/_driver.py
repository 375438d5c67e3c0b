"""How a case talks to the endpoint: exchanges closed by a barrier, the reply among them, the robot's
state, bringing it to a known state between cases, and snapshots of settings to restore.

No fixed sleep decides anything here: every wait is for an endpoint event ([2000], [2004], [2043],
[3030] …) or for a barrier (``SyncCmdQueue(n)`` answered ``[2097][n]``), each with a deadline.
"""

from __future__ import annotations

from collections.abc import Callable, Collection, Iterable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from conformance.checks import (
    STATUS_FIELDS,
    Deviation,
    Finding,
    Note,
    alternate_codes,
    check_enabled,
    generic_codes,
    payload_conforms,
    select_checks,
    soften_open,
    values_of,
)
from conformance.engine import SuiteError
from conformance.protocol import RobotMessage
from conformance.transcript import TranscriptEntry
from conformance.transport import DeadlineExceeded, ReceivedMessage

if TYPE_CHECKING:
    from conformance.engine import CaseContext
    from conformance.spec import CommandSpec, SpecSet
    from conformance.transport import ControlChannel

#: Messages that arrive on the control port on their own, never as the reply to a command.
ASYNCHRONOUS_CODES = frozenset(
    {3004, 3012, 3030, 3040, 2226, 2227, 2230, 3028, 3048, 2182, 2183, 3032, *range(3069, 3088)}
)
#: Default wait for a reply or a barrier (standard profile, seconds).
REPLY_WAIT_S = 5.0
#: Activation and deactivation move brakes and power stages: a real robot takes a few seconds.
ACTIVATION_WAIT_S = 15.0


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
    others = set(generic_codes(command)) | set(alternate_codes(command, specs.codes))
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
        selection = getattr(ctx.options, "checks", None)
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
    def judge(self, check: Callable[..., list[Finding]], *args: Any, **kwargs: Any) -> list[Finding]:
        """Apply a registered check (unless deselected) and report what it finds.

        Deviations on requirements whose kind is ``open`` become notes (the sources leave them open);
        so do all findings on a command entry marked ``open`` in commands.yaml.
        """
        name = getattr(check, "__name__", str(check))
        if not check_enabled(name, self._selection):
            return []
        findings = soften_open(check(*args, **kwargs), self.specs.requirements)
        findings = [self._open_command(f) for f in findings]
        if findings:
            self.ctx.report(*findings)
        return findings

    def check_selected(self, name: str) -> bool:
        """True when the run's check selection includes ``name``."""
        return check_enabled(name, self._selection)

    def _open_command(self, finding: Finding) -> Finding:
        if not isinstance(finding, Deviation) or not finding.requirement.startswith("CMD-"):
            return finding
        command = self.specs.commands.get(finding.requirement[4:].split("/", 1)[0])
        if command is None or not command.open:
            return finding
        return Note(
            finding.requirement,
            finding.section,
            finding.observed,
            f"{finding.message} (the manual does not say how an MCS500 behaves here: expected by our "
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
        try:
            window = link.barrier(timeout=self.wait_s(timeout), since=mark)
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

        A robot whose status cannot be read at all fails the case (suite error): nothing can be judged.
        """
        exchange = self.exchange("GetStatusRobot()", check_payload=False)
        for received in [exchange.reply, *reversed(exchange.messages)]:
            if received is not None and received.message is not None and received.message.code == 2007:
                values = _leading_status(received.message)
                if values:
                    return values
        raise SuiteError(f"GetStatusRobot gave no readable [2007] status ({exchange.message})")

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

    def activate(self) -> None:
        reply = self.await_reply("ActivateRobot()", {2000}, ACTIVATION_WAIT_S)
        if reply.code != 2000:
            raise SuiteError(f"the robot did not activate: {reply.message}")

    def deactivate(self) -> None:
        reply = self.await_reply("DeactivateRobot()", {2004}, ACTIVATION_WAIT_S)
        if reply.code != 2004:
            raise SuiteError(f"the robot did not deactivate: {reply.message}")

    def reset_error(self) -> None:
        self.await_reply("ResetError()", {2005, 2006}, REPLY_WAIT_S)

    def resume(self) -> None:
        self.await_reply("ResumeMotion()", {2043}, REPLY_WAIT_S)

    def clear_motion(self) -> None:
        self.await_reply("ClearMotion()", {2044}, REPLY_WAIT_S)

    def known_state(self, activated: bool | None = True) -> dict[str, int]:
        """Bring the robot to a known state: no error, nothing queued, not paused, (de)activated.

        ResetError when in error; ClearMotion and ResumeMotion when paused or busy; ActivateRobot /
        DeactivateRobot as ``activated`` asks (None: leave activation as it is).
        """
        values = self.status()
        if values.get("es") == 1:
            self.reset_error()
        if activated is False and values.get("as") == 1:
            self.deactivate()
        elif activated is True:
            if values.get("as") != 1:
                self.activate()
            values = self.status()
            if values.get("eob") == 0:
                self.clear_motion()
            if values.get("pm") == 1 or values.get("eob") == 0:
                self.resume()
        values = self.status()
        if activated is not None and values.get("as") != (1 if activated else 0):
            raise SuiteError(f"the robot did not reach the state activated={activated}: {values}")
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
