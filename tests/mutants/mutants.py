"""Deliberately broken emulators: each subclass breaks one documented behaviour (the suite must notice).

Every mutant names the cases that target it and the requirement ids a deviation must be reported on;
the catalogue at the bottom is what ``test_mutants.py`` runs (schemathesis keeps its broken test apps
next to the tests in the same spirit).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from conformance.emulator import (
    CommandRefused,
    Emulator,
    Invocation,
    MonitoringCycle,
    MotionQueue,
    Robot,
    Safety,
)
from conformance.emulator._robot import Value
from conformance.emulator._server import ControlConnection
from conformance.protocol import Command
from conformance.spec import CommandSpec
from mutants.behaviour_mutants import BEHAVIOUR_MUTANTS
from mutants.safety_mutants import SAFETY_MUTANTS, STIMULUS_MUTANTS


# ------------------------------------------------------------------------------------------ replies
class WrongJointVelReplyCode(Robot):
    """GetJointVel answered [2153] (GetJointAcc's code) instead of [2152] (Table 2)."""

    def reply_code(self, invocation: Invocation, fallback: int) -> int:
        if invocation.name == "GetJointVel":
            return 2153
        return super().reply_code(invocation, fallback)


class StatusMissingField(Robot):
    """[2007] with six fields: eom dropped (RT › GetStatusRobot: seven fields)."""

    def status_body(self) -> str:
        return ",".join(str(v) for v in self.status_fields()[:6])


class TenDecimalFloats(Robot):
    """Floats printed with ten decimals (§3.2: at most nine)."""

    def format_value(self, value: Value, decimals: int = 6) -> str:
        if isinstance(value, float):
            return f"{value:.10f}"
        return super().format_value(value, decimals)


class OutOfRangeGets1001(Robot):
    """Out-of-range and wrong-arity arguments answered [1001] instead of [1003] (Table 1)."""

    def validate_arguments(self, spec: CommandSpec | None, args: tuple[str, ...]) -> tuple[Value, ...]:
        try:
            return super().validate_arguments(spec, args)
        except CommandRefused as refused:
            if refused.code == 1003:
                raise CommandRefused(1001) from None
            raise


class SilentPrefixRejected(Robot):
    """A command with the '-' prefix answered [1001] (§3.1.3: the prefix only suppresses logging)."""

    def handle_text(self, text: str, command: Command) -> None:
        if command.silent:
            self.reply(1001, command_text=text)
            return
        super().handle_text(text, command)


class OverlongNotAnswered3003(Robot):
    """An over-long command answered [1001] instead of [3003] (Table 1)."""

    def handle_too_long(self) -> None:
        self.reply(1001)


class CumulativeRealTimeMonitoring(Robot):
    """SetRealTimeMonitoring adds to the enabled set instead of replacing it (RC p. 209)."""

    def cmd_SetRealTimeMonitoring(self, inv: Invocation) -> None:
        previous = tuple(self.monitoring.realtime_codes)
        super().cmd_SetRealTimeMonitoring(inv)
        merged = tuple(sorted(set(previous) | set(self.monitoring.realtime_codes)))
        if merged != tuple(self.monitoring.realtime_codes):
            self.monitoring.realtime_codes = merged


class ControlCopyIgnored(Robot):
    """SetCtrlPortMonitoring(1) answered [2096] but nothing is copied to the control port (§3.1.2)."""

    def cmd_SetCtrlPortMonitoring(self, inv: Invocation) -> None:
        super().cmd_SetCtrlPortMonitoring(inv)
        self.connections.ctrl_port_monitoring = False


class ControlCopyKeptAfterOff(Robot):
    """SetCtrlPortMonitoring(0) answered "disabled" but the stream is still copied to control (§3.1.2)."""

    def cmd_SetCtrlPortMonitoring(self, inv: Invocation) -> None:
        was_on = self.connections.ctrl_port_monitoring
        super().cmd_SetCtrlPortMonitoring(inv)
        self.connections.ctrl_port_monitoring = self.connections.ctrl_port_monitoring or was_on


# ------------------------------------------------------------------------------------------ error mode
class _NoErrorModeOnJointLimitSafety(Safety):
    def enter_error_mode(self, code: int, text: str, *, resettable: bool = True) -> None:
        if code == 1007:
            self.robot.reply(code, text)
            return
        super().enter_error_mode(code, text, resettable=resettable)


class NoErrorModeOnJointLimit(Robot):
    """A move beyond the joint limits gets [1007] but the robot does not enter error mode (§3.3.1)."""

    safety_class = _NoErrorModeOnJointLimitSafety


class MotionAcceptedInError(Robot):
    """Queued commands accepted (not refused with [1011]) while the robot is in error mode (§3.3.1)."""

    def check_preconditions(self, name: str, spec: CommandSpec | None, values: tuple[Value, ...]) -> None:
        if self.safety.error:
            saved, self.safety.error = self.safety.error, False
            try:
                super().check_preconditions(name, spec, values)
            finally:
                self.safety.error = saved
            return
        super().check_preconditions(name, spec, values)


class _FaultWithoutErrorModeSafety(Safety):
    def stimulus_fault(self, code: int) -> None:
        if code == 3041:
            self.robot.reply(code, self.robot.text_for(code))
            return
        super().stimulus_fault(code)


class FaultWithoutErrorMode(Robot):
    """[3041] (imminent-collision error) is sent but the robot does not enter error mode (§3.3.1; X-5)."""

    safety_class = _FaultWithoutErrorModeSafety


class _WrongCodeForFaultSafety(Safety):
    def stimulus_fault(self, code: int) -> None:
        if code == 3043:
            self.enter_error_mode(3044, self.robot.text_for(3044))
            return
        super().stimulus_fault(code)


class WrongCodeForFault(Robot):
    """An external-tool communication fault is reported as [3044] instead of [3043] (Table 1)."""

    safety_class = _WrongCodeForFaultSafety


class BlanksInFaultCode(Robot):
    """The work-zone fault is framed ``[ 3049][…]``: a blank inside the code brackets (§3.2)."""

    def format_message(self, code: int, body: str) -> bytes:
        if code == 3049:
            return f"[ {code}][{body}]".encode("ascii") + b"\0"
        return super().format_message(code, body)


class ResettableFaultNotReset(Robot):
    """ResetError after the resettable maintenance-check fault [3026] is answered [1025] (§3.3.1)."""

    def cmd_ResetError(self, inv: Invocation) -> None:
        if self.safety.error and self.safety.error_code == 3026:
            raise CommandRefused(1025)
        super().cmd_ResetError(inv)


class EstopWithout2004(Robot):
    """The E-Stop deactivates the robot without sending [2004] (§3.3.3)."""

    def reply(self, code: int, body: str | None = None, command_text: str = "") -> None:
        if code == 2004 and self.safety.states.get(3070) == 1:
            return
        super().reply(code, body, command_text)

    def emit(self, code: int, body: str, *, control: bool = True, monitoring: bool = False) -> None:
        if code == 2004 and self.safety.states.get(3070) == 1:
            return
        super().emit(code, body, control=control, monitoring=monitoring)


# ------------------------------------------------------------------------------------------ checkpoints
class _DroppedCheckpointQueue(MotionQueue):
    reached = 0

    def checkpoint_reached(self, number: int) -> None:
        type(self).reached += 1
        if type(self).reached == 2:
            self.last_checkpoint = number
            return
        super().checkpoint_reached(number)


class DroppedCheckpoint(Robot):
    """The second checkpoint reached is never reported with [3030] (MC › SetCheckpoint)."""

    motion_class = _DroppedCheckpointQueue


class _No3040OnClearMotionQueue(MotionQueue):
    def checkpoint_discarded(self, number: int) -> None:
        self.last_discarded_checkpoint = number


class No3040OnClearMotion(Robot):
    """Pending checkpoints are dropped silently by ClearMotion: no [3040] (RC › ClearMotion)."""

    motion_class = _No3040OnClearMotionQueue


# ------------------------------------------------------------------------------------------ monitoring
class DoubledMonitoringPeriod(MonitoringCycle):
    """Cycles every two monitoring intervals (§3.2.3: every interval)."""

    def period(self) -> float:
        return 2 * super().period()


class BlanksInMonitoring(MonitoringCycle):
    """Blanks after the commas of periodic messages (§3.2.3 note: no blank spaces)."""

    def cycle_bytes(self, now: float) -> bytes:
        return super().cycle_bytes(now).replace(b",", b", ")


class EndOfCycleFirst(MonitoringCycle):
    """[2230] sent first in each cycle instead of last (Table 3: end of cycle)."""

    def cycle_bytes(self, now: float) -> bytes:
        frames = [frame for frame in super().cycle_bytes(now).split(b"\x00") if frame]
        ends = [frame for frame in frames if frame.startswith(b"[2230]")]
        others = [frame for frame in frames if not frame.startswith(b"[2230]")]
        return b"".join(frame + b"\x00" for frame in ends + others)


class NonMonotonicTimestamps(Robot):
    """Every fifth cycle's timestamps jump back by a second (RC › SetRtc: a monotonic timer)."""

    def timestamp_us(self, now: float | None = None) -> int:
        stamp = super().timestamp_us(now)
        return stamp - 1_000_000 if (stamp // 15_000) % 5 == 0 else stamp


# ------------------------------------------------------------------------------------------ connections
class NulReplacedByLineFeed(Robot):
    """Messages terminated by LF instead of NUL (§3.2.3 note: separated by a single NUL)."""

    def format_message(self, code: int, body: str) -> bytes:
        return super().format_message(code, body)[:-1] + b"\n"


class SecondControlAccepted(Emulator):
    """A second control connection is accepted (and takes over) instead of refused (§3.1.1)."""

    def admit_control_connection(self, connection: ControlConnection) -> bool:
        return True


class SecondControlClosedWithout3001(Emulator):
    """A second control connection is closed without the [3001] message (Table 1)."""

    def refuse_control_connection(self, connection: ControlConnection) -> None:
        connection.close()


class FirstControlDroppedOnSecond(Emulator):
    """A second control connection gets [3001] but the first one is closed too (§3.1.1: it keeps control)."""

    def refuse_control_connection(self, connection: ControlConnection) -> None:
        super().refuse_control_connection(connection)
        if self.control is not None:
            self.control.close()


class BannerMissing(Emulator):
    """No [3000] banner on a new control connection (Table 2)."""

    def control_opened(self, connection: ControlConnection) -> None:
        self.control = connection
        self.robot.connections.control_connection_opened()


@dataclass(frozen=True)
class Mutant:
    """One broken emulator, the cases that target it, and the requirements they must flag."""

    name: str
    config: dict[str, Any]
    cases: tuple[str, ...]
    requirements: frozenset[str]
    reset: Callable[[], None] | None = field(default=None)
    time_scale: float | None = None  # shorter waits (harness.run_cases) for a message that never comes

    @property
    def description(self) -> str:
        broken = next(iter(self.config.values()))
        return (getattr(broken, "__doc__", "") or "").strip()


def _reset_dropped_checkpoint() -> None:
    _DroppedCheckpointQueue.reached = 0


MUTANTS: tuple[Mutant, ...] = (
    Mutant(
        "wrong-reply-code",
        {"robot_class": WrongJointVelReplyCode},
        ("CMD-GetJointVel",),
        frozenset({"CMD-GetJointVel"}),
    ),
    Mutant(
        "status-missing-field",
        {"robot_class": StatusMissingField},
        ("CMD-GetStatusRobot",),
        frozenset({"CODE-2007"}),
    ),
    Mutant(
        "ten-decimals",
        {"robot_class": TenDecimalFloats},
        ("CMD-GetRtTargetJointPos",),
        frozenset({"PROTO-NUMBER-FORMAT"}),
    ),
    Mutant(
        "out-of-range-1001",
        {"robot_class": OutOfRangeGets1001},
        ("CMD-SetJointVel/range-*",),
        frozenset({"CMD-SetJointVel"}),
    ),
    Mutant(
        "silent-prefix-rejected",
        {"robot_class": SilentPrefixRejected},
        ("PROTO-SILENT-PREFIX",),
        frozenset({"PROTO-SILENT-PREFIX"}),
    ),
    Mutant(
        "overlong-not-3003",
        {"robot_class": OverlongNotAnswered3003},
        ("PROTO-MAX-LENGTH",),
        frozenset({"CODE-3003"}),
    ),
    Mutant(
        "realtime-cumulative",
        {"robot_class": CumulativeRealTimeMonitoring},
        ("MON-REALTIME-REPLACE",),
        frozenset({"MON-REALTIME-REPLACE"}),
    ),
    Mutant(
        "control-copy-ignored",
        {"robot_class": ControlCopyIgnored},
        ("PROTO-CTRL-PORT-MONITORING",),
        frozenset({"PROTO-CTRL-PORT-MONITORING"}),
    ),
    Mutant(
        "control-copy-kept-after-off",
        {"robot_class": ControlCopyKeptAfterOff},
        ("PROTO-CTRL-PORT-MONITORING", "PROTO-MESSAGE-FORMAT"),
        frozenset({"CODE-2230"}),
    ),
    Mutant(
        "no-error-mode-on-joint-limit",
        {"robot_class": NoErrorModeOnJointLimit},
        ("PROTO-ERROR-MODE-ENTER/joint-limit",),
        frozenset({"CODE-1007"}),
    ),
    Mutant(
        "motion-accepted-in-error",
        {"robot_class": MotionAcceptedInError},
        ("PROTO-ERROR-MODE-REFUSE-1011", "CMD-MoveJoints/in-error"),
        frozenset({"CMD-MoveJoints"}),
    ),
    Mutant(
        "fault-without-error-mode",
        {"robot_class": FaultWithoutErrorMode},
        ("CODE-3041",),
        frozenset({"CODE-3041", "PROTO-ERROR-MODE-ENTER"}),
    ),
    Mutant(
        "wrong-code-for-fault",
        {"robot_class": WrongCodeForFault},
        ("CODE-3043",),
        frozenset({"CODE-3043"}),
    ),
    Mutant(
        "blanks-in-fault-code",
        {"robot_class": BlanksInFaultCode},
        ("CODE-3049",),
        frozenset({"CODE-3049", "PROTO-MESSAGE-FORMAT"}),
    ),
    Mutant(
        "resettable-fault-not-reset",
        {"robot_class": ResettableFaultNotReset},
        ("CODE-3026",),
        frozenset({"PROTO-ERROR-MODE-RESET"}),
    ),
    Mutant("estop-without-2004", {"robot_class": EstopWithout2004}, ("SEQ-ESTOP",), frozenset({"SEQ-ESTOP"})),
    Mutant(
        "dropped-checkpoint",
        {"robot_class": DroppedCheckpoint},
        ("CODE-3030",),
        frozenset({"CODE-3030"}),
        reset=_reset_dropped_checkpoint,
    ),
    Mutant(
        "no-3040-on-clear", {"robot_class": No3040OnClearMotion}, ("CODE-3040",), frozenset({"CODE-3040"})
    ),
    Mutant(
        "doubled-period",
        {"monitoring_class": DoubledMonitoringPeriod},
        ("MON-INTERVAL",),
        frozenset({"MON-INTERVAL"}),
    ),
    Mutant(
        "blanks-in-monitoring",
        {"monitoring_class": BlanksInMonitoring},
        ("MON-DEFAULT-PERIODIC",),
        frozenset({"PROTO-MONITOR-NO-BLANKS"}),
    ),
    Mutant(
        "end-of-cycle-first",
        {"monitoring_class": EndOfCycleFirst},
        ("MON-END-OF-CYCLE",),
        frozenset({"MON-END-OF-CYCLE"}),
    ),
    Mutant(
        "non-monotonic-timestamps",
        {"robot_class": NonMonotonicTimestamps},
        ("MON-TIMESTAMP-MONOTONIC",),
        frozenset({"MON-TIMESTAMP-MONOTONIC"}),
    ),
    Mutant(
        "nul-replaced-by-lf",
        {"robot_class": NulReplacedByLineFeed},
        ("PROTO-BANNER/control",),
        frozenset({"PROTO-MESSAGE-NUL"}),
    ),
    Mutant(
        "second-control-accepted",
        {"emulator_class": SecondControlAccepted},
        ("PROTO-CONTROL-SECOND-REFUSED",),
        frozenset({"PROTO-CONTROL-SECOND-REFUSED"}),
    ),
    Mutant(
        "no-3001",
        {"emulator_class": SecondControlClosedWithout3001},
        ("PROTO-CONTROL-SECOND-REFUSED",),
        frozenset({"PROTO-CONTROL-SECOND-REFUSED"}),
    ),
    Mutant(
        "first-control-dropped-on-second",
        {"emulator_class": FirstControlDroppedOnSecond},
        ("PROTO-CONTROL-SECOND-REFUSED",),
        frozenset({"PROTO-CONTROL-SINGLE"}),
    ),
    Mutant(
        "banner-missing",
        {"emulator_class": BannerMissing},
        ("PROTO-BANNER/control",),
        frozenset({"PROTO-BANNER"}),
    ),
)
MUTANTS += tuple(Mutant(*entry) for entry in BEHAVIOUR_MUTANTS)
#: Mutants whose deviation is a message that never comes: their runs wait less for it (harness).
MISSING_MESSAGE_MUTANTS = frozenset(
    {"reboot-without-3083", "pstop2-clear-keeps-queue", "enabling-device-silent", "minor-error-reset-silent",
     "overload-on-control"}
)  # fmt: skip
FAST_TIME_SCALE = 0.25
MUTANTS += tuple(
    Mutant(*entry, time_scale=FAST_TIME_SCALE if entry[0] in MISSING_MESSAGE_MUTANTS else None)
    for entry in (*SAFETY_MUTANTS, *STIMULUS_MUTANTS)
)
