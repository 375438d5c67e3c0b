"""What the monitoring port streams: the periodic set, the real-time data enabled, the state on connection.

§3.1.2 and Table 3: every monitoring interval a cycle of the periodic messages ends with [2230]; the
default periodic set is Table 3's (codes.yaml ``prd`` without ``opt``), SetRealTimeMonitoring adds
real-time codes (RC p. 209), and a new monitoring connection first gets the state (chg) messages. The
timer that sends the cycles is :class:`~conformance.emulator.MonitoringCycle`.
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import TYPE_CHECKING

from conformance.emulator._arguments import Value
from conformance.emulator._motion import ZERO_JOINTS
from conformance.emulator._refusal import CommandRefused
from conformance.emulator._safety import SAFETY_CODES
from conformance.emulator._specs import END_OF_CYCLE
from conformance.protocol import parse_int

if TYPE_CHECKING:
    from conformance.emulator._robot import RobotCore

#: Codes SetRealTimeMonitoring accepts (RC › SetRealTimeMonitoring, p. 209) with their names: the
#: real-time data the emulator models.
REALTIME_CODES: dict[int, str] = {
    2200: "TargetJointPos",
    2201: "TargetCartPos",
    2202: "TargetJointVel",
    2203: "TargetJointTorq",
    2204: "TargetCartVel",
    2210: "JointPos",
    2211: "CartPos",
    2212: "JointVel",
    2213: "JointTorq",
    2214: "CartVel",
    2218: "Conf",
    2219: "ConfTurn",
    2343: "VacuumPressure",
    2250: "Temperature",  # online chapter only (facts §8.2 S-2); the vendor client's GetRtTemperature
    2251: "I2t",
}
#: Selectable by code only: not part of what ``All`` enables (RC p. 209 lists 13 codes).
CODE_ONLY_REALTIME = frozenset({2250, 2251})
#: Real-time data whose payload has no timestamp: GetJoints [2026] and GetPose [2027] (RT chapter).
UNSTAMPED_REALTIME_CODES = frozenset({2026, 2027})
#: Real-time codes the monitoring port sends only when their value changes (2218 elbow, 2219 turn
#: configuration; Table 3 chg), not every cycle.
ON_CHANGE_CODES = (2218, 2219)
#: The frames sent on connection and, being prd too, in every cycle (Table 3 chg + prd; errata I-22).
FRAME_CODES = (2228, 2229)


class MonitoringContent:
    """The real-time selection, the monitoring interval and the messages each cycle carries."""

    def __init__(self, robot: RobotCore) -> None:
        self.robot = robot
        self.default_periodic = robot.spec.default_periodic_codes()
        self.boot()

    def boot(self) -> None:
        self.realtime_codes: tuple[int, ...] = ()  # nothing enabled after power-up (RC p. 209)
        configured = self.robot.config.monitoring_interval
        default = self.robot.spec.monitoring_interval().default
        self.interval = (
            configured
            if configured is not None
            else float(default)
            if isinstance(default, int | float)
            else 0.015
        )

    # ----------------------------------------------------------------------------------------------
    # Selection (RC › SetRealTimeMonitoring)
    # ----------------------------------------------------------------------------------------------
    def all_realtime_codes(self) -> tuple[int, ...]:
        """What ``All`` enables: the codes commands.yaml lists for SetRealTimeMonitoring (RC p. 209),
        else the page's 13 codes (2250/2251 stay selectable by code)."""
        command = self.robot.spec.command("SetRealTimeMonitoring")
        if command is not None and command.args and command.args[0].values:
            listed = tuple(
                int(v) for v in command.args[0].values if isinstance(v, int) and not isinstance(v, bool)
            )
            if listed:
                return listed
        return tuple(code for code in REALTIME_CODES if code not in CODE_ONLY_REALTIME)

    def resolve_realtime_items(self, items: Iterable[Value]) -> tuple[int, ...]:
        """Codes or names, or ``All``; unknown items are an argument error (1003)."""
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

    # ----------------------------------------------------------------------------------------------
    # The cycle (Table 3)
    # ----------------------------------------------------------------------------------------------
    def periodic_codes(self) -> tuple[int, ...]:
        """Codes sent every monitoring interval before [2230] (§3.1.2; MON-DEFAULT-PERIODIC)."""
        enabled = tuple(c for c in self.realtime_codes if c not in ON_CHANGE_CODES)
        return tuple(dict.fromkeys((*self.default_periodic, *enabled)))

    def period(self) -> float:
        return self.interval

    def realtime_values(self, code: int, now: float) -> tuple[Value, ...] | None:
        """Values of a real-time code at ``now``, timestamp excluded (the GetRt* reply payloads, RT
        chapter), or None for a code that is not real-time data."""
        robot = self.robot
        if code in (2026, 2200, 2210):
            return robot.current_joints(now)
        if code in (2027, 2201, 2211):
            return robot.current_pose(now).as_tuple()
        if code in (2202, 2212):
            return robot.motion.current_joint_velocity(now)
        if code in (2203, 2213):
            return ZERO_JOINTS
        if code in (2204, 2214):
            return robot.current_cartesian_velocity(now)
        if code in (2208, 2218):
            return (robot.elbow(robot.current_joints(now)),)
        if code in (2209, 2219):
            return (robot.turn(robot.current_joints(now)),)
        if code == 2228:
            return robot.frame("SetWrf", active=False).as_tuple()
        if code == 2229:
            return robot.frame("SetTrf", active=False).as_tuple()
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
        text = self.robot.format_values(values)
        return text if code in UNSTAMPED_REALTIME_CODES else f"{self.robot.timestamp_us(now)},{text}"

    def periodic_messages(self, now: float) -> list[tuple[int, str]]:
        """One monitoring cycle: the periodic set, then [2230][t] last (Table 3)."""
        messages: list[tuple[int, str]] = []
        for code in self.periodic_codes():
            body = self.realtime_body(code, now)
            if body is not None:
                messages.append((code, body))
        messages.append((END_OF_CYCLE, str(self.robot.timestamp_us(now))))
        return messages

    def connection_state_messages(self) -> list[tuple[int, str]]:
        """State (chg) messages sent on connection to the monitoring port (§3.1.2, Table 3)."""
        robot = self.robot
        settings = robot.settings
        now = robot.now()
        t = robot.timestamp_us(now)
        messages: list[tuple[int, str]] = [
            (2007, robot.status_body()),
            (2015, robot.format_value(settings.number("SetTimeScaling"))),
            (2049, robot.text_for(2049))
            if settings.number("SetRecoveryMode")
            else (2050, robot.text_for(2050)),
            (2082, robot.firmware_full()),
            (2095, str(settings.value("SetRobotName")[0])),
            (2163, robot.format_values(settings.value("SetWorkZoneCfg"))),
            (2165, robot.format_values(settings.value("SetWorkZoneLimits"))),
            (2167, robot.format_values(settings.value("SetToolSphere"))),
            (2181, robot.format_values(settings.value("SetCollisionCfg"))),
            (2182, "0,0,0,0,0"),
            (2183, "0,0,0"),
            (2189, robot.format_values(settings.active("SetMoveMode"))),
            (2208, f"{t},{robot.elbow()}"),
            (2209, f"{t},{robot.turn()}"),
            (3028, str(int(robot.safety.torque_limit_exceeded))),
        ]
        messages.extend((code, str(robot.safety.states[code])) for code in SAFETY_CODES)
        for code in FRAME_CODES:  # chg and prd: when periodic, the next cycle carries them
            if code not in self.periodic_codes():
                body = self.realtime_body(code, now)
                if body is not None:
                    messages.append((code, body))
        return messages
