"""Broken emulators for the safety sequences of §3.3 (specs/safety.yaml) and the §3.1.5 E-Stop defaults."""

from __future__ import annotations

from typing import Any

from conformance.emulator import (
    Connections,
    Emulator,
    Invocation,
    MonitoringContent,
    QueuedCommand,
    Robot,
    Safety,
)
from conformance.emulator._server import ControlConnection


class _MinorErrorResetSilentSafety(Safety):
    def set_safety_state(self, code: int, value: int, *, repeat: bool = False) -> None:
        if code == 3087 and value == 0:
            self.states[code] = 0
            return
        super().set_safety_state(code, value, repeat=repeat)


class MinorErrorResetSilent(Robot):
    """The minor error is reset without the [3087][0] message (§3.3.11: 'following a reset, the message
    [3087][0] is sent')."""

    safety_class = _MinorErrorResetSilentSafety


class _EnablingDeviceSilentSafety(Safety):
    def set_safety_state(self, code: int, value: int, *, repeat: bool = False) -> None:
        if code == 3081 and value in (1, 2):
            self.states[code] = value
            return
        super().set_safety_state(code, value, repeat=repeat)


class EnablingDeviceSilent(Robot):
    """In manual mode the enabling device changes state without [3081][1] / [3081][2] (§3.3.4)."""

    safety_class = _EnablingDeviceSilentSafety


class _PStop2NeverClearsSafety(Safety):
    def pstop2_clears_motion(self) -> bool:
        return False


class PStop2ClearKeepsQueue(Robot):
    """A P-Stop 2 configured "Clear motion" keeps the rest of the interrupted move, which runs after
    ResumeMotion, as in "Pause motion" (§3.3.2); later motion commands are still ignored."""

    safety_class = _PStop2NeverClearsSafety


class _PStop2AlwaysClearsSafety(Safety):
    def pstop2_clears_motion(self) -> bool:
        return True


class PStop2PauseClearsQueue(Robot):
    """A P-Stop 2 configured "Pause motion" deletes the rest of the interrupted move: the trajectory
    does not resume where it stopped (§3.3.2); later commands are still queued."""

    safety_class = _PStop2AlwaysClearsSafety


class _DropWithoutStopSafety(Safety):
    def connection_dropped_stop(self) -> None:
        self.set_safety_state(3086, 1)
        self.robot.publish_status()


class DropWithoutStop(Robot):
    """A connection drop while moving raises [3086][1] but the move goes on (§3.3.6: 'it will
    immediately stop the motion')."""

    safety_class = _DropWithoutStopSafety


#: How late the broken watchdog closes the connection: beyond the suite's wait for the close (quick
#: profile), short enough that the rest of the sequence does not wait for a reconnection in vain.
LATE_CLOSE_S = 2.5


class _WatchdogKeepsConnection(Connections):
    def watchdog_expired(self) -> None:
        self._watchdog = None
        self.watchdog_timeout = 0.0
        self.robot.safety.connection_dropped_stop()
        self.robot.loop.call_later(LATE_CLOSE_S, self.link.close_control)


class WatchdogKeepsConnection(Robot):
    """The connection watchdog expires with [3086][1] but the control connection stays open for
    seconds (§3.3.6: 'the robot will drop the TCP connection')."""

    connections_class = _WatchdogKeepsConnection


class _RebootWithout3083Monitoring(MonitoringContent):
    def connection_state_messages(self) -> list[tuple[int, str]]:
        return [(code, body) for code, body in super().connection_state_messages() if code != 3083]


class RebootWithout3083(Robot):
    """After a reboot the [3083][2] is never sent, only readable through GetSafetyStopStatus (§3.3.8)."""

    monitoring_class = _RebootWithout3083Monitoring


class _SettingsKeptOnEstopSafety(Safety):
    def power_off_stop(self, code: int) -> None:
        settings = self.robot.settings
        received, in_force = dict(settings.received), dict(settings.in_force)
        super().power_off_stop(code)
        settings.received, settings.in_force = received, in_force


class SettingsKeptOnEstop(Robot):
    """An E-Stop deactivates the robot but keeps the motion settings; DeactivateRobot still resets them
    (§3.1.5: also initialised 'every time the robot is deactivated (e.g., after an emergency stop)')."""

    safety_class = _SettingsKeptOnEstopSafety


class ResetErrorResumes(Robot):
    """ResetError also resumes motion: pm drops to 0 (§3.3.1: motion commands accumulate and run only
    after ResumeMotion, so pm stays 1 after the reset; ERRATA-R-5)."""

    def cmd_ResetError(self, inv: Invocation) -> None:
        was_in_error = self.safety.error
        super().cmd_ResetError(inv)
        if was_in_error and not self.safety.error:
            self.motion.paused = False


class RefusedCheckpointNotDiscarded(Robot):
    """A SetCheckpoint refused with [1011] in error mode gets no [3040][n] (ERRATA-R-11)."""

    def discard_refused_checkpoint(self, args: tuple[str, ...]) -> None:
        return


#: (name, emulator config, case patterns, requirements a deviation must be reported on)
SAFETY_MUTANTS: tuple[tuple[str, dict[str, Any], tuple[str, ...], frozenset[str]], ...] = (
    (
        "refused-checkpoint-not-discarded",
        {"robot_class": RefusedCheckpointNotDiscarded},
        ("CODE-3040/refused-checkpoint",),
        frozenset({"CODE-3040"}),
    ),
    (
        "reset-error-resumes",
        {"robot_class": ResetErrorResumes},
        ("SEQ-ERROR-MODE",),
        frozenset({"SEQ-ERROR-MODE"}),
    ),
    (
        "minor-error-reset-silent",
        {"robot_class": MinorErrorResetSilent},
        ("SEQ-MINOR-ERROR",),
        frozenset({"SEQ-MINOR-ERROR"}),
    ),
    (
        "enabling-device-silent",
        {"robot_class": EnablingDeviceSilent},
        ("SEQ-ENABLING-DEVICE",),
        frozenset({"SEQ-ENABLING-DEVICE"}),
    ),
    (
        "pstop2-clear-keeps-queue",
        {"robot_class": PStop2ClearKeepsQueue},
        ("SEQ-PSTOP2-CLEAR",),
        frozenset({"SEQ-PSTOP2-CLEAR"}),
    ),
    (
        "pstop2-pause-clears-queue",
        {"robot_class": PStop2PauseClearsQueue},
        ("SEQ-PSTOP2-PAUSE",),
        frozenset({"SEQ-PSTOP2-PAUSE"}),
    ),
    (
        "drop-without-stop",
        {"robot_class": DropWithoutStop},
        ("SEQ-COMMUNICATION-DROP",),
        frozenset({"SEQ-COMMUNICATION-DROP"}),
    ),
    (
        "watchdog-keeps-connection",
        {"robot_class": WatchdogKeepsConnection},
        ("SEQ-CONNECTION-WATCHDOG",),
        frozenset({"SEQ-CONNECTION-WATCHDOG"}),
    ),
    (
        "reboot-without-3083",
        {"robot_class": RebootWithout3083},
        ("SEQ-REBOOT",),
        frozenset({"SEQ-REBOOT"}),
    ),
    (
        "settings-kept-on-estop",
        {"robot_class": SettingsKeptOnEstop},
        ("PROTO-DEFAULTS-DEACTIVATION/estop",),
        frozenset({"PROTO-DEFAULTS-DEACTIVATION"}),
    ),
)


# ---------------------------------------------------------------- stimulus-only messages (coverage)
class _ActivatesUnderEstopSafety(Safety):
    def activation_blocked(self) -> bool:
        if self.states[3070] != 0:
            return False
        return super().activation_blocked()

    def power_removed(self) -> bool:
        return False


class ActivatesUnderEstop(Robot):
    """ActivateRobot succeeds while the E-Stop is pressed (§3.3.3: clear it and press Reset first;
    RC › ActivateRobot: [1013])."""

    safety_class = _ActivatesUnderEstopSafety


class OverloadOnControlOnly(Robot):
    """[3048] is sent on the control port instead of the monitoring port (Table 3)."""

    def emit(self, code: int, body: str, *, control: bool = True, monitoring: bool = False) -> None:
        if code == 3048:
            control, monitoring = True, False
        super().emit(code, body, control=control, monitoring=monitoring)


class HardDecelerationShort(Robot):
    """[2226] without its angDistance field (Table 3: t, hardDecel, linDistance, angDistance)."""

    def emit(self, code: int, body: str, *, control: bool = True, monitoring: bool = False) -> None:
        if code == 2226:
            body = ",".join(body.split(",")[:3])
        super().emit(code, body, control=control, monitoring=monitoring)


class UpgradeAcceptsConnections(Emulator):
    """A control connection during a firmware upgrade is accepted with the banner (Table 1: [3002])."""

    def admit_control_connection(self, connection: ControlConnection) -> bool:
        return self.control is None


class ProgramWithoutLimit(Robot):
    """An offline program takes commands beyond its 13,000 without [1029] (Table 1)."""

    def queue_command(self, invocation: Invocation) -> None:
        if self.saving_program is not None:
            program = self.saved_programs.get(str(self.saving_program), [])
            if len(program) >= self.spec.program_capacity():
                program.append(QueuedCommand(invocation.name, invocation.values, invocation.text))
                return
        super().queue_command(invocation)


class _MasteringLostIgnoredSafety(Safety):
    def stimulus_mastering_lost(self, lost: bool) -> None:
        return


class MasteringLostIgnored(Robot):
    """Motion commands are accepted while mastering is lost (Table 1: [1024])."""

    safety_class = _MasteringLostIgnoredSafety


class _ActivatesWithOutdatedToolSafety(Safety):
    def stimulus_tool_firmware_outdated(self, outdated: bool) -> None:
        return


class ActivatesWithOutdatedTool(Robot):
    """ActivateRobot succeeds while the external tool's firmware must be updated (Table 1: [3039])."""

    safety_class = _ActivatesWithOutdatedToolSafety


class _DamagedProgramRunsSafety(Safety):
    def stimulus_fault(self, code: int) -> None:
        if code == 3014:
            self.robot.reply(code, self.robot.text_for(code))
            return
        super().stimulus_fault(code)


class _VariableStoreFaultIgnoredSafety(Safety):
    def stimulus_variable_store_fault(self, failed: bool) -> None:
        return


class VariableStoreFaultIgnored(Robot):
    """ListVariables answers [2550] while the variable store cannot be read (Table 1: [1550])."""

    safety_class = _VariableStoreFaultIgnoredSafety


class DamagedProgramRuns(Robot):
    """A saved program reported damaged ([3014]) still starts (Table 1: [3020] invalid)."""

    safety_class = _DamagedProgramRunsSafety


STIMULUS_MUTANTS: tuple[tuple[str, dict[str, Any], tuple[str, ...], frozenset[str]], ...] = (
    ("program-without-limit", {"robot_class": ProgramWithoutLimit}, ("CODE-1029",), frozenset({"CODE-1029"})),
    (
        "mastering-lost-ignored",
        {"robot_class": MasteringLostIgnored},
        ("CODE-1024",),
        frozenset({"CODE-1024"}),
    ),
    (
        "activates-with-outdated-tool",
        {"robot_class": ActivatesWithOutdatedTool},
        ("CODE-3039",),
        frozenset({"CODE-3039"}),
    ),
    (
        "variable-store-fault-ignored",
        {"robot_class": VariableStoreFaultIgnored},
        ("CODE-1550",),
        frozenset({"CODE-1550"}),
    ),
    ("damaged-program-runs", {"robot_class": DamagedProgramRuns}, ("CODE-3020",), frozenset({"CODE-3020"})),
    ("activates-under-estop", {"robot_class": ActivatesUnderEstop}, ("CODE-1013",), frozenset({"CODE-1013"})),
    ("overload-on-control", {"robot_class": OverloadOnControlOnly}, ("CODE-3048",), frozenset({"CODE-3048"})),
    ("hard-decel-short", {"robot_class": HardDecelerationShort}, ("CODE-2226",), frozenset({"CODE-2226"})),
    (
        "upgrade-accepts-connections",
        {"emulator_class": UpgradeAcceptsConnections},
        ("CODE-3002",),
        frozenset({"PROTO-CONTROL-UPGRADE-REFUSED"}),
    ),
)
