"""Command handlers of the emulated MCS500: a ``cmd_<Name>`` method for each command that does more than
its commands.yaml entry says, a ``run_<Name>`` for each queued command that does something when the
motion queue reaches it.

A plain getter or setter has no handler: :meth:`Robot.plain_command` answers it from its entry (the
setter's arguments are checked against the entry's ranges and values, stored, and read back by the
getter the entry names as ``readback``). Each handler cites the page of the programming manual it
follows (facts reference §2). A mutant breaks one behaviour by overriding one of these methods in a
subclass of :class:`Robot`, or by replacing one of its parts (``RobotCore.safety_class`` …).
"""

from __future__ import annotations

import json
import time

from conformance.emulator._kinematics import JointVector, Pose, compose, turn_configuration
from conformance.emulator._motion import (
    DEFAULT_MAX_CART_ANGULAR_ACCEL,
    DEFAULT_MAX_CART_LINEAR_ACCEL,
    CartesianSegment,
    CartesianVelocitySegment,
    HoldSegment,
    JointSegment,
    JointVelocitySegment,
    TrapezoidProfile,
    cartesian_move_profile,
    joint_move_profile,
    path_is_reachable,
    shortest_rotation,
)
from conformance.emulator._robot import (
    GENERIC_SUCCESS,
    ActiveSegment,
    CommandRefused,
    Invocation,
    MotionFault,
    QueuedCommand,
    RobotCore,
)
from conformance.emulator._safety import PSTOP2, PSTOP2_CLEARS_MOTION, SAFETY_CODES
from conformance.protocol import parse_float
from conformance.spec import CommandSpec

TIME_SCALED_MIN = 1e-3
#: Recovery mode caps joint velocity and acceleration at this fraction (RC › SetRecoveryMode p. 211:
#: "significantly reduced", the value is not stated); a setter above it is answered [2051] (Table 2).
RECOVERY_FRACTION = 0.1
#: Setters whose value recovery mode limits, with the quantity the [2051] text names (Table 2 list).
RECOVERY_LIMITED = {"SetJointVel": "Joint velocity", "SetJointAcc": "Joint acceleration"}
#: Commands a robot that is saving a program executes without aborting the saving (RC › StartSaving
#: p. 215: state-changing commands abort it with [1031]; Get* are executed, not recorded).
ALLOWED_WHILE_SAVING = frozenset({"StartSaving", "StopSaving", "SyncCmdQueue"})
#: Name prefixes of the commands whose values are settings (stored, read back; §3.1.5).
SETTER_PREFIXES = ("Set", "Enable")
GETTER_PREFIX = "Get"
#: The payload field that stands for the timestamp of real-time data (Table 3).
TIMESTAMP_FIELD = "t"


class Robot(RobotCore):
    """The reference MCS500: subclass it and override one ``cmd_*``/``run_*`` method to make a mutant."""

    # ----------------------------------------------------------------------------------------------
    # Commands answered from their entry alone
    # ----------------------------------------------------------------------------------------------
    def plain_command(self, invocation: Invocation) -> None:
        """A command of commands.yaml without a handler, answered from its entry alone.

        - queued (``execution: queued``, §3.1.4): into the FIFO; a setter's values apply when reached;
        - a Get* that a setter names as its ``readback``: ``[replies][the setter's values]`` (DR chapter:
          the most recently received value; errata I-2, I-3, I-4: the entry's code wins);
        - a Get* of real-time data (its reply code is one the monitoring port streams, RT chapter): the
          data now;
        - another Get*: ``[replies]`` with its payload fields (``t`` the timestamp, the others 0), or
          the code's text;
        - a Set*/Enable*: its values, already checked against the entry's ``args`` ranges and values, are
          stored (``persistence`` decides for how long); the reply is ``[replies]`` with the values when
          the code has fields, else its text; a code in ``emits`` that the readback getter answers with
          (a Table 3 chg row of the setting) follows on the monitoring port.
        """
        name, spec = invocation.name, invocation.spec
        if spec is not None and spec.queued:
            self.queue_command(invocation)
            return
        if name.startswith(GETTER_PREFIX):
            self.plain_getter(invocation)
            return
        if name.startswith(SETTER_PREFIXES) and invocation.values:
            self.settings.store_values(name, invocation.values)
        code = self.reply_code(invocation, GENERIC_SUCCESS)
        if self.spec.code_fields(code):
            self.reply(code, self.format_values(invocation.values))
        else:
            self.reply(code, command_text=invocation.text)
        if name.startswith(SETTER_PREFIXES):
            self.announce_setting(invocation)

    def plain_getter(self, invocation: Invocation) -> None:
        """A Get* without a handler: the stored setting it reads back, else its code's payload."""
        code = self.reply_code(invocation, GENERIC_SUCCESS)
        setter = self.spec.setter_read_by(invocation.name)
        if setter is not None:
            self.reply(code, self.format_values(self.settings.value(setter.name)))
            return
        realtime = self.monitoring.realtime_body(code, self.now())
        if realtime is not None:
            self.reply(code, realtime)  # real-time data (RT chapter), as the monitoring port streams it
            return
        fields = self.spec.code_fields(code)
        if fields:
            stamp = str(self.timestamp_us())
            self.reply(code, ",".join(stamp if field == TIMESTAMP_FIELD else "0" for field in fields))
            return
        self.reply(code, command_text=invocation.text)

    def announce_setting(self, invocation: Invocation) -> None:
        """commands.yaml ``emits``: a changed setting's code on the monitoring port (Table 3 chg), for the
        codes its readback getter answers with and whose fields are the setting's values."""
        spec = invocation.spec
        getter = self.spec.command(spec.readback) if spec is not None and spec.readback else None
        if spec is None or getter is None:
            return
        values = self.settings.value(invocation.name)
        for code in spec.emits:
            if code in getter.replies and len(self.spec.code_fields(code)) == len(values):
                self.emit(code, self.format_values(values), control=False, monitoring=True)

    # ----------------------------------------------------------------------------------------------
    # The motion queue and the offline program being recorded
    # ----------------------------------------------------------------------------------------------
    def check_saving(self, name: str, spec: CommandSpec | None) -> None:
        """RC › StartSaving (p. 215): an instantaneous state-changing command aborts the saving ([1031])."""
        if self.saving_program is None:
            return
        queued = spec is not None and spec.queued  # commands.yaml ``execution`` (§3.1.4)
        if queued or name.startswith(GETTER_PREFIX) or name in ALLOWED_WHILE_SAVING:
            return
        self.saved_programs.pop(str(self.saving_program), None)
        self.saving_program = None
        raise CommandRefused(1031)

    def queue_command(self, invocation: Invocation) -> None:
        """Put a queued command in the FIFO (§3.1.4); its reply, if any, comes when it executes.

        §3.3.2: while a P-Stop 2 configured as "Clear motion" is present, motion commands are ignored and
        [3032][1] is sent again.
        """
        if (
            self.safety.states[PSTOP2] == 1
            and int(self.settings.number("SetPStop2Cfg")) == PSTOP2_CLEARS_MOTION
        ):
            self.safety.set_safety_state(PSTOP2, 1, repeat=True)
            return
        if len(self.motion.queue) >= self.spec.queue_capacity():
            raise CommandRefused(1000)  # Table 1: "Maximum number of queued commands reached."
        self.recovery_limitation(invocation)
        if self.saving_program is not None:
            program = self.saved_programs.setdefault(str(self.saving_program), [])
            if len(program) >= self.spec.program_capacity():
                # Table 1 [1029]: "Offline program full. Maximum program size is 13,000 commands. Saving
                # stopped." The commands saved so far are kept.
                self.saving_program = None
                raise CommandRefused(1029)
            program.append(QueuedCommand(invocation.name, invocation.values, invocation.text))
        if invocation.name.startswith("Set") and invocation.name != "SetCheckpoint":
            self.settings.store_values(invocation.name, invocation.values, in_force=False)
        if invocation.name in ("SetConf", "SetConfTurn"):  # MC pp. 153-154: also disables automatic selection
            self.settings.store_values(invocation.name.replace("Set", "SetAuto", 1), (0,), in_force=False)
        self.motion.enqueue(QueuedCommand(invocation.name, invocation.values, invocation.text))

    def recovery_limitation(self, invocation: Invocation) -> None:
        """Table 2 [2051]: in recovery mode a velocity or acceleration above its cap is limited."""
        quantity = RECOVERY_LIMITED.get(invocation.name)
        if quantity is None or not self.settings.number("SetRecoveryMode") or not invocation.values:
            return
        requested = parse_float(str(invocation.values[0]))
        limit = RECOVERY_FRACTION * 100.0
        if requested is not None and requested > limit:
            text = (
                f"{quantity} {self.format_value(requested)}% will be limited to "
                f"{self.format_value(limit)}% due to recovery mode"
            )
            self.emit(2051, text, control=True, monitoring=True)

    # ----------------------------------------------------------------------------------------------
    # Robot control commands (RC chapter)
    # ----------------------------------------------------------------------------------------------
    def cmd_ActivateRobot(self, inv: Invocation) -> None:
        """RC › ActivateRobot (p. 191): [2000]; already activated → reply, nothing done; 1013 when a
        safety stop or the operation mode prevents it (Table 1)."""
        if self.activated:
            self.reply(2000)
            return
        if self.safety.activation_blocked():
            raise CommandRefused(1013)
        if self.safety.tool_firmware_outdated:
            raise CommandRefused(3039)  # Table 1: "External tool firmware must be updated." (activation)
        self.activated = True
        self.homed = True  # the MCS500 needs no homing (BT › Homing); hs = 1 once activated
        self.safety.error = False
        self.motion.paused = False
        self.reply(2000)
        self.motion.pump()

    def cmd_DeactivateRobot(self, inv: Invocation) -> None:
        """RC › DeactivateRobot (p. 195): [2004]; settings reset, checkpoints discarded."""
        if not self.activated:
            self.reply(2004)
            return
        self.deactivate()

    def cmd_ResetError(self, inv: Invocation) -> None:
        """RC › ResetError (p. 202): [2005] if in error, [2006] otherwise; pm stays 1 (§3.3.1)."""
        if not self.safety.error:
            self.reply(2006)
            return
        if not self.safety.error_resettable:
            raise CommandRefused(1025)
        self.safety.clear_error()
        self.reply(2005)

    def cmd_PauseMotion(self, inv: Invocation) -> None:
        """RC › PauseMotion (p. 200): [2042] always, [3004] if the robot was moving; queue kept."""
        was_moving = self.motion.moving
        self.motion.pause()
        self.reply(2042)
        if was_moving:
            self.reply(3004)
        self.motion.update_motion_flags(suppress_end_of_movement=True)

    def cmd_ResumeMotion(self, inv: Invocation) -> None:
        """RC › ResumeMotion (p. 203): [2043]; also resets the stops awaiting it (§3.3.2, §3.3.4, §3.3.6)."""
        if not self.safety.resume_motion_stops():
            return
        self.motion.paused = False
        self.reply(2043)
        self.motion.pump()

    def cmd_ClearMotion(self, inv: Invocation) -> None:
        """RC › ClearMotion (p. 193): [2044] (both ports, Table 3), pending checkpoints → [3040]."""
        self.motion.stop_and_clear()
        self.motion.paused = True
        self.emit(2044, self.text_for(2044), control=True, monitoring=True)
        self.motion.update_motion_flags()

    def cmd_ResetPStop2(self, inv: Invocation) -> None:
        """Deprecated name of the P-Stop 2 reset (vendor client, facts §8.3 P-6): same as ResumeMotion."""
        self.cmd_ResumeMotion(inv)

    def cmd_ActivateSim(self, inv: Invocation) -> None:
        """RC › ActivateSim (p. 192): only while deactivated ([1027]); m = 0 disables."""
        if self.activated:
            raise CommandRefused(1027)
        mode = inv.integer(0) if inv.values else int(self.settings.number("SetSimModeCfg"))
        if mode not in (0, 1, 2):
            raise CommandRefused(1003)
        self.simulation_mode = mode
        self.reply(2046 if mode == 0 else 2045)

    def cmd_DeactivateSim(self, inv: Invocation) -> None:
        """RC › DeactivateSim (p. 196): [2046]; [1027] while activated."""
        if self.activated:
            raise CommandRefused(1027)
        self.simulation_mode = 0
        self.reply(2046)

    def cmd_SetEob(self, inv: Invocation) -> None:
        """RC › SetEob (p. 205): [2054] enabled / [2055] disabled; kept until reboot."""
        enabled = self._flag(inv)
        self.settings.store_values("SetEob", (enabled,))
        self.reply(2054 if enabled else 2055)

    def cmd_SetEom(self, inv: Invocation) -> None:
        """RC › SetEom (p. 206): [2052] enabled / [2053] disabled; kept until reboot."""
        enabled = self._flag(inv)
        self.settings.store_values("SetEom", (enabled,))
        self.reply(2052 if enabled else 2053)

    def cmd_SetCtrlPortMonitoring(self, inv: Invocation) -> None:
        """RC › SetCtrlPortMonitoring (p. 204): [2096]; the monitoring stream is copied to the control
        port. Enabling it also sends the state messages, which the vendor client waits for ([2007])."""
        enabled = self._flag(inv)
        self.connections.ctrl_port_monitoring = bool(enabled)
        text = "Monitoring on control port enabled" if enabled else "Monitoring on control port disabled"
        self.reply(2096, text)
        if enabled:
            for code, body in self.monitoring.connection_state_messages():
                self.reply(code, body)

    def cmd_SetMonitoringInterval(self, inv: Invocation) -> None:
        """RC › SetMonitoringInterval (p. 207): t in s within the profile range (0.001–1)."""
        self._expect(inv, 1)
        interval = inv.number(0)
        limits = self.spec.monitoring_interval()
        if (limits.min is not None and interval < limits.min - 1e-12) or (
            limits.max is not None and interval > limits.max + 1e-12
        ):
            raise CommandRefused(1003)
        self.monitoring.interval = interval
        self.monitoring_interval_changed()
        code = self.reply_code(inv, 2085)
        if code == 2116:
            self.reply(2116, self.format_value(interval))
        else:
            self.reply(code, command_text=inv.text)

    def monitoring_interval_changed(self) -> None:
        """Tell the monitoring cycle to restart its timeline with the new period."""
        if self.interval_listener is not None:
            self.interval_listener()

    def cmd_GetMonitoringInterval(self, inv: Invocation) -> None:
        """DR › GetMonitoringInterval (p. 242): [2116][t]."""
        self.reply(self.reply_code(inv, 2116), self.format_value(self.monitoring.interval))

    def cmd_SetRealTimeMonitoring(self, inv: Invocation) -> None:
        """RC › SetRealTimeMonitoring (p. 209): codes or names or All; replaces the set; [2117][codes]."""
        self.monitoring.realtime_codes = self.monitoring.resolve_realtime_items(inv.values)
        self.reply(self.reply_code(inv, 2117), ",".join(str(c) for c in self.monitoring.realtime_codes))

    def cmd_GetRealTimeMonitoring(self, inv: Invocation) -> None:
        """DR › GetRealTimeMonitoring (p. 253): [2117][enabled codes] (may be empty)."""
        self.reply(self.reply_code(inv, 2117), ",".join(str(c) for c in self.monitoring.realtime_codes))

    def cmd_SyncCmdQueue(self, inv: Invocation) -> None:
        """RC › SyncCmdQueue (p. 218): [2097][n], a marker in the reply stream."""
        marker = inv.integer(0) if inv.values else 0
        if not 0 <= marker <= 2**32 - 1:
            raise CommandRefused(1003)
        self.reply(self.reply_code(inv, 2097), str(marker))

    def cmd_SetRtc(self, inv: Invocation) -> None:
        """RC › SetRtc (p. 212): sets the wall clock; the reply is not determinable (errata I-14)."""
        self._expect(inv, 1)
        self.rtc_offset = inv.number(0) - time.time()
        rule = inv.spec
        if rule is not None and rule.replies:
            self.reply(rule.replies[0], command_text=inv.text)

    def cmd_GetRtc(self, inv: Invocation) -> None:
        """RT › GetRtc (p. 286): [2140][epoch seconds]."""
        offset = self.rtc_offset
        self.reply(self.reply_code(inv, 2140), str(int(time.time() + offset)))

    def cmd_ConnectionWatchdog(self, inv: Invocation) -> None:
        """RC › ConnectionWatchdog (p. 194): [2177][1] on first arming, [2177][0] when cancelled."""
        self._expect(inv, 1)
        timeout = inv.number(0)
        if timeout < 0 or timeout > (2**32 - 2) / 1000:
            raise CommandRefused(1003)
        if timeout == 0:
            self.connections.cancel_watchdog()
            self.reply(self.reply_code(inv, 2177), "0")
            return
        first = self.connections.watchdog_timeout == 0
        self.connections.arm_watchdog(timeout)
        if first:
            self.reply(self.reply_code(inv, 2177), "1")

    def cmd_SetTimeScaling(self, inv: Invocation) -> None:
        """RC › SetTimeScaling (p. 213): [2015][p], also a chg message on monitoring (Table 3)."""
        self._expect(inv, 1)
        scale = inv.number(0)
        if not 0.001 <= scale <= 100:
            raise CommandRefused(1003)
        self.settings.store_values("SetTimeScaling", (scale,))
        self.reply(2015, self.format_value(scale))
        self.emit(2015, self.format_value(scale), control=False, monitoring=True)

    def cmd_GetTimeScaling(self, inv: Invocation) -> None:
        """DR › GetTimeScaling (p. 259): [2015][p]."""
        self.reply(self.reply_code(inv, 2015), self.format_value(self.settings.number("SetTimeScaling")))

    def cmd_SetRecoveryMode(self, inv: Invocation) -> None:
        """RC › SetRecoveryMode (p. 211): [2049] on / [2050] off, also chg on monitoring (Table 3)."""
        enabled = self._flag(inv)
        self.settings.store_values("SetRecoveryMode", (enabled,))
        code = 2049 if enabled else 2050
        self.emit_state(code, self.text_for(code))

    def cmd_RebootRobot(self, inv: Invocation) -> None:
        """RC › RebootRobot (p. 201): only while deactivated; every connection is closed (§3.3.8)."""
        self.reply(self.reply_code(inv, 2085), command_text=inv.text)
        self.reboot()

    def reboot(self) -> None:
        """Restart: boot defaults, connections closed, [3083][2] until the Reset button (§3.3.8)."""
        self.connections.cancel_watchdog()
        self.motion.cancel_timer()
        self.link.close_all()
        self.boot()
        self.safety.states[3083] = 2  # §3.3.8: the reboot stop awaits the Reset button
        self.monitoring_interval_changed()

    def cmd_TcpDump(self, inv: Invocation) -> None:
        """RC › TcpDump (p. 219): [3035] now, [3036] at the end of the capture."""
        duration = inv.number(0) if inv.values else 60.0
        if duration <= 0:
            raise CommandRefused(1003)
        self.reply(3035, f"TCP dump capture started for {self.format_value(duration, 0)} seconds.")
        if self.tcpdump is not None:
            self.tcpdump.cancel()
        self.tcpdump = self.loop.call_later(duration, self._tcpdump_done)

    def _tcpdump_done(self) -> None:
        self.tcpdump = None
        self.reply(3036)

    def cmd_TcpDumpStop(self, inv: Invocation) -> None:
        """RC › TcpDumpStop (p. 220): [3036]; nothing happens when no capture runs."""
        if self.tcpdump is not None:
            self.tcpdump.cancel()
            self.tcpdump = None
            self.reply(3036)

    def cmd_StartSaving(self, inv: Invocation) -> None:
        """RC › StartSaving (p. 215): [2060]; [1030] if already saving. Queued commands are recorded."""
        if self.saving_program is not None:
            raise CommandRefused(1030)
        program = inv.integer(0) if inv.values else 1
        self.saving_program = program
        self.saved_programs[str(program)] = []
        self.invalid_programs.discard(str(program))  # saved anew: no longer the damaged one
        self.reply(2060)

    def cmd_StopSaving(self, inv: Invocation) -> None:
        """RC › StopSaving (p. 217): [2061][n commands saved.] then [2065] (no looping on the MCS500)."""
        if self.saving_program is None:
            raise CommandRefused(1022)
        count = len(self.saved_programs.get(str(self.saving_program), []))
        self.saving_program = None
        self.reply(2061, f"{count} commands saved.")
        self.reply(2065)

    def cmd_StartProgram(self, inv: Invocation) -> None:
        """RC › StartProgram (p. 214): [2063]; [3017] when no program is saved under that name."""
        name = str(inv.values[0]) if inv.values else "1"
        program = self.saved_programs.get(name)
        if not program:
            raise CommandRefused(3017)
        if name in self.invalid_programs:
            raise CommandRefused(3020)  # Table 1: "Offline program … is invalid" (reported damaged, [3014])
        self.reply(2063, f"Offline program {name} started.")
        for item in program:
            self.motion.enqueue(QueuedCommand(item.name, item.values, item.text))
        self.motion.enqueue(QueuedCommand("_EndOfProgram", (), ""))

    def run__EndOfProgram(self, item: QueuedCommand, now: float) -> ActiveSegment | None:
        self.reply(3013)
        return None

    # ----------------------------------------------------------------------------------------------
    # Data requests (DR and RT chapters)
    # ----------------------------------------------------------------------------------------------
    def cmd_GetStatusRobot(self, inv: Invocation) -> None:
        """RT › GetStatusRobot (p. 288): [2007][as,hs,sm,es,pm,eob,eom] in any state."""
        self.reply(2007, self.status_body())

    def cmd_GetFwVersion(self, inv: Invocation) -> None:
        """DR › GetFwVersion (p. 235): [2081][vX.Y.Z], as in the banner."""
        self.reply(self.reply_code(inv, 2081), f"v{self.config.firmware}")

    def cmd_GetFwVersionFull(self, inv: Invocation) -> None:
        """Vendor client handshake (facts §8.3 P-6): [2082][X.Y.Z.build], consistent with the banner."""
        self.reply(2082, self.firmware_full())

    def cmd_GetRobotSerial(self, inv: Invocation) -> None:
        """DR › GetRobotSerial (p. 257): [2083][serial]."""
        self.reply(self.reply_code(inv, 2083), self.config.serial)

    def cmd_GetProductType(self, inv: Invocation) -> None:
        """DR › GetProductType (p. 251): [2084][MCS500]."""
        self.reply(self.reply_code(inv, 2084), self.spec.product_type())

    def cmd_GetConf(self, inv: Invocation) -> None:
        """DR › GetConf (p. 232): [2029][ce], or [2029][*] with automatic selection."""
        auto = int(self.settings.number("SetAutoConf")) == 1
        self.reply(self.reply_code(inv, 2029), "*" if auto else str(int(self.settings.number("SetConf"))))

    def cmd_GetConfTurn(self, inv: Invocation) -> None:
        """DR › GetConfTurn (p. 233): [2036][ct], or [2036][*] with automatic selection."""
        auto = int(self.settings.number("SetAutoConfTurn")) == 1
        self.reply(self.reply_code(inv, 2036), "*" if auto else str(int(self.settings.number("SetConfTurn"))))

    def _joint_number(self, inv: Invocation) -> int:
        self._expect(inv, 1)
        joint = inv.integer(0)
        if not self.spec.joint_number_valid(joint):
            raise CommandRefused(1003)
        return joint

    def cmd_GetJointLimits(self, inv: Invocation) -> None:
        """DR › GetJointLimits (p. 237): [2090][n,min,max], the effective limits."""
        joint = self._joint_number(inv)
        limits = self.joint_limits()
        body = f"{joint},{self.format_values((limits.lower[joint - 1], limits.upper[joint - 1]))}"
        self.reply(self.reply_code(inv, 2090), body)

    def cmd_GetModelJointLimits(self, inv: Invocation) -> None:
        """DR › GetModelJointLimits (p. 241): [2113][n,min,max], the factory limits."""
        joint = self._joint_number(inv)
        limits = self.factory_joint_limits
        body = f"{joint},{self.format_values((limits.lower[joint - 1], limits.upper[joint - 1]))}"
        self.reply(self.reply_code(inv, 2113), body)

    def cmd_SetJointLimits(self, inv: Invocation) -> None:
        """CC › SetJointLimits (p. 182): inside the factory limits; (n,0,0) restores them; [2092][n]."""
        self._expect(inv, 3)
        joint = inv.integer(0)
        low, high = inv.number(1), inv.number(2)
        if not self.spec.joint_number_valid(joint):
            raise CommandRefused(1003)
        factory = self.factory_joint_limits
        if low == 0 and high == 0:
            self.store.delete(f"joint_limits.{joint}")
        else:
            if not (factory.lower[joint - 1] <= low < high <= factory.upper[joint - 1]):
                raise CommandRefused(1003)
            self.store.set(f"joint_limits.{joint}", [low, high])
        self.reply(self.reply_code(inv, 2092), str(joint))

    def cmd_SetJointLimitsCfg(self, inv: Invocation) -> None:
        """CC › SetJointLimitsCfg (p. 183): [2093][User-defined joint limits enabled./disabled.]."""
        enabled = self._flag(inv)
        self.settings.store_values("SetJointLimitsCfg", (enabled,))
        state = "enabled" if enabled else "disabled"
        self.reply(self.reply_code(inv, 2093), f"User-defined joint limits {state}.")

    def cmd_GetRobotCalibrated(self, inv: Invocation) -> None:
        """DR › GetRobotCalibrated (p. 255): [2122][1] (errata I-5: same code as GetRecoveryMode)."""
        self.reply(self.reply_code(inv, 2122), "1")

    def cmd_GetNetworkOptions(self, inv: Invocation) -> None:
        """DR › GetNetworkOptions (p. 248): [2119][n1,n2..n6] (n2–n6 unused)."""
        keep_alive = int(self.settings.number("SetNetworkOptions"))
        self.reply(self.reply_code(inv, 2119), f"{keep_alive},0,0,0,0,0")

    def cmd_GetCmdPendingCount(self, inv: Invocation) -> None:
        """RT › GetCmdPendingCount (p. 267): [2080][n] commands in the queue."""
        self.reply(self.reply_code(inv, 2080), str(len(self.motion.queue)))

    def cmd_GetCheckpoint(self, inv: Invocation) -> None:
        """DR › GetCheckpoint (p. 230): [2157][n] last reached."""
        self.reply(self.reply_code(inv, 2157), str(self.motion.last_checkpoint))

    def cmd_GetCheckpointDiscarded(self, inv: Invocation) -> None:
        """DR › GetCheckpointDiscarded (p. 231): [2149][n] most recently discarded."""
        self.reply(self.reply_code(inv, 2149), str(self.motion.last_discarded_checkpoint))

    def cmd_GetSafetyStopStatus(self, inv: Invocation) -> None:
        """RT › GetSafetyStopStatus (p. 287): [n][s] for one of the safety-signal codes."""
        self._expect(inv, 1)
        code = inv.integer(0)
        if code not in SAFETY_CODES:
            raise CommandRefused(1003)
        self.reply(code, str(self.safety.states[code]))

    def cmd_GetOperationMode(self, inv: Invocation) -> None:
        """RT › GetOperationMode (p. 268): [m] 0 locked, 1 automatic, 2 manual (errata I-4)."""
        self.reply(self.reply_code(inv, 2176), str(self.safety.operation_mode))

    def cmd_GetTorqueLimitsStatus(self, inv: Invocation) -> None:
        """RT › GetTorqueLimitsStatus (p. 289): [3028][s]."""
        self.reply(self.reply_code(inv, 3028), str(int(self.safety.torque_limit_exceeded)))

    # ----------------------------------------------------------------------------------------------
    # Persistent configuration setters (CC and WZ chapters); the others are plain (plain_command)
    # ----------------------------------------------------------------------------------------------
    def cmd_SetWorkZoneLimits(self, inv: Invocation) -> None:
        """WZ › SetWorkZoneLimits (p. 301): min < max on each axis, zeros restore; [2166]; chg [2165]."""
        values = inv.numbers()
        if len(values) != 6:
            raise CommandRefused(1003)
        if all(v == 0 for v in values):
            self.settings.store_values(inv.name, self.settings.default_of(inv.name))
        elif not all(values[i] < values[i + 3] for i in range(3)):
            raise CommandRefused(1003)
        else:
            self.settings.store_values(inv.name, values)
        self.reply(self.reply_code(inv, GENERIC_SUCCESS), command_text=inv.text)
        self.announce_setting(inv)

    # ----------------------------------------------------------------------------------------------
    # MVK01 vacuum and I/O module (OA chapter); reached only when the module is configured present
    # ----------------------------------------------------------------------------------------------
    def cmd_GetIoSim(self, inv: Invocation) -> None:
        """OA › GetIoSim (p. 308): [2056][bid,e]."""
        self.reply(self.reply_code(inv, 2056), f"1,{int(self.settings.number('SetIoSim'))}")

    def cmd_SetIoSim(self, inv: Invocation) -> None:
        """OA › SetIoSim (p. 328): [2056][bid,e]."""
        self.settings.store_values("SetIoSim", (inv.integer(1),))
        self.reply(self.reply_code(inv, 2056), f"1,{inv.integer(1)}")

    def cmd_GetRtIoStatus(self, inv: Invocation) -> None:
        """OA › GetRtIoStatus (p. 314): [2330][t,bid,present,simMode,errorCode]."""
        sim = int(self.settings.number("SetIoSim"))
        self.reply(self.reply_code(inv, 2330), f"{self.timestamp_us()},1,1,{sim},0")

    def cmd_GetRtInputState(self, inv: Invocation) -> None:
        """OA › GetRtInputState (p. 313): [2341][t,bid,p1..p8]."""
        self.reply(self.reply_code(inv, 2341), f"{self.timestamp_us()},1,0,0,0,0,0,0,0,0")

    def cmd_GetRtOutputState(self, inv: Invocation) -> None:
        """OA › GetRtOutputState (p. 315): [2340][t,bid,p1..p8]."""
        pins = self.store.get("outputs")
        values = pins if isinstance(pins, list) and len(pins) == 8 else [0] * 8
        self.reply(self.reply_code(inv, 2340), f"{self.timestamp_us()},1,{','.join(str(v) for v in values)}")

    def cmd_GetRtVacuumState(self, inv: Invocation) -> None:
        """OA › GetRtVacuumState (p. 317): [2342][t,v,h,p]."""
        vacuum = int(self.vacuum_on)
        self.reply(self.reply_code(inv, 2342), f"{self.timestamp_us()},{vacuum},0,0")

    def cmd_VacuumGrip_Immediate(self, inv: Invocation) -> None:
        """OA › VacuumGrip_Immediate (p. 337)."""
        self.vacuum_on = True
        self.emit(2342, f"{self.timestamp_us()},1,0,0", control=False, monitoring=True)
        self.reply(self.reply_code(inv, 2085), command_text=inv.text)

    def cmd_VacuumRelease_Immediate(self, inv: Invocation) -> None:
        """OA › VacuumRelease_Immediate (p. 339)."""
        self.vacuum_on = False
        self.emit(2342, f"{self.timestamp_us()},0,0,0", control=False, monitoring=True)
        self.reply(self.reply_code(inv, 2085), command_text=inv.text)

    # ----------------------------------------------------------------------------------------------
    # Variables (VAR chapter, beta): persistent, typed by their first value
    # ----------------------------------------------------------------------------------------------
    def _variables(self) -> dict[str, object]:
        stored = self.store.get("variables")
        return dict(stored) if isinstance(stored, dict) else {}

    def cmd_CreateVariable(self, inv: Invocation) -> None:
        """VAR › CreateVariable (p. 347): [2552][name,value,cyclicId,override]; [1552] on a clash."""
        args = inv.command.args
        if len(args) < 2:
            raise CommandRefused(1552, "Missing argument")
        name, raw = args[0], args[1]
        cyclic = args[2] if len(args) > 2 else "0"
        override = args[3] if len(args) > 3 else "0"
        try:
            value = json.loads(raw)
        except ValueError:
            raise CommandRefused(1552, f"Invalid value for {name}") from None
        variables = self._variables()
        existing = variables.get(name)
        if existing is not None and override != "1" and type(existing) is not type(value):
            raise CommandRefused(1552, f"Variable {name} exists with another type")
        if existing is None or override == "1":
            variables[name] = value
            self.store.set("variables", variables)  # type: ignore[arg-type]
        self.reply(2552, f"{name},{json.dumps(variables[name], separators=(',', ':'))},{cyclic},{override}")

    def cmd_DeleteVariable(self, inv: Invocation) -> None:
        """VAR › DeleteVariable (p. 348): [2553][name]; [1553] when unknown."""
        name = inv.command.args[0] if inv.command.args else ""
        variables = self._variables()
        if name not in variables:
            raise CommandRefused(1553, f"Variable {name} does not exist")
        del variables[name]
        self.store.set("variables", variables)  # type: ignore[arg-type]
        self.reply(2553, name)

    def cmd_GetVariable(self, inv: Invocation) -> None:
        """VAR › GetVariable (p. 349): [2551][name,value,cyclicId]; [1551] when unknown."""
        name = inv.command.args[0] if inv.command.args else ""
        variables = self._variables()
        if name not in variables:
            raise CommandRefused(1551, f"Variable {name} does not exist")
        self.reply(2551, f"{name},{json.dumps(variables[name], separators=(',', ':'))},0")

    def cmd_SetVariable(self, inv: Invocation) -> None:
        """VAR › SetVariable (p. 350): same type required; [2554][name,value]; [1554] otherwise."""
        args = inv.command.args
        if len(args) < 2:
            raise CommandRefused(1554, "Missing argument")
        name = args[0]
        variables = self._variables()
        try:
            value = json.loads(",".join(args[1:]))
        except ValueError:
            raise CommandRefused(1554, f"Invalid value for {name}") from None
        if name not in variables or type(variables[name]) is not type(value):
            raise CommandRefused(1554, f"Cannot modify {name}")
        variables[name] = value
        self.store.set("variables", variables)  # type: ignore[arg-type]
        self.reply(2554, f"{name},{json.dumps(value, separators=(',', ':'))}")

    def cmd_ListVariables(self, inv: Invocation) -> None:
        """VAR › ListVariables (p. 350): [2550][var1,var2,…], or [1550][errorMsg] when listing fails (the
        ``variable-store-fault`` stimulus stands in for the failure, whose causes the page does not name)."""
        if self.safety.variable_store_failed:
            raise CommandRefused(1550, "Variable storage is not readable.")
        self.reply(2550, ",".join(sorted(self._variables())))

    # ----------------------------------------------------------------------------------------------
    # Queued commands (MC chapter): receipt
    # ----------------------------------------------------------------------------------------------
    def cmd_Delay(self, inv: Invocation) -> None:
        """MC › Delay (p. 129): a pause after the preceding motions; t ≥ 0 (range not stated)."""
        if inv.values and inv.number(0) < 0:
            raise CommandRefused(1003)
        self.queue_command(inv)

    # ----------------------------------------------------------------------------------------------
    # Queued commands: execution (called by the motion queue, RobotCore.pump)
    # ----------------------------------------------------------------------------------------------
    def execute_queued(self, item: QueuedCommand, now: float) -> ActiveSegment | None:
        runner = getattr(self, f"run_{item.name}", None)
        if runner is not None:
            result: ActiveSegment | None = runner(item, now)
            return result
        if item.name.startswith("Set"):
            self.settings.apply(item.name, item.values)
        return None

    def run_SetCheckpoint(self, item: QueuedCommand, now: float) -> ActiveSegment | None:
        self.motion.checkpoint_reached(int(float(item.values[0])))
        return None

    def run_SetConf(self, item: QueuedCommand, now: float) -> ActiveSegment | None:
        """MC › SetConf (p. 153): also disables automatic posture selection."""
        self.settings.apply("SetConf", item.values)
        self.settings.apply("SetAutoConf", (0,))
        self.settings.received.setdefault("SetAutoConf", (0,))
        return None

    def run_SetConfTurn(self, item: QueuedCommand, now: float) -> ActiveSegment | None:
        """MC › SetConfTurn (p. 154): also disables automatic turn selection."""
        self.settings.apply("SetConfTurn", item.values)
        self.settings.apply("SetAutoConfTurn", (0,))
        return None

    def run_SetAutoConf(self, item: QueuedCommand, now: float) -> ActiveSegment | None:
        """MC › SetAutoConf (p. 143): 0 makes the posture reached so far the desired one."""
        self.settings.apply("SetAutoConf", item.values)
        if int(float(item.values[0])) == 0:
            self.settings.apply("SetConf", (self.elbow() or 1,))
        return None

    def run_SetAutoConfTurn(self, item: QueuedCommand, now: float) -> ActiveSegment | None:
        """MC › SetAutoConfTurn (p. 145): 0 makes the current turn the desired one."""
        self.settings.apply("SetAutoConfTurn", item.values)
        if int(float(item.values[0])) == 0:
            self.settings.apply("SetConfTurn", (self.turn(),))
        return None

    def run_SetMoveMode(self, item: QueuedCommand, now: float) -> ActiveSegment | None:
        """MC › SetMoveMode (p. 167): chg [2189] on monitoring when the mode changes (Table 3)."""
        changed = self.settings.active("SetMoveMode") != item.values
        self.settings.apply("SetMoveMode", item.values)
        if changed:
            self.emit(2189, self.format_values(item.values), control=False, monitoring=True)
        return None

    def run_Delay(self, item: QueuedCommand, now: float) -> ActiveSegment | None:
        duration = item.remaining if item.remaining is not None else float(item.values[0])
        duration /= self.time_scale()
        resume = QueuedCommand("Delay", item.values, item.text)
        return ActiveSegment(HoldSegment(now, duration, self.motion.joints), item, resume)

    # -- joint-space moves -------------------------------------------------------------------------
    def time_scale(self) -> float:
        """SetTimeScaling slows everything without changing paths (RC p. 213)."""
        return max(self.settings.number("SetTimeScaling") / 100.0, TIME_SCALED_MIN)

    def joint_speed_and_accel(self) -> tuple[JointVector, JointVector]:
        """Speeds: SetJointVel capped by SetJointVelLimit; accelerations: SetJointAcc (MC pp. 156–158)."""
        scale = self.time_scale()
        fraction = (
            min(self.settings.active_number("SetJointVel"), self.settings.active_number("SetJointVelLimit"))
            / 100.0
        )
        if self.settings.number("SetRecoveryMode"):
            fraction = min(fraction, RECOVERY_FRACTION)  # recovery mode (RC p. 211)
        accel_fraction = self.settings.active_number("SetJointAcc") / 100.0
        speed = tuple(v * fraction * scale for v in self.config.max_joint_speed)
        accel = tuple(a * accel_fraction * scale * scale for a in self.config.max_joint_accel)
        return (speed[0], speed[1], speed[2], speed[3]), (accel[0], accel[1], accel[2], accel[3])

    def check_joint_limits(self, target: JointVector, item: QueuedCommand) -> None:
        """Table 1 [1007]: a joint is, or would end, outside the user-defined limits (MC p. 130)."""
        limits = self.factory_joint_limits if self.settings.number("SetRecoveryMode") else self.joint_limits()
        index = limits.violation(target)
        if index is not None:
            low, high = limits.lower[index], limits.upper[index]
            text = (
                f"Joint over limit ({self.format_value(target[index], 3)} is not in range "
                f"[{self.format_value(low, 3)},{self.format_value(high, 3)}] for joint {index + 1}). "
                f"- Command: '{item.text}'."
            )
            raise MotionFault(1007, text)

    def joint_segment(self, item: QueuedCommand, now: float, target: JointVector) -> ActiveSegment:
        start = self.motion.joints
        if int(self.settings.active_number("SetMoveMode")) == 1:
            duration = self.settings.active_number("SetMoveDuration") / self.time_scale()
            fastest = self.fastest_joint_move(start, target)
            if duration < fastest:
                duration = self.move_duration_too_short(item, duration, fastest)
            profile = TrapezoidProfile.for_duration(duration)
        else:
            speed, accel = self.joint_speed_and_accel()
            profile = joint_move_profile(start, target, speed, accel)
        resume = QueuedCommand("MoveJoints", item.values, item.text, target_joints=target)
        return ActiveSegment(JointSegment(now, start, target, profile), item, resume)

    def fastest_joint_move(self, start: JointVector, target: JointVector) -> float:
        """The shortest duration of a joint move at the top rated joint velocities and accelerations."""
        scale = self.time_scale()
        speed = tuple(v * scale for v in self.config.max_joint_speed)
        accel = tuple(a * scale * scale for a in self.config.max_joint_accel)
        return joint_move_profile(
            start, target, (speed[0], speed[1], speed[2], speed[3]), (accel[0], accel[1], accel[2], accel[3])
        ).duration

    def move_duration_too_short(self, item: QueuedCommand, requested: float, fastest: float) -> float:
        """MC › SetMoveDurationCfg (p. 161): severity 4 is an error [3051]; 0 and 1 move at top speed."""
        if int(self.settings.active_number("SetMoveDurationCfg")) == 4:
            text = (
                f"Move duration too short: {self.format_value(requested, 3)} s is too short. "
                f"Fastest possible is {self.format_value(fastest, 3)} s. Command: '{item.text}'"
            )
            raise MotionFault(3051, text)
        return fastest

    def _vector(self, item: QueuedCommand) -> JointVector:
        values = [float(v) if not isinstance(v, str) else float(parse_float(v) or 0.0) for v in item.values]
        if len(values) != 4:
            raise MotionFault(1003, self.text_for(1003, item.text))
        return (values[0], values[1], values[2], values[3])

    def run_MoveJoints(self, item: QueuedCommand, now: float) -> ActiveSegment | None:
        target = item.target_joints if item.target_joints is not None else self._vector(item)
        self.check_joint_limits(target, item)
        return self.joint_segment(item, now, target)

    def run_MoveJointsRel(self, item: QueuedCommand, now: float) -> ActiveSegment | None:
        delta = self._vector(item)
        start = self.motion.joints
        target: JointVector = (
            start[0] + delta[0],
            start[1] + delta[1],
            start[2] + delta[2],
            start[3] + delta[3],
        )
        self.check_joint_limits(target, item)
        return self.joint_segment(item, now, target)

    def desired_elbow(self) -> int | None:
        if int(self.settings.active_number("SetAutoConf")) == 1:
            return None
        return int(self.settings.active_number("SetConf")) or None

    def apply_desired_turn(self, joints: JointVector) -> JointVector:
        """Keep θ4 in the desired turn when automatic turn selection is off (MC › SetConfTurn)."""
        if int(self.settings.active_number("SetAutoConfTurn")) == 1:
            return joints
        wanted = int(self.settings.active_number("SetConfTurn"))
        theta4 = joints[3] + 360.0 * (wanted - turn_configuration(joints[3]))
        return (joints[0], joints[1], joints[2], theta4)

    def solve_pose(self, target: Pose, near: JointVector, elbow: int | None) -> JointVector | None:
        limits = self.factory_joint_limits if self.settings.number("SetRecoveryMode") else self.joint_limits()
        return self.kinematics.joints_for(
            target, self.frame("SetWrf"), self.frame("SetTrf"), near, limits, elbow
        )

    def unreachable(self, item: QueuedCommand, *, along_path: bool = False) -> MotionFault:
        """Table 1 [1016] (one of its three texts)."""
        if along_path:
            text = (
                "The requested linear move is not possible due to a pose out of reach along the path. "
                f"- Command: '{item.text}'"
            )
        else:
            text = f"Destination pose out of reach for any configuration. - Command: '{item.text}'"
        return MotionFault(1016, text)

    def _pose(self, item: QueuedCommand) -> Pose:
        x, y, z, gamma = self._vector(item)
        return Pose(x, y, z, gamma)

    def run_MovePose(self, item: QueuedCommand, now: float) -> ActiveSegment | None:
        """MC › MovePose (p. 142): executed as a joint move; 1016 when out of reach."""
        target = item.target_pose if item.target_pose is not None else self._pose(item)
        joints = self.solve_pose(target, self.motion.joints, self.desired_elbow())
        if joints is None:
            raise self.unreachable(item)
        joints = self.apply_desired_turn(joints)
        self.check_joint_limits(joints, item)
        return self.joint_segment(item, now, joints)

    def run_MoveJump(self, item: QueuedCommand, now: float) -> ActiveSegment | None:
        """MC › MoveJump (p. 134): uses the joint velocity settings; simplified to one joint move."""
        return self.run_MovePose(item, now)

    # -- Cartesian moves ---------------------------------------------------------------------------
    def cartesian_segment(self, item: QueuedCommand, now: float, target: Pose) -> ActiveSegment:
        start_joints = self.motion.joints
        start_pose = self.current_pose(joints=start_joints)
        gamma = shortest_rotation(start_pose.gamma, target.gamma)
        if abs(abs(gamma - start_pose.gamma) - 180.0) < 1e-6:
            # MC › MoveLin (p. 136): refused when the reorientation is exactly 180° (two possible paths).
            text = (
                "Linear move is blocked because a joint would rotate by more than 180deg. "
                f"- Command: '{item.text}'"
            )
            raise MotionFault(1010, text)
        target = Pose(target.x, target.y, target.z, gamma)
        elbow = self.elbow(start_joints) or None  # Cartesian moves stay in one workspace zone (BT)
        desired = self.desired_elbow()
        if desired is not None and elbow is not None and desired != elbow:
            raise MotionFault(1033, "Start conf mismatch")

        def solve(pose: Pose, near: JointVector) -> JointVector | None:
            return self.solve_pose(pose, near, elbow if elbow is not None else None)

        reachable, _ = path_is_reachable(start_pose, target, start_joints, solve)
        if not reachable:
            end_ok = solve(target, start_joints) is not None
            raise self.unreachable(item, along_path=end_ok)
        scale = self.time_scale()
        if int(self.settings.active_number("SetMoveMode")) == 1:
            profile = TrapezoidProfile.for_duration(self.settings.active_number("SetMoveDuration") / scale)
        else:
            accel = self.settings.active_number("SetCartAcc") / 100.0
            profile = cartesian_move_profile(
                start_pose,
                target,
                self.settings.active_number("SetCartLinVel") * scale,
                self.settings.active_number("SetCartAngVel") * scale,
                DEFAULT_MAX_CART_LINEAR_ACCEL * accel * scale * scale,
                DEFAULT_MAX_CART_ANGULAR_ACCEL * accel * scale * scale,
            )
        resume = QueuedCommand("MoveLin", item.values, item.text, target_pose=target)
        segment = CartesianSegment(now, start_pose, target, start_joints, solve, profile)
        return ActiveSegment(segment, item, resume)

    def run_MoveLin(self, item: QueuedCommand, now: float) -> ActiveSegment | None:
        """MC › MoveLin (p. 136): a straight line of the TCP; 1016 when the path leaves the workspace."""
        target = item.target_pose if item.target_pose is not None else self._pose(item)
        return self.cartesian_segment(item, now, target)

    def run_MoveLinRelTrf(self, item: QueuedCommand, now: float) -> ActiveSegment | None:
        """MC › MoveLinRelTrf (p. 138): displacement in the current TRF."""
        delta = self._pose(item)
        return self.cartesian_segment(item, now, compose(self.current_pose(joints=self.motion.joints), delta))

    def run_MoveLinRelWrf(self, item: QueuedCommand, now: float) -> ActiveSegment | None:
        """MC › MoveLinRelWrf (p. 139): displacement along WRF axes at the current TCP."""
        d = self._pose(item)
        p = self.current_pose(joints=self.motion.joints)
        return self.cartesian_segment(item, now, Pose(p.x + d.x, p.y + d.y, p.z + d.z, p.gamma + d.gamma))

    # -- velocity moves ----------------------------------------------------------------------------
    def velocity_timeout(self) -> float:
        """MC › SetVelTimeout (p. 176), affected by SetTimeScaling."""
        return self.settings.active_number("SetVelTimeout") / self.time_scale()

    def run_MoveJointsVel(self, item: QueuedCommand, now: float) -> ActiveSegment | None:
        """MC › MoveJointsVel (p. 133): constant velocity for the timeout; stops before a joint limit."""
        velocity = self._vector(item)
        limits = self.joint_limits()
        segment = JointVelocitySegment(now, self.motion.joints, velocity, self.velocity_timeout(), limits)
        return ActiveSegment(segment, item, None)

    def cartesian_velocity(self, item: QueuedCommand, now: float, *, in_tool_frame: bool) -> ActiveSegment:
        vx, vy, vz, wz = self._vector(item)
        start_joints = self.motion.joints
        start_pose = self.current_pose(joints=start_joints)
        if in_tool_frame:
            rotated = compose(Pose(0.0, 0.0, 0.0, start_pose.gamma), Pose(vx, vy, vz, 0.0))
            vx, vy = rotated.x, rotated.y
        elbow = self.elbow(start_joints) or None

        def solve(pose: Pose, near: JointVector) -> JointVector | None:
            return self.solve_pose(pose, near, elbow)

        segment = CartesianVelocitySegment(
            now, start_pose, start_joints, (vx, vy, vz), wz, self.velocity_timeout(), solve
        )
        return ActiveSegment(segment, item, None)

    def run_MoveLinVelTrf(self, item: QueuedCommand, now: float) -> ActiveSegment | None:
        """MC › MoveLinVelTrf (p. 140)."""
        return self.cartesian_velocity(item, now, in_tool_frame=True)

    def run_MoveLinVelWrf(self, item: QueuedCommand, now: float) -> ActiveSegment | None:
        """MC › MoveLinVelWrf (p. 141)."""
        return self.cartesian_velocity(item, now, in_tool_frame=False)

    # ----------------------------------------------------------------------------------------------
    # Helpers
    # ----------------------------------------------------------------------------------------------
    def _expect(self, inv: Invocation, count: int) -> None:
        if len(inv.values) != count:
            raise CommandRefused(1003)

    def _flag(self, inv: Invocation) -> int:
        self._expect(inv, 1)
        value = inv.integer(0)
        if value not in (0, 1):
            raise CommandRefused(1003)
        return value
