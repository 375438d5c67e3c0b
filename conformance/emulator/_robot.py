"""The emulated robot: its parts, the way a received command is answered, and its output.

A robot is made of parts with one job each — :class:`~conformance.emulator._settings.Settings` (what
each Set* last received and what persists), :class:`~conformance.emulator._motion_queue.MotionQueue`
(the FIFO of §3.1.4), :class:`~conformance.emulator._safety.Safety` (safety stops, error mode and
recovery, §3.3), :class:`~conformance.emulator._monitoring_content.MonitoringContent` (what the
monitoring port streams, §3.1.2) and :class:`~conformance.emulator._connections.Connections` (the
control-port copy, the watchdog, the banner). :class:`RobotCore` owns them, dispatches a command
(§3.1.3: arguments, preconditions, handler) and sends every message (§3.2). The command handlers live in
:mod:`conformance.emulator._handlers` (class :class:`~conformance.emulator.Robot`); a plain getter or
setter needs none: :meth:`Robot.plain_command` answers it from its commands.yaml entry.

Nothing here touches a socket: messages go out through the server's link, and time comes from
:meth:`RobotCore.now` (the event loop's monotonic clock), so motion runs in simulated real time.
"""

from __future__ import annotations

import asyncio
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import ClassVar

from conformance.emulator._arguments import Value, validate
from conformance.emulator._config import EmulatorConfig
from conformance.emulator._connections import Connections, RobotLink
from conformance.emulator._kinematics import (
    IDENTITY,
    JointLimits,
    JointVector,
    Kinematics,
    Pose,
    elbow_configuration,
    turn_configuration,
)
from conformance.emulator._monitoring_content import MonitoringContent
from conformance.emulator._motion_queue import ActiveSegment, MotionFault, MotionQueue, QueuedCommand
from conformance.emulator._refusal import CommandRefused
from conformance.emulator._safety import Safety
from conformance.emulator._settings import Settings
from conformance.emulator._specs import EmulatedSpec
from conformance.emulator._state_store import StateStore
from conformance.emulator._texts import BUILTIN_TEXTS, is_plain_text
from conformance.protocol import Command, encode_message, format_number, parse_float, parse_int
from conformance.spec import CommandSpec

__all__ = [
    "ActiveSegment",
    "CommandRefused",
    "Invocation",
    "MotionFault",
    "QueuedCommand",
    "RobotCore",
    "Value",
]

#: Table 2 [2085]: the chapter's generic success reply, for a command whose entry names none.
GENERIC_SUCCESS = 2085


@dataclass(frozen=True)
class Invocation:
    """A received command after validation: canonical name, parsed values, the text to echo."""

    name: str
    command: Command
    text: str
    values: tuple[Value, ...]
    spec: CommandSpec | None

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


def _value_text(value: Value, decimals: int = 6) -> str:
    if isinstance(value, str):
        return value
    return format_number(value, decimals)


class RobotCore:
    """The emulated MCS500's parts, dispatch and output; subclass :class:`Robot` to change behaviour.

    Mutants replace a part by setting the matching class attribute in a subclass of
    :class:`~conformance.emulator.Robot` (``safety_class = BrokenSafety``).
    """

    settings_class: ClassVar[type[Settings]] = Settings
    motion_class: ClassVar[type[MotionQueue]] = MotionQueue
    safety_class: ClassVar[type[Safety]] = Safety
    monitoring_class: ClassVar[type[MonitoringContent]] = MonitoringContent
    connections_class: ClassVar[type[Connections]] = Connections

    def __init__(
        self,
        config: EmulatorConfig,
        spec: EmulatedSpec,
        store: StateStore,
        link: RobotLink | None = None,
        loop: asyncio.AbstractEventLoop | None = None,
    ) -> None:
        self.config = config
        self.spec = spec
        self.store = store
        self._loop = loop
        self.kinematics = Kinematics(spec.geometry())
        self.factory_joint_limits: JointLimits = spec.joint_limits()
        self._handler_names: dict[str, str] = {
            name[4:].lower(): name for name in dir(type(self)) if name.startswith("cmd_")
        }
        self._last_status: tuple[int, ...] | None = None
        #: Called when SetMonitoringInterval changes the period (the server wires the monitoring cycle).
        self.interval_listener: Callable[[], None] | None = None
        self.settings = self.settings_class(spec, store)
        self.motion = self.motion_class(self)
        self.safety = self.safety_class(self)
        self.connections = self.connections_class(self, link)
        self.monitoring = self.monitoring_class(self)
        self.boot()

    # ----------------------------------------------------------------------------------------------
    # Time and output
    # ----------------------------------------------------------------------------------------------
    @property
    def loop(self) -> asyncio.AbstractEventLoop:
        if self._loop is None:
            self._loop = asyncio.get_running_loop()
        return self._loop

    @property
    def link(self) -> RobotLink:
        return self.connections.link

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
        spec_text = self.spec.code_text(code)
        if spec_text is not None and is_plain_text(spec_text):
            return spec_text
        template = BUILTIN_TEXTS.get(code, spec_text if spec_text is not None and spec_text.isascii() else "")
        return template.replace("{command}", _safe_echo(command_text))

    def emit(self, code: int, body: str, *, control: bool = True, monitoring: bool = False) -> None:
        """Send one message on the control port and/or every monitoring connection (and the control
        port's copy of monitoring, :meth:`Connections.send`)."""
        self.connections.send(self.format_message(code, body), control=control, monitoring=monitoring)

    def reply(self, code: int, body: str | None = None, command_text: str = "") -> None:
        """A control-port reply; without a body the code's descriptive text is sent."""
        self.emit(code, body if body is not None else self.text_for(code, command_text))

    def emit_state(self, code: int, body: str) -> None:
        """A state message: control port and monitoring port (Table 2 and Table 3 chg rows)."""
        self.emit(code, body, control=True, monitoring=True)

    # ----------------------------------------------------------------------------------------------
    # Boot (§3.1.5)
    # ----------------------------------------------------------------------------------------------
    def boot(self) -> None:
        """Power-on state: every part back to its boot state, persistent settings restored."""
        self.activated = False
        self.homed = False
        self.simulation_mode = 0
        self.invalid_programs: set[str] = set()  # Table 1 [3020]: damaged programs ([3014])
        self.saving_program: int | None = None
        self.saved_programs: dict[str, list[QueuedCommand]] = {}
        self.tcpdump: asyncio.TimerHandle | None = None
        self.rtc_offset = 0.0
        self.vacuum_on = False
        self.settings.boot()
        self.motion.boot(self.config.boot_joints)
        self.safety.boot()
        self.connections.boot()
        self.monitoring.boot()
        self._last_status = None

    def deactivate(self, *, announce: bool = True) -> None:
        """Motors off: stop, discard the queue, reset the deactivation settings (RC p. 195; §3.1.5)."""
        self.motion.stop_and_clear()
        was_activated = self.activated
        self.activated = False
        self.homed = False
        self.safety.clear_error()
        self.motion.paused = False
        self.settings.reset_deactivation_settings()
        self.motion.update_motion_flags()
        if announce and was_activated:
            self.reply(2004)
        self.publish_status()

    # ----------------------------------------------------------------------------------------------
    # Geometry
    # ----------------------------------------------------------------------------------------------
    def joint_limits(self) -> JointLimits:
        """Effective limits: user limits with SetJointLimitsCfg(1), else the factory limits (CC p. 182)."""
        factory = self.factory_joint_limits
        if int(self.settings.number("SetJointLimitsCfg")) != 1:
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
        values = self.settings.active(name) if active else self.settings.value(name)
        numbers = [float(v) if not isinstance(v, str) else 0.0 for v in values]
        if len(numbers) < 4:
            return IDENTITY
        return Pose(numbers[0], numbers[1], numbers[2], numbers[3])

    def current_joints(self, now: float | None = None) -> JointVector:
        """Target joint set right now (the trajectory generator's output, RT › GetRtTargetJointPos)."""
        if self.motion.active is None:
            return self.motion.joints
        return self.motion.current_joints(self.now() if now is None else now)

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
            int(self.safety.error),
            int(self.motion.paused),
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

    def firmware_full(self) -> str:
        """maj.min.patch.build, consistent with the banner (interop notes, step 2)."""
        return f"{self.config.firmware}.{self.config.firmware_build}"

    # ----------------------------------------------------------------------------------------------
    # Receiving commands
    # ----------------------------------------------------------------------------------------------
    def handler_for(self, name: str) -> Callable[[Invocation], None] | None:
        """The ``cmd_<Name>`` method for a command name (case-insensitive, errata I-48), if any."""
        attribute = self._handler_names.get(name.lower())
        if attribute is None:
            return None
        handler: Callable[[Invocation], None] = getattr(self, attribute)
        return handler

    def canonical_name(self, name: str) -> str:
        command = self.spec.command(name)
        if command is not None:
            return command.name
        attribute = self._handler_names.get(name.lower())
        return attribute[4:] if attribute is not None else name

    def normalize_arguments(self, name: str, args: tuple[str, ...]) -> tuple[str, ...]:
        """Accept the vendor client's forms: ``x,y,z,0,0,γ`` and ``SetConf(0,e,0)`` (interop; P-1, P-2)."""
        form = self.spec.profile.cartesian
        if form is not None and name in form.commands and len(args) == form.vendor_arity != form.arity:
            # The profile's vendor_form: pose value i stands at positions[i]; the others must be 0.
            padding = set(range(len(args))) - set(form.vendor_positions)
            if all(parse_float(args[index]) == 0.0 for index in padding):
                return tuple(args[index] for index in form.vendor_positions)
            raise CommandRefused(1003)
        if name == "SetConf" and len(args) == 3:
            if parse_float(args[0]) == 0.0 and parse_float(args[2]) == 0.0:
                return (args[1],)
            raise CommandRefused(1003)
        return args

    def validate_arguments(self, spec: CommandSpec | None, args: tuple[str, ...]) -> tuple[Value, ...]:
        """Argument count, types, values and ranges from commands.yaml (Table 1: 1003); see _arguments."""
        return validate(spec, self.spec.profile, args)

    def check_preconditions(self, name: str, spec: CommandSpec | None, values: tuple[Value, ...]) -> None:
        """The robot state a command needs, or the code that refuses it (facts §0; Table 1).

        The one place that decides whether the robot's state allows a command: 1043/1044 module, 1005 not
        activated, 1026 (1027) needs deactivation, 1011 in error (queued commands and those the spec marks
        not-in-error, §3.3.1 / errata I-16), 1024 mastering lost (Table 1: which commands it refuses is
        not stated; the emulator's reading is every motion command, the robot cannot position itself).
        """
        if spec is None:
            return  # a handler without a commands.yaml entry: the spec states no precondition
        # The guards that state commands.yaml ``requires``, as specs/states.yaml states them
        # (StateModel.usage_restriction_failure): 1043/1044 module, 1005 not activated, 1026/1027 needs
        # deactivation, 1011 in error (§3.3.1 / errata I-16).
        model = self.spec.specs.state_model
        observed = {
            "as": int(self.activated),
            "es": int(self.safety.error),
            "io_module": int(self.module_available()),
        }
        state = model.with_values(model.boot_state(), **observed)
        code = model.usage_restriction_failure(name, state, tuple(str(value) for value in values))
        if code is not None:
            raise CommandRefused(code)
        if self.safety.mastering_lost and spec.queued and spec.category == "motion":
            raise CommandRefused(1024)  # Table 1 [1024] (a hardware condition the model does not hold)

    def module_available(self) -> bool:
        """An MVK01 is present, or simulated with SetIoSim(1,1) (OA › SetIoSim p. 328)."""
        return self.config.io_module_present or int(self.settings.number("SetIoSim")) == 1

    def check_saving(self, name: str, spec: CommandSpec | None) -> None:
        """Hook for the offline-program recording (overridden by :class:`Robot`)."""

    def handle_text(self, text: str, command: Command) -> None:
        """Answer one received command (§3.1.3): dispatch, validate, check the state, run the handler."""
        name = self.canonical_name(command.name)
        spec = self.spec.command(name)
        handler = self.handler_for(name)
        echo = text[1:] if text.startswith("-") else text
        if spec is None and handler is None:
            self.reply(1001, command_text=echo)
            return
        if spec is not None and not self.spec.profile.runs(spec.robots) and spec.runs_on("meca500"):
            self.answer_other_robot(spec, echo)
            return
        try:
            args = self.normalize_arguments(name, command.args)
            values = self.validate_arguments(spec, args)
            self.check_preconditions(name, spec, values)
            self.check_saving(name, spec)
            invocation = Invocation(name, command, echo, values, spec)
            if handler is not None:
                handler(invocation)
            else:
                self.plain_command(invocation)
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
            self.motion.checkpoint_discarded(number)

    def answer_other_robot(self, spec: CommandSpec, echo: str) -> None:
        """Meca500-only commands on an MCS500: the spec's other_robot_replies (e.g. Home → 2002)."""
        code = spec.other_robot_replies[0] if spec.other_robot_replies else 1001
        self.reply(code, command_text=echo)

    def reply_code(self, invocation: Invocation, fallback: int) -> int:
        """The success code of commands.yaml, else the handler's (Table 2)."""
        spec = invocation.spec
        return spec.replies[0] if spec is not None and spec.replies else fallback

    def plain_command(self, invocation: Invocation) -> None:
        """A command without a handler, answered from its commands.yaml entry alone (overridden by
        :class:`Robot`, which knows the queue and the plain getters and setters)."""
        self.reply(GENERIC_SUCCESS, command_text=invocation.text)

    def execute_queued(self, item: QueuedCommand, now: float) -> ActiveSegment | None:
        """Run one dequeued command; a motion returns its segment. Overridden per command in Robot."""
        raise MotionFault(1001, f"no executor for {item.name}")

    def handle_malformed(self, text: str, *, empty: bool, syntax: bool) -> None:
        """A frame that is not a command: 1001 (empty/unknown) or 1002 (syntax), Table 1."""
        echo = text[1:] if text.startswith("-") else text
        self.reply(1002 if syntax else 1001, command_text=echo)

    def handle_too_long(self) -> None:
        """Table 1: [3003][Command has reached the maximum length.]"""
        self.reply(3003)


def _safe_echo(text: str) -> str:
    return "".join(ch if 0x20 <= ord(ch) < 0x7F and ch not in "[]" else "?" for ch in text)
