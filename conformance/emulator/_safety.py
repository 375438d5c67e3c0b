"""Safety of the emulated robot: the safety-stop signals, error mode and the recovery from both.

Sources: §3.3.1 (error mode), §3.3.2–§3.3.11 (safety stops), RT › GetSafetyStopStatus, Table 1 (the
faults a robot raises by itself) and the stimulus port (docs/contracts.md) that stands in for the wires
of a real robot. Messages go out through the robot (:meth:`RobotCore.emit`), so a mutant that breaks the
output breaks it here too.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from conformance.emulator._robot import RobotCore

#: Safety-signal codes (Table 3; RT › GetSafetyStopStatus): 1 present, 2 gone but not reset, 0 reset.
SAFETY_CODES: tuple[int, ...] = (3032, 3069, 3070, 3080, 3081, 3082, 3083, 3084, 3085, 3086, 3087)
#: Stops that remove motor power: the robot is deactivated and cannot be activated until reset (§3.3.3,
#: §3.3.5, §3.3.7–§3.3.11).
POWER_REMOVING_STOPS = frozenset({3069, 3070, 3080, 3082, 3083, 3084, 3085, 3087})
#: Stops whose state 2 the Reset button of the power supply clears (§3.3.3, §3.3.5, §3.3.7, §3.3.8,
#: §3.3.10; §3.3.11 says "a reset", errata I-42: both the button and ResumeMotion clear 3087).
RESET_BUTTON_STOPS = frozenset({3069, 3070, 3080, 3082, 3083, 3085, 3087})
#: Stops whose state 2 ResumeMotion clears (§3.3.2 P-Stop 2, §3.3.4 enabling device, §3.3.6
#: connection drop, CY MinorErrorResettable for 3087).
RESUME_MOTION_STOPS = frozenset({3032, 3081, 3086, 3087})
#: The connection-drop stop (§3.3.6, code per errata I-1).
CONNECTION_DROP_STOP = 3086
#: The P-Stop 2 (§3.3.2) and its "Clear motion" configuration (CC › SetPStop2Cfg p. 185: 2 pause, 3 clear).
PSTOP2 = 3032
PSTOP2_CLEARS_MOTION = 3
#: Faults that ResetError cannot clear ([1025]; a reboot is needed): see :meth:`Safety.stimulus_fault`.
NON_RESETTABLE_FAULTS = frozenset({3006, 3009, 3046, 3047, 3050})
#: Faults that are only reported (no error mode): see :meth:`Safety.stimulus_fault`.
REPORT_ONLY_FAULTS = frozenset({3014, 3042})
#: Time the robot takes to come to a complete stop after a standstill fault (§3.3.10; not stated).
STANDSTILL_STOP_TIME = 0.1
#: Operation modes of the key switch (RT › GetOperationMode): 0 locked, 1 automatic, 2 manual.
LOCKED, AUTOMATIC, MANUAL = 0, 1, 2


class Safety:
    """Safety-stop states, error mode and the physical conditions that block motion or activation."""

    def __init__(self, robot: RobotCore) -> None:
        self.robot = robot
        self.boot()

    def boot(self) -> None:
        """Power-on: no stop present, not in error (the reboot stop is set by :meth:`Robot.reboot`)."""
        self.states: dict[int, int] = dict.fromkeys(SAFETY_CODES, 0)
        self.error = False
        self.error_code: int | None = None
        self.error_resettable = True
        self.hardware_fault = False
        self.operation_mode = AUTOMATIC
        self.enabling_device_pressed = False
        self.torque_limit_exceeded = False
        self.drive_overload = False  # Table 3 [3048]: drive 1 near or in overload (stimulus)
        self.mastering_lost = False  # Table 1 [1024]: motion commands refused (stimulus)
        self.tool_firmware_outdated = False  # Table 1 [3039]: activation fails (stimulus)
        self.variable_store_failed = False  # Table 1 [1550]: ListVariables fails (stimulus)
        self.minor_error_active = False

    # ----------------------------------------------------------------------------------------------
    # Safety signals (§3.3.2–§3.3.11)
    # ----------------------------------------------------------------------------------------------
    def set_safety_state(self, code: int, value: int, *, repeat: bool = False) -> None:
        """Change one safety-signal state and announce it on both ports (Tables 2 and 3)."""
        if self.states.get(code) == value and not repeat:
            return
        self.states[code] = value
        self.robot.emit_state(code, str(value))

    def power_removed(self) -> bool:
        """A stop that removes motor power is present or not yet reset."""
        return any(self.states[code] != 0 for code in POWER_REMOVING_STOPS)

    def motion_blocked(self) -> bool:
        """A safety signal keeps the queue from running (present or awaiting its reset)."""
        return any(state != 0 for state in self.states.values())

    def activation_blocked(self) -> bool:
        """ActivateRobot fails (1013) under a power-removing stop, a hardware fault, or in manual mode
        without the enabling device pressed half-way (§3.3.5)."""
        if self.power_removed() or self.hardware_fault:
            return True
        return self.operation_mode == LOCKED or (
            self.operation_mode == MANUAL and not self.enabling_device_pressed
        )

    def pstop2_clears_motion(self) -> bool:
        """§3.3.2: a P-Stop 2 configured "Clear motion" (SetPStop2Cfg 3) deletes the queue."""
        return int(self.robot.settings.number("SetPStop2Cfg")) == PSTOP2_CLEARS_MOTION

    def resume_motion_stops(self) -> bool:
        """ResumeMotion (RC p. 203): False while one of its stops is still present (it is announced
        again); else every such stop awaiting the reset goes to 0 and True."""
        present = [code for code in RESUME_MOTION_STOPS if self.states[code] == 1]
        if present:
            # The stop is still present: resuming is not possible (CY: no active safety stop signal).
            self.set_safety_state(present[0], 1, repeat=True)
            return False
        for code in sorted(RESUME_MOTION_STOPS):
            if self.states[code] == 2:
                self.set_safety_state(code, 0)
        if self.states[3087] == 0:
            self.minor_error_active = False
        return True

    # ----------------------------------------------------------------------------------------------
    # Error mode (§3.3.1)
    # ----------------------------------------------------------------------------------------------
    def enter_error_mode(self, code: int, text: str, *, resettable: bool = True) -> None:
        """Report ``code``; when activated, stop, clear the queue and enter error mode (es = 1, pm = 1).

        "The robot enters error mode when it encounters an issue while executing a command ... or due
        to a hardware problem"; "all pending motion commands are canceled". An error occurring while the
        robot is deactivated is reported but does not put it in error (RC › ResetError).
        """
        robot = self.robot
        robot.reply(code, text)
        if not robot.activated:
            robot.publish_status()
            return
        robot.motion.stop_and_clear()
        self.error = True
        self.error_code = code
        self.error_resettable = resettable
        robot.motion.paused = True
        robot.motion.update_motion_flags()
        robot.publish_status()

    def clear_error(self) -> None:
        self.error = False
        self.error_code = None

    # ----------------------------------------------------------------------------------------------
    # Stops
    # ----------------------------------------------------------------------------------------------
    def power_off_stop(self, code: int) -> None:
        """A stop that cuts motor power: full stop, queue cleared, deactivated (§3.3.3 E-Stop/P-Stop 1).

        Sends [code][1], [2044] and [2004] (and [3040] for pending checkpoints).
        """
        robot = self.robot
        self.set_safety_state(code, 1)
        if robot.activated:
            robot.motion.stop_and_clear()
            robot.emit(2044, robot.text_for(2044), control=True, monitoring=True)
            robot.deactivate()
        robot.publish_status()

    def connection_dropped_stop(self) -> None:
        """Connection-drop safety stop [3086][1] (§3.3.6, code per errata I-1): motion stops at once."""
        robot = self.robot
        if robot.activated:
            robot.motion.stop_and_clear()
            robot.motion.paused = True
            robot.motion.update_motion_flags()
        self.set_safety_state(CONNECTION_DROP_STOP, 1)
        robot.publish_status()

    def connection_reopened(self) -> None:
        """§3.3.6: "Once a new TCP/IP connection is established, the robot will send [3086][2]"."""
        if self.states[CONNECTION_DROP_STOP] == 1:
            self.set_safety_state(CONNECTION_DROP_STOP, 2)

    # ----------------------------------------------------------------------------------------------
    # Stimuli: physical events of the stimulus port (docs/contracts.md; §3.3.2–§3.3.11)
    # ----------------------------------------------------------------------------------------------
    def stimulus_estop(self, pressed: bool) -> None:
        """§3.3.3: E-Stop → [3070][1] + [2044] + [2004]; release → [3070][2]; Reset → [3070][0]."""
        if pressed:
            self.power_off_stop(3070)
        elif self.states[3070] == 1:
            self.set_safety_state(3070, 2)

    def stimulus_pstop1(self, asserted: bool) -> None:
        """§3.3.3: P-Stop 1 (automatic mode) → [3069][1] + [2044] + [2004]; cleared → [3069][2]."""
        if asserted:
            self.power_off_stop(3069)
        elif self.states[3069] == 1:
            self.set_safety_state(3069, 2)

    def stimulus_pstop2(self, asserted: bool) -> None:
        """§3.3.2: P-Stop 2 → [3032][1], stop without brakes; "Clear motion" (SetPStop2Cfg 3) deletes the
        queue, "Pause motion" (2) keeps it; removal → [3032][2]; ResumeMotion → [2043] + [3032][0]."""
        robot = self.robot
        if asserted:
            self.set_safety_state(PSTOP2, 1, repeat=True)
            if robot.activated:
                if self.pstop2_clears_motion():
                    robot.motion.stop_and_clear()
                else:
                    robot.motion.pause()
                robot.motion.paused = True
                robot.motion.update_motion_flags()
            robot.publish_status()
        elif self.states[PSTOP2] == 1:
            self.set_safety_state(PSTOP2, 2)

    def stimulus_reset(self) -> None:
        """Reset button of the power supply: every stop awaiting it goes from 2 to 0 (§3.3.3–§3.3.10)."""
        for code in sorted(RESET_BUTTON_STOPS):
            if self.states[code] == 2:
                self.set_safety_state(code, 0)
        if self.states[3087] == 0:
            self.minor_error_active = False

    def stimulus_enabling_device(self, pressed: bool) -> None:
        """§3.3.4: in manual mode, not pressed half-way → [3081][1] and motion paused; pressed → [3081][2]."""
        self.enabling_device_pressed = pressed
        if self.operation_mode != MANUAL:
            return
        if pressed:
            if self.states[3081] == 1:
                self.set_safety_state(3081, 2)
        else:
            self.enabling_device_released()

    def enabling_device_released(self) -> None:
        robot = self.robot
        self.set_safety_state(3081, 1)
        if robot.activated:
            robot.motion.pause()
            robot.motion.update_motion_flags()
        robot.publish_status()

    def stimulus_operation_mode(self, mode: int) -> None:
        """§3.3.5: any change → full stop, motor power removed, [3080][1] (Locked) or [3080][2]."""
        robot = self.robot
        if mode == self.operation_mode:
            return
        self.operation_mode = mode
        # Every change of the key position is a stop of its own, announced even when the previous one
        # was not reset yet (Manual → Automatic without the Reset button in between).
        self.set_safety_state(3080, 1 if mode == LOCKED else 2, repeat=True)
        if robot.activated:
            robot.motion.stop_and_clear()
            robot.emit(2044, robot.text_for(2044), control=True, monitoring=True)
            robot.deactivate()
        if mode == MANUAL and not self.enabling_device_pressed:
            self.set_safety_state(3081, 1)
        elif mode != MANUAL and self.states[3081] != 0:
            self.set_safety_state(3081, 0)

    def stimulus_voltage_fluctuation(self) -> None:
        """§3.3.7: [3082][1], full stop, motor power removed, then [3082][2]; Reset → [3082][0]."""
        self.power_off_stop(3082)
        self.set_safety_state(3082, 2)

    def stimulus_redundancy_fault(self) -> None:
        """§3.3.9: [3084][1], full stop, motor power removed; only a reboot clears it (CY Table 21)."""
        self.power_off_stop(3084)

    def stimulus_standstill_fault(self) -> None:
        """§3.3.10: [3085][1], motor power removed, [3085][2] once stopped; Reset → [3085][0]."""
        self.power_off_stop(3085)
        self.robot.loop.call_later(STANDSTILL_STOP_TIME, self._standstill_stopped)

    def _standstill_stopped(self) -> None:
        if self.states[3085] == 1:
            self.set_safety_state(3085, 2)

    def stimulus_minor_error(self, present: bool) -> None:
        """§3.3.11: [3087][1] (power removed, deactivated); resolved → [3087][2]; a reset → [3087][0]."""
        if present:
            self.minor_error_active = True
            self.power_off_stop(3087)
        elif self.states[3087] == 1:
            self.set_safety_state(3087, 2)

    def stimulus_fault(self, code: int) -> None:
        """A Table 1 fault the robot raises by itself (stimulus ``fault CODE``), sent on the control port.

        - error mode when activated, cleared by ResetError (§3.3.1; codes.yaml ``enters``): 3005, 3026,
          3027, 3029, 3037, 3041, 3043, 3044, 3049, and 3045 (not stated; Table 1: "sent when the robot is
          in error due to an imminent collision");
        - error mode that ResetError cannot clear — ResetError answers [1025], activation fails until a
          reboot (``reboot`` stimulus, the power cycle the texts ask for): 3006 and 3046 (``not-resettable``,
          errata X-5), and the not-stated 3009 ("Restart the robot"), 3047 ("power-cycle the robot") and
          3050 (power lost: the robot "is going to shutdown"; the emulator does not switch itself off, it
          stays in this error until the ``reboot`` stimulus stands in for the power coming back);
        - reported only, no error mode (not stated; neither is a hardware fault of the running robot):
          3014 (a saved offline program is damaged) and 3042 (the previous firmware update failed).

        While deactivated every fault is reported without error mode (RC › ResetError); a non-resettable
        one still blocks activation until the reboot.
        """
        robot = self.robot
        if code in REPORT_ONLY_FAULTS:
            if (
                code == 3014
            ):  # "a saved offline program is damaged": every saved one, by the emulator's choice
                robot.invalid_programs.update(robot.saved_programs)
            robot.reply(code, robot.text_for(code))
            return
        resettable = code not in NON_RESETTABLE_FAULTS
        if not resettable:
            self.hardware_fault = True
        self.enter_error_mode(code, robot.text_for(code), resettable=resettable)

    def stimulus_torque_limit(self, exceeded: bool) -> None:
        """MC › SetTorqueLimitsCfg (p. 173): severity 1 status [3028]; 2 also pauses; 4 also error [3029]."""
        robot = self.robot
        severity = int(robot.settings.active_number("SetTorqueLimitsCfg"))
        if exceeded == self.torque_limit_exceeded:
            return
        self.torque_limit_exceeded = exceeded
        if severity == 0:
            return
        robot.emit_state(3028, str(int(exceeded)))
        if exceeded and severity == 2 and robot.activated:
            robot.motion.pause()
            robot.motion.update_motion_flags()
            robot.publish_status()
        elif exceeded and severity == 4:
            self.enter_error_mode(3029, robot.text_for(3029))

    def stimulus_drive_overload(self, overloaded: bool) -> None:
        """Table 3 [3048][flags]: one flag per drive, drive 1 first, 1 when near or in overload; a state
        message (chg) of the monitoring port. The stimulus overloads drive 1."""
        if overloaded == self.drive_overload:
            return
        self.drive_overload = overloaded
        flags = [int(overloaded)] + [0] * (len(self.robot.motion.joints) - 1)
        self.robot.emit(3048, ",".join(str(flag) for flag in flags), control=False, monitoring=True)

    def stimulus_hard_deceleration(self) -> None:
        """Table 3 [2226][t,hardDecel,linDistance,angDistance]: a hard deceleration starts (1) and, once
        the robot has stopped, finishes (0) with the distances covered meanwhile (0 for a robot at rest;
        the units are not stated)."""
        robot = self.robot
        robot.emit(2226, f"{robot.timestamp_us()},1,0.000000,0.000000", control=False, monitoring=True)
        robot.motion.stop_and_clear()
        robot.motion.update_motion_flags()
        robot.emit(2226, f"{robot.timestamp_us()},0,0.000000,0.000000", control=False, monitoring=True)

    def stimulus_mastering_lost(self, lost: bool) -> None:
        """Table 1 [1024]: mastering lost (a hardware condition); motion commands are refused meanwhile."""
        self.mastering_lost = lost

    def stimulus_tool_firmware_outdated(self, outdated: bool) -> None:
        """Table 1 [3039]: the external tool's firmware must be updated; ActivateRobot fails meanwhile."""
        self.tool_firmware_outdated = outdated

    def stimulus_variable_store_fault(self, failed: bool) -> None:
        """Table 1 [1550]: the variable store cannot be read; ListVariables fails meanwhile."""
        self.variable_store_failed = failed
