"""The robot state machine: activation, the motion queue, error mode and safety stops.

Sources: §3.1.4 (queued vs instantaneous), §3.1.5 (default values), §3.3.1 (error mode), §3.3.2–§3.3.11
(safety stops), RT › GetStatusRobot (the 2007 fields) and the facts reference §4–§5. The command
handlers live in :mod:`conformance.emulator._handlers` (class :class:`~conformance.emulator.Robot`);
this module holds what they share. Nothing here touches a socket: messages go out through a
:class:`RobotLink` that the server provides, and time comes from :meth:`RobotCore.now` (the event
loop's monotonic clock), so motion runs in simulated real time.
"""

from __future__ import annotations

import asyncio
import math
import re
from collections import deque
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from typing import Protocol

from conformance.emulator._catalog import REALTIME_CODES, ArgumentRule, Catalog, CommandRule
from conformance.emulator._config import EmulatorConfig
from conformance.emulator._kinematics import (
    IDENTITY,
    JointLimits,
    JointVector,
    Kinematics,
    Pose,
    elbow_configuration,
    turn_configuration,
)
from conformance.emulator._motion import ZERO_JOINTS, Segment
from conformance.emulator._state_store import JsonValue, StateStore
from conformance.emulator._texts import BUILTIN_TEXTS, is_plain_text
from conformance.protocol import Command, encode_message, format_number, parse_float, parse_int
from conformance.spec import load_specs

Value = float | int | str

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

#: Defaults commands.yaml does not state (not a copy of it: the emulator's own choices where it is silent).
#: SetConf / SetConfTurn: the spec's default is ``*`` (automatic selection, DR › GetConf p. 232, GetConfTurn
#: p. 233); which configuration is in force when SetAutoConf(0) comes without a SetConf is not stated:
#: elbow 1 and turn 0. SetPayload: the spec states m = 0 only (commands.yaml notes: "the default centre
#: of mass is not stated", RC › SetPayload): the centre of mass is taken as 0,0,0 in the FRF.
UNSTATED_DEFAULTS: dict[str, tuple[Value, ...]] = {
    "SetConf": (1,),
    "SetConfTurn": (0,),
    "SetPayload": (0.0, 0.0, 0.0, 0.0),
}

#: Real-time data whose payload has no timestamp: GetJoints [2026] and GetPose [2027] (RT chapter).
UNSTAMPED_REALTIME_CODES = frozenset({2026, 2027})
#: Real-time codes the monitoring port sends only when their value changes (2218 elbow, 2219 turn
#: configuration; Table 3 chg), not every cycle.
ON_CHANGE_CODES = (2218, 2219)


class RobotLink(Protocol):
    """What the robot needs from the server: deliver bytes, close connections."""

    @property
    def control_connected(self) -> bool: ...

    def send_control(self, data: bytes) -> None: ...

    def send_monitors(self, data: bytes) -> None: ...

    def close_control(self) -> None: ...

    def close_all(self) -> None: ...


class NullLink:
    """A link to nowhere (a robot without a server, e.g. in unit tests)."""

    @property
    def control_connected(self) -> bool:
        return False

    def send_control(self, data: bytes) -> None:
        pass

    def send_monitors(self, data: bytes) -> None:
        pass

    def close_control(self) -> None:
        pass

    def close_all(self) -> None:
        pass


class CommandRefused(Exception):
    """A command answered with an error code on receipt (never error mode, §3.3.1)."""

    def __init__(self, code: int, text: str | None = None) -> None:
        super().__init__(code, text)
        self.code = code
        self.text = text


class MotionFault(Exception):
    """An error met while executing a queued command: the robot enters error mode (§3.2.1, §3.3.1)."""

    def __init__(self, code: int, text: str) -> None:
        super().__init__(code, text)
        self.code = code
        self.text = text


@dataclass(frozen=True)
class Invocation:
    """A received command after validation: canonical name, parsed values, the text to echo."""

    name: str
    command: Command
    text: str
    values: tuple[Value, ...]
    rule: CommandRule | None

    def number(self, index: int) -> float:
        value = self.values[index]
        if isinstance(value, str):
            parsed = parse_float(value)
            if parsed is None:
                raise CommandRefused(1003)
            return parsed
        return float(value)

    def integer(self, index: int) -> int:
        value = self.values[index]
        if isinstance(value, int):
            return value
        if isinstance(value, float) and value.is_integer():
            return int(value)
        parsed = parse_int(str(value))
        if parsed is None:
            raise CommandRefused(1003)
        return parsed

    def numbers(self) -> tuple[float, ...]:
        return tuple(self.number(i) for i in range(len(self.values)))


@dataclass
class QueuedCommand:
    """One entry of the motion queue (FIFO, §3.1.4)."""

    name: str
    values: tuple[Value, ...]
    text: str
    #: Joint or pose target already resolved (a resumed or relative move).
    target_joints: JointVector | None = None
    target_pose: Pose | None = None
    #: Remaining time of a Delay interrupted by PauseMotion.
    remaining: float | None = None


@dataclass
class ActiveSegment:
    """The segment being played and how to resume it after PauseMotion."""

    segment: Segment
    source: QueuedCommand
    resume: QueuedCommand | None = None


@dataclass
class MotionState:
    """The moving parts, grouped so that mutants can inspect them."""

    queue: deque[QueuedCommand] = field(default_factory=deque)
    active: ActiveSegment | None = None
    joints: JointVector = ZERO_JOINTS
    timer: asyncio.TimerHandle | None = None
    moving: bool = False
    end_of_block: bool = True


def _value_text(value: Value, decimals: int = 6) -> str:
    if isinstance(value, str):
        return value
    return format_number(value, decimals)


class RobotCore:
    """State and shared mechanics of the emulated MCS500; subclass :class:`Robot` to change behaviour."""

    #: Cartesian commands the vendor client pads to 6 values ``x,y,z,0,0,γ`` (interop notes).
    CARTESIAN_COMMANDS = frozenset(
        {
            "MovePose",
            "MoveLin",
            "MoveLinRelTrf",
            "MoveLinRelWrf",
            "MoveLinVelTrf",
            "MoveLinVelWrf",
            "MoveJump",
            "SetTrf",
            "SetWrf",
        }
    )

    def __init__(
        self,
        config: EmulatorConfig,
        catalog: Catalog,
        store: StateStore,
        link: RobotLink | None = None,
        loop: asyncio.AbstractEventLoop | None = None,
    ) -> None:
        self.config = config
        self.catalog = catalog
        self.store = store
        self.link: RobotLink = link if link is not None else NullLink()
        self._loop = loop
        self.kinematics = Kinematics(catalog.geometry)
        self.motion = MotionState()
        self.settings: dict[str, tuple[Value, ...]] = {}
        self.active_settings: dict[str, tuple[Value, ...]] = {}
        self.safety: dict[int, int] = dict.fromkeys(SAFETY_CODES, 0)
        self._handler_names: dict[str, str] = {
            name[4:].lower(): name for name in dir(type(self)) if name.startswith("cmd_")
        }
        self._last_status: tuple[int, ...] | None = None
        self._watchdog: asyncio.TimerHandle | None = None
        #: Called when SetMonitoringInterval changes the period (the server wires the monitoring cycle).
        self.interval_listener: Callable[[], None] | None = None
        self.rtc_offset = 0.0
        self.vacuum_on = False
        self.boot()

    # ----------------------------------------------------------------------------------------------
    # Time and output
    # ----------------------------------------------------------------------------------------------
    @property
    def loop(self) -> asyncio.AbstractEventLoop:
        if self._loop is None:
            self._loop = asyncio.get_running_loop()
        return self._loop

    def now(self) -> float:
        """Seconds on the event loop's monotonic clock (the robot's own timer, RC › SetRtc)."""
        return self.loop.time()

    def timestamp_us(self, now: float | None = None) -> int:
        """Monotonic microsecond timestamp of real-time data (§3.2.3; RT › GetRtc)."""
        return int((self.now() if now is None else now) * 1_000_000)

    def format_message(self, code: int, body: str) -> bytes:
        """The bytes of one message (``[dddd][body]`` + NUL, §3.2); the codec does the encoding."""
        return encode_message(code, body)

    def format_value(self, value: Value, decimals: int = 6) -> str:
        """Number text: integers as is, floats with at most 9 decimals (§3.2)."""
        return _value_text(value, decimals)

    def format_values(self, values: Iterable[Value], decimals: int = 6) -> str:
        """Comma-separated values without blanks (§3.2.3 note)."""
        return ",".join(self.format_value(v, decimals) for v in values)

    def text_for(self, code: int, command_text: str = "") -> str:
        """Descriptive text of a code: the spec's when plain, else the built-in one (Tables 1, 2)."""
        spec_text = self.catalog.code_texts.get(code)
        if spec_text is not None and is_plain_text(spec_text):
            return spec_text
        template = BUILTIN_TEXTS.get(code, spec_text if spec_text is not None and spec_text.isascii() else "")
        return template.replace("{command}", _safe_echo(command_text))

    def emit(self, code: int, body: str, *, control: bool = True, monitoring: bool = False) -> None:
        """Send one message on the control port and/or every monitoring connection.

        With SetCtrlPortMonitoring(1) the control port also gets every monitoring message, once
        (§3.1.2 note; RC › SetCtrlPortMonitoring).
        """
        data = self.format_message(code, body)
        if monitoring:
            self.link.send_monitors(data)
        if control or (monitoring and self.ctrl_port_monitoring):
            self.link.send_control(data)

    def reply(self, code: int, body: str | None = None, command_text: str = "") -> None:
        """A control-port reply; without a body the code's descriptive text is sent."""
        self.emit(code, body if body is not None else self.text_for(code, command_text))

    def emit_state(self, code: int, body: str) -> None:
        """A state message: control port and monitoring port (Table 2 and Table 3 chg rows)."""
        self.emit(code, body, control=True, monitoring=True)

    # ----------------------------------------------------------------------------------------------
    # Boot, settings and persistence (§3.1.5)
    # ----------------------------------------------------------------------------------------------
    def boot(self) -> None:
        """Power-on state: defaults for every boot and deactivation setting, persistent ones restored."""
        self.activated = False
        self.homed = False
        self.simulation_mode = 0
        self.error = False
        self.error_code: int | None = None
        self.error_resettable = True
        self.hardware_fault = False
        self.paused = False
        self.ctrl_port_monitoring = False
        self.operation_mode = 1  # 0 locked, 1 automatic, 2 manual (RT › GetOperationMode)
        self.enabling_device_pressed = False
        self.torque_limit_exceeded = False
        self.drive_overload = False  # Table 3 [3048]: drive 1 near or in overload (stimulus)
        self.firmware_upgrading = False  # Table 1 [3002]: new control connections refused (stimulus)
        self.mastering_lost = False  # Table 1 [1024]: motion commands refused (stimulus)
        self.tool_firmware_outdated = False  # Table 1 [3039]: activation fails (stimulus)
        self.variable_store_failed = False  # Table 1 [1550]: ListVariables fails (stimulus)
        self.invalid_programs: set[str] = set()  # Table 1 [3020]: damaged programs ([3014])
        self.minor_error_active = False
        self.last_checkpoint = 0
        self.last_discarded_checkpoint = 0
        self.realtime_codes: tuple[int, ...] = ()  # nothing enabled after power-up (RC p. 209)
        self.watchdog_timeout = 0.0
        self.saving_program: int | None = None
        self.saved_programs: dict[str, list[QueuedCommand]] = {}
        self.tcpdump: asyncio.TimerHandle | None = None
        self.safety = dict.fromkeys(SAFETY_CODES, 0)
        self.motion.queue.clear()
        self.motion.active = None
        self.motion.moving = False
        self.motion.end_of_block = True
        self.motion.joints = self.config.boot_joints
        self.settings = {}
        for name in self.setting_names():
            self.settings[name] = self.stored_or_default(name)
        self.active_settings = dict(self.settings)
        interval = self.config.monitoring_interval
        default_interval = self.catalog.monitoring_interval.default or 0.015
        self.monitoring_interval = interval if interval is not None else default_interval
        self._last_status = None

    def setting_names(self) -> list[str]:
        """Every setter with a default in commands.yaml (the only source of defaults)."""
        return [
            rule.name
            for rule in self.catalog.commands.values()
            if rule.default is not None and rule.name.startswith(("Set", "Enable"))
        ]

    def default_of(self, name: str) -> tuple[Value, ...]:
        """commands.yaml ``default`` when it gives a value of the right type for every argument; else
        the emulator's choice where the spec leaves a value unstated (``UNSTATED_DEFAULTS``); else none."""
        rule = self.catalog.lookup(name)
        if rule is None:
            return ()
        values = tuple(_as_value(v) for v in rule.default or ())
        usable = tuple(v for v in values if v is not None)
        textual = rule.args is not None and any(
            a.type.lower() in {"string", "text", "name"} for a in rule.args
        )
        typed = len(usable) == len(values) and (textual or not any(isinstance(v, str) for v in usable))
        complete = not rule.args or len(usable) == len(rule.args)
        if usable and typed and (complete or name not in UNSTATED_DEFAULTS):
            return usable
        return UNSTATED_DEFAULTS.get(name, ())

    def persistence_of(self, name: str) -> str:
        """commands.yaml ``persistence`` (§3.1.5): persistent, boot, deactivation or none."""
        rule = self.catalog.lookup(name)
        if rule is not None and rule.persistence in {"persistent", "boot", "deactivation"}:
            return rule.persistence
        return "none"

    def stored_or_default(self, name: str) -> tuple[Value, ...]:
        if self.persistence_of(name) == "persistent":
            stored = self.store.get(f"setting.{name}")
            if isinstance(stored, list):
                values = tuple(_as_value(v) for v in stored)
                if all(v is not None for v in values):
                    return tuple(v for v in values if v is not None)
        return self.default_of(name)

    def store_setting(self, name: str, values: tuple[Value, ...], *, active: bool = True) -> None:
        """Record a setting as received (what Get* reads back); persistent ones go to the SD card."""
        self.settings[name] = values
        if active:
            self.active_settings[name] = values
        if self.persistence_of(name) == "persistent":
            as_json: list[JsonValue] = list(values)
            self.store.set(f"setting.{name}", as_json)

    def setting(self, name: str) -> tuple[Value, ...]:
        """The setting as last received (DR chapter: queries return the most recently received Set*)."""
        return self.settings.get(name) or self.default_of(name)

    def active(self, name: str) -> tuple[Value, ...]:
        """The setting in force for the motion being executed (queued setters apply when dequeued)."""
        return self.active_settings.get(name) or self.setting(name)

    def active_number(self, name: str, index: int = 0) -> float:
        values = self.active(name)
        value = values[index] if index < len(values) else 0.0
        return float(value) if not isinstance(value, str) else float(parse_float(value) or 0.0)

    def setting_number(self, name: str, index: int = 0) -> float:
        values = self.setting(name)
        value = values[index] if index < len(values) else 0.0
        return float(value) if not isinstance(value, str) else float(parse_float(value) or 0.0)

    def reset_deactivation_settings(self) -> None:
        """DeactivateRobot (RC p. 195) and §3.1.5: motion-command settings return to their defaults."""
        for name in list(self.settings):
            if self.persistence_of(name) == "deactivation":
                self.settings[name] = self.default_of(name)
                self.active_settings[name] = self.settings[name]

    # ----------------------------------------------------------------------------------------------
    # Geometry helpers
    # ----------------------------------------------------------------------------------------------
    def joint_limits(self) -> JointLimits:
        """Effective limits: user limits with SetJointLimitsCfg(1), else the factory limits (CC p. 182)."""
        factory = self.catalog.joint_limits
        if int(self.setting_number("SetJointLimitsCfg")) != 1:
            return factory
        lower, upper = list(factory.lower), list(factory.upper)
        for index in range(4):
            stored = self.store.get(f"joint_limits.{index + 1}")
            if isinstance(stored, list) and len(stored) == 2:
                low, high = stored
                if isinstance(low, int | float) and isinstance(high, int | float):
                    lower[index], upper[index] = float(low), float(high)
        return JointLimits((lower[0], lower[1], lower[2], lower[3]), (upper[0], upper[1], upper[2], upper[3]))

    def frame(self, name: str, *, active: bool = True) -> Pose:
        values = self.active(name) if active else self.setting(name)
        numbers = [float(v) if not isinstance(v, str) else 0.0 for v in values]
        if len(numbers) < 4:
            return IDENTITY
        return Pose(numbers[0], numbers[1], numbers[2], numbers[3])

    def current_joints(self, now: float | None = None) -> JointVector:
        """Target joint set right now (the trajectory generator's output, RT › GetRtTargetJointPos)."""
        active = self.motion.active
        if active is None:
            return self.motion.joints
        return active.segment.joints_at(self.now() if now is None else now)

    def current_joint_velocity(self, now: float | None = None) -> JointVector:
        active = self.motion.active
        if active is None:
            return ZERO_JOINTS
        return active.segment.joint_velocity_at(self.now() if now is None else now)

    def current_pose(self, now: float | None = None, *, joints: JointVector | None = None) -> Pose:
        """The TRF w.r.t. the WRF (RT › GetRtTargetCartPos)."""
        return self.kinematics.tool_pose(
            joints if joints is not None else self.current_joints(now),
            self.frame("SetWrf"),
            self.frame("SetTrf"),
        )

    def current_cartesian_velocity(self, now: float | None = None) -> tuple[float, float, float, float]:
        t = self.now() if now is None else now
        step = 1e-3
        before = self.current_pose(joints=self.current_joints(t - step / 2))
        after = self.current_pose(joints=self.current_joints(t + step / 2))
        if self.motion.active is None:
            return (0.0, 0.0, 0.0, 0.0)
        return (
            (after.x - before.x) / step,
            (after.y - before.y) / step,
            (after.z - before.z) / step,
            (after.gamma - before.gamma) / step,
        )

    def elbow(self, joints: JointVector | None = None) -> int:
        return elbow_configuration((joints or self.current_joints())[1])

    def turn(self, joints: JointVector | None = None) -> int:
        return turn_configuration((joints or self.current_joints())[3])

    # ----------------------------------------------------------------------------------------------
    # Status (RT › GetStatusRobot; facts §4)
    # ----------------------------------------------------------------------------------------------
    def status_fields(self) -> tuple[int, int, int, int, int, int, int]:
        """as, hs, sm, es, pm, eob, eom. The MCS500 needs no homing: hs follows as (interop notes)."""
        eom = 0 if self.motion.moving else 1
        eob = 1 if self.motion.end_of_block else 0
        return (
            int(self.activated),
            int(self.homed),
            self.simulation_mode,
            int(self.error),
            int(self.paused),
            eob,
            eom,
        )

    def status_body(self) -> str:
        return ",".join(str(v) for v in self.status_fields())

    def publish_status(self, *, force: bool = False) -> None:
        """A fresh [2007] after every state change (Table 3 chg): on every monitoring connection, and on
        the control port once SetCtrlPortMonitoring(1) copies the stream there (the vendor client's
        way of following the state, interop notes). Unsolicited on control it would read as a reply."""
        fields = self.status_fields()
        if force or fields != self._last_status:
            self._last_status = fields
            self.emit(2007, self.status_body(), control=False, monitoring=True)

    # ----------------------------------------------------------------------------------------------
    # Safety signals (§3.3.2–§3.3.11)
    # ----------------------------------------------------------------------------------------------
    def set_safety_state(self, code: int, value: int, *, repeat: bool = False) -> None:
        """Change one safety-signal state and announce it on both ports (Tables 2 and 3)."""
        if self.safety.get(code) == value and not repeat:
            return
        self.safety[code] = value
        self.emit_state(code, str(value))

    def power_removed(self) -> bool:
        """A stop that removes motor power is present or not yet reset."""
        return any(self.safety[code] != 0 for code in POWER_REMOVING_STOPS)

    def motion_blocked_by_safety(self) -> bool:
        """A safety signal keeps the queue from running (present or awaiting its reset)."""
        return any(state != 0 for state in self.safety.values())

    # ----------------------------------------------------------------------------------------------
    # The motion queue
    # ----------------------------------------------------------------------------------------------
    def can_run_queue(self) -> bool:
        return self.activated and not self.error and not self.paused and not self.motion_blocked_by_safety()

    def enqueue(self, item: QueuedCommand) -> None:
        """Append to the FIFO motion queue (§3.1.4) and advance it."""
        active = self.motion.active
        velocity_command = item.name in {"MoveJointsVel", "MoveLinVelTrf", "MoveLinVelWrf"}
        if (
            active is not None
            and active.segment.velocity_mode
            and (velocity_command or item.name == "SetCheckpoint")
        ):
            # BT › Position and velocity modes: in velocity mode, velocity commands and SetCheckpoint
            # take effect at once; everything else waits for the velocity timeout.
            if item.name == "SetCheckpoint":
                self.checkpoint_reached(int(float(item.values[0])))
                return
            self.halt_motion()
            self.motion.queue.appendleft(item)
        else:
            self.motion.queue.append(item)
        self.pump()

    def pump(self) -> None:
        """Advance the queue as far as possible now; schedule the next wake-up at the segment's end."""
        now = self.now()
        while True:
            active = self.motion.active
            if active is not None:
                if not active.segment.is_finished(now):
                    break
                self.motion.joints = active.segment.joints_at(active.segment.end_time)
                self.motion.active = None
                self.segment_finished(active)
                continue
            if not self.can_run_queue() or not self.motion.queue:
                break
            item = self.motion.queue.popleft()
            try:
                segment = self.execute_queued(item, now)
            except MotionFault as fault:
                self.enter_error_mode(fault.code, fault.text)
                break
            if segment is not None:
                self.motion.active = segment
        self.update_motion_flags()
        self.schedule_motion_wakeup()
        self.publish_status()

    def schedule_motion_wakeup(self) -> None:
        if self.motion.timer is not None:
            self.motion.timer.cancel()
            self.motion.timer = None
        active = self.motion.active
        if active is not None:
            self.motion.timer = self.loop.call_at(active.segment.end_time, self.pump)

    def segment_finished(self, finished: ActiveSegment) -> None:
        """Hook: a segment ended at standstill (no blending, see _motion)."""

    def update_motion_flags(self, *, suppress_end_of_movement: bool = False) -> None:
        """Recompute eom/eob and send [3004] / [3012] on their rising edges (RC › SetEom, SetEob)."""
        active = self.motion.active
        moving = active is not None and not active.segment.stationary
        end_of_block = active is None and not self.motion.queue
        if self.motion.moving and not moving and not suppress_end_of_movement and self.eom_enabled():
            self.reply(3004)
        if end_of_block and not self.motion.end_of_block and self.eob_enabled():
            self.reply(3012)
        self.motion.moving = moving
        self.motion.end_of_block = end_of_block

    def eob_enabled(self) -> bool:
        return int(self.setting_number("SetEob")) == 1

    def eom_enabled(self) -> bool:
        return int(self.setting_number("SetEom")) == 1

    def execute_queued(self, item: QueuedCommand, now: float) -> ActiveSegment | None:
        """Run one dequeued command; a motion returns its segment. Overridden per command in Robot."""
        raise MotionFault(1001, f"no executor for {item.name}")

    def halt_motion(self, now: float | None = None) -> ActiveSegment | None:
        """Stop where the robot is (the manual's deceleration is not modelled) and keep the position."""
        active = self.motion.active
        if active is None:
            return None
        t = self.now() if now is None else now
        self.motion.joints = active.segment.joints_at(t)
        self.motion.active = None
        if self.motion.timer is not None:
            self.motion.timer.cancel()
            self.motion.timer = None
        return active

    def discard_queue(self) -> None:
        """Delete every pending command; each pending checkpoint is discarded with [3040][n] (MC p. 151)."""
        pending = list(self.motion.queue)
        self.motion.queue.clear()
        for item in pending:
            if item.name == "SetCheckpoint":
                self.checkpoint_discarded(int(float(item.values[0])))

    def stop_and_clear(self) -> bool:
        """Full stop and empty queue (ClearMotion, error mode, stops); True if the robot was moving."""
        was_moving = self.motion.moving
        self.halt_motion()
        self.discard_queue()
        return was_moving

    def checkpoint_reached(self, number: int) -> None:
        """[3030][n] on both ports (MC › SetCheckpoint) and [2227][t,n] on monitoring (Table 3 chg)."""
        self.last_checkpoint = number
        self.emit(3030, str(number), control=True, monitoring=True)
        self.emit(2227, f"{self.timestamp_us()},{number}", control=False, monitoring=True)

    def checkpoint_discarded(self, number: int) -> None:
        """[3040][n]: checkpoint discarded before it was reached (Table 2; MC p. 151)."""
        self.last_discarded_checkpoint = number
        self.reply(3040, str(number))

    # ----------------------------------------------------------------------------------------------
    # Error mode (§3.3.1)
    # ----------------------------------------------------------------------------------------------
    def enter_error_mode(self, code: int, text: str, *, resettable: bool = True) -> None:
        """Report ``code``; when activated, stop, clear the queue and enter error mode (es = 1, pm = 1).

        "The robot enters error mode when it encounters an issue while executing a command ... or due
        to a hardware problem"; "all pending motion commands are canceled". An error occurring while the
        robot is deactivated is reported but does not put it in error (RC › ResetError).
        """
        self.reply(code, text)
        if not self.activated:
            self.publish_status()
            return
        self.stop_and_clear()
        self.error = True
        self.error_code = code
        self.error_resettable = resettable
        self.paused = True
        self.update_motion_flags()
        self.publish_status()

    # ----------------------------------------------------------------------------------------------
    # Activation
    # ----------------------------------------------------------------------------------------------
    def deactivate(self, *, announce: bool = True) -> None:
        """Motors off: stop, discard the queue, reset the deactivation settings (RC p. 195; §3.1.5)."""
        self.stop_and_clear()
        was_activated = self.activated
        self.activated = False
        self.homed = False
        self.error = False
        self.error_code = None
        self.paused = False
        self.reset_deactivation_settings()
        self.update_motion_flags()
        if announce and was_activated:
            self.reply(2004)
        self.publish_status()

    def activation_blocked(self) -> bool:
        """ActivateRobot fails (1013) under a power-removing stop, a hardware fault, or in manual mode
        without the enabling device pressed half-way (§3.3.5)."""
        if self.power_removed() or self.hardware_fault:
            return True
        return self.operation_mode == 0 or (self.operation_mode == 2 and not self.enabling_device_pressed)

    # ----------------------------------------------------------------------------------------------
    # Connection watchdog (§3.3.6; RC › ConnectionWatchdog)
    # ----------------------------------------------------------------------------------------------
    def arm_watchdog(self, timeout: float) -> None:
        self.cancel_watchdog()
        self.watchdog_timeout = timeout
        self._watchdog = self.loop.call_later(timeout, self.watchdog_expired)

    def cancel_watchdog(self) -> None:
        if self._watchdog is not None:
            self._watchdog.cancel()
            self._watchdog = None
        self.watchdog_timeout = 0.0

    def watchdog_expired(self) -> None:
        """No refresh in time: stop, raise the connection-drop stop and close the control connection."""
        self._watchdog = None
        self.watchdog_timeout = 0.0
        self.connection_dropped_stop()
        self.link.close_control()

    def connection_dropped_stop(self) -> None:
        """Connection-drop safety stop [3086][1] (§3.3.6, code per errata I-1): motion stops at once."""
        if self.activated:
            self.stop_and_clear()
            self.paused = True
            self.update_motion_flags()
        self.set_safety_state(3086, 1)
        self.publish_status()

    def control_connection_opened(self) -> None:
        """§3.3.6: "Once a new TCP/IP connection is established, the robot will send [3086][2]"."""
        if self.safety[3086] == 1:
            self.set_safety_state(3086, 2)

    def control_connection_closed(self) -> None:
        """The control client went away: a drop while moving stops the robot (§3.3.6, facts T25)."""
        self.ctrl_port_monitoring = False
        if self.motion.moving and self._watchdog is None:
            self.connection_dropped_stop()

    # ----------------------------------------------------------------------------------------------
    # Monitoring data (Table 3)
    # ----------------------------------------------------------------------------------------------
    def periodic_codes(self) -> tuple[int, ...]:
        """Codes sent every monitoring interval before [2230] (§3.1.2; MON-DEFAULT-PERIODIC)."""
        enabled = tuple(c for c in self.realtime_codes if c not in ON_CHANGE_CODES)
        return tuple(dict.fromkeys((*self.catalog.periodic_codes, *enabled)))

    def monitoring_period(self) -> float:
        return self.monitoring_interval

    def realtime_values(self, code: int, now: float) -> tuple[Value, ...] | None:
        """Values of a real-time code at ``now``, timestamp excluded (the GetRt* reply payloads, RT
        chapter), or None for a code that is not real-time data."""
        if code in (2026, 2200, 2210):
            return self.current_joints(now)
        if code in (2027, 2201, 2211):
            return self.current_pose(now).as_tuple()
        if code in (2202, 2212):
            return self.current_joint_velocity(now)
        if code in (2203, 2213):
            return ZERO_JOINTS
        if code in (2204, 2214):
            return self.current_cartesian_velocity(now)
        if code in (2208, 2218):
            return (self.elbow(self.current_joints(now)),)
        if code in (2209, 2219):
            return (self.turn(self.current_joints(now)),)
        if code == 2228:
            return self.frame("SetWrf", active=False).as_tuple()
        if code == 2229:
            return self.frame("SetTrf", active=False).as_tuple()
        if code == 2343:
            return (0.0,)
        if code == 2250:  # baseboard, PSU, safety MCU, then the four motors (°C)
            return (40.0, 38.0, 36.0, 35.0, 35.0, 33.0, 33.0)
        if code == 2251:
            return (0.0, 0.0, 0.0, 0.0)
        return None

    def realtime_body(self, code: int, now: float) -> str | None:
        """Payload of a real-time code at ``now``: ``t,values`` (Table 3), GetJoints/GetPose without t."""
        values = self.realtime_values(code, now)
        if values is None:
            return None
        text = self.format_values(values)
        return text if code in UNSTAMPED_REALTIME_CODES else f"{self.timestamp_us(now)},{text}"

    def periodic_messages(self, now: float) -> list[tuple[int, str]]:
        """One monitoring cycle: the periodic set, then [2230][t] last (Table 3)."""
        messages: list[tuple[int, str]] = []
        for code in self.periodic_codes():
            body = self.realtime_body(code, now)
            if body is not None:
                messages.append((code, body))
        messages.append((2230, str(self.timestamp_us(now))))
        return messages

    def connection_state_messages(self) -> list[tuple[int, str]]:
        """State (chg) messages sent on connection to the monitoring port (§3.1.2, Table 3)."""
        now = self.now()
        t = self.timestamp_us(now)
        messages: list[tuple[int, str]] = [
            (2007, self.status_body()),
            (2015, self.format_value(self.setting_number("SetTimeScaling"))),
            (2049, self.text_for(2049))
            if self.setting_number("SetRecoveryMode")
            else (2050, self.text_for(2050)),
            (2082, self.firmware_full()),
            (2095, str(self.setting("SetRobotName")[0])),
            (2163, self.format_values(self.setting("SetWorkZoneCfg"))),
            (2165, self.format_values(self.setting("SetWorkZoneLimits"))),
            (2167, self.format_values(self.setting("SetToolSphere"))),
            (2181, self.format_values(self.setting("SetCollisionCfg"))),
            (2182, "0,0,0,0,0"),
            (2183, "0,0,0"),
            (2189, self.format_values(self.active("SetMoveMode"))),
            (2208, f"{t},{self.elbow()}"),
            (2209, f"{t},{self.turn()}"),
            (3028, str(int(self.torque_limit_exceeded))),
        ]
        messages.extend((code, str(self.safety[code])) for code in SAFETY_CODES)
        for code in (2228, 2229):  # chg and prd: when periodic, the next cycle carries them
            if code not in self.periodic_codes():
                body = self.realtime_body(code, now)
                if body is not None:
                    messages.append((code, body))
        return messages

    def firmware_full(self) -> str:
        """maj.min.patch.build, consistent with the banner (interop notes, step 2)."""
        return f"{self.config.firmware}.{self.config.firmware_build}"

    def banner_text(self) -> str:
        """§3.1.1/Table 2 [3000]; format the vendor client parses (model, one-digit revision, ' v')."""
        return f"Connected to {self.catalog.product_type} R1 v{self.config.firmware}"

    # ----------------------------------------------------------------------------------------------
    # Receiving commands
    # ----------------------------------------------------------------------------------------------
    def handler_for(self, name: str) -> Callable[[Invocation], None] | None:
        """The ``cmd_<Name>`` method for a command name (case-insensitive, errata I-48)."""
        attribute = self._handler_names.get(name.lower())
        if attribute is None:
            return None
        handler: Callable[[Invocation], None] = getattr(self, attribute)
        return handler

    def canonical_name(self, name: str) -> str:
        rule = self.catalog.lookup(name)
        if rule is not None:
            return rule.name
        attribute = self._handler_names.get(name.lower())
        return attribute[4:] if attribute is not None else name

    def normalize_arguments(self, name: str, args: tuple[str, ...]) -> tuple[str, ...]:
        """Accept the vendor client's forms: ``x,y,z,0,0,γ`` and ``SetConf(0,e,0)`` (interop; P-1, P-2)."""
        if name in self.CARTESIAN_COMMANDS and len(args) == 6:
            if parse_float(args[3]) == 0.0 and parse_float(args[4]) == 0.0:
                return (args[0], args[1], args[2], args[5])
            raise CommandRefused(1003)
        if name == "SetConf" and len(args) == 3:
            if parse_float(args[0]) == 0.0 and parse_float(args[2]) == 0.0:
                return (args[1],)
            raise CommandRefused(1003)
        return args

    def validate_arguments(self, rule: CommandRule | None, args: tuple[str, ...]) -> tuple[Value, ...]:
        """Argument count, types and literal ranges from commands.yaml (Table 1: 1003).

        Joint-limit ranges are not checked here: a move beyond a joint limit is refused with 1007 when it
        executes (Table 1; MC › MoveJoints).
        """
        if rule is None or rule.args is None:
            return tuple(_loose_value(a) for a in args)
        specs = rule.args
        if rule.variadic:
            if not specs:
                return tuple(_loose_value(a) for a in args)
            return tuple(_check_argument(specs[min(i, len(specs) - 1)], a) for i, a in enumerate(args))
        required = sum(1 for spec in specs if not spec.optional)
        if not required <= len(args) <= len(specs):
            raise CommandRefused(1003)
        return tuple(_check_argument(spec, arg) for spec, arg in zip(specs, args, strict=False))

    def check_preconditions(self, name: str, rule: CommandRule | None, values: tuple[Value, ...]) -> None:
        """Usage restrictions (facts §0) as specs/states.yaml states them: 1043/1044 module, 1005 not
        activated, 1026/1027 needs deactivation, 1011 in error (§3.3.1 / errata I-16); the guards that
        state commands.yaml ``requires`` (StateModel.usage_restriction_failure)."""
        if rule is None:
            return  # a handler without a commands.yaml entry: the spec states no precondition
        # The catalog is a reduction of the SpecSet without the state model: the model of the same spec
        # directory, looked up once per robot (each load_specs call re-stamps every spec file).
        model = self.__dict__.get("_state_model")
        if model is None:
            model = self.__dict__["_state_model"] = load_specs(self.config.specs_dir).state_model
        observed = {
            "as": int(self.activated),
            "es": int(self.error),
            "io_module": int(self.module_available()),
        }
        state = model.with_values(model.boot_state(), **observed)
        code = model.usage_restriction_failure(name, state, tuple(str(value) for value in values))
        if code is not None:
            raise CommandRefused(code)

    def module_available(self) -> bool:
        """An MVK01 is present, or simulated with SetIoSim(1,1) (OA › SetIoSim p. 328)."""
        return self.config.io_module_present or int(self.setting_number("SetIoSim")) == 1

    def handle_text(self, text: str, command: Command) -> None:
        """Answer one received command (§3.1.3): dispatch, validate, check the state, run the handler."""
        name = self.canonical_name(command.name)
        rule = self.catalog.lookup(name)
        handler = self.handler_for(name)
        echo = text[1:] if text.startswith("-") else text
        if rule is None and handler is None:
            self.reply(1001, command_text=echo)
            return
        if rule is not None and rule.meca500_only:
            self.answer_other_robot(rule, echo)
            return
        try:
            args = self.normalize_arguments(name, command.args)
            values = self.validate_arguments(rule, args)
            self.check_preconditions(name, rule, values)
            invocation = Invocation(name, command, echo, values, rule)
            if handler is not None:
                handler(invocation)
            else:
                self.generic_command(invocation)
        except CommandRefused as refused:
            self.reply(refused.code, refused.text, command_text=echo)
            if refused.code == 1011 and name == "SetCheckpoint":
                self.discard_refused_checkpoint(command.args)
        self.publish_status()

    def discard_refused_checkpoint(self, args: tuple[str, ...]) -> None:
        """ERRATA-R-11: a SetCheckpoint refused in error mode will never be reached: [3040][n] follows.

        DR › GetCheckpointDiscarded: [3040] reports a checkpoint that will not be reached; mecademicpy
        3.0.3 waits for it (WaitIdle) instead of dropping its checkpoint on [1011].
        """
        try:
            number = int(str(args[0]).strip()) if args else None
        except ValueError:
            number = None
        if number is not None:
            self.checkpoint_discarded(number)

    def answer_other_robot(self, rule: CommandRule, echo: str) -> None:
        """Meca500-only commands on an MCS500: the spec's other_robot_replies (e.g. Home → 2002)."""
        code = rule.other_robot_replies[0] if rule.other_robot_replies else 1001
        self.reply(code, command_text=echo)

    def generic_command(self, invocation: Invocation) -> None:
        """Commands without a dedicated handler, answered from their spec entry."""
        self.reply(2085, command_text=invocation.text)

    def handle_malformed(self, text: str, *, empty: bool, syntax: bool) -> None:
        """A frame that is not a command: 1001 (empty/unknown) or 1002 (syntax), Table 1."""
        echo = text[1:] if text.startswith("-") else text
        self.reply(1002 if syntax else 1001, command_text=echo)

    def handle_too_long(self) -> None:
        """Table 1: [3003][Command has reached the maximum length.]"""
        self.reply(3003)

    # ----------------------------------------------------------------------------------------------
    # Real-time monitoring selection (RC › SetRealTimeMonitoring)
    # ----------------------------------------------------------------------------------------------
    def all_realtime_codes(self) -> tuple[int, ...]:
        """What ``All`` enables: the codes commands.yaml lists for SetRealTimeMonitoring (RC p. 209),
        else the page's 13 codes (2250/2251 stay selectable by code)."""
        rule = self.catalog.lookup("SetRealTimeMonitoring")
        if rule is not None and rule.args and rule.args[0].values:
            listed = tuple(
                int(v) for v in rule.args[0].values if isinstance(v, int) and not isinstance(v, bool)
            )
            if listed:
                return listed
        return tuple(code for code in REALTIME_CODES if code not in (2250, 2251))

    def resolve_realtime_items(self, items: Iterable[Value]) -> tuple[int, ...]:
        """Codes or names, or ``All``; unknown items are an argument error."""
        names = {name.lower(): code for code, name in REALTIME_CODES.items()}
        codes: list[int] = []
        for item in items:
            text = str(item).strip()
            if text.lower() == "all":
                codes.extend(self.all_realtime_codes())
                continue
            number = parse_int(text) if not isinstance(item, int) else item
            if number is None and isinstance(item, float) and item.is_integer():
                number = int(item)
            if number is not None and number in REALTIME_CODES:
                codes.append(number)
                continue
            code = names.get(text.lower()) or names.get(text.lower().removeprefix("rt"))
            if code is None:
                raise CommandRefused(1003)
            codes.append(code)
        return tuple(sorted(dict.fromkeys(codes)))


def _safe_echo(text: str) -> str:
    return "".join(ch if 0x20 <= ord(ch) < 0x7F and ch not in "[]" else "?" for ch in text)


def _as_value(value: object) -> Value | None:
    if isinstance(value, bool):
        return int(value)
    if isinstance(value, int | float | str):
        return value
    return None


def _loose_value(text: str) -> Value:
    integer = parse_int(text)
    if integer is not None:
        return integer
    number = parse_float(text)
    return number if number is not None else text


def _special_value(spec: ArgumentRule, text: str) -> Value | None:
    """An ``also_accepts`` value (e.g. 0 = cancel, ``All``), matched case-insensitively for names."""
    number = parse_float(text)
    for special in spec.also_accepts:
        if isinstance(special, str) and text.lower() == special.lower():
            return text
        if isinstance(special, int | float) and not isinstance(special, bool) and number == float(special):
            integer = parse_int(text)
            return integer if integer is not None else number
    return None


def _check_argument(spec: ArgumentRule, text: str) -> Value:
    """One argument against its commands.yaml entry (type, values, range; Table 1: 1003)."""
    special = _special_value(spec, text)
    if special is not None:
        return special
    kind = spec.type.lower()
    value: Value
    if kind in {"int", "integer", "code", "checkpoint", "bool"}:
        integer = parse_int(text)
        if integer is None:
            number = parse_float(text)
            if number is None or not number.is_integer():
                raise CommandRefused(1003)
            integer = int(number)
        value = integer
    elif kind in {"float", "number", "double"}:
        number = parse_float(text)
        if number is None:
            raise CommandRefused(1003)
        value = number
    else:
        if text == "" or (spec.max_length is not None and len(text) > spec.max_length):
            raise CommandRefused(1003)
        if spec.pattern is not None and re.fullmatch(spec.pattern, text) is None:
            raise CommandRefused(spec.range_error)
        return text
    if isinstance(value, float) and not math.isfinite(value):
        raise CommandRefused(1003)
    if spec.may_accept is not None:
        low, high = spec.may_accept
        if (low is None or value >= low) and (high is None or value <= high):
            return value
    if spec.joint_limited:
        return value  # MC › MoveJoints: a joint over its limit is refused with 1007 when executed
    if spec.values is not None:
        allowed = {float(v) for v in spec.values if isinstance(v, int | float) and not isinstance(v, bool)}
        if allowed and float(value) not in allowed:
            raise CommandRefused(spec.range_error)
    if spec.min is not None and float(value) < spec.min - 1e-12:
        raise CommandRefused(spec.range_error)
    if spec.max is not None and float(value) > spec.max + 1e-12:
        raise CommandRefused(spec.range_error)
    return value
